#include "velum/core/atomic_file.hpp"

#include "velum/core/error.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <unistd.h>

namespace velum {

std::string write_failure(const std::filesystem::path& path, int error_number) {
  return fmt::format("writing '{}' failed: {} (disk full, quota exceeded, or beyond the file-size "
                     "limit of `ulimit -f`?)",
                     path.string(), error_number != 0 ? std::strerror(error_number) : "I/O error");
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary) {
  namespace fs = std::filesystem;
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, binary ? std::ios::binary | std::ios::trunc : std::ios::trunc);
    VELUM_CHECK(out.good(), "cannot write '{}': {} (is the output folder writable?)", path.string(),
                std::strerror(errno));
    // The temporary file goes on every failure path, a throwing writer's included.
    auto discard = [&] {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
    };
    errno = 0;
    try {
      write(out);
      out.flush();
    } catch (...) {
      discard();
      throw;
    }
    if (!out.good()) {
      const int e = errno;
      discard();
      throw Error(write_failure(path, e));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error(
        fmt::format("cannot rename '{}' onto '{}': {}", tmp.string(), path.string(), ec.message()));
  }
}

void write_text_atomically(const std::filesystem::path& path, std::string_view contents) {
  write_file_atomically(path, [&](std::ostream& os) {
    os.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  });
}

void ensure_writable_directory(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  VELUM_CHECK(!ec, "cannot create output folder '{}': {}", dir.string(), ec.message());
  VELUM_CHECK(fs::is_directory(dir), "output path '{}' exists but is not a folder", dir.string());
  VELUM_CHECK(::access(dir.c_str(), W_OK) == 0,
              "output folder '{}' is not writable; choose another with -o", dir.string());
}

} // namespace velum
