#include "velum/core/memory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <limits>
#include <unistd.h>

namespace velum {

namespace {

// A "Key:  N kB" line of /proc/meminfo, in bytes (0 when absent).
std::uint64_t meminfo_bytes(const std::string& key) {
  std::ifstream in("/proc/meminfo");
  std::string k;
  std::uint64_t kb = 0;
  std::string unit;
  while (in >> k >> kb >> unit)
    if (k == key + ":") return kb * 1024;
  return 0;
}

// A number in a cgroup v2 file ("max" or unreadable: none).
std::uint64_t cgroup_value(const char* file) {
  std::ifstream in(file);
  std::string s;
  if (!(in >> s) || s == "max") return 0;
  try {
    return std::stoull(s);
  } catch (...) {
    return 0;
  }
}

} // namespace

std::uint64_t available_memory_bytes() {
  if (const char* v = std::getenv("VELUM_MEMORY_AVAILABLE"); v && *v) {
    try {
      return std::stoull(v);
    } catch (...) {
      // an unreadable override is ignored: the machine's figure follows
    }
  }
  std::uint64_t avail = meminfo_bytes("MemAvailable");
  if (avail == 0) {
    const long pages = ::sysconf(_SC_AVPHYS_PAGES), size = ::sysconf(_SC_PAGESIZE);
    avail = pages > 0 && size > 0
                ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(size)
                : std::numeric_limits<std::uint64_t>::max();
  }
  const std::uint64_t limit = cgroup_value("/sys/fs/cgroup/memory.max");
  if (limit > 0) {
    const std::uint64_t used = cgroup_value("/sys/fs/cgroup/memory.current");
    avail = std::min(avail, limit > used ? limit - used : 0);
  }
  return avail;
}

std::string format_bytes(double b) {
  if (!std::isfinite(b)) return "an unbounded amount";
  static const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 999.5 && u < 6) {
    b /= 1000.0;
    ++u;
  }
  return fmt::format("{:.3g} {}", b, units[u]);
}

std::string memory_shortfall(double bytes, const std::string& how, double already) {
  const double avail = static_cast<double>(available_memory_bytes());
  if (bytes + already <= avail) return "";
  return fmt::format(
      "needs about {} of memory ({}){}, but {} is available (MemAvailable, or the "
      "cgroup limit)",
      format_bytes(bytes), how,
      already > 0.0 ? fmt::format(" on top of {} for the rest of the case", format_bytes(already))
                    : "",
      format_bytes(avail));
}

} // namespace velum
