#include "velum/structure/forces/clamp.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/laws.hpp"

namespace velum::structure {

namespace {
template <int Dim>
Vec<Dim> reflect(const Vec<Dim>& v, const Vec<Dim>& m) {
  return v - m * (2.0 * dot(v, m));
}
} // namespace

template <int Dim>
MirrorClamp<Dim>::MirrorClamp(BendEnergy kind, std::vector<GhostHinge<Dim>> hinges)
    : kind_(kind), h_(std::move(hinges)) {}

template <int Dim>
Vec<Dim> MirrorClamp<Dim>::ghost(const GhostHinge<Dim>& h, std::span<const VecD> x) const {
  // method (S.28a): X_g = X_p + R (X_q - X_p) (2D), X_g = X_a + R (X_c - X_a) (3D)
  const VecD& base = x[static_cast<std::size_t>(h.nodes[0])];
  const VecD& free = x[static_cast<std::size_t>(h.nodes[Dim - 1])];
  return base + reflect(free - base, h.m);
}

template <int Dim>
double MirrorClamp<Dim>::energy(std::span<const VecD> x) const {
  double e = 0.0;
  for (const auto& h : h_) {
    const VecD g = ghost(h, x);
    double theta = 0.0;
    if constexpr (Dim == 2)
      theta = law::angle2d(g, x[h.nodes[0]], x[h.nodes[1]]);
    else
      theta = law::dihedral(x[h.nodes[0]], x[h.nodes[1]], x[h.nodes[2]], g).theta;
    e += 0.5 * law::bend_energy(kind_, h.kb, theta); // (S.28b)
  }
  return e;
}

template <int Dim>
void MirrorClamp<Dim>::add_forces(std::span<const VecD> x, std::span<VecD> f) const {
  // (S.28c): the ghost moves with the nodes it mirrors, dX_g = (I - R) dX_base + R dX_free,
  // so its angle gradient is passed to them through R (symmetric).
  for (const auto& h : h_) {
    const VecD g = ghost(h, x);
    if constexpr (Dim == 2) {
      const int p = h.nodes[0], q = h.nodes[1];
      const double theta = law::angle2d(g, x[p], x[q]);
      const double m = 0.5 * law::bend_moment(kind_, h.kb, theta);
      const auto gr = law::angle2d_gradient(g, x[p], x[q]);
      const VecD rg = reflect(gr[0], h.m);
      f[p] -= (gr[0] - rg + gr[1]) * m;
      f[q] -= (rg + gr[2]) * m;
    } else {
      const int a = h.nodes[0], b = h.nodes[1], c = h.nodes[2];
      const auto dh = law::dihedral(x[a], x[b], x[c], g);
      const double m = 0.5 * law::bend_moment(kind_, h.kb, dh.theta);
      const VecD rg = reflect(dh.grad[3], h.m);
      f[a] -= (dh.grad[0] + dh.grad[3] - rg) * m;
      f[b] -= dh.grad[1] * m;
      f[c] -= (dh.grad[2] + rg) * m;
    }
  }
}

template <int Dim>
std::vector<GhostHinge<Dim>>
clamp_geometry(const Membrane<Dim>& rest, const std::vector<int>& patch, const std::string& name) {
  const auto& topo = rest.topology();
  const auto& x = rest.positions();
  std::vector<char> in(static_cast<std::size_t>(rest.n_nodes()), 0);
  for (int v : patch) in[static_cast<std::size_t>(v)] = 1;
  std::vector<GhostHinge<Dim>> out;
  if constexpr (Dim == 2) {
    // every patch node must end the line: its one edge gives the tangent to hold
    std::vector<std::vector<int>> nb(static_cast<std::size_t>(rest.n_nodes()));
    for (const auto& e : topo.edges()) {
      nb[static_cast<std::size_t>(e.a)].push_back(e.b);
      nb[static_cast<std::size_t>(e.b)].push_back(e.a);
    }
    for (int p : patch) {
      const auto& n = nb[static_cast<std::size_t>(p)];
      VELUM_CHECK(n.size() == 1,
                  "cannot clamp patch '{}': node {} has {} neighbours; a clamp holds the tangent "
                  "at an end of a line (node with one neighbour); use kind = \"pin\" there",
                  name, p, n.size());
      GhostHinge<2> h;
      h.nodes = {p, n[0]};
      const Vec2 d = x[static_cast<std::size_t>(n[0])] - x[static_cast<std::size_t>(p)];
      h.length = norm(d);
      VELUM_CHECK(h.length > 0.0, "cannot clamp patch '{}': node {} and its neighbour {} coincide",
                  name, p, n[0]);
      h.m = d / h.length;
      out.push_back(h);
    }
  } else {
    VELUM_CHECK(patch.size() >= 2,
                "cannot clamp patch '{}': it has {} node, a clamped side needs at least 2 "
                "(use pin for a single node)",
                name, patch.size());
    const auto& faces = topo.faces();
    for (const auto& e : topo.edges()) {
      if (e.f1 >= 0 || e.f0 < 0 || !in[static_cast<std::size_t>(e.a)] ||
          !in[static_cast<std::size_t>(e.b)])
        continue;
      // orient (a, b, c) as the face, counter-clockwise
      const auto& v = faces[static_cast<std::size_t>(e.f0)].v;
      int k = 0;
      while (v[static_cast<std::size_t>(k)] == e.a || v[static_cast<std::size_t>(k)] == e.b) ++k;
      GhostHinge<3> h;
      h.nodes = {v[static_cast<std::size_t>((k + 1) % 3)], v[static_cast<std::size_t>((k + 2) % 3)],
                 v[static_cast<std::size_t>(k)]};
      const Vec3& xa = x[static_cast<std::size_t>(h.nodes[0])];
      const Vec3& xb = x[static_cast<std::size_t>(h.nodes[1])];
      const Vec3& xc = x[static_cast<std::size_t>(h.nodes[2])];
      const Vec3 t = xb - xa;
      h.length = norm(t);
      const Vec3 u = xc - xa;
      const Vec3 w = u - t * (dot(u, t) / (h.length * h.length));
      h.area = 0.5 * norm(cross(t, u));
      VELUM_CHECK(h.area > 0.0, "cannot clamp patch '{}': face {} is degenerate", name, e.f0);
      h.m = w / norm(w);
      out.push_back(h);
    }
    VELUM_CHECK(!out.empty(),
                "cannot clamp patch '{}': none of its edges is a boundary edge of the surface; a "
                "clamp holds the slope across a boundary edge (use kind = \"pin\" for other "
                "nodes)",
                name);
  }
  return out;
}

template class MirrorClamp<2>;
template class MirrorClamp<3>;
template std::vector<GhostHinge<2>> clamp_geometry<2>(const Membrane<2>&, const std::vector<int>&,
                                                      const std::string&);
template std::vector<GhostHinge<3>> clamp_geometry<3>(const Membrane<3>&, const std::vector<int>&,
                                                      const std::string&);

} // namespace velum::structure
