#include "varm/io/read/shapes_io.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <utility>

#include "varm/input_limits.hpp"
#include "varm/io/read/mesh_io.hpp"
#include "varm/io/read/motion_io.hpp"

namespace varm::io {
namespace {

using Eigen::Vector3d;

// Roll, pitch, yaw about fixed x, y, z (URDF): R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d shapes_io_rpy(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

Vector3d shapes_io_vec3(const Field& f) { return f.as_vector(3); }

Vector3d shapes_io_rpy_field(const Field& parent) {
  const Field f = parent.optional("rpy");
  if (!f.node.IsDefined()) return Vector3d::Zero();
  const Vector3d rpy = shapes_io_vec3(f);
  for (int i = 0; i < 3; ++i)  // the element out of range, with its value
    if (std::abs(rpy[i]) > 1e3)
      f.at(static_cast<size_t>(i)).fail("an angle in radians within ±1000", f.at(static_cast<size_t>(i)).describe());
  return rpy;
}

// Runs a factory of the core; its InputError names the field relative to the
// obstacle ("box.size"): prefixed here with the item's path and the line.
template <class Make>
Shape shapes_io_build(const Field& item, Make&& make) {
  try {
    return make();
  } catch (const InputError& e) {
    const std::string field = e.field(), msg = e.what();
    if (field.empty()) throw;
    const size_t dot = field.find('.');
    const Field kind = item.optional(field.substr(0, dot));
    std::string where = kind.where();
    if (dot != std::string::npos && kind.is_map()) {
      const std::string key = field.substr(dot + 1, field.find('[') == std::string::npos ? std::string::npos
                                                                                          : field.find('[') - dot - 1);
      const Field sub = kind.optional(key);
      if (sub.node.IsDefined()) where = sub.where();
    }
    throw InputError::about(item.path + "." + field, item.path + "." + field + where + msg.substr(field.size()));
  }
}

// An inline mesh, `vertices: [[x, y, z], ...]` and `triangles: [[a, b, c], ...]`
// (0-based vertex indices), scaled, then turned and moved by `pose`. At least
// one triangle; each index a vertex.
TriangleMesh shapes_io_inline_mesh(const Field& s, const Vector3d& scale, const Eigen::Isometry3d& pose) {
  const Field vs = s.required("vertices", "a list of vertices [x, y, z]");
  const Field ts = s.required("triangles", "a list of triangles [a, b, c] (0-based vertex indices)");
  TriangleMesh mesh;
  if (vs.is_sequence() && vs.node.size() == 0) vs.fail("a mesh with at least one vertex", "none (an empty mesh)");
  if (ts.is_sequence() && ts.node.size() == 0) ts.fail("a mesh with at least one triangle", "none (an empty mesh)");
  const size_t nv = vs.sequence_size(1);
  if (nv > kMaxMeshTriangles * 3) vs.fail("at most " + std::to_string(kMaxMeshTriangles * 3) + " vertices", std::to_string(nv));
  for (size_t i = 0; i < nv; ++i) {
    const Vector3d v = shapes_io_vec3(vs.at(i));
    if (v.cwiseAbs().maxCoeff() > kMaxCoordinate) vs.at(i).fail(std::string("coordinates ") + kCoordinateRangeText, vs.at(i).describe());
    mesh.vertices.push_back(pose * Vector3d(scale.cwiseProduct(v)));
  }
  const size_t nt = ts.sequence_size(1);
  for (size_t i = 0; i < nt; ++i) {
    const Field t = ts.at(i);
    if (!t.is_sequence() || t.node.size() != 3) t.fail("three vertex indices [a, b, c]", t.describe());
    Eigen::Vector3i tri;
    for (size_t e = 0; e < 3; ++e) {
      const int k = t.at(e).as_int();
      if (k < 0 || static_cast<size_t>(k) >= nv)
        t.at(e).fail("a vertex index from 0 to " + std::to_string(nv - 1), std::to_string(k));
      tri[static_cast<Eigen::Index>(e)] = k;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

// allow_only with the motion keys when the obstacles may move.
void shapes_io_allow(const Field& s, std::vector<std::string> keys, bool moving) {
  if (moving) keys.insert(keys.end(), {"velocity", "path"});
  s.allow_only(keys);
}

Shape shapes_io_one(const Field& item, const std::string& base_dir, std::size_t& triangles, bool moving) {
  static const char* const kExpected =
      "one of {sphere: ...}, {box: ...}, {capsule: ...}, {cylinder: ...}, {cone: ...}, {plane: ...}, {ground: ...}, "
      "{mesh: ...}";
  if (moving && item.is_map() && (item.has("velocity") || item.has("path")))
    item.optional(item.has("velocity") ? "velocity" : "path")
        .fail("a shape's motion inside its mapping ({sphere: {center, radius, velocity | path}})", "it beside the shape");
  if (!item.is_map() || item.node.size() != 1) item.fail(kExpected, item.describe());
  item.allow_only({"sphere", "box", "capsule", "cylinder", "cone", "plane", "ground", "mesh"});
  if (item.has("sphere")) {
    const Field s = item.optional("sphere");
    if (!s.is_map()) s.fail("a mapping {center, radius}", s.describe());
    shapes_io_allow(s, {"center", "radius"}, moving);
    const Vector3d c = shapes_io_vec3(s.required("center", "the center [x, y, z]"));
    const double r = s.required("radius", "a positive radius in metres").as_positive();
    return shapes_io_build(item, [&] { return Shape::sphere(c, r); });
  }
  if (item.has("box")) {
    const Field s = item.optional("box");
    if (!s.is_map()) s.fail("a mapping {center, size, rpy}", s.describe());
    shapes_io_allow(s, {"center", "size", "rpy"}, moving);
    const Vector3d c = shapes_io_vec3(s.required("center", "the center [x, y, z]"));
    const Vector3d size = shapes_io_vec3(s.required("size", "the edge lengths [sx, sy, sz] in metres"));
    const Eigen::Matrix3d R = shapes_io_rpy(shapes_io_rpy_field(s));
    return shapes_io_build(item, [&] { return Shape::box(c, size, R); });
  }
  if (item.has("capsule")) {
    const Field s = item.optional("capsule");
    if (!s.is_map()) s.fail("a mapping {a, b, radius}", s.describe());
    shapes_io_allow(s, {"a", "b", "radius"}, moving);
    const Vector3d a = shapes_io_vec3(s.required("a", "the end-point [x, y, z]"));
    const Vector3d b = shapes_io_vec3(s.required("b", "the end-point [x, y, z]"));
    const double r = s.required("radius", "a positive radius in metres").as_positive();
    return shapes_io_build(item, [&] { return Shape::capsule(a, b, r); });
  }
  if (item.has("cylinder") || item.has("cone")) {
    const bool cone = item.has("cone");
    const Field s = item.optional(cone ? "cone" : "cylinder");
    if (!s.is_map()) s.fail("a mapping {center, axis, radius, length}", s.describe());
    shapes_io_allow(s, {"center", "axis", "radius", "length"}, moving);
    const Vector3d c = shapes_io_vec3(s.required("center", "the center [x, y, z]"));
    const Vector3d axis = shapes_io_vec3(s.required("axis", cone ? "the axis direction [x, y, z] (base to apex)"
                                                                 : "the axis direction [x, y, z]"));
    const double r = s.required("radius", cone ? "a positive base radius in metres" : "a positive radius in metres")
                         .as_positive();
    const double l = s.required("length", "a positive length in metres").as_positive();
    return shapes_io_build(item, [&] { return cone ? Shape::cone(c, axis, r, l) : Shape::cylinder(c, axis, r, l); });
  }
  if (item.has("plane")) {
    const Field s = item.optional("plane");
    if (!s.is_map()) s.fail("a mapping {normal, offset}", s.describe());
    shapes_io_allow(s, {"normal", "offset"}, moving);
    const Vector3d n = shapes_io_vec3(s.required("normal", "the outward normal [x, y, z]"));
    const Field off = s.optional("offset");
    const double d = off.node.IsDefined() ? off.as_double() : 0.0;
    return shapes_io_build(item, [&] { return Shape::plane(n, d); });
  }
  if (item.has("ground")) {
    const Field s = item.optional("ground");
    double z = 0.0;
    if (s.node.IsDefined() && !s.node.IsNull()) {
      if (!s.is_map()) s.fail("a mapping {z: height} or {}", s.describe());
      shapes_io_allow(s, {"z"}, moving);
      const Field zf = s.optional("z");
      if (zf.node.IsDefined()) {
        z = zf.as_double();
        if (std::abs(z) > kMaxCoordinate) zf.fail(std::string("a height ") + kCoordinateRangeText, zf.describe());
      }
    }
    return Shape::plane(Vector3d::UnitZ(), z);
  }
  const Field s = item.optional("mesh");
  if (!s.is_map()) s.fail("a mapping {file, xyz, rpy, scale} or {vertices, triangles, xyz, rpy, scale}", s.describe());
  shapes_io_allow(s, {"file", "vertices", "triangles", "xyz", "rpy", "scale"}, moving);
  const bool inline_mesh = s.has("vertices") || s.has("triangles");
  if (inline_mesh && s.has("file")) s.fail("either 'file' or 'vertices' and 'triangles'", "both");
  const Field file = inline_mesh ? s.optional("file") : s.required("file", "a mesh file name (STL or OBJ), or 'vertices' and 'triangles'");
  std::string path = inline_mesh ? std::string() : file.as_string();
  if (!inline_mesh && path.empty()) file.fail("a mesh file name (STL or OBJ)", "an empty string");
  if (!base_dir.empty() && !inline_mesh && std::filesystem::path(path).is_relative())
    path = (std::filesystem::path(base_dir) / path).string();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const Field xyz = s.optional("xyz");
  if (xyz.node.IsDefined()) {
    pose.translation() = shapes_io_vec3(xyz);
    if (pose.translation().cwiseAbs().maxCoeff() > kMaxCoordinate)
      xyz.fail(std::string("coordinates ") + kCoordinateRangeText, xyz.describe());
  }
  pose.linear() = shapes_io_rpy(shapes_io_rpy_field(s));
  Vector3d scale = Vector3d::Ones();
  const Field sc = s.optional("scale");
  if (sc.node.IsDefined()) {
    if (sc.is_scalar()) {
      scale = Vector3d::Constant(sc.as_positive());
    } else {
      scale = shapes_io_vec3(sc);
      if (!(scale.minCoeff() > 0)) sc.fail("a positive scale or three positive factors", sc.describe());
    }
    if (scale.maxCoeff() > kMaxCoordinate) sc.fail("scale factors up to 1e6", sc.describe());
  }
  TriangleMesh mesh = inline_mesh ? shapes_io_inline_mesh(s, scale, pose) : read_mesh_file(path, file.path + file.where(), scale, pose);
  triangles += mesh.triangles.size();
  if (triangles > kMaxMeshTriangles)
    (inline_mesh ? s.optional("triangles") : file).fail("at most " + std::to_string(kMaxMeshTriangles) + " triangles in all meshes",
              std::to_string(triangles) + " up to this one");
  return shapes_io_build(item, [&] { return Shape::mesh(std::move(mesh)); });
}

}  // namespace

namespace {

Shapes shapes_io_read(const Field& obstacles, const std::string& base_dir, ObstacleMotions* motions) {
  if (!obstacles.node.IsDefined() || obstacles.node.IsNull()) return Shapes();
  if (!obstacles.is_sequence()) obstacles.fail("a list of obstacles", obstacles.describe());
  if (obstacles.node.size() > kMaxObstacles)
    obstacles.fail("at most " + std::to_string(kMaxObstacles) + " obstacles",
                   "a list of " + std::to_string(obstacles.node.size()));
  std::vector<Shape> all;
  std::vector<ObstacleMotion> moves;
  std::size_t triangles = 0;
  for (size_t i = 0; i < obstacles.node.size(); ++i) {
    const Field item = obstacles.at(i);
    all.push_back(shapes_io_one(item, base_dir, triangles, motions != nullptr));
    if (!motions) continue;
    // The item's one key (checked above): its mapping holds `velocity` or `path`.
    const Field kind = item.optional(item.node.begin()->first.as<std::string>());
    moves.push_back(kind.is_map() ? read_obstacle_motion(kind, 3) : ObstacleMotion::still());
    // A path puts the shape's reference point where the path is at t = 0.
    if (moves.back().kind == MotionKind::Path)
      all.back() = translated(all.back(), moves.back().positions.front() - reference_point(all.back()));
  }
  if (motions) *motions = ObstacleMotions(std::move(moves));
  return Shapes(std::move(all));
}

}  // namespace

Shapes read_shapes(const Field& obstacles, const std::string& base_dir) {
  return shapes_io_read(obstacles, base_dir, nullptr);
}

Shapes read_shapes_and_motions(const Field& obstacles, const std::string& base_dir, ObstacleMotions& motions) {
  return shapes_io_read(obstacles, base_dir, &motions);
}

}  // namespace varm::io
