#pragma once
/// \file Case-file keys of the fluid (`[fluid]`, `[fluid.grid]`, `[fluid.bc.<face>]`) and their
/// translation into GridSpec / FluidParams (docs/method/fluid.md).
#include "velum/config/node.hpp"
#include "velum/config/schema.hpp"
#include "velum/fluid/exact_solutions.hpp"
#include "velum/fluid/grid.hpp"
#include "velum/fluid/navier_stokes.hpp"

#include <functional>
#include <optional>

namespace velum::fluid {

/// The `[fluid]` table. A case without fluid.grid.cells has no fluid.
config::Section fluid_schema();

/// Whether the validated `[fluid]` table asks for a fluid (grid cells given).
inline bool has_fluid(const config::Node& fluid) {
  return fluid["grid"].has("cells");
}

/// Estimated bytes per grid cell of a run (fields, solvers, outputs), for the memory check.
double grid_bytes_per_cell(int dim);

/// GridSpec from a validated `[fluid]` table; axis counts and BC pairings are checked here and
/// reported at their keys, and so is a grid that needs more memory than is
/// available (grid_bytes_per_cell, core/memory.hpp).
template <int Dim>
GridSpec<Dim> grid_from_config(const config::Node& fluid);

/// FluidParams from a validated `[fluid]` table (run.dt and the CFL keys included).
template <int Dim>
FluidParams fluid_params_from_config(const config::Node& fluid);

/// The initial velocity field: the uniform `[fluid] initial_velocity` (Dim components, default
/// 0) plus, where `[fluid.initial_perturbation]` gives a velocity v, the Gaussian bump
/// v exp(−|x − centre|² / radius²).
/// With `[fluid.initial_field] kind = "taylor-green" | "abc"`: that field at t = 0
/// (exact_solutions.hpp).
template <int Dim>
std::function<Vec<Dim>(const Vec<Dim>&)> initial_velocity_from_config(const config::Node& fluid);

/// The initial kinematic pressure p^(−1/2) of a run with time step dt: that of the decaying field
/// of `[fluid.initial_field]` at t = −dt/2 (the pressure is staggered in time, (F.12)); empty
/// (zero) for a uniform initial field.
template <int Dim>
std::function<double(const Vec<Dim>&)> initial_pressure_from_config(const config::Node& fluid,
                                                                    double dt);

/// The decaying field `[fluid.initial_field]` names (none: uniform); refuses a field of the other
/// dimension, and an initial velocity or perturbation beside it, at their keys.
template <int Dim>
std::optional<DecayingField> decaying_field_from_config(const config::Node& fluid);

} // namespace velum::fluid
