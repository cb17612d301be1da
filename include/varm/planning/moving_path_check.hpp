#pragma once
// The exact check of a timed motion among moving obstacles: the arm linear in
// joint space between samples (t_s, q_s), the obstacles on their motions
// (obstacle_motion.hpp). Conservative advancement as in check_path
// (path_check.hpp), with the obstacles' displacement over an interval added
// to the arm's motion bound, so that a positive minimum clearance holds at
// every instant, not only at the samples. Independent of the controller
// that produced the motion: it re-places the shapes itself.

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/world.hpp"

namespace varm {

struct MovingCheckResult {
  /// min_clearance > 0: no contact at any instant of the motion (false when timed out).
  bool collision_free = false;
  bool timed_out = false;  ///< the deadline ended the check before its end (collision_free false)
  /// m: a lower bound of the clearance at every instant of the motion (of
  /// the part checked when timed out), at most options.resolution below
  /// clearance_at_time; <= 0 on a collision; +infinity when there is nothing
  /// to collide with; -infinity for times that do not increase or values
  /// that are not finite.
  double min_clearance = 0.0;
  /// m: the smallest clearance measured, exact, at `time`
  /// (min_clearance <= clearance_at_time <= min_clearance + resolution).
  double clearance_at_time = 0.0;
  double time = 0.0;       ///< s: where clearance_at_time was measured
  ArmClearance nearest;    ///< the pair there (obstacle index 0-based, or a link pair)
  int checks = 0;          ///< configurations checked
};

/// `world` is the scene as built (its shapes or obstacles at t = 0); t has
/// S >= 1 strictly increasing entries, q is m x S. Conservative advancement
/// in the measure M = k G + F (G: the arm's motion bound along the samples,
/// k = 2 with link pairs, else 1; F: the integral of the largest obstacle
/// speed, exact at the paths' break times): from a clearance c, the next
/// check is c - U + resolution of M further (U the least clearance so
/// far), and each interval's least clearance is bounded from both ends
/// (options.resolution as for check_path, raised as there to
/// min_check_resolution). The deadline is polled every kClockEvery checks.
/// Allocates (its own copies of the shapes); throws nothing for valid sizes
/// (asserted).
MovingCheckResult check_moving_motion(const VirtualArms& arms, const World& world, const ObstacleMotions& motions,
                                      const Eigen::Ref<const Eigen::VectorXd>& t,
                                      const Eigen::Ref<const Eigen::MatrixXd>& q, const PathCheckOptions& options = {},
                                      const Deadline& deadline = {});

}  // namespace varm
