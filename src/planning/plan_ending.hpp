#pragma once
// How a local plan (Steps 1-5, or the null-space planner) ends, and its final
// whole-path check.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "elapsed.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm::detail {

/// The stall rule of PlannerOptions (window 0: off) and the end-point's start.
struct StallRule {
  int window = 0;
  double approach = 0.0, motion = 0.0;
  Eigen::Vector3d start_point = Eigen::Vector3d::Zero();
};

/// The ending rules after each accepted step: the goal reached within
/// `tolerance`; a deadlock when the goal distance has not dropped by `progress`
/// within `window` steps; a stall (StallRule, PlannerOptions::stall_steps);
/// the step limit.
class PlanEnding {
 public:
  PlanEnding(double start_distance, double tolerance, double progress, int window, int max_steps,
             const StallRule& stall = {})
      : best_(start_distance),
        tolerance_(tolerance),
        progress_(progress),
        lowest_(start_distance),
        window_(window),
        max_steps_(max_steps),
        stall_(stall),
        ring_(static_cast<size_t>(stall.window > 0 && stall.window <= max_steps ? stall.window + 1 : 0)) {
    if (!ring_.empty()) ring_[0] = {start_distance, 0.0, stall.start_point};
  }

  /// After step `steps`, which left the end-point at `point`, `distance` from
  /// the goal, after Step 2 asked it to move `commanded`: true, with `status`
  /// set, when the plan ends there. Allocates nothing.
  bool ends(int steps, double distance, PlanStatus& status, double commanded = 0.0,
            const Eigen::Vector3d& point = Eigen::Vector3d::Zero()) {
    if (distance <= tolerance_) {
      status = PlanStatus::Reached;
      return true;
    }
    lowest_ = std::min(lowest_, distance);
    if (distance < best_ - progress_) {
      best_ = distance;
      last_progress_ = steps;
    } else if (steps - last_progress_ >= window_) {
      status = PlanStatus::Deadlock;
      return true;
    }
    if (!ring_.empty()) {
      // The last window + 1 marks: best distance, commanded motion so far, end-point.
      const size_t size = ring_.size();
      commanded_ += commanded;
      ring_[static_cast<size_t>(steps) % size] = {lowest_, commanded_, point};
      if (steps >= stall_.window) {
        const Mark& then = ring_[static_cast<size_t>(steps - stall_.window) % size];
        const double asked = commanded_ - then.commanded;
        if (then.lowest - lowest_ < stall_.approach * asked && (point - then.point).norm() < stall_.motion * asked) {
          status = PlanStatus::Stalled;
          return true;
        }
      }
    }
    if (steps >= max_steps_) {
      status = PlanStatus::StepLimit;
      return true;
    }
    return false;
  }

 private:
  struct Mark {
    double lowest = 0.0, commanded = 0.0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };
  double best_, tolerance_, progress_, lowest_, commanded_ = 0.0;
  int window_, max_steps_, last_progress_ = 0;
  StallRule stall_;
  std::vector<Mark> ring_;
};

/// Called by plan_probed after every accepted step that did not end the plan,
/// with the steps taken and the joint values there: true ends the plan at that
/// step (status StepLimit, the path so far, its final check as any unreached
/// plan's: none when plan_probed's check_unreached is false).
using StepProbe = std::function<bool(int steps, const Eigen::VectorXd& q)>;

/// plan() to the point `goal` (Steps 1-5, the same steps and ending rules),
/// with `probe` asked after each step whether to stop there (an empty probe:
/// plan() itself). `check_unreached` false: a plan that does not reach its
/// goal skips the final path check (its `check` stays default-constructed,
/// checks 0, min_clearance NaN; the errors at its end are measured): for a
/// caller that discards such a path and checks it itself when it keeps it
/// (the hybrid).
PlanResult plan_probed(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                       const Eigen::Vector3d& goal, const PlannerOptions& options, const Deadline& deadline,
                       const StepProbe& probe, bool check_unreached = true);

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

/// The planners' start check: InputError naming "start" when rounding near
/// it moves the end-point more than the goal tolerance (start_precision).
inline void require_start_precision(const VirtualArms& arms, const Eigen::VectorXd& start, double tolerance) {
  const StartPrecision p = start_precision(arms, start, tolerance);
  if (!p.ok) throw InputError("start", p.expected, p.found);
}

/// The end-point's distance to `goal` at the last waypoint of `path`
/// (planar: x, y only).
inline double path_end_error(const VirtualArms& arms, const World& world, const std::vector<Eigen::VectorXd>& path,
                             const Eigen::Vector3d& goal) {
  KinematicsData data(arms);
  compute_positions(arms, path.back(), data);
  const int dim = world.dim();
  return (goal.head(dim) - data.points.col(arms.num_points() - 1).head(dim)).norm();
}

