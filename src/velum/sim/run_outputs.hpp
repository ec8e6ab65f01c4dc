#pragma once
/// \file RunOutputs<Dim>: the files a run writes as it goes, in its output folder: a VTU series
/// per membrane and per rigid body (NAME.pvd, NAME_NNNNN.vtu), the fluid's VTI series
/// (fluid.pvd) and probes.csv. When they are written (the intervals) is the time loop's
/// business (Simulation::run).
#include "velum/fluid/navier_stokes.hpp"
#include "velum/io/probes.hpp"
#include "velum/io/series.hpp"
#include "velum/io/vti_writer.hpp"
#include "velum/sim/body_setup.hpp"
#include "velum/sim/membrane_setup.hpp"

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace velum::sim {

template <int Dim>
class RunOutputs {
public:
  /// Opens the outputs in `out` (which must exist), with output.encoding `encoding`: a series per
  /// membrane, then per body, the fluid's (when `with_fluid`) and probes.csv with `columns`.
  /// `resumed` (a restart at time `t`): the series continue those in `out`, keeping their
  /// entries up to t, and probes.csv is rewritten from `history` (one vector per column).
  RunOutputs(const std::filesystem::path& out, const std::string& encoding,
             std::span<const MembraneSetup<Dim>> membranes, std::span<const BodySetup<Dim>> bodies,
             bool with_fluid, bool resumed, double t, const std::vector<std::string>& columns,
             const std::vector<std::vector<double>>& history);

  /// A snapshot at time t of every membrane (velocity, force, displacement, pinned) and rigid
  /// body (its moved mesh and velocity); the same membranes and bodies as the constructor's.
  void write_structures(std::span<const MembraneSetup<Dim>> membranes,
                        std::span<const BodySetup<Dim>> bodies, double t);
  /// A snapshot of the fluid.
  void write_fluid(const fluid::NavierStokes<Dim>& ns);
  /// One row of probes.csv.
  void write_probes(const std::vector<double>& row);

private:
  std::vector<io::VtuSeries> series_; ///< membranes, then bodies
  std::unique_ptr<io::FluidVtiSeries<Dim>> fluid_series_;
  std::unique_ptr<io::ProbeWriter> probes_;
};

} // namespace velum::sim
