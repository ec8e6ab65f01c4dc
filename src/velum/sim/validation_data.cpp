#include "velum/sim/validation_data.hpp"

#include "velum/core/error.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <system_error>
#include <vector>

namespace velum::sim {

namespace fs = std::filesystem;

namespace {
// The share/velum folders a running executable looks in (Linux: /proc/self/exe): PREFIX/share/velum
// for PREFIX/bin/velum (and BUILD/share/velum for BUILD/tests/test_*), then BUILD/share/velum for
// BUILD/velum.
std::vector<fs::path> share_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const fs::path dir = exe.parent_path();
  return {dir.parent_path() / "share" / "velum", dir / "share" / "velum"};
}

// The first candidate holding `sub`, or empty.
fs::path find_shared(const char* sub) {
  for (const auto& c : share_candidates())
    if (fs::is_directory(c / sub)) return c / sub;
  return {};
}
} // namespace

fs::path validation_dir() {
  if (const char* env = std::getenv("VELUM_VALIDATION_DIR"); env != nullptr && *env != '\0') {
    VELUM_CHECK(fs::is_directory(env), "VELUM_VALIDATION_DIR={} is not a folder", env);
    return env;
  }
  const fs::path dir = find_shared("validation");
  if (!dir.empty()) return dir;
  std::string tried;
  for (const auto& c : share_candidates()) {
    if (!tried.empty()) tried += ", ";
    tried += (c / "validation").string();
  }
  throw Error(fmt::format("cannot find the validation cases (looked in {}): install Velum with "
                          "`cmake --install`, or set VELUM_VALIDATION_DIR to a validation/ folder",
                          tried.empty() ? std::string("PREFIX/share/velum/validation") : tried));
}

fs::path validation_case_dir(const std::string& name) {
  return validation_dir() / name;
}

fs::path installed_scripts_dir() {
  return find_shared("scripts");
}

} // namespace velum::sim
