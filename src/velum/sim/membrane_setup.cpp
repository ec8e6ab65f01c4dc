#include "velum/sim/membrane_setup.hpp"

#include "velum/io/mesh_io.hpp"
#include "velum/mesh/generators.hpp"
#include "velum/structure/term_schema.hpp"
#include "velum/structure/terms.hpp"

#include <algorithm>
#include <cmath>

namespace velum::sim {

template <int Dim>
mesh::Mesh<Dim> make_mesh(const config::Node& m, const std::filesystem::path& case_dir) {
  const std::string kind = m.get<std::string>("kind");

  if (kind == "file") {
    std::filesystem::path p = m.get<std::string>("path");
    if (p.is_relative()) p = case_dir / p;
    std::filesystem::path patches = m.get<std::string>("patches");
    if (!patches.empty() && patches.is_relative()) patches = case_dir / patches;
    try {
      return io::read_mesh<Dim>(p, patches);
    } catch (const Error& e) {
      m.fail("path", e.what());
    }
  }
  if constexpr (Dim == 2) {
    if (kind == "line")
      return mesh::line(m.get<int>("n_nodes"), m.get<Vec2>("start"), m.get<Vec2>("end"));
    if (kind == "circle")
      return mesh::circle(m.get<int>("n_nodes"), m.get<Vec2>("centre"), m.get<double>("radius"));
  } else {
    if (kind == "rectangle")
      return mesh::rectangle(m.get<int>("nx"), m.get<int>("ny"), m.get<Vec3>("origin"),
                             m.get<Vec3>("edge_u"), m.get<Vec3>("edge_v"),
                             mesh::parse_split(m.get<std::string>("split")));
    if (kind == "icosphere")
      return mesh::icosphere(m.get<int>("level"), m.get<Vec3>("centre"), m.get<double>("radius"));
  }
  m.fail("kind", fmt::format("mesh kind '{}' makes a {}D membrane, but the case has dimension = {}",
                             kind, Dim == 2 ? 3 : 2, Dim));
}

template mesh::Mesh<2> make_mesh<2>(const config::Node&, const std::filesystem::path&);
template mesh::Mesh<3> make_mesh<3>(const config::Node&, const std::filesystem::path&);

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

int auto_substeps(int requested, double omega_max, double dt) {
  if (requested > 0) return requested;
  return std::max(1, static_cast<int>(std::ceil(omega_max * dt / 1.0)));
}

template <int Dim>
MembraneSetup<Dim>
build_membrane(const config::Node& t, const std::filesystem::path& case_dir,
               std::map<std::string, std::shared_ptr<const mesh::Topology<Dim>>>& topology_cache,
               double dt) {
  MembraneSetup<Dim> s;
  s.name = t.get<std::string>("name");
  mesh::Mesh<Dim> mesh = make_mesh<Dim>(t["mesh"], case_dir);
  // Identical mesh tables give identical connectivity: keep one copy (thesis fig. 3.7).
  const std::string key = t["mesh"].to_toml_value();
  auto [it, inserted] = topology_cache.try_emplace(key, mesh.topology);
  if (!inserted) mesh.topology = it->second;

  structure::Membrane<Dim> membrane(mesh.topology, mesh.points);
  try {
    membrane.set_masses(mass_params(t["mass"]));
  } catch (const Error& e) {
    t["mass"].fail(e.what());
  }
  structure::Model<Dim> model(std::move(membrane));
  for (const config::Node& f : t.array("force")) {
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
  s.integrator = t.get<std::string>("integrator");
  s.omega_max = structure::max_frequency(model);
  s.substeps = auto_substeps(t.get<int>("substeps"), s.omega_max, dt);
  s.reference = model.membrane().positions();
  s.solver = std::make_unique<structure::SolverInterface<Dim>>(
      std::move(model),
      typename structure::SolverInterface<Dim>::Settings{s.integrator, s.substeps});
  return s;
}

template MembraneSetup<2>
build_membrane<2>(const config::Node&, const std::filesystem::path&,
                  std::map<std::string, std::shared_ptr<const mesh::Topology<2>>>&, double);
template MembraneSetup<3>
build_membrane<3>(const config::Node&, const std::filesystem::path&,
                  std::map<std::string, std::shared_ptr<const mesh::Topology<3>>>&, double);

} // namespace velum::sim
