#pragma once
/// \file Memory the case may use, so that a size that cannot fit is refused at its key before
/// anything large is allocated (rather than ending in std::bad_alloc or the kernel's OOM killer).
#include <cstdint>
#include <string>

namespace velum {

/// Bytes this process may still allocate: MemAvailable of /proc/meminfo, lowered to the free
/// part of the cgroup's memory.max where one is set (containers, batch jobs); where neither is
/// readable, the free physical pages (sysconf). VELUM_MEMORY_AVAILABLE (bytes) overrides it.
std::uint64_t available_memory_bytes();

/// "3.9 GB", "512 MB", "12 kB" (powers of 1000, three significant digits).
std::string format_bytes(double bytes);

/// "" when an estimate of `bytes` fits in available_memory_bytes() less `already` (bytes
/// estimated for earlier parts of the same case); otherwise the sentence that says so: "needs
/// about 1.8 TB (estimate: ...), 23 GB available".
std::string memory_shortfall(double bytes, const std::string& how, double already = 0.0);

} // namespace velum
