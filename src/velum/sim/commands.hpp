#pragma once
/// \file The verbs of the `velum` command line, as library functions (the app only parses);
/// `validate` lives in validate_command.cpp.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace velum::sim {

struct RunOptions {
  std::filesystem::path case_file;
  std::filesystem::path out_dir;      ///< empty: out/<case name>
  std::vector<std::string> overrides; ///< "key=value" strings from --set
  int threads = 0;                    ///< 0: OpenMP default
  /// A checkpoint (OUT/checkpoint_NNNNN) to continue from; the outputs go to its folder unless
  /// out_dir is given.
  std::filesystem::path restart;
  /// "key=v1,v2,...": one run per value into OUT/key=v/, summaries collected in OUT/sweep.csv.
  /// Commas inside brackets belong to the value (key=[1,2],[3,4]).
  std::string sweep;
  /// A fresh run into a folder that holds an earlier run's outputs deletes them first (and logs
  /// which); without it such a run is refused.
  bool overwrite = false;
};

/// `velum run`: validates the case, runs it (or continues it from opt.restart, or sweeps a key),
/// writes OUT/. Returns the process exit code: 0, 1 (a sweep case failed), or 128 + signal when
/// interrupted by SIGINT/SIGTERM (after writing a checkpoint and printing how to resume).
int run_case(const RunOptions& opt);

/// The values of a sweep "key=v1,v2,..." split at the commas outside brackets and quotes.
std::pair<std::string, std::vector<std::string>> parse_sweep(const std::string& spec);

/// The shell command that continues an interrupted run from `checkpoint`.
std::string resume_command(const RunOptions& opt, const std::filesystem::path& checkpoint);

/// `velum check`: validates the case without running; prints a one-line summary.
int check_case(const std::filesystem::path& case_file, const std::vector<std::string>& overrides);

/// `velum config-doc`: the case-file reference generated from the schema (Markdown).
std::string config_doc();

struct MeshOptions {
  std::string kind;          ///< line | circle | rectangle | icosphere | biconcave
  int n = 16;                ///< nodes (line, circle), cells along u (rectangle)
  int m = 8;                 ///< cells along v (rectangle)
  int level = 2;             ///< icosphere / biconcave subdivision level
  double length = 1.0;       ///< line length / rectangle edge u length
  double width = 1.0;        ///< rectangle edge v length
  double radius = 1.0;       ///< circle / icosphere radius, biconcave R0
  double angle_deg = 0.0;    ///< orientation of the line / rectangle (about z)
  std::string split = "two"; ///< rectangle: two | four triangles per cell
  std::filesystem::path out; ///< .vtu or .vtk
};

/// `velum mesh`: writes a generated mesh.
int write_mesh(const MeshOptions& opt);

/// `velum validate --check`: checks (as `velum check` does) each case's case.toml and every run
/// of its validate.toml, without running them; all cases when `names` is empty. Returns 1 when
/// one failed.
int check_validation_cases(const std::vector<std::string>& names);

/// `velum validate`: runs validation cases (all when names is empty) and writes the report, and
/// the rows of each case to REPORT_DIR/validation/<case>[-quick]-rows.csv; `cases_run` (optional)
/// receives the names of the cases run. Returns the exit code: 1 when a checked row failed.
int validate(const std::vector<std::string>& names, bool quick, bool list_only,
             const std::filesystem::path& report_dir,
             std::vector<std::string>* cases_run = nullptr);

} // namespace velum::sim
