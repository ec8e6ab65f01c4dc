#pragma once
/// \file ForceTerm<Dim>: one energy term of the spring-network model (docs/architecture.md).
///
/// A term sees node positions (and, for dissipative terms, velocities) and its own parameters,
/// nothing else. Conservative terms have an energy E(x) and add F = -dE/dx; every force formula
/// is derived from its energy in docs/method/structure.md and checked against a central
/// difference of `energy` by the generic test in tests/unit/structure/test_force_terms.cpp.
#include "velum/core/vec.hpp"

#include <cstddef>
#include <memory>
#include <span>
#include <string>

namespace velum::structure {

template <int Dim>
struct GhostHinge; // forces/clamp.hpp

template <int Dim>
class ForceTerm {
public:
  using VecD = Vec<Dim>;
  virtual ~ForceTerm() = default;

  /// Registry name, "family/variant" (e.g. "spring/linear").
  virtual std::string style() const = 0;
  /// Energy [J] at positions x (0 for non-conservative terms).
  virtual double energy(std::span<const VecD> x) const = 0;
  /// Adds F = -dE/dx at positions x to f (same size as x).
  virtual void add_forces(std::span<const VecD> x, std::span<VecD> f) const = 0;
  /// Adds velocity-dependent (non-conservative) forces; conservative terms add nothing.
  virtual void add_velocity_forces(std::span<const VecD> /*x*/, std::span<const VecD> /*v*/,
                                   std::span<VecD> /*f*/) const {}
  /// True when the forces are -grad energy (false: damping).
  virtual bool is_conservative() const { return true; }
  /// A dissipative term's largest rate [1/s] with the node masses `m`: a Gershgorin bound on
  /// the eigenvalues of M⁻¹Γ, Γ the matrix of its velocity forces F = −Γ v. An explicit
  /// integrator needs it times the step below ~2, as ω_max (docs/method/structure.md (S.43)).
  virtual double max_damping_rate(std::span<const double> /*m*/) const { return 0.0; }
  /// True when the energy is invariant under rigid translations and rotations, so the forces
  /// have zero net force and zero net torque (springs, bending, area, volume, pressure on a
  /// closed membrane).
  virtual bool is_internal() const = 0;
  /// True when the force vanishes at the reference (rest) configuration the term was built on.
  virtual bool zero_at_rest() const = 0;
  /// Elements the term loops over (edges, hinges, triangles, nodes), for benchmarks.
  virtual std::size_t n_elements() const = 0;
  /// What a clamp at the ghost hinges `geometry` (k_b still 0) adds for this term, method
  /// (S.28): bending terms return the mirrored ghost hinges with their own k_b and energy;
  /// terms without a bending moment return nullptr (for them a clamp is a pin).
  virtual std::unique_ptr<ForceTerm<Dim>>
  clamp_term(std::span<const GhostHinge<Dim>> /*geometry*/) const {
    return nullptr;
  }
};

/// A term of velocity-dependent forces only (damping, viscosity): no energy, no position
/// forces, none at rest velocity; it adds only add_velocity_forces.
template <int Dim>
class DissipativeTerm : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  double energy(std::span<const VecD>) const override { return 0.0; }
  void add_forces(std::span<const VecD>, std::span<VecD>) const override {}
  bool is_conservative() const override { return false; }
  bool zero_at_rest() const override { return true; }
};

/// The two bending energies of thesis eqs. (3.5) and (3.6).
enum class BendEnergy {
  cosine,    ///< W^F = k_b [1 - cos(theta - theta0)]   (thesis 3.5)
  quadratic, ///< W^L = k_b / 2 (theta - theta0)^2      (thesis 3.6)
};

} // namespace velum::structure
