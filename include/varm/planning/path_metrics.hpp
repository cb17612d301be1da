#pragma once
// Lengths of a joint-space path, for comparing planners: in joint space, and
// of the end-point's trace in the task space (the straight joint-space
// pieces sampled finely, since the end-point moves on a curve between them).

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

/// Sum of |q_{i+1} - q_i| (Euclidean, rad for revolute joints); 0 for fewer than two waypoints.
double joint_path_length(const std::vector<Eigen::VectorXd>& path);
/// Per joint k, the sum of |q_{i+1}[k] - q_i[k]|: how far each joint travels
/// (size of the first waypoint; empty for an empty path).
Eigen::VectorXd joint_path_lengths(const std::vector<Eigen::VectorXd>& path);

/// Length of the end-point's trace, m: every piece is sampled so that no
/// point of the arm moves more than `spacing` (> 0, m) between samples
/// (motion_bound of path_check.hpp).
double end_point_path_length(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                             double spacing = 0.002);

/// Buffers of end_point_piece_length, sized once.
struct TraceWorkspace {
  explicit TraceWorkspace(const VirtualArms& arms);
  KinematicsData data;
  Eigen::VectorXd q;
  /// Per link: planar revolute chains, its rotating vector and its turn per
  /// sample; spatial chains, per revolute joint the (cos, sin) of its angle
  /// at the current sample and of its turn per sample.
  Eigen::Matrix2Xd link, turn;
  bool rotating = false;        ///< the chain is planar with revolute joints only
};

/// The end-point's trace along one straight piece a -> b, sampled as
/// end_point_path_length samples it; it stops as soon as the length exceeds
/// `limit` (and returns that partial length, > limit). Allocates nothing.
/// On a planar chain of revolute joints every link angle is linear in the
/// piece's parameter, so the end-point is a sum of vectors turning at
/// constant rates: each sample turns them (no trigonometry) instead of
/// running the forward kinematics. On a spatial chain each revolute joint's
/// rotation is turned by a constant rotation per sample in the same way, and
/// only the frames up to the end-point's link are composed.
double end_point_piece_length(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double spacing, TraceWorkspace& ws,
                              double limit = std::numeric_limits<double>::infinity());

}  // namespace varm
