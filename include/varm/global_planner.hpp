#pragma once
// A global planner in joint space (OMPL), with varm's own collision checking:
// a configuration is valid when the arm's clearance (arm_clearance) exceeds
// the final path check's resolution, and a straight joint-space motion is
// valid when the conservative advancement of check_path accepts it, so every
// path it returns passes the final whole-path check. The goal is a set of
// goal configurations (see goal_configurations.hpp); a path is shortened by
// OMPL's PathSimplifier with the same checks.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/collision.hpp"
#include "varm/obstacles.hpp"
#include "varm/path_check.hpp"
#include "varm/virtual_arms.hpp"

namespace varm {

/// OMPL's geometric planners that varm offers.
enum class GlobalAlgorithm { RRTConnect, PRM, KPIECE1, BiTRRT, RRT };
/// "rrt_connect", "prm", "kpiece1", "bitrrt", "rrt".
std::string to_string(GlobalAlgorithm a);
/// The reverse of to_string; throws InputError naming `field` for another name.
GlobalAlgorithm parse_global_algorithm(const std::string& name, const std::string& field);

struct GlobalPlannerOptions {
  GlobalAlgorithm algorithm = GlobalAlgorithm::RRTConnect;
  double time_limit = 1.0;  ///< s, > 0: planning and shortening stop then (the last simplify_time is kept for shortening)
  /// rad, >= 0: the planner's step length (0: OMPL's default, 0.2 of the
  /// space's extent, which is several radians for many joints). 0.5 was
  /// the fastest of 0, 0.2, 0.5 and 1 on six benchmark scenes (one run each).
  double range = 0.5;
  bool simplify = true;     ///< shorten the path (PathSimplifier) when one is found
  /// s, > 0: at most this much of the time limit goes to shortening (stopped
  /// there, even within a round of PathSimplifier::simplify).
  double simplify_time = 0.05;
  /// rad, > 0: a planner that only gets near a goal configuration (KPIECE1)
  /// counts when it is this close; the goal configuration is then appended.
  double goal_threshold = 0.05;
  PathCheckOptions check;   ///< validity: clearance above check.resolution, motions as check_path
};

/// Throws InputError naming "global.<name>" for a value out of range.
void validate(const GlobalPlannerOptions& options);

enum class GlobalStatus {
  Solved,            ///< a path to a goal configuration that passes the final check
  Timeout,           ///< no path within the time limit
  NoGoal,            ///< no valid goal configuration was given
  StartInCollision,  ///< the start is not valid
  PathInCollision,   ///< a path was found but the final check rejected it (a bug if it happens)
};
std::string to_string(GlobalStatus s);

struct GlobalPlanResult {
  GlobalStatus status = GlobalStatus::Timeout;
  bool solved = false;
  std::vector<Eigen::VectorXd> path;  ///< from the start to a goal configuration
  int goal_index = -1;                ///< which goal configuration the path ends at
  double planning_ms = 0;             ///< the OMPL planner's time
  double simplify_ms = 0;             ///< shortening's time
  double time_ms = 0;                 ///< all, with the final check
  PathCheckResult check;
};

/// Plans from `start` to any of `goals` (each m joint values). The joint
/// bounds are the limits, or [-pi, pi] widened to hold start and goals.
/// OMPL's random numbers are seeded once per process (first call: `seed`).
/// Throws InputError for sizes that do not match the arm or bad options.
GlobalPlanResult plan_global(const VirtualArms& arms, const Obstacles& obstacles,
                             const Eigen::VectorXd& start, const std::vector<Eigen::VectorXd>& goals,
                             const GlobalPlannerOptions& options = {}, unsigned seed = 1);

}  // namespace varm
