#include "velum/sim/simulation.hpp"

#include "velum/core/log.hpp"
#include "velum/core/strings.hpp"
#include "velum/fluid/fluid_schema.hpp"
#include "velum/ibm/forcing.hpp"
#include "velum/io/probes.hpp"
#include "velum/io/series.hpp"
#include "velum/io/summary.hpp"
#include "velum/io/vti_writer.hpp"
#include "velum/mesh/self_intersection.hpp"
#include "velum/mesh/shape.hpp"
#include "velum/sim/progress.hpp"
#include "velum/sim/signal_handler.hpp"
#include "velum/sim/time_series.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <numbers>

namespace velum::sim {

namespace {
const char* axis_name(int d) {
  return d == 0 ? "x" : d == 1 ? "y" : "z";
}
bool is_vector_quantity(const std::string& q) {
  return q == "position" || q == "displacement" || q == "velocity" || q == "fluid_velocity" ||
         q == "hydro_force" || q == "force_coefficient";
}
// Probes of a whole membrane (no node or patch).
bool is_membrane_total(const std::string& q) {
  return q == "hydro_force" || q == "force_coefficient" || q == "hydro_power" ||
         q == "hydro_work" || q.find("energy") != std::string::npos;
}
bool is_fluid_quantity(const std::string& q) {
  return q.rfind("fluid_", 0) == 0;
}

// Checkpoint helpers: Vec<Dim> arrays as flat doubles (bit patterns preserved).
template <int Dim>
std::vector<double> flat(const std::vector<Vec<Dim>>& v) {
  std::vector<double> out(v.size() * Dim);
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < Dim; ++d) out[i * Dim + static_cast<std::size_t>(d)] = v[i][d];
  return out;
}
template <int Dim>
void unflat(const std::vector<double>& in, std::vector<Vec<Dim>>& v) {
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int d = 0; d < Dim; ++d) v[i][d] = in[i * Dim + static_cast<std::size_t>(d)];
}

// Angle between the normals of the two triangles of a 3D hinge (0 when flat).
double hinge_angle(const std::vector<Vec<3>>& x, const mesh::Hinge& h) {
  const auto& a = x[static_cast<std::size_t>(h.nodes[0])];
  const auto& b = x[static_cast<std::size_t>(h.nodes[1])];
  const auto& c = x[static_cast<std::size_t>(h.nodes[2])];
  const auto& d = x[static_cast<std::size_t>(h.nodes[3])];
  // f0 = (a, b, c) and f1 = (b, a, d) counter-clockwise: consistently oriented normals.
  const Vec<3> n0 = cross(b - a, c - a), n1 = cross(a - b, d - b);
  const double den = norm(n0) * norm(n1);
  if (!(den > 0.0)) return std::numbers::pi; // a degenerate triangle counts as folded
  return std::acos(std::clamp(dot(n0, n1) / den, -1.0, 1.0));
}
double triangle_area(const std::vector<Vec<3>>& x, const std::array<int, 3>& t) {
  const auto& a = x[static_cast<std::size_t>(t[0])];
  return 0.5 *
         norm(cross(x[static_cast<std::size_t>(t[1])] - a, x[static_cast<std::size_t>(t[2])] - a));
}
} // namespace

ibm::ForcingParams forcing_params_from_config(const config::Node& fl) {
  ibm::ForcingParams fp;
  fp.kernel = ibm::kernel_from_name(fl["ibm"].get<std::string>("kernel"));
  fp.mdf_iterations = fl["ibm"].get<int>("mdf_iterations");
  fp.mdf_relaxation = fl["ibm"].get<double>("mdf_relaxation");
  fp.stage = ibm::forcing_stage_from_name(fl["ibm"].get<std::string>("stage"));
  fp.method = ibm::forcing_method_from_name(fl["ibm"].get<std::string>("method"));
  fp.feedback_alpha = fl["ibm"].get<double>("feedback_alpha");
  fp.feedback_beta = fl["ibm"].get<double>("feedback_beta");
  return fp;
}

namespace {

// A name that becomes a file name (membranes, bodies: NAME.pvd, NAME_NNNNNN.vtu) or a probe
// column: letters, digits, '_', '-', '.', not starting with '.'.
void check_name(const config::Node& t, const char* what) {
  const std::string name = t.get<std::string>("name");
  const bool ok = !name.empty() && name.size() <= 100 && name.front() != '.' &&
                  std::all_of(name.begin(), name.end(), [](unsigned char ch) {
                    return std::isalnum(ch) || ch == '_' || ch == '-' || ch == '.';
                  });
  if (!ok)
    t.fail("name", fmt::format("a {} name names its output files: 1 to 100 letters, digits, '_', "
                               "'-' or '.', not starting with '.'",
                               what));
}

// A probe column prefix (probe.name) for probes.csv: no comma, quote or control character.
void check_probe_name(const config::Node& p) {
  const std::string name = p.get<std::string>("name");
  if (std::any_of(name.begin(), name.end(),
                  [](unsigned char ch) { return ch == ',' || ch == '"' || ch < 0x20; }))
    p.fail("name", "a probe name heads a column of probes.csv: no comma, quote or line break");
}

// Keys of [fluid] and [coupling] the case sets (in the file or with --set) although it has no
// fluid grid: they would be ignored without a word.
void reject_fluid_keys_without_grid(const config::Node& n) {
  for (const std::string& k : n.keys()) {
    const config::Node& v = n[k];
    if (v.is_table()) {
      reject_fluid_keys_without_grid(v);
    } else if (k != "enabled" && v.origin().find("(default)") == std::string::npos) {
      n.fail(k, "the case has no fluid (fluid.grid.cells is absent), so this key would be "
                "ignored: remove it, or give the fluid a grid");
    }
  }
}

} // namespace

