#pragma once
// The hybrid planner: the virtual-arm planner (Steps 1-5) first (in a planar
// world with the probe: an early short global search when its pace would not
// reach the goal, HybridOptions::probe_steps); when it
// stops without reaching the goal (deadlock, stall, collision, step limit), goal
// configurations from the virtual-arm inverse kinematics and a global
// planner in joint space (varm's RRTConnect by default, or one of OMPL's)
// take over from the start, and the
// virtual-arm planner finishes from where the global path ends. The whole
// path (local parts too) is then shortened (path_shortening.hpp). The one
// path returned has passed the final whole-path check whenever it reports
// success.
// The deadline bounds the whole run, every phase and check included. The
// seeded phases (goal configurations, OMPL, shortening) end by their counts
// of seeds, iterations, rounds and attempts, not by time, so a seed gives the
// same path whatever the load whenever the deadline did not bind
// (HybridResult::time_limited).
// Revolute joints without limits are periodic: every phase plans from the
// start wrapped to [-pi, pi] (wrap_angles), and the path is shifted back by
// the same multiples of 2 pi (beginning exactly at `start`, checked again
// when shifted), so starts of the same configuration plan alike.
// With `local_first` off it is the global planner alone, with the same goal
// configurations (the baseline "OMPL alone").

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/planning/global_planner.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/path_shortening.hpp"
#include "varm/planning/planner.hpp"

