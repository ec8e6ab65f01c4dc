#pragma once
/// \file SolverInterface<Dim>: drive the structure from a fluid solver (thesis ch. 3.3 and the
/// Solver Interface module of ch. 3.5). Lagrangian markers are the edge midpoints (2D) or the
/// triangle centroids (3D), in the order of topology().cells(). A fluid code:
///   1. reads marker positions / velocities / measures (lengths or areas) / normals,
///   2. computes the hydrodynamic force on each marker,
///   3. calls set_marker_forces(F) (forces in N on the structure), and
///   4. calls advance(dt), which sub-cycles K times with dt/K.
/// Marker forces are shared 1/2 per edge node (2D) or 1/3 per triangle node (3D), thesis
/// eq. 3.23, and held constant over advance(). See docs/method/structure.md for an example.
#include "velum/structure/integrators.hpp"
#include "velum/structure/model.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

namespace velum::structure {

template <int Dim>
class SolverInterface {
public:
  using VecD = Vec<Dim>;
  struct Settings {
    std::string integrator = "semi-implicit-euler"; ///< a name of integrator_registry()
    int substeps = 1;                               ///< K structural steps per advance, >= 1
  };

  /// Takes ownership of the model (membrane + terms). Throws on bad settings.
  explicit SolverInterface(Model<Dim> model, Settings settings = {});

  Model<Dim>& model() { return model_; }
  const Model<Dim>& model() const { return model_; }
  const Membrane<Dim>& membrane() const { return model_.membrane(); }
  double time() const { return time_; }
  /// Sets the structure's clock (restoring a checkpoint).
  void set_time(double t) { time_ = t; }

  /// Number of Lagrangian markers (= cells: edges in 2D, triangles in 3D).
  int n_markers() const { return static_cast<int>(model_.membrane().topology().cells().size()); }
  /// Marker positions: edge midpoints (2D) / triangle centroids (3D). out.size() == n_markers().
  void marker_positions(std::span<VecD> out) const;
  /// Marker velocities, averaged from the cell's nodes.
  void marker_velocities(std::span<VecD> out) const;
  /// Edge lengths (2D) / triangle areas (3D) [m or m^2]; the Lagrangian volume of a marker is
  /// h * measure (method structure.md (S.26)), h the grid spacing.
  void marker_measures(std::span<double> out) const;
  /// Unit normals: 2D (t_y, -t_x) for the edge tangent t (outward on a counter-clockwise loop),
  /// 3D (x1-x0)x(x2-x0)/|..| (outward on an outward-oriented closed surface).
  void marker_normals(std::span<VecD> out) const;

  /// Sets the hydrodynamic forces on the structure [N], one per marker; they replace the
  /// previous ones and act until set again.
  void set_marker_forces(std::span<const VecD> forces);
  /// Convenience for immersed-boundary codes: forces on the structure from the IBM forcing
  /// F_l (per unit mass, on the fluid) as -rho_f F_l h measure_l (thesis eq. 3.24, method (S.26)).
  void set_marker_forces_from_ibm(std::span<const VecD> F_l, double rho_f, double h);
  void clear_marker_forces();

  /// Advances the structure by dt > 0 with `substeps` steps of dt/K.
  void advance(double dt);

  /// The state advance() changes (the integrators keep none of their own): a coupling scheme
  /// can take a trial step and return to where it was.
  struct Snapshot {
    std::vector<VecD> x, v;
    double time = 0.0;
  };
  void save(Snapshot& s) const;
  void restore(const Snapshot& s);

private:
  Model<Dim> model_;
  Settings settings_;
  std::unique_ptr<Integrator<Dim>> integrator_;
  double time_ = 0.0;
  std::vector<VecD> scratch_;
};

} // namespace velum::structure
