// TEMPORARY (branch ctrl31 only): a stand-in for move31's obstacle_motion.cpp
// so that the controller builds and runs before that branch is merged.
// It allocates (rebuilds Shapes); deleted at the merge.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "varm/geometry/obstacle_motion.hpp"
#include "varm/planning/moving_path_check.hpp"

namespace varm {

const char* to_string(MotionKind kind) {
  switch (kind) {
    case MotionKind::Still: return "still";
    case MotionKind::Velocity: return "velocity";
    case MotionKind::Path: return "path";
  }
  return "unknown";
}

ObstacleMotion ObstacleMotion::still() { return {}; }
ObstacleMotion ObstacleMotion::constant(const Eigen::Vector3d& v) {
  ObstacleMotion m;
  m.kind = MotionKind::Velocity;
  m.velocity = v;
  return m;
}
ObstacleMotion ObstacleMotion::path(std::vector<double> times, Points3d positions) {
  ObstacleMotion m;
  m.kind = MotionKind::Path;
  m.times = std::move(times);
  m.positions = std::move(positions);
  return m;
}

Eigen::Vector3d ObstacleMotion::displacement(double t) const {
  if (kind == MotionKind::Velocity) return velocity * t;
  if (kind == MotionKind::Still) return Eigen::Vector3d::Zero();
  auto at = [&](double s) -> Eigen::Vector3d {
    if (s <= times.front()) return positions.front();
    if (s >= times.back()) return positions.back();
    size_t i = 0;
    while (times[i + 1] < s) ++i;
    const double u = (s - times[i]) / (times[i + 1] - times[i]);
    return (1 - u) * positions[i] + u * positions[i + 1];
  };
  return at(t) - at(0.0);
}

Eigen::Vector3d ObstacleMotion::velocity_at(double t) const {
  if (kind == MotionKind::Velocity) return velocity;
  if (kind == MotionKind::Still || t < times.front() || t >= times.back()) return Eigen::Vector3d::Zero();
  size_t i = 0;
  while (times[i + 1] <= t) ++i;
  return (positions[i + 1] - positions[i]) / (times[i + 1] - times[i]);
}

double ObstacleMotion::max_speed() const {
  if (kind == MotionKind::Velocity) return velocity.norm();
  double best = 0;
  for (size_t i = 0; i + 1 < times.size(); ++i)
    best = std::max(best, (positions[i + 1] - positions[i]).norm() / (times[i + 1] - times[i]));
  return best;
}

ObstacleMotions::ObstacleMotions(std::vector<ObstacleMotion> motions) : motions_(std::move(motions)) {}
bool ObstacleMotions::any_moving() const {
  return std::any_of(motions_.begin(), motions_.end(), [](const ObstacleMotion& m) { return m.moves(); });
}
const ObstacleMotion& ObstacleMotions::operator[](int i) const {
  static const ObstacleMotion still;
  return i < size() ? motions_[static_cast<size_t>(i)] : still;
}
double ObstacleMotions::max_speed() const {
  double best = 0;
  for (const auto& m : motions_) best = std::max(best, m.max_speed());
  return best;
}

namespace {
Shape moved(const Shape& s, const Eigen::Vector3d& o) {
  switch (s.kind()) {
    case ShapeKind::Sphere: return Shape::sphere(s.center() + o, s.radius());
    case ShapeKind::Box: return Shape::box(s.center() + o, 2 * s.half_size(), s.rotation());
    case ShapeKind::Capsule: return Shape::capsule(s.a() + o, s.b() + o, s.radius());
    case ShapeKind::Cylinder: return Shape::cylinder(s.center() + o, s.axis(), s.radius(), 2 * s.half_size().z());
    case ShapeKind::Cone: return Shape::cone(s.center() + o, s.axis(), s.radius(), 2 * s.half_size().z());
    case ShapeKind::Plane: return Shape::plane(s.axis(), s.offset() + s.axis().dot(o));
    case ShapeKind::Mesh: {
      TriangleMesh m = s.triangles();
      for (auto& v : m.vertices) v += o;
      return Shape::mesh(std::move(m));
    }
  }
  return s;
}
}  // namespace

void place_shape(int i, const Eigen::Vector3d& offset, const Shapes& as_built, Shapes& out) {
  std::vector<Shape> all = out.all();
  all[static_cast<size_t>(i)] = moved(as_built[i], offset);
  out = Shapes(std::move(all));
}

void place_obstacle(int i, const Eigen::Vector3d& offset, const Obstacles& as_built, Obstacles& out) {
  std::vector<Obstacle> all = out.all();
  Obstacle o = as_built[i];
  for (auto& p : o.points) p += offset.head<2>();
  all[static_cast<size_t>(i)] = o;
  out = Obstacles(std::move(all));
}

void ObstacleMotions::place(double t, const Shapes& as_built, Shapes& out) const {
  for (int i = 0; i < as_built.size(); ++i) place_shape(i, (*this)[i].displacement(t), as_built, out);
}
void ObstacleMotions::place(double t, const Obstacles& as_built, Obstacles& out) const {
  for (int i = 0; i < as_built.size(); ++i) place_obstacle(i, (*this)[i].displacement(t), as_built, out);
}

Eigen::Vector3d reference_point(const Shape& s) {
  switch (s.kind()) {
    case ShapeKind::Plane: return s.axis() * s.offset();
    case ShapeKind::Mesh: {
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& v : s.triangles().vertices) c += v;
      return c / static_cast<double>(s.triangles().vertices.size());
    }
    default: return s.center();
  }
}

Eigen::Vector3d reference_point(const Obstacle& o) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const auto& p : o.points) c += p;
  c /= static_cast<double>(o.points.size());
  return {c.x(), c.y(), 0.0};
}


// Samples only (not exact): the stand-in for move31's check.
MovingCheckResult check_moving_motion(const VirtualArms& arms, const World& world, const ObstacleMotions& motions,
                                      const Eigen::Ref<const Eigen::VectorXd>& t,
                                      const Eigen::Ref<const Eigen::MatrixXd>& q, const PathCheckOptions&,
                                      const Deadline&) {
  MovingCheckResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  Shapes shapes = world.spatial() ? world.shapes() : Shapes();
  Obstacles obstacles = world.spatial() ? Obstacles() : world.obstacles();
  KinematicsData kin(arms);
  for (Eigen::Index s = 0; s < t.size(); ++s) {
    std::optional<World> w;
    if (world.spatial()) {
      motions.place(t[s], world.shapes(), shapes);
      w.emplace(world.model(), shapes);
    } else {
      motions.place(t[s], world.obstacles(), obstacles);
      w.emplace(obstacles, world.collision());
    }
    WorldData data(*w);
    compute_positions(arms, q.col(s), kin);
    const ArmClearance c = arm_nearest(arms, *w, kin, data);
    ++r.checks;
    if (c.distance < r.min_clearance) {
      r.min_clearance = c.distance;
      r.time = t[s];
      r.nearest = c;
    }
  }
  r.collision_free = r.min_clearance > 0;
  return r;
}

}  // namespace varm