template <int Dim>
Simulation<Dim>::Simulation(const config::Node& c, const std::filesystem::path& case_dir,
                            Build build)
    : case_(c) {
  std::map<std::string, std::shared_ptr<const mesh::Topology<Dim>>> topologies;
  const auto& tables = c.array("membrane");
  const config::Node& fl = c["fluid"];
  const config::Node& run = c["run"];
  if (run.get<double>("end_time") / run.get<double>("dt") > kMaxSteps && fl.get<double>("cfl") == 0)
    run.fail("end_time",
             fmt::format("run.end_time / run.dt = {:.3g} steps, more than {:g}: the "
                         "run would not end; check both values",
                         run.get<double>("end_time") / run.get<double>("dt"), kMaxSteps));
  has_fluid_ = fluid::has_fluid(fl);
  if (has_fluid_) {
    fluid::FluidParams fp = fluid::fluid_params_from_config<Dim>(fl);
    fp.dt = run.get<double>("dt");
    // The direct forcing at the predictor stage reads the predictor u~.
    const ibm::ForcingParams forcing = forcing_params_from_config(fl);
    fp.store_predictor = (!tables.empty() || !c.array("body").empty()) &&
                         forcing.stage == ibm::ForcingStage::predictor &&
                         forcing.method == ibm::ForcingMethod::direct;
    grid_ = fluid::grid_from_config<Dim>(fl); // refuses a grid that cannot fit in memory
    fluid_density_ = fp.density;
    if (build == Build::run) {
      fluid_ = std::make_unique<fluid::NavierStokes<Dim>>(grid_, fp);
      const Vec<Dim> u0 = fluid::initial_velocity_from_config<Dim>(fl);
      fluid_->set_initial([u0](const Vec<Dim>&) { return u0; });
    }
  } else if (tables.empty()) {
    c.fail("membrane", "the case has neither a [[membrane]] nor a fluid grid (fluid.grid.cells)");
  } else {
    reject_fluid_keys_without_grid(fl);
    reject_fluid_keys_without_grid(c["coupling"]);
  }
  // Memory estimated so far: each mesh is checked against what the grid and the earlier meshes
  // leave.
  double tally =
      has_fluid_ ? static_cast<double>(grid_.n_cells()) * fluid::grid_bytes_per_cell(Dim) : 0.0;
  std::vector<std::string> names;
  for (const config::Node& t : tables) {
    check_name(t, "membrane");
    membranes_.push_back(
        build_membrane<Dim>(t, case_dir, topologies, run.get<double>("dt"), &tally));
    const std::string& name = membranes_.back().name;
    if (std::find(names.begin(), names.end(), name) != names.end())
      t.fail("name", fmt::format("two membranes are named '{}'; names must be unique", name));
    names.push_back(name);
  }
  for (const config::Node& t : c.array("body")) {
    if (!has_fluid_) t.fail("a rigid body needs a fluid (fluid.grid.cells)");
    check_name(t, "body");
    bodies_.push_back(build_body<Dim>(t, case_dir, &tally));
    const std::string& name = bodies_.back().body.name();
    if (std::find(names.begin(), names.end(), name) != names.end())
      t.fail("name",
             fmt::format("'{}' names another body or membrane; names must be unique", name));
    names.push_back(name);
  }
  names.resize(membranes_.size()); // membrane probes look up membranes only
  body_loads_.resize(bodies_.size());
  if (has_fluid_ && (!membranes_.empty() || !bodies_.empty())) setup_coupling(fl);
  const config::Node& ct = c["contact"];
  if (ct.get<double>("distance") > 0.0) {
    if (membranes_.size() < 2)
      ct.fail("distance", "contact acts between membranes; the case has one (self-contact is "
                          "not modelled): remove [contact] or add a membrane");
    contact_ =
        std::make_unique<Contact<Dim>>(ct.get<double>("distance"), ct.get<double>("stiffness"));
  }
  for (const auto& s : membranes_)
    contact_force_.emplace_back(static_cast<std::size_t>(s.model().membrane().n_nodes()));
  columns_.push_back("time");
  // A whole-membrane probe with two columns "<prefix>.<a>", "<prefix>.<b>"; the prefix defaults to
  // "<membrane>.<suffix>".
  auto add_pair_probe = [&](const config::Node& p, ProbeSpec& s, const char* suffix, const char* a,
                            const char* b) {
    s.prefix = p.get<std::string>("name");
    if (s.prefix.empty())
      s.prefix = fmt::format("{}.{}", names[static_cast<std::size_t>(s.membrane)], suffix);
    columns_.push_back(fmt::format("{}.{}", s.prefix, a));
    columns_.push_back(fmt::format("{}.{}", s.prefix, b));
    probes_.push_back(std::move(s));
  };
  for (const config::Node& p : c.array("probe")) {
    check_probe_name(p);
    ProbeSpec s;
    const std::string mname = p.get<std::string>("membrane");
    if (!mname.empty()) {
      auto it = std::find(names.begin(), names.end(), mname);
      if (it == names.end()) {
        const std::string hint = did_you_mean(mname, names);
        p.fail("membrane",
               fmt::format("no membrane named '{}'{}; membranes: {}", mname,
                           hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                           join(names)));
      }
      s.membrane = static_cast<int>(it - names.begin());
    }
    s.quantity = p.get<std::string>("quantity");
    if (const std::string bname = p.get<std::string>("body"); !bname.empty()) {
      if (!mname.empty()) p.fail("body", "a probe records one membrane or one body, not both");
      add_body_probe(p, bname, std::move(s));
      continue;
    }
    if (s.quantity == "hydro_moment")
      p.fail("quantity", "hydro_moment is recorded for rigid bodies: name one with body = \"...\"");
    if (is_fluid_quantity(s.quantity)) {
      if (!has_fluid_) p.fail("quantity", "a fluid probe needs a fluid (fluid.grid.cells)");
      if (!p.has("point")) p.fail("quantity", "a fluid probe needs a point = [x, y(, z)]");
      const auto pt = p.get<std::vector<double>>("point");
      if (pt.size() != static_cast<std::size_t>(Dim))
        p.fail("point", fmt::format("needs {} components in a {}D case", Dim, Dim));
      std::copy(pt.begin(), pt.end(), s.point.begin());
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x[d] = pt[static_cast<std::size_t>(d)];
      if (const int d = fluid::outside_axis(grid_, x); d >= 0)
        p.fail("point",
               fmt::format("outside the domain along {} ([{:g}, {:g}] m, not periodic)",
                           axis_name(d), grid_.origin[d], grid_.origin[d] + grid_.length()[d]));
      s.prefix = p.get<std::string>("name");
      if (s.prefix.empty()) s.prefix = fmt::format("{}({})", s.quantity, fmt::join(pt, ","));
      if (s.quantity == "fluid_velocity")
        for (int d = 0; d < Dim; ++d) columns_.push_back(s.prefix + "." + axis_name(d));
      else
        columns_.push_back(s.prefix);
      probes_.push_back(std::move(s));
      continue;
    }
    if (membranes_.empty()) p.fail("quantity", "the case has no membrane to probe");
    if (s.quantity == "force_coefficient") {
      if (!has_fluid_) p.fail("quantity", "a force coefficient needs a fluid (fluid.grid.cells)");
      const double U = p.get<double>("reference_speed");
      s.scale = 2.0 / (fluid_density_ * U * U * p.get<double>("reference_length"));
    }
    const auto& m = membranes_[static_cast<std::size_t>(s.membrane)].model().membrane();
    const int node = p.get<int>("node");
    const std::string patch = p.get<std::string>("patch");
    std::string where;
    if (s.quantity == "membrane_gap") {
      if (membranes_.size() < 2) p.fail("quantity", "membrane_gap needs two or more membranes");
      add_pair_probe(p, s, "gap", "min_distance", "crossings");
      continue;
    }
    if (s.quantity == "slip") {
      if (!has_fluid_) p.fail("quantity", "a slip probe needs a fluid (fluid.grid.cells)");
      add_pair_probe(p, s, "slip", "rms", "max");
      continue;
    }
    if (s.quantity == "shape") {
      try { // closed and oriented (2D counter-clockwise, 3D outward): checked here, not at t = 0
        (void)mesh::equivalent_ellipsoid<Dim>(m.topology(), m.positions());
      } catch (const Error& e) {
        p.fail("quantity", fmt::format("shape of membrane '{}': {}",
                                       names[static_cast<std::size_t>(s.membrane)], e.what()));
      }
      s.prefix = p.get<std::string>("name");
      if (s.prefix.empty())
        s.prefix = fmt::format("{}.shape", names[static_cast<std::size_t>(s.membrane)]);
      std::vector<std::string> cols{"D", "inclination_deg", "a_max"};
      if (Dim == 3) cols.push_back("a_mid");
      cols.insert(cols.end(), {"a_min", Dim == 2 ? "enclosed_area" : "enclosed_volume"});
      for (int d = 0; d < Dim; ++d) cols.push_back(fmt::format("centroid.{}", axis_name(d)));
      cols.push_back("spin");
      for (const auto& col : cols) columns_.push_back(fmt::format("{}.{}", s.prefix, col));
      probes_.push_back(std::move(s));
      continue;
    }
    if (s.quantity == "self_contact") {
      if (Dim != 3) p.fail("quantity", "self_contact needs a 3D (triangle) membrane");
      s.radius = p.get<double>("radius");
      add_pair_probe(p, s, "self_contact", "intersections", "min_gap");
      continue;
    }
    if (is_vector_quantity(s.quantity) && !is_membrane_total(s.quantity)) {
      if (node >= 0) {
        if (node >= m.n_nodes())
          p.fail("node", fmt::format("membrane '{}' has nodes 0..{}",
                                     names[static_cast<std::size_t>(s.membrane)], m.n_nodes() - 1));
        s.nodes = {node};
        where = fmt::format("node{}", node);
      } else if (!patch.empty()) {
        try {
          s.nodes = m.topology().patch(patch);
        } catch (const Error& e) {
          p.fail("patch", e.what());
        }
        where = patch;
      } else {
        p.fail("node", "a position/displacement/velocity probe needs a node (>= 0) or a patch");
      }
    }
    s.prefix = p.get<std::string>("name");
    if (s.prefix.empty())
      s.prefix = fmt::format("{}.{}{}", names[static_cast<std::size_t>(s.membrane)], s.quantity,
                             where.empty() ? "" : "." + where);
    if (is_vector_quantity(s.quantity))
      for (int d = 0; d < Dim; ++d) columns_.push_back(s.prefix + "." + axis_name(d));
    else
      columns_.push_back(s.prefix);
    probes_.push_back(std::move(s));
  }
  history_.resize(columns_.size());
  // The blow-up guard's reference: the rest shape (the mesh as generated).
  max_stretch_ = c["run"].get<double>("max_stretch");
  for (const auto& s : membranes_) {
    const auto& topo = s.model().membrane().topology();
    RestShape r;
    for (const auto& e : topo.edges())
      r.length.push_back(norm(s.reference[static_cast<std::size_t>(e.b)] -
                              s.reference[static_cast<std::size_t>(e.a)]));
    if constexpr (Dim == 3) {
      for (const auto& t : topo.cells()) r.area.push_back(triangle_area(s.reference, t));
      for (const auto& h : topo.hinges()) r.hinge_angle.push_back(hinge_angle(s.reference, h));
    }
    rest_.push_back(std::move(r));
  }
}

