#include "velum/fluid/solution_error.hpp"

#include "velum/fluid/exact_solutions.hpp"

#include <cmath>

namespace velum::fluid {

namespace {

// The RMS velocity error over the unknowns, summed as the verification has always summed it (its
// error ratios are compared to the last digit).
template <int Dim>
double rms_velocity_error(const NavierStokes<Dim>& ns,
                          const typename NavierStokes<Dim>::VelocityFn& exact) {
  double s = 0.0;
  long count = 0;
  for (int c = 0; c < Dim; ++c) {
    const double* a = ns.u(c).data();
    const Box<Dim> b = ns.unknowns(c);
    s += sum_over_box(ns.layout(), b, [&](std::ptrdiff_t idx, const std::array<int, Dim>& I) {
      const double e = a[idx] - exact(ns.position(c, I))[c];
      return e * e;
    });
    count += b.size();
  }
  return std::sqrt(s / static_cast<double>(count));
}

} // namespace

template <int Dim>
FieldError field_error(const NavierStokes<Dim>& ns, const typename NavierStokes<Dim>::VelocityFn& u,
                       const typename NavierStokes<Dim>::ScalarFn& p) {
  FieldError e;
  e.u_l2 = rms_velocity_error<Dim>(ns, u);
  for (int c = 0; c < Dim; ++c) {
    const double* a = ns.u(c).data();
    e.u_max = std::max(
        e.u_max, max_over_box(ns.layout(), ns.points(c), [&](std::ptrdiff_t idx, const auto& I) {
          return std::abs(a[idx] - u(ns.position(c, I))[c]);
        }));
  }
  const Box<Dim> b = ns.points(-1);
  const double* a = ns.p().data();
  const double cnt = static_cast<double>(b.size());
  const double mean_num =
      sum_over_box(ns.layout(), b, [&](std::ptrdiff_t idx, const auto&) { return a[idx]; }) / cnt;
  const double mean_ex =
      sum_over_box(ns.layout(), b,
                   [&](std::ptrdiff_t, const auto& I) { return p(ns.position(-1, I)); }) /
      cnt;
  auto error = [&](std::ptrdiff_t idx, const auto& I) {
    return (a[idx] - mean_num) - (p(ns.position(-1, I)) - mean_ex);
  };
  e.p_l2 = std::sqrt(sum_over_box(ns.layout(), b,
                                  [&](std::ptrdiff_t idx, const auto& I) {
                                    const double d = error(idx, I);
                                    return d * d;
                                  }) /
                     cnt);
  e.p_max = max_over_box(
      ns.layout(), b, [&](std::ptrdiff_t idx, const auto& I) { return std::abs(error(idx, I)); });
  return e;
}

template <int Dim>
ChannelError channel_error(const NavierStokes<Dim>& ns, double a, double pressure_gradient) {
  const GridSpec<Dim>& g = ns.grid();
  const double y0 = g.origin[1], height = g.length()[1], h = g.spacing[1];
  const double* u = ns.u(0).data();
  ChannelError e;
  e.u_max = max_over_box(ns.layout(), ns.points(0), [&](std::ptrdiff_t idx, const auto& I) {
    return std::abs(u[idx] - poiseuille_profile(ns.position(0, I)[1] - y0, a, height, h));
  });
  for (int c = 1; c < Dim; ++c)
    e.cross_max = std::max(
        e.cross_max, max_over_box(ns.layout(), ns.points(c), [&](std::ptrdiff_t idx, const auto&) {
          return std::abs(ns.u(c).data()[idx]);
        }));
  const Box<Dim> b = ns.unknowns(0);
  const double mean = sum_over_box(ns.layout(), b,
                                   [&](std::ptrdiff_t idx, const auto& I) {
                                     const double y = ns.position(0, I)[1] - y0;
                                     return u[idx] - a * y * (height - y);
                                   }) /
                      static_cast<double>(b.size());
  e.offset = mean - a * h * h / 4;
  // Face i of u lies between cells i − 1 and i: their difference is ∂p/∂x there.
  const double* p = ns.p().data();
  const std::ptrdiff_t s = ns.layout().stride[0];
  e.dpdx_max = max_over_box(ns.layout(), b, [&](std::ptrdiff_t idx, const auto&) {
    return std::abs((p[idx] - p[idx - s]) / g.spacing[0] + pressure_gradient);
  });
  return e;
}

template FieldError field_error<2>(const NavierStokes<2>&, const NavierStokes<2>::VelocityFn&,
                                   const NavierStokes<2>::ScalarFn&);
template FieldError field_error<3>(const NavierStokes<3>&, const NavierStokes<3>::VelocityFn&,
                                   const NavierStokes<3>::ScalarFn&);
template ChannelError channel_error<2>(const NavierStokes<2>&, double, double);
template ChannelError channel_error<3>(const NavierStokes<3>&, double, double);

} // namespace velum::fluid
