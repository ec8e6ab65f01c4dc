// The exact solutions of fluid/exact_solutions.hpp against the equations they solve, and the
// errors of fluid/solution_error.hpp on states whose deviation from them is known.
#include "test_common.hpp"
#include "velum/core/error.hpp"
#include "velum/fluid/exact_solutions.hpp"
#include "velum/fluid/solution_error.hpp"

#include <cmath>
#include <numbers>

using namespace velum;
using namespace velum::fluid;
using velum::fluid::testing::test_params;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr auto kTG = DecayingField::taylor_green;
} // namespace

TEST(ExactSolutions, TheTaylorGreenVortexDecaysAtTwoNu) {
  const Vec<2> x{{0.3, 1.1}};
  const double nu = 0.1, U = 2.0, t = 1.5;
  const Vec<2> u0 = decaying_velocity<2>(kTG, x, 0.0, nu, U);
  EXPECT_DOUBLE_EQ(u0[0], U * std::sin(0.3) * std::cos(1.1));
  EXPECT_DOUBLE_EQ(u0[1], -U * std::cos(0.3) * std::sin(1.1));
  const Vec<2> u1 = decaying_velocity<2>(kTG, x, t, nu, U);
  EXPECT_NEAR(u1[0] / u0[0], std::exp(-2 * nu * t), 1e-15);
  EXPECT_NEAR(u1[1] / u0[1], std::exp(-2 * nu * t), 1e-15);
  EXPECT_NEAR(decaying_pressure<2>(kTG, x, t, nu, U),
              0.25 * U * U * (std::cos(0.6) + std::cos(2.2)) * std::exp(-4 * nu * t), 1e-14);
}

TEST(ExactSolutions, TheAbcFlowIsBeltramiWithPressureMinusHalfUSquared) {
  const double nu = 0.5, U = 0.05, t = 0.4, f = U * std::exp(-nu * t);
  const Vec<3> o = decaying_velocity<3>(DecayingField::abc, Vec<3>{}, t, nu, U);
  for (int d = 0; d < 3; ++d) EXPECT_DOUBLE_EQ(o[d], f); // sin 0 + cos 0 on every axis
  EXPECT_DOUBLE_EQ(decaying_pressure<3>(DecayingField::abc, Vec<3>{}, t, nu, U), -1.5 * f * f);
  // curl u = u (k = 1): at x = (0.2, 0.7, 1.3), by central differences.
  const Vec<3> x{{0.2, 0.7, 1.3}};
  const double e = 1e-5;
  auto u = [&](Vec<3> y, int c, int d, double s) {
    y[d] += s;
    return decaying_velocity<3>(DecayingField::abc, y, t, nu, U)[c];
  };
  auto du = [&](int c, int d) { return (u(x, c, d, e) - u(x, c, d, -e)) / (2 * e); };
  const Vec<3> curl{{du(2, 1) - du(1, 2), du(0, 2) - du(2, 0), du(1, 0) - du(0, 1)}};
  const Vec<3> ux = decaying_velocity<3>(DecayingField::abc, x, t, nu, U);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(curl[d], ux[d], 1e-10);
  EXPECT_THROW((void)decaying_velocity<2>(DecayingField::abc, Vec<2>{}, 0, nu, U), Error);
  EXPECT_THROW((void)decaying_velocity<3>(kTG, Vec<3>{}, 0, nu, U), Error);
}

TEST(ExactSolutions, TheSemiDiscreteFactorIsTheDiscreteLaplaciansEigenvalue) {
  // (sin(x + h) − 2 sin x + sin(x − h)) / h² = −κ sin x (F.27).
  for (const double h : {2 * kPi / 8, 2 * kPi / 64, 1e-3}) {
    const double x = 0.9;
    const double lap = (std::sin(x + h) - 2 * std::sin(x) + std::sin(x - h)) / (h * h);
    EXPECT_NEAR(lap, -semi_discrete_factor(h) * std::sin(x), 1e-9) << h;
  }
  EXPECT_DOUBLE_EQ(semi_discrete_factor(kPi), 4 / (kPi * kPi));
  EXPECT_NEAR(semi_discrete_factor(1e-4), 1.0, 1e-9);
}

