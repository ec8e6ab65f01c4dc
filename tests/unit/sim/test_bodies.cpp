// Rigid bodies declared in the case file ([[body]]): the simulation runs the same step sequence
// as ibm::step_with_bodies (method.md §Forcing sequence) and reports per-body loads in probes.
#include "velum/config/load.hpp"
#include "velum/core/error.hpp"
#include "velum/fluid/fluid_schema.hpp"
#include "velum/ibm/rigid_body.hpp"
#include "velum/io/mesh_io.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"

#include "run_test_util.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <gtest/gtest.h>
#include <numeric>
#include <string>

using namespace velum;

namespace {
constexpr const char* kOscillating =
    "{ kind = \"oscillating\", direction = [1.0, 0.0], amplitude = "
    "0.8, frequency = 0.2, phase = 0.5 }";

// The oscillating cylinder of test::rigid_body_case(kOscillating) built by hand on its own fluid
// (the case's [fluid] table), stepped with ibm::step_with_bodies beside the case's simulation.
struct HandBuiltCylinder {
  explicit HandBuiltCylinder(const config::Node& fl)
      : ns(fluid::grid_from_config<2>(fl), params(fl)),
        forcing(ns, sim::forcing_params_from_config(fl)) {
    ns.set_initial([](const Vec2&) { return Vec2{}; });
    ibm::RigidMotion<2> m;
    m.type = ibm::MotionType::oscillating;
    m.direction = Vec2{{1.0, 0.0}};
    m.amplitude = 0.8;
    m.frequency = 0.2;
    m.phase = 0.5;
    bodies.emplace_back("cyl", mesh::circle(35, Vec2{}, 0.5), Vec2{}, m);
    bodies[0].add_markers(markers, 0.1, ibm::MarkerPlacement::cell_centres, 0.3);
  }
  static fluid::FluidParams params(const config::Node& fl) {
    fluid::FluidParams fp = fluid::fluid_params_from_config<2>(fl);
    fp.dt = 0.01;
    fp.store_predictor = true;
    return fp;
  }
  std::vector<ibm::BodyLoad<2>> step() {
    return ibm::step_with_bodies(ns, forcing, markers, bodies);
  }

  fluid::NavierStokes<2> ns;
  ibm::DirectForcing<2> forcing;
  std::vector<ibm::RigidBody<2>> bodies;
  ibm::Markers<2> markers;
};
} // namespace

TEST(Bodies, CaseFileBodyRunsTheIbmStepSequence) {
  // An oscillating cylinder (the internal-fluid term (I.12) is active) from the case file, against
  // the same body built by hand and stepped with ibm::step_with_bodies on the same fluid.
  const auto c =
      config::load_string(sim::case_schema(), test::rigid_body_case(kOscillating), "oscillating");
  sim::Simulation<2> s(c, ".");
  ASSERT_EQ(s.bodies().size(), 1u);

  HandBuiltCylinder h(c["fluid"]);
  double fmax = 0.0;
  for (int k = 0; k < 12; ++k) {
    const auto ref = h.step();
    s.step(1.0);
    const auto& got = s.body_loads()[0];
    fmax = std::max(fmax, norm(ref[0].force));
    for (int d = 0; d < 2; ++d)
      EXPECT_NEAR(got.force[d], ref[0].force[d], 1e-10 * (1.0 + std::abs(ref[0].force[d])))
          << "step " << k;
    EXPECT_NEAR(got.moment[2], ref[0].moment[2], 1e-10) << "step " << k;
  }
  EXPECT_GT(fmax, 0.1); // the body accelerates the fluid: a load to compare
  EXPECT_NEAR(s.time(), h.ns.time(), 1e-12);
}

