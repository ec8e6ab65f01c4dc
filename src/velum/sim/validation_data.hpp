#pragma once
/// \file Where the validation cases are: one folder per case (case.toml, reference.csv,
/// quick-reference.csv, SOURCE.md), found at run time, so that an installed `velum validate`
/// runs without the source tree.
#include <filesystem>
#include <string>

namespace velum::sim {

/// The folder holding validation/<case>/: $VELUM_VALIDATION_DIR when set, else
/// PREFIX/share/velum/validation for the executable at PREFIX/bin/velum (the install puts the
/// cases there), else BUILD/share/velum/validation for BUILD/velum or BUILD/tests/test_* (the
/// build tree links it to the source's validation/).
/// Throws velum::Error naming the folders tried when none exists.
std::filesystem::path validation_dir();

/// validation_dir() / name.
std::filesystem::path validation_case_dir(const std::string& name);

/// The folder of the scripts installed beside the cases (PREFIX/share/velum/scripts), or empty
/// when there is none.
std::filesystem::path installed_scripts_dir();

} // namespace velum::sim
