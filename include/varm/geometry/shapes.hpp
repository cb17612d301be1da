#pragma once
// Obstacles in space (DESIGN.md, "Spatial arms and 3D scenes"): spheres,
// oriented boxes, capsules, cylinders, half-spaces (the ground) and triangle
// meshes, and the distance queries of the whole-arm clearance: point-shape
// and segment-shape, signed, with the nearest points. A capsule link of
// radius r against a shape is segment_proximity(...).distance - r.
//
// Primitive pairs are written by hand (closed forms, or a bisection on the
// derivative of a convex function for the cylinder); meshes are held in FCL's
// bounding-volume hierarchy (OBBRSS), descended here with exact
// segment-triangle distances at the leaves. FCL's types stay in
// src/geometry/shapes.cpp.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

namespace varm {

enum class ShapeKind { Sphere, Box, Capsule, Cylinder, Plane, Mesh, Cone };
const char* to_string(ShapeKind kind);

using Points3d = std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>>;

/// Triangles by vertex index (0-based) into `vertices`.
struct TriangleMesh {
  Points3d vertices;
  std::vector<Eigen::Vector3i> triangles;
};

/// The FCL model of a mesh (defined in shapes.cpp).
struct MeshModel;

namespace detail {
/// Moves copies of built shapes and obstacles without allocating
/// (geometry/obstacle_motion.cpp: place_shape, place_obstacle).
struct ShapePlacement;
}  // namespace detail

/// One obstacle, in world coordinates (m); immutable once built. The factories
/// validate and throw InputError naming the field as in a scenario, relative to
/// the obstacle ("sphere.radius", "box.size", "mesh.triangles[3]", ...): non-finite
/// numbers, coordinates or lengths beyond ±1e6 m (kMaxCoordinate), non-positive
/// radii or sizes, zero axes or normals, a rotation that is not one; a mesh
/// without triangles, with more than kMaxMeshTriangles, with an index out of
/// range or only zero-area triangles.
class Shape {
 public:
  static Shape sphere(const Eigen::Vector3d& center, double radius);
  /// `size`: full edge lengths along the box's own axes (columns of `rotation`).
  static Shape box(const Eigen::Vector3d& center, const Eigen::Vector3d& size,
                   const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity());
  /// The points within `radius` of segment [a, b] (a == b: a sphere).
  static Shape capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
  /// Solid cylinder: `length` along `axis` (any non-zero length; normalised), centred at `center`.
  static Shape cylinder(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double radius,
                        double length);
  /// Solid cone (FCL's fcl::Cone, shape_msgs' CONE): `length` along `axis`
  /// (normalised), centred at `center`; its base disc of `radius` at
  /// center - length/2 axis, its apex at center + length/2 axis.
  static Shape cone(const Eigen::Vector3d& center, const Eigen::Vector3d& axis, double radius, double length);
  /// Half-space n.x <= offset is solid (n normalised, offset scaled with it);
  /// the ground is plane((0, 0, 1), 0): z <= 0.
  static Shape plane(const Eigen::Vector3d& normal, double offset);
  /// A triangle surface (vertices already placed in the world). At least one
  /// triangle of non-zero area; indices in range. Treated as a surface, not a
  /// solid: its distances are >= 0 (see ShapeProximity::depth_known).
  static Shape mesh(TriangleMesh mesh);

  ShapeKind kind() const { return kind_; }
  /// Sphere, box, cylinder, cone: centre. Capsule: the midpoint of [a, b]. Plane, mesh: 0.
  const Eigen::Vector3d& center() const { return center_; }
  /// Box: axes as columns. Cylinder, cone: column 2 is the axis. Identity otherwise.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  /// Box: half edge lengths. Cylinder, cone: (radius, radius, half length). Zero otherwise.
  const Eigen::Vector3d& half_size() const { return half_size_; }
  /// Sphere, capsule, cylinder radius, cone base radius; 0 otherwise.
  double radius() const { return radius_; }
  /// Capsule end-points (a, b).
  const Eigen::Vector3d& a() const { return a_; }
  const Eigen::Vector3d& b() const { return b_; }
  /// Cylinder, cone axis (unit, base to apex); plane normal (unit).
  const Eigen::Vector3d& axis() const { return axis_; }
  /// Plane: the solid is axis().dot(x) <= offset().
  double offset() const { return offset_; }
  /// Mesh: its triangles (world coordinates) as built; a mesh moved since
  /// (place_shape) is these translated by mesh_offset(). Empty for primitives.
  const TriangleMesh& triangles() const;
  /// Mesh: its translation from where it was built (its FCL model stays the
  /// built one, shared; the queries apply the translation exactly). Zero otherwise.
  const Eigen::Vector3d& mesh_offset() const { return mesh_offset_; }
  /// The FCL model of a mesh (nullptr for primitives).
  const MeshModel* mesh_model() const { return mesh_.get(); }
  /// World bounding box; a half-space's is unbounded (infinite) except along an
  /// axis-aligned normal (the ground: z in [-inf, 0]).
  Eigen::AlignedBox3d bounds() const;