TEST(Bodies, RotatingCylinderProbesARetardingMomentAndNoNetForce) {
  const auto c = config::load_string(
      sim::case_schema(),
      test::rigid_body_case("{ kind = \"rotating\", angular_velocity = [2.0] }"), "rot");
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("bodies_rotating"));
  const auto& col = s.columns();
  ASSERT_EQ(col.size(), 6u); // time, force x/y, moment z, position x/y
  EXPECT_EQ(col[1], "cyl.hydro_force.x");
  EXPECT_EQ(col[3], "cyl.hydro_moment.z");
  EXPECT_EQ(col[4], "cyl.position.x");
  const auto& h = s.history();
  const std::size_t last = h[0].size() - 1;
  EXPECT_NEAR(h[0][last], 0.4, 1e-12);
  // The fluid resists the spin: M_z < 0; at least the steady unbounded-fluid value
  // 4π μ ω a² (the impulsive start shears a thinner layer, so the moment is larger).
  const double m_steady = 4.0 * M_PI * 0.01 * 2.0 * 0.25;
  EXPECT_LT(h[3][last], -m_steady) << h[3][last];
  // By symmetry no net force (up to the markers' discrete placement on the grid).
  EXPECT_LT(std::hypot(h[1][last], h[2][last]), 0.05 * std::abs(h[3][last]) / 0.5);
  // The centre of a rotating body stays put.
  EXPECT_NEAR(h[4][last], 0.0, 1e-12);
  EXPECT_NEAR(h[5][last], 0.0, 1e-12);
}

TEST(Bodies, TranslatingBodyPositionProbeFollowsTheMotion) {
  const auto c = config::load_string(
      sim::case_schema(),
      test::rigid_body_case("{ kind = \"translating\", velocity = [0.5, -0.25] }"), "tr");
  sim::Simulation<2> s(c, ".");
  const auto out = test::temp_dir("bodies_translating");
  s.run(out);
  const auto& h = s.history();
  for (std::size_t k = 0; k < h[0].size(); ++k) {
    EXPECT_NEAR(h[4][k], 0.5 * h[0][k], 1e-12);
    EXPECT_NEAR(h[5][k], -0.25 * h[0][k], 1e-12);
  }
  // The body's series: the mesh moved with the body (output every 0.1 s: the last is t = 0.4).
  ASSERT_TRUE(std::filesystem::exists(out / "cyl.pvd"));
  const auto last = io::read_mesh<2>(out / "cyl_00004.vtu");
  Vec2 mean{};
  for (const auto& x : last.points) mean += x;
  mean /= static_cast<double>(last.points.size());
  EXPECT_NEAR(mean[0], 0.2, 1e-9);
  EXPECT_NEAR(mean[1], -0.1, 1e-9);
  // Drag opposes the motion.
  EXPECT_LT(h[1].back(), 0.0);
  EXPECT_GT(h[2].back(), 0.0);
}

// [fluid.fft] reaches the solvers' planner options: measure with the default cache unless the
// case asks for fixed (estimate) plans, which the coupled validations use so that their digits
// repeat on every machine (docs/validation.md).
TEST(Bodies, FeedbackForcingKeysReachTheForcingParameters) {
  const std::string base = "dimension = 2\n[run]\nend_time = 0.1\ndt = 0.01\n[fluid]\nnu = 0.01\n"
                           "grid = { cells = [16, 16], length = [1.0, 1.0] }\n";
  const auto d = config::load_string(sim::case_schema(), base, "default");
  ibm::ForcingParams p = sim::forcing_params_from_config(d["fluid"]);
  EXPECT_EQ(p.method, ibm::ForcingMethod::direct);
  EXPECT_EQ(p.feedback_alpha, 0.0);
  EXPECT_EQ(p.feedback_beta, 0.0);
  const auto c = config::load_string(
      sim::case_schema(),
      base + "[fluid.ibm]\nmethod = \"feedback\"\nfeedback_alpha = 9.6e4\nfeedback_beta = 96.0\n",
      "feedback");
  p = sim::forcing_params_from_config(c["fluid"]);
  EXPECT_EQ(p.method, ibm::ForcingMethod::feedback);
  EXPECT_EQ(p.feedback_alpha, 9.6e4);
  EXPECT_EQ(p.feedback_beta, 96.0);
  // A negative gain is refused by the schema, naming the key.
  try {
    (void)config::load_string(sim::case_schema(), base + "[fluid.ibm]\nfeedback_beta = -1.0\n",
                              "negative");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("feedback_beta"), std::string::npos) << e.what();
  }
}

