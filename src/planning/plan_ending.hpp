#pragma once
// How a local plan (Steps 1-5, or the null-space planner) ends, and its final
// whole-path check.

#include <algorithm>
#include <chrono>
#include <cmath>

#include "elapsed.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/error.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm::detail {

/// The ending rules after each accepted step: the goal reached within
/// `tolerance`; a deadlock when the goal distance has not dropped by `progress`
/// within `window` steps; the step limit.
class PlanEnding {
 public:
  PlanEnding(double start_distance, double tolerance, double progress, int window, int max_steps)
      : best_(start_distance),
        tolerance_(tolerance),
        progress_(progress),
        window_(window),
        max_steps_(max_steps) {}

  /// After step `steps`, which left the end-point `distance` from the goal:
  /// true, with `status` set, when the plan ends there.
  bool ends(int steps, double distance, PlanStatus& status) {
    if (distance <= tolerance_) {
      status = PlanStatus::Reached;
      return true;
    }
    if (distance < best_ - progress_) {
      best_ = distance;
      last_progress_ = steps;
    } else if (steps - last_progress_ >= window_) {
      status = PlanStatus::Deadlock;
      return true;
    }
    if (steps >= max_steps_) {
      status = PlanStatus::StepLimit;
      return true;
    }
    return false;
  }

 private:
  double best_, tolerance_, progress_;
  int window_, max_steps_, last_progress_ = 0;
};

/// The planners' start check: the options' check resolution is one the arm's
/// size allows (min_check_resolution), else InputError naming
/// "planner.check_resolution".
inline void require_check_resolution(const VirtualArms& arms, double resolution) {
  const double lowest = min_check_resolution(arms);
  if (!(resolution >= lowest))
    throw InputError("planner.check_resolution",
                     "at least " + format_length(lowest) + " for this arm (1e-9 of its size)",
                     format_number(resolution));
}

/// The final whole-path check at `resolution`, ending at `deadline`; a
/// "reached" whose path it rejects becomes PathInCollision, or TimeLimit when
/// the deadline ended the check before it found a collision.
inline void check_plan(const VirtualArms& arms, const World& world, double resolution,
                       std::chrono::steady_clock::time_point deadline, PlanResult& result) {
  PathCheckOptions check;
  check.resolution = resolution;
  check.deadline = deadline;
  result.check = check_path(arms, world, result.path, check);
  result.min_clearance = result.check.min_clearance;
  if (result.status == PlanStatus::Reached && !result.check.collision_free)
    result.status = result.check.timed_out && result.check.first_bad_piece < 0 ? PlanStatus::TimeLimit
                                                                              : PlanStatus::PathInCollision;
  result.reached = result.status == PlanStatus::Reached;
}

}  // namespace varm::detail
