#pragma once
// Wall-clock time of the planners: their time limits and reported times.

#include <chrono>

namespace varm::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
inline double seconds_until(Clock::time_point t) {
  return -seconds_since(t);
}
inline double ms_since(Clock::time_point t0) {
  return 1e3 * seconds_since(t0);
}
/// A duration of `s` seconds in the clock's ticks.
inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace varm::detail
