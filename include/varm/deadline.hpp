#pragma once
// When a computation must stop: a point of the steady clock, or none. The
// planners, the path checks, the goal configurations and the shortening take
// one as a parameter (as OMPL's planners take a PlannerTerminationCondition)
// and poll expired() where they may stop; their options hold counts only.
// A phase gets a sub-deadline (sooner): never later than its parent's.
// Cheap to copy (one time point).

#include <chrono>
#include <cmath>

#include "varm/interrupt.hpp"

namespace varm {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  /// s: the longest time that is converted as it is (31.7 years); a longer
  /// one (infinity included) means none. The clock counts int64 nanoseconds
  /// (292 years from its epoch), so now + kMaxSeconds never overflows.
  static constexpr double kMaxSeconds = 1e9;

  /// None: never expires (an interrupt still stops the computation).
  Deadline() = default;
  static Deadline none() { return Deadline(); }
  /// `seconds` after t0: none beyond kMaxSeconds (infinity included); t0
  /// for seconds <= 0 or NaN (expired at once).
  static Deadline after(Clock::time_point t0, double seconds) {
    if (seconds > kMaxSeconds) return Deadline();
    const double s = seconds > 0 ? seconds : 0.0;
    return Deadline(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)));
  }
  /// `seconds` from now (as after(Clock::now(), seconds)).
  static Deadline in(double seconds) { return after(Clock::now(), seconds); }

  bool is_none() const { return t_ == Clock::time_point::max(); }
  Clock::time_point time() const { return t_; }  ///< Clock::time_point::max() for none

  /// Past it, or interrupted (varm/interrupt.hpp): every place that polls a
  /// deadline is a place where an interrupt stops the computation. Reads the
  /// clock only when there is a time.
  bool expired() const { return (!is_none() && Clock::now() >= t_) || interrupted(); }
  /// s left (>= 0; infinity for none).
  double seconds_left() const {
    if (is_none()) return HUGE_VAL;
    return std::fmax(0.0, std::chrono::duration<double>(t_ - Clock::now()).count());
  }
  /// The earlier of this and `seconds` from now (a phase's share): never later than this.
  Deadline sooner(double seconds) const { return sooner(in(seconds)); }
  /// The earlier of the two.
  Deadline sooner(const Deadline& other) const { return other.t_ < t_ ? other : *this; }

 private:
  explicit Deadline(Clock::time_point t) : t_(t) {}
  Clock::time_point t_ = Clock::time_point::max();
};

}  // namespace varm