template <int Dim>
void Simulation<Dim>::setup_coupling(const config::Node& fl) {
  const auto& g = grid_;
  h_ = g.spacing[0];
  for (int d = 1; d < Dim; ++d)
    if (std::abs(g.spacing[static_cast<std::size_t>(d)] - h_) > 1e-12 * h_)
      fl["grid"].fail("length", "the immersed boundary needs equal spacing on every axis "
                                "(length / cells the same for each axis)");
  const ibm::ForcingParams fp = forcing_params_from_config(fl);
  const config::Node& ibm_node = fl["ibm"];
  if (fp.method == ibm::ForcingMethod::feedback) { // method.md (I.18)-(I.19)
    if (!(fp.feedback_beta > 0.0))
      ibm_node.fail("feedback_beta", "feedback forcing needs a damping gain > 0 [1/s] (without "
                                     "it the explicit law (I.19) is not stable); see "
                                     "docs/method/ibm.md (I.18) for Huang's gains");
    if (fp.mdf_iterations != 0)
      ibm_node.fail("mdf_iterations", "the multi-direct-forcing passes belong to direct "
                                      "forcing; set 0 with method = \"feedback\"");
    if (fp.stage != ibm::ForcingStage::predictor)
      ibm_node.fail("stage", "feedback forcing is explicit in u^n and enters the viscous solve; "
                             "set stage = \"predictor\" with method = \"feedback\"");
  } else if (fp.feedback_alpha != 0.0 || fp.feedback_beta != 0.0) {
    ibm_node.fail(fp.feedback_alpha != 0.0 ? "feedback_alpha" : "feedback_beta",
                  "feedback gains act only with method = \"feedback\" (this case uses direct "
                  "forcing)");
  }
  if (fluid_) forcing_ = std::make_unique<ibm::DirectForcing<Dim>>(*fluid_, fp);
  markers_ = std::make_unique<ibm::Markers<Dim>>();
  for (auto& s : membranes_) {
    const auto& m = s.model().membrane();
    markers_->add_body(s.name, mesh::Mesh<Dim>{m.positions(), m.topology_ptr()}, h_);
    const auto n = static_cast<std::size_t>(s.solver->n_markers());
    const auto nn = static_cast<std::size_t>(m.n_nodes());
    MarkerWork w;
    w.position.resize(n);
    w.velocity.resize(n);
    w.volume.resize(n);
    w.load.resize(n);
    w.x_start.resize(nn);
    w.v_mean.resize(nn);
    work_.push_back(std::move(w));
  }
  for (auto& b : bodies_) add_body_markers(b, *markers_, h_); // after the membranes'
  check_markers_inside(); // names membranes as membranes (with or without the solver)
  predict_targets_ = case_["coupling"].get<std::string>("targets") == "predicted";
}

template <int Dim>
void Simulation<Dim>::check_markers_inside() const {
  ibm::check_markers_inside(*markers_, grid_, 0.0, static_cast<int>(membranes_.size()));
}

template <int Dim>
void Simulation<Dim>::predicted_targets(std::size_t b, double dt) {
  // (C.2') a trial step x^n -> x*^{n+1} under the load of the last step (held in the solver),
  // then back to x^n. Targets are the trial step's mean velocity at its midpoint: the fluid is
  // forced with the velocity the membrane will have over this step, not the last one.
  auto& s = *membranes_[b].solver;
  auto& w = work_[b];
  const auto& x = s.membrane().positions();
  s.save(w.snapshot);
  s.advance(dt);
  for (std::size_t i = 0; i < x.size(); ++i) {
    w.v_mean[i] = (x[i] - w.snapshot.x[i]) / dt;
    w.x_start[i] = 0.5 * (x[i] + w.snapshot.x[i]);
  }
  s.restore(w.snapshot);
  const auto& cells = s.membrane().topology().cells();
  for (std::size_t l = 0; l < cells.size(); ++l) {
    Vec<Dim> v{}, p{};
    for (int i : cells[l]) {
      v += w.v_mean[static_cast<std::size_t>(i)];
      p += w.x_start[static_cast<std::size_t>(i)];
    }
    w.velocity[l] = v / static_cast<double>(Dim);
    w.position[l] = p / static_cast<double>(Dim);
  }
}

template <int Dim>
void Simulation<Dim>::apply_contact() {
  // Views into the membranes' arrays; the vectors keep their capacity (no allocation per step).
  contact_x_.clear();
  contact_f_.clear();
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    contact_x_.emplace_back(membranes_[b].model().membrane().positions());
    std::fill(contact_force_[b].begin(), contact_force_[b].end(), Vec<Dim>{});
    contact_f_.emplace_back(contact_force_[b]);
  }
  contact_->add_forces(contact_x_, contact_f_);
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    auto& ext = membranes_[b].model().external_forces();
    for (std::size_t i = 0; i < ext.size(); ++i) ext[i] += contact_force_[b][i];
  }
}

