#pragma once
// Obstacles in the plane (DESIGN.md): circles, simple polygons (convex or not),
// segments and polylines, and the distance queries of the planner's Step 1 and
// of the collision checks: point-obstacle and segment-obstacle, with the
// closest points.

#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

namespace varm {

enum class ObstacleKind { Circle, Polygon, Segment, Polyline };
const char* to_string(ObstacleKind kind);

using Points2d = std::vector<Eigen::Vector2d, Eigen::aligned_allocator<Eigen::Vector2d>>;

namespace detail {
struct ShapePlacement;  // geometry/obstacle_motion.cpp: place_obstacle
}  // namespace detail

/// One obstacle (coordinates and radius in m). Circle: `points` = {center},
/// `radius` > 0. Polygon: the vertices of a simple polygon, either winding,
/// closed implicitly. Segment: its two end-points. Polyline: two or more
/// vertices, open. Not validated until it is put in an Obstacles; the
/// queries below take validated obstacles only.
struct Obstacle {
  ObstacleKind kind = ObstacleKind::Circle;
  Points2d points;
  double radius = 0.0;

  static Obstacle circle(const Eigen::Vector2d& center, double radius);
  static Obstacle polygon(Points2d vertices);
  static Obstacle segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
  static Obstacle polyline(Points2d vertices);

  /// Number of boundary edges (polygon: vertices, segment: 1, polyline: vertices - 1).
  int num_edges() const;
  /// Edge e (0 <= e < num_edges()) of a polygon, segment or polyline.
  Eigen::Vector2d edge_start(int e) const { return points[static_cast<size_t>(e)]; }
  Eigen::Vector2d edge_end(int e) const {
    return points[static_cast<size_t>(e + 1) % points.size()];
  }
  bool is_solid() const { return kind == ObstacleKind::Circle || kind == ObstacleKind::Polygon; }
};

/// Point-obstacle query.
struct PointProximity {
  /// Signed distance: > 0 outside, 0 on the boundary, < 0 inside a circle or
  /// polygon (minus the depth to the boundary).
  double distance = 0.0;
  Eigen::Vector2d closest = Eigen::Vector2d::Zero();  ///< nearest boundary point
  /// Unit vector pointing away from the obstacle at the query point (from
  /// `closest` to the point outside, the reverse inside); for a point exactly on
  /// the boundary, the outward normal (for a segment: its left normal).
  Eigen::Vector2d away = Eigen::Vector2d::UnitX();
};

/// Segment-obstacle query.
struct SegmentProximity {
  /// Unsigned distance; 0 when the segment touches, crosses or lies inside the obstacle.
  double distance = 0.0;
  Eigen::Vector2d on_segment = Eigen::Vector2d::Zero();   ///< closest point of the segment
  Eigen::Vector2d on_obstacle = Eigen::Vector2d::Zero();  ///< closest point of the obstacle
};

/// Closest point to `p` on segment [a, b] (a == b allowed).
Eigen::Vector2d closest_point_on_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                         const Eigen::Vector2d& b);
/// Whether closed segments [a, b] and [c, d] share a point.
bool segments_intersect(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c, const Eigen::Vector2d& d);
/// Distance between segments [a, b] and [c, d], with the closest points.
SegmentProximity segment_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                 const Eigen::Vector2d& c, const Eigen::Vector2d& d);

