#include "varm/error.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace varm {

std::string format_number(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) value = 0.0;  // never "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", value);
  // Prefer the shortest form that reads back exactly.
  // Below 1e6 every integer digit is kept: 20, not 2e+01.
  const double a = std::abs(value);
  const int digits = a >= 1 && a < 1e6 ? static_cast<int>(std::floor(std::log10(a))) + 1 : 1;
  for (int precision = digits; precision <= 17; ++precision) {
    char shorter[32];
    std::snprintf(shorter, sizeof shorter, "%.*g", precision, value);
    if (std::strtod(shorter, nullptr) == value) return shorter;
  }
  return buf;
}

std::string format_quantity(double value, const char* unit) {
  if (!std::isfinite(value)) return format_number(value) + " " + unit;
  if (value == 0) value = 0.0;  // never "-0 mm"
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g %s", value, unit);
  return buf;
}

std::string format_length(double metres) {
  return std::abs(metres) < 1.0 ? format_quantity(1000 * metres, "mm") : format_quantity(metres, "m");
}

std::string did_you_mean(const std::string& found, const std::vector<std::string>& valid) {
  // Edit distance with transpositions (optimal string alignment), case-insensitive.
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  auto distance = [&](const std::string& a, const std::string& b) {
    const size_t w = b.size() + 1;
    std::vector<size_t> d((a.size() + 1) * w);
    for (size_t i = 0; i <= a.size(); ++i) d[i * w] = i;
    for (size_t j = 0; j <= b.size(); ++j) d[j] = j;
    for (size_t i = 1; i <= a.size(); ++i)
      for (size_t j = 1; j <= b.size(); ++j) {
        const bool same = lower(a[i - 1]) == lower(b[j - 1]);
        size_t v = std::min({d[(i - 1) * w + j] + 1, d[i * w + j - 1] + 1, d[(i - 1) * w + j - 1] + (same ? 0 : 1)});
        if (i > 1 && j > 1 && lower(a[i - 1]) == lower(b[j - 2]) && lower(a[i - 2]) == lower(b[j - 1]))
          v = std::min(v, d[(i - 2) * w + j - 2] + 1);
        d[i * w + j] = v;
      }
    return d.back();
  };
  const std::string* best = nullptr;
  size_t best_d = 0;
  for (const std::string& v : valid) {
    const size_t d = distance(found, v);
    if (!best || d < best_d) best = &v, best_d = d;
  }
  if (!best || *best == found) return "";
  const size_t longer = std::max(found.size(), best->size());
  if (best_d > std::max<size_t>(1, longer / 3)) return "";
  return "; did you mean \"" + *best + "\"?";
}

void require(bool ok, const char* section, const char* name, const std::string& expected,
             double found) {
  if (!ok) throw InputError(std::string(section) + "." + name, expected, format_number(found));
}

void require_positive(double value, const char* section, const char* name) {
  require(value > 0 && std::isfinite(value), section, name, "a positive number", value);
}

void require_non_negative(double value, const char* section, const char* name) {
  require(value >= 0 && std::isfinite(value), section, name, "a non-negative number", value);
}

void require_in_range(int value, int lo, int hi, const char* section, const char* name) {
  if (!(value >= lo && value <= hi))
    throw InputError(std::string(section) + "." + name,
                     "an integer from " + std::to_string(lo) + " to " + std::to_string(hi), std::to_string(value));
}

void check_choice(const std::string& option, const std::string& found, const std::vector<std::string>& valid) {
  for (const std::string& v : valid)
    if (v == found) return;
  std::string list;
  for (size_t i = 0; i < valid.size(); ++i) list += (i ? ", " : "") + valid[i];
  throw InputError(option, "one of " + list, "\"" + found + "\"" + did_you_mean(found, valid));
}

}  // namespace varm
