// The 3D obstacle queries against FCL's distance (where FCL is exact: sphere
// and capsule pairs, point-box, point-cylinder), against an independent
// minimisation of the point distance along the segment (a convex function of
// the segment parameter: ternary search) where FCL's GJK is only ~1e-6
// accurate, and against their own properties: nearest points on the segment
// and on the shape at the reported distance, the sign inside, the penetration
// depth as the least separating translation, and away = the gradient.

#include "varm/geometry/shapes.hpp"

#include <cmath>
#include <functional>
#include <random>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d shapes_test_rotation(double angle, const Vector3d& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// One of each primitive, placed and turned off the axes.
std::vector<Shape> shapes_test_primitives() {
  return {Shape::sphere({0.1, -0.2, 0.3}, 0.25),
          Shape::box({0.2, 0.1, -0.1}, {0.4, 0.2, 0.6}, shapes_test_rotation(0.7, {1, 2, 3})),
          Shape::capsule({-0.2, 0.1, 0.0}, {0.3, 0.2, 0.4}, 0.15),
          Shape::cylinder({0.0, 0.2, 0.1}, {1, -1, 2}, 0.2, 0.5),
          Shape::cone({0.1, -0.1, 0.2}, {-1, 2, 1}, 0.25, 0.4),
          Shape::plane({0.2, -0.3, 1.0}, 0.1)};
}

// A point near the shape (on or about its centre; for a plane, on the plane).
Vector3d shapes_test_anchor(const Shape& s) {
  if (s.kind() == ShapeKind::Plane) return s.offset() * s.axis();
  return s.center();
}

// The shortest signed point distance along [a, b]: the signed distance to a
// convex set is convex, so a ternary search finds the minimum over t.
double shapes_test_min_along(const Shape& s, const Vector3d& a, const Vector3d& b) {
  auto f = [&](double t) { return point_proximity(s, a + t * (b - a)).distance; };
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (f(m1) < f(m2)) hi = m2; else lo = m1;
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

// FCL's geometry and pose for a primitive.
std::shared_ptr<fcl::CollisionGeometryd> shapes_test_fcl(const Shape& s, fcl::Transform3d& tf) {
  tf = fcl::Transform3d::Identity();
  switch (s.kind()) {
    case ShapeKind::Sphere:
      tf.translation() = s.center();
      return std::make_shared<fcl::Sphered>(s.radius());
    case ShapeKind::Box:
      tf.translation() = s.center();
      tf.linear() = s.rotation();
      return std::make_shared<fcl::Boxd>(2.0 * s.half_size());
    case ShapeKind::Capsule: {
      const Vector3d d = s.b() - s.a();
      tf.translation() = s.center();
      tf.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
      return std::make_shared<fcl::Capsuled>(s.radius(), d.norm());
    }
    case ShapeKind::Cylinder:
      tf.translation() = s.center();
      tf.linear() = s.rotation();
      return std::make_shared<fcl::Cylinderd>(s.radius(), 2.0 * s.half_size().z());
    case ShapeKind::Cone:
      tf.translation() = s.center();
      tf.linear() = s.rotation();
      return std::make_shared<fcl::Coned>(s.radius(), 2.0 * s.half_size().z());
    default:
      return nullptr;
  }
}

// FCL's distance from segment [a, b] (a capsule of radius 0) to a primitive.
double shapes_test_fcl_distance(const Shape& s, const Vector3d& a, const Vector3d& b, fcl::GJKSolverType solver) {
  fcl::Transform3d tf;
  const auto geom = shapes_test_fcl(s, tf);
  const Vector3d d = b - a;
  fcl::Transform3d stf = fcl::Transform3d::Identity();
  stf.translation() = 0.5 * (a + b);
  stf.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), d).toRotationMatrix();
  const fcl::Capsuled seg(0.0, d.norm());
  fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-12, solver);
  fcl::DistanceResultd result;
  fcl::distance(&seg, stf, geom.get(), tf, request, result);
  return result.min_distance;
}

// FCL's distance from point p (a sphere of radius 0) to a primitive.
double shapes_test_fcl_point(const Shape& s, const Vector3d& p) {
  fcl::Transform3d tf;
  const auto geom = shapes_test_fcl(s, tf);
  fcl::Transform3d ptf = fcl::Transform3d::Identity();
  ptf.translation() = p;
  const fcl::Sphered point(0.0);
  fcl::DistanceRequestd request(true, false);
  fcl::DistanceResultd result;
  fcl::distance(&point, ptf, geom.get(), tf, request, result);
  return result.min_distance;
}

