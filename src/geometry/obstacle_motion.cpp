#include "varm/geometry/obstacle_motion.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm {

namespace detail {

// The only code that writes into built shapes and obstacles (friends of
// Shape, Shapes and Obstacles): a translation of copies, field by field, so
// that nothing is allocated (a mesh keeps its shared model).
struct ShapePlacement {
  static void move(const Shape& from, const Eigen::Vector3d& d, Shape& to) {
    to.kind_ = from.kind_;
    to.rotation_ = from.rotation_;
    to.half_size_ = from.half_size_;
    to.axis_ = from.axis_;
    to.radius_ = from.radius_;
    to.center_ = from.center_;
    to.a_ = from.a_;
    to.b_ = from.b_;
    to.offset_ = from.offset_;
    to.mesh_offset_ = from.mesh_offset_;
    if (to.mesh_ != from.mesh_) to.mesh_ = from.mesh_;  // a copy shares it already: no count touched
    switch (from.kind_) {
      case ShapeKind::Sphere:
      case ShapeKind::Box:
      case ShapeKind::Cylinder:
      case ShapeKind::Cone:
        to.center_ += d;
        break;
      case ShapeKind::Capsule:
        to.a_ += d;
        to.b_ += d;
        to.center_ += d;
        break;
      case ShapeKind::Plane:  // n.(x - d) <= offset  <=>  n.x <= offset + n.d
        to.offset_ += from.axis_.dot(d);
        break;
      case ShapeKind::Mesh:
        to.mesh_offset_ += d;
        break;
    }
  }

  static void move(int i, const Eigen::Vector3d& d, const Shapes& as_built, Shapes& out) {
    const size_t k = static_cast<size_t>(i);
    move(as_built.shapes_[k], d, out.shapes_[k]);
    out.boxes_[k] = out.shapes_[k].bounds();
  }

  static void update_bounds(Shapes& out) {  // as the constructor: planes left out
    out.bounds_.setEmpty();
    for (size_t k = 0; k < out.shapes_.size(); ++k)
      if (out.shapes_[k].kind() != ShapeKind::Plane) out.bounds_.extend(out.boxes_[k]);
  }

  static void move(int i, const Eigen::Vector3d& d, const Obstacles& as_built, Obstacles& out) {
    const size_t k = static_cast<size_t>(i);
    const Obstacle& from = as_built.obstacles_[k];
    Obstacle& to = out.obstacles_[k];
    assert(to.points.size() == from.points.size());
    const Eigen::Vector2d d2 = d.head<2>();
    to.kind = from.kind;
    to.radius = from.radius;
    for (size_t v = 0; v < from.points.size() && v < to.points.size(); ++v) to.points[v] = from.points[v] + d2;
    const Eigen::AlignedBox2d& box = as_built.boxes_[k];
    out.boxes_[k] = Eigen::AlignedBox2d(box.min() + d2, box.max() + d2);
  }

  static void update_bounds(Obstacles& out) {  // the constructor's: every obstacle's box
    out.bounds_.setEmpty();
    for (const Eigen::AlignedBox2d& box : out.boxes_) out.bounds_.extend(box);
  }
};

}  // namespace detail