namespace {
// Distance from point p to segment [a, b].
template <int Dim>
double point_segment_distance(const Vec<Dim>& p, const Vec<Dim>& a, const Vec<Dim>& b) {
  const Vec<Dim> ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}
// Do the 2D segments [a, b] and [c, d] cross (proper intersection: strict sign changes)?
bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
  };
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  return o1 * o2 < 0.0 && o3 * o4 < 0.0;
}
} // namespace

template <int Dim>
std::pair<double, long> Simulation<Dim>::membrane_gap(std::size_t b) const {
  // Brute force over node–edge pairs: a diagnostic, sampled at probe times only.
  const auto& m = membranes_[b].model().membrane();
  double dmin = std::numeric_limits<double>::infinity();
  long crossings = 0;
  for (std::size_t o = 0; o < membranes_.size(); ++o) {
    if (o == b) continue;
    const auto& q = membranes_[o].model().membrane();
    const auto& edges = q.topology().edges();
    for (const auto& x : m.positions())
      for (const auto& e : edges)
        dmin =
            std::min(dmin, point_segment_distance<Dim>(x, q.positions()[e.a], q.positions()[e.b]));
    if constexpr (Dim == 2)
      for (const auto& e : m.topology().edges())
        for (const auto& f : edges)
          crossings += segments_cross(m.positions()[e.a], m.positions()[e.b], q.positions()[f.a],
                                      q.positions()[f.b]);
  }
  return {dmin, crossings};
}

template <int Dim>
const std::vector<double>& Simulation<Dim>::history(std::string_view name) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) {
    const std::string hint = did_you_mean(name, columns_);
    throw Error(fmt::format("no probe column '{}'{}", name,
                            hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
  }
  return history_[static_cast<std::size_t>(it - columns_.begin())];
}

template <int Dim>
std::vector<double> Simulation<Dim>::sample() const {
  std::vector<double> row{t_};
  for (const ProbeSpec& p : probes_) {
    if (is_fluid_quantity(p.quantity)) {
      Vec<Dim> x;
      for (int d = 0; d < Dim; ++d) x[d] = p.point[static_cast<std::size_t>(d)];
      if (p.quantity == "fluid_velocity") {
        const Vec<Dim> u = fluid_->sample_velocity(x);
        for (int d = 0; d < Dim; ++d) row.push_back(u[d]);
      } else {
        row.push_back(fluid_->sample_pressure(x) * fluid_->params().density);
      }
      continue;
    }
    if (p.body >= 0) {
      sample_body(p, row);
      continue;
    }
    const auto& setup = membranes_[static_cast<std::size_t>(p.membrane)];
    const auto& m = setup.model().membrane();
    if (p.quantity == "hydro_force" || p.quantity == "force_coefficient") {
      // The hydrodynamic part of the external load (the contact force subtracted; zero when off).
      Vec<Dim> f{};
      const auto& ext = setup.model().external_forces();
      const auto& con = contact_force_[static_cast<std::size_t>(p.membrane)];
      for (std::size_t i = 0; i < ext.size(); ++i) f += ext[i] - con[i];
      for (int d = 0; d < Dim; ++d) row.push_back(f[d] * p.scale);
    } else if (is_vector_quantity(p.quantity)) {
      Vec<Dim> acc{};
      for (int n : p.nodes) {
        const auto i = static_cast<std::size_t>(n);
        if (p.quantity == "position")
          acc += m.positions()[i];
        else if (p.quantity == "displacement")
          acc += m.positions()[i] - setup.reference[i];
        else
          acc += m.velocities()[i];
      }
      acc /= static_cast<double>(p.nodes.size());
      for (int d = 0; d < Dim; ++d) row.push_back(acc[d]);
    } else if (p.quantity == "hydro_power") {
      double pw = 0.0;
      const auto& ext = setup.model().external_forces();
      const auto& con = contact_force_[static_cast<std::size_t>(p.membrane)];
      for (std::size_t i = 0; i < ext.size(); ++i) pw += dot(ext[i] - con[i], m.velocities()[i]);
      row.push_back(pw);
    } else if (p.quantity == "hydro_work") {
      row.push_back(work_.empty() ? 0.0 : work_[static_cast<std::size_t>(p.membrane)].work);
    } else if (p.quantity == "membrane_gap") {
      const auto g = membrane_gap(static_cast<std::size_t>(p.membrane));
      row.push_back(g.first);
      row.push_back(static_cast<double>(g.second));
    } else if (p.quantity == "slip") {
      // The no-slip residual of the last forcing (C.3): the fluid velocity after the whole step
      // (projection included) at the markers the forcing used, against their targets.
      double rms = 0.0, mx = 0.0;
      const auto& w = work_[static_cast<std::size_t>(p.membrane)];
      if (forcing_ && !w.position.empty() && step_ > 0) {
        const auto u = forcing_->interpolate_velocity(w.position);
        for (std::size_t l = 0; l < u.size(); ++l) {
          const double e = norm(u[l] - w.velocity[l]);
          rms += e * e;
          mx = std::max(mx, e);
        }
        rms = std::sqrt(rms / static_cast<double>(u.size()));
      }
      row.push_back(rms);
      row.push_back(mx);
    } else if (p.quantity == "self_contact") {
      if constexpr (Dim == 3) {
        mesh::SelfIntersectionOptions o;
        o.min_rest_separation = p.radius;
        o.rest = setup.reference;
        const auto r = mesh::self_intersection({m.positions(), m.topology_ptr()}, o);
        row.push_back(static_cast<double>(r.n_intersections));
        row.push_back(r.min_gap);
      }
    } else if (p.quantity == "shape") {
      // The equivalent ellipse / ellipsoid of the enclosed region, method mesh.md (M.3)–(M.6).
      const auto e = mesh::equivalent_ellipsoid<Dim>(m.topology(), m.positions());
      row.push_back(e.deformation);
      row.push_back(e.inclination * 180.0 / std::numbers::pi);
      for (int k = 0; k < Dim; ++k) row.push_back(e.semi_axes[static_cast<std::size_t>(k)]);
      row.push_back(e.volume);
      for (int d = 0; d < Dim; ++d) row.push_back(e.centroid[d]);
      // Spin: the rigid rotation about z through the centroid that fits the node velocities
      // best (least squares), Σ ((x − c) × v)_z / Σ |(x − c)_xy|²: the tank-treading rate,
      // averaged over the whole membrane rather than read off one node.
      double num = 0.0, den = 0.0;
      for (std::size_t i = 0; i < m.positions().size(); ++i) {
        const double rx = m.positions()[i][0] - e.centroid[0];
        const double ry = m.positions()[i][1] - e.centroid[1];
        num += rx * m.velocities()[i][1] - ry * m.velocities()[i][0];
        den += rx * rx + ry * ry;
      }
      row.push_back(den > 0.0 ? num / den : 0.0);
    } else if (p.quantity == "kinetic_energy") {
      row.push_back(m.kinetic_energy());
    } else if (p.quantity == "potential_energy") {
      row.push_back(setup.model().potential_energy(m.positions()));
    } else {
      row.push_back(setup.model().total_energy());
    }
  }
  return row;
}

template <int Dim>
void Simulation<Dim>::add_body_probe(const config::Node& p, const std::string& name, ProbeSpec s) {
  std::vector<std::string> names;
  for (const auto& b : bodies_) names.push_back(b.body.name());
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    const std::string hint = did_you_mean(name, names);
    p.fail("body", fmt::format("no rigid body named '{}'{}; bodies: {}", name,
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                               names.empty() ? "none ([[body]])" : join(names)));
  }
  s.body = static_cast<int>(it - names.begin());
  const std::vector<std::string> known{"hydro_force", "force_coefficient", "hydro_moment",
                                       "position", "velocity"};
  if (std::find(known.begin(), known.end(), s.quantity) == known.end())
    p.fail("quantity",
           fmt::format("a body probe records one of {}, not '{}'", join(known), s.quantity));
  if (s.quantity == "force_coefficient") {
    const double U = p.get<double>("reference_speed");
    s.scale = 2.0 / (fluid_density_ * U * U * p.get<double>("reference_length"));
  }
  s.prefix = p.get<std::string>("name");
  if (s.prefix.empty()) s.prefix = name + "." + s.quantity;
  if (s.quantity == "hydro_moment" && Dim == 2)
    columns_.push_back(s.prefix + ".z"); // a planar body's moment is about z
  else
    for (int d = 0; d < Dim; ++d) columns_.push_back(s.prefix + "." + axis_name(d));
  probes_.push_back(std::move(s));
}