struct ShapesTestSegments {
  std::mt19937 rng{1234};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  Vector3d random_vec() { return {u(rng), u(rng), u(rng)}; }
  // Segments about the shape: long, short and degenerate (a point).
  std::pair<Vector3d, Vector3d> next(const Shape& s, int i) {
    const Vector3d a = shapes_test_anchor(s) + 0.7 * random_vec();
    const double len = i % 7 == 0 ? 0.0 : (i % 3 == 0 ? 0.05 : 0.8);
    return {a, a + len * random_vec()};
  }
};

void shapes_test_expect_consistent(const Shape& s, const Vector3d& a, const Vector3d& b, const ShapeProximity& r) {
  // on_segment lies on [a, b].
  const Vector3d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((r.on_segment - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  EXPECT_LT((a + t * d - r.on_segment).norm(), 1e-12);
  EXPECT_NEAR(r.away.norm(), 1.0, 1e-12);
  if (r.distance > 0) {
    // on_shape lies on the boundary, at the distance reported, along away.
    EXPECT_LT(std::abs(point_proximity(s, r.on_shape).distance), 1e-9);
    EXPECT_NEAR((r.on_segment - r.on_shape).norm(), r.distance, 1e-12);
    EXPECT_LT((r.on_shape + r.distance * r.away - r.on_segment).norm(), 1e-9);
  } else if (r.depth_known) {
    EXPECT_LT((r.on_segment - r.distance * r.away - r.on_shape).norm(), 1e-9);
  } else {
    EXPECT_EQ(r.distance, 0.0);
  }
}

TEST(Shapes, SegmentDistanceAgreesWithFclWhereFclIsExact) {
  ShapesTestSegments gen;
  int compared = 0;
  for (const Shape& s : shapes_test_primitives()) {
    if (s.kind() != ShapeKind::Sphere && s.kind() != ShapeKind::Capsule) continue;
    for (int i = 0; i < 400; ++i) {
      auto [a, b] = gen.next(s, i);
      if (a == b) b = a + Vector3d(1e-3, 0, 0);
      const ShapeProximity r = segment_proximity(s, a, b);
      shapes_test_expect_consistent(s, a, b, r);
      if (r.distance <= 0) continue;  // FCL's distance is -1 when they overlap
      EXPECT_NEAR(r.distance, shapes_test_fcl_distance(s, a, b, fcl::GST_LIBCCD), 1e-9) << to_string(s.kind()) << " " << i;
      ++compared;
    }
  }
  EXPECT_GT(compared, 300);
}

TEST(Shapes, SegmentDistanceAgreesWithFclGjkAndWithTheMinimumAlongTheSegment) {
  ShapesTestSegments gen;
  int apart = 0, overlapping = 0;
  for (const Shape& s : shapes_test_primitives()) {
    for (int i = 0; i < 400; ++i) {
      const auto [a, b] = gen.next(s, i);
      const ShapeProximity r = segment_proximity(s, a, b);
      shapes_test_expect_consistent(s, a, b, r);
      const double reference = shapes_test_min_along(s, a, b);
      if (reference > 0) {
        ++apart;
        EXPECT_NEAR(r.distance, reference, 1e-9) << to_string(s.kind()) << " " << i;
        // FCL's GJK (boxes, cylinders) is accurate to about its tolerance only.
        if (s.kind() != ShapeKind::Plane && a != b) {
          EXPECT_NEAR(r.distance, shapes_test_fcl_distance(s, a, b, fcl::GST_LIBCCD), 2e-6) << to_string(s.kind()) << " " << i;
        }
      } else {
        ++overlapping;
        EXPECT_LE(r.distance, 1e-12) << to_string(s.kind()) << " " << i;
        // Depth is at least the deepest point's depth.
        if (r.depth_known) {
          EXPECT_LE(r.distance, reference + 1e-12);
        }
      }
    }
  }
  EXPECT_GT(apart, 500);
  EXPECT_GT(overlapping, 200);
}

TEST(Shapes, PenetrationDepthIsTheLeastSeparatingTranslation) {
  ShapesTestSegments gen;
  int checked = 0;
  for (const Shape& s : shapes_test_primitives()) {
    for (int i = 0; i < 300; ++i) {
      const auto [a, b] = gen.next(s, i);
      const ShapeProximity r = segment_proximity(s, a, b);
      if (r.distance >= -1e-6) continue;
      if (s.kind() == ShapeKind::Cylinder || s.kind() == ShapeKind::Cone) {
        EXPECT_FALSE(r.depth_known);
        continue;
      }
      ASSERT_TRUE(r.depth_known) << to_string(s.kind());
      ++checked;
      const double depth = -r.distance;
      // Moving by the depth along away separates (to touching) ...
      const Vector3d out = (depth + 1e-7) * r.away;
      EXPECT_GT(segment_proximity(s, a + out, b + out).distance, 0.0) << to_string(s.kind()) << " " << i;
      EXPECT_NEAR(segment_proximity(s, a + depth * r.away, b + depth * r.away).distance, 0.0, 1e-9);
      // ... and no shorter move in any direction does.
      for (int k = 0; k < 20; ++k) {
        const Vector3d dir = gen.random_vec().normalized();
        const Vector3d m = (1.0 - 1e-6) * depth * dir;
        EXPECT_LE(segment_proximity(s, a + m, b + m).distance, 1e-12) << to_string(s.kind()) << " " << i;
      }
    }
  }
  EXPECT_GT(checked, 100);
}

// A segment through a turned box whose nearest point falls on a face break:
// the rounded coordinate there lay 1e-17 outside the face and the overlap
// read as a touch (distance +3e-17 instead of minus the depth).
TEST(Shapes, ASegmentThroughABoxOverlapsItWhereverItsPiecesBreak) {
  const Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const Shape box = Shape::box({0.2, 0.1, -0.1}, {0.4, 0.2, 0.6}, R);
  const Vector3d a(0.70943966305535611, 0.0117755716959278, -0.23706388120885913);
  const Vector3d b(-0.41275113447958905, 0.16544155824432993, 0.47120194720381381);
  const ShapeProximity s = segment_proximity(box, a, b);
  EXPECT_LT(s.distance, -0.1);
  // The segment's midpoint of its inside part is inside: some point is at least that deep.
  double deepest = 0;
  for (int k = 0; k <= 1000; ++k) deepest = std::min(deepest, point_proximity(box, a + (b - a) * (k / 1000.0)).distance);
  EXPECT_LE(s.distance, deepest + 1e-12);
}

TEST(Shapes, PointDistanceAgreesWithFclAndIsSignedInside) {
  ShapesTestSegments gen;
  int inside = 0;
  for (const Shape& s : shapes_test_primitives()) {
    for (int i = 0; i < 300; ++i) {
      const Vector3d p = shapes_test_anchor(s) + 0.6 * gen.random_vec();
      const ShapeProximity r = point_proximity(s, p);
      EXPECT_EQ(r.on_segment, p);
      EXPECT_NEAR(r.away.norm(), 1.0, 1e-12);
      EXPECT_LT(std::abs(point_proximity(s, r.on_shape).distance), 1e-9);
      EXPECT_NEAR((p - r.on_shape).norm(), std::abs(r.distance), 1e-12);
      EXPECT_LT((r.on_shape + r.distance * r.away - p).norm(), 1e-9);
      if (r.distance > 0 && s.kind() == ShapeKind::Cone) {
        // FCL's GJK on a cone converges from above, to about 1e-5 only.
        const double fcl = shapes_test_fcl_point(s, p);
        EXPECT_LE(r.distance, fcl + 1e-9);
        EXPECT_GE(r.distance, fcl - 1e-4);
      } else if (r.distance > 0 && s.kind() != ShapeKind::Plane) {
        EXPECT_NEAR(r.distance, shapes_test_fcl_point(s, p), 1e-9) << to_string(s.kind());
      }
      if (r.distance < 0) {
        ++inside;
        // No boundary point is nearer than the depth: samples of the segment
        // from p outwards along any direction stay inside until the depth.
        for (int k = 0; k < 10; ++k) {
          const Vector3d dir = gen.random_vec().normalized();
          EXPECT_LE(point_proximity(s, p + (1.0 - 1e-9) * (-r.distance) * dir).distance, 1e-12);
        }
      }
    }
  }
  EXPECT_GT(inside, 100);
}

TEST(Shapes, AwayIsTheGradientOfThePointDistance) {
  ShapesTestSegments gen;
  int checked = 0;
  for (const Shape& s : shapes_test_primitives()) {
    for (int i = 0; i < 200; ++i) {
      const Vector3d p = shapes_test_anchor(s) + 0.6 * gen.random_vec();
      const ShapeProximity r = point_proximity(s, p);
      const double h = 1e-6;
      Vector3d g;
      for (int k = 0; k < 3; ++k)
        g[k] = (point_proximity(s, p + h * Vector3d::Unit(k)).distance -
                point_proximity(s, p - h * Vector3d::Unit(k)).distance) / (2 * h);
      // Skip the ridges of the inside distance (equidistant from two faces),
      // where it has no gradient: the one-sided slopes differ there.
      if (std::abs(g.norm() - 1.0) > 1e-4) continue;
      ++checked;
      EXPECT_LT((g - r.away).norm(), 1e-5) << to_string(s.kind()) << " " << i;
    }
  }
  EXPECT_GT(checked, 800);
}

TEST(Shapes, CutoffReturnsExactBelowItAndAtLeastItAbove) {
  ShapesTestSegments gen;
  for (const Shape& s : shapes_test_primitives()) {
    for (int i = 0; i < 200; ++i) {
      const auto [a, b] = gen.next(s, i);
      const double cutoff = 0.3 * (gen.u(gen.rng) + 1.0);
      const ShapeProximity full = segment_proximity(s, a, b);
      const ShapeProximity cut = segment_proximity(s, a, b, cutoff);
      if (full.distance < cutoff) {
        EXPECT_EQ(cut.distance, full.distance) << to_string(s.kind());
      } else {
        EXPECT_GE(cut.distance, cutoff) << to_string(s.kind());
      }
    }
  }
}

TEST(Shapes, SegmentsAlongFacesEdgesAndAxes) {
  // Degenerate placements: parallel to a box face, along a cylinder's axis,
  // parallel to a capsule, in the plane.
  const Shape box = Shape::box({0, 0, 0}, {2, 2, 2});
  ShapeProximity r = segment_proximity(box, {-3, 0.5, 1.5}, {3, 0.5, 1.5});
  EXPECT_NEAR(r.distance, 0.5, 1e-15);
  EXPECT_LT((r.away - Vector3d::UnitZ()).norm(), 1e-15);
  r = segment_proximity(box, {2, 2, 0}, {3, 3, 0});
  EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-15);
  r = segment_proximity(box, {-3, 0, 0}, {3, 0, 0});  // through the centre: depth 1 sideways
  EXPECT_NEAR(r.distance, -1.0, 1e-15);
  const Shape cyl = Shape::cylinder({0, 0, 0}, {0, 0, 1}, 0.5, 2.0);
  r = segment_proximity(cyl, {0, 0, 1.5}, {0, 0, 3});
  EXPECT_NEAR(r.distance, 0.5, 1e-12);
  r = segment_proximity(cyl, {1, 0, -3}, {1, 0, 3});
  EXPECT_NEAR(r.distance, 0.5, 1e-12);
  r = segment_proximity(cyl, {1, 1, 1.5}, {2, 2, 1.5});  // off the rim
  EXPECT_NEAR(r.distance, std::hypot(std::sqrt(2.0) - 0.5, 0.5), 1e-12);
  const Shape cap = Shape::capsule({0, 0, 0}, {0, 0, 1}, 0.1);
  r = segment_proximity(cap, {0.3, 0, -0.5}, {0.3, 0, 1.5});
  EXPECT_NEAR(r.distance, 0.2, 1e-15);
  r = segment_proximity(cap, {-1, 0, 0.5}, {1, 0, 0.5});  // crossing the axis: depth = radius
  EXPECT_NEAR(r.distance, -0.1, 1e-15);
  EXPECT_NEAR(std::abs(r.away.y()), 1.0, 1e-15);
  const Shape ground = Shape::plane({0, 0, 2}, 0.0);
  r = segment_proximity(ground, {0, 0, 0.3}, {1, 0, -0.2});
  EXPECT_NEAR(r.distance, -0.2, 1e-15);
  EXPECT_EQ(r.away, Vector3d::UnitZ());
}

TEST(Shapes, NearlyParallelSegmentsAgainstCapsulesAndCylinders) {
  // Links running alongside a pole: angles from 1e-12 to 1e-3 rad.
  const Shape cap = Shape::capsule({0, 0, 0}, {0, 0, 1}, 0.05);
  const Shape cyl = Shape::cylinder({0, 0, 0.5}, {0, 0, 1}, 0.05, 1.0);
  int checked = 0;
  for (double angle : {1e-12, 1e-9, 1e-6, 1e-3})
    for (double offset : {-0.6, 0.2, 0.9})
      for (double gap : {0.1, 0.3}) {
        const Vector3d a(gap, 0.01, offset);
        const Vector3d b = a + Vector3d(std::sin(angle), 0.0, std::cos(angle)) * 0.8;
        for (const Shape* s : {&cap, &cyl}) {
          const ShapeProximity r = segment_proximity(*s, a, b);
          shapes_test_expect_consistent(*s, a, b, r);
          EXPECT_NEAR(r.distance, shapes_test_min_along(*s, a, b), 1e-12) << to_string(s->kind()) << " " << angle;
          ++checked;
        }
      }
  EXPECT_EQ(checked, 48);
}

// A closed cube mesh of edge `size` about `center` (12 triangles, outward).
TriangleMesh shapes_test_cube(const Vector3d& center, double size) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(center + 0.5 * size * Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

TEST(Shapes, CubeMeshAgreesWithTheBox) {
  const Vector3d c(0.1, 0.2, 0.3);
  const Shape mesh = Shape::mesh(shapes_test_cube(c, 0.5));
  const Shape box = Shape::box(c, Vector3d::Constant(0.5));
  EXPECT_EQ(mesh.triangles().triangles.size(), 12u);
  EXPECT_LT((mesh.bounds().min() - box.bounds().min()).norm(), 1e-15);
  ShapesTestSegments gen;
  int apart = 0, touching = 0;
  for (int i = 0; i < 300; ++i) {
    const Vector3d p = c + 0.8 * gen.random_vec();
    const ShapeProximity pb = point_proximity(box, p), pm = point_proximity(mesh, p);
    // A mesh is a surface: outside, its distance is the box's; inside, |depth|.
    EXPECT_NEAR(pm.distance, std::abs(pb.distance), 1e-9);
    const auto [a, b] = gen.next(box, i);
    const ShapeProximity sb = segment_proximity(box, a, b), sm = segment_proximity(mesh, a, b);
    EXPECT_GE(sm.distance, 0.0);
    if (sb.distance > 1e-6) {
      ++apart;
      EXPECT_NEAR(sm.distance, sb.distance, 2e-6);  // FCL's GJK for the segment-triangle pairs
      EXPECT_NEAR((sm.on_segment - sm.on_shape).norm(), sm.distance, 1e-12);
      EXPECT_LT(std::abs(point_proximity(box, sm.on_shape).distance), 1e-9);
    } else if (sb.distance < 0 && pb.distance > 0 && point_proximity(box, b).distance > 0) {
      // Both end-points outside and the segment through the box: it crosses the surface.
      ++touching;
      EXPECT_EQ(sm.distance, 0.0);
      EXPECT_FALSE(sm.depth_known);
    }
  }
  EXPECT_GT(apart, 100);
}

// A bumpy height field of 2 n^2 triangles over [-1, 1]^2.
TriangleMesh shapes_test_terrain(int n) {
  TriangleMesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -1.0 + 2.0 * i / n, y = -1.0 + 2.0 * j / n;
      m.vertices.emplace_back(x, y, 0.1 * std::sin(3 * x) * std::cos(4 * y));
    }
  auto id = [n](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return m;
}

TEST(Shapes, MeshDistanceAgreesWithFclsBvhQuery) {
  const TriangleMesh terrain = shapes_test_terrain(30);
  const Shape mesh = Shape::mesh(terrain);
  fcl::BVHModel<fcl::OBBRSSd> bvh;
  std::vector<fcl::Vector3d> v(terrain.vertices.begin(), terrain.vertices.end());
  std::vector<fcl::Triangle> t;
  for (const Eigen::Vector3i& tri : terrain.triangles)
    t.emplace_back(static_cast<size_t>(tri[0]), static_cast<size_t>(tri[1]), static_cast<size_t>(tri[2]));
  bvh.beginModel();
  bvh.addSubModel(v, t);
  bvh.endModel();
  ShapesTestSegments gen;
  int apart = 0, crossing = 0;
  for (int i = 0; i < 300; ++i) {
    const Vector3d a = Vector3d(0, 0, 0.1) + 0.8 * gen.random_vec();
    const Vector3d b = a + 0.4 * gen.random_vec();
    const ShapeProximity r = segment_proximity(mesh, a, b);
    shapes_test_expect_consistent(mesh, a, b, r);
    fcl::Transform3d stf = fcl::Transform3d::Identity();
    stf.translation() = 0.5 * (a + b);
    stf.linear() = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), b - a).toRotationMatrix();
    const fcl::Capsuled seg(0.0, (b - a).norm());
    fcl::DistanceResultd result;
    fcl::distance(&bvh, fcl::Transform3d::Identity(), &seg, stf, fcl::DistanceRequestd(), result);
    if (result.min_distance > 1e-6) {
      ++apart;
      EXPECT_NEAR(r.distance, result.min_distance, 2e-6) << i;
      const ShapeProximity cut = segment_proximity(mesh, a, b, 0.5 * r.distance);
      EXPECT_GE(cut.distance, 0.5 * r.distance);
    } else if (result.min_distance <= 0) {
      ++crossing;
      EXPECT_EQ(r.distance, 0.0) << i;
      EXPECT_FALSE(r.depth_known);
    }
  }
  EXPECT_GT(apart, 100);
  EXPECT_GT(crossing, 20);
}

