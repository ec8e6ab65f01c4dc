#include "velum/sim/membrane_setup.hpp"

#include "velum/core/memory.hpp"
#include "velum/io/mesh_io.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/structure/forces/area_volume.hpp"
#include "velum/structure/forces/membrane_viscosity.hpp"
#include "velum/structure/term_schema.hpp"
#include "velum/structure/terms.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

namespace velum::sim {

namespace {

// Nodes the generator of mesh table `m` makes (0 for a file: its size is the file's).
double generated_nodes(const config::Node& m, const std::string& kind) {
  if (kind == "line" || kind == "circle") return static_cast<double>(m.get<int>("n_nodes"));
  if (kind == "rectangle")
    return static_cast<double>(mesh::rectangle_nodes(
        m.get<int>("nx"), m.get<int>("ny"), mesh::parse_split(m.get<std::string>("split"))));
  if (kind == "icosphere" || kind == "biconcave")
    return 10.0 * std::pow(4.0, m.get<int>("level")) + 2.0;
  return 0.0;
}

// The key of mesh table `m` that sets its size, for messages.
const char* size_key(const std::string& kind) {
  return kind == "rectangle"                            ? "nx"
         : (kind == "icosphere" || kind == "biconcave") ? "level"
                                                        : "n_nodes";
}

template <int Dim>
mesh::Mesh<Dim> generate(const config::Node& m, const std::string& kind) {
  if constexpr (Dim == 2) {
    if (kind == "line") {
      const Vec2 a = m.get<Vec2>("start"), b = m.get<Vec2>("end");
      if (a == b) m.fail("end", "a line needs end != start");
      return mesh::line(m.get<int>("n_nodes"), a, b);
    }
    if (kind == "circle")
      return mesh::circle(m.get<int>("n_nodes"), m.get<Vec2>("centre"), m.get<double>("radius"));
  } else {
    if (kind == "rectangle") {
      try {
        return mesh::rectangle(m.get<int>("nx"), m.get<int>("ny"), m.get<Vec3>("origin"),
                               m.get<Vec3>("edge_u"), m.get<Vec3>("edge_v"),
                               mesh::parse_split(m.get<std::string>("split")));
      } catch (const Error& e) {
        m.fail("edge_u", e.what());
      }
    }
    if (kind == "icosphere")
      return mesh::icosphere(m.get<int>("level"), m.get<Vec3>("centre"), m.get<double>("radius"));
    if (kind == "biconcave")
      return mesh::biconcave(m.get<int>("level"), m.get<Vec3>("centre"), m.get<double>("radius"),
                             m.get<double>("cap_fraction"));
  }
  m.fail("kind", fmt::format("mesh kind '{}' makes a {}D membrane, but the case has dimension = {}",
                             kind, Dim == 2 ? 3 : 2, Dim));
}

} // namespace

double membrane_bytes_per_node(int dim) {
  // Peak resident memory of `velum run` per membrane node (mesh, model, integrator, outputs),
  // measured with GNU time over one step: 1017 B (2D line, 10^5 vs 10^6 nodes), 1733 B (3D
  // rectangle, 300² vs 1000² cells, two force terms); rounded up.
  return dim == 2 ? 1100.0 : 1900.0;
}

template <int Dim>
mesh::Mesh<Dim> make_mesh(const config::Node& m, const std::filesystem::path& case_dir,
                          double bytes_per_node, double* tally) {
  const std::string kind = m.get<std::string>("kind");
  if (kind == "file") {
    std::filesystem::path p = m.get<std::string>("path");
    if (p.is_relative()) p = case_dir / p;
    std::filesystem::path patches = m.get<std::string>("patches");
    if (!patches.empty() && patches.is_relative()) patches = case_dir / patches;
    mesh::Mesh<Dim> mesh;
    try {
      mesh = io::read_mesh<Dim>(p, patches);
      mesh::check_geometry(mesh, p.string());
    } catch (const Error& e) {
      m.fail("path", e.what());
    }
    return mesh;
  }
  // Refused before anything is allocated.
  const double nodes = generated_nodes(m, kind);
  if (const std::string s =
          memory_shortfall(nodes * bytes_per_node,
                           fmt::format("{:.4g} nodes × {:g} bytes per node", nodes, bytes_per_node),
                           tally ? *tally : 0.0);
      !s.empty())
    m.fail(size_key(kind), "the mesh " + s + "; use fewer nodes");
  if (tally) *tally += nodes * bytes_per_node;
  mesh::Mesh<Dim> mesh = generate<Dim>(m, kind);
  try {
    mesh::check_geometry(mesh, fmt::format("the {} mesh", kind));
  } catch (const Error& e) {
    m.fail(e.what());
  }
  return mesh;
}

template mesh::Mesh<2> make_mesh<2>(const config::Node&, const std::filesystem::path&, double,
                                    double*);
template mesh::Mesh<3> make_mesh<3>(const config::Node&, const std::filesystem::path&, double,
                                    double*);

namespace {

structure::MassParams mass_params(const config::Node& n) {
  structure::MassParams p;
  p.distribution = n.get<std::string>("distribution") == "equal"
                       ? structure::MassDistribution::equal
                       : structure::MassDistribution::lumped;
  p.total = n.get<double>("total");
  p.density = n.get<double>("density");
  p.thickness = n.get<double>("thickness");
  p.width = n.get<double>("width");
  if (p.total <= 0.0 && (p.density <= 0.0 || p.thickness <= 0.0))
    n.fail("a membrane needs a mass: give total > 0, or density > 0 and thickness > 0");
  return p;
}

} // namespace

template <int Dim>
std::string connectivity_key(const mesh::Topology<Dim>& topology) {
  // What a Topology is built from (from_cells): the node count, the cells, the patches; bytes
  // compared exactly by the cache's map.
  std::string key;
  auto put = [&key](const void* p, std::size_t n) { key.append(static_cast<const char*>(p), n); };
  const int n = topology.n_nodes();
  put(&n, sizeof n);
  put(topology.cells().data(),
      topology.cells().size() * sizeof(typename mesh::Topology<Dim>::Cell));
  for (const auto& [name, nodes] : topology.patches()) {
    const std::size_t sizes[2] = {name.size(), nodes.size()};
    put(sizes, sizeof sizes);
    key += name;
    put(nodes.data(), nodes.size() * sizeof(int));
  }
  return key;
}

template std::string connectivity_key<2>(const mesh::Topology<2>&);
template std::string connectivity_key<3>(const mesh::Topology<3>&);

int auto_substeps(int requested, double omega_max, double dt) {
  if (requested > 0) return requested;
  const double k = std::ceil(omega_max * dt / 1.0); // in double: ω_max·dt may exceed any int
  VELUM_CHECK(k <= kMaxAutoSubsteps,
              "the automatic sub-cycling needs {:.3g} structural steps per time step (ω_max·dt = "
              "{:.3g} rad with ω_max = {:.3g} rad/s, dt = {:g} s), more than {:g}: a time step "
              "would take minutes and an interrupt would wait for it. The membrane is far too "
              "light or too stiff for run.dt: check mass and stiffness, lower run.dt, or set "
              "substeps explicitly",
              k, omega_max * dt, omega_max, dt, kMaxAutoSubsteps);
  return std::max(1, static_cast<int>(k));
}

template <int Dim>
MembraneSetup<Dim>
build_membrane(const config::Node& t, const std::filesystem::path& case_dir,
               std::map<std::string, std::shared_ptr<const mesh::Topology<Dim>>>& topology_cache,
               double dt, double* tally) {
  MembraneSetup<Dim> s;
  s.name = t.get<std::string>("name");
  mesh::Mesh<Dim> mesh = make_mesh<Dim>(t["mesh"], case_dir, membrane_bytes_per_node(Dim), tally);
  // Membranes with the same connectivity (cells and patches), whatever their place, size or
  // mesh table, keep one copy of it (thesis fig. 3.7).
  const std::string key = connectivity_key(*mesh.topology);
  auto [it, inserted] = topology_cache.try_emplace(key, mesh.topology);
  if (!inserted) mesh.topology = it->second;

  structure::Membrane<Dim> membrane(mesh.topology, mesh.points);
  const auto coupling = t.get<std::string>("coupling");
  s.with_fluid = coupling != "direct";
  s.penalty = coupling == "penalty";
  if (s.with_fluid) {
    // No mass of its own (penalty: the mass rides on the ghosts): unit masses per length or
    // area, which only the stiffness estimate of (I.27) reads (K_max = ω_max² m).
    if (!s.penalty)
      for (const std::string& k : t["mass"].keys())
        if (t["mass"][k].origin().find("(default)") == std::string::npos)
          t["mass"].fail(k, "a massless membrane (coupling = \"massless\") has no mass: remove "
                            "the key, or coupling = \"penalty\" for a light membrane");
    if (!t.array("bc").empty())
      t.fail("bc", fmt::format("a membrane with coupling = \"{}\" moves with the fluid, which "
                               "cannot hold a pinned node: remove [[membrane.bc]], or "
                               "coupling = \"direct\"",
                               coupling));
  }
  s.hold_volume = t.get<bool>("hold_volume");
  s.hold_area = t.get<bool>("hold_area");
  // (I.31), (I.32): both holds correct the velocity a membrane takes from the fluid, and both
  // rest on Σ g = 0 and Σ X × g = 0, the measures of a closed membrane.
  for (const auto& [hold_key, held, what, penalty] :
       {std::tuple{"hold_volume", s.hold_volume, "volume", "volume/global"},
        std::tuple{"hold_area", s.hold_area, "area", "area/global"}}) {
    if (!held) continue;
    if (!s.with_fluid)
      t.fail(hold_key, fmt::format("the {} hold corrects the velocity a membrane takes from the "
                                   "fluid: set coupling = \"massless\" or \"penalty\", or remove "
                                   "the key (a direct membrane holds its {} with {})",
                                   what, what, penalty));
    if (!mesh.topology->closed())
      t.fail(hold_key, fmt::format("membrane '{}' is open: the {} hold is for a closed membrane",
                                   s.name, what));
  }
  if (s.penalty) {
    s.penalty_stiffness = t.get<double>("penalty_stiffness");
  } else if (t["penalty_stiffness"].origin().find("(default)") == std::string::npos) {
    t.fail("penalty_stiffness", "the ghosts' springs belong to coupling = \"penalty\": remove "
                                "the key, or set coupling = \"penalty\"");
  }
  // The stiffness estimate of (I.27) for a membrane moved with the fluid reads unit masses per
  // length or area (K_max = ω_max² m); the terms that read masses (load/gravity) see the real
  // ones of a penalty membrane, its ghosts' (I.28).
  structure::MassParams unit;
  unit.total = membrane.measure();
  const structure::MassParams mass =
      s.with_fluid && !s.penalty ? unit : mass_params(t["mass"]); // fails at its own key
  try {
    membrane.set_masses(mass);
  } catch (const Error& e) {
    t["mass"].fail(e.what());
  }
  structure::Model<Dim> model(std::move(membrane));
  for (const config::Node& f : t.array("force")) {
    if (s.with_fluid && !s.penalty && f.get<std::string>("style") == "load/gravity")
      f.fail("style", "a massless membrane has no mass for gravity to act on: give it its mass "
                      "with coupling = \"penalty\", or remove the term");
    try {
      model.add(f.get<std::string>("style"), structure::to_param_table(f));
    } catch (const Error& e) {
      f.fail("style", e.what());
    }
  }
  for (const config::Node& bc : t.array("bc")) {
    try {
      const auto kind = bc.get<std::string>("kind");
      const auto patch = bc.get<std::string>("patch");
      if (kind == "pin")
        model.membrane().pin_patch(patch);
      else if (kind == "pin_two_rows")
        model.membrane().pin_two_rows(patch);
      else
        model.clamp_patch(patch); // after the force terms, whose ghost hinges it adds (S.28)
    } catch (const Error& e) {
      bc.fail("patch", e.what());
    }
  }
  if (const auto v = t["initial"].get_optional<std::vector<double>>("velocity")) {
    if (v->size() != static_cast<std::size_t>(Dim))
      t["initial"].fail("velocity", fmt::format("needs {} components in {}D", Dim, Dim));
    Vec<Dim> u;
    for (int d = 0; d < Dim; ++d) u[d] = (*v)[static_cast<std::size_t>(d)];
    auto& m = model.membrane();
    for (int i = 0; i < m.n_nodes(); ++i)
      if (!m.is_pinned(i)) m.velocities()[static_cast<std::size_t>(i)] = u;
  }
  if (const auto f = t["initial"].get_optional<std::vector<double>>("stretch")) {
    if (f->size() != static_cast<std::size_t>(Dim))
      t["initial"].fail("stretch", fmt::format("needs {} components in {}D", Dim, Dim));
    for (double v : *f)
      if (!(v > 0.0) || !std::isfinite(v))
        t["initial"].fail("stretch", fmt::format("the factors must be positive, not {}", v));
    auto& x = model.membrane().positions();
    Vec<Dim> c{};
    for (const auto& xi : x) c += xi;
    c /= static_cast<double>(x.size());
    for (auto& xi : x)
      for (int d = 0; d < Dim; ++d)
        xi[d] = c[d] + (*f)[static_cast<std::size_t>(d)] * (xi[d] - c[d]);
  }
  s.integrator = t.get<std::string>("integrator");
  std::vector<double> masses; // a penalty membrane's, the ghosts' (I.28), while the estimate runs
  if (s.penalty) {
    masses = model.membrane().masses();
    model.membrane().set_masses(unit);
  }
  try {
    s.omega_max = structure::max_frequency(model);
  } catch (const Error& e) {
    t.fail("force",
           fmt::format("membrane '{}': {} (give it a spring or bending term)", s.name, e.what()));
  }
  if (s.with_fluid) {
    s.stiffness_max = s.omega_max * s.omega_max * unit.total / model.membrane().n_nodes();
    if constexpr (Dim == 3)
      for (const auto& term : model.terms())
        if (const auto* a = dynamic_cast<const structure::AreaGlobal<3>*>(term.get());
            a && !s.hold_area) // held (I.32), the penalty's whole-membrane mode is gone
          s.area_modulus += a->modulus();
    for (const auto& term : model.terms())
      if (const auto* v = dynamic_cast<const structure::MembraneViscosity<Dim>*>(term.get()))
        s.membrane_viscosity += v->gamma_c();
    s.substeps = 1;
    if (s.penalty) model.membrane().masses() = std::move(masses);
  } else {
    try {
      for (const auto& term : model.terms())
        s.damping_rate += term->max_damping_rate(model.membrane().masses());
      // (S.43) the damping's rate limits the explicit step as ω_max does.
      s.substeps = auto_substeps(t.get<int>("substeps"), std::max(s.omega_max, s.damping_rate), dt);
    } catch (const Error& e) {
      t.fail("substeps", fmt::format("membrane '{}': {}", s.name, e.what()));
    }
  }
  s.reference = model.membrane().positions();
  if (s.hold_volume) {
    s.volume_target =
        structure::enclosed_volume<Dim>(model.membrane().topology(), s.reference, nullptr);
    if (!(s.volume_target > 0.0))
      t.fail("hold_volume", fmt::format("membrane '{}' encloses a volume of {} <= 0 at t = 0: "
                                        "orient its mesh with outward normals",
                                        s.name, s.volume_target));
  }
  if (s.hold_area)
    s.area_target =
        structure::total_measure<Dim>(model.membrane().topology(), s.reference, nullptr);
  s.solver = std::make_unique<structure::SolverInterface<Dim>>(
      std::move(model),
      typename structure::SolverInterface<Dim>::Settings{s.integrator, s.substeps});
  return s;
}

template MembraneSetup<2>
build_membrane<2>(const config::Node&, const std::filesystem::path&,
                  std::map<std::string, std::shared_ptr<const mesh::Topology<2>>>&, double,
                  double*);
template MembraneSetup<3>
build_membrane<3>(const config::Node&, const std::filesystem::path&,
                  std::map<std::string, std::shared_ptr<const mesh::Topology<3>>>&, double,
                  double*);

} // namespace velum::sim