template <int Dim>
void Simulation<Dim>::sample_body(const ProbeSpec& p, std::vector<double>& row) const {
  const auto k = static_cast<std::size_t>(p.body);
  const auto& b = bodies_[k].body;
  const auto& load = body_loads_[k];
  if (p.quantity == "hydro_moment") {
    for (int d = (Dim == 2 ? 2 : 0); d < 3; ++d) row.push_back(load.moment[d]);
    return;
  }
  const Vec<Dim> v = p.quantity == "position"   ? b.centre(t_)
                     : p.quantity == "velocity" ? b.velocity(t_)
                                                : load.force * p.scale; // hydro_force: scale 1
  for (int d = 0; d < Dim; ++d) row.push_back(v[d]);
}

template <int Dim>
void Simulation<Dim>::check_finite() const {
  for (const auto& s : membranes_) {
    const auto& x = s.model().membrane().positions();
    for (std::size_t i = 0; i < x.size(); ++i)
      for (int d = 0; d < Dim; ++d)
        if (!std::isfinite(x[i][d]))
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g}): membrane '{}' node {} has position {} = "
              "{}; reduce run.dt (explicit integrators need dt below ~2/ω_max) or check the "
              "stiffness parameters. The outputs up to the last good step are kept.",
              step_, t_, s.name, i, axis_name(d), x[i][d]));
  }
}

template <int Dim>
void Simulation<Dim>::check_shape() const {
  if (max_stretch_ <= 0.0) return;
  const char* advice =
      "the structure is going unstable or the mesh is tearing. Reduce run.dt, or set "
      "membrane.substeps = 0 (automatic) or higher, or check the stiffness and the loads; raise "
      "run.max_stretch (0 disables this check) if such deformation is physical. The outputs up "
      "to the last good step are kept.";
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    const auto& s = membranes_[b];
    const auto& m = s.model().membrane();
    const auto& x = m.positions();
    const auto& topo = m.topology();
    const auto& r = rest_[b];
    const auto& edges = topo.edges();
    for (std::size_t e = 0; e < edges.size(); ++e) {
      const double len =
          norm(x[static_cast<std::size_t>(edges[e].b)] - x[static_cast<std::size_t>(edges[e].a)]);
      if (len > max_stretch_ * r.length[e])
        throw Error(fmt::format("the state blew up at step {} (t = {:.6g} s): membrane '{}' edge "
                                "{} (nodes {}-{}) is stretched to {:.4g} × its rest length ({:.4g} "
                                "m > run.max_stretch = {:g} × {:.4g} m): {}",
                                step_, t_, s.name, e, edges[e].a, edges[e].b, len / r.length[e],
                                len, max_stretch_, r.length[e], advice));
    }
    if constexpr (Dim == 3) {
      const auto& cells = topo.cells();
      const double min_area = 1.0 / (max_stretch_ * max_stretch_);
      for (std::size_t t = 0; t < cells.size(); ++t) {
        const double a = triangle_area(x, cells[t]);
        if (!(a >= min_area * r.area[t]))
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g} s): membrane '{}' triangle {} (nodes "
              "{}, {}, {}) collapsed to {:.4g} × its rest area ({:.4g} m² < {:.4g} m², i.e. 1 / "
              "run.max_stretch² = 1/{:g}² of the rest area): {}",
              step_, t_, s.name, t, cells[t][0], cells[t][1], cells[t][2], a / r.area[t], a,
              min_area * r.area[t], max_stretch_, advice));
      }
      const auto& hinges = topo.hinges();
      for (std::size_t h = 0; h < hinges.size(); ++h) {
        const double fold = hinge_angle(x, hinges[h]) - r.hinge_angle[h];
        if (fold > 0.5 * std::numbers::pi)
          throw Error(fmt::format(
              "the state blew up at step {} (t = {:.6g} s): membrane '{}' is folded at edge {}-{} "
              "(triangles {} and {}): their normals turned by {:.1f}° relative to the rest shape "
              "(> 90°, an inverted triangle): {}",
              step_, t_, s.name, hinges[h].nodes[0], hinges[h].nodes[1], hinges[h].faces[0],
              hinges[h].faces[1], fold * 180.0 / std::numbers::pi, advice));
      }
    }
  }
}

template <int Dim>
void Simulation<Dim>::check_state() const {
  check_finite();
  check_shape();
}

template <int Dim>
void Simulation<Dim>::save_state(Checkpoint& ck) const {
  ck.dimension = Dim;
  ck.step = step_;
  ck.time = t_;
  ck.reals["sim.scalars"] = {t_, next_output_, next_fluid_};
  ck.ints["sim.step"] = {step_};
  // Probe history, one array per column; the column names must match on restart.
  ck.texts["probes.columns"] = join(columns_, "\n");
  for (std::size_t c = 0; c < history_.size(); ++c)
    ck.reals[fmt::format("probes.{}", c)] = history_[c];
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    const auto& s = membranes_[b];
    const auto& m = s.model().membrane();
    const std::string p = fmt::format("membrane{}.", b);
    ck.texts[p + "name"] = s.name;
    ck.reals[p + "x"] = flat<Dim>(m.positions());
    ck.reals[p + "v"] = flat<Dim>(m.velocities());
    ck.reals[p + "external"] = flat<Dim>(s.model().external_forces());
    ck.reals[p + "time"] = {s.solver->time()};
    ck.reals[p + "contact"] = flat<Dim>(contact_force_[b]);
    if (b < work_.size()) { // the coupling's per-membrane buffers (Simulation::MarkerWork)
      const auto& w = work_[b];
      ck.reals[p + "work.position"] = flat<Dim>(w.position);
      ck.reals[p + "work.velocity"] = flat<Dim>(w.velocity);
      ck.reals[p + "work.volume"] = w.volume;
      ck.reals[p + "work.load"] = flat<Dim>(w.load);
      ck.reals[p + "work.x_start"] = flat<Dim>(w.x_start);
      ck.reals[p + "work.v_mean"] = flat<Dim>(w.v_mean);
      ck.ints[p + "work.have_mean"] = {w.have_mean ? 1 : 0};
      ck.reals[p + "work.work"] = {w.work}; // probe hydro_work
    }
  }
  if (fluid_)
    for (auto& [name, v] : fluid_->state()) ck.reals["fluid." + name] = std::move(v);
  if (forcing_ && forcing_->params().method == ibm::ForcingMethod::feedback) {
    const auto mem = forcing_->feedback_integral(); // (I.18): the feedback law's memory
    std::vector<Vec<Dim>> e(mem.begin(), mem.end());
    if (e.empty()) e.assign(static_cast<std::size_t>(markers_->size()), Vec<Dim>{}); // step 0
    ck.reals["ibm.feedback_integral"] = flat<Dim>(e);
  }
}