TEST(Shapes, QueriesAllocateNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable in this build";
  const std::vector<Shape> shapes = shapes_test_primitives();
  const Shape mesh = Shape::mesh(shapes_test_cube({0, 0, 0}, 0.5));
  ShapesTestSegments gen;
  std::vector<std::pair<Vector3d, Vector3d>> segs;
  for (int i = 0; i < 50; ++i) segs.push_back(gen.next(shapes[0], i));
  double sum = 0.0;
  size_t count = 0;
  {
    test::AllocationCounter counter;
    for (const Shape& s : shapes)
      for (const auto& [a, b] : segs) {
        sum += segment_proximity(s, a, b).distance + segment_proximity(s, a, b, 0.1).distance;
        sum += point_proximity(s, a).distance;
      }
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
  {
    test::AllocationCounter counter;
    for (const auto& [a, b] : segs)
      sum += segment_proximity(mesh, a, b).distance + segment_proximity(mesh, a, b, 0.05).distance +
             point_proximity(mesh, a).distance;
    count = counter.count();
  }
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

// The cone's point distance against its surface sampled densely (base disc
// and lateral surface): FCL's GJK is not exact on cones. Outside, no sample
// is nearer than the distance, and the nearest sample is within the grid's
// spacing of it; inside, every sample is at least the depth away.
TEST(Shapes, ConeDistanceAgreesWithItsSampledSurface) {
  const Shape cone = Shape::cone({0.1, -0.1, 0.2}, {-1, 2, 1}, 0.25, 0.4);
  const Vector3d ax = cone.axis(), x = cone.rotation().col(0), y = cone.rotation().col(1);
  const double h = cone.half_size().z(), r = cone.radius();
  Points3d surface;
  const int n = 300;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j < n; ++j) {
      const double f = static_cast<double>(i) / n, phi = 2 * M_PI * j / n;
      const Vector3d around = std::cos(phi) * x + std::sin(phi) * y;
      surface.push_back(cone.center() - h * ax + f * r * around);                           // base disc
      surface.push_back(cone.center() + (-h + 2 * h * f) * ax + (1 - f) * r * around);      // lateral
    }
  const double spacing = 2 * M_PI * r / n + 2 * std::hypot(2 * h, r) / n;
  ShapesTestSegments gen;
  int outside = 0, inside = 0;
  for (int k = 0; k < 200; ++k) {
    const Vector3d p = cone.center() + 0.3 * gen.random_vec();
    const double d = point_proximity(cone, p).distance;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vector3d& q : surface) nearest = std::min(nearest, (q - p).norm());
    EXPECT_LE(std::abs(d), nearest + 1e-12) << k;
    EXPECT_GE(std::abs(d), nearest - spacing) << k;
    ++(d > 0 ? outside : inside);
  }
  EXPECT_GT(outside, 50);
  EXPECT_GT(inside, 5);
}

