// NavierStokes<Dim>: the Poisson solver's self-test at set-up (the residual of L^{-1} applied to
// a random right-hand side).
#include "velum/fluid/mac_index.hpp"
#include "velum/fluid/navier_stokes.hpp"
#include "velum/fluid/stencils.hpp"

#include <cmath>
#include <random>
#include <vector>

namespace velum::fluid {

template <int Dim>
double NavierStokes<Dim>::poisson_self_test() {
  // Random zero-mean right-hand side b, x = L^{-1} b, residual ||L x - b|| / ||b||.
  SpectralSolver<Dim>& ps = *poisson_;
  double* buf = ps.buffer();
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> dist(-1.0, 1.0);
  const std::size_t n = ps.size();
  const auto n0 = static_cast<std::size_t>(grid_.cells[0]);
  auto at = [&](std::size_t q) -> double& { // unknown q (x fastest) in the padded buffer
    return buf[q % n0 + q / n0 * static_cast<std::size_t>(ps.row_stride())];
  };
  double mean = 0.0;
  for (std::size_t i = 0; i < n; ++i) mean += (at(i) = dist(rng));
  mean /= static_cast<double>(n);
  if (ps.has_null_space())
    for (std::size_t i = 0; i < n; ++i) at(i) -= mean;
  // p_ serves as scratch for b: the self-test runs before the initial condition is set; p is
  // saved and restored so calling it later is harmless.
  std::vector<double> saved_p(p_.data(), p_.data() + layout_.total);
  std::vector<double> saved_phi(phi_.data(), phi_.data() + layout_.total);
  auto lin = [&](const Index& I) {
    return mac::cell_buffer_index<Dim>(ps.row_stride(), grid_.cells, I);
  };
  for_box(layout_, mac::points(grid_, -1),
          [&](std::ptrdiff_t idx, const Index& I) { p_.data()[idx] = buf[lin(I)]; });
  ps.solve(0.0, 1.0);
  for_box(layout_, mac::points(grid_, -1),
          [&](std::ptrdiff_t idx, const Index& I) { phi_.data()[idx] = buf[lin(I)]; });
  boundary_.fill_scalar_ghosts(phi_);
  const double* b = p_.data();
  const double r2 =
      sum_over_box(layout_, mac::points(grid_, -1), [&](std::ptrdiff_t idx, const Index&) {
        const double r = detail::laplacian<Dim>(phi_.data(), layout_.stride, inv_h2_, idx) - b[idx];
        return r * r;
      });
  const double b2 = sum_over_box(layout_, mac::points(grid_, -1),
                                 [&](std::ptrdiff_t idx, const Index&) { return b[idx] * b[idx]; });
  std::copy(saved_p.begin(), saved_p.end(), p_.data());
  std::copy(saved_phi.begin(), saved_phi.end(), phi_.data());
  return std::sqrt(r2 / b2);
}

template double NavierStokes<2>::poisson_self_test();
template double NavierStokes<3>::poisson_self_test();

} // namespace velum::fluid
