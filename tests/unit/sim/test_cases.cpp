// Case files end to end: every example case validates and runs a few steps; the run folder holds
// the documented outputs; case-file mistakes give messages naming file:line:column and key.
#include "velum/config/load.hpp"
#include "velum/core/error.hpp"
#include "velum/io/mesh_io.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/commands.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>

namespace fs = std::filesystem;
using namespace velum;

namespace {
const fs::path kCases = fs::path(VELUM_SOURCE_DIR) / "cases";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("velum_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The error message of check_case on `text` written to a temporary case file.
std::string check_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  const fs::path dir = temp_dir(::testing::UnitTest::GetInstance()->current_test_info()->name());
  const fs::path file = dir / "case.toml";
  std::ofstream(file) << text;
  try {
    sim::check_case(file, overrides);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

const char* kMinimal = R"(dimension = 2
[run]
end_time = 0.01
dt = 1e-4
[[membrane]]
mesh = { kind = "line", n_nodes = 5 }
mass = { total = 1.0 }
  [[membrane.force]]
  style = "spring/linear"
  k = 100.0
  [[membrane.bc]]
  kind = "pin"
  patch = "leading_edge"
)";
} // namespace

TEST(Cases, EveryExampleCaseChecksAndRunsAFewSteps) {
  int n = 0;
  for (const auto& entry : fs::directory_iterator(kCases)) {
    if (entry.path().extension() != ".toml") continue;
    ++n;
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(sim::check_case(entry.path(), {}), 0);
    sim::RunOptions opt;
    opt.case_file = entry.path();
    opt.out_dir = temp_dir(entry.path().stem().string());
    // A few steps only: end_time = 20 dt.
    const auto c = config::load_file(sim::case_schema(), entry.path());
    opt.overrides = {fmt::format("run.end_time={}", 20 * c["run"].get<double>("dt"))};
    EXPECT_EQ(sim::run_case(opt), 0);
    for (const char* f : {"case.resolved.toml", "probes.csv", "summary.json", "log.txt"})
      EXPECT_TRUE(fs::exists(opt.out_dir / f)) << f;
  }
  EXPECT_GE(n, 1);
}

TEST(Cases, DemoRunWritesSeriesProbesSummaryAndResolvedCase) {
  sim::RunOptions opt;
  opt.case_file = kCases / "flag-gravity-2d.toml";
  opt.out_dir = temp_dir("demo");
  opt.overrides = {"run.end_time=0.1", "run.output_interval=0.05"};
  ASSERT_EQ(sim::run_case(opt), 0);
  // 0, 0.05, 0.1: three outputs listed in the .pvd.
  const std::string pvd = slurp(opt.out_dir / "flag.pvd");
  EXPECT_NE(pvd.find("flag_00000.vtu"), std::string::npos);
  EXPECT_NE(pvd.find("flag_00002.vtu"), std::string::npos);
  EXPECT_TRUE(fs::exists(opt.out_dir / "flag_00002.vtu"));
  // probes.csv: header + a row per probe sample (t = 0 and every 10 steps up to 500 steps).
  std::ifstream probes(opt.out_dir / "probes.csv");
  std::string header;
  std::getline(probes, header);
  EXPECT_EQ(header,
            "time,flag.position.trailing_edge.x,flag.position.trailing_edge.y,flag.total_energy");
  const std::string summary = slurp(opt.out_dir / "summary.json");
  EXPECT_NE(summary.find("\"steps\": 500"), std::string::npos) << summary;
  // The resolved case has the override and the filled-in defaults, and reloads to itself.
  const auto resolved = config::load_file(sim::case_schema(), opt.out_dir / "case.resolved.toml");
  EXPECT_DOUBLE_EQ(resolved["run"].get<double>("end_time"), 0.1);
  EXPECT_EQ(resolved.array("membrane")[0].get<std::string>("integrator"), "semi-implicit-euler");
  EXPECT_EQ(
      resolved.to_toml_string(),
      config::load_file(sim::case_schema(), opt.out_dir / "case.resolved.toml").to_toml_string());
}

TEST(Cases, MinimalCaseIsValid) {
  EXPECT_EQ(check_error(kMinimal), "");
}

TEST(Cases, UnknownKeyNamesFileLineColumnAndSuggests) {
  std::string text = kMinimal;
  text.replace(text.find("dt = 1e-4"), 9, "dtt = 1e-4");
  const std::string msg = check_error(text);
  EXPECT_NE(msg.find("case.toml:4:1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("unknown key 'run.dtt' (did you mean 'dt'?)"), std::string::npos) << msg;
}

TEST(Cases, UnknownPatchIsReportedAtItsKey) {
  std::string text = kMinimal;
  text.replace(text.find("\"leading_edge\""), 14, "\"leading_egde\"");
  const std::string msg = check_error(text);
  EXPECT_NE(msg.find("case.toml:13:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("membrane[0].bc[0].patch"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'leading_edge'"), std::string::npos) << msg;
}

TEST(Cases, MeshOfTheWrongDimensionIsAnError) {
  const std::string msg = check_error(kMinimal, {"dimension=3"});
  EXPECT_NE(msg.find("membrane[0].mesh.kind"), std::string::npos) << msg;
  EXPECT_NE(msg.find("makes a 2D membrane, but the case has dimension = 3"), std::string::npos)
      << msg;
}

TEST(Cases, MissingMassAndBadStiffnessAreNamed) {
  std::string msg = check_error(kMinimal, {"membrane[0].mass.total=0"});
  EXPECT_NE(msg.find("membrane[0].mass"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs a mass"), std::string::npos) << msg;
  msg = check_error(kMinimal, {"membrane[0].force[0].k=-5"});
  EXPECT_NE(msg.find("--set membrane[0].force[0].k=-5"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST(Cases, ProbeOfAnUnknownMembraneSuggestsTheRightOne) {
  std::string text = kMinimal;
  text += "[[probe]]\nmembrane = \"membrne\"\nquantity = \"position\"\nnode = 4\n";
  const std::string msg = check_error(text);
  EXPECT_NE(msg.find("probe[0].membrane"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'membrane'"), std::string::npos) << msg;
}

TEST(Cases, UnwritableOutputFolderIsAClearError) {
  const fs::path dir = temp_dir("ro");
  std::ofstream(dir / "case.toml") << kMinimal;
  sim::RunOptions opt;
  opt.case_file = dir / "case.toml";
  opt.out_dir = dir / "case.toml" / "sub"; // a path below a regular file cannot be created
  try {
    sim::run_case(opt);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot create output folder"), std::string::npos)
        << e.what();
  }
}

TEST(Cases, MeshCommandWritesReadableMeshes) {
  const fs::path dir = temp_dir("mesh_command");
  sim::MeshOptions o;
  o.kind = "rectangle";
  o.n = 4;
  o.m = 3;
  o.split = "four";
  o.angle_deg = 30.0;
  o.out = dir / "plate.vtu";
  ASSERT_EQ(sim::write_mesh(o), 0);
  const auto plate = io::read_mesh<3>(o.out);
  EXPECT_EQ(plate.topology->faces().size(), 4u * 4 * 3); // four triangles per cell
  o.kind = "line";
  o.n = 9;
  o.out = dir / "line.vtk";
  ASSERT_EQ(sim::write_mesh(o), 0);
  const auto line = io::read_mesh<2>(o.out);
  EXPECT_EQ(line.n_nodes(), 9);
  EXPECT_NEAR(line.points.back()[1], std::sin(M_PI / 6.0), 1e-12); // rotated by 30°
  o.kind = "biconcave"; // Evans & Fung's red cell, 642 nodes, diameter 2 R0 along x and y
  o.level = 3;
  o.radius = 3.91;
  o.out = dir / "rbc.vtu";
  ASSERT_EQ(sim::write_mesh(o), 0);
  const auto rbc = io::read_mesh<3>(o.out);
  EXPECT_EQ(rbc.n_nodes(), 642);
  double x_max = 0.0, z_max = 0.0;
  for (const auto& p : rbc.points) {
    x_max = std::max(x_max, p[0]);
    z_max = std::max(z_max, p[2]);
  }
  EXPECT_NEAR(x_max, 3.91, 1e-12);
  EXPECT_LT(z_max, 0.5 * 3.91); // a disc, not a sphere
}

// ----------------------------------------------------------------------------- rigid bodies

namespace {
const char* kBody = R"(dimension = 2
[run]
end_time = 0.1
dt = 0.01
[fluid]
nu = 0.01
density = 1.0
grid = { cells = [32, 32], length = [3.2, 3.2], origin = [-1.6, -1.6] }
  [fluid.bc]
  x_min = { kind = "wall" }
  x_max = { kind = "wall" }
  y_min = { kind = "wall" }
  y_max = { kind = "wall" }
[[body]]
name = "cylinder"
mesh = { kind = "circle", n_nodes = 35, radius = 0.5 }
  [body.motion]
  kind = "oscillating"
  direction = [1.0, 0.0]
  amplitude = 0.1
  frequency = 1.0
[[probe]]
body = "cylinder"
quantity = "force_coefficient"
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}
} // namespace

TEST(Cases, RigidBodyCaseIsValid) {
  EXPECT_EQ(check_error(kBody), "");
}

TEST(Cases, UnknownBodyMotionSuggestsTheKnownOnes) {
  const std::string msg = check_error(with(kBody, "\"oscillating\"", "\"oscilating\""));
  EXPECT_NE(msg.find("case.toml:18:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("body[0].motion.kind"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'oscillating'"), std::string::npos) << msg;
}

TEST(Cases, BodyMotionVectorsNeedOneComponentPerAxis) {
  std::string msg = check_error(with(kBody, "direction = [1.0, 0.0]", "direction = [1.0, 0, 0]"));
  EXPECT_NE(msg.find("case.toml:19:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("body[0].motion.direction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("needs 2 components in a 2D case, got 3"), std::string::npos) << msg;
  msg = check_error(with(kBody, "direction = [1.0, 0.0]", "direction = [0.0, 0.0]"));
  EXPECT_NE(msg.find("body[0].motion.direction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("must not be zero"), std::string::npos) << msg;
}

TEST(Cases, BodyMotionKeysAreCheckedPerKind) {
  // A translating body needs its velocity; a rotating 2D body turns about z only.
  std::string text = with(kBody,
                          "kind = \"oscillating\"\n  direction = [1.0, 0.0]\n  "
                          "amplitude = 0.1\n  frequency = 1.0",
                          "kind = \"translating\"");
  std::string msg = check_error(text);
  EXPECT_NE(msg.find("body[0].motion.velocity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("missing"), std::string::npos) << msg;
  text =
      with(text, "kind = \"translating\"", "kind = \"rotating\"\n  angular_velocity = [1.0, 2.0]");
  msg = check_error(text);
  EXPECT_NE(msg.find("case.toml:19:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("body[0].motion.angular_velocity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("rotates about z: give [ω_z] or [0, 0, ω_z]"), std::string::npos) << msg;
  msg = check_error(with(kBody, "frequency = 1.0", "frequency = -1.0"));
  EXPECT_NE(msg.find("body[0].motion.frequency"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST(Cases, BodyNeedsAFluidAndAUniqueName) {
  std::string msg = check_error(kMinimal + std::string("[[body]]\nmesh = { kind = \"circle\", "
                                                       "n_nodes = 8, radius = 0.5 }\n"));
  EXPECT_NE(msg.find("case.toml:14:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("body[0]"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a rigid body needs a fluid"), std::string::npos) << msg;
  msg = check_error(std::string(kBody) + "[[body]]\nname = \"cylinder\"\nmesh = { kind = "
                                         "\"circle\", n_nodes = 8, radius = 0.1 }\n");
  EXPECT_NE(msg.find("body[1].name"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'cylinder' names another body or membrane"), std::string::npos) << msg;
}

TEST(Cases, BodyRetractionNeedsAClosedMeshAndMarkersInside) {
  std::string msg = check_error(
      with(kBody, "{ kind = \"circle\", n_nodes = 35, radius = 0.5 }",
           "{ kind = \"line\", n_nodes = 11, start = [-0.5, 0.0], end = [0.5, 0.0] }\nretraction "
           "= 0.3"));
  EXPECT_NE(msg.find("body[0].retraction"), std::string::npos) << msg;
  EXPECT_NE(msg.find("case.toml:17:"), std::string::npos) << msg;
  msg = check_error(kBody, {"body[0].mesh.centre=[1.5, 0.0]"});
  EXPECT_NE(msg.find("outside the domain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'cylinder'"), std::string::npos) << msg;
}

TEST(Cases, BodyProbesNameTheirBodyAndQuantity) {
  std::string msg = check_error(with(kBody, "body = \"cylinder\"", "body = \"cilinder\""));
  EXPECT_NE(msg.find("case.toml:23:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("probe[0].body"), std::string::npos) << msg;
  EXPECT_NE(msg.find("did you mean 'cylinder'"), std::string::npos) << msg;
  msg = check_error(with(kBody, "\"force_coefficient\"", "\"kinetic_energy\""));
  EXPECT_NE(msg.find("probe[0].quantity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("a body probe records one of hydro_force, force_coefficient, hydro_moment"),
            std::string::npos)
      << msg;
  msg = check_error(kMinimal + std::string("[[probe]]\nquantity = \"hydro_moment\"\n"));
  EXPECT_NE(msg.find("probe[0].quantity"), std::string::npos) << msg;
  EXPECT_NE(msg.find("hydro_moment is recorded for rigid bodies"), std::string::npos) << msg;
}

// Adaptive dt from a fluid at rest has no CFL to follow: the run says which key gives the first
// step (fluid.dt_max), and runs with it.
TEST(Cases, AdaptiveDtFromRestNeedsDtMaxAndNamesIt) {
  sim::RunOptions opt;
  opt.case_file = kCases / "lid-driven-cavity-2d.toml";
  opt.out_dir = temp_dir("adaptive_dt_from_rest");
  opt.overrides = {"fluid.cfl=0.5", "run.end_time=0.02", "fluid.grid.cells=[16,16]"};
  try {
    (void)sim::run_case(opt);
    ADD_FAILURE() << "a fluid at rest with fluid.cfl > 0 and no fluid.dt_max ran";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("set fluid.dt_max"), std::string::npos) << e.what();
  }
  opt.overrides.push_back("fluid.dt_max=0.01");
  opt.overwrite = true;
  EXPECT_EQ(sim::run_case(opt), 0);
}
