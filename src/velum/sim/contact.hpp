#pragma once
/// \file Contact<Dim>: repulsive contact of membranes (docs/method.md (C.7)). Every contact pair
/// stores W = k/2 (d0 − r)² for r < d0, r its distance, so the forces are conservative and
/// zero beyond d0. Three kinds of pair:
/// - two nodes of different membranes (r the node distance; Huang, Shin & Sung (2007) needed it
///   for two side-by-side filaments whose free ends meet);
/// - self-contact (`add_self`): a node and a cell (segment in 2D, triangle in 3D) of the same
///   membrane that are at least the exclusion distance apart at rest (r the distance from the
///   node to the cell's closest point; a folding flag or a squeezed capsule);
/// - a node and a plane wall (`add_wall`; r the node's distance from it, the reaction on the
///   wall is not returned).
/// Node and cell pairs conserve momentum and angular momentum (the forces on the cell's vertices
/// are the closest point's weights times minus the node's force, on one line through the node).
#include "velum/core/vec.hpp"
#include "velum/mesh/topology.hpp"
#include "velum/sim/contact_search.hpp"

#include <memory>
#include <span>
#include <vector>

namespace velum::sim {

/// The plane x[axis] = position; the membranes lie on the side `normal` (+1: x[axis] > position).
struct ContactWall {
  int axis = 0;
  double position = 0.0;
  double normal = 1.0;
};

/// The energy of the last add_forces by kind of pair.
struct ContactEnergy {
  double between = 0.0, self = 0.0, walls = 0.0;
  double total() const { return between + self + walls; }
};

template <int Dim>
class Contact {
public:
  /// d0 > 0 [m] the range, k > 0 [N/m] the stiffness.
  Contact(double distance, double stiffness);

  /// Self-contact of body `body` (its index in add_forces' spans): its cells are `topology`'s,
  /// and a node and a cell closer than `exclusion` > 0 at rest (`rest`, one point per node)
  /// are neighbours on the membrane and never a pair.
  void add_self(int body, std::shared_ptr<const mesh::Topology<Dim>> topology,
                std::span<const Vec<Dim>> rest, double exclusion);
  /// A wall every node is kept from.
  void add_wall(const ContactWall& wall) { walls_.push_back(wall); }
  /// Periodic axes: nodes of different membranes pair by their shortest image (each period at
  /// least 3 d0). Self-contact takes a membrane's own positions as they are (a membrane is
  /// continuous across a period, its nodes not wrapped).
  void set_periodic(const Periodicity<Dim>& periodic);

  /// Adds the contact forces to `forces[b][i]` for node i of body b at `positions[b][i]`;
  /// returns the contact energy Σ W. Pairs come from a cell list of side d0 (contact_search.hpp,
  /// O(N)); buffers are kept between calls.
  double add_forces(std::span<const std::span<const Vec<Dim>>> positions,
                    std::span<const std::span<Vec<Dim>>> forces);

  double distance() const { return d0_; }
  double stiffness() const { return k_; }
  /// The energies of the last add_forces.
  const ContactEnergy& energy() const { return energy_; }
  /// How many (node, cell) pairs of body `body`'s self-contact are neighbours at rest (0 without
  /// self-contact).
  std::size_t excluded_pairs(int body) const;
  /// How many times the self-contact lists were searched so far, all bodies together (C.7b).
  std::size_t self_searches() const { return self_searches_; }

private:
  struct Self {
    int body = 0;
    std::shared_ptr<const mesh::Topology<Dim>> topology;
    std::vector<Vec<Dim>> rest;
    double exclusion = 0.0;
    std::vector<int> start, cells; // per node, its excluded cells (sorted): cells[start[i], ..)
    std::vector<int> incident_start, incident; // per node, the cells holding it
    // The Verlet list (docs/method.md (C.7b)): the (node, cell) pairs within d0 + skin at the
    // last search, sorted, and the positions then.
    std::vector<std::pair<int, int>> near;
    std::vector<Vec<Dim>> searched_at;
  };
  /// The self-contact list's skin over d0 (C.7b).
  static constexpr double skin_fraction = 0.5;
  /// Whether body `s`'s list still holds every pair within d0 at `x` (C.7b).
  bool list_holds(const Self& s, std::span<const Vec<Dim>> x) const;
  /// Body `s`'s pairs within d0 + skin at `x`, by the cell-list search.
  void search_self(Self& s, std::span<const Vec<Dim>> x);
  double pair_between(std::span<const std::span<const Vec<Dim>>> x,
                      std::span<const std::span<Vec<Dim>>> f);
  double pair_self(Self& s, std::span<const Vec<Dim>> x, std::span<Vec<Dim>> f);
  double pair_walls(std::span<const Vec<Dim>> x, std::span<Vec<Dim>> f) const;

  double d0_, k_;
  std::vector<Self> self_;
  std::vector<ContactWall> walls_;
  Periodicity<Dim> periodic_;
  ContactEnergy energy_;
  std::size_t self_searches_ = 0;
  // All bodies' nodes in one list for the search.
  std::vector<Vec<Dim>> flat_;
  std::vector<int> body_of_, node_of_;
  CellList<Dim> cells_;
};

} // namespace velum::sim
