#pragma once
// Collision of a planar arm configuration with obstacles and with itself
// (DESIGN.md): the links are segments from joint to joint (of radius
// `link_radius`); the arm collides when a link meets an obstacle or two
// non-adjacent links meet. Used by the planner's Step 5 and by the final path
// check; reusable by a global planner.

#include <Eigen/Core>

#include "varm/kinematics/kinematics.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm {

struct CollisionOptions {
  double link_radius = 0.0;   ///< >= 0: links are capsules of this radius (0: segments)
  bool self_collision = true; ///< check non-adjacent link pairs
};

/// The nearest pair found by `arm_clearance`.
struct Clearance {
  /// Smallest distance between a link and an obstacle or two non-adjacent
  /// links, less the link radius (per link involved); <= 0 in collision;
  /// +infinity when there is nothing to collide with.
  double distance = 0.0;
  int link = -1;      ///< 0-based link of the nearest pair
  int obstacle = -1;  ///< obstacle index, or -1 when the pair is two links
  int other_link = -1;  ///< the other link of a link-link pair, else -1
  Eigen::Vector2d on_link = Eigen::Vector2d::Zero();
  Eigen::Vector2d on_other = Eigen::Vector2d::Zero();  ///< on the obstacle or the other link
};

/// Every function below takes a planar arm's `data` after compute_positions
/// (or compute_kinematics) for the same arms, and validated obstacles;
/// distances in m. Nothing throws; options are not checked (link_radius >= 0).

/// Link k (0 <= k < m) of a planar arm after compute_positions: from joint k to k+1.
inline Eigen::Vector2d link_start(const KinematicsData& data, int k) {
  return data.joint_positions.col(k).head<2>();
}
inline Eigen::Vector2d link_end(const KinematicsData& data, int k) {
  return data.joint_positions.col(k + 1).head<2>();
}

/// Clearance of link k (0 <= k < m) alone (to every obstacle and every non-adjacent link).
Clearance link_clearance(const Obstacles& obstacles, const KinematicsData& data, int k,
                         const CollisionOptions& options = {});

/// link_clearance(...).distance of every link k into out[k] (out has m entries), in
/// one pass: each link pair is measured once, and what the bounding boxes
/// rule out is skipped. Allocates nothing.
void link_clearances(const VirtualArms& arms, const Obstacles& obstacles, const KinematicsData& data,
                     const CollisionOptions& options, Eigen::Ref<Eigen::VectorXd> out);

/// Clearance of the whole arm whose positions `data` holds (compute_positions).
/// Allocates nothing.
Clearance arm_clearance(const VirtualArms& arms, const Obstacles& obstacles,
                        const KinematicsData& data, const CollisionOptions& options = {});
inline double clearance(const VirtualArms& arms, const Obstacles& obstacles,
                        const KinematicsData& data, const CollisionOptions& options = {}) {
  return arm_clearance(arms, obstacles, data, options).distance;
}

/// True when a link touches, crosses or lies inside an obstacle, or two
/// non-adjacent links meet. Allocates nothing.
bool in_collision(const VirtualArms& arms, const Obstacles& obstacles, const KinematicsData& data,
                  const CollisionOptions& options = {});

}  // namespace varm
