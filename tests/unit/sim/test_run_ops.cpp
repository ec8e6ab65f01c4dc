// Run operation: the blow-up guard's messages, parameter sweeps, output folders that
// cannot be written, and the progress display.
#include "velum/config/load.hpp"
#include "velum/core/atomic_file.hpp"
#include "velum/core/error.hpp"
#include "velum/io/series.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/checkpoint.hpp"
#include "velum/sim/commands.hpp"
#include "velum/sim/progress.hpp"
#include "velum/sim/simulation.hpp"

#include "run_test_util.hpp"

#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace velum;
using ::testing::HasSubstr;
using namespace velum::test;

namespace {

const char* kFlag = R"(dimension = 2
[run]
end_time = 0.004
dt = 2.0e-4
output_interval = 0.001
[[membrane]]
name = "flag"
mesh = { kind = "line", n_nodes = 11, start = [0.0, 0.0], end = [1.0, 0.0] }
mass = { density = 1000.0, thickness = 0.01 }
  [[membrane.force]]
  style = "spring/linear"
  E = 1.0e6
  h = 0.01
  [[membrane.force]]
  style = "load/gravity"
  g = [0.0, -9.81]
  [[membrane.bc]]
  kind = "pin"
  patch = "leading_edge"
[[probe]]
name = "tip"
quantity = "position"
patch = "trailing_edge"
)";

// Every .pvd entry names a file that exists: the last good output stays readable.
void expect_readable_series(const fs::path& pvd) {
  const auto entries = io::read_pvd(pvd);
  EXPECT_FALSE(entries.empty());
  for (const auto& e : entries) EXPECT_TRUE(fs::exists(pvd.parent_path() / e.file)) << e.file;
}

} // namespace

TEST(BlowUpGuard, StretchedEdgeStopsWithStepTimeMembraneEdgeValueAndAdvice) {
  const fs::path dir = temp_dir("stretch");
  // A very soft spring under a huge load: the edges stretch far beyond 3 × rest length.
  const fs::path file = write_case(dir, kFlag);
  const auto o = options(file, dir / "out", {"membrane[0].force[1].g=[0.0,-1e7]"});
  const std::string e = error_of([&] { sim::run_case(o); });
  EXPECT_THAT(e, HasSubstr("the state blew up at step "));
  EXPECT_THAT(e, HasSubstr("(t = "));
  EXPECT_THAT(e, HasSubstr("membrane 'flag' edge "));
  EXPECT_THAT(e, HasSubstr("× its rest length"));
  EXPECT_THAT(e, HasSubstr("run.max_stretch = 3"));
  EXPECT_THAT(e, HasSubstr("Reduce run.dt"));
  EXPECT_THAT(slurp(dir / "out" / "summary.json"), HasSubstr("\"status\": \"failed\""));
  expect_readable_series(dir / "out" / "flag.pvd");
}

TEST(BlowUpGuard, NonFiniteStateStopsWithinOneStep) {
  const fs::path dir = temp_dir("nan");
  const fs::path file = write_case(dir, kFlag);
  // Without the stretch bound an unstable explicit step overflows to Inf/NaN; the guard runs
  // every step, so it stops at the first non-finite position.
  const auto o = options(file, dir / "out",
                         {"run.max_stretch=0", "run.dt=0.05", "run.end_time=100",
                          "run.output_interval=50", "membrane[0].substeps=1"});
  const std::string e = error_of([&] { sim::run_case(o); });
  EXPECT_THAT(e, HasSubstr("membrane 'flag' node "));
  EXPECT_THAT(e, HasSubstr("has position"));
  EXPECT_THAT(e, HasSubstr("reduce run.dt"));
  const auto step = std::stol(e.substr(e.find("at step ") + 8));
  const std::string csv = slurp(dir / "out" / "probes.csv");
  EXPECT_EQ(csv.find("nan"), std::string::npos); // stopped before recording a bad row
  EXPECT_EQ(csv.find("inf"), std::string::npos);
  EXPECT_GT(step, 1);
  expect_readable_series(dir / "out" / "flag.pvd");
}

