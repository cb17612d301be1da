#pragma once
// Reachable pose targets for the IK benchmark (bench/ik_bench.cpp), as
// TRAC-IK's ik_tests draws them: q uniform within the joint limits, the target
// the tip frame at q by varm's forward kinematics. Every solver gets the same
// targets; the checks of an answer use a forward kinematics of their own.

#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

#include "varm/model/virtual_arms.hpp"

namespace varm::bench {

/// Joint limits as vectors. A joint without limits gets [-pi, pi] (revolute)
/// or [-1, 1] m (prismatic), as PositionIk's restarts draw them.
struct LimitBox {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  Eigen::VectorXd middle() const { return 0.5 * (lower + upper); }
  /// q within [lower, upper], exactly (no slack).
  bool contains(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  Eigen::VectorXd sample(std::mt19937& rng) const;  ///< uniform in the box
};
LimitBox limit_box(const Chain& chain);

struct PoseTarget {
  Eigen::VectorXd q;  ///< the configuration the target was made from
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< tip frame at q, base frame
};
using PoseTargets = std::vector<PoseTarget, Eigen::aligned_allocator<PoseTarget>>;

/// `count` targets from std::mt19937(seed): the same seed gives the same targets.
PoseTargets make_targets(const VirtualArms& arms, int count, unsigned seed);

/// varm's tip frame at q (compute_positions on a workspace of its own).
Eigen::Isometry3d varm_tip_pose(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q);

/// |p_target - p| (m) and the angle of R_target^T R (rad).
struct PoseDistance {
  double position = 0.0;
  double orientation = 0.0;
};
PoseDistance pose_distance(const Eigen::Isometry3d& reached, const Eigen::Isometry3d& target);

}  // namespace varm::bench
