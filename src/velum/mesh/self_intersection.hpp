#pragma once
/// \file Self-intersection check of a triangle surface (the thesis's flag passes through itself,
/// ch. 4.3). Two triangles that share no vertex intersect when an edge of one crosses
/// the other; the gap between non-adjacent parts is the smallest triangle–triangle distance over
/// pairs that are far apart on the rest surface. Candidate pairs come from a uniform hash grid of
/// triangle bounding boxes padded by the search radius r, so a check costs O(n (r/Δ)²) for
/// triangles of size Δ: 18 ms for 4096 triangles and r = 3Δ, 250 ms for 16384 and r = 6Δ (flag
/// meshes at L/h = 32 and 64 with r = 0.1 L; sample it sparingly at fine resolution).
#include "velum/mesh/mesh.hpp"

#include <array>
#include <limits>
#include <vector>

namespace velum::mesh {

struct SelfIntersectionOptions {
  /// min_gap counts only pairs of triangles at least this far apart at rest (their rest
  /// centroids at least this plus twice the longest rest edge apart): nearer pairs are neighbours
  /// on the surface and their distance says nothing about contact. Also the search radius: gaps
  /// larger than it are reported as this value (a flat, unstretched sheet gives exactly it).
  /// Must be > 0.
  double min_rest_separation = 0.0;
  /// Rest positions (same indexing as the mesh); empty: the mesh's own points.
  std::vector<Vec3> rest;
  /// At most this many intersecting pairs are listed in the report (all are counted).
  int max_listed = 16;
};

struct SelfIntersectionReport {
  /// Pairs of vertex-disjoint triangles that intersect (counted once each).
  long n_intersections = 0;
  /// The first max_listed intersecting pairs (triangle indices, first < second).
  std::vector<std::array<int, 2>> pairs;
  /// Smallest distance between triangles at least min_rest_separation apart at rest, capped at
  /// min_rest_separation (no closer pair was found). 0 when such a pair intersects.
  double min_gap = std::numeric_limits<double>::infinity();
  /// The pair giving min_gap ({-1, -1} if none within the search radius).
  std::array<int, 2> closest{-1, -1};
  /// Vertex-disjoint pairs whose inflated bounding boxes overlapped and that were tested (pairs
  /// near at rest whose own boxes do not touch are skipped first: they can neither intersect nor
  /// count for min_gap).
  long n_candidates = 0;
};

/// Checks every pair of vertex-disjoint triangles of `mesh` (pairs sharing a vertex or an edge
/// are adjacent and skipped for the intersection test).
SelfIntersectionReport self_intersection(const Mesh<3>& mesh, const SelfIntersectionOptions& opt);

/// True if the closed triangles (a0, a1, a2) and (b0, b1, b2) intersect (share a point).
bool triangles_intersect(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

/// Distance between two closed triangles (0 if they intersect).
double triangle_distance(const std::array<Vec3, 3>& a, const std::array<Vec3, 3>& b);

} // namespace velum::mesh
