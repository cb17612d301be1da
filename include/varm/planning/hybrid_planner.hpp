#pragma once
// The hybrid planner: the virtual-arm planner (Steps 1-5) first; when it
// stops without reaching the goal (deadlock, stall, collision, step limit), goal
// configurations from the virtual-arm inverse kinematics and a global OMPL
// planner in joint space take over from the start, and the
// virtual-arm planner finishes from where the global path ends. The whole
// path (local parts too) is then shortened (path_shortening.hpp). The one
// path returned has passed the final whole-path check whenever it reports
// success.
// The time limit bounds the whole run, every phase and check included. The
// seeded phases (goal configurations, OMPL, shortening) end by their counts
// of seeds, iterations, rounds and attempts, not by time, so a seed gives the
// same path whatever the load whenever the time limit did not bind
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

/// The options of the hybrid's local phases (the first one and the finish):
/// PlannerOptions{} with the stall rule (stall_steps 30, stall_approach 0.01,
/// stall_motion 0.05), the clearance-grown step (step_growth 2) and the
/// posture level (posture_gain 0.1) on. The paper's planner (`plan()` with
/// PlannerOptions{}) has all three off.
PlannerOptions hybrid_local_defaults();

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
  /// >= 0: in a spatial world the shortening makes at most this many
  /// attempts (its stall window a third of them). In any world OMPL's
  /// simplifier is left out when the shortening follows (it does the same
  /// job). On the 50
  /// scenes of scenarios/bench3d, 1000 attempts took a median of 84 ms for
  /// 0.90 m of end-point path, 150 took 28 ms for 0.94 m (one run each).
  /// Issue 26: 300, with spatial_joint_weight, for the joints' sake (two
  /// runs each: median joint length 2.89 rad instead of 3.56, the longest
  /// 9.5 instead of 11.6, end-point paths within 2% per scene in the median).
  int spatial_shortening_attempts = 300;
  /// m per rad, >= 0: in a spatial world the shortening's joint_weight is at
  /// least this. 0.01 (the planar default) left the random search's wander in
  /// joint space (a 7-DoF path of 11 rad for a 0.6 m reach); 0.1 counts a
  /// radian as 10 cm of end-point path.
  double spatial_joint_weight = 0.1;
  GlobalPlannerOptions global;      ///< its check is derived from `local` (validate); time limit: what is left
  /// s, > 0: for everything. Beyond 1e9 s (or infinite): none.
  double time_limit = 5.0;
  /// s, >= 0: kept back from the global search for the finish, the
  /// shortening and the final check when the time left is more than 4
  /// times as long (the global planner keeps its own simplify_time too);
  /// and from the shortening for the final check (at most a quarter of
  /// what is left then).
  double reserve = 0.025;
  bool local_first = true;          ///< false: the global planner alone (never shortened further: OMPL's shortening only)
  /// Shorten the whole path before the final check (hybrid only, local_first).
  bool shorten = true;
  /// Its check is derived from `local`, its seed from `seed` (validate);
  /// its time limit is at most what is left of `time_limit`.
  ShorteningOptions shortening;
  /// Planar worlds: the shortening stops once the end-point length is within
  /// shortening.bound_factor of the point-robot lower bound from the start's
  /// end-point to the goal (end_point_bound.hpp; computed once per run), unless
  /// shortening.end_length_bound is set already.
  bool shorten_to_bound = true;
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
  GlobalFailed,          ///< the global planner found no path within the time limit
  PathInCollision,       ///< a path was made but the final check rejected it
  /// The time limit ended a phase other than the global search (the local
  /// planner, the goal configurations, the finish or the final check)
  /// before a path was certified.
  TimeLimit,
};
std::string to_string(HybridStatus s);

/// Wall time and outcome of one phase.
struct PhaseInfo {
  std::string name;    ///< "local", "goal_configurations", "global", "finish", "shorten"
  /// The phase's own status; "time_limit" (or ", time_limit" after it) when
  /// the time limit ended it before its own counts did.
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
  /// the time limit).
  PlanResult plan;
  std::vector<PhaseInfo> phases;
  int goal_configurations = 0;  ///< found (0 when not needed)
  bool used_global = false;
  /// The time limit ended some phase before its own counts did: another run
  /// with the seed may give another path.
  bool time_limited = false;
};

/// Plans from `start` to the end-point `goal`. Throws InputError as plan() does.
HybridResult plan_hybrid(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                         const Eigen::Vector2d& goal, const HybridOptions& options = {});
/// In any world (a planar one with its own link radius and self-collision;
/// a spatial one with its collision model); the goal's z is not used in a planar one.
HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Eigen::Vector3d& goal, const HybridOptions& options = {});
/// To any goal kind (goal.hpp): joint targets are goal configurations as
/// they are; point and pose targets get theirs from the inverse kinematics
/// (with orientation for a pose), collision-free.
HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Goal& goal, const HybridOptions& options = {});

}  // namespace varm
