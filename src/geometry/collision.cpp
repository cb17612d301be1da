#include "varm/geometry/collision.hpp"

#include <algorithm>
#include <limits>

namespace varm {
namespace {

// Whether an obstacle's box is at least `cutoff` (> 0) from the link's box
// [lo, hi]: then the obstacle is too, and cannot beat the nearest so far.
bool skip(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, const Eigen::AlignedBox2d& box, double cutoff) {
  return cutoff > 0 && cutoff < std::numeric_limits<double>::infinity() &&
         boxes_apart(lo, hi, box.min(), box.max(), cutoff);
}

// The nearest obstacle to link k (a, b) if nearer than `best`: skips an
// obstacle whose box is no nearer than the nearest so far.
void nearest_obstacle(const Obstacles& obstacles, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                      int k, const CollisionOptions& options, Clearance& best) {
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (int o = 0; o < obstacles.size(); ++o) {
    const double cutoff = best.distance + options.link_radius;
    if (skip(lo, hi, obstacles.box(o), cutoff)) continue;
    const SegmentProximity s = segment_distance(obstacles[o], a, b, cutoff);
    const double d = s.distance - options.link_radius;
    if (d < best.distance) {
      best.distance = d;
      best.link = k;
      best.obstacle = o;
      best.other_link = -1;
      best.on_link = s.on_segment;
      best.on_other = s.on_obstacle;
    }
  }
}

// Link j as the nearest to link k (a, b) if nearer than `best`: skipped when
// the links' boxes are no nearer than the nearest so far.
void nearer_link(const KinematicsData& data, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                 int k, int j, const CollisionOptions& options, Clearance& best) {
  const Eigen::Vector2d c = link_start(data, j), e = link_end(data, j);
  if (best.distance < std::numeric_limits<double>::infinity() &&
      segment_boxes_apart(a, b, c, e, best.distance + 2 * options.link_radius))
    return;
  const SegmentProximity s = segment_segment(a, b, c, e);
  const double d = s.distance - 2 * options.link_radius;
  if (d < best.distance) {
    best.distance = d;
    best.link = k;
    best.obstacle = -1;
    best.other_link = j;
    best.on_link = s.on_segment;
    best.on_other = s.on_obstacle;
  }
}

}  // namespace

Clearance link_clearance(const Obstacles& obstacles, const KinematicsData& data, int k,
                         const CollisionOptions& options) {
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  best.link = k;
  const Eigen::Vector2d a = link_start(data, k), b = link_end(data, k);
  nearest_obstacle(obstacles, a, b, k, options, best);
  if (options.self_collision) {
    const int links = static_cast<int>(data.joint_positions.cols()) - 1;
    for (int j = 0; j < links; ++j) {
      if (j >= k - 1 && j <= k + 1) continue;  // itself and the adjacent links
      nearer_link(data, a, b, k, j, options, best);
    }
  }
  return best;
}

void link_clearances(const VirtualArms& arms, const Obstacles& obstacles, const KinematicsData& data,
                     const CollisionOptions& options, Eigen::Ref<Eigen::VectorXd> out) {
  const int m = arms.dof();
  const int links = static_cast<int>(data.joint_positions.cols()) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  out.setConstant(inf);
  for (int k = 0; k < m; ++k) {
    Clearance c;
    c.distance = inf;
    nearest_obstacle(obstacles, link_start(data, k), link_end(data, k), k, options, c);
    out[k] = c.distance;
  }
  if (!options.self_collision) return;
  // The distance of a pair does not depend on which link asks (segment_segment is symmetric).
  for (int k = 0; k < m; ++k)
    for (int j = k + 2; j < links; ++j) {
      const Eigen::Vector2d a = link_start(data, k), b = link_end(data, k);
      const Eigen::Vector2d c = link_start(data, j), e = link_end(data, j);
      const double worst = j < m ? std::max(out[k], out[j]) : out[k];
      if (worst < inf && segment_boxes_apart(a, b, c, e, worst + 2 * options.link_radius)) continue;
      const double d = segment_segment(a, b, c, e).distance - 2 * options.link_radius;
      out[k] = std::min(out[k], d);
      if (j < m) out[j] = std::min(out[j], d);
    }
}

Clearance arm_clearance(const VirtualArms& arms, const Obstacles& obstacles,
                        const KinematicsData& data, const CollisionOptions& options) {
  // The minimum of link_clearance over the links, with the same pair winning
  // a tie, but each link pair measured once (from its lower link) and a
  // pair or obstacle edge skipped when its bounding-box gap (a lower bound)
  // cannot beat the nearest so far.
  Clearance best;
  best.distance = std::numeric_limits<double>::infinity();
  const int links = static_cast<int>(data.joint_positions.cols()) - 1;
  for (int k = 0; k < arms.dof(); ++k) {
    const Eigen::Vector2d a = link_start(data, k), b = link_end(data, k);
    nearest_obstacle(obstacles, a, b, k, options, best);
    if (!options.self_collision) continue;
    for (int j = k + 2; j < links; ++j) nearer_link(data, a, b, k, j, options, best);
  }
  return best;
}

bool in_collision(const VirtualArms& arms, const Obstacles& obstacles, const KinematicsData& data,
                  const CollisionOptions& options) {
  return arm_clearance(arms, obstacles, data, options).distance <= 0.0;
}

}  // namespace varm
