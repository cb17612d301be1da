#pragma once
// A global planner in joint space (varm's own RRTConnect, rrt_connect.hpp, or
// one of OMPL's), with varm's own collision checking:
// a configuration is valid when the arm's clearance (arm_clearance) exceeds
// the final path check's resolution, and a straight joint-space motion is
// valid when the conservative advancement of check_path accepts it, so every
// path it returns passes the final whole-path check. The goal is a set of
// goal configurations (see goal_configurations.hpp); a path is shortened by
// OMPL's PathSimplifier (varm's RRTConnect: by its shortcutting,
// shortcut_path) with the same checks.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/collision.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/world.hpp"

namespace varm {

/// varm's own RRTConnect (rrt_connect.hpp) and OMPL's geometric planners that varm offers.
enum class GlobalAlgorithm { RRTConnect, PRM, KPIECE1, BiTRRT, RRT, VarmRRTConnect };
/// "rrt_connect" (OMPL's), "prm", "kpiece1", "bitrrt", "rrt", "varm_rrt_connect" (varm's).
std::string to_string(GlobalAlgorithm a);
/// The reverse of to_string; throws InputError naming `field` for another name.
GlobalAlgorithm parse_global_algorithm(const std::string& name, const std::string& field);

struct GlobalPlannerOptions {
  GlobalAlgorithm algorithm = GlobalAlgorithm::RRTConnect;
  /// >= 0 (0: none): the search stops after this many evaluations of its
  /// termination condition (OMPL's planners evaluate it about once per
  /// iteration; varm's RRTConnect counts its iterations): a bound by count,
  /// the same on any machine, for a search that may find nothing (the tests
  /// set it without a deadline).
  long long max_iterations = 0;
  /// rad, >= 0: the planner's step length (0: OMPL's default, 0.2 of the
  /// space's extent, which is several radians for many joints; why 0.5:
  /// docs/PERFORMANCE.md).
  double range = 0.5;
  bool simplify = true;     ///< shorten the path (PathSimplifier; varm's: shortcut_path) when one is found
  /// varm_rrt_connect: the shortcutting's attempts at most (>= 0), and the
  /// attempts in a row without a gain that end it (>= 1): ShortcutOptions.
  int shortcut_attempts = 100;
  int shortcut_stall_attempts = 30;
  /// varm_rrt_connect: nodes per tree that its workspace holds before it grows (>= 2).
  int node_capacity = 4096;
  /// >= 1: rounds of OMPL's simplification (shortcuts, B-spline smoothing,
  /// vertex reduction, as PathSimplifier::simplify does them), fewer when a
  /// round removes nothing. Rounds, not time, end it, so that a seed gives
  /// the same path whatever the load; the deadline is its outer bound.
  int simplify_rounds = 3;
  /// s, > 0: kept back from the search for the simplification and the final
  /// check when the time left to the deadline is more than 4 times as long
  /// (without the simplification, a fifth of it for the check).
  double simplify_time = 0.05;
  /// rad, > 0: a planner that only gets near a goal configuration (KPIECE1)
  /// counts when it is this close; the goal configuration is then appended.
  double goal_threshold = 0.05;
  /// Validity: clearance above check.resolution, motions as check_path.
  PathCheckOptions check;
  /// The final check_path of the path found. false (the hybrid planner, which
  /// shortens the path and checks the result itself): a path found is
  /// Solved unchecked, GlobalPlanResult::check left empty.
  bool certify = true;
};

/// Throws InputError naming "global.<name>" for a value out of range.
void validate(const GlobalPlannerOptions& options);

enum class GlobalStatus {
  Solved,            ///< a path to a goal configuration that passes the final check (or found, without `certify`)
  Timeout,           ///< no path before the deadline (or its final check did not end before it)
  NoGoal,            ///< no valid goal configuration was given
  StartInCollision,  ///< the start is not valid
  PathInCollision,   ///< a path was found but the final check rejected it (a bug if it happens)
};
std::string to_string(GlobalStatus s);

struct GlobalPlanResult {
  GlobalStatus status = GlobalStatus::Timeout;
  bool solved() const { return status == GlobalStatus::Solved; }  ///< status == Solved
  explicit operator bool() const { return solved(); }
  std::vector<Eigen::VectorXd> path;  ///< from the start to a goal configuration
  int goal_index = -1;                ///< which goal configuration the path ends at
  double planning_ms = 0;             ///< the search's time (OMPL's planner or varm's RRTConnect)
  double simplify_ms = 0;             ///< shortening's time (OMPL's simplifier or varm's shortcutting)
  double time_ms = 0;                 ///< all, with the final check
  int simplify_rounds = 0;            ///< rounds of simplification done (varm's shortcutting: 1)
  /// The deadline ended the search, the simplification or the final check
  /// (the path, if any, may then differ from another run with the seed).
  bool time_limited = false;
  PathCheckResult check;  ///< the final check (planar: z = 0 in its points)
};

/// Plans from `start` to any of `goals` (each m joint values). Revolute
/// joints without limits are periodic: start and goals are wrapped to
/// [-pi, pi] (wrap_angles) for the search, and the path is shifted back into
/// the start's period: it begins exactly at `start` and ends at a
/// configuration equal to the goal modulo 2 pi (equal when both lie in the
/// same period). The joint bounds are the limits, or [-pi, pi] (widened to
/// hold start and goals for unlimited prismatic joints).
/// varm_rrt_connect runs rrt_connect and shortcut_path (rrt_connect.hpp)
/// with a MotionChecker of the same checks, in the same bounds, with the
/// same deadline and final check.
/// Seeding: varm_rrt_connect's generators are its own, seeded from `seed`;
/// every generator that RRTConnect, RRT and BiTRRT draw from in
/// this call (the state sampler, the planner's own, the simplifier's) is
/// seeded from `seed`, so the same seed gives the same path in any process,
/// after any other call, unless the deadline binds. PRM grows its roadmap
/// in a thread for as long as it runs and KPIECE1 keeps a generator OMPL
/// does not let a caller seed: those two are not reproducible.
/// Throws InputError for sizes that do not match the arm or bad options.
/// In any world (options.check.collision is not used: the world has its
/// own). `deadline` bounds everything, the final check included.
GlobalPlanResult plan_global(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                             const std::vector<Eigen::VectorXd>& goals, const GlobalPlannerOptions& options = {},
                             unsigned seed = 1, const Deadline& deadline = {});

}  // namespace varm
