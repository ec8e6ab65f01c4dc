#pragma once
// The plots of `velum validate`: one figure per case run (error against tolerance), drawn by
// scripts/plot_validation.py with matplotlib from the rows csv files; optional.
#include <filesystem>
#include <string>
#include <vector>

namespace velum::app {

/// Runs PREFIX/share/velum/scripts/plot_validation.py on REPORT_DIR/validation for `cases`, and
/// says where the plots are, or why there are none (no script, no /usr/bin/python3 with
/// matplotlib).
void plot_validation(const std::filesystem::path& report_dir, bool quick,
                     const std::vector<std::string>& cases);

} // namespace velum::app
