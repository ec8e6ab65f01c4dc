#include "velum/fluid/velocity_scan.hpp"

#include "velum/fluid/mac_index.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace velum::fluid {

template <int Dim>
std::array<double, Dim + 1> scan_cells(const GridSpec<Dim>& g, const Layout<Dim>& layout,
                                       const std::array<const double*, Dim>& u,
                                       const Vec<Dim>& inv_h) {
  const auto st = layout.stride;
  const Box<Dim> cells = mac::points(g, -1);
  double m[Dim + 1] = {};
  const int nrows = static_cast<int>(cells.size() / g.cells[0]);
  const int len = g.cells[0];
  const int n1 = g.cells[1];
  const Vec<Dim> ih = inv_h;
  // Running maxima in the W lanes of a vector (GCC/clang vector extensions): a max reduction
  // into one accumulator does not vectorise without -ffast-math. The lanes are combined after
  // the row; a maximum does not depend on the order, so the result is the same. Two lanes
  // (SSE2) where AVX is not enabled: wider vectors by value would change the ABI (-Wpsabi).
#ifdef __AVX__
  constexpr int W = 4;
#else
  constexpr int W = 2;
#endif
  using v4 = double __attribute__((vector_size(W * sizeof(double))));
  using m4 = long long __attribute__((vector_size(W * sizeof(long long))));
  auto load = [](const double* p) {
    v4 x;
    std::memcpy(&x, p, sizeof x);
    return x;
  };
  auto pick = [](m4 mask, v4 a, v4 b) { // mask ? a : b, lane by lane
    return reinterpret_cast<v4>((mask & reinterpret_cast<m4>(a)) |
                                (~mask & reinterpret_cast<m4>(b)));
  };
  const m4 no_sign = m4{} + 0x7fffffffffffffffLL;
  auto vabs = [&](v4 x) { return reinterpret_cast<v4>(reinterpret_cast<m4>(x) & no_sign); };
  const v4 big = v4{} + std::numeric_limits<double>::max();
  const v4 inf = v4{} + std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(max : m[:Dim + 1]) if (cells.size() > 8192)
  for (int r = 0; r < nrows; ++r) {
    std::array<int, Dim> I{};
    I[1] = r % n1;
    if constexpr (Dim == 3) I[2] = r / n1;
    const std::ptrdiff_t idx0 = layout.offset(I);
    v4 mu[Dim] = {}, md = {};
    std::array<const double*, Dim> row{};
    for (int d = 0; d < Dim; ++d) row[d] = u[d] + idx0;
    int q = 0;
    for (; q + W <= len; q += W) {
      v4 div = {};
      for (int d = 0; d < Dim; ++d) {
        const v4 v = load(row[d] + q);
        const v4 a = vabs(v);
        // NaN compares false: a non-finite value makes the maximum infinite.
        const v4 f = pick(a <= big, a, inf);
        mu[d] = pick(mu[d] < f, f, mu[d]);
        div += (load(row[d] + q + st[d]) - v) * ih[d];
      }
      const v4 ad = vabs(div);
      md = pick(md < ad, ad, md);
    }
    double mus[Dim] = {}, mds = 0.0;
    for (int l = 0; l < W; ++l) {
      for (int d = 0; d < Dim; ++d) mus[d] = std::max(mus[d], mu[d][l]);
      mds = std::max(mds, md[l]);
    }
    for (; q < len; ++q) {
      double div = 0.0;
      for (int d = 0; d < Dim; ++d) {
        const double v = row[d][q];
        const double a = std::abs(v) <= std::numeric_limits<double>::max()
                             ? std::abs(v)
                             : std::numeric_limits<double>::infinity();
        mus[d] = std::max(mus[d], a);
        div += (row[d][q + st[d]] - v) * ih[d];
      }
      mds = std::max(mds, std::abs(div));
    }
    for (int d = 0; d < Dim; ++d) m[d] = std::max(m[d], mus[d]);
    m[Dim] = std::max(m[Dim], mds);
  }
  std::array<double, Dim + 1> out{};
  for (int d = 0; d <= Dim; ++d) out[static_cast<std::size_t>(d)] = m[d];
  return out;
}

template std::array<double, 3> scan_cells<2>(const GridSpec<2>&, const Layout<2>&,
                                             const std::array<const double*, 2>&, const Vec<2>&);
template std::array<double, 4> scan_cells<3>(const GridSpec<3>&, const Layout<3>&,
                                             const std::array<const double*, 3>&, const Vec<3>&);

} // namespace velum::fluid
