// drive_membrane: Velum used as a library from a program of your own (docs/development.md).
//
// 1. A fluid code's view of the structure: a 2D cantilever (spring/linear + bend/angle +
//    damping/viscous, clamped at its leading edge) is driven by *this program's* marker forces
//    through structure::SolverInterface, the loop of its header (read markers, compute forces,
//    set_marker_forces, advance). Under a uniform load q per unit length it settles to the static
//    tip deflection of the discrete beam (to 0.1%), which is within a few ds^2 of the
//    Euler–Bernoulli value q L^4 / (8 EI) (small deflection; e.g. Timoshenko & Gere, Mechanics of
//    Materials, table of cantilever deflections): the clamp is second order (method S.28).
// 2. A case given as a string, validated against the case-file schema as `velum check` does, and
//    run a few steps with sim::Simulation (here a structure-only flag swinging under gravity).
//
// Exit status 0 when both parts behave as expected, 1 otherwise.
#include <velum/config/load.hpp>
#include <velum/core/error.hpp>
#include <velum/core/version.hpp>
#include <velum/mesh/generators.hpp>
#include <velum/sim/case_schema.hpp>
#include <velum/sim/simulation.hpp>
#include <velum/structure/solver_interface.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

namespace {

using velum::Vec2;

bool drive_cantilever() {
  namespace st = velum::structure;
  const double L = 1.0, EI = 1.0, q = 1.0e-3; // m, N m^2, N/m
  const int n_nodes = 41;
  auto mesh = velum::mesh::line(n_nodes, {{0.0, 0.0}}, {{L, 0.0}});
  st::Membrane<2> membrane(mesh.topology, mesh.points);
  membrane.set_masses({st::MassDistribution::lumped, 1.0}); // 1 kg per metre of span
  st::Model<2> model(std::move(membrane));
  model.add("spring/linear", {{"k", 1.0e4}}); // N/m, nearly inextensible
  model.add("bend/angle", {{"EI", EI}, {"kb_from", std::string("segment")}}); // kb = EI/ds
  model.add("damping/viscous", {{"gamma", 0.15}}); // about critical for the first mode
  model.clamp_patch("leading_edge");               // tangent held at x = 0 (method S.28)

  st::SolverInterface<2> si(std::move(model), {"semi-implicit-euler", 4});
  const int n = si.n_markers();
  std::vector<Vec2> forces(n);
  std::vector<double> length(n);
  const double dt = 4.0e-4, end_time = 12.0;
  while (si.time() < end_time - 0.5 * dt) {
    // A fluid code would compute these from its flow; here: q per unit length, downwards.
    si.marker_measures(length);
    for (int l = 0; l < n; ++l) forces[l] = Vec2{{0.0, -q * length[l]}};
    si.set_marker_forces(forces);
    si.advance(dt);
  }
  const double tip = -si.membrane().positions().back()[1];
  // Static small-deflection solution of the discrete beam: node 0 pinned, its tangent held by
  // the clamp's ghost hinge (stiffness 2 kb, method S.28), node i >= 1 carries q ds (the tip
  // q ds / 2, eq. 3.23's halves), hinge i turns by M_i / kb with kb = EI / ds, and the tip moves
  // by sum_i theta_i (x_tip - x_i).
  const double ds = L / (n_nodes - 1);
  const auto load = [&](int j) { return j == n_nodes - 1 ? 0.5 * q * ds : q * ds; };
  double discrete = 0.0;
  for (int i = 0; i < n_nodes - 1; ++i) {
    double moment = 0.0;
    for (int j = i + 1; j < n_nodes; ++j) moment += load(j) * (j - i) * ds;
    const double kb = (i == 0 ? 2.0 : 1.0) * EI / ds;
    discrete += moment / kb * (n_nodes - 1 - i) * ds;
  }
  const double err = std::abs(tip / discrete - 1.0);
  // The continuous cantilever (Euler-Bernoulli q L^4 / (8 EI)): the clamp is second order, so
  // the discrete beam is within a few ds^2 of it.
  const double beam = q * std::pow(L, 4) / (8.0 * EI);
  const double beam_err = std::abs(tip / beam - 1.0);
  std::printf("cantilever: tip deflection %.7e m; discrete beam %.7e m (error %.1e); "
              "Euler-Bernoulli q L^4/(8EI) %.7e m (error %.1e, ds^2 = %.1e)\n",
              tip, discrete, err, beam, beam_err, ds * ds);
  return err < 1e-3 && beam_err < 4.0 * ds * ds;
}

bool run_case_string() {
  // The same keys as a case file (docs/user-guide.md, `velum config-doc`).
  const char* text = R"(
dimension = 2
title = "flag swinging under gravity, from a string"
[run]
end_time = 0.05
dt = 2.0e-4
output_interval = 1.0
[[membrane]]
name = "flag"
mesh = { kind = "line", n_nodes = 21, start = [0.0, 0.0], end = [1.0, 0.0] }
mass = { total = 10.0 }
  [[membrane.force]]
  style = "spring/linear"
  E = 1.0e6
  h = 0.01
  [[membrane.force]]
  style = "bend/angle"
  EI = 0.0833
  kb_from = "segment"
  [[membrane.force]]
  style = "load/gravity"
  g = [0.0, -9.81]
  [[membrane.bc]]
  kind = "pin"
  patch = "leading_edge"
)";
  try {
    // An unknown key is an error with file:line:column and a did-you-mean.
    velum::config::load_string(velum::sim::case_schema(), "dimension = 2\n[runn]\n", "typo.toml");
    std::printf("case string: a misspelled table was accepted\n");
    return false;
  } catch (const velum::Error& e) {
    std::printf("case string: a typo is refused as expected:\n%s\n", e.what());
  }
  const velum::config::Node c =
      velum::config::load_string(velum::sim::case_schema(), text, "flag.toml");
  velum::sim::Simulation<2> sim(c, std::filesystem::current_path());
  const double dt = c["run"].get<double>("dt"), end_time = c["run"].get<double>("end_time");
  while (sim.time() < end_time - 0.5 * dt) sim.step(dt);
  const Vec2 tip = sim.membranes()[0].solver->membrane().positions().back();
  // Early on the free end falls about as freely as a stone, g t^2 / 2 = 12.3 mm at t = 0.05 s
  // (the hinge's pull has not reached it yet; a hanging chain's end even falls a little faster).
  const double free_fall = 0.5 * 9.81 * end_time * end_time;
  std::printf("case string: %ld steps to t = %.3f s, tip at (%.6f, %.6f), free fall %.6f\n",
              sim.steps(), sim.time(), tip[0], tip[1], -free_fall);
  return sim.steps() == 250 && std::abs(-tip[1] / free_fall - 1.0) < 0.05;
}

} // namespace

int main() {
  std::printf("Velum %s (git %s, %s build)\n", velum::version_string, velum::git_hash,
              velum::build_type);
  try {
    const bool a = drive_cantilever();
    const bool b = run_case_string();
    std::printf("%s\n", a && b ? "drive_membrane: OK" : "drive_membrane: FAILED");
    return a && b ? 0 : 1;
  } catch (const velum::Error& e) {
    std::fprintf(stderr, "drive_membrane: error: %s\n", e.what());
    return 1;
  }
}
