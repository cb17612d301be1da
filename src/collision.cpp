#include "varm/collision.hpp"

#include <limits>

namespace varm {

Clearance link_clearance(const Obstacles& obstacles, const KinematicsData& data, int k,
                         const CollisionOptions& options) {
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  best.link = k;
  const Eigen::Vector2d a = link_start(data, k), b = link_end(data, k);
  for (int o = 0; o < obstacles.size(); ++o) {
    const SegmentProximity s = segment_distance(obstacles[o], a, b);
    const double d = s.distance - options.link_radius;
    if (d < best.distance) {
      best.distance = d;
      best.obstacle = o;
      best.other_link = -1;
      best.on_link = s.on_segment;
      best.on_other = s.on_obstacle;
    }
  }
  if (options.self_collision) {
    const int links = static_cast<int>(data.joint_positions.cols()) - 1;
    const Eigen::Vector2d mid = 0.5 * (a + b);
    const double half = 0.5 * (b - a).norm();
    for (int j = 0; j < links; ++j) {
      if (j >= k - 1 && j <= k + 1) continue;  // itself and the adjacent links
      // Every point of a segment is within half its length of its middle, so
      // this lower bound skips links that cannot be nearer than the best.
      const Eigen::Vector2d c = link_start(data, j), e = link_end(data, j);
      const double bound = (0.5 * (c + e) - mid).norm() - half - 0.5 * (e - c).norm();
      if (bound - 2 * options.link_radius >= best.distance) continue;
      const SegmentProximity s = segment_segment(a, b, c, e);
      const double d = s.distance - 2 * options.link_radius;
      if (d < best.distance) {
        best.distance = d;
        best.obstacle = -1;
        best.other_link = j;
        best.on_link = s.on_segment;
        best.on_other = s.on_obstacle;
      }
    }
  }
  return best;
}

Clearance arm_clearance(const VirtualArms& arms, const Obstacles& obstacles,
                        const KinematicsData& data, const CollisionOptions& options) {
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  for (int k = 0; k < arms.dof(); ++k) {
    const Clearance c = link_clearance(obstacles, data, k, options);
    if (c.distance < best.distance) best = c;
  }
  return best;
}

bool in_collision(const VirtualArms& arms, const Obstacles& obstacles, const KinematicsData& data,
                  const CollisionOptions& options) {
  return arm_clearance(arms, obstacles, data, options).distance <= 0.0;
}

}  // namespace varm