namespace {

using Eigen::Vector3d;
using detail::ShapePlacement;

constexpr double kMaxMotionValue = 1e6;  // m, s and m/s: as kMaxCoordinate

std::string om_vec3(const Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

// A finite value within ±1e6, else InputError(field, ...).
void om_check(double x, const std::string& field, const char* what) {
  if (!std::isfinite(x)) throw InputError(field, std::string("a finite ") + what, format_number(x));
  if (std::abs(x) > kMaxMotionValue) throw InputError(field, std::string(what) + " within \u00b11e6", format_number(x));
}

}  // namespace

const char* to_string(MotionKind kind) {
  switch (kind) {
    case MotionKind::Still: return "still";
    case MotionKind::Velocity: return "velocity";
    case MotionKind::Path: return "path";
  }
  return "unknown";
}

ObstacleMotion ObstacleMotion::still() { return ObstacleMotion(); }

ObstacleMotion ObstacleMotion::constant(const Vector3d& velocity) {
  if (!velocity.allFinite()) throw InputError("velocity", "finite numbers (m/s)", om_vec3(velocity));
  if (velocity.cwiseAbs().maxCoeff() > kMaxMotionValue)
    throw InputError("velocity", "values within \u00b11e6 m/s", om_vec3(velocity));
  ObstacleMotion m;
  if (velocity == Vector3d::Zero()) return m;  // a zero velocity does not move it
  m.kind = MotionKind::Velocity;
  m.velocity = velocity;
  return m;
}

ObstacleMotion ObstacleMotion::path(std::vector<double> times, Points3d positions) {
  if (times.size() != positions.size())
    throw InputError("path", "as many positions as times",
                     std::to_string(times.size()) + " times and " + std::to_string(positions.size()) + " positions");
  if (times.size() < 2)
    throw InputError("path", "at least 2 points [t, x, y(, z)]", std::to_string(times.size()));
  for (size_t i = 0; i < times.size(); ++i) {
    const std::string point = "path[" + std::to_string(i + 1) + "]";
    om_check(times[i], point + "[1]", "time in s");
    for (int j = 0; j < 3; ++j) om_check(positions[i][j], point + "[" + std::to_string(j + 2) + "]", "coordinate in m");
    if (i == 0 && times[0] < 0) throw InputError(point + "[1]", "a time >= 0 s", format_number(times[0]));
    if (i > 0 && !(times[i] > times[i - 1]))
      throw InputError(point + "[1]",
                       "a time after the previous point's (" + format_number(times[i - 1]) + " s): times must increase",
                       format_number(times[i]));
  }
  ObstacleMotion m;
  m.kind = MotionKind::Path;
  m.times = std::move(times);
  m.positions = std::move(positions);
  return m;
}

Vector3d ObstacleMotion::displacement(double t) const {
  switch (kind) {
    case MotionKind::Still: return Vector3d::Zero();
    case MotionKind::Velocity: return t > 0 ? Vector3d(velocity * t) : Vector3d(Vector3d::Zero());
    case MotionKind::Path: break;
  }
  // The path's position at t less its position at t = 0, positions[0] (the first time is >= 0).
  if (!(t > times.front())) return Vector3d::Zero();
  if (t >= times.back()) return positions.back() - positions.front();
  const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double f = (t - times[k]) / (times[k + 1] - times[k]);
  return positions[k] + f * (positions[k + 1] - positions[k]) - positions.front();
}

Vector3d ObstacleMotion::velocity_at(double t) const {
  switch (kind) {
    case MotionKind::Still: return Vector3d::Zero();
    case MotionKind::Velocity: return t >= 0 ? velocity : Vector3d(Vector3d::Zero());
    case MotionKind::Path: break;
  }
  if (!(t >= times.front()) || t >= times.back()) return Vector3d::Zero();
  const size_t k = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  return (positions[k + 1] - positions[k]) / (times[k + 1] - times[k]);
}

double ObstacleMotion::max_speed() const {
  switch (kind) {
    case MotionKind::Still: return 0.0;
    case MotionKind::Velocity: return velocity.norm();
    case MotionKind::Path: break;
  }
  double v = 0.0;
  for (size_t k = 0; k + 1 < times.size(); ++k)
    v = std::max(v, (positions[k + 1] - positions[k]).norm() / (times[k + 1] - times[k]));
  return v;
}

ObstacleMotions::ObstacleMotions(std::vector<ObstacleMotion> motions) : motions_(std::move(motions)) {}

bool ObstacleMotions::any_moving() const {
  return std::any_of(motions_.begin(), motions_.end(), [](const ObstacleMotion& m) { return m.moves(); });
}

const ObstacleMotion& ObstacleMotions::operator[](int i) const {
  static const ObstacleMotion kStill;
  return i >= 0 && i < size() ? motions_[static_cast<size_t>(i)] : kStill;
}

double ObstacleMotions::max_speed() const {
  double v = 0.0;
  for (const ObstacleMotion& m : motions_) v = std::max(v, m.max_speed());
  return v;
}

void ObstacleMotions::place(double t, const Shapes& as_built, Shapes& out) const {
  assert(out.size() == as_built.size());
  for (int i = 0; i < as_built.size(); ++i) ShapePlacement::move(i, (*this)[i].displacement(t), as_built, out);
  ShapePlacement::update_bounds(out);
}

void ObstacleMotions::place(double t, const Obstacles& as_built, Obstacles& out) const {
  assert(out.size() == as_built.size());
  for (int i = 0; i < as_built.size(); ++i) ShapePlacement::move(i, (*this)[i].displacement(t), as_built, out);
  ShapePlacement::update_bounds(out);
}

void place_shape(int i, const Vector3d& offset, const Shapes& as_built, Shapes& out) {
  assert(i >= 0 && i < as_built.size() && out.size() == as_built.size());
  ShapePlacement::move(i, offset, as_built, out);
  ShapePlacement::update_bounds(out);
}

void place_obstacle(int i, const Vector3d& offset, const Obstacles& as_built, Obstacles& out) {
  assert(i >= 0 && i < as_built.size() && out.size() == as_built.size());
  ShapePlacement::move(i, offset, as_built, out);
  ShapePlacement::update_bounds(out);
}

Shape translated(const Shape& shape, const Vector3d& offset) {
  Shape out = shape;
  ShapePlacement::move(shape, offset, out);
  return out;
}

Vector3d reference_point(const Obstacle& obstacle) {
  if (obstacle.kind == ObstacleKind::Circle && !obstacle.points.empty())
    return Vector3d(obstacle.points[0].x(), obstacle.points[0].y(), 0.0);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : obstacle.points) sum += p;
  if (!obstacle.points.empty()) sum /= static_cast<double>(obstacle.points.size());
  return Vector3d(sum.x(), sum.y(), 0.0);
}

}  // namespace varm
