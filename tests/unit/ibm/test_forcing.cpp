// Direct forcing on a NavierStokes grid: momentum consistency of the spread force (method.md
// (I.9)), exactness on a uniform stream, multi-direct forcing, no-slip after the step, the
// marker-outside error and set-up errors.
#include "test_common.hpp"

#include "velum/core/error.hpp"
#include "velum/ibm/forcing.hpp"
#include "velum/ibm/rigid_body.hpp"
#include "velum/mesh/generators.hpp"

#include <cmath>
#include <limits>

using namespace velum;
using namespace velum::ibm;
using velum::ibm::testing::test_params;

namespace {

template <int Dim>
fluid::GridSpec<Dim> periodic_box(int n, double len) {
  std::array<int, Dim> cells{};
  Vec<Dim> l{};
  for (int d = 0; d < Dim; ++d) {
    cells[d] = n;
    l[d] = len;
  }
  return fluid::GridSpec<Dim>::box(cells, l);
}

template <int Dim>
mesh::Mesh<Dim> ball(double r, const Vec<Dim>& c, double h) {
  if constexpr (Dim == 2)
    return mesh::circle(static_cast<int>(std::lround(2.0 * M_PI * r / (0.8 * h))), c, r);
  else
    return mesh::icosphere(3, c, r);
}

// A sheared stream with a cross flow, and the centre of the ball the forcing tests put in it.
template <int Dim>
Vec<Dim> sheared_ball(fluid::NavierStokes<Dim>& ns) {
  ns.set_initial([](const Vec<Dim>& x) {
    Vec<Dim> u;
    u[0] = 1.0 + 0.3 * std::sin(2.0 * M_PI * x[1]);
    u[1] = 0.2 * std::cos(2.0 * M_PI * x[0]);
    return u;
  });
  Vec<Dim> c;
  for (int d = 0; d < Dim; ++d) c[d] = 0.47;
  return c;
}

// Σ_j f_j h^D over a component's unknowns.
template <int Dim>
double grid_sum(fluid::NavierStokes<Dim>& ns, int c) {
  const double* f = ns.force(c).data();
  double hd = 1.0;
  for (int d = 0; d < Dim; ++d) hd *= ns.grid().spacing[d];
  return fluid::sum_over_box(ns.layout(), ns.unknowns(c),
                             [&](std::ptrdiff_t i, const std::array<int, Dim>&) { return f[i]; }) *
         hd;
}

} // namespace

template <class T>
class Forcing : public ::testing::Test {};
using Dims = ::testing::Types<std::integral_constant<int, 2>, std::integral_constant<int, 3>>;
TYPED_TEST_SUITE(Forcing, Dims);

TYPED_TEST(Forcing, SpreadForceIntegratesToMarkerForce) {
  constexpr int Dim = TypeParam::value;
  const int n = Dim == 2 ? 32 : 16;
  auto grid = periodic_box<Dim>(n, 1.0);
  if constexpr (Dim == 3) { // one wall-bounded axis: its kernel rows stay inside the unknowns
    grid.face(1, 0).type = fluid::BcType::wall;
    grid.face(1, 1).type = fluid::BcType::wall;
  }
  const double h = 1.0 / n;
  for (int mdf : {0, 3}) {
    fluid::NavierStokes<Dim> ns(grid, test_params(0.01, 0.01));
    const Vec<Dim> c = sheared_ball(ns);
    Markers<Dim> m;
    m.add_body("ball", ball<Dim>(0.2, c, h), h);
    for (auto& v : m.velocity) v[0] = 0.1; // a target the flow does not have
    DirectForcing<Dim> forcing(ns, ForcingParams{.kernel = Kernel::roma3, .mdf_iterations = mdf});
    ns.predict();
    forcing.apply(m);
    for (int cc = 0; cc < Dim; ++cc) {
      double marker_sum = 0.0, scale = 0.0;
      for (int l = 0; l < m.size(); ++l) {
        const auto L = static_cast<std::size_t>(l);
        marker_sum += forcing.marker_forces()[L][cc] * m.volume[L];
        scale += std::abs(forcing.marker_forces()[L][cc] * m.volume[L]);
      }
      // method.md (I.9): Σ_j f_j h^D = Σ_l F_l ΔV_l to round-off.
      EXPECT_NEAR(grid_sum(ns, cc), marker_sum, 1e-13 * scale) << "component " << cc;
    }
    // The load is −ρ Σ F ΔV (I.11).
    const auto load = forcing.load(m, 0, c);
    double fx = 0.0;
    for (int l = 0; l < m.size(); ++l)
      fx -= ns.params().density * forcing.marker_forces()[static_cast<std::size_t>(l)][0] *
            m.volume[static_cast<std::size_t>(l)];
    EXPECT_NEAR(load.force[0], fx, 1e-12 * std::abs(fx));
    ns.solve_viscous();
    ns.project();
    ns.finish_step();
  }
}