TEST(Bodies, FeedbackForcingSettingsAreCheckedAgainstTheCaseKeys) {
  // A cylinder in the case of rigid_body_case with [fluid.ibm] replaced: each inconsistent
  // setting is named by its key (file, line, key, what was expected), and a consistent one runs.
  auto with_ibm = [](const std::string& ibm) {
    std::string text = test::rigid_body_case("{ kind = \"fixed\" }");
    const std::string mdf = "  mdf_iterations = 2\n";
    text.replace(text.find(mdf), mdf.size(), ibm);
    return config::load_string(sim::case_schema(), text, "cylinder");
  };
  auto error = [&](const std::string& ibm) {
    const auto c = with_ibm(ibm);
    return test::error_of([&] { sim::Simulation<2> s(c, "."); });
  };
  const std::string fb = "  method = \"feedback\"\n  feedback_alpha = 1000.0\n";
  EXPECT_NE(error(fb).find("feedback_beta"), std::string::npos) << error(fb);
  const std::string ok = fb + "  feedback_beta = 100.0\n";
  EXPECT_NE(error(ok + "  mdf_iterations = 2\n").find("mdf_iterations"), std::string::npos);
  EXPECT_NE(error(ok + "  stage = \"after_viscous\"\n").find("stage"), std::string::npos);
  EXPECT_NE(error("  feedback_beta = 100.0\n").find("only with method = \"feedback\""),
            std::string::npos);
  const auto c = with_ibm(ok);
  sim::Simulation<2> s(c, ".");
  for (int k = 0; k < 3; ++k) s.step(0.01);
  EXPECT_TRUE(std::isfinite(s.time()));
}

TEST(Bodies, FftPlanningKeysReachTheFluidParameters) {
  const std::string base = "dimension = 2\n[run]\nend_time = 0.1\ndt = 0.01\n[fluid]\nnu = 0.01\n"
                           "grid = { cells = [16, 16], length = [1.0, 1.0] }\n";
  const auto d = config::load_string(sim::case_schema(), base, "default");
  fluid::FluidParams p = fluid::fluid_params_from_config<2>(d["fluid"]);
  EXPECT_EQ(p.fft.rigor, fluid::FftRigor::measure);
  EXPECT_EQ(p.fft.wisdom_file, "");
  const auto c = config::load_string(
      sim::case_schema(), base + "[fluid.fft]\nrigor = \"estimate\"\nwisdom = \"none\"\n", "fixed");
  p = fluid::fluid_params_from_config<2>(c["fluid"]);
  EXPECT_EQ(p.fft.rigor, fluid::FftRigor::estimate);
  EXPECT_EQ(p.fft.wisdom_file, "none");
  const auto q = config::load_string(sim::case_schema(),
                                     base + "[fluid.fft]\nrigor = \"patient\"\n", "patient");
  EXPECT_EQ(fluid::fluid_params_from_config<2>(q["fluid"]).fft.rigor, fluid::FftRigor::patient);
}

TEST(Bodies, AccelerationAndEnclosedVolumeProbesAreThoseOfTheBody) {
  // The Morison fit of validation/oscillating-cylinder reads the prescribed acceleration and the
  // enclosed volume (the 35-gon's area) from probes: they are the body's own, sample by sample.
  std::string text = test::rigid_body_case(kOscillating);
  text += "[[probe]]\nname = \"acc\"\nbody = \"cyl\"\nquantity = \"acceleration\"\n"
          "[[probe]]\nname = \"vol\"\nbody = \"cyl\"\nquantity = \"enclosed_volume\"\n";
  const auto c = config::load_string(sim::case_schema(), text, "oscillating");
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("bodies_acceleration"));
  const auto& body = s.bodies()[0].body;
  const auto& t = s.history("time");
  const auto& ax = s.history("acc.x");
  const auto& vol = s.history("vol");
  ASSERT_EQ(ax.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(ax[k], body.acceleration(t[k])[0]);
    EXPECT_EQ(s.history("acc.y")[k], 0.0);
    EXPECT_EQ(vol[k], body.enclosed_volume());
  }
  EXPECT_NEAR(vol[0], 0.5 * 35 * 0.25 * std::sin(2.0 * M_PI / 35), 1e-14); // the polygon's area
  EXPECT_GT(std::abs(ax[5]), 0.1);
}

