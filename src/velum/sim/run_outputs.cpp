#include "velum/sim/run_outputs.hpp"

namespace velum::sim {

template <int Dim>
RunOutputs<Dim>::RunOutputs(const std::filesystem::path& out, const std::string& enc,
                            std::span<const MembraneSetup<Dim>> membranes,
                            std::span<const BodySetup<Dim>> bodies, bool with_fluid, bool resumed,
                            double t, const std::vector<std::string>& columns,
                            const std::vector<std::vector<double>>& history) {
  io::WriteOptions opts;
  opts.encoding = enc == "ascii"    ? io::Encoding::ascii
                  : enc == "binary" ? io::Encoding::binary
                                    : io::Encoding::appended;
  // A restart continues the series of the output folder (keeping the entries up to the
  // checkpoint's time) and rewrites probes.csv from the checkpoint's history.
  for (const auto& s : membranes) {
    if (resumed && std::filesystem::exists(out / (s.name + ".pvd")))
      series_.push_back(io::VtuSeries::resume(out, s.name, t, opts));
    else
      series_.emplace_back(out, s.name, opts);
  }
  for (const auto& b : bodies) { // rigid bodies: their moved mesh, after the membranes
    const std::string& name = b.body.name();
    if (resumed && std::filesystem::exists(out / (name + ".pvd")))
      series_.push_back(io::VtuSeries::resume(out, name, t, opts));
    else
      series_.emplace_back(out, name, opts);
  }
  if (with_fluid)
    fluid_series_ = std::make_unique<io::FluidVtiSeries<Dim>>(
        resumed ? io::FluidVtiSeries<Dim>::resume(out, "fluid", t)
                : io::FluidVtiSeries<Dim>(out, "fluid"));
  probes_ = std::make_unique<io::ProbeWriter>(out / "probes.csv", columns);
  for (std::size_t k = 0; k < history[0].size(); ++k) {
    std::vector<double> row(columns.size());
    for (std::size_t c = 0; c < row.size(); ++c) row[c] = history[c][k];
    probes_->write_row(row);
  }
}

template <int Dim>
void RunOutputs<Dim>::write_structures(std::span<const MembraneSetup<Dim>> membranes,
                                       std::span<const BodySetup<Dim>> bodies, double t) {
  for (std::size_t k = 0; k < membranes.size(); ++k) {
    const auto& s = membranes[k];
    const auto& m = s.model().membrane();
    std::vector<Vec<Dim>> f(m.positions().size());
    s.model().compute_forces(m.positions(), m.velocities(), f);
    std::vector<Vec<Dim>> u(m.positions().size());
    for (std::size_t i = 0; i < u.size(); ++i) u[i] = m.positions()[i] - s.reference[i];
    std::vector<double> pinned(m.pinned().begin(), m.pinned().end());
    series_[k].write<Dim>(t, mesh::Mesh<Dim>{m.positions(), m.topology_ptr()},
                          {io::DataArray::vectors<Dim>("velocity", m.velocities()),
                           io::DataArray::vectors<Dim>("force", f),
                           io::DataArray::vectors<Dim>("displacement", u),
                           io::DataArray::scalars("pinned", pinned)});
  }
  for (std::size_t k = 0; k < bodies.size(); ++k) {
    const auto& b = bodies[k].body;
    const mesh::Mesh<Dim> m = b.mesh_at(t);
    std::vector<Vec<Dim>> v(m.points.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = b.point_velocity(b.mesh().points[i], t);
    io::VtuSeries& body_series = series_[membranes.size() + k];
    body_series.write<Dim>(t, m, {io::DataArray::vectors<Dim>("velocity", v)});
  }
}

template <int Dim>
void RunOutputs<Dim>::write_fluid(const fluid::NavierStokes<Dim>& ns) {
  fluid_series_->write(ns);
}

template <int Dim>
void RunOutputs<Dim>::write_probes(const std::vector<double>& row) {
  probes_->write_row(row);
}

template class RunOutputs<2>;
template class RunOutputs<3>;

} // namespace velum::sim
