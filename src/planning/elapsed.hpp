#pragma once
// Wall-clock time of the planners' reports (time_ms). Their deadlines are
// varm::Deadline (varm/deadline.hpp).

#include <chrono>

#include "varm/deadline.hpp"

namespace varm::detail {

using Clock = std::chrono::steady_clock;

inline double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
inline double ms_since(Clock::time_point t0) {
  return 1e3 * seconds_since(t0);
}

}  // namespace varm::detail
