#include "velum/fluid/exact_solutions.hpp"

#include "velum/core/error.hpp"

#include <cmath>

namespace velum::fluid {

namespace {
// The expressions of the fields, in the order of operations the verification has always used
// (its error ratios are compared to the last digit).
Vec<2> taylor_green(const Vec<2>& x, double t, double nu, double amp) {
  const double f = amp * std::exp(-2.0 * nu * t);
  return Vec<2>{{std::sin(x[0]) * std::cos(x[1]) * f, -std::cos(x[0]) * std::sin(x[1]) * f}};
}
Vec<3> abc(const Vec<3>& x, double t, double nu, double amp) {
  const double f = amp * std::exp(-nu * t);
  return Vec<3>{{(std::sin(x[2]) + std::cos(x[1])) * f, (std::sin(x[0]) + std::cos(x[2])) * f,
                 (std::sin(x[1]) + std::cos(x[0])) * f}};
}
} // namespace

template <int Dim>
Vec<Dim> decaying_velocity(DecayingField f, const Vec<Dim>& x, double t, double nu,
                           double amplitude) {
  if constexpr (Dim == 2) {
    VELUM_CHECK(f == DecayingField::taylor_green, "the ABC flow is a 3D field");
    return taylor_green(x, t, nu, amplitude);
  } else {
    VELUM_CHECK(f == DecayingField::abc, "the Taylor-Green vortex is a 2D field");
    return abc(x, t, nu, amplitude);
  }
}

template <int Dim>
double decaying_pressure(DecayingField f, const Vec<Dim>& x, double t, double nu,
                         double amplitude) {
  if constexpr (Dim == 2) {
    VELUM_CHECK(f == DecayingField::taylor_green, "the ABC flow is a 3D field");
    const double g = amplitude * std::exp(-2.0 * nu * t);
    return 0.25 * (std::cos(2 * x[0]) + std::cos(2 * x[1])) * g * g;
  } else {
    // A Beltrami field's Lamb vector ω × u vanishes: p = −|u|²/2 balances u·∇u = ∇(|u|²/2).
    return -0.5 * norm2(decaying_velocity<3>(f, x, t, nu, amplitude));
  }
}

double semi_discrete_factor(double h) {
  return std::pow(std::sin(0.5 * h) / (0.5 * h), 2);
}

double poiseuille_profile(double y, double a, double height, double h) {
  return a * y * (height - y) + a * h * h / 4;
}

template Vec<2> decaying_velocity<2>(DecayingField, const Vec<2>&, double, double, double);
template Vec<3> decaying_velocity<3>(DecayingField, const Vec<3>&, double, double, double);
template double decaying_pressure<2>(DecayingField, const Vec<2>&, double, double, double);
template double decaying_pressure<3>(DecayingField, const Vec<3>&, double, double, double);

} // namespace velum::fluid