TEST(BlowUpGuard, CflAboveTheFluidLimitStops) {
  const fs::path dir = temp_dir("cfl");
  const std::string text = R"(dimension = 2
[run]
end_time = 0.12
dt = 0.06
[fluid]
nu = 0.01
initial_velocity = [1.0, 0.0]
grid = { cells = [16, 16], length = [1.0, 1.0] }
)";
  const fs::path file = write_case(dir, text);
  const std::string e = error_of([&] { sim::run_case(options(file, dir / "out")); });
  EXPECT_THAT(e, HasSubstr("CFL number 0.96"));
  EXPECT_THAT(e, HasSubstr("exceeds fluid.cfl_max = 0.8"));
  EXPECT_THAT(e, HasSubstr("at step 0, t = 0"));
  EXPECT_THAT(e, HasSubstr("Reduce run.dt"));
  EXPECT_THAT(slurp(dir / "out" / "summary.json"), HasSubstr("CFL number"));
  expect_readable_series(dir / "out" / "fluid.pvd");
}

namespace {
// Two triangles sharing the diagonal 1-2 of the unit square (rectangle nx = ny = 1).
const char* kSquare = R"(dimension = 3
[run]
end_time = 0.01
dt = 0.001
[[membrane]]
name = "sheet"
mesh = { kind = "rectangle", nx = 1, ny = 1 }
mass = { total = 1.0 }
  [[membrane.force]]
  style = "spring/linear"
  k = 1.0
)";
} // namespace

TEST(BlowUpGuard, FoldedOrCollapsedTriangleIsNamed3D) {
  const auto c = config::load_string(sim::case_schema(), kSquare, "sheet.toml");
  sim::Simulation<3> sim(c, ".");
  EXPECT_NO_THROW(sim.check_state());
  auto& m = sim.membranes()[0].model().membrane();
  const auto& topo = m.topology();
  ASSERT_EQ(topo.hinges().size(), 1u);
  const auto h = topo.hinges()[0];
  auto& x = m.positions();
  const auto x0 = x;
  // Mirror node d across the hinge edge: every edge keeps its length, the triangles overlap.
  const auto a = x[static_cast<std::size_t>(h.nodes[0])],
             b = x[static_cast<std::size_t>(h.nodes[1])];
  auto& d = x[static_cast<std::size_t>(h.nodes[3])];
  const auto t = (b - a) / norm(b - a);
  const auto foot = a + t * dot(d - a, t);
  d = foot * 2.0 - d;
  std::string e = error_of([&] { sim.check_state(); });
  EXPECT_THAT(e, HasSubstr("membrane 'sheet' is folded at edge"));
  EXPECT_THAT(e, HasSubstr("turned by 180.0°"));
  EXPECT_THAT(e, HasSubstr("> 90°"));
  // Collapse: node c onto the middle of the hinge edge.
  x = x0;
  x[static_cast<std::size_t>(h.nodes[2])] = (a + b) * 0.5;
  e = error_of([&] { sim.check_state(); });
  EXPECT_THAT(e, HasSubstr("membrane 'sheet' triangle "));
  EXPECT_THAT(e, HasSubstr("collapsed to "));
  EXPECT_THAT(e, HasSubstr("× its rest area"));
  x = x0;
  EXPECT_NO_THROW(sim.check_state());
}

TEST(Sweep, ParsesValuesWithBracketsAndRefusesEmptyOnes) {
  const auto [k, v] = sim::parse_sweep("fluid.grid.cells=[8,8],[16,16]");
  EXPECT_EQ(k, "fluid.grid.cells");
  EXPECT_EQ(v, (std::vector<std::string>{"[8,8]", "[16,16]"}));
  EXPECT_EQ(sim::parse_sweep("title=\"a,b\",c").second, (std::vector<std::string>{"\"a,b\"", "c"}));
  EXPECT_THAT(error_of([] { sim::parse_sweep("run.dt"); }), HasSubstr("expected key=v1,v2"));
  EXPECT_THAT(error_of([] { sim::parse_sweep("run.dt=1,,2"); }), HasSubstr("an empty value"));
}