TEST(Shapes, BoundsContainTheShape) {
  ShapesTestSegments gen;
  std::vector<Shape> shapes = shapes_test_primitives();
  shapes.pop_back();  // the plane: unbounded
  shapes.push_back(Shape::mesh(shapes_test_cube({1, 2, 3}, 0.3)));
  const Shapes scene(shapes);
  ASSERT_EQ(scene.size(), 6);
  for (int i = 0; i < scene.size(); ++i) {
    const Eigen::AlignedBox3d box = scene.box(i);
    EXPECT_TRUE(scene.bounds().contains(box));
    for (int k = 0; k < 2000; ++k) {
      const Vector3d p = box.center() + 0.6 * box.sizes().cwiseProduct(gen.random_vec());
      if (point_proximity(scene[i], p).distance <= 0 && scene[i].kind() != ShapeKind::Mesh) {
        EXPECT_TRUE(box.contains(p)) << to_string(scene[i].kind());
      }
    }
    // The box is tight: its faces touch the shape (within the box's own extent).
    const ShapeProximity r = segment_proximity(scene[i], box.min(), Vector3d(box.max().x(), box.min().y(), box.min().z()));
    EXPECT_GE(r.distance, -1e-12);
  }
  EXPECT_EQ(Shapes::name(0), "obstacles[1]");
  const Shape ground = Shape::plane({0, 0, 1}, 0.0);
  EXPECT_EQ(ground.bounds().max().z(), 0.0);
  EXPECT_TRUE(std::isinf(ground.bounds().min().z()));
  EXPECT_TRUE(Shapes({ground}).bounds().isEmpty());
}

