// 3D obstacle queries: a segment (a capsule link's axis) against each
// primitive, varm's hand-written pairs against FCL's distance (a capsule of
// radius 0 against the shape, FCL's public fcl::distance; no plane, see
// below); and against a
// 5,000-triangle mesh, varm's mesh query against FCL's own BVH query.

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>

#include "comparison.hpp"
#include "varm/geometry/shapes.hpp"

namespace varm::bench {
namespace {

using Eigen::Vector3d;

struct ShapeSegments {
  std::vector<Vector3d, Eigen::aligned_allocator<Vector3d>> a, b;
};

// 64 segments of length 0.3 around `center`, most of them apart from the shape.
ShapeSegments shape_segments(const Vector3d& center) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ShapeSegments s;
  for (int i = 0; i < 64; ++i) {
    const Vector3d p = center + Vector3d(u(rng), u(rng), u(rng));
    const Vector3d d = Vector3d(u(rng), u(rng), u(rng)).normalized();
    s.a.push_back(p);
    s.b.push_back(p + 0.3 * d);
  }
  return s;
}

// FCL's geometry and pose of a primitive.
std::shared_ptr<fcl::CollisionGeometryd> shape_fcl_geometry(const Shape& s, fcl::Transform3d& tf) {
  tf = fcl::Transform3d::Identity();
  tf.translation() = s.center();
  switch (s.kind()) {
    case ShapeKind::Sphere: return std::make_shared<fcl::Sphered>(s.radius());
    case ShapeKind::Box:
      tf.linear() = s.rotation();
      return std::make_shared<fcl::Boxd>(2.0 * s.half_size());
    case ShapeKind::Capsule: {
      const Vector3d d = s.b() - s.a();
      tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
      return std::make_shared<fcl::Capsuled>(s.radius(), d.norm());
    }
    case ShapeKind::Cylinder:
      tf.linear() = s.rotation();
      return std::make_shared<fcl::Cylinderd>(s.radius(), 2.0 * s.half_size().z());
    case ShapeKind::Plane:
    case ShapeKind::Mesh:
    case ShapeKind::Cone: break;
  }
  return nullptr;
}

// FCL: segment i as a capsule of radius 0 against `geom`.
double shape_fcl_query(const fcl::CollisionGeometryd* geom, const fcl::Transform3d& tf, const Vector3d& a,
                       const Vector3d& b, bool mesh_first) {
  const Vector3d d = b - a;
  fcl::Transform3d stf = fcl::Transform3d::Identity();
  stf.translation() = 0.5 * (a + b);
  stf.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
  const fcl::Capsuled seg(0.0, d.norm());
  const fcl::DistanceRequestd request(true, false);
  fcl::DistanceResultd result;
  if (mesh_first) return fcl::distance(geom, tf, &seg, stf, request, result);
  return fcl::distance(&seg, stf, geom, tf, request, result);
}

void register_shape(const char* name, const Shape& shape) {
  const std::string comparison = std::string("shapes/segment_") + name;
  compare(comparison, "ours", [shape](benchmark::State& state) {
    const ShapeSegments s = shape_segments(shape.center());
    size_t i = 0;
    auto run = [&] {
      benchmark::DoNotOptimize(segment_proximity(shape, s.a[i], s.b[i]));
      i = (i + 1) % s.a.size();
    };
    time_and_count(state, run);
  });
  compare(comparison, "fcl", [shape](benchmark::State& state) {
    const ShapeSegments s = shape_segments(shape.center());
    fcl::Transform3d tf;
    const auto geom = shape_fcl_geometry(shape, tf);
    size_t i = 0;
    auto run = [&] {
      benchmark::DoNotOptimize(shape_fcl_query(geom.get(), tf, s.a[i], s.b[i], false));
      i = (i + 1) % s.a.size();
    };
    time_and_count(state, run);
  });
}

// A bumpy 50 x 50 height field over [-1, 1]^2: 5,000 triangles.
TriangleMesh shape_bench_terrain() {
  TriangleMesh m;
  constexpr int n = 50;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      m.vertices.emplace_back(x, y, 0.1 * std::sin(3 * x) * std::cos(4 * y));
    }
  auto id = [](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

void register_mesh() {
  const TriangleMesh terrain = shape_bench_terrain();
  const Shape mesh = Shape::mesh(terrain);
  // Segments above the terrain (apart from it).
  auto segments = [] {
    ShapeSegments s = shape_segments(Vector3d(0, 0, 0.6));
    for (size_t i = 0; i < s.a.size(); ++i) s.a[i].z() = std::abs(s.a[i].z()) + 0.15, s.b[i].z() = std::abs(s.b[i].z()) + 0.15;
    return s;
  };
  compare("shapes/segment_mesh5000", "ours", [mesh, segments](benchmark::State& state) {
    const ShapeSegments s = segments();
    size_t i = 0;
    auto run = [&] {
      benchmark::DoNotOptimize(segment_proximity(mesh, s.a[i], s.b[i]));
      i = (i + 1) % s.a.size();
    };
    time_and_count(state, run);
    state.SetLabel(std::to_string(mesh.triangles().triangles.size()) + " triangles");
  });
  compare("shapes/segment_mesh5000", "fcl_bvh", [terrain, segments](benchmark::State& state) {
    const ShapeSegments s = segments();
    fcl::BVHModel<fcl::OBBRSSd> bvh;
    std::vector<fcl::Vector3d> v(terrain.vertices.begin(), terrain.vertices.end());
    std::vector<fcl::Triangle> t;
    for (const Eigen::Vector3i& tri : terrain.triangles)
      t.emplace_back(static_cast<size_t>(tri[0]), static_cast<size_t>(tri[1]), static_cast<size_t>(tri[2]));
    bvh.beginModel();
    bvh.addSubModel(v, t);
    bvh.endModel();
    const fcl::Transform3d identity = fcl::Transform3d::Identity();
    size_t i = 0;
    auto run = [&] {
      benchmark::DoNotOptimize(shape_fcl_query(&bvh, identity, s.a[i], s.b[i], true));
      i = (i + 1) % s.a.size();
    };
    time_and_count(state, run);
  });
}

const bool shapes_registered = [] {
  register_shape("sphere", Shape::sphere({0.1, -0.2, 0.3}, 0.25));
  register_shape("box", Shape::box({0.2, 0.1, -0.1}, {0.4, 0.2, 0.6},
                                   Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix()));
  register_shape("capsule", Shape::capsule({-0.2, 0.1, 0.0}, {0.3, 0.2, 0.4}, 0.15));
  register_shape("cylinder", Shape::cylinder({0.0, 0.2, 0.1}, {1, -1, 2}, 0.2, 0.5));
  // No plane: FCL's capsule-halfspace distance crashes (GJK on an unbounded
  // support, FCL 0.7); varm's half-space query is one dot product.
  register_mesh();
  return true;
}();

}  // namespace
}  // namespace varm::bench
