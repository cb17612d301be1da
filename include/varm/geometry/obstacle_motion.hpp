#pragma once
// Moving obstacles (DESIGN.md, "Moving obstacles and reactive control"): an
// obstacle is still, moves at a constant velocity from t = 0, or follows a
// piecewise-linear path of its reference point in time (still before the
// first time and after the last). Only translations: a shape keeps its
// orientation. The scenario's obstacles are built where they are at t = 0;
// place() moves copies of them to any time without allocating, for the
// reactive controller and the exact checks along a timed motion.

#include <vector>

#include <Eigen/Core>

#include "varm/geometry/obstacles.hpp"
#include "varm/geometry/shapes.hpp"

namespace varm {

enum class MotionKind { Still, Velocity, Path };
const char* to_string(MotionKind kind);

/// One obstacle's motion, in m and s (planar obstacles: z = 0). Built by the
/// factories, which validate and throw InputError naming the field relative
/// to the obstacle ("velocity", "path[2]", "path[2][0]"): a non-finite or
/// larger than 1e6 value, fewer than 2 path points or times that do not
/// strictly increase, a negative first time.
struct ObstacleMotion {
  MotionKind kind = MotionKind::Still;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< Velocity
  std::vector<double> times;  ///< Path: s, strictly increasing, >= 0
  Points3d positions;         ///< Path: the reference point at each time

  static ObstacleMotion still();
  static ObstacleMotion constant(const Eigen::Vector3d& velocity);
  static ObstacleMotion path(std::vector<double> times, Points3d positions);

  bool moves() const { return kind != MotionKind::Still; }
  /// Where the reference point is at t, relative to t = 0 (0 for Still).
  Eigen::Vector3d displacement(double t) const;
  /// d/dt displacement at t (the later piece's at a path's break times; 0 outside the path).
  Eigen::Vector3d velocity_at(double t) const;
  /// The largest speed at any time (m/s).
  double max_speed() const;
};

/// The motions of a scenario's obstacles, one per obstacle (all still by
/// default). Immutable once built.
class ObstacleMotions {
 public:
  ObstacleMotions() = default;
  explicit ObstacleMotions(std::vector<ObstacleMotion> motions);

  int size() const { return static_cast<int>(motions_.size()); }
  bool any_moving() const;
  /// Still when i >= size() (a scenario without motions has none).
  const ObstacleMotion& operator[](int i) const;
  double max_speed() const;  ///< over all obstacles, m/s

  /// Every shape of `as_built` (at t = 0) moved to time t, into `out`, a copy
  /// of `as_built` made beforehand (same shapes; meshes share their model);
  /// boxes and bounds follow. Allocates nothing.
  void place(double t, const Shapes& as_built, Shapes& out) const;
  /// The same for planar obstacles (`out` a copy of `as_built`). Allocates nothing.
  void place(double t, const Obstacles& as_built, Obstacles& out) const;

 private:
  std::vector<ObstacleMotion> motions_;
};

/// Shape i of `as_built` moved by `offset` (m) from where it was built, into
/// out[i] (`out` a copy of `as_built`); its box and out's bounds follow.
/// Allocates nothing.
void place_shape(int i, const Eigen::Vector3d& offset, const Shapes& as_built, Shapes& out);
/// The same for planar obstacle i (offset's z unused).
void place_obstacle(int i, const Eigen::Vector3d& offset, const Obstacles& as_built, Obstacles& out);
/// `shape` moved by `offset` (m): a new shape (a mesh shares its model and
/// keeps the offset in mesh_offset()). Allocates nothing.
Shape translated(const Shape& shape, const Eigen::Vector3d& offset);
/// The reference point of a shape that a path moves (its centre; a capsule's
/// midpoint; a mesh's vertex centroid; a plane's point nearest the origin)
/// and of a planar obstacle (a circle's centre, otherwise the vertex centroid; z = 0).
Eigen::Vector3d reference_point(const Shape& shape);
Eigen::Vector3d reference_point(const Obstacle& obstacle);

}  // namespace varm
