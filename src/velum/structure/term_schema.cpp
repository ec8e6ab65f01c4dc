#include "velum/structure/term_schema.hpp"

#include "velum/core/error.hpp"

#include "velum/structure/forces/area_volume.hpp"
#include "velum/structure/forces/bead.hpp"
#include "velum/structure/forces/bending.hpp"
#include "velum/structure/forces/hyperelastic.hpp"
#include "velum/structure/forces/loads.hpp"
#include "velum/structure/forces/membrane_viscosity.hpp"
#include "velum/structure/forces/springs.hpp"
#include "velum/structure/param_spec.hpp"

namespace velum::structure {

namespace {
template <class P>
void add(config::Section& s) {
  s.add_style(P::spec().style(), P::spec().section());
}
} // namespace

config::Section force_schema() {
  config::Section s("A force term of the spring-network model (docs/method/structure.md).");
  s.discriminator("style");
  // One line per term, in the order of the reference (docs/case-reference.md).
  add<SpringLinearParams>(s);
  add<SpringWlcPowParams>(s);
  add<BendAngleParams>(s);
  add<BendDihedralParams>(s);
  add<AreaLocalParams>(s);
  add<NeoHookeanParams>(s);
  add<SkalakParams>(s);
  add<AreaGlobalParams>(s);
  add<VolumeGlobalParams>(s);
  add<PressureParams>(s);
  add<GravityParams>(s);
  add<PointLoadParams>(s);
  add<BeadLoadParams>(s);
  add<ViscousDampingParams>(s);
  add<MembraneViscosityParams>(s);
  return s;
}

ParamValue to_param_value(const config::Node& v) {
  switch (v.kind()) {
  case config::Node::Kind::Bool:
    return v.as_bool() ? 1.0 : 0.0;
  case config::Node::Kind::Int:
  case config::Node::Kind::Float:
    return v.as_float();
  case config::Node::Kind::String:
    return v.as_string();
  case config::Node::Kind::Array:
    return v.as<std::vector<double>>();
  case config::Node::Kind::Table:
    break;
  }
  throw Error("a force parameter cannot be a table");
}

ParamTable to_param_table(const config::Node& force) {
  ParamTable t;
  t.context = force.origin();
  const auto& keys = force.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] == "style") continue;
    const config::Node& v = force[keys[i]];
    if (v.is_table()) force.fail(keys[i], "a force parameter cannot be a table");
    t.set(keys[i], to_param_value(v));
  }
  return t;
}

} // namespace velum::structure
