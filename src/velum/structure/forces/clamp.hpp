#pragma once
/// \file The clamp: mirrored ghost hinges that hold the tangent (2D) or the slope across the
/// edge (3D) at a clamped patch, method (S.28).
///
/// A clamp pins the patch's nodes and, for every bending term of the model, adds one ghost
/// hinge per clamped end (2D) or clamped boundary edge (3D). The ghost node is the mirror image
/// of the neighbouring free node through the plane normal to the rest tangent at the patch, so
/// the network behaves as the interior of a network reflected about the clamp: no first-order
/// error from the boundary. The ghost hinge carries half the weight of an interior hinge (half
/// of the reflected network's seam hinge belongs to the mirror image).
#include "velum/structure/force_term.hpp"
#include "velum/structure/membrane.hpp"

#include <array>
#include <string>
#include <vector>

namespace velum::structure {

/// One ghost hinge. 2D: nodes {p, q} (p the clamped end node, q its neighbour); the ghost is
/// p + R (q - p). 3D: nodes {a, b, c} (a-b the clamped boundary edge, face (a, b, c)
/// counter-clockwise); the ghost is a + R (c - a). R = I - 2 m m^T, m the rest unit tangent
/// (2D: along p -> q) or the rest in-plane unit normal of a-b towards c (3D).
template <int Dim>
struct GhostHinge {
  std::array<int, Dim> nodes{};
  Vec<Dim> m{};
  double length = 0.0; ///< rest length of p-q (2D) or of the edge a-b (3D) [m]
  double area = 0.0;   ///< rest area of the face (a, b, c) (3D) [m^2]
  double kb = 0.0;     ///< the hinge's k_b [N m] before the factor 1/2 of (S.28b)
};

/// The ghost hinges of a clamp at the node set `patch` (named `name` in messages) of the
/// membrane at rest, k_b left 0 for the bending term to fill in. Throws unless every node of
/// a 2D patch ends the line, or a 3D patch holds at least one boundary edge of the surface.
template <int Dim>
std::vector<GhostHinge<Dim>> clamp_geometry(const Membrane<Dim>& rest,
                                            const std::vector<int>& patch, const std::string& name);

/// The ghost hinges of one bending term at one clamped patch (a ForceTerm, so the integrators,
/// the static solver and the frequency estimate see it as any other term). Not internal: it is
/// the support's reaction moment.
template <int Dim>
class MirrorClamp final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  MirrorClamp(BendEnergy kind, std::vector<GhostHinge<Dim>> hinges);

  std::string style() const override { return "clamp"; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return false; }
  bool zero_at_rest() const override { return true; }
  std::size_t n_elements() const override { return h_.size(); }
  const std::vector<GhostHinge<Dim>>& hinges() const { return h_; }

  /// The ghost node of hinge h at positions x.
  VecD ghost(const GhostHinge<Dim>& h, std::span<const VecD> x) const;

private:
  BendEnergy kind_;
  std::vector<GhostHinge<Dim>> h_;
};

} // namespace velum::structure
