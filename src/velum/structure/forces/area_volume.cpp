#include "velum/structure/forces/area_volume.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/laws.hpp"
#include "velum/structure/param_spec.hpp"

namespace velum::structure {

template <int Dim>
double total_measure(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x,
                     std::vector<Vec<Dim>>* grad) {
  double s = 0.0;
  for (const auto& c : topo.cells()) {
    if constexpr (Dim == 2) {
      const Vec2 d = x[c[1]] - x[c[0]];
      const double L = norm(d);
      s += L;
      if (grad) {
        (*grad)[c[1]] += d / L;
        (*grad)[c[0]] -= d / L;
      }
    } else {
      std::array<Vec3, 3> g;
      s += law::triangle_area(x[c[0]], x[c[1]], x[c[2]], grad ? &g : nullptr);
      if (grad)
        for (int k = 0; k < 3; ++k) (*grad)[c[k]] += g[k];
    }
  }
  return s;
}

template <int Dim>
double enclosed_volume(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x,
                       std::vector<Vec<Dim>>* grad) {
  // Relative to the node centroid for round-off; the value and gradient do not depend on the
  // origin for a closed membrane, method (S.16)/(S.17).
  Vec<Dim> o{};
  for (const auto& p : x) o += p;
  o /= static_cast<double>(x.size());
  double V = 0.0;
  for (const auto& c : topo.cells()) {
    if constexpr (Dim == 2) {
      const Vec2 a = x[c[0]] - o, b = x[c[1]] - o;
      V += 0.5 * cross(a, b);
      if (grad) {
        // d/da 1/2 (a x b) = 1/2 (b_y, -b_x); d/db = 1/2 (-a_y, a_x)
        (*grad)[c[0]] += Vec2{{0.5 * b[1], -0.5 * b[0]}};
        (*grad)[c[1]] += Vec2{{-0.5 * a[1], 0.5 * a[0]}};
      }
    } else {
      const Vec3 a = x[c[0]] - o, b = x[c[1]] - o, d = x[c[2]] - o;
      V += dot(a, cross(b, d)) / 6.0;
      if (grad) {
        // dV/dx_i = 1/6 sum_faces (x_j - x_i) x (x_k - x_i), exact on a closed surface
        const Vec3 N = cross(b - a, d - a) / 6.0;
        (*grad)[c[0]] += N;
        (*grad)[c[1]] += N;
        (*grad)[c[2]] += N;
      }
    }
  }
  return V;
}

namespace {
template <int Dim>
void require_closed(const Membrane<Dim>& m, const char* style) {
  VELUM_CHECK(m.topology().closed(),
              "{}: needs a closed membrane ({}), but this mesh is open ({} boundary nodes)", style,
              Dim == 2 ? "a loop" : "a surface without boundary",
              m.topology().boundary_nodes().size());
}
} // namespace

// ---------------------------------------------------------------- area/local

const ParamSpec<AreaLocalParams>& AreaLocalParams::spec() {
  using P = AreaLocalParams;
  static const ParamSpec<P> s("area/local", "Local area springs on every triangle (thesis 2.26)",
                              [](ParamSpec<P>& d) {
                                d.number("ka", &P::ka)
                                    .required()
                                    .greater_than(0)
                                    .unit("N/m")
                                    .doc("local area modulus")
                                    .expect("an area modulus > 0 [N/m]");
                              });
  return s;
}
AreaLocalParams AreaLocalParams::from(const ParamTable& t) {
  return spec().read(t);
}
AreaLocal::AreaLocal(const Membrane<3>& rest, const Params& p) : ka_(p.ka) {
  const auto& topo = rest.topology();
  const auto A0 = cell_measures(topo, rest.positions());
  for (std::size_t i = 0; i < A0.size(); ++i) tri_.push_back({topo.cells()[i], A0[i]});
  part_.emplace(tri_, topo.n_nodes(), [](const T& t) { return t.v; });
}
std::vector<ParamTable> AreaLocal::examples() {
  return {{{"ka", 1.3}}};
}
double AreaLocal::energy(std::span<const Vec3> x) const {
  double e = 0.0, dEdA = 0.0;
  for (const auto& t : tri_) {
    const auto [a, b, c] = t.v;
    e += law::relative_penalty(ka_, law::triangle_area(x[a], x[b], x[c], nullptr), t.A0, dEdA);
  }
  return e;
}
void AreaLocal::add_forces(std::span<const Vec3> x, std::span<Vec3> f) const {
  part_->for_each([&](std::size_t i) {
    const auto [a, b, c] = tri_[i].v;
    std::array<Vec3, 3> g;
    double dEdA = 0.0;
    law::relative_penalty(ka_, law::triangle_area(x[a], x[b], x[c], &g), tri_[i].A0, dEdA);
    f[a] -= g[0] * dEdA; // method (S.12)
    f[b] -= g[1] * dEdA;
    f[c] -= g[2] * dEdA;
  });
}

// ---------------------------------------------------------------- area/global

const ParamSpec<AreaGlobalParams>& AreaGlobalParams::spec() {
  using P = AreaGlobalParams;
  static const ParamSpec<P> s("area/global", "Total area (2D: length) constraint energy",
                              [](ParamSpec<P>& d) {
                                d.number("kA", &P::kA)
                                    .required()
                                    .greater_than(0)
                                    .unit("N/m")
                                    .doc("global area modulus (2D: N)")
                                    .expect("an area modulus > 0");
                                d.number("A0", &P::A0)
                                    .at_least(0)
                                    .unit("m^2")
                                    .doc("target area (2D: length); 0 = rest value")
                                    .expect("a target area > 0 (0 = rest area)");
                              });
  return s;
}
AreaGlobalParams AreaGlobalParams::from(const ParamTable& t) {
  return spec().read(t);
}
template <int Dim>
AreaGlobal<Dim>::AreaGlobal(const Membrane<Dim>& rest, const Params& p)
    : topo_(rest.topology_ptr()), kA_(p.kA), A0_(p.A0), target_is_rest_(p.A0 == 0.0) {
  if (target_is_rest_) A0_ = rest.measure();
}
template <int Dim>
std::vector<ParamTable> AreaGlobal<Dim>::examples() {
  return {{{"kA", 2.0}}};
}
template <int Dim>
double AreaGlobal<Dim>::energy(std::span<const VecD> x) const {
  double dEdA = 0.0;
  return law::relative_penalty(kA_, total_measure<Dim>(*topo_, x, nullptr), A0_, dEdA);
}
template <int Dim>
void AreaGlobal<Dim>::add_forces(std::span<const VecD> x, std::span<VecD> f) const {
  std::vector<VecD> g(x.size(), VecD{});
  double dEdA = 0.0;
  law::relative_penalty(kA_, total_measure<Dim>(*topo_, x, &g), A0_, dEdA);
  for (std::size_t i = 0; i < x.size(); ++i) f[i] -= g[i] * dEdA;
}

// ---------------------------------------------------------------- volume/global

const ParamSpec<VolumeGlobalParams>& VolumeGlobalParams::spec() {
  using P = VolumeGlobalParams;
  static const ParamSpec<P> s("volume/global",
                              "Enclosed volume (2D: area) energy of a closed membrane",
                              [](ParamSpec<P>& d) {
                                d.number("kV", &P::kV)
                                    .required()
                                    .greater_than(0)
                                    .unit("Pa")
                                    .doc("volume modulus (2D: N/m)")
                                    .expect("a volume modulus > 0");
                                d.number("V0", &P::V0)
                                    .at_least(0)
                                    .unit("m^3")
                                    .doc("target volume (2D: area); 0 = rest value")
                                    .expect("a target volume > 0 (0 = rest volume)");
                              });
  return s;
}
VolumeGlobalParams VolumeGlobalParams::from(const ParamTable& t) {
  return spec().read(t);
}
template <int Dim>
VolumeGlobal<Dim>::VolumeGlobal(const Membrane<Dim>& rest, const Params& p)
    : topo_(rest.topology_ptr()), kV_(p.kV), V0_(p.V0), target_is_rest_(p.V0 == 0.0) {
  require_closed(rest, name);
  if (target_is_rest_) V0_ = enclosed_volume<Dim>(*topo_, rest.positions(), nullptr);
  VELUM_CHECK(V0_ > 0.0,
              "volume/global: the rest volume is {} <= 0: orient the mesh with outward normals "
              "(2D: counter-clockwise)",
              V0_);
}
template <int Dim>
std::vector<ParamTable> VolumeGlobal<Dim>::examples() {
  return {{{"kV", 5.0}}};
}
template <int Dim>
double VolumeGlobal<Dim>::energy(std::span<const VecD> x) const {
  double d = 0.0;
  return law::relative_penalty(kV_, enclosed_volume<Dim>(*topo_, x, nullptr), V0_, d);
}
template <int Dim>
void VolumeGlobal<Dim>::add_forces(std::span<const VecD> x, std::span<VecD> f) const {
  std::vector<VecD> g(x.size(), VecD{});
  double d = 0.0;
  law::relative_penalty(kV_, enclosed_volume<Dim>(*topo_, x, &g), V0_, d);
  for (std::size_t i = 0; i < x.size(); ++i) f[i] -= g[i] * d;
}

// ---------------------------------------------------------------- load/pressure

const ParamSpec<PressureParams>& PressureParams::spec() {
  using P = PressureParams;
  static const ParamSpec<P> s(
      "load/pressure", "Uniform pressure difference on a closed membrane (energy −pV)",
      [](ParamSpec<P>& d) {
        d.number("p", &P::p).required().unit("Pa").doc("pressure difference, > 0 inflates");
        d.number("b", &P::b)
            .greater_than(0)
            .unit("m")
            .doc("span width (2D)")
            .expect("a span width > 0 [m]");
      });
  return s;
}
PressureParams PressureParams::from(const ParamTable& t) {
  return spec().read(t);
}
template <int Dim>
Pressure<Dim>::Pressure(const Membrane<Dim>& rest, const Params& p)
    : topo_(rest.topology_ptr()), scale_(Dim == 2 ? p.p * p.b : p.p) {
  require_closed(rest, name);
}
template <int Dim>
std::vector<ParamTable> Pressure<Dim>::examples() {
  return {{{"p", 0.8}}};
}
template <int Dim>
double Pressure<Dim>::energy(std::span<const VecD> x) const {
  return -scale_ * enclosed_volume<Dim>(*topo_, x, nullptr); // method (S.18)
}
template <int Dim>
void Pressure<Dim>::add_forces(std::span<const VecD> x, std::span<VecD> f) const {
  std::vector<VecD> g(x.size(), VecD{});
  enclosed_volume<Dim>(*topo_, x, &g);
  for (std::size_t i = 0; i < x.size(); ++i) f[i] += g[i] * scale_;
}

template double total_measure<2>(const mesh::Topology<2>&, std::span<const Vec2>,
                                 std::vector<Vec2>*);
template double total_measure<3>(const mesh::Topology<3>&, std::span<const Vec3>,
                                 std::vector<Vec3>*);
template double enclosed_volume<2>(const mesh::Topology<2>&, std::span<const Vec2>,
                                   std::vector<Vec2>*);
template double enclosed_volume<3>(const mesh::Topology<3>&, std::span<const Vec3>,
                                   std::vector<Vec3>*);
template class AreaGlobal<2>;
template class AreaGlobal<3>;
template class VolumeGlobal<2>;
template class VolumeGlobal<3>;
template class Pressure<2>;
template class Pressure<3>;

} // namespace velum::structure
