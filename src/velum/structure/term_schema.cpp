#include "velum/structure/term_schema.hpp"

#include "velum/core/error.hpp"

#include <map>

namespace velum::structure {

config::Section force_schema() {
  config::Section s("A force term of the spring-network model (docs/method/structure.md).");
  s.discriminator("style");

  auto& spring =
      s.style("spring/linear", "Linear springs on every edge (S: thesis 3.3, 3.4, 2.34, 2.35)");
  spring.add_float("k").at_least(0).default_value(0.0).unit("N/m").doc(
      "spring constant of every edge; 0 derives it from E and h");
  spring.add_float("E").at_least(0).default_value(0.0).unit("Pa").doc(
      "Young's modulus (when k = 0)");
  spring.add_float("h").at_least(0).default_value(0.0).unit("m").doc("thickness (when k = 0)");
  spring.add_float("b").greater_than(0).default_value(1.0).unit("m").doc("span width (2D)");
  spring.add_float("nu").at_least(0).less_than(0.5).default_value(0.0).doc(
      "Van Gelder's Poisson ratio (3D): 0 selects eq. 2.35, else eq. 2.34; on an equilateral "
      "lattice the network's Poisson ratio stays 1/3 and this only rescales Young's modulus "
      "(docs/method/structure.md (S.3))");

  auto& angle =
      s.style("bend/angle", "2D bending springs on consecutive edge pairs (thesis 3.5, 3.6)");
  angle.add_choice("energy", {"cosine", "quadratic"})
      .default_value("cosine")
      .doc("W^F = kb[1-cos(θ-θ0)] or W^L = kb/2 (θ-θ0)²");
  angle.add_float("kb").at_least(0).default_value(0.0).unit("N m").doc(
      "bending spring constant; 0 derives it from EI");
  angle.add_float("EI").at_least(0).default_value(0.0).unit("N m^2").doc(
      "bending stiffness (or give E and h)");
  angle.add_float("E").at_least(0).default_value(0.0).unit("Pa").doc(
      "Young's modulus, with h and b: EI = E b h³/12");
  angle.add_float("h").at_least(0).default_value(0.0).unit("m").doc("thickness");
  angle.add_float("b").greater_than(0).default_value(1.0).unit("m").doc("span width");
  angle.add_choice("kb_from", {"segment", "cantilever"})
      .default_value("segment")
      .doc("kb from EI: EI/Δs (the discrete curvature energy), or thesis eq. 4.1, the "
           "calibration of a tip-loaded chain with two pinned nodes (pin_two_rows)");
  angle.add_bool("straight")
      .default_value(false)
      .doc("rest angle 0 instead of the rest shape's angle");

  auto& dihedral =
      s.style("bend/dihedral", "3D bending springs on interior edges (dihedral angle)");
  dihedral.add_choice("energy", {"cosine", "quadratic"})
      .default_value("cosine")
      .doc("W^F or W^L on the dihedral angle");
  dihedral.add_float("kb").at_least(0).default_value(0.0).unit("N m").doc(
      "bending spring constant; 0 derives it from B");
  dihedral.add_float("B").at_least(0).default_value(0.0).unit("N m").doc(
      "bending modulus (plate: D = E h³/(12(1-ν²)))");
  dihedral.add_choice("kb_from", {"fedosov", "sphere", "plate"})
      .default_value("plate")
      .doc("kb from B (docs/method/structure.md)");
  dihedral.add_float("plate_factor")
      .greater_than(0)
      .default_value(1.0)
      .doc("c in kb = c B |e|²/(A1+A2); cylinder with clamped sides: 1 (equilateral, "
           "2-triangle), 3/4 (4-triangle); square cantilever plate: 1.153 (2-triangle), 0.826 "
           "(4-triangle) (docs/method/structure.md (S.15a-c))");
  dihedral.add_bool("flat").default_value(false).doc(
      "rest angle 0 instead of the rest shape's angle");

  s.style("area/local", "Local area springs on every triangle (thesis 2.26)")
      .add_float("ka")
      .greater_than(0)
      .unit("N/m")
      .doc("local area modulus");
  auto& ag = s.style("area/global", "Total area (2D: length) constraint energy");
  ag.add_float("kA").greater_than(0).unit("N/m").doc("global area modulus (2D: N)");
  ag.add_float("A0").at_least(0).default_value(0.0).unit("m^2").doc(
      "target area (2D: length); 0 = rest value");
  auto& vg = s.style("volume/global", "Enclosed volume (2D: area) energy of a closed membrane");
  vg.add_float("kV").greater_than(0).unit("Pa").doc("volume modulus (2D: N/m)");
  vg.add_float("V0").at_least(0).default_value(0.0).unit("m^3").doc(
      "target volume (2D: area); 0 = rest value");
  auto& pr =
      s.style("load/pressure", "Uniform pressure difference on a closed membrane (energy −pV)");
  pr.add_float("p").unit("Pa").doc("pressure difference, > 0 inflates");
  pr.add_float("b").greater_than(0).default_value(1.0).unit("m").doc("span width (2D)");
  s.style("load/gravity", "Gravity on every node (force m_i g)")
      .add_float_array("g")
      .length(2, 3)
      .unit("m/s^2")
      .doc("gravitational acceleration, one component per dimension");
  auto& pt = s.style("load/point", "A constant point load on a node or spread over a patch");
  pt.add_float_array("force").length(2, 3).unit("N").doc("force (total over a patch)");
  pt.add_int("node").at_least(-1).default_value(-1).doc("node index, or -1 to use patch");
  pt.add_string("patch").default_value("").doc("patch name (when node = -1)");
  s.style("damping/viscous", "Viscous damping −γ v on every node (thesis 2.32)")
      .add_float("gamma")
      .greater_than(0)
      .unit("N s/m")
      .doc("damping factor per node");
  return s;
}

ParamTable to_param_table(const config::Node& force) {
  ParamTable t;
  t.context = force.origin();
  const auto& keys = force.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == "style") continue;
    const config::Node& v = force[keys[i]];
    switch (v.kind()) {
    case config::Node::Kind::Bool:
      t.set(keys[i], v.as_bool() ? 1.0 : 0.0);
      break;
    case config::Node::Kind::Int:
    case config::Node::Kind::Float:
      t.set(keys[i], v.as_float());
      break;
    case config::Node::Kind::String:
      t.set(keys[i], v.as_string());
      break;
    case config::Node::Kind::Array:
      t.set(keys[i], v.as<std::vector<double>>());
      break;
    case config::Node::Kind::Table:
      force.fail(keys[i], "a force parameter cannot be a table");
    }
  }
  return t;
}

const std::vector<std::string>& style_keys(std::string_view style) {
  static const auto all = [] {
    std::map<std::string, std::vector<std::string>, std::less<>> m;
    const auto schema = force_schema();
    for (const auto& name : schema.style_names()) {
      auto& keys = m[name];
      for (const auto& k : schema.find_style(name)->keys())
        if (k.name() != "style") keys.push_back(k.name());
    }
    return m;
  }();
  const auto it = all.find(style);
  VELUM_CHECK(it != all.end(), "style_keys: '{}' is not a style of the force schema", style);
  return it->second;
}

} // namespace velum::structure
