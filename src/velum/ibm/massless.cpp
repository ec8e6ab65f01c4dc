#include "velum/ibm/massless.hpp"

#include "velum/core/error.hpp"
#include "velum/ibm/forcing.hpp"

#include <cmath>

namespace velum::ibm {

template <int Dim>
MasslessTransfer<Dim>::MasslessTransfer(fluid::Fluid<Dim>& ns, Kernel kernel,
                                        std::size_t max_points)
    : ns_(&ns), kernel_(kernel), values_(max_points), own_(Dim * max_points) {
  const auto& g = ns.grid();
  for (int d = 1; d < Dim; ++d)
    VELUM_CHECK(std::abs(g.spacing[d] - g.spacing[0]) <= 1e-12 * g.spacing[0],
                "a massless membrane needs equal grid spacing on every axis (the kernels are "
                "isotropic): h = {} and {} m",
                g.spacing[0], g.spacing[d]);
}

template <int Dim>
void MasslessTransfer<Dim>::velocity_at(std::span<const Vec<Dim>> x, std::span<Vec<Dim>> u) {
  VELUM_CHECK(x.size() <= values_.size() && u.size() == x.size(),
              "massless transfer: {} points for {} values", x.size(), u.size());
  stencils_at(x, own_);
  velocity_at(own_, u);
}

template <int Dim>
void MasslessTransfer<Dim>::stencils_at(std::span<const Vec<Dim>> x, Stencils& s) const {
  const std::size_t n = x.size();
  s.resize(Dim * n);
  for (int c = 0; c < Dim; ++c) {
    const auto g = velocity_layout<Dim>(*ns_, c, ns_->u(c).data());
    const auto first = static_cast<std::size_t>(c) * n;
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (m > 2048)
    for (std::ptrdiff_t i = 0; i < m; ++i)
      s[first + static_cast<std::size_t>(i)] =
          make_stencil(kernel_, g, x[static_cast<std::size_t>(i)]);
  }
}

template <int Dim>
void MasslessTransfer<Dim>::velocity_at(const Stencils& s, std::span<Vec<Dim>> u) {
  const std::size_t n = u.size();
  VELUM_CHECK(s.size() == Dim * n && n <= values_.size(),
              "massless transfer: {} stencils for {} values", s.size(), n);
  const std::span<double> v(values_.data(), n);
  for (int c = 0; c < Dim; ++c) {
    const double* data = velocity_layout<Dim>(*ns_, c, ns_->u(c).data()).data;
    const auto first = static_cast<std::size_t>(c) * n;
    const auto m = static_cast<std::ptrdiff_t>(n);
#pragma omp parallel for schedule(static) if (m > 2048)
    for (std::ptrdiff_t i = 0; i < m; ++i)
      v[static_cast<std::size_t>(i)] =
          interpolate_one(s[first + static_cast<std::size_t>(i)], data);
    ns_->sum_over_processes(v); // each process's samples (ibm.md (I.4))
    for (std::size_t i = 0; i < n; ++i) u[i][c] = v[i];
  }
}

template <int Dim>
void MasslessTransfer<Dim>::spread(const Stencils& s, std::span<const Vec<Dim>> F) {
  const std::size_t n = F.size();
  VELUM_CHECK(s.size() == Dim * n, "massless transfer: {} stencils for {} forces", s.size(), n);
  // (I.5) with F_l ΔV_l = F_i / ρ_f, in ibm::spread's order of the factors.
  const double volume = 1.0 / ns_->params().density;
  for (int c = 0; c < Dim; ++c) {
    const auto g = velocity_layout<Dim>(*ns_, c, ns_->force(c).data());
    const double inv_hd = 1.0 / std::pow(g.h, Dim);
    const auto first = static_cast<std::size_t>(c) * n;
    for (std::size_t i = 0; i < n; ++i) // serial: two points may share grid samples
      spread_one(s[first + i], g.data, F[i][c] * volume * inv_hd);
  }
}

template class MasslessTransfer<2>;
template class MasslessTransfer<3>;

} // namespace velum::ibm