/// Signed point-obstacle distance and nearest boundary point. Allocates nothing.
PointProximity point_distance(const Obstacle& obstacle, const Eigen::Vector2d& p);
/// Segment [a, b] against an obstacle. Allocates nothing.
SegmentProximity segment_distance(const Obstacle& obstacle, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b);
/// The same query, for callers that only need distances below `cutoff` (>= 0):
/// edges whose bounding box is at least `cutoff` from the segment's are not
/// measured. Exactly segment_distance(obstacle, a, b) when that is below
/// `cutoff`; otherwise some distance >= cutoff. Allocates nothing.
SegmentProximity segment_distance(const Obstacle& obstacle, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b, double cutoff);
/// |v| without overflow or underflow in the squares: sqrt(x^2 + y^2) where
/// that is exact to rounding (bit for bit Eigen's norm()), std::hypot beyond.
inline double stable_norm(const Eigen::Vector2d& v) {
  const double s = v.x() * v.x() + v.y() * v.y();
  if (s > 1e-290 && s < 1e300) return std::sqrt(s);
  return std::hypot(v.x(), v.y());
}
/// The gaps along x and y between two axis-aligned boxes [lo1, hi1] and [lo2, hi2] (0 where they overlap).
inline Eigen::Vector2d box_gaps(const Eigen::Vector2d& lo1, const Eigen::Vector2d& hi1, const Eigen::Vector2d& lo2,
                                const Eigen::Vector2d& hi2) {
  return {lo2.x() > hi1.x() ? lo2.x() - hi1.x() : (lo1.x() > hi2.x() ? lo1.x() - hi2.x() : 0.0),
          lo2.y() > hi1.y() ? lo2.y() - hi1.y() : (lo1.y() > hi2.y() ? lo1.y() - hi2.y() : 0.0)};
}
/// The squared distance between two axis-aligned boxes: a lower bound of the
/// squared distance between anything inside them (may overflow beyond 1e154:
/// compare with boxes_apart instead).
inline double box_gap_squared(const Eigen::Vector2d& lo1, const Eigen::Vector2d& hi1, const Eigen::Vector2d& lo2,
                              const Eigen::Vector2d& hi2) {
  return box_gaps(lo1, hi1, lo2, hi2).squaredNorm();
}
/// The distance between two axis-aligned boxes (no overflow).
inline double box_gap(const Eigen::Vector2d& lo1, const Eigen::Vector2d& hi1, const Eigen::Vector2d& lo2,
                      const Eigen::Vector2d& hi2) {
  return stable_norm(box_gaps(lo1, hi1, lo2, hi2));
}
/// Whether two axis-aligned boxes are at least `gap` (>= 0) apart; exact to
/// rounding at every scale (the squares are compared only where they cannot overflow).
inline bool boxes_apart(const Eigen::Vector2d& lo1, const Eigen::Vector2d& hi1, const Eigen::Vector2d& lo2,
                        const Eigen::Vector2d& hi2, double gap) {
  const Eigen::Vector2d g = box_gaps(lo1, hi1, lo2, hi2);
  if (g.x() >= gap || g.y() >= gap) return true;
  // Here both gaps are below `gap`, so the squares overflow only when `gap` is huge.
  if (gap < 1e150) return g.squaredNorm() >= gap * gap;
  return stable_norm(g) >= gap;
}
/// Whether the bounding boxes of segments [a, b] and [c, d] are at least
/// `gap` (>= 0) apart, so that the segments are too.
inline bool segment_boxes_apart(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                const Eigen::Vector2d& d, double gap) {
  return boxes_apart(a.cwiseMin(b), a.cwiseMax(b), c.cwiseMin(d), c.cwiseMax(d), gap);
}
/// The distance between the bounding boxes of segments [a, b] and [c, d]: a
/// lower bound of the distance between the segments.
double segment_box_gap(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                       const Eigen::Vector2d& d);
/// Whether `p` is inside or on a circle or polygon (false for segments, polylines).
bool contains(const Obstacle& obstacle, const Eigen::Vector2d& p);

/// Immutable, validated set of obstacles.
class Obstacles {
 public:
  Obstacles() = default;
  /// Throws InputError naming "obstacles[i]" (from 1) and the part (e.g.
  /// "obstacles[2].circle.radius", "obstacles[1].polygon[3]"): non-finite
  /// numbers, coordinates or a radius beyond ±1e6 m (kMaxCoordinate), a
  /// non-positive radius, a circle without one center, a segment without 2
  /// end-points, a polyline of fewer than 2 or a polygon of fewer than 3
  /// vertices, repeated consecutive vertices (a piece of zero length), a
  /// polygon of zero area or with crossing edges. The count is not limited
  /// here (the file readers: kMaxObstacles).
  explicit Obstacles(std::vector<Obstacle> obstacles);

  int size() const { return static_cast<int>(obstacles_.size()); }
  bool empty() const { return obstacles_.empty(); }
  const Obstacle& operator[](int i) const { return obstacles_[static_cast<size_t>(i)]; }  ///< 0 <= i < size()
  const std::vector<Obstacle>& all() const { return obstacles_; }
  /// Bounding box of all obstacles (empty box when there are none).
  const Eigen::AlignedBox2d& bounds() const { return bounds_; }
  /// Bounding box of obstacle i (a circle's with its radius).
  const Eigen::AlignedBox2d& box(int i) const { return boxes_[static_cast<size_t>(i)]; }
  /// Smallest feature: shortest edge, or smallest diameter (infinity when empty).
  double smallest_feature() const { return smallest_feature_; }

 private:
  std::vector<Obstacle> obstacles_;
  std::vector<Eigen::AlignedBox2d, Eigen::aligned_allocator<Eigen::AlignedBox2d>> boxes_;
  Eigen::AlignedBox2d bounds_;
  double smallest_feature_ = 0.0;
  friend struct detail::ShapePlacement;
};

}  // namespace varm