TYPED_TEST(Forcing, BodyMovingWithUniformStreamNeedsNoForce) {
  constexpr int Dim = TypeParam::value;
  const int n = Dim == 2 ? 32 : 16;
  const double h = 1.0 / n;
  fluid::NavierStokes<Dim> ns(periodic_box<Dim>(n, 1.0), test_params(0.01, 0.01));
  Vec<Dim> U;
  U[0] = 0.7;
  U[1] = -0.2;
  ns.set_initial([U](const Vec<Dim>&) { return U; });
  Vec<Dim> c;
  for (int d = 0; d < Dim; ++d) c[d] = 0.5;
  RigidMotion<Dim> motion;
  motion.type = MotionType::translating;
  motion.velocity = U;
  std::vector<RigidBody<Dim>> bodies{RigidBody<Dim>("ball", ball<Dim>(0.2, c, h), c, motion)};
  Markers<Dim> m;
  bodies[0].add_markers(m, h);
  DirectForcing<Dim> forcing(ns, {});
  for (int s = 0; s < 5; ++s) {
    const auto loads = step_with_bodies(ns, forcing, m, bodies);
    double fmax = 0.0;
    for (const auto& f : forcing.marker_forces()) fmax = std::max(fmax, norm(f));
    EXPECT_LT(fmax, 1e-10); // constant fields interpolate exactly
    EXPECT_LT(norm(loads[0].force), 1e-10);
  }
}

namespace {
// Fixed cylinder (D/h = 16) in a periodic stream, 30 steps after an impulsive start with the
// given forcing: the forcing's statistics of the last step and the slip measured on u^{n+1}
// after the projection, max_l |I u − U_l| (U = 1).
struct CylinderSlip {
  ForcingStats stats;
  double after_step = 0;
};
CylinderSlip cylinder_slip(const ForcingParams& fp, int steps = 30) {
  const int n = 64;
  const double len = 4.0, h = len / n;
  fluid::NavierStokes<2> ns(periodic_box<2>(n, len), test_params(0.02, 0.25 * h));
  ns.set_initial([](const Vec2&) { return Vec2{{1.0, 0.0}}; });
  std::vector<RigidBody<2>> bodies{RigidBody<2>("cylinder", mesh::circle(56, Vec2{{1.5, 2.0}}, 0.5),
                                                Vec2{{1.5, 2.0}}, RigidMotion<2>{})};
  Markers<2> m;
  bodies[0].add_markers(m, h);
  DirectForcing<2> forcing(ns, fp);
  for (int s = 0; s < steps; ++s) step_with_bodies(ns, forcing, m, bodies);
  CylinderSlip r{forcing.stats(), 0.0};
  const auto u = forcing.interpolate_velocity(m.position);
  for (std::size_t l = 0; l < u.size(); ++l)
    r.after_step = std::max(r.after_step, norm(u[l] - m.velocity[l]));
  return r;
}
} // namespace

