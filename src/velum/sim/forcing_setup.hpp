#pragma once
/// \file The immersed boundary's settings of a case, `[fluid.ibm]`, read and checked against each
/// other and the fluid grid; errors name the key and its file:line:column.
#include "velum/config/node.hpp"
#include "velum/fluid/grid.hpp"
#include "velum/ibm/forcing.hpp"

namespace velum::sim {

/// The direct-forcing settings of [fluid.ibm] (kernel, MDF passes and relaxation): one reader
/// for the coupled simulation and for rigid bodies run on the same case.
ibm::ForcingParams forcing_params_from_config(const config::Node& fluid);

/// The forcing of a case with immersed membranes or bodies, and the grid spacing h its markers
/// are made for.
struct ForcingSetup {
  ibm::ForcingParams params;
  double h = 0.0;
};

/// forcing_params_from_config() of the `[fluid]` table `fluid`, checked: the grid `g` has equal
/// spacing on every axis (the IBM needs it uniform); feedback forcing (method.md (I.18)–(I.19))
/// has a damping gain, no MDF passes and the predictor stage; direct forcing sets no gains.
template <int Dim>
ForcingSetup checked_forcing(const config::Node& fluid, const fluid::GridSpec<Dim>& g);

} // namespace velum::sim