 private:
  Shape() = default;
  ShapeKind kind_ = ShapeKind::Sphere;
  Eigen::Vector3d center_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d half_size_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d a_ = Eigen::Vector3d::Zero(), b_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitZ();
  double radius_ = 0.0;
  double offset_ = 0.0;
  Eigen::Vector3d mesh_offset_ = Eigen::Vector3d::Zero();
  std::shared_ptr<const MeshModel> mesh_;  // shared: Shape is copyable and immutable
  friend struct detail::ShapePlacement;
};

/// Result of a point-shape or segment-shape query.
struct ShapeProximity {
  /// Signed distance: > 0 apart, 0 touching, < 0 overlapping, where it is minus
  /// the penetration depth (the shortest translation of the point or segment
  /// that separates it from the shape). Depth is exact for spheres, capsules,
  /// boxes and planes; for a segment that overlaps a cylinder or cone or touches a
  /// mesh, and a point on a mesh, the distance is 0 and `depth_known` false.
  double distance = 0.0;
  /// Point query: the point itself. Segment query: the nearest point of the
  /// segment (overlapping: its deepest point along `away`).
  Eigen::Vector3d on_segment = Eigen::Vector3d::Zero();
  /// Nearest point of the shape's boundary (overlapping: on_segment + depth * away,
  /// where the segment point must go to separate).
  Eigen::Vector3d on_shape = Eigen::Vector3d::Zero();
  /// Unit direction that increases the distance: from on_shape to on_segment
  /// when apart, the separating direction when overlapping; at contact, the
  /// outward normal of the shape (for a mesh: its triangle's normal).
  Eigen::Vector3d away = Eigen::Vector3d::UnitZ();
  /// False only where the penetration depth is not computed (see distance).
  bool depth_known = true;
};

/// Signed point-shape distance (the gradient of distance is `away`). Allocates nothing.
ShapeProximity point_proximity(const Shape& shape, const Eigen::Vector3d& p);
/// Segment [a, b] (a == b allowed) against a shape. `cutoff` (m, >= 0): the caller only
/// needs distances below it; the result is exact when its distance is below
/// `cutoff`, and otherwise may be any value >= cutoff (the points then only
/// consistent with it). Allocates nothing.
ShapeProximity segment_proximity(const Shape& shape, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double cutoff = std::numeric_limits<double>::infinity());

/// Immutable set of 3D obstacles (each validated when built) with their world
/// bounding boxes. Throws nothing; the count is limited by the file readers.
class Shapes {
 public:
  Shapes() = default;
  explicit Shapes(std::vector<Shape> shapes);

  int size() const { return static_cast<int>(shapes_.size()); }
  bool empty() const { return shapes_.empty(); }
  const Shape& operator[](int i) const { return shapes_[static_cast<size_t>(i)]; }  ///< 0 <= i < size()
  const std::vector<Shape>& all() const { return shapes_; }
  /// World bounding box of shape i (may be unbounded for a plane).
  const Eigen::AlignedBox3d& box(int i) const { return boxes_[static_cast<size_t>(i)]; }
  /// Bounding box of all bounded shapes (planes excluded; empty when none).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  /// "obstacles[i+1]": the name of shape i in messages (paper numbering, from 1).
  static std::string name(int i);

 private:
  std::vector<Shape> shapes_;
  std::vector<Eigen::AlignedBox3d, Eigen::aligned_allocator<Eigen::AlignedBox3d>> boxes_;
  Eigen::AlignedBox3d bounds_;
  friend struct detail::ShapePlacement;
};

}  // namespace varm