TEST(Forcing, MultiDirectForcingReducesSlip) {
  // Slip before forcing, predicted after the forcing passes, and measured after the step,
  // without and with MDF.
  double slip_after[2] = {0, 0}, slip_forced[2] = {0, 0};
  const int mdf[2] = {0, 4};
  for (int k = 0; k < 2; ++k) {
    const auto r = cylinder_slip(ForcingParams{Kernel::roma3, mdf[k], true});
    slip_forced[k] = r.stats.slip_forced;
    slip_after[k] = r.after_step;
    std::cout << "MDF " << mdf[k] << ": slip before forcing " << r.stats.slip_predictor
              << ", predicted after forcing " << slip_forced[k] << ", after the step "
              << slip_after[k] << " (U = 1)\n";
  }
  EXPECT_LT(slip_forced[1], 0.2 * slip_forced[0]);
  EXPECT_LT(slip_after[1], slip_after[0]);
}

TYPED_TEST(Forcing, FeedbackLawIntegratesTheSlipOfU_n) {
  // (I.18) on a fluid at rest: every marker sees the slip e = U − I u^n = U on the first step, so
  // E = U dt and F = α U dt + β U exactly; the spread force carries Σ F ΔV (I.9), and the load
  // is its opposite (I.11). On the second step the integral has grown by the new slip times dt.
  constexpr int Dim = TypeParam::value;
  const int n = Dim == 2 ? 32 : 16;
  const double h = 1.0 / n, dt = 0.01, alpha = 300.0, beta = 7.0;
  fluid::NavierStokes<Dim> ns(periodic_box<Dim>(n, 1.0), test_params(0.01, dt));
  ns.set_initial([](const Vec<Dim>&) { return Vec<Dim>{}; });
  Vec<Dim> c;
  for (int d = 0; d < Dim; ++d) c[d] = 0.5;
  Markers<Dim> m;
  m.add_body("ball", ball<Dim>(0.2, c, h), h);
  Vec<Dim> U{};
  U[1] = 0.4;
  for (auto& v : m.velocity) v = U;
  ForcingParams fp;
  fp.method = ForcingMethod::feedback;
  fp.feedback_alpha = alpha;
  fp.feedback_beta = beta;
  DirectForcing<Dim> forcing(ns, fp);
  EXPECT_TRUE(forcing.feedback_integral().empty());
  ns.predict();
  forcing.apply(m);
  double fy = 0.0;
  for (int l = 0; l < m.size(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    EXPECT_NEAR(forcing.feedback_integral()[L][1], U[1] * dt, 1e-15);
    EXPECT_NEAR(forcing.marker_forces()[L][0], 0.0, 1e-15);
    EXPECT_NEAR(forcing.marker_forces()[L][1], alpha * U[1] * dt + beta * U[1], 1e-13);
    fy += forcing.marker_forces()[L][1] * m.volume[L];
  }
  EXPECT_NEAR(grid_sum(ns, 1), fy, 1e-13 * std::abs(fy));
  const double load = -ns.params().density * fy;
  EXPECT_NEAR(forcing.load(m, 0, c).force[1], load, 1e-12 * std::abs(load));
  EXPECT_NEAR(forcing.stats().slip_predictor, U[1], 1e-15);
  // A second apply() in the same step forces again from the integral the step began with.
  const std::vector<Vec<Dim>> first(forcing.marker_forces().begin(), forcing.marker_forces().end());
  forcing.apply(m);
  for (int l = 0; l < m.size(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    EXPECT_EQ(forcing.feedback_integral()[L][1], U[1] * dt);
    EXPECT_EQ(forcing.marker_forces()[L][1], first[L][1]);
  }
  ns.solve_viscous();
  ns.project();
  ns.finish_step();
  // Second step: e = U − I u^1 (the fluid now moves with the body, e < U), E = U dt + e dt.
  const auto u1 = forcing.interpolate_velocity(m.position);
  ns.predict();
  forcing.apply(m);
  for (int l = 0; l < m.size(); ++l) {
    const auto L = static_cast<std::size_t>(l);
    const double e = U[1] - u1[L][1];
    EXPECT_GT(u1[L][1], 0.0);
    EXPECT_NEAR(forcing.feedback_integral()[L][1], (U[1] + e) * dt, 1e-14);
    EXPECT_NEAR(forcing.marker_forces()[L][1], alpha * (U[1] + e) * dt + beta * e, 1e-12);
  }
}

TEST(Forcing, FeedbackForcingLeavesASlipThatFallsWithTheGainsUpToItsStabilityLimit) {
  // The feedback law (I.18) is a spring and a damper pulling the fluid at each marker towards its
  // target. Once the start-up has passed (120 steps, t = 1.9 D/U) its slip falls as the gains
  // grow, until the explicit law passes its limit (I.19), λΔt (αΔt + 2β) < 4 (λ ≈ ½, this ring's
  // smooth mode, method.md (I.10)), beyond which that smooth mode grows until the run stops.
  // Cylinder test of MultiDirectForcingReducesSlip (Δt = h/4).
  auto feedback = [](double alpha, double beta, int steps) {
    ForcingParams fp;
    fp.method = ForcingMethod::feedback;
    fp.feedback_alpha = alpha;
    fp.feedback_beta = beta;
    return cylinder_slip(fp, steps).after_step;
  };
  // λΔt (αΔt + 2β) with λ = ½: 1.9, 2.0, 2.4 and (last) 4.4.
  const double weak = feedback(200.0, 120.0, 120), mid = feedback(1000.0, 120.0, 120);
  const double strong = feedback(4000.0, 120.0, 120);
  double unstable = 0.0;
  try {
    unstable = feedback(4000.0, 250.0, 240);
  } catch (const Error& e) { // the blow-up or CFL guard of the fluid
    std::cout << "(4000, 250): " << e.what() << "\n";
    unstable = std::numeric_limits<double>::infinity();
  }
  std::cout << "slip after 120 steps: feedback (alpha, beta) = (200, 120) " << weak
            << ", (1000, 120) " << mid << ", (4000, 120) " << strong
            << "; (4000, 250) after 240 steps " << unstable << " (U = 1)\n";
  EXPECT_LT(mid, 0.2 * weak);
  EXPECT_LT(strong, 0.5 * mid);
  EXPECT_GT(unstable, 10.0 * strong);
}

TEST(Forcing, MarkerOutsideTheDomainNamesBodyMarkerAndTime) {
  auto grid = periodic_box<2>(32, 1.0);
  grid.face(0, 0).type = fluid::BcType::wall;
  grid.face(0, 1).type = fluid::BcType::wall;
  fluid::NavierStokes<2> ns(grid, test_params(0.01, 0.0005));
  ns.set_initial([](const Vec2&) { return Vec2{}; });
  RigidMotion<2> motion;
  motion.type = MotionType::translating;
  motion.velocity = Vec2{{15.0, 0.0}}; // along the plate: its last marker (x = 0.785) leaves
                                       // through x+ after t = 0.0143
  std::vector<RigidBody<2>> bodies{RigidBody<2>(
      "plate", mesh::line(11, Vec2{{0.5, 0.5}}, Vec2{{0.8, 0.5}}), Vec2{{0.65, 0.5}}, motion)};
  Markers<2> m;
  bodies[0].add_markers(m, 1.0 / 32);
  DirectForcing<2> forcing(ns, {});
  try {
    for (int s = 0; s < 60; ++s) step_with_bodies(ns, forcing, m, bodies);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("marker 9 of membrane or body 'plate'"), std::string::npos) << w;
    EXPECT_NE(w.find("along x"), std::string::npos) << w;
    EXPECT_NE(w.find("t = 0.0145 s"), std::string::npos) << w;
  }
}

TEST(Forcing, SetUpErrors) {
  auto p = test_params(0.01, 0.01);
  p.store_predictor = false;
  fluid::NavierStokes<2> a(periodic_box<2>(16, 1.0), p);
  EXPECT_THROW(DirectForcing<2>(a, {}), Error);
  auto g = periodic_box<2>(16, 1.0);
  g.spacing[1] = 0.5 / 16;
  fluid::NavierStokes<2> b(g, test_params(0.01, 0.01));
  try {
    DirectForcing<2> f(b, {});
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("equal grid spacing"), std::string::npos) << e.what();
  }
  fluid::NavierStokes<2> c(periodic_box<2>(16, 1.0), test_params(0.01, 0.01));
  EXPECT_THROW(DirectForcing<2>(c, ForcingParams{.kernel = Kernel::roma3, .mdf_iterations = -1}),
               Error);
  // Feedback forcing: gains >= 0, not both zero; the predictor stage; no MDF passes. It reads
  // u^n, so it needs no stored predictor.
  auto q = test_params(0.01, 0.01);
  q.store_predictor = false;
  fluid::NavierStokes<2> d(periodic_box<2>(16, 1.0), q);
  ForcingParams fb;
  fb.method = ForcingMethod::feedback;
  fb.feedback_alpha = 10.0;
  fb.feedback_beta = 1.0;
  EXPECT_NO_THROW(DirectForcing<2>(d, fb));
  auto fails = [&](const ForcingParams& bad, const std::string& what) {
    try {
      DirectForcing<2> f(d, bad);
      ADD_FAILURE() << "no error for " << what;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  ForcingParams undamped = fb;
  undamped.feedback_beta = 0.0;
  fails(undamped, "beta > 0");
  ForcingParams negative = fb;
  negative.feedback_alpha = -1.0;
  fails(negative, "expected alpha >= 0");
  ForcingParams late = fb;
  late.stage = ForcingStage::after_viscous;
  fails(late, "needs stage = predictor");
  ForcingParams passes = fb;
  passes.mdf_iterations = 2;
  fails(passes, "belong to direct forcing");
  EXPECT_EQ(forcing_method_from_name("feedback"), ForcingMethod::feedback);
  EXPECT_THROW(forcing_method_from_name("penalty"), Error);
}

TEST(Forcing, ColouredSpreadingMatchesSerialSpreadOnAnyThreadCount) {
  // The slab colouring (method.md §Forcing sequence) must give the serial spread S F to
  // round-off, and the same bits for 1 and 2 threads. 3000 random markers (above the parallel
  // threshold) in a 32^3 box, periodic in x, y and wall-bounded in z (8 slabs along z).
  auto grid = periodic_box<3>(32, 1.0);
  grid.face(2, 0).type = fluid::BcType::wall;
  grid.face(2, 1).type = fluid::BcType::wall;
  const double h = 1.0 / 32;
  std::vector<Vec3> x(3000);
  std::vector<double> dv(x.size(), h * h * h);
  unsigned state = 12345u;
  auto rnd = [&state] {
    state = state * 1664525u + 1013904223u;
    return static_cast<double>(state >> 8) / 16777216.0;
  };
  for (auto& p : x) p = Vec3{{rnd(), rnd(), 3.0 * h + (1.0 - 6.0 * h) * rnd()}};
  std::array<std::vector<double>, 2> fields;
  for (int threads : {1, 2}) {
#ifdef _OPENMP
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
#endif
    fluid::NavierStokes<3> ns(grid, test_params(0.01, 0.01));
    ns.set_initial([](const Vec3& p) { return Vec3{{std::sin(6.0 * p[1]), 0.3, 0.0}}; });
    Markers<3> m;
    m.add_body("cloud", x, dv);
    DirectForcing<3> forcing(ns, {});
    ns.predict();
    forcing.apply(m);
#ifdef _OPENMP
    omp_set_num_threads(before);
#endif
    // Reference: the standalone serial spread of the same marker forces into a zero field.
    double worst = 0.0, scale = 0.0;
    for (int c = 0; c < 3; ++c) {
      fluid::Field<3> ref(ns.layout());
      ref.fill(0.0);
      std::vector<double> fc(x.size());
      for (std::size_t l = 0; l < x.size(); ++l) fc[l] = forcing.marker_forces()[l][c];
      spread<3>(Kernel::roma3, forcing.sample_layout(c, ref.data()), x, fc, dv);
      const double* got = ns.force(c).data();
      for (std::size_t i = 0; i < ns.layout().total; ++i) {
        worst = std::max(worst, std::abs(got[i] - ref.data()[i]));
        scale = std::max(scale, std::abs(ref.data()[i]));
      }
      if (c == 0)
        fields[static_cast<std::size_t>(threads - 1)].assign(got, got + ns.layout().total);
    }
    EXPECT_LT(worst, 1e-13 * scale) << threads << " threads";
  }
  EXPECT_EQ(fields[0], fields[1]); // bitwise: the summation order does not depend on threads
}

TYPED_TEST(Forcing, AfterViscousStageAddsExactlyTheMarkerMomentum) {
  // method.md (I.7b): with the forcing found after the viscous solve, u* += dt S F, so in a
  // periodic box (every other term conserves momentum) the fluid momentum changes over the step
  // by exactly dt Σ_l F_l ΔV_l, and the velocity interpolated before the projection is the one
  // the forcing predicted (the last MDF evaluation).
  constexpr int Dim = TypeParam::value;
  const int n = Dim == 2 ? 32 : 16;
  const double h = 1.0 / n, dt = 0.01;
  fluid::NavierStokes<Dim> ns(periodic_box<Dim>(n, 1.0), test_params(0.01, dt));
  const Vec<Dim> c = sheared_ball(ns);
  Markers<Dim> m;
  m.add_body("ball", ball<Dim>(0.2, c, h), h);
  for (auto& v : m.velocity) v[0] = 0.1;
  ForcingParams fp{.kernel = Kernel::roma3, .mdf_iterations = 2, .measure_slip = true};
  fp.stage = ForcingStage::after_viscous;
  DirectForcing<Dim> forcing(ns, fp);
  auto momentum = [&](int cc) {
    const double* u = ns.u(cc).data();
    return fluid::sum_over_box(
               ns.layout(), ns.unknowns(cc),
               [&](std::ptrdiff_t i, const std::array<int, Dim>&) { return u[i]; }) *
           std::pow(h, Dim);
  };
  for (int s = 0; s < 3; ++s) {
    Vec<Dim> before;
    for (int cc = 0; cc < Dim; ++cc) before[cc] = momentum(cc);
    ns.predict();
    forcing.force_and_solve_viscous(m);
    // Before the projection: I u* − U is the slip the last MDF evaluation predicted.
    double slip = 0.0;
    const auto u = forcing.interpolate_velocity(m.position);
    for (std::size_t l = 0; l < u.size(); ++l) slip = std::max(slip, norm(u[l] - m.velocity[l]));
    EXPECT_NEAR(slip, forcing.stats().slip_forced, 1e-12);
    ns.project();
    ns.finish_step();
    for (int cc = 0; cc < Dim; ++cc) {
      double impulse = 0.0, scale = 0.0;
      for (std::size_t l = 0; l < m.position.size(); ++l) {
        impulse += dt * forcing.marker_forces()[l][cc] * m.volume[l];
        scale += std::abs(dt * forcing.marker_forces()[l][cc] * m.volume[l]);
      }
      EXPECT_NEAR(momentum(cc) - before[cc], impulse, 1e-12 * (scale + 1.0))
          << "step " << s << " component " << cc;
    }
  }
}

TEST(Forcing, AfterViscousStageLeavesLessSlipAfterTheStep) {
  // The viscous solve after an Uhlmann forcing smooths the forced velocity near the markers; found
  // after that solve (I.7b), the forcing leaves only the projection's error. Same cylinder as
  // MultiDirectForcingReducesSlip, MDF 4, ω 1.8, both stages.
  double slip_after[2] = {0, 0};
  const ForcingStage stage[2] = {ForcingStage::predictor, ForcingStage::after_viscous};
  for (int k = 0; k < 2; ++k) {
    ForcingParams fp{.kernel = Kernel::roma3, .mdf_iterations = 4};
    fp.mdf_relaxation = 1.8;
    fp.stage = stage[k];
    slip_after[k] = cylinder_slip(fp).after_step;
    std::cout << (k == 0 ? "predictor" : "after_viscous") << " stage: slip after the step "
              << slip_after[k] << " (U = 1)\n";
  }
  EXPECT_LT(slip_after[1], slip_after[0]);
}
