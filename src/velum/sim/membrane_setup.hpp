#pragma once
/// \file Builds membranes (mesh, masses, force terms, boundary conditions, integrator) from a
/// validated `[[membrane]]` table; errors name the key and its file:line:column.
#include "velum/config/node.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/mesh/mesh.hpp"
#include "velum/structure/integrators.hpp"
#include "velum/structure/model.hpp"
#include "velum/structure/solver_interface.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace velum::sim {

template <int Dim>
struct MembraneSetup {
  std::string name;
  /// Owns the model (membrane + terms), the integrator and the sub-cycling: advance(dt) takes
  /// `substeps` structural steps of dt/substeps with the hydrodynamic loads held.
  std::unique_ptr<structure::SolverInterface<Dim>> solver;
  std::string integrator;          ///< integrator name
  int substeps = 1;                ///< structural steps per time step
  double omega_max = 0.0;          ///< highest angular frequency at t = 0 [rad/s]
  double damping_rate = 0.0;       ///< the dissipative terms' largest rate, summed [1/s] (S.43)
  std::vector<Vec<Dim>> reference; ///< positions at t = 0 (for displacements)
  /// membrane.coupling = "massless" or "penalty": its nodes move with the fluid and its forces
  /// are spread into it (ibm.md (I.24)–(I.26))
  bool with_fluid = false;
  /// membrane.coupling = "penalty": its mass rides on ghost nodes tied to the nodes by springs
  /// (ibm.md (I.28)–(I.29)); the node masses are the membrane's
  bool penalty = false;
  /// penalty: membrane.penalty_stiffness, the ghost springs' K [N/m (3D), N/m² (2D)]; 0: chosen
  /// per node at set-up (I.30)
  double penalty_stiffness = 0.0;
  /// with_fluid: membrane.hold_volume, the enclosed volume (2D: area) held at `volume_target`,
  /// its value at t = 0, by the correction (I.31) of the nodes' velocities
  bool hold_volume = false;
  double volume_target = 0.0;
  /// with_fluid: membrane.hold_area, the total area (2D: length) held at `area_target`, its
  /// value at t = 0, by the correction (I.32) (with hold_volume, both at once)
  bool hold_area = false;
  double area_target = 0.0;
  /// with_fluid: the largest stiffness eigenvalue per node, K_max [N/m (3D), N/m² (2D)], for the
  /// time-step estimate (I.27)
  double stiffness_max = 0.0;
  /// with_fluid, 3D: the sum of its area/global terms' kA [N/m], for the step estimate (I.27b)
  double area_modulus = 0.0;
  /// with_fluid: the sum of its damping/membrane terms' γ_C [N s/m], for the step estimate (I.27c)
  double membrane_viscosity = 0.0;

  structure::Model<Dim>& model() { return solver->model(); }
  const structure::Model<Dim>& model() const { return solver->model(); }
};

/// The massless coupling's time-step estimate (docs/method/ibm.md (I.27)): C μ h^{Dim−2} /
/// K_max, with C measured on the relaxing ring (2D, 45) and ellipsoid (3D, 150) at the lower end
/// of their stability limits; `mu` = ρ_f ν, `h` the grid spacing.
template <int Dim>
double massless_dt_estimate(double stiffness_max, double mu, double h) {
  const double c = Dim == 2 ? 45.0 : 150.0;
  return stiffness_max > 0.0 ? c * mu * (Dim == 3 ? h : 1.0) / stiffness_max
                             : std::numeric_limits<double>::infinity();
}

/// The step estimate of a global area penalty on a closed membrane moved with the fluid
/// (docs/method/ibm.md (I.27b)): C_A μ R / kA, R = √(A/4π) the membrane's equivalent radius,
/// C_A = 9 measured on the red cell in shear; `k_area` the sum of its area/global moduli.
inline double global_area_dt_estimate(double k_area, double mu, double area) {
  constexpr double c_area = 9.0;
  return k_area > 0.0 ? c_area * mu * std::sqrt(area / (4.0 * std::numbers::pi)) / k_area
                      : std::numeric_limits<double>::infinity();
}

/// The step estimate of a membrane viscosity (damping/membrane) on a membrane moved with the
/// fluid (docs/method/ibm.md (I.27c)), 3D: C_η ρ h³ / γ_C, C_η = 4 measured on the red cell in
/// shear; `gamma_c` the sum of its terms' γ_C, `rho` the fluid's density, `h` the grid spacing.
inline double membrane_viscosity_dt_estimate(double gamma_c, double rho, double h) {
  constexpr double c_eta = 4.0;
  return gamma_c > 0.0 ? c_eta * rho * h * h * h / gamma_c
                       : std::numeric_limits<double>::infinity();
}

/// Estimated peak bytes per membrane node of a run, for the memory check of make_mesh().
double membrane_bytes_per_node(int dim);

/// The mesh of a validated mesh table (a generator or a file; `case_dir` resolves relative
/// paths); a kind of the other dimension fails at `kind`, an unreadable file at `path`, a
/// generator whose estimate (`bytes_per_node` × its nodes) exceeds the available memory (less
/// `*tally`, the bytes estimated for the case's earlier parts, which the estimate is added to)
/// at its size key before anything is allocated, and geometry mesh::check_geometry() refuses at
/// the table (generators) or `path` (files).
template <int Dim>
mesh::Mesh<Dim> make_mesh(const config::Node& m, const std::filesystem::path& case_dir,
                          double bytes_per_node = mesh::mesh_bytes_per_node(Dim),
                          double* tally = nullptr);

/// The most structural sub-steps per time step the automatic sub-cycling chooses; above it the
/// case is refused (a membrane far too light or stiff for run.dt).
inline constexpr double kMaxAutoSubsteps = 1e6;

/// Structural sub-steps per time step dt: the table's `substeps`, or for 0 (auto) the fewest
/// that keep ω_max·dt/K ≤ 1, half the stability limit 2 of the symplectic integrators; throws
/// velum::Error when that is more than kMaxAutoSubsteps.
int auto_substeps(int requested, double omega_max, double dt);

/// The bytes that determine a topology (its node count, cells and patches): two meshes with the
/// same key have the same connectivity.
template <int Dim>
std::string connectivity_key(const mesh::Topology<Dim>& topology);

/// One membrane from its table, for time steps of `dt` (which sets the automatic sub-cycling);
/// `tally` as for make_mesh().
/// `case_dir` resolves relative mesh paths. Meshes of the same connectivity (connectivity_key:
/// e.g. icospheres of one level, whatever their centre and radius) share one topology through
/// `topology_cache` (thesis fig. 3.7).
template <int Dim>
MembraneSetup<Dim>
build_membrane(const config::Node& table, const std::filesystem::path& case_dir,
               std::map<std::string, std::shared_ptr<const mesh::Topology<Dim>>>& topology_cache,
               double dt, double* tally = nullptr);

} // namespace velum::sim
