#pragma once
/// \file `damping/membrane`: the membrane's own viscosity as a dissipative force on every edge,
/// the central part of Fedosov, Caswell & Karniadakis's (2010) dissipative pair force
/// (docs/method/structure.md (S.41)–(S.42)).
#include "velum/structure/force_term.hpp"
#include "velum/structure/membrane.hpp"
#include "velum/structure/parallel.hpp"
#include "velum/structure/param_spec.hpp"

#include <optional>
#include <vector>

namespace velum::structure {

/// Parameters of `damping/membrane`: F_a = −γ_C ((v_a − v_b)·ê) ê on each edge (a, b), γ_C =
/// 4 η_m/√3 from the 2D membrane viscosity η_m (S.42); non-conservative.
struct MembraneViscosityParams {
  double eta_m = 0.0; ///< 2D membrane (shear) viscosity [N s/m], > 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<MembraneViscosityParams>& spec();
  static MembraneViscosityParams from(const ParamTable& t);
};

template <int Dim>
class MembraneViscosity final : public DissipativeTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = MembraneViscosityParams;
  static constexpr const char* name = "damping/membrane";
  MembraneViscosity(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  void add_velocity_forces(std::span<const VecD> x, std::span<const VecD> v,
                           std::span<VecD> f) const override;
  /// The pair forces are central and opposite: no net force or torque, and none for a rigid
  /// motion (S.41).
  bool is_internal() const override { return true; }
  /// max_i 2 γ_C deg_i / m_i, deg_i the node's edges (S.43).
  double max_damping_rate(std::span<const double> m) const override;
  std::size_t n_elements() const override { return e_.size(); }
  /// γ_C of every edge [N s/m] (S.42).
  double gamma_c() const { return gamma_c_; }

private:
  struct E {
    int a, b;
  };
  double gamma_c_;
  std::vector<E> e_; // reordered for the parallel loop
  std::optional<Partition> part_;
};

} // namespace velum::structure
