#pragma once
/// \file The static run (run.mode = "static"): the membranes' equilibrium under their loads by
/// Newton's method (structure/static_solver.hpp, docs/method/structure.md (S.27)), the load
/// terms ramped over run.load_steps. Simulation::run_static is defined in static_run.cpp.
#include "velum/config/node.hpp"

namespace velum::sim {

/// Whether the case is a static run.
bool is_static(const config::Node& case_root);

/// The cross-checks of a static case: no end_time or dt, no fluid, rigid body or contact, at
/// least one membrane, and only local terms (Newton's stiffness covers the terms whose elements
/// lie within the topology). Throws velum::Error at the offending key.
void check_static_case(const config::Node& case_root, bool has_fluid);

} // namespace velum::sim
