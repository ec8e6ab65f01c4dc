#pragma once
/// \file Named spdlog loggers, one per module ("mesh", "structure", "fluid", ...).
#include <memory>
#include <spdlog/spdlog.h>
#include <string>

namespace velum {

/// The logger for a module; created on first use, writes to stderr (and to the run's log file
/// once add_log_file() was called).
std::shared_ptr<spdlog::logger> logger(const std::string& module);

/// Sends every module's output also to `path` (the run's OUT/log.txt); `append` keeps what an
/// earlier run wrote there (a restart).
void add_log_file(const std::string& path, bool append = false);

/// Stops writing to the log files added by add_log_file() (the end of a run).
void remove_log_files();

/// Writes `message` as an error of `module` to the log files only (the app prints it on stderr
/// itself): a run that fails leaves its reason in OUT/log.txt.
void log_to_files(const std::string& module, const std::string& message);

/// Sets the level of every logger ("trace", "debug", "info", "warn", "error", "off").
void set_log_level(const std::string& level);

} // namespace velum