template <int Dim>
void Simulation<Dim>::load_state(const Checkpoint& ck) {
  VELUM_CHECK(ck.dimension == Dim, "the checkpoint is of a {}D case, this case is {}D",
              ck.dimension, Dim);
  const auto& sc = ck.real("sim.scalars", 3);
  t_ = sc[0];
  next_output_ = sc[1];
  next_fluid_ = sc[2];
  step_ = static_cast<long>(ck.integers("sim.step", 1)[0]);
  // The header repeats step and time for listings; they must be the state's own (a header
  // edited and its checksum recomputed is refused here).
  VELUM_CHECK(ck.step == step_ &&
                  std::bit_cast<std::uint64_t>(ck.time) == std::bit_cast<std::uint64_t>(t_),
              "the checkpoint's header says step {} at t = {:.17g} s, but the state it carries is "
              "at step {}, t = {:.17g} s: the file was altered; use another checkpoint",
              ck.step, ck.time, step_, t_);
  // With a fixed dt, n steps reach at most n·dt (the last step of a run, and of each run it was
  // extended from, may be shorter).
  const double dt = case_["run"].get<double>("dt");
  VELUM_CHECK(step_ >= 0 && std::isfinite(t_) && t_ >= 0.0 &&
                  (case_["fluid"].get<double>("cfl") > 0.0 ||
                   t_ <= static_cast<double>(step_) * dt * (1.0 + 1e-9)),
              "the checkpoint is at step {} but t = {:.17g} s, beyond step × run.dt = {:.17g} s: "
              "the file was altered or belongs to another case; use another checkpoint",
              step_, t_, static_cast<double>(step_) * dt);
  VELUM_CHECK(ck.text("probes.columns") == join(columns_, "\n"),
              "the checkpoint's probe columns differ from this case's ({}): the checkpoint "
              "belongs to another case",
              join(columns_));
  const std::size_t rows = ck.real("probes.0").size();
  for (std::size_t c = 0; c < history_.size(); ++c)
    history_[c] = ck.real(fmt::format("probes.{}", c), rows);
  VELUM_CHECK(!ck.reals.count(fmt::format("membrane{}.x", membranes_.size())),
              "the checkpoint has more membranes than this case ({})", membranes_.size());
  for (std::size_t b = 0; b < membranes_.size(); ++b) {
    auto& s = membranes_[b];
    auto& m = s.model().membrane();
    const std::string p = fmt::format("membrane{}.", b);
    VELUM_CHECK(ck.text(p + "name") == s.name,
                "the checkpoint's membrane {} is '{}', this case's is '{}'", b, ck.text(p + "name"),
                s.name);
    const std::size_t n = m.positions().size() * Dim;
    unflat<Dim>(ck.real(p + "x", n), m.positions());
    unflat<Dim>(ck.real(p + "v", n), m.velocities());
    unflat<Dim>(ck.real(p + "external", n), s.model().external_forces());
    s.solver->set_time(ck.real(p + "time", 1)[0]);
    unflat<Dim>(ck.real(p + "contact", n), contact_force_[b]);
    if (b < work_.size()) {
      auto& w = work_[b];
      const std::size_t nm = w.position.size() * Dim;
      unflat<Dim>(ck.real(p + "work.position", nm), w.position);
      unflat<Dim>(ck.real(p + "work.velocity", nm), w.velocity);
      w.volume = ck.real(p + "work.volume", w.volume.size());
      unflat<Dim>(ck.real(p + "work.load", nm), w.load);
      unflat<Dim>(ck.real(p + "work.x_start", n), w.x_start);
      unflat<Dim>(ck.real(p + "work.v_mean", n), w.v_mean);
      w.have_mean = ck.integers(p + "work.have_mean", 1)[0] != 0;
      w.work = ck.real(p + "work.work", 1)[0];
    }
  }
  VELUM_CHECK(static_cast<bool>(fluid_) == (ck.reals.count("fluid.scalars") > 0),
              "the checkpoint {} a fluid, this case {}", fluid_ ? "lacks" : "has",
              fluid_ ? "has one" : "has none");
  if (fluid_) {
    typename fluid::NavierStokes<Dim>::StateArrays st;
    for (const auto& [name, v] : ck.reals)
      if (name.rfind("fluid.", 0) == 0) st.emplace_back(name.substr(6), v);
    fluid_->set_state(st);
  }
  if (forcing_ && forcing_->params().method == ibm::ForcingMethod::feedback) {
    VELUM_CHECK(ck.reals.count("ibm.feedback_integral") > 0,
                "the checkpoint lacks the feedback forcing's slip integral: it was written with "
                "fluid.ibm.method = \"direct\"");
    std::vector<Vec<Dim>> e(static_cast<std::size_t>(markers_->size()));
    unflat<Dim>(ck.real("ibm.feedback_integral", e.size() * Dim), e);
    forcing_->set_feedback_integral(std::move(e));
  }
}

