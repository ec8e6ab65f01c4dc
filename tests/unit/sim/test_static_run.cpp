// The static run (run.mode = "static"): Newton's equilibrium under the loads, ramped over
// run.load_steps, with probes at each step (t = the load factor); and the checks that keep it
// to what it can solve.
#include "velum/config/load.hpp"
#include "velum/core/error.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace velum::sim {
namespace {

namespace fs = std::filesystem;

// A clamped cantilever, L = 1 m, EI = E b h³/12 = 1e-2 N m², under a tip load P.
std::string cantilever(const std::string& run, double P) {
  return fmt::format(R"(dimension = 2
[run]
{}
[[membrane]]
name = "beam"
mesh = {{ kind = "line", n_nodes = 33, start = [0.0, 0.0], end = [1.0, 0.0] }}
mass = {{ total = 1.0 }}
  [[membrane.force]]
  style = "spring/linear"
  E = 1.2e4
  h = 0.1
  [[membrane.force]]
  style = "bend/angle"
  E = 1.2e4
  h = 0.1
  [[membrane.force]]
  style = "load/point"
  force = [0.0, {}]
  patch = "trailing_edge"
  [[membrane.bc]]
  kind = "clamp"
  patch = "leading_edge"
[[probe]]
name = "tip"
membrane = "beam"
quantity = "displacement"
patch = "trailing_edge"
)",
                     run, -P);
}

std::string error_of(const std::string& text) {
  try {
    const auto c = config::load_string(case_schema(), text, "static.toml");
    Simulation<2> s(c, ".", Build::check);
  } catch (const Error& e) {
    return e.what();
  }
  return {};
}

TEST(StaticRun, ACantileverUnderASmallTipLoadDeflectsAsTheBeamAtEveryLoadStep) {
  const double P = 1e-3, EI = 1.2e4 * 0.1 * 0.1 * 0.1 / 12.0; // α = P L²/EI = 1e-3
  const auto c = config::load_string(
      case_schema(), cantilever("mode = \"static\"\nload_steps = 4", P), "static.toml");
  Simulation<2> sim(c, ".");
  const fs::path out = fs::temp_directory_path() / "velum_test_static_run";
  fs::remove_all(out);
  fs::create_directories(out);
  sim.run(out);
  const auto& t = sim.history()[0];
  const auto& y = sim.history("tip.y");
  ASSERT_EQ(t.size(), 5u); // the rest shape and the 4 load steps
  EXPECT_EQ(sim.steps(), 4);
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_DOUBLE_EQ(t[k], 0.25 * static_cast<double>(k)); // t = the load factor
    // Euler–Bernoulli, y = −λ P L³/(3 EI): the clamp (S.28) and k_b = EI/Δs are second order,
    // 2e-3 at 32 segments; at α = 1e-3 the geometric nonlinearity is of order α² = 1e-6.
    EXPECT_NEAR(y[k], -t[k] * P / (3.0 * EI), 2e-3 * P / (3.0 * EI) + 1e-18) << k;
  }
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_TRUE(fs::exists(out / "beam.pvd"));
}

TEST(StaticRun, TheCaseIsCheckedAtTheKeyThatCannotBeSolved) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"mode = \"static\"\nend_time = 1.0",
       "a static run (run.mode = \"static\") has no time: remove run.end_time"},
      {"mode = \"static\"\ndt = 0.1", "remove run.dt"},
      {"end_time = 1.0", "a dynamic run needs run.dt"},
      {"dt = 0.1", "a dynamic run needs run.end_time"},
  };
  for (const auto& [run, message] : cases) {
    const std::string e = error_of(cantilever(run, 1.0));
    EXPECT_NE(e.find(message), std::string::npos) << run << "\n" << e;
  }
  std::string ring = cantilever("mode = \"static\"", 1.0);
  ring.insert(ring.find("  [[membrane.bc]]"),
              "  [[membrane.force]]\n  style = \"volume/global\"\n  kV = 1.0\n");
  EXPECT_NE(error_of(ring).find("volume/global couples every node"), std::string::npos)
      << error_of(ring);
  const std::string fluid = cantilever("mode = \"static\"", 1.0) +
                            "[fluid]\ngrid = { cells = [8, 8], length = [2.0, 2.0] }\n";
  EXPECT_NE(error_of(fluid).find("a static run solves the membranes alone"), std::string::npos)
      << error_of(fluid);
}

TEST(StaticRun, AFreeMembraneHasNoEquilibriumAndTheRunSaysWhy) {
  std::string free = cantilever("mode = \"static\"", 1.0);
  free.erase(free.find("  [[membrane.bc]]"), std::string("  [[membrane.bc]]\n  kind = \"clamp\"\n"
                                                         "  patch = \"leading_edge\"\n")
                                                 .size());
  const auto c = config::load_string(case_schema(), free, "static.toml");
  Simulation<2> sim(c, ".");
  const fs::path out = fs::temp_directory_path() / "velum_test_static_free";
  fs::remove_all(out);
  fs::create_directories(out);
  try {
    sim.run(out);
    FAIL() << "a free membrane found an equilibrium under a load";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("static run, load step 1/1, membrane 'beam'"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace velum::sim