TEST(Bodies, TheInitialPerturbationIsAGaussianBumpOnTheUniformVelocity) {
  // [fluid.initial_perturbation] (validation/cylinder-re100): u0 + v exp(−|x − c|²/r²).
  const std::string base = "dimension = 2\n[run]\nend_time = 0.1\ndt = 0.01\n[fluid]\nnu = 0.01\n"
                           "initial_velocity = [1.0, 0.0]\n"
                           "grid = { cells = [16, 16], length = [4.0, 4.0] }\n";
  const auto plain = config::load_string(sim::case_schema(), base, "plain");
  const auto u0 = fluid::initial_velocity_from_config<2>(plain["fluid"]);
  EXPECT_EQ(u0(Vec2{{1.5, 0.0}})[0], 1.0);
  EXPECT_EQ(u0(Vec2{{1.5, 0.0}})[1], 0.0);
  const auto c = config::load_string(
      sim::case_schema(),
      base +
          "initial_perturbation = { velocity = [0.0, 0.5], centre = [1.5, 0.0], radius = 2.0 }\n",
      "bump");
  const auto u = fluid::initial_velocity_from_config<2>(c["fluid"]);
  EXPECT_EQ(u(Vec2{{1.5, 0.0}})[1], 0.5);
  EXPECT_EQ(u(Vec2{{3.5, 0.0}})[0], 1.0);
  EXPECT_NEAR(u(Vec2{{3.5, 0.0}})[1], 0.5 * std::exp(-1.0), 1e-15); // one radius away: 1/e
  const auto no_centre = config::load_string(
      sim::case_schema(), base + "initial_perturbation = { velocity = [0.0, 0.5] }\n", "nc");
  const std::string msg =
      test::error_of([&] { (void)fluid::initial_velocity_from_config<2>(no_centre["fluid"]); });
  EXPECT_NE(msg.find("centre"), std::string::npos) << msg;
}

TEST(Bodies, TheSlipProbeIsTheNoSlipResidualAtTheBodysMarkers) {
  // The probe's max and RMS of |u(X_l) − U_l| after each step against the same body stepped by
  // hand and its markers interpolated in the fluid after the step; zero at t = 0.
  const auto c = config::load_string(sim::case_schema(),
                                     test::rigid_body_case(kOscillating) +
                                         "[[probe]]\nname = \"slip\"\nbody = \"cyl\"\n"
                                         "quantity = \"slip\"\n",
                                     "oscillating");
  sim::Simulation<2> s(c, ".");
  s.run(test::temp_dir("bodies_slip"));
  const auto& smax = s.history("slip.max");
  const auto& srms = s.history("slip.rms");
  ASSERT_GT(smax.size(), 12u);
  EXPECT_EQ(smax[0], 0.0);
  EXPECT_EQ(srms[0], 0.0);
  HandBuiltCylinder h(c["fluid"]);
  double seen = 0.0;
  for (std::size_t k = 1; k <= 12; ++k) {
    (void)h.step();
    std::vector<double> e;
    const auto u = h.forcing.interpolate_velocity(h.markers.position);
    for (std::size_t l = 0; l < u.size(); ++l) e.push_back(norm(u[l] - h.markers.velocity[l]));
    const double mx = *std::max_element(e.begin(), e.end());
    const double rms = std::sqrt(std::inner_product(e.begin(), e.end(), e.begin(), 0.0) /
                                 static_cast<double>(e.size()));
    EXPECT_NEAR(smax[k], mx, 1e-10) << "step " << k;
    EXPECT_NEAR(srms[k], rms, 1e-10) << "step " << k;
    seen = std::max(seen, mx);
  }
  EXPECT_GT(seen, 1e-3); // a moving body leaves a residual to compare
}
