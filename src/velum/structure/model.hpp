#pragma once
/// \file Model<Dim>: one membrane with its force terms and nodal external loads; evaluates the
/// total nodal force of thesis algorithm 1 (terms + external loads, pinned nodes zeroed).
#include "velum/structure/force_term.hpp"
#include "velum/structure/forces/clamp.hpp"
#include "velum/structure/membrane.hpp"
#include "velum/structure/param_table.hpp"

#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace velum::structure {

template <int Dim>
class Model {
public:
  using VecD = Vec<Dim>;
  explicit Model(Membrane<Dim> membrane);

  Membrane<Dim>& membrane() { return membrane_; }
  const Membrane<Dim>& membrane() const { return membrane_; }

  /// Adds a term built by the registry on the membrane's *current* positions as rest shape
  /// (so add terms before moving the membrane). Returns the term.
  ForceTerm<Dim>& add(const std::string& style, const ParamTable& params = {});
  /// Adds an already built term (and, if the model has clamps, its ghost hinges there).
  ForceTerm<Dim>& add(std::unique_ptr<ForceTerm<Dim>> term);

  /// Clamps a named patch, method (S.28): pins its nodes and holds the rest tangent there (2D:
  /// every patch node must end the line) or the rest slope across its boundary edges (3D),
  /// through each bending term's mirrored ghost hinges: the beam or plate clamped at the
  /// patch, second order in the spacing. Terms added later get their ghost hinges too; without
  /// a bending term a clamp is a pin. Clamp while the membrane is at rest, as for add().
  void clamp_patch(const std::string& patch);
  const std::vector<std::unique_ptr<ForceTerm<Dim>>>& terms() const { return terms_; }

  /// Nodal external forces [N] added to every evaluation (e.g. hydrodynamic loads); zero
  /// unless set.
  std::vector<VecD>& external_forces() { return external_; }
  const std::vector<VecD>& external_forces() const { return external_; }

  /// The factor λ on every load term (style `load/...`) in compute_forces() and
  /// potential_energy(): a static run ramps its loads with it (λ = k/N at load step k of N).
  /// 1 (the default) leaves the evaluation as it is, bit for bit.
  void set_load_factor(double lambda);
  double load_factor() const { return load_factor_; }
  /// Whether `t` is a load term, which the load factor scales.
  static bool is_load(const ForceTerm<Dim>& t);

  /// f = sum of all terms at (x, v) + external forces, then zeroed at pinned nodes.
  void compute_forces(std::span<const VecD> x, std::span<const VecD> v, std::span<VecD> f) const;
  /// Sum of the conservative terms' energies at x (external forces excluded).
  double potential_energy(std::span<const VecD> x) const;
  /// Kinetic + potential energy of the membrane's current state.
  double total_energy() const;

private:
  Membrane<Dim> membrane_;
  std::vector<std::unique_ptr<ForceTerm<Dim>>> terms_;
  std::vector<std::vector<GhostHinge<Dim>>> clamps_;
  /// clamped sites (2D: the end node twice; 3D: the boundary edge's nodes) -> the patch
  std::map<std::pair<int, int>, std::string> clamped_;
  std::vector<VecD> external_;
  double load_factor_ = 1.0;
  mutable std::vector<VecD> load_scratch_; ///< one load term's forces, while λ != 1
};

} // namespace velum::structure
