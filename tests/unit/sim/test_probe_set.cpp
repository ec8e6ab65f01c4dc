// sim::ProbeSet: each quantity of the probe table gives its columns and default prefix, and a
// quantity asked of the wrong target is refused at its key.
#include "velum/config/load.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"

#include "run_test_util.hpp"

#include <gtest/gtest.h>
#include <string>
#include <utility>
#include <vector>

using namespace velum;

namespace {

// A ring in a periodic box of fluid, with the probes `probes` ([[probe]] tables).
std::string ring_case(const std::string& probes) {
  return R"(dimension = 2
[run]
end_time = 0.004
dt = 0.002
[fluid]
nu = 0.01
density = 2.0
grid = { cells = [32, 32], length = [1.0, 1.0] }
[[membrane]]
name = "ring"
mesh = { kind = "circle", n_nodes = 48, centre = [0.5, 0.5], radius = 0.2 }
mass = { total = 0.05 }
  [[membrane.force]]
  style = "spring/linear"
  k = 20.0
)" + probes;
}

std::vector<std::string> columns_of(const std::string& probes) {
  const auto c = config::load_string(sim::case_schema(), ring_case(probes), "ring.toml");
  sim::Simulation<2> s(c, ".", sim::Build::check);
  return s.columns();
}

std::string error_of(const std::string& probes) {
  return test::error_of([&] {
    const auto c = config::load_string(sim::case_schema(), ring_case(probes), "ring.toml");
    sim::Simulation<2> s(c, ".", sim::Build::check);
  });
}

} // namespace

TEST(ProbeSet, EachQuantityHasItsColumnsAndDefaultPrefix) {
  const auto cols = columns_of(R"(
[[probe]]
quantity = "position"
node = 3
[[probe]]
quantity = "total_energy"
[[probe]]
quantity = "force_coefficient"
[[probe]]
quantity = "slip"
[[probe]]
quantity = "shape"
[[probe]]
quantity = "fluid_pressure"
point = [0.25, 0.5]
[[probe]]
name = "u"
quantity = "fluid_velocity"
point = [0.25, 0.5]
)");
  const std::vector<std::string> expected{"time",
                                          "ring.position.node3.x",
                                          "ring.position.node3.y",
                                          "ring.total_energy",
                                          "ring.force_coefficient.x",
                                          "ring.force_coefficient.y",
                                          "ring.slip.rms",
                                          "ring.slip.max",
                                          "ring.shape.D",
                                          "ring.shape.inclination_deg",
                                          "ring.shape.a_max",
                                          "ring.shape.a_min",
                                          "ring.shape.enclosed_area",
                                          "ring.shape.centroid.x",
                                          "ring.shape.centroid.y",
                                          "ring.shape.spin",
                                          "ring.shape.mean_radius",
                                          "fluid_pressure(0.25,0.5)",
                                          "u.x",
                                          "u.y"};
  EXPECT_EQ(cols, expected);
}

TEST(ProbeSet, TheForceCoefficientDividesTwoFByRhoUSquaredL) {
  const auto c = config::load_string(sim::case_schema(), ring_case(R"(
[[probe]]
quantity = "force_coefficient"
reference_speed = 2.0
reference_length = 0.5
)"),
                                     "ring.toml");
  sim::Simulation<2> s(c, ".", sim::Build::check);
  ASSERT_EQ(s.probes().size(), 1u);
  // 2 F / (ρ U² L), as ibm::force_coefficient computes it (ρ = 2).
  EXPECT_EQ(s.probes()[0].coefficient_of, 2.0 * 2.0 * 2.0 * 0.5);
}

TEST(ProbeSet, AQuantityOfTheWrongTargetIsRefusedAtItsKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"quantity = \"hydro_moment\"",
       "hydro_moment is recorded for rigid bodies: name one with body = \"...\""},
      {"quantity = \"membrane_gap\"", "membrane_gap needs two or more membranes"},
      {"quantity = \"self_contact\"", "self_contact needs a 3D (triangle) membrane"},
      {"quantity = \"velocity\"",
       "a position/displacement/velocity probe needs a node (>= 0) or a patch"},
      {"quantity = \"fluid_velocity\"", "a fluid probe needs a point = [x, y(, z)]"},
      {"body = \"cyl\"\nquantity = \"position\"",
       "no rigid body named 'cyl'; bodies: none ([[body]])"},
      {"membrane = \"rign\"\nquantity = \"position\"\nnode = 0",
       "no membrane named 'rign' (did you mean 'ring'?); membranes: ring"},
  };
  for (const auto& [probe, message] : cases) {
    const std::string e = error_of("[[probe]]\n" + probe + "\n");
    EXPECT_NE(e.find(message), std::string::npos) << probe << "\n" << e;
  }
}

TEST(ProbeSet, ABodyProbeOfAMembraneQuantityListsTheBodyQuantities) {
  const auto c =
      config::load_string(sim::case_schema(), test::rigid_body_case("{ kind = \"fixed\" }") + R"(
[[probe]]
body = "cyl"
quantity = "total_energy"
)",
                          "cyl.toml");
  const std::string e = test::error_of([&] { sim::Simulation<2> s(c, ".", sim::Build::check); });
  EXPECT_NE(e.find("a body probe records one of hydro_force, force_coefficient, hydro_moment, "
                   "position, velocity, acceleration, enclosed_volume, not 'total_energy'"),
            std::string::npos)
      << e;
}
