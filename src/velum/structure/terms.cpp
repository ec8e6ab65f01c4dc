#include "velum/structure/terms.hpp"

#include "velum/structure/forces/area_volume.hpp"
#include "velum/structure/forces/bead.hpp"
#include "velum/structure/forces/bending.hpp"
#include "velum/structure/forces/hyperelastic.hpp"
#include "velum/structure/forces/loads.hpp"
#include "velum/structure/forces/membrane_viscosity.hpp"
#include "velum/structure/forces/springs.hpp"

namespace velum::structure {

namespace {
template <int Dim>
struct Tables {
  TermRegistry<Dim> registry;
  std::map<std::string, std::vector<ParamTable>> examples;

  template <class Term>
  void add() {
    registry.add(Term::name, [](const Membrane<Dim>& rest, const ParamTable& t) {
      return std::unique_ptr<ForceTerm<Dim>>(std::make_unique<Term>(rest, Term::Params::from(t)));
    });
    examples[Term::name] = Term::examples();
  }
};

template <int Dim>
Tables<Dim> build() {
  Tables<Dim> t;
  // One line per term.
  t.template add<SpringLinear<Dim>>();
  t.template add<AreaGlobal<Dim>>();
  t.template add<VolumeGlobal<Dim>>();
  t.template add<Pressure<Dim>>();
  t.template add<Gravity<Dim>>();
  t.template add<PointLoad<Dim>>();
  t.template add<BeadLoad<Dim>>();
  t.template add<ViscousDamping<Dim>>();
  t.template add<MembraneViscosity<Dim>>();
  if constexpr (Dim == 2) {
    t.template add<BendAngle>();
  } else {
    t.template add<SpringWlcPow>();
    t.template add<BendDihedral>();
    t.template add<AreaLocal>();
    t.template add<NeoHookean>();
    t.template add<Skalak>();
  }
  return t;
}

template <int Dim>
const Tables<Dim>& tables() {
  static const Tables<Dim> t = build<Dim>();
  return t;
}
} // namespace

template <int Dim>
const TermRegistry<Dim>& term_registry() {
  return tables<Dim>().registry;
}

template <int Dim>
const std::map<std::string, std::vector<ParamTable>>& term_examples() {
  return tables<Dim>().examples;
}

template <int Dim>
std::unique_ptr<ForceTerm<Dim>> make_term(const std::string& style, const Membrane<Dim>& rest,
                                          const ParamTable& params) {
  return term_registry<Dim>().create(style, rest, params);
}

template const TermRegistry<2>& term_registry<2>();
template const TermRegistry<3>& term_registry<3>();
template const std::map<std::string, std::vector<ParamTable>>& term_examples<2>();
template const std::map<std::string, std::vector<ParamTable>>& term_examples<3>();
template std::unique_ptr<ForceTerm<2>> make_term<2>(const std::string&, const Membrane<2>&,
                                                    const ParamTable&);
template std::unique_ptr<ForceTerm<3>> make_term<3>(const std::string&, const Membrane<3>&,
                                                    const ParamTable&);

} // namespace velum::structure
