#pragma once
/// \file Atomic file output: write to "<path>.tmp.<pid>", flush, then rename over <path>, so a
/// reader (or a crash) never sees a half-written file under the final name.
#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <string_view>

namespace velum {

/// Calls write(stream) on a temporary file next to `path` and renames it onto `path`.
/// Throws velum::Error naming the path when the folder is missing or unwritable or the disk full;
/// the temporary file is removed on every failure path (a throwing `write` included).
void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& write, bool binary = false);

/// The message for a write to `path` that failed with errno `error_number` (0: unknown): names
/// the cause (ENOSPC, EFBIG, EDQUOT, ...) and the usual remedies.
std::string write_failure(const std::filesystem::path& path, int error_number);

/// Convenience: writes `contents` atomically.
void write_text_atomically(const std::filesystem::path& path, std::string_view contents);

/// Creates `dir` (and parents) if needed; throws velum::Error with an actionable message if it
/// cannot be created or written to.
void ensure_writable_directory(const std::filesystem::path& dir);

} // namespace velum
