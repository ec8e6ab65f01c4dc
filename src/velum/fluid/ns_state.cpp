// NavierStokes<Dim>: the state a checkpoint saves and restores (everything the time stepping
// carries from one step to the next).
#include "velum/core/error.hpp"
#include "velum/fluid/navier_stokes.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace velum::fluid {

template <int Dim>
typename NavierStokes<Dim>::StateArrays NavierStokes<Dim>::state() const {
  StateArrays s;
  auto field = [&](const std::string& name, const Field<Dim>& f) {
    s.emplace_back(name, std::vector<double>(f.data(), f.data() + layout_.total));
  };
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    field(fmt::format("u{}", c), u_[cc]);
    field(fmt::format("nl_prev{}", c), nl_prev_[cc]); // method (F.7): AB2 needs N^{n-1}
  }
  field("p", p_);
  field("phi", phi_);
  const auto& bvals = boundary_.planes();
  for (std::size_t f = 0; f < bvals.size(); ++f)
    for (std::size_t c = 0; c < bvals[f].size(); ++c)
      s.emplace_back(fmt::format("bvals{}.{}", f, c), bvals[f][c]);
  std::vector<double> sc{time_,
                         dt_,
                         dt_prev_,
                         static_cast<double>(step_),
                         have_prev_nl_ ? 1.0 : 0.0,
                         force_active_ ? 1.0 : 0.0,
                         static_cast<double>(stats_.step),
                         stats_.time,
                         stats_.dt,
                         stats_.cfl,
                         stats_.diffusion,
                         stats_.max_div,
                         stats_.div_number,
                         stats_.u_max};
  sc.insert(sc.end(), umax_.begin(), umax_.end());
  s.emplace_back("scalars", std::move(sc));
  return s;
}

template <int Dim>
void NavierStokes<Dim>::set_state(const StateArrays& s) {
  auto find = [&](const std::string& name, std::size_t n) -> const std::vector<double>& {
    for (const auto& [k, v] : s)
      if (k == name) {
        VELUM_CHECK(v.size() == n, "fluid state '{}' has {} values; this grid needs {}", name,
                    v.size(), n);
        return v;
      }
    throw Error(fmt::format("fluid state lacks '{}'", name));
  };
  auto field = [&](const std::string& name, Field<Dim>& f) {
    const auto& v = find(name, layout_.total);
    std::copy(v.begin(), v.end(), f.data());
  };
  for (int c = 0; c < Dim; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    field(fmt::format("u{}", c), u_[cc]);
    field(fmt::format("nl_prev{}", c), nl_prev_[cc]);
  }
  field("p", p_);
  field("phi", phi_);
  auto& bvals = boundary_.planes();
  for (std::size_t f = 0; f < bvals.size(); ++f)
    for (std::size_t c = 0; c < bvals[f].size(); ++c)
      bvals[f][c] = find(fmt::format("bvals{}.{}", f, c), bvals[f][c].size());
  const auto& sc = find("scalars", 14 + static_cast<std::size_t>(Dim));
  time_ = sc[0];
  dt_ = sc[1];
  dt_prev_ = sc[2];
  step_ = static_cast<long>(sc[3]);
  have_prev_nl_ = sc[4] != 0.0;
  force_active_ = sc[5] != 0.0;
  for (auto& fb : force_box_) fb = layout_.storage_box(); // zero it all at the next predict()
  stats_.step = static_cast<long>(sc[6]);
  stats_.time = sc[7];
  stats_.dt = sc[8];
  stats_.cfl = sc[9];
  stats_.diffusion = sc[10];
  stats_.max_div = sc[11];
  stats_.div_number = sc[12];
  stats_.u_max = sc[13];
  for (int d = 0; d < Dim; ++d)
    umax_[static_cast<std::size_t>(d)] = sc[14 + static_cast<std::size_t>(d)];
}

template NavierStokes<2>::StateArrays NavierStokes<2>::state() const;
template NavierStokes<3>::StateArrays NavierStokes<3>::state() const;
template void NavierStokes<2>::set_state(const StateArrays&);
template void NavierStokes<3>::set_state(const StateArrays&);

} // namespace velum::fluid