template <int Dim>
double Simulation<Dim>::step(double max_dt) {
  ++step_;
  if (!fluid_) {
    auto scope = timers_.scope("structure step");
    if (contact_) {
      for (auto& s : membranes_) s.solver->clear_marker_forces();
      apply_contact();
    }
    for (auto& s : membranes_) s.solver->advance(max_dt);
    t_ += max_dt;
    return max_dt;
  }
  // The stages of docs/method.md (C.1)-(C.6) in order.
  {
    auto scope = timers_.scope("fluid predict");
    fluid_->predict();
  }
  const double t_fluid = fluid_->time(); // t^n (bodies: targets at t^{n+1}, loads over the step)
  if (forcing_) {
    auto scope = timers_.scope("ibm forcing");
    // (C.2) markers and their target velocities from the membranes at t^n.
    for (std::size_t b = 0; b < membranes_.size(); ++b) {
      auto& s = *membranes_[b].solver;
      auto& w = work_[b];
      s.marker_positions(w.position);
      if (predict_targets_) {
        predicted_targets(b, fluid_->dt());
      } else if (w.have_mean) {
        // (C.2) target: the membrane's mean velocity over the last step, (x^n − x^{n−1})/Δt.
        // The sub-cycled stretching modes oscillate faster than the fluid step; their
        // instantaneous velocity at t^n would alias into the forcing and pump energy into them.
        const auto& cells = s.membrane().topology().cells();
        for (std::size_t l = 0; l < cells.size(); ++l) {
          Vec<Dim> v{};
          for (int i : cells[l]) v += w.v_mean[static_cast<std::size_t>(i)];
          w.velocity[l] = v / static_cast<double>(Dim);
        }
      } else {
        s.marker_velocities(w.velocity);
      }
      s.marker_measures(w.volume);
      for (double& v : w.volume) v *= h_; // method.md (I.6): ΔV = h Δs (2D) or h A (3D)
      markers_->set_body(static_cast<int>(b), w.position, w.velocity, w.volume);
    }
    // Rigid bodies: markers and target velocities at t^{n+1} (method.md (I.14)).
    for (const auto& b : bodies_) b.body.place(*markers_, t_fluid + fluid_->dt());
    // (C.3) the forcing before the viscous solve (Uhlmann) or after it (method.md (I.7b)).
    forcing_->before_viscous(*markers_);
  }
  {
    auto scope = timers_.scope("fluid viscous");
    fluid_->solve_viscous();
  }
  if (forcing_) {
    auto scope = timers_.scope("ibm forcing");
    forcing_->after_viscous(*markers_);
  }
  {
    auto scope = timers_.scope("fluid projection");
    fluid_->project();
  }
  fluid_->finish_step();
  const double h = fluid_->dt();
  for (std::size_t k = 0; k < bodies_.size(); ++k) // (I.12), with the internal-fluid term
    body_loads_[k] =
        bodies_[k].body.load(*forcing_, *markers_, fluid_->params().density, t_fluid, t_fluid + h);
  if (forcing_) {
    auto scope = timers_.scope("structure step");
    // (C.5) the load on each membrane is exactly minus the force spread into the fluid:
    // −ρ_f F_l ΔV_l with the same ΔV_l, shared 1/2 (2D) or 1/3 (3D) among the cell's nodes.
    const auto F = forcing_->marker_forces();
    const double rho = fluid_->params().density;
    for (std::size_t b = 0; b < membranes_.size(); ++b) {
      auto& w = work_[b];
      const auto first = static_cast<std::size_t>(markers_->body_first[b]);
      for (std::size_t l = 0; l < w.load.size(); ++l)
        w.load[l] = F[first + l] * (-rho * w.volume[l]);
      membranes_[b].solver->set_marker_forces(w.load);
    }
    if (contact_) apply_contact(); // (C.7) at x^n, held over the step with the load
    for (std::size_t b = 0; b < membranes_.size(); ++b) {
      auto& w = work_[b];
      auto& solver = *membranes_[b].solver;
      const auto& x = solver.membrane().positions();
      w.x_start.assign(x.begin(), x.end());
      solver.advance(h); // (C.6) K sub-steps with the load held
      // The load is held over the step, so its work is exactly F·Δx (the power balance); the
      // hydrodynamic part only (the contact force subtracted).
      const auto& ext = solver.model().external_forces();
      const auto& con = contact_force_[b];
      for (std::size_t i = 0; i < x.size(); ++i) {
        w.v_mean[i] = (x[i] - w.x_start[i]) / h;
        w.work += dot(ext[i] - con[i], x[i] - w.x_start[i]);
      }
      w.have_mean = true;
    }
  }
  t_ += h;
  return h;
}

template <int Dim>
void Simulation<Dim>::write_summary(const std::filesystem::path& out, double wall,
                                    const std::string& status, const std::string& error) {
  // summary.json: every probe column analysed over [t_start, end]; plus run facts. "status"
  // tells a complete run from an interrupted or failed one.
  const config::Node& sm = case_["summary"];
  io::Json summary = io::Json::object();
  summary["status"] = status;
  if (!error.empty()) summary["error"] = error;
  summary["steps"] = step_;
  summary["end_time"] = t_;
  summary["dt"] = fluid_ ? fluid_->dt() : case_["run"].get<double>("dt");
  summary["wall_seconds"] = wall;
  io::Json metrics = io::Json::object();
  metrics_.clear();
  for (std::size_t c = 1; c < columns_.size(); ++c) {
    if (history_[c].empty()) continue;
    const auto st = analyse_signal(history_[0], history_[c], sm.get<double>("t_start"),
                                   sm.get<int>("max_periods"));
    const std::vector<std::pair<std::string, double>> m{
        {"final", history_[c].back()}, {"mean", st.mean},
        {"midrange", st.midrange},     {"amplitude", st.amplitude},
        {"frequency", st.frequency},   {"n_periods", static_cast<double>(st.n_periods)},
        {"t_begin", st.t_begin},       {"t_end", st.t_end}};
    io::Json obj = io::Json::object();
    for (const auto& [k, v] : m) {
      if (k == "n_periods")
        obj[k] = st.n_periods;
      else
        obj[k] = v;
      metrics_.emplace_back(columns_[c] + "." + k, v);
    }
    metrics[columns_[c]] = obj;
  }
  summary["probes"] = metrics;
  // The analysis window, and why it is empty when it is (a t_start after the run's end gives
  // zeros that would otherwise read as a probe at rest).
  const double t_start = sm.get<double>("t_start");
  const auto& times = history_.empty() ? std::vector<double>{} : history_[0];
  const auto in_window =
      std::count_if(times.begin(), times.end(), [&](double t) { return t >= t_start; });
  io::Json window = io::Json::object();
  window["t_start"] = t_start;
  window["samples"] = static_cast<long>(in_window);
  if (in_window < 2)
    window["note"] = fmt::format(
        "summary.t_start = {:g} s leaves {} probe sample(s) before the run's end at t = {:g} s: "
        "mean, amplitude and frequency are not measured (0); lower summary.t_start or run "
        "longer",
        t_start, in_window, t_);
  summary["window"] = window;
  io::write_summary_json(out / "summary.json", summary);
}