TEST(Sweep, RunsOneCasePerValueAndCollectsTheSummaries) {
  const fs::path dir = temp_dir("sweep");
  const fs::path file = write_case(dir, kFlag);
  auto o = options(file, dir / "out");
  o.sweep = "membrane[0].force[1].g=[0.0,-9.81],[0.0,-4.9]";
  ASSERT_EQ(sim::run_case(o), 0);
  for (const char* sub :
       {"membrane_0_.force_1_.g=_0.0_-9.81_", "membrane_0_.force_1_.g=_0.0_-4.9_"})
    EXPECT_TRUE(fs::exists(dir / "out" / sub / "summary.json")) << sub;
  std::istringstream csv(slurp(dir / "out" / "sweep.csv"));
  std::string header, r1, r2, extra;
  std::getline(csv, header);
  std::getline(csv, r1);
  std::getline(csv, r2);
  EXPECT_FALSE(std::getline(csv, extra));
  EXPECT_THAT(header, HasSubstr("membrane[0].force[1].g,folder,status,tip.x.final,tip.x.mean"));
  EXPECT_THAT(header, HasSubstr("tip.y.amplitude"));
  EXPECT_THAT(header, HasSubstr("tip.y.frequency"));
  EXPECT_THAT(r1, HasSubstr("\"[0.0,-9.81]\",membrane_0_.force_1_.g=_0.0_-9.81_,completed,"));
  EXPECT_THAT(r2, HasSubstr("completed"));
  // The metrics are those of each run: the tip falls further under the larger g.
  auto final_y = [&](const std::string& row) {
    std::vector<std::string> h, v;
    std::string x;
    std::istringstream hs(header);
    while (std::getline(hs, x, ',')) h.push_back(x);
    // The first value is quoted and holds one comma.
    std::istringstream vs(row.substr(row.find("\",") + 2));
    v.push_back("value");
    while (std::getline(vs, x, ',')) v.push_back(x);
    const auto i = std::find(h.begin(), h.end(), "tip.y.final") - h.begin();
    return std::stod(v[static_cast<std::size_t>(i)]);
  };
  EXPECT_LT(final_y(r1), final_y(r2));
  EXPECT_LT(final_y(r2), 0.0);
}

TEST(Sweep, ABadValueIsReportedBeforeAnyRun) {
  const fs::path dir = temp_dir("sweep_bad");
  const fs::path file = write_case(dir, kFlag);
  auto o = options(file, dir / "out");
  o.sweep = "run.dt=1e-4,-1";
  EXPECT_THAT(error_of([&] { sim::run_case(o); }), HasSubstr("run.dt"));
  EXPECT_FALSE(fs::exists(dir / "out" / "run.dt=1e-4"));
}

TEST(RobustOutput, AnOutputPathBelowAFileIsNamed) {
  const fs::path dir = temp_dir("unwritable");
  const fs::path file = write_case(dir, kFlag);
  std::ofstream(dir / "plain") << "x";
  EXPECT_THAT(error_of([&] { sim::run_case(options(file, dir / "plain" / "out")); }),
              HasSubstr("cannot create output folder"));
}

