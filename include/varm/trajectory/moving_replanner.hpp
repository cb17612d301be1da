#pragma once
// The dynamic benchmark's replanning peer (`varm bench-react`, method
// "replan"): a planner of the registry (the hybrid by default) on the world
// frozen at the replanning time, its path timed (time_parameterization.hpp,
// its blends checked on that frozen world) and executed open loop, the
// samples exactly (the arm linear in joint space between them, kinematic:
// no dynamics). Every `period` s the world is frozen again (the obstacles
// placed where they are then) and the rest of the current trajectory checked
// on it; the planner runs again from where the arm is when that check fails,
// when there is no trajectory yet, or when the last plan failed. The planning
// time counts: the arm holds still where it is while the planner runs (its
// measured wall time, at least 1 us, passes for the obstacles too), and the
// new trajectory starts from rest when it is done. Holding still is an
// instant stop (the trajectory's velocity dropped to 0): generous to this
// peer, since no deceleration is paid for. The executed motion is checked
// afterwards by check_moving_motion, independently of this loop.
//
// Results depend on the measured planning times (wall clock), so two runs
// may differ; everything else is deterministic in the seed.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm {

struct ReplanOptions {
  double period = 0.1;           ///< s, > 0: between two checks of the world (and replans when needed)
  double duration = 10.0;        ///< s, > 0: the run's time limit
  double plan_time_limit = 1.0;  ///< s, > 0: each planner call's time limit
  std::string planner = "hybrid";  ///< a name of planner_registry()
  unsigned seed = 1;             ///< the i-th call gets seed + i
  PlannerOptions local = hybrid_local_defaults();  ///< the planner's local options (goal tolerance, resolution)
  HybridSettings hybrid;         ///< the hybrid's knobs (a scenario's `hybrid:`)
  TimingLimits limits;           ///< velocity and acceleration, one per joint
  TimingOptions timing;          ///< rate: the samples executed per second
  /// Test hook: when > 0, this many seconds pass per planner call instead of
  /// its measured wall time (deterministic runs).
  double fixed_plan_time = 0.0;
};
/// InputError naming "period", "duration", "plan_time_limit", "planner",
/// "fixed_plan_time", "hybrid.<key>", or as time_parameterize for the limits
/// and timing.
void validate(const ReplanOptions& options, int dof);

enum class ReplanStatus {
  GoalReached,  ///< an executed sample met the goal (the contact check is separate)
  TimeLimit,    ///< `duration` elapsed first
};
std::string to_string(ReplanStatus s);

struct ReplanResult {
  ReplanStatus status = ReplanStatus::TimeLimit;
  bool reached() const { return status == ReplanStatus::GoalReached; }
  double time_to_goal = -1.0;  ///< s: the first executed sample that meets the goal; < 0 when none
  /// The executed motion: strictly increasing times from 0 and the arm there (m x samples).
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
  int cycles = 0;        ///< checks of the frozen world
  int plans = 0;         ///< planner calls
  int failed_plans = 0;  ///< calls that did not reach the goal (the arm then holds still until the next cycle)
  std::vector<double> plan_times_s;  ///< each call's wall time (or fixed_plan_time), s
  double holding_time = 0.0;         ///< s the arm stood still waiting for a planner
};

/// Replans among moving obstacles from `start` to `goal`: `shapes` are the
/// obstacles as built (t = 0), moved by `motions`; `spheres` the covering
/// sphere model of `model` for the sampling planners (may be null). Throws
/// InputError as validate() and for a start of the wrong size.
ReplanResult run_replanning(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                            std::shared_ptr<const ArmCollisionModel> spheres, const ObstacleMotions& motions,
                            const Eigen::VectorXd& start, const Goal& goal, const ReplanOptions& options);

}  // namespace varm
