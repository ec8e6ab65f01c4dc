#include "velum/core/atomic_file.hpp"
#include "velum/core/error.hpp"
#include "velum/core/strings.hpp"
#include "velum/sim/commands.hpp"
#include "velum/sim/validation.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <iterator>

namespace velum::sim {

namespace fs = std::filesystem;

int validate(const std::vector<std::string>& names, bool quick, bool list_only,
             const fs::path& report_dir) {
  const auto& cases = validation_cases();
  std::vector<std::string> known;
  for (const auto& c : cases) known.push_back(c.name);
  if (list_only) {
    for (const auto& c : cases) fmt::print("{:<28} {}\n", c.name, c.description);
    return 0;
  }
  for (const auto& n : names)
    if (std::find(known.begin(), known.end(), n) == known.end()) {
      const std::string hint = did_you_mean(n, known);
      throw Error(fmt::format("unknown validation case '{}'{}; known: {}", n,
                              hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                              join(known)));
    }
  std::vector<ValidationRow> rows;
  std::vector<std::string> ran;
  for (const auto& c : cases) {
    if (!names.empty() && std::find(names.begin(), names.end(), c.name) == names.end()) continue;
    ran.push_back(c.name);
    fmt::print("validate {}{} ...\n", c.name, quick ? " (quick)" : "");
    std::fflush(stdout);
    for (auto& r : c.run(quick)) {
      fmt::print("  {:<40} ref {:<12.6g} velum {:<12.6g} err {:<10.3g} tol {:<8.3g} {}\n",
                 r.quantity, r.reference, r.value, r.error, r.tolerance, r.pass ? "pass" : "FAIL");
      rows.push_back(std::move(r));
    }
  }
  ensure_writable_directory(report_dir);
  const fs::path report = report_dir / (quick ? "validation-quick.md" : "validation.md");
  std::string existing;
  if (fs::exists(report)) {
    std::ifstream in(report);
    existing.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // Only the rows of the cases run are replaced; the rest of the report stays.
  write_text_atomically(report, update_validation_report(existing, rows, ran, quick));
  const auto failed =
      std::count_if(rows.begin(), rows.end(), [](const auto& r) { return !r.pass; });
  fmt::print("{} of {} checks passed; report: {}\n", rows.size() - static_cast<std::size_t>(failed),
             rows.size(), report.string());
#ifdef VELUM_SOURCE_DIR
  // One plot per case (error against tolerance) beside the report, by matplotlib; optional.
  const fs::path script = fs::path(VELUM_SOURCE_DIR) / "scripts" / "plot_validation.py";
  if (fs::exists(script) && fs::exists("/usr/bin/python3")) {
    std::string cmd = fmt::format("/usr/bin/python3 '{}' '{}' '{}'", script.string(),
                                  report.string(), (report_dir / "validation").string());
    for (const auto& n : ran) cmd += " '" + n + "'";
    if (std::system((cmd + " > /dev/null").c_str()) == 0)
      fmt::print("plots: {}/<case>{}-checks.png\n", (report_dir / "validation").string(),
                 quick ? "-quick" : "");
    else
      fmt::print("plots: not written (needs /usr/bin/python3 with matplotlib)\n");
  }
#endif
  return failed == 0 ? 0 : 1;
}

} // namespace velum::sim
