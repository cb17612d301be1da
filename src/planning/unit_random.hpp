#pragma once
// A uniform number in [0, 1) from a std::mt19937, as the planners draw them.

#include <cmath>
#include <random>

namespace varm::detail {

/// std::uniform_real_distribution<double>(0, 1) of a std::mt19937 as
/// libstdc++ computes it (generate_canonical: two draws, the first the low
/// word; results below 1), the same numbers without the two long-double
/// logarithms it takes per call (perf: 4 % of the spatial shortening).
inline double unit_random(std::mt19937& rng) {
  double sum = static_cast<double>(rng());
  sum += static_cast<double>(rng()) * 4294967296.0;
  const double u = sum / 18446744073709551616.0;
  return u >= 1.0 ? std::nextafter(1.0, 0.0) : u;
}

}  // namespace varm::detail
