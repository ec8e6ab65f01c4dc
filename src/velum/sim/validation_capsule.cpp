#include "velum/sim/validation_capsule.hpp"

#include "velum/config/load.hpp"
#include "velum/core/log.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"
#include "velum/sim/validation_data.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace velum::sim {

namespace {
const char* kName = "capsule-shear";
} // namespace

std::vector<Measurement> validate_capsule_shear(bool quick) {
  const int per_a = quick ? 8 : 16; // a/h; the box is 8a wide
  std::vector<std::string> overrides = {kFixedPlans[0], kFixedPlans[1], "run.output_interval=100",
                                        "fluid.output_interval=100"};
  if (quick) {
    overrides.push_back("run.end_time=12"); // D within 0.4 % of its t = 20 value
    overrides.push_back("summary.t_start=8");
  } else {
    overrides.insert(overrides.end(),
                     {fmt::format("fluid.grid.cells=[{0},{0},{0}]", 8 * per_a),
                      "membrane[0].mesh.level=4", "run.dt=0.005"}); // ν Δt/h² = 1.28 as at 8
  }
  const auto dir = validation_case_dir("capsule-shear");
  const auto c = config::load_file(case_schema(), dir / "case.toml", overrides);
  Simulation<3> sim(c, dir);
  const auto out = std::filesystem::temp_directory_path() /
                   fmt::format("velum_validate_capsule_shear_{}", per_a);
  std::filesystem::create_directories(out);
  sim.run(out);
  const auto& t = sim.history("time");
  // The case's parameters (case.toml): μ = ρν, γ̇ = (U_top − U_bottom)/H from the walls,
  // a the icosphere's radius, G_s = 3Eh/8 of the spring lattice (structure.md (S.3a)).
  const auto& fluid = c["fluid"];
  const double mu = fluid.get<double>("nu") * fluid.get<double>("density");
  const double H = fluid["grid"].get<std::vector<double>>("length")[1];
  const double shear_rate = (fluid["bc"]["y_max"].get<std::vector<double>>("velocity")[0] -
                             fluid["bc"]["y_min"].get<std::vector<double>>("velocity")[0]) /
                            H;
  const auto& membrane = c.array("membrane")[0];
  const double a = membrane["mesh"].get<double>("radius");
  const auto& springs = membrane.array("force")[0];
  const double Eh = springs.get<double>("E") * springs.get<double>("h");
  const double Ca = mu * shear_rate * a / (3.0 * Eh / 8.0);
  const double nu_s = 1.0 / 3.0;
  // 35/16, the reference of the D/Ca rows in reference.csv; here for the log.
  const double theory = 1.25 * (2.0 + nu_s) / (1.0 + nu_s);
  // The lattice's Poisson ratio is 1/3 only with Van Gelder's ν = 0 (structure.md (S.3)).
  VELUM_CHECK(springs.get<double>("nu") == 0.0, "{}: the theory row assumes springs with nu = 0",
              kName);
  const double D = sim.history("shape.D").back();
  const double incl = sim.history("shape.inclination_deg").back();
  const double spin = sim.history("shape.spin").back();
  const auto& V = sim.history("shape.enclosed_volume");
  const double dV = V.back() / V.front() - 1.0;
  const std::string tag = fmt::format(" (a/h = {}, Ca = {:.5f})", per_a, Ca);
  const std::string note = fmt::format("t = {:.1f}, {} steps", t.back(), sim.steps());
  logger("sim")->info("capsule-shear a/h = {}: D = {:.5f}, D/Ca = {:.4f} (theory {:.4f}), "
                      "inclination {:.3f}°, spin {:.5f} (γ̇/2 = {:.3f}), ΔV/V = {:.2e}",
                      per_a, D, D / Ca, theory, incl, spin, 0.5 * shear_rate, dV);
  return {measured("Taylor deformation per capillary number D/Ca" + tag, D / Ca, note),
          measured("inclination of the long axis [deg]" + tag, incl, note),
          measured("tank-treading spin / (γ̇/2)" + tag, -spin / (0.5 * shear_rate), note),
          measured("enclosed volume change |ΔV/V|" + tag, std::abs(dV), note)};
}

} // namespace velum::sim