/// The final whole-path check at `resolution`, ending at `deadline`, of the
/// path as returned, and the errors at its last waypoint: toward the point
/// `goal` (end_error; within `tolerance`), or, for a pose or joint `target`,
/// from match_goal by its own forward kinematics (end_error,
/// orientation_error, joint_error). A "reached" that does not meet its goal
/// becomes StepLimit, one whose path the check rejects PathInCollision, or
/// TimeLimit when the deadline ended the check before it found a collision.
/// `check_unreached` false: no check of a plan that has not reached (as plan_probed says).
inline void check_plan(const VirtualArms& arms, const World& world, double resolution, const Deadline& deadline,
                       const Eigen::Vector3d& goal, const GoalTarget* target, double tolerance, PlanResult& result,
                       bool check_unreached = true) {
  if (check_unreached || result.status == PlanStatus::Reached) {
    PathCheckOptions check;
    check.resolution = resolution;
    result.check = check_path(arms, world, result.path, check, deadline);
    result.min_clearance = result.check.min_clearance;
  } else {
    result.check = PathCheckResult{};
    result.min_clearance = std::numeric_limits<double>::quiet_NaN();
  }
  bool met = false;
  if (target) {
    const GoalMatch match = match_goal(arms, Goal({*target}), result.path.back(), tolerance);
    result.end_error = match.error.end_error;
    result.orientation_error = match.error.orientation_error;
    result.joint_error = match.error.joint_error;
    met = match.met();
  } else {
    result.end_error = path_end_error(arms, world, result.path, goal);
    met = result.end_error <= tolerance;
  }
  if (result.status == PlanStatus::Reached && !met) result.status = PlanStatus::StepLimit;
  if (result.status == PlanStatus::Reached && !result.check.collision_free)
    result.status = result.check.timed_out && result.check.first_bad_piece < 0 ? PlanStatus::TimeLimit
                                                                              : PlanStatus::PathInCollision;
}

/// Several targets: `attempt(target, max_steps)` plans from the start toward
/// one (before `deadline`); first toward the target nearest the start by
/// goal_measure (ties: the first listed), then, after a failure and while
/// steps (of max_steps in all) and time (before `deadline`) remain, toward
/// the next nearest. The first reached attempt's result, else the nearest
/// target's; goal_index names the target, time_ms counts every attempt. A
/// start in collision or the deadline ends the attempts.
template <typename Attempt>
PlanResult plan_nearest_first(const VirtualArms& arms, const Goal& goal, const Eigen::VectorXd& start,
                              double rotation_length, int max_steps, const Deadline& deadline, Attempt attempt) {
  const auto t0 = Clock::now();
  std::vector<std::pair<double, int>> order;
  for (int i = 0; i < goal.size(); ++i) order.emplace_back(goal_measure(arms, goal[i], start, rotation_length), i);
  std::stable_sort(order.begin(), order.end(),
                   [](const std::pair<double, int>& a, const std::pair<double, int>& b) { return a.first < b.first; });
  PlanResult first;
  bool have = false;
  int used = 0;
  for (const auto& entry : order) {
    const int left = max_steps - used;
    if (have && (left <= 0 || !(deadline.seconds_left() > 0))) break;
    PlanResult r = attempt(goal[entry.second], have ? left : max_steps);
    r.goal_index = entry.second;
    used += r.steps;
    if (r.status == PlanStatus::Reached) {
      r.time_ms = ms_since(t0);
      return r;
    }
    const bool last = r.status == PlanStatus::StartInCollision || r.status == PlanStatus::TimeLimit;
    if (!have) {
      first = std::move(r);
      have = true;
    }
    if (last) break;
  }
  first.time_ms = ms_since(t0);
  return first;
}

/// A local planner's plan toward `goal`: the input checks (the goal against
/// the arm, the options, the start's size and values, the arm against the
/// world; a joint target in collision can never be reached by a checked path:
/// all InputErrors), then `toward(point, target, options)` for the one target
/// (a point target with its own position tolerance as goal_tolerance and
/// target null; a pose or joint target passed as `target`), or
/// plan_nearest_first over several (`activation` for its goal_measure).
template <typename Options, typename Toward>
PlanResult plan_goal(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start, const Goal& goal,
                     const Options& options, double activation, const Deadline& deadline, Toward toward) {
  validate(goal, arms);
  validate(options);
  if (start.size() != arms.dof())
    throw InputError("start", std::to_string(arms.dof()) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  world.require_arm(arms);
  require_clear_joint_targets(arms, world, goal, options.check_resolution);
  const auto one = [&](const GoalTarget& t, const Options& o) {
    if (t.kind != GoalKind::Point) return toward(t.position, &t, o);
    Options own = o;
    if (t.position_tolerance) own.goal_tolerance = *t.position_tolerance;
    return toward(t.position, nullptr, own);
  };
  if (goal.size() == 1) return one(goal[0], options);
  return plan_nearest_first(arms, goal, start, activation, options.max_steps, deadline,
                            [&](const GoalTarget& t, int max_steps) {
                              Options o = options;
                              o.max_steps = max_steps;
                              return one(t, o);
                            });
}

}  // namespace varm::detail