void shapes_test_expect_error(const std::function<void()>& make, const std::string& field) {
  try {
    make();
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(Shapes, FactoriesRefuseBadInputNamingTheField) {
  const double nan = std::nan("");
  shapes_test_expect_error([] { Shape::sphere({0, 0, 0}, 0.0); }, "sphere.radius");
  shapes_test_expect_error([&] { Shape::sphere({nan, 0, 0}, 1.0); }, "sphere.center");
  shapes_test_expect_error([] { Shape::sphere({2e6, 0, 0}, 1.0); }, "sphere.center");
  shapes_test_expect_error([] { Shape::box({0, 0, 0}, {1, 0, 1}); }, "box.size");
  shapes_test_expect_error([] { Shape::box({0, 0, 0}, {1, 1, 1}, 2.0 * Matrix3d::Identity()); }, "box.rotation");
  shapes_test_expect_error([] { Shape::box({0, 0, 0}, {1, 1, 1}, -Matrix3d::Identity()); }, "box.rotation");
  shapes_test_expect_error([] { Shape::capsule({0, 0, 0}, {1, 0, 0}, -1.0); }, "capsule.radius");
  shapes_test_expect_error([&] { Shape::capsule({0, 0, 0}, {1, nan, 0}, 1.0); }, "capsule.b");
  shapes_test_expect_error([] { Shape::cylinder({0, 0, 0}, {0, 0, 0}, 1.0, 1.0); }, "cylinder.axis");
  shapes_test_expect_error([] { Shape::cylinder({0, 0, 0}, {0, 0, 1}, 1.0, 0.0); }, "cylinder.length");
  shapes_test_expect_error([] { Shape::plane({0, 0, 0}, 1.0); }, "plane.normal");
  shapes_test_expect_error([] { Shape::plane({0, 0, 1}, std::numeric_limits<double>::infinity()); }, "plane.offset");
  shapes_test_expect_error([] { Shape::mesh(TriangleMesh{}); }, "mesh.triangles");
  TriangleMesh bad = shapes_test_cube({0, 0, 0}, 1.0);
  bad.triangles[3] = Eigen::Vector3i(0, 1, 8);
  shapes_test_expect_error([&] { Shape::mesh(bad); }, "mesh.triangles[4]");
  TriangleMesh many;
  many.vertices = {Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()};
  many.triangles.assign(kMaxMeshTriangles + 1, Eigen::Vector3i(0, 1, 2));
  shapes_test_expect_error([&] { Shape::mesh(many); }, "mesh.triangles");
  TriangleMesh flat;
  flat.vertices = {Vector3d::Zero(), Vector3d::UnitX(), Vector3d(2, 0, 0)};
  flat.triangles = {Eigen::Vector3i(0, 1, 2)};
  shapes_test_expect_error([&] { Shape::mesh(flat); }, "mesh.triangles");
  // A plane's normal is normalised with its offset: 2z <= 1 is z <= 0.5.
  const Shape p = Shape::plane({0, 0, 2}, 1.0);
  EXPECT_DOUBLE_EQ(p.offset(), 0.5);
  EXPECT_EQ(std::string(to_string(ShapeKind::Cylinder)), "cylinder");
}

}  // namespace
}  // namespace varm
