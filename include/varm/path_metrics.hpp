#pragma once
// Lengths of a joint-space path, for comparing planners: in joint space, and
// of the end-point's trace in the task space (the straight joint-space
// pieces sampled finely, since the end-point moves on a curve between them).

#include <limits>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics.hpp"
#include "varm/virtual_arms.hpp"

namespace varm {

/// Sum of |q_{i+1} - q_i| (Euclidean, rad for revolute joints); 0 for fewer than two waypoints.
double joint_path_length(const std::vector<Eigen::VectorXd>& path);

/// Length of the end-point's trace, m: every piece is sampled so that no
/// point of the arm moves more than `spacing` (> 0, m) between samples
/// (motion_bound of path_check.hpp).
double end_point_path_length(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                             double spacing = 0.002);

/// The end-point's trace along one straight piece a -> b, sampled as
/// end_point_path_length samples it; it stops as soon as the length exceeds
/// `limit` (and returns that partial length, > limit). `data` and `q` (m
/// values) are workspaces: allocates nothing.
double end_point_piece_length(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double spacing, KinematicsData& data, Eigen::VectorXd& q,
                              double limit = std::numeric_limits<double>::infinity());

}  // namespace varm