TEST(RobustOutput, AReadOnlyOutputFolderIsNamed) {
  if (::geteuid() == 0) GTEST_SKIP() << "root ignores directory permissions";
  const fs::path dir = temp_dir("readonly");
  const fs::path file = write_case(dir, kFlag);
  fs::create_directories(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  EXPECT_THAT(error_of([&] { sim::run_case(options(file, dir / "ro")); }),
              HasSubstr("is not writable; choose another with -o"));
  fs::permissions(dir / "ro", fs::perms::owner_all);
}

TEST(RobustOutput, AFailedWriteLeavesNeitherAPartialFileNorItsTemporary) {
  const fs::path dir = temp_dir("partial");
  write_text_atomically(dir / "summary.json", "old, complete\n");
  // A stream error in the middle (what a full disk gives) keeps the old file.
  const std::string e = error_of([&] {
    write_file_atomically(dir / "summary.json", [](std::ostream& os) {
      os << "{ half";
      os.setstate(std::ios::badbit);
    });
  });
  EXPECT_THAT(e, HasSubstr("disk full"));
  EXPECT_EQ(slurp(dir / "summary.json"), "old, complete\n");
  int files = 0;
  for ([[maybe_unused]] const auto& f : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(RobustOutput, AFullDiskIsReportedWhenWritingACheckpoint) {
  // /dev/full fails every write with ENOSPC, as a full disk does.
  std::ofstream full("/dev/full", std::ios::binary);
  if (!full.good()) GTEST_SKIP() << "no /dev/full";
  sim::Checkpoint ck;
  ck.dimension = 2;
  ck.reals["x"] = std::vector<double>(1 << 16, 1.0);
  EXPECT_THAT(error_of([&] { sim::write_checkpoint(full, ck, "OUT/checkpoint_00010"); }),
              HasSubstr("writing 'OUT/checkpoint_00010' failed: No space left on device (disk "
                        "full"));
}

TEST(Progress, PlainLinesEveryNStepsWhenNotATerminal) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    sim::Progress p(0.0, 1.0, 2, f);
    for (int s = 1; s <= 4; ++s) p.update(s, 0.25 * s, 0.25, "CFL 0.1");
    p.finish(4, 1.0);
  }
  std::rewind(f);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, f)) out += buf;
  std::fclose(f);
  EXPECT_THAT(out, HasSubstr("step 2 t=0.5 (50.0%) dt=0.25 CFL 0.1 wall "));
  EXPECT_THAT(out, HasSubstr("step 4 t=1 (100.0%)"));
  EXPECT_EQ(out.find("step 1 "), std::string::npos);
  EXPECT_EQ(out.find('\r'), std::string::npos);
  EXPECT_THAT(out, HasSubstr("done: 4 steps to t=1 in "));
}

TEST(Progress, LiveBarWithEtaOnATerminal) {
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
  if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0)
    GTEST_SKIP() << "no pseudo-terminal";
  const int slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
  ASSERT_GE(slave, 0);
  std::FILE* f = ::fdopen(slave, "w");
  ASSERT_NE(f, nullptr);
  {
    sim::Progress p(0.0, 2.0, 1000, f);
    ::usleep(120000); // the bar redraws at most 10 times a second
    p.update(5, 0.5, 0.1, "CFL 0.2");
    p.finish(5, 0.5);
  }
  std::fclose(f);
  std::string out;
  char buf[512];
  for (ssize_t n; (n = ::read(master, buf, sizeof buf)) > 0;) {
    out.append(buf, static_cast<std::size_t>(n));
    if (out.find("done:") != std::string::npos && out.back() == '\n') break;
  }
  ::close(master);
  EXPECT_THAT(out, HasSubstr("\r[######"));
  EXPECT_THAT(out, HasSubstr(" 25.0% step 5 t=0.5"));
  EXPECT_THAT(out, HasSubstr("ETA "));
}

TEST(Progress, DurationsAreShort) {
  EXPECT_EQ(sim::format_duration(12.34), "12.3s");
  EXPECT_EQ(sim::format_duration(185.0), "3m05s");
  EXPECT_EQ(sim::format_duration(3720.0), "1h02m");
  EXPECT_EQ(sim::format_duration(NAN), "?");
}

TEST(Progress, NoNegativeEtaWhenTheLastStepEndsPastTheEndTime) {
  // The adaptive last step may overshoot end_time: the estimate is then 0 s, not "-0.6s".
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  sim::Progress p(0.0, 0.055, 1, f);
  EXPECT_EQ(p.eta(0.056351), 0.0);
  EXPECT_GE(p.eta(0.02), 0.0); // mid-run: elapsed * remaining / done
  std::fclose(f);
}
