#pragma once
/// \file The names of the coordinate axes in probe columns and messages.

namespace velum::sim {

/// "x", "y" or "z" for axis d = 0, 1, 2.
inline const char* axis_name(int d) {
  return d == 0 ? "x" : d == 1 ? "y" : "z";
}

} // namespace velum::sim