namespace varm {

/// hybrid_local_defaults(), the options of its local phases: planner.hpp.

/// The hybrid's global phase: GlobalPlannerOptions{} with varm's RRTConnect.
inline GlobalPlannerOptions hybrid_global_defaults() {
  GlobalPlannerOptions g;
  g.algorithm = GlobalAlgorithm::VarmRRTConnect;
  return g;
}

struct HybridOptions {
  /// Copying a PlannerOptions{} here turns the stall rule, the grown step
  /// and the posture level off (stall_steps 0, step_growth 1, posture_gain 0
  /// do so explicitly).
  PlannerOptions local = hybrid_local_defaults();
  /// seed, solver.limits, joint_min_clearance and collision are derived
  /// (validate); min_clearance and tolerance are bounded by `local`'s.
  GoalConfigurationOptions goals;
  /// >= 1: goals.max_seeds at least this in a spatial world.
  int spatial_goal_seeds = 300;
  /// >= 0: in a spatial world goals.count at most this (0: goals.count as
  /// it is). 3 against 6: the goal configurations in about half the time,
  /// and on bench3d and fresh-seed scenes the same success with paths as
  /// short or shorter in the median (docs/PERFORMANCE.md).
  int spatial_goal_count = 3;
  /// >= 0: in a spatial world the shortening makes at most this many
  /// attempts (its stall window a third of them). In any world OMPL's
  /// simplifier is left out when the shortening follows (it does the same
  /// job). Fewer attempts: less time, longer paths (the measurements:
  /// docs/PERFORMANCE.md).
  int spatial_shortening_attempts = 300;
  /// m per rad, >= 0: in a spatial world the shortening's joint_weight is at
  /// least this: 0.1 counts a radian as 10 cm of end-point path, so that
  /// the random search's wander does not stay in joint space (the planar
  /// default 0.01 left it there: docs/PERFORMANCE.md).
  double spatial_joint_weight = 0.1;
  /// m, > 0: in a spatial world the shortening's ShorteningOptions::spacing
  /// is at least this (of the motion bound, which for a 7-joint arm is
  /// several times the end-point's own motion): the finest segment of its
  /// adaptive end-point trace (trace_tolerance), or the fixed sampling when
  /// that is 0. The trace is the objective only, never a check; at a fixed
  /// 1 cm its samples were most of the shortening's time (docs/PERFORMANCE.md).
  double spatial_spacing = 0.03;
  /// varm's RRTConnect by default (rrt_connect.hpp); its check is derived
  /// from `local` (validate); its deadline: the run's, less a reserve.
  GlobalPlannerOptions global = hybrid_global_defaults();
  bool local_first = true;          ///< false: the global planner alone (never shortened further: OMPL's shortening only)
  /// Shorten the whole path before the final check (hybrid only, local_first).
  bool shorten = true;
  /// Its check is derived from `local`, its seed from `seed` (validate); its
  /// deadline the run's, less a reserve for the final check.
  ShorteningOptions shortening;
  /// Planar worlds: the shortening stops once the end-point length is within
  /// shortening.bound_factor of the point-robot lower bound from the start's
  /// end-point to the goal (end_point_bound.hpp; computed once per run), unless
  /// shortening.end_length_bound is set already.
  bool shorten_to_bound = true;
  /// Planar worlds, one point goal (0: off; the paper's planner, `plan()`,
  /// has none): the early global attempt (the probe). After probe_steps local
  /// steps, and again after twice as many, four times as many ..., while the
  /// local phase goes on, its pace is measured: the end-point's approach to the
  /// goal since the last such check, per step. When that pace would not reach
  /// the goal within the local phase's max_steps (or there is no approach),
  /// the local phase pauses for the goal configurations (found once, at the
  /// first probe, seeded also from where the local phase is) and a global
  /// search from the start of at most probe_iterations iterations (twice as
  /// many at each later probe). A path found ends the local phase there and
  /// the run goes on as after a stall (the finish, the shortening); otherwise
  /// the local phase goes on exactly as without the probe (the same steps and
  /// path). Deterministic per seed (counts, not time; docs/PLANNING.md).
  int probe_steps = 100;
  long long probe_iterations = 25;  ///< >= 1: the first probe's global iterations at most
  unsigned seed = 1;                ///< of the goal configurations and OMPL
};

/// Throws InputError naming the option for a value out of range, and for a
/// nested option that plan_hybrid derives set to anything but its default
/// or the value it gets: goals.seed and shortening.seed (from `seed`),
/// goals.solver.limits (local.solver.limits), goals.joint_min_clearance and
/// the resolution of global.check and shortening.check
/// (local.check_resolution), goals.collision and the checks' collision
/// options (the world's).
void validate(const HybridOptions& options);

enum class HybridStatus {
  ReachedLocal,          ///< the virtual-arm planner alone reached the goal
  ReachedGlobal,         ///< reached with the global planner's help
  StartInCollision,
  NoGoalConfiguration,   ///< the inverse kinematics found no collision-free goal configuration
  GlobalFailed,          ///< the global planner found no path before its deadline
  PathInCollision,       ///< a path was made but the final check rejected it
  /// The deadline ended a phase other than the global search (the local
  /// planner, the goal configurations, the finish or the final check)
  /// before a path was certified.
  TimeLimit,
};
std::string to_string(HybridStatus s);

/// Wall time and outcome of one phase.
struct PhaseInfo {
  /// "local", "goal_configurations", "probe" (a probe's global search,
  /// HybridOptions::probe_steps), "global", "finish", "shorten"
  std::string name;
  /// The phase's own status; "time_limit" (or ", time_limit" after it) when
  /// the deadline ended it before its own counts did.
  std::string status;
  double time_ms = 0;
  int waypoints = 0;   ///< waypoints the phase contributed (shorten: of the path after it)
};

struct HybridResult {
  HybridStatus status = HybridStatus::GlobalFailed;
  /// ReachedLocal or ReachedGlobal (then plan.status is Reached).
  explicit operator bool() const {
    return status == HybridStatus::ReachedLocal || status == HybridStatus::ReachedGlobal;
  }
  /// The whole path and its summary, as the local planner reports it
  /// (path, reached, steps = waypoints - 1, end_error, min_clearance,
  /// time_ms of everything, check of the whole path). plan.status is Reached
  /// when reached, else the local planner's status. Every field describes
  /// the path returned, success or not: end_error is its end's, and
  /// min_clearance comes from a check of it (NaN when that check was cut by
  /// the deadline).
  PlanResult plan;
  std::vector<PhaseInfo> phases;
  int goal_configurations = 0;  ///< found (0 when none were sought: no probe, no global phase)
  /// The global phase ran, or a probe's path was used (a probe that found
  /// nothing leaves it false).
  bool used_global = false;
  /// The deadline ended some phase before its own counts did: another run
  /// with the seed may give another path.
  bool time_limited = false;
};

/// Plans from `start` to the end-point `goal`, everything before `deadline`
/// (the CLI's and Python's: 5 s by default). Throws InputError as plan()
/// does. In any world (a planar one with its own link radius and
/// self-collision; a spatial one with its collision model); the goal's z is
/// not used in a planar one.
HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Eigen::Vector3d& goal, const HybridOptions& options = {},
                         const Deadline& deadline = {});
/// To any goal kind (goal.hpp): joint targets are goal configurations as
/// they are; point and pose targets get theirs from the inverse kinematics
/// (with orientation for a pose), collision-free.
HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Goal& goal, const HybridOptions& options = {}, const Deadline& deadline = {});

}  // namespace varm
