#pragma once
// Numbers in result files and summaries.

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

namespace varm::io::detail {

/// JSON has no NaN or infinity: a value that is not finite is written as null.
inline nlohmann::json finite_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

/// `v` through a printf format that takes one double, e.g. "%.1f mm".
inline std::string printf_number(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

}  // namespace varm::io::detail
