#pragma once
// Small test meshes built directly with Topology::from_cells (no generator dependency).
#include "velum/mesh/topology.hpp"
#include "velum/structure/membrane.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace velum::structure::testing {

struct Mesh2 {
  std::shared_ptr<const mesh::Topology<2>> topo;
  std::vector<Vec2> x;
  std::string name;
};
struct Mesh3 {
  std::shared_ptr<const mesh::Topology<3>> topo;
  std::vector<Vec3> x;
  std::string name;
};

/// Straight line of n nodes from (0,0) to (L,0); patches "root" = {0}, "tip" = {n-1}.
inline Mesh2 line(int n, double L) {
  std::vector<std::array<int, 2>> cells;
  std::vector<Vec2> x;
  for (int i = 0; i < n; ++i) x.push_back(Vec2{{L * i / (n - 1), 0.0}});
  for (int i = 0; i + 1 < n; ++i) cells.push_back({i, i + 1});
  return {mesh::Topology<2>::from_cells(n, cells, {{"root", {0}}, {"tip", {n - 1}}}), x, "line"};
}

/// Closed counter-clockwise polygon of n nodes on a circle of radius R.
inline Mesh2 ring(int n, double R) {
  std::vector<std::array<int, 2>> cells;
  std::vector<Vec2> x;
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    x.push_back(Vec2{{R * std::cos(t), R * std::sin(t)}});
    cells.push_back({i, (i + 1) % n});
  }
  return {mesh::Topology<2>::from_cells(n, cells), x, "ring"};
}

/// nx x ny cells on [0,Lx]x[0,Ly], two triangles per cell (diagonal (i,j)-(i+1,j+1)).
/// Patches "left" (x = 0), "right" (x = Lx), "bottom" (y = 0), "top" (y = Ly).
inline Mesh3 sheet(int nx, int ny, double Lx, double Ly) {
  std::vector<std::array<int, 3>> cells;
  std::vector<Vec3> x;
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) x.push_back(Vec3{{Lx * i / nx, Ly * j / ny, 0.0}});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      cells.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  std::map<std::string, std::vector<int>> p;
  for (int j = 0; j <= ny; ++j) {
    p["left"].push_back(id(0, j));
    p["right"].push_back(id(nx, j));
  }
  for (int i = 0; i <= nx; ++i) {
    p["bottom"].push_back(id(i, 0));
    p["top"].push_back(id(i, ny));
  }
  return {mesh::Topology<3>::from_cells(static_cast<int>(x.size()), cells, p), x, "sheet"};
}

/// nx x ny rhombic patch of equilateral triangles of side a in the plane z = 0 (2 nx ny
/// triangles; its edges along 0°, 60° and 120°).
inline Mesh3 equilateral_patch(int nx, int ny, double a) {
  std::vector<Vec3> x;
  const double hy = a * std::sqrt(3.0) / 2.0;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) x.push_back(Vec3{{a * i + 0.5 * a * j, hy * j, 0.0}});
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  std::vector<std::array<int, 3>> cells;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      cells.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
      cells.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return {mesh::Topology<3>::from_cells(static_cast<int>(x.size()), cells, {}), x,
          "equilateral patch"};
}

/// nx x ny cells on [0,Lx]x[0,Ly], four triangles per cell around a centre node (thesis fig.
/// 3.6c). Patches as sheet().
inline Mesh3 crossed_sheet(int nx, int ny, double Lx, double Ly) {
  std::vector<std::array<int, 3>> cells;
  std::vector<Vec3> x;
  auto id = [&](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) x.push_back(Vec3{{Lx * i / nx, Ly * j / ny, 0.0}});
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int c = static_cast<int>(x.size());
      x.push_back(Vec3{{Lx * (i + 0.5) / nx, Ly * (j + 0.5) / ny, 0.0}});
      cells.push_back({id(i, j), id(i + 1, j), c});
      cells.push_back({id(i + 1, j), id(i + 1, j + 1), c});
      cells.push_back({id(i + 1, j + 1), id(i, j + 1), c});
      cells.push_back({id(i, j + 1), id(i, j), c});
    }
  std::map<std::string, std::vector<int>> p;
  for (int j = 0; j <= ny; ++j) {
    p["left"].push_back(id(0, j));
    p["right"].push_back(id(nx, j));
  }
  for (int i = 0; i <= nx; ++i) {
    p["bottom"].push_back(id(i, 0));
    p["top"].push_back(id(i, ny));
  }
  return {mesh::Topology<3>::from_cells(static_cast<int>(x.size()), cells, p), x, "crossed"};
}

/// Icosahedron (12 nodes) projected on a sphere of radius R, subdivided `levels` times,
/// outward-oriented.
inline Mesh3 icosphere(int levels, double R) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> x = {{{-1, t, 0}}, {{1, t, 0}}, {{-1, -t, 0}}, {{1, -t, 0}},
                         {{0, -1, t}}, {{0, 1, t}}, {{0, -1, -t}}, {{0, 1, -t}},
                         {{t, 0, -1}}, {{t, 0, 1}}, {{-t, 0, -1}}, {{-t, 0, 1}}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto m = [&](int a, int b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      x.push_back((x[a] + x[b]) * 0.5);
      const int id = static_cast<int>(x.size()) - 1;
      mid[key] = id;
      return id;
    };
    std::vector<std::array<int, 3>> g;
    for (auto [a, b, c] : f) {
      const int ab = m(a, b), bc = m(b, c), ca = m(c, a);
      g.push_back({a, ab, ca});
      g.push_back({b, bc, ab});
      g.push_back({c, ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = g;
  }
  for (auto& p : x) p = p * (R / norm(p));
  return {mesh::Topology<3>::from_cells(static_cast<int>(x.size()), f), x, "icosphere"};
}

/// Adds uniform noise of amplitude `a` to every coordinate.
template <int Dim>
std::vector<Vec<Dim>> perturbed(std::vector<Vec<Dim>> x, double a, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-a, a);
  for (auto& p : x)
    for (int k = 0; k < Dim; ++k) p[k] += u(gen);
  return x;
}

} // namespace velum::structure::testing
