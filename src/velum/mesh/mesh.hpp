#pragma once
/// \file Mesh<Dim>: node positions plus a shared, immutable Topology (thesis fig. 3.7).
///
/// Dim = 2: a curve in the x-y plane (cells are edges). Dim = 3: a triangle surface.
/// Positions are owned per mesh; the connectivity is held through shared_ptr<const Topology>,
/// so any number of membranes with the same connectivity store it once (see replicate()).
#include "velum/core/vec.hpp"
#include "velum/mesh/topology.hpp"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace velum::mesh {

/// Node positions and the (shared, immutable) connectivity they belong to.
/// Invariant (checked by check_mesh()): points.size() == topology->n_nodes().
template <int Dim>
struct Mesh {
  static constexpr int dim = Dim;
  /// Node positions, indexed like the topology's nodes (AoS, matches VTK points).
  std::vector<Vec<Dim>> points;
  /// Connectivity shared by every mesh (membrane) built from the same cells.
  std::shared_ptr<const Topology<Dim>> topology;

  int n_nodes() const { return static_cast<int>(points.size()); }
};

/// Throws velum::Error unless the mesh has a topology, one point per topology node, and only
/// finite coordinates. `what` names the mesh in the message (e.g. a file name).
template <int Dim>
void check_mesh(const Mesh<Dim>& mesh, const std::string& what = "mesh");

/// Coordinates beyond this magnitude [m] are refused by check_geometry(): squared distances of
/// such points overflow or lose every digit of the mesh spacing.
inline constexpr double kMaxCoordinate = 1e15;

/// Throws velum::Error naming `what`, the node(s) and the value for geometry no membrane or body
/// can use: a coordinate beyond ±kMaxCoordinate, or two nodes at the same position (which a
/// zero-length edge is). O(n log n).
template <int Dim>
void check_geometry(const Mesh<Dim>& mesh, const std::string& what = "mesh");

/// `n` meshes that all share `mesh.topology` (no connectivity is copied); copy k has its points
/// shifted by k * offset. n >= 1.
template <int Dim>
std::vector<Mesh<Dim>> replicate(const Mesh<Dim>& mesh, int n, const Vec<Dim>& offset = {});

/// Heap bytes held by the points of a mesh (capacity-based).
template <int Dim>
std::size_t points_bytes(const Mesh<Dim>& mesh) {
  return mesh.points.capacity() * sizeof(Vec<Dim>);
}

/// Heap bytes held by a set of meshes: every point array, plus each distinct topology once.
template <int Dim>
std::size_t memory_bytes(const std::vector<Mesh<Dim>>& meshes);

/// Length of each edge (2D) or area of each triangle (3D), indexed like topology->cells().
template <int Dim>
std::vector<double> cell_measures(const Mesh<Dim>& mesh);

/// Midpoint of each edge (2D) or centroid of each triangle (3D): the Lagrangian markers of
/// thesis ch. 3.1, indexed like topology->cells().
template <int Dim>
std::vector<Vec<Dim>> cell_centres(const Mesh<Dim>& mesh);

} // namespace velum::mesh