template <int Dim>
RunResult Simulation<Dim>::run(const std::filesystem::path& out, const RunControl& ctl) {
  VELUM_CHECK(fluid_ || !has_fluid_,
              "a simulation built to check a case (Build::check) cannot run");
  const config::Node& r = case_["run"];
  const double end_time = r.get<double>("end_time");
  const double dt = r.get<double>("dt");
  double output_interval = r.get<double>("output_interval");
  if (output_interval <= 0.0) output_interval = end_time / 50.0;
  const long probe_every = r.get<long>("probe_every");
  const double checkpoint_interval = r.get<double>("checkpoint_interval");
  const int checkpoint_keep = r.get<int>("checkpoint_keep");
  // Time comparisons tolerate round-off of summed steps; independent of end_time, so that a run
  // extended by a restart takes the same decisions as an uninterrupted one.
  const double eps = 1e-9 * dt;
  const bool resumed = ctl.restart != nullptr;
  set_interrupt_mode(InterruptMode::stop_after_step); // set-up is over: a signal now stops cleanly
  if (resumed) load_state(*ctl.restart);

  auto log = logger("sim");
  for (const auto& s : membranes_) {
    // Explicit integrators: stable for ω_max·(dt/K) below ~2 (symplectic) or 2.8 (RK4).
    const double w = s.omega_max * dt / s.substeps;
    log->info("membrane '{}': {} nodes, {} terms, {}, {} sub-step(s) per step; ω_max·dt/K = {:.3g}",
              s.name, s.model().membrane().n_nodes(), s.model().terms().size(), s.integrator,
              s.substeps, w);
    if (s.substeps > 10000)
      log->warn("membrane '{}': {} structural sub-steps per time step: each step is slow, and an "
                "interrupt (Ctrl-C, SIGTERM) waits for the step to finish",
                s.name, s.substeps);
    if (w > 2.0)
      log->warn("membrane '{}': ω_max·dt/K = {:.3g} > 2: explicit integration will likely be "
                "unstable; set membrane.substeps = 0 (automatic) or at least {:.0f}",
                s.name, w, std::ceil(s.omega_max * dt / 1.0));
  }
  if (fluid_) {
    const auto& g = fluid_->grid();
    log->info("fluid: {} cells, nu = {:.4g} m²/s, dt = {}", g.n_cells(), fluid_->params().nu,
              fluid_->params().cfl_target > 0
                  ? fmt::format("adaptive (CFL {})", fluid_->params().cfl_target)
                  : fmt::format("{:.4g} s", dt));
  }
  if (resumed)
    log->info("continuing from step {} (t = {:.6g} s) to t = {:.6g} s", step_, t_, end_time);
  if (resumed && t_ >= end_time - eps)
    log->warn("the checkpoint is at t = {:.6g} s, not before run.end_time = {:.6g} s: nothing to "
              "run; raise run.end_time (--set run.end_time=...) to extend the run",
              t_, end_time);

  const std::string enc = case_["output"].get<std::string>("encoding");
  io::WriteOptions opts;
  opts.encoding = enc == "ascii"    ? io::Encoding::ascii
                  : enc == "binary" ? io::Encoding::binary
                                    : io::Encoding::appended;
  // A restart continues the series of the output folder (keeping the entries up to the
  // checkpoint's time) and rewrites probes.csv from the checkpoint's history.
  std::vector<io::VtuSeries> series;
  for (const auto& s : membranes_) {
    if (resumed && std::filesystem::exists(out / (s.name + ".pvd")))
      series.push_back(io::VtuSeries::resume(out, s.name, t_, opts));
    else
      series.emplace_back(out, s.name, opts);
  }
  for (const auto& b : bodies_) { // rigid bodies: their moved mesh, after the membranes
    const std::string& name = b.body.name();
    if (resumed && std::filesystem::exists(out / (name + ".pvd")))
      series.push_back(io::VtuSeries::resume(out, name, t_, opts));
    else
      series.emplace_back(out, name, opts);
  }
  std::unique_ptr<io::FluidVtiSeries<Dim>> fluid_series;
  if (fluid_)
    fluid_series = std::make_unique<io::FluidVtiSeries<Dim>>(
        resumed ? io::FluidVtiSeries<Dim>::resume(out, "fluid", t_)
                : io::FluidVtiSeries<Dim>(out, "fluid"));
  io::ProbeWriter probes(out / "probes.csv", columns_);
  for (std::size_t k = 0; k < history_[0].size(); ++k) {
    std::vector<double> row(columns_.size());
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = history_[c][k];
    probes.write_row(row);
  }

  auto write_outputs = [&] {
    auto scope = timers_.scope("output");
    for (std::size_t k = 0; k < membranes_.size(); ++k) {
      const auto& s = membranes_[k];
      const auto& m = s.model().membrane();
      std::vector<Vec<Dim>> f(m.positions().size());
      s.model().compute_forces(m.positions(), m.velocities(), f);
      std::vector<Vec<Dim>> u(m.positions().size());
      for (std::size_t i = 0; i < u.size(); ++i) u[i] = m.positions()[i] - s.reference[i];
      std::vector<double> pinned(m.pinned().begin(), m.pinned().end());
      series[k].write<Dim>(t_, mesh::Mesh<Dim>{m.positions(), m.topology_ptr()},
                           {io::DataArray::vectors<Dim>("velocity", m.velocities()),
                            io::DataArray::vectors<Dim>("force", f),
                            io::DataArray::vectors<Dim>("displacement", u),
                            io::DataArray::scalars("pinned", pinned)});
    }
    for (std::size_t k = 0; k < bodies_.size(); ++k) {
      const auto& b = bodies_[k].body;
      const mesh::Mesh<Dim> m = b.mesh_at(t_);
      std::vector<Vec<Dim>> v(m.points.size());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = b.point_velocity(b.mesh().points[i], t_);
      io::VtuSeries& body_series = series[membranes_.size() + k];
      body_series.write<Dim>(t_, m, {io::DataArray::vectors<Dim>("velocity", v)});
    }
  };
  // Fluid snapshots are large: they have their own interval (fluid.output_interval).
  double fluid_interval = case_["fluid"].get<double>("output_interval");
  if (fluid_interval <= 0.0) fluid_interval = output_interval;
  auto write_fluid = [&](bool force) {
    if (!fluid_series || (!force && t_ < next_fluid_ - eps)) return;
    auto scope = timers_.scope("output");
    fluid_series->write(*fluid_);
    while (next_fluid_ <= t_ + eps) next_fluid_ += fluid_interval;
  };
  auto record = [&] {
    auto scope = timers_.scope("probes");
    const auto row = sample();
    for (std::size_t c = 0; c < row.size(); ++c) history_[c].push_back(row[c]);
    probes.write_row(row);
  };
  RunResult result;
  auto checkpoint = [&] {
    auto scope = timers_.scope("checkpoint");
    Checkpoint ck;
    ck.case_hash = ctl.case_hash;
    save_state(ck);
    ck.texts["threads"] = std::to_string(ctl.threads);
    const auto path = out / checkpoint_name(step_);
    write_checkpoint(path, ck);
    prune_checkpoints(out, step_, checkpoint_keep);
    result.checkpoint = path;
  };
  // Checkpoints at multiples of checkpoint_interval (not part of the state: the interval may
  // change on restart).
  double next_checkpoint = std::numeric_limits<double>::infinity();
  if (checkpoint_interval > 0.0)
    next_checkpoint = (std::floor((t_ + eps) / checkpoint_interval) + 1.0) * checkpoint_interval;

  Progress progress(t_, end_time, r.get<long>("progress_every"));
  try {
    if (!resumed) {
      write_outputs();
      write_fluid(true);
      record();
      next_output_ = output_interval;
    }
    long checkpointed_at = -1;
    while (t_ < end_time - eps) {
      // The last step is shortened to end on end_time (structure only; the fluid keeps its dt).
      step(end_time - t_ < dt * (1.0 - 1e-9) ? end_time - t_ : dt);
      {
        auto scope = timers_.scope("blow-up guard");
        check_state(); // stop within one step
      }
      const bool last = t_ >= end_time - eps;
      const bool out_now = t_ >= next_output_ - eps || last;
      if (step_ % probe_every == 0 || out_now) record();
      if (out_now) {
        write_outputs();
        while (next_output_ <= t_ + eps) next_output_ += output_interval;
      }
      write_fluid(last);
      std::string extra;
      if (fluid_) {
        const auto& st = fluid_->stats();
        extra = fmt::format("CFL {:.3g} div {:.2g}", st.cfl, st.max_div);
      }
      progress.update(step_, t_, fluid_ ? fluid_->dt() : dt, extra);
      const bool stop = interrupt_requested() && !last;
      if (stop) {
        acknowledge_interrupt();
        // Finish cleanly: a snapshot of the current state (unless just written), a checkpoint
        // and the summary. The probe history stays that of an uninterrupted run.
        result.interrupted = true;
        result.signal = interrupt_signal();
        if (!out_now) write_outputs();
        write_fluid(true);
      }
      if (t_ >= next_checkpoint - eps || stop) {
        while (next_checkpoint <= t_ + eps) next_checkpoint += checkpoint_interval;
        checkpoint();
        checkpointed_at = step_;
      }
      if (stop) break;
    }
    // A final checkpoint (also at the natural end, so the run can be extended later).
    if (checkpointed_at != step_) checkpoint();
  } catch (const Error& e) {
    progress.finish(step_, t_, "stopped");
    try {
      write_summary(out, progress.elapsed(), "failed", e.what());
    } catch (const Error&) {
      // A full disk may refuse summary.json too: the first error is the one to report.
    }
    throw;
  }
  progress.finish(step_, t_, result.interrupted ? "interrupted" : "done");
  write_summary(out, progress.elapsed(), result.interrupted ? "interrupted" : "completed", "");
  return result;
}

template class Simulation<2>;
template class Simulation<3>;

} // namespace velum::sim