TEST(ExactSolutions, ThePoiseuilleProfileSolvesTheDiscreteChannel) {
  // Interior: ν (u_{j+1} − 2 u_j + u_{j−1}) / h² + g = 0 with a = g/(2ν) (F.28); at the wall the
  // ghost mirrors the first point, u(−h/2) = −u(h/2) (F.14).
  const double nu = 0.7, g = 3.0, a = g / (2 * nu), H = 1.3, h = H / 16;
  for (int j = 1; j < 15; ++j) {
    const double y = (j + 0.5) * h;
    auto u = [&](double yy) { return poiseuille_profile(yy, a, H, h); };
    EXPECT_NEAR(nu * (u(y + h) - 2 * u(y) + u(y - h)) / (h * h) + g, 0.0, 1e-11) << j;
  }
  EXPECT_NEAR(poiseuille_profile(-0.5 * h, a, H, h), -poiseuille_profile(0.5 * h, a, H, h), 1e-15);
  EXPECT_NEAR(poiseuille_profile(H + 0.5 * h, a, H, h), -poiseuille_profile(H - 0.5 * h, a, H, h),
              1e-15);
}

TEST(SolutionError, ErrorsOfAShiftedTaylorGreenField) {
  // u = exact + (c, 0), p = exact + 5: the velocity error is c on every x face (RMS over both
  // components' equal counts: c/√2); the pressure's constant offset is removed with its mean.
  GridSpec<2> g = GridSpec<2>::box({16, 16}, {{2 * kPi, 2 * kPi}});
  NavierStokes<2> ns(g, test_params(0.1, 0.01));
  const double c = 1e-3;
  ns.set_initial(
      [&](const Vec<2>& x) {
        Vec<2> u = decaying_velocity<2>(kTG, x, 0.0, 0.1, 1.0);
        u[0] += c;
        return u;
      },
      [&](const Vec<2>& x) { return decaying_pressure<2>(kTG, x, 0.0, 0.1, 1.0) + 5.0; }, 0.0,
      false);
  const FieldError e = field_error<2>(
      ns, [](const Vec<2>& x) { return decaying_velocity<2>(kTG, x, 0.0, 0.1, 1.0); },
      [](const Vec<2>& x) { return decaying_pressure<2>(kTG, x, 0.0, 0.1, 1.0); });
  EXPECT_NEAR(e.u_max, c, 1e-15);
  EXPECT_NEAR(e.u_l2, c / std::sqrt(2.0), 1e-15);
  EXPECT_LT(e.p_l2, 1e-14);
  EXPECT_LT(e.p_max, 1e-14);
}

TEST(SolutionError, ChannelErrorsOfAShiftedProfile) {
  // The channel profile plus c along x and a cross flow w inside: u_max = offset = c, cross w (the
  // wall faces hold v = 0), a uniform pressure: |∂p/∂x + G| = G.
  GridSpec<2> g = GridSpec<2>::box({4, 16}, {{0.25, 1.0}});
  g.face(1, 0).type = g.face(1, 1).type = BcType::wall;
  NavierStokes<2> ns(g, test_params(1.0, 0.01));
  const double a = 4.0, h = 1.0 / 16, c = 2e-3, w = 0.25;
  ns.set_initial(
      [&](const Vec<2>& x) {
        return Vec<2>{{poiseuille_profile(x[1], a, 1.0, h) + c, w}};
      },
      [](const Vec<2>&) { return 1.0; }, 0.0, false);
  const ChannelError e = channel_error<2>(ns, a, 3.0);
  EXPECT_NEAR(e.u_max, c, 1e-15);
  EXPECT_NEAR(e.offset, c, 1e-15);
  EXPECT_DOUBLE_EQ(e.cross_max, w);
  EXPECT_DOUBLE_EQ(e.dpdx_max, 3.0);
}
