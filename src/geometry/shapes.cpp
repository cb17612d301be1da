#include "varm/geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include "varm/error.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/input_limits.hpp"

namespace varm {

/// The triangles, their unit normals and FCL's bounding-volume hierarchy.
struct MeshModel {
  TriangleMesh mesh;
  Points3d normals;
  Eigen::AlignedBox3d bounds;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  ///< of the vertices (reference_point)
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
};

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kShapeInf = std::numeric_limits<double>::infinity();

std::string shp_format_vec3(const Vector3d& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}

void shp_check_point3(const Vector3d& v, const std::string& field) {
  if (!v.allFinite()) throw InputError(field, "finite numbers", shp_format_vec3(v));
  if (v.cwiseAbs().maxCoeff() > kMaxCoordinate) throw InputError(field, std::string("coordinates ") + kCoordinateRangeText, shp_format_vec3(v));
}

void shp_check_length(double x, const std::string& field, const char* what) {
  if (!std::isfinite(x) || !(x > 0)) throw InputError(field, what, format_number(x));
  if (x > kMaxCoordinate) throw InputError(field, std::string("a length ") + kCoordinateRangeText, format_number(x));
}

Vector3d shp_unit_axis(const Vector3d& v, const std::string& field) {
  shp_check_point3(v, field);
  const double n = v.norm();
  if (!(n > 1e-12 * std::max(1.0, v.cwiseAbs().maxCoeff()))) throw InputError(field, "a non-zero vector", shp_format_vec3(v));
  return v / n;
}

// Any unit vector shp_perpendicular to unit-length or zero `u` (UnitZ's shp_perpendicular when zero).
Vector3d shp_perpendicular(const Vector3d& u) {
  const Vector3d c = std::abs(u.x()) < 0.6 ? Vector3d::UnitX() : Vector3d::UnitY();
  const Vector3d p = u.cross(c);
  const double n = p.norm();
  return n > 0 ? Vector3d(p / n) : Vector3d::UnitX();
}

// Closest point parameter of p on [a, a + d] (d may be zero).
double shp_segment_param(const Vector3d& p, const Vector3d& a, const Vector3d& d) {
  const double dd = d.squaredNorm();
  if (!(dd > 0)) return 0.0;
  return std::clamp((p - a).dot(d) / dd, 0.0, 1.0);
}

// Closest points of [p1, p1 + d1] and [p2, p2 + d2] (Ericson, Real-Time
// Collision Detection, 5.1.9), parameters s and t.
void shp_closest_segment_segment(const Vector3d& p1, const Vector3d& d1, const Vector3d& p2, const Vector3d& d2,
                             double& s, double& t) {
  const Vector3d r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  if (!(a > 0) && !(e > 0)) {
    s = t = 0.0;
    return;
  }
  if (!(a > 0)) {
    s = 0.0;
    t = std::clamp(f / e, 0.0, 1.0);
    return;
  }
  const double c = d1.dot(r);
  if (!(e > 0)) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
    return;
  }
  const double b = d1.dot(d2), denom = a * e - b * b;
  // Parallel (denom ~ 0): any s; take 0 and let t follow.
  s = denom > 1e-14 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
  t = (b * s + f) / e;
  if (t < 0.0) {
    t = 0.0;
    s = std::clamp(-c / a, 0.0, 1.0);
  } else if (t > 1.0) {
    t = 1.0;
    s = std::clamp((b - c) / a, 0.0, 1.0);
  }
}

// Fills a result from a point q of the segment (or the query point) at
// signed distance `dist` from a ball-like shape whose nearest core point is
// `core` (sphere centre, capsule axis point) and radius r; `fallback` is the
// away direction when q lies on the core.
ShapeProximity shp_ball_result(const Vector3d& q, const Vector3d& core, double r, const Vector3d& fallback) {
  ShapeProximity out;
  const Vector3d v = q - core;
  const double n = v.norm();
  out.away = n > 0 ? Vector3d(v / n) : fallback;
  out.distance = n - r;
  out.on_segment = q;
  out.on_shape = core + r * out.away;
  return out;
}

// Point against box: local coordinates l, half sizes h (box frame).
ShapeProximity shp_point_box(const Shape& box, const Vector3d& p) {
  const Matrix3d& R = box.rotation();
  const Vector3d& h = box.half_size();
  const Vector3d l = R.transpose() * (p - box.center());
  ShapeProximity out;
  out.on_segment = p;
  const Vector3d c = l.cwiseMax(-h).cwiseMin(h);
  const Vector3d v = l - c;
  const double n = v.norm();
  if (n > 0) {
    out.distance = n;
    out.on_shape = box.center() + R * c;
    out.away = R * (v / n);
    return out;
  }
  // Inside or on the boundary: the nearest face.
  int best = 0;
  double depth = kShapeInf;
  for (int i = 0; i < 3; ++i) {
    const double d = h[i] - std::abs(l[i]);
    if (d < depth) depth = d, best = i;
  }
  const double sign = l[best] < 0 ? -1.0 : 1.0;
  Vector3d f = l;
  f[best] = sign * h[best];
  out.distance = -depth;
  out.on_shape = box.center() + R * f;
  out.away = sign * R.col(best);
  return out;
}

ShapeProximity shp_point_cylinder(const Shape& cyl, const Vector3d& p) {
  const Vector3d& ax = cyl.axis();
  const double r = cyl.radius(), hl = cyl.half_size().z();
  const Vector3d w = p - cyl.center();
  const double s = ax.dot(w);
  const Vector3d rho = w - s * ax;
  const double rn = rho.norm();
  const Vector3d u = rn > 0 ? Vector3d(rho / rn) : shp_perpendicular(ax);
  const double dr = rn - r, da = std::abs(s) - hl;
  const double sign = s < 0 ? -1.0 : 1.0;
  ShapeProximity out;
  out.on_segment = p;
  if (dr > 0 || da > 0) {
    out.on_shape = cyl.center() + std::clamp(s, -hl, hl) * ax + std::min(rn, r) * u;
    const Vector3d v = p - out.on_shape;
    const double n = v.norm();
    out.distance = n;
    out.away = n > 0 ? Vector3d(v / n) : (da > 0 ? Vector3d(sign * ax) : u);
    return out;
  }
  if (-dr < -da) {  // nearer the lateral surface
    out.distance = dr;
    out.on_shape = cyl.center() + s * ax + r * u;
    out.away = u;
  } else {  // nearer a cap
    out.distance = da;
    out.on_shape = cyl.center() + sign * hl * ax + rho;
    out.away = sign * ax;
  }
  return out;
}

// Nearest point of segment [p0, p1] to q in a plane (2D).
Eigen::Vector2d shp_closest_2d(const Eigen::Vector2d& q, const Eigen::Vector2d& p0, const Eigen::Vector2d& p1) {
  const Eigen::Vector2d d = p1 - p0;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((q - p0).dot(d) / l2, 0.0, 1.0) : 0.0;
  return p0 + t * d;
}

// A cone in the half-plane of p and the axis: (rho, s), rho >= 0 the distance
// from the axis, s along it. Its section is the triangle (0, -h), (r, -h),
// (0, h) mirrored: outside, the distance is to the nearest of the base edge
// and the lateral edge; inside (a convex section), the depth is the least
// distance to the lines of the base and of the lateral edge.
ShapeProximity shp_point_cone(const Shape& cone, const Vector3d& p) {
  const Vector3d& ax = cone.axis();
  const double r = cone.radius(), h = cone.half_size().z();
  const Vector3d w = p - cone.center();
  const double s = ax.dot(w);
  const Vector3d rho = w - s * ax;
  const double rn = rho.norm();
  const Vector3d u = rn > 0 ? Vector3d(rho / rn) : shp_perpendicular(ax);
  const Eigen::Vector2d q(rn, s), base0(0.0, -h), base1(r, -h), apex(0.0, h);
  // Outward unit normal of the lateral edge (from (r, -h) to (0, h)).
  const Eigen::Vector2d n = Eigen::Vector2d(2.0 * h, r).normalized();
  const double lateral = (q - base1).dot(n);  // > 0 beyond the lateral line
  const double below = -h - s;                // > 0 below the base
  ShapeProximity out;
  out.on_segment = p;
  auto to3 = [&](const Eigen::Vector2d& v) { return Vector3d(cone.center() + v.y() * ax + v.x() * u); };
  if (lateral > 0 || below > 0) {
    const Eigen::Vector2d cb = shp_closest_2d(q, base0, base1), cl = shp_closest_2d(q, base1, apex);
    const Eigen::Vector2d c = (q - cb).squaredNorm() <= (q - cl).squaredNorm() ? cb : cl;
    const Eigen::Vector2d v = q - c;
    const double vn = v.norm();
    out.distance = vn;
    out.on_shape = to3(c);
    const Eigen::Vector2d dir = vn > 0 ? Eigen::Vector2d(v / vn) : (below > 0 ? Eigen::Vector2d(0.0, -1.0) : n);
    out.away = dir.x() * u + dir.y() * ax;
    return out;
  }
  if (-below <= -lateral) {  // nearer the base
    out.distance = below;
    out.on_shape = to3({rn, -h});
    out.away = -ax;
  } else {  // nearer the lateral surface
    out.distance = lateral;
    out.on_shape = to3(q - lateral * n);
    out.away = n.x() * u + n.y() * ax;
  }
  return out;
}

ShapeProximity shp_point_plane(const Shape& plane, const Vector3d& p) {
  ShapeProximity out;
  out.distance = plane.axis().dot(p) - plane.offset();
  out.on_segment = p;
  out.on_shape = p - out.distance * plane.axis();
  out.away = plane.axis();
  return out;
}

// Closest point of triangle (a, b, c) to p (Ericson, 5.1.5: by Voronoi regions).
Vector3d shp_closest_on_triangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Closest points of segment [p, q] and triangle (a, b, c), exact: where the
// segment crosses the triangle's plane inside it, that point; otherwise the
// nearest of the end-points against the triangle and the segment against its edges.
void shp_segment_triangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b,
                          const Vector3d& c, Vector3d& on_seg, Vector3d& on_tri) {
  const Vector3d n = (b - a).cross(c - a);
  const double hp = n.dot(p - a), hq = n.dot(q - a);
  if ((hp < 0 && hq > 0) || (hp > 0 && hq < 0)) {
    const Vector3d x = p + (hp / (hp - hq)) * (q - p);
    const Vector3d y = shp_closest_on_triangle(x, a, b, c);
    if ((x - y).squaredNorm() <= 1e-30 * std::max(1.0, x.squaredNorm())) {
      on_seg = on_tri = x;  // crossing (to rounding): distance exactly 0
      return;
    }
  }
  on_seg = p;
  on_tri = shp_closest_on_triangle(p, a, b, c);
  double best = (on_seg - on_tri).squaredNorm();
  const Vector3d tq = shp_closest_on_triangle(q, a, b, c);
  if ((q - tq).squaredNorm() < best) on_seg = q, on_tri = tq, best = (q - tq).squaredNorm();
  const Vector3d* v[3] = {&a, &b, &c};
  for (int e = 0; e < 3; ++e) {
    const Vector3d& e0 = *v[e];
    const Vector3d d = *v[(e + 1) % 3] - e0;
    double s = 0.0, t = 0.0;
    shp_closest_segment_segment(p, q - p, e0, d, s, t);
    const Vector3d x = p + s * (q - p), y = e0 + t * d;
    if ((x - y).squaredNorm() < best) on_seg = x, on_tri = y, best = (x - y).squaredNorm();
  }
}

// A segment (or a = b: a point) against a mesh, by best-first descent of
// FCL's bounding-volume hierarchy: each node's RSS (rectangle swept sphere)
// distance to the segment (itself an RSS: a rectangle of width 0, radius 0)
// is a lower bound, nodes no nearer than the best triangle so far (or than
// `cutoff`) are skipped, and leaves are measured exactly
// (shp_segment_triangle). Allocates nothing (FCL's own fcl::distance
// allocates in every call and is accurate only to its GJK tolerance).
constexpr int kShapeBvhStack = 128;

ShapeProximity shp_mesh_query_built(const Shape& shape, const Vector3d& a, const Vector3d& b, double cutoff) {
  const MeshModel& m = *shape.mesh_model();
  ShapeProximity out;
  out.on_segment = out.on_shape = a;
  // Bounding-box gap: a lower bound of the distance.
  const Vector3d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  const Vector3d gap = (m.bounds.min() - hi).cwiseMax(lo - m.bounds.max()).cwiseMax(0.0);
  const double g = gap.norm();
  if (g >= cutoff) {
    out.distance = g;
    return out;
  }
  const Vector3d d = b - a;
  const double len = d.norm();
  fcl::RSSd seg;
  const Vector3d x = len > 0 ? Vector3d(d / len) : Vector3d::UnitX();
  const Vector3d y = shp_perpendicular(x);
  seg.axis.col(0) = x;
  seg.axis.col(1) = y;
  seg.axis.col(2) = x.cross(y);
  seg.To = a;
  seg.l[0] = len;
  seg.l[1] = 0.0;
  seg.r = 0.0;
  const fcl::BVHModel<fcl::OBBRSSd>& bvh = *m.bvh;
  double best = cutoff;
  int best_tri = -1;
  Vector3d xs, xt;
  auto leaf = [&](int tri) {
    const Eigen::Vector3i& t = m.mesh.triangles[static_cast<size_t>(tri)];
    shp_segment_triangle(a, b, m.mesh.vertices[static_cast<size_t>(t[0])], m.mesh.vertices[static_cast<size_t>(t[1])],
                         m.mesh.vertices[static_cast<size_t>(t[2])], xs, xt);
    const double dist = (xs - xt).norm();
    if (dist < best) {
      best = dist;
      best_tri = tri;
      out.on_segment = xs;
      out.on_shape = xt;
    }
  };
  int stack[kShapeBvhStack];
  double bound[kShapeBvhStack];
  int top = 0;
  stack[top] = 0;
  bound[top++] = 0.0;
  bool overflow = false;
  while (top > 0 && best > 0) {
    --top;
    if (bound[top] >= best) continue;
    const fcl::BVNode<fcl::OBBRSSd>& node = bvh.getBV(stack[top]);
    if (node.isLeaf()) {
      leaf(node.primitiveId());
      continue;
    }
    if (top + 2 > kShapeBvhStack) {
      overflow = true;
      break;
    }
    const int l = node.leftChild(), r = node.rightChild();
    const double dl = seg.distance(bvh.getBV(l).bv.rss), dr = seg.distance(bvh.getBV(r).bv.rss);
    // The nearer child on top: visited first.
    const bool left_first = dl <= dr;
    const int far = left_first ? r : l, near = left_first ? l : r;
    const double dfar = left_first ? dr : dl, dnear = left_first ? dl : dr;
    if (dfar < best) stack[top] = far, bound[top++] = dfar;
    if (dnear < best) stack[top] = near, bound[top++] = dnear;
  }
  if (overflow)  // a degenerate hierarchy deeper than the stack: every triangle
    for (int tri = 0; tri < static_cast<int>(m.mesh.triangles.size()) && best > 0; ++tri) leaf(tri);
  if (best_tri < 0) {  // nothing nearer than cutoff
    out.distance = std::max(cutoff, g);
    return out;
  }
  const Vector3d v = out.on_segment - out.on_shape;
  const double n = v.norm();
  if (n > 0) {
    out.distance = n;
    out.away = v / n;
    return out;
  }
  out.distance = 0.0;
  out.depth_known = false;
  out.away = m.normals[static_cast<size_t>(best_tri)];
  return out;
}

// A moved mesh (Shape::mesh_offset): the query of its built model with the
// segment moved back, the nearest points moved forth (distances of a
// translation are exact up to the rounding of the two shifts).
ShapeProximity shp_mesh_query(const Shape& shape, const Vector3d& a, const Vector3d& b, double cutoff) {
  const Vector3d& off = shape.mesh_offset();
  if (off == Vector3d::Zero()) return shp_mesh_query_built(shape, a, b, cutoff);
  ShapeProximity out = shp_mesh_query_built(shape, a - off, b - off, cutoff);
  out.on_segment += off;
  out.on_shape += off;
  return out;
}

// Segment [a, a + d] against a box, exact: the squared distance of a + t d
// to the box is convex and piecewise quadratic in t, with breaks where a
// local coordinate crosses a face plane; each piece is minimised in closed
// form. Overlapping: the penetration depth by separating axes (the box's face
// normals and the cross products of its edges with the segment are all the
// facet normals of the Minkowski difference, so the least overlap among them
// is the depth).
ShapeProximity shp_segment_box(const Shape& box, const Vector3d& a, const Vector3d& b) {
  const Matrix3d& R = box.rotation();
  const Vector3d& h = box.half_size();
  const Vector3d la = R.transpose() * (a - box.center());
  const Vector3d ld = R.transpose() * (b - a);
  double ts[8];
  int n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (ld[i] == 0) continue;
    for (double face : {-h[i], h[i]}) {
      const double t = (face - la[i]) / ld[i];
      if (t > 0 && t < 1) ts[n++] = t;
    }
  }
  ts[n++] = 1.0;
  for (int i = 2; i + 1 < n; ++i)  // insertion sort of the interior breaks (at most 6)
    for (int j = i; j > 1 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  auto excess2 = [&](double t) {
    const Vector3d l = la + t * ld;
    return (l - l.cwiseMax(-h).cwiseMin(h)).squaredNorm();
  };
  double best_t = 0.0, best = excess2(0.0);
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    if (!(t1 > t0)) continue;
    const double tm = 0.5 * (t0 + t1);
    // On this piece, coordinate i contributes (la_i + t ld_i -/+ h_i)^2 when outside.
    double num = 0.0, den = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = la[i] + tm * ld[i];
      if (std::abs(x) <= h[i]) continue;
      const double face = x > 0 ? h[i] : -h[i];
      num += (la[i] - face) * ld[i];
      den += ld[i] * ld[i];
    }
    // A piece inside the box: its midpoint, where every coordinate is inside
    // (at a break a rounded coordinate may lie 1e-17 beyond its face, and an
    // overlap would read as a touch).
    const double t = den > 0 ? std::clamp(-num / den, t0, t1) : tm;
    for (double c : {t, t1}) {
      const double e = excess2(c);
      if (e < best) best = e, best_t = c;
    }
  }
  ShapeProximity out;
  const Vector3d l = la + best_t * ld;
  const Vector3d c = l.cwiseMax(-h).cwiseMin(h);
  const Vector3d v = l - c;
  const double dist = v.norm();
  if (dist > 0) {
    out.distance = dist;
    out.on_segment = box.center() + R * l;
    out.on_shape = box.center() + R * c;
    out.away = R * (v / dist);
    return out;
  }
  // Overlapping (or touching): least overlap over the separating axes.
  const Vector3d w = 0.5 * ld, m = la + w;
  double depth = kShapeInf;
  Vector3d axis = Vector3d::UnitZ();
  for (int i = 0; i < 3; ++i) {
    const double o = h[i] + std::abs(w[i]) - std::abs(m[i]);
    if (o < depth) depth = o, axis = (m[i] < 0 ? -1.0 : 1.0) * Vector3d::Unit(i);
  }
  const double wn = w.norm();
  for (int i = 0; i < 3; ++i) {
    const Vector3d nv = Vector3d::Unit(i).cross(w);
    const double nn = nv.norm();
    if (!(nn > 1e-9 * wn)) continue;
    const double o = (h.dot(nv.cwiseAbs()) - std::abs(nv.dot(m))) / nn;
    if (o < depth) depth = o, axis = (nv.dot(m) < 0 ? -1.0 : 1.0) * nv / nn;
  }
  depth = std::max(depth, 0.0);
  out.distance = -depth;
  out.away = R * axis;
  // The segment's deepest point along the axis: the end-point lower on it.
  const Vector3d deep = axis.dot(ld) > 0 ? la : Vector3d(la + ld);
  out.on_segment = box.center() + R * deep;
  out.on_shape = out.on_segment + depth * out.away;
  return out;
}

// Segment [a, a + d] against a cylinder or a cone (`point`: its point
// query): the signed distance of a + t d is convex in t; bisection on the sign
// of its derivative d . away. Stops at a point inside (overlap: depth not
// computed).
template <class PointQuery>
ShapeProximity shp_segment_convex(const Shape& cyl, const Vector3d& a, const Vector3d& b, double cutoff,
                                  PointQuery point) {
  const Vector3d d = b - a;
  // The cylinder (and the cone) lies within the capsule of its axis and radius: a lower bound.
  const Vector3d e = cyl.half_size().z() * cyl.axis();
  if (cutoff < kShapeInf) {
    double s = 0.0, t = 0.0;
    shp_closest_segment_segment(a, d, cyl.center() - e, 2.0 * e, s, t);
    const double lower = (a + s * d - (cyl.center() - e + t * 2.0 * e)).norm() - cyl.radius();
    if (lower >= cutoff) {
      ShapeProximity out = point(cyl, a + s * d);
      out.distance = std::max(out.distance, lower);
      return out;
    }
  }
  auto at = [&](double t) { return point(cyl, a + t * d); };
  ShapeProximity lo_r = at(0.0);
  if (lo_r.distance <= 0 || !(d.squaredNorm() > 0)) return lo_r.distance <= 0 ? (lo_r.distance = 0, lo_r.depth_known = false, lo_r) : lo_r;
  if (lo_r.away.dot(d) >= 0) return lo_r;  // increasing from t = 0
  ShapeProximity hi_r = at(1.0);
  if (hi_r.distance <= 0) return hi_r.distance = 0, hi_r.depth_known = false, hi_r;
  if (hi_r.away.dot(d) <= 0) return hi_r;  // decreasing up to t = 1
  double lo = 0.0, hi = 1.0;
  ShapeProximity best = lo_r.distance < hi_r.distance ? lo_r : hi_r;
  for (int it = 0; it < 64 && hi - lo > 1e-17; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    const ShapeProximity r = at(mid);
    if (r.distance < best.distance) best = r;
    if (r.distance <= 0) {
      best.distance = 0;
      best.depth_known = false;
      return best;
    }
    if (r.away.dot(d) < 0) lo = mid; else hi = mid;
  }
  return best;
}

}  // namespace

const char* to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::Sphere: return "sphere";
    case ShapeKind::Box: return "box";
    case ShapeKind::Capsule: return "capsule";
    case ShapeKind::Cylinder: return "cylinder";
    case ShapeKind::Cone: return "cone";
    case ShapeKind::Plane: return "plane";
    case ShapeKind::Mesh: return "mesh";
  }
  return "unknown";
}

Shape Shape::sphere(const Vector3d& center, double radius) {
  shp_check_point3(center, "sphere.center");
  shp_check_length(radius, "sphere.radius", "a positive radius");
  Shape s;
  s.kind_ = ShapeKind::Sphere;
  s.center_ = center;
  s.radius_ = radius;
  return s;
}

Shape Shape::box(const Vector3d& center, const Vector3d& size, const Matrix3d& rotation) {
  shp_check_point3(center, "box.center");
  shp_check_point3(size, "box.size");
  if (!(size.minCoeff() > 0)) throw InputError("box.size", "three positive edge lengths", shp_format_vec3(size));
  if (!rotation.allFinite() || !((rotation.transpose() * rotation - Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-9) ||
      !(rotation.determinant() > 0))
    throw InputError("box.rotation", "a rotation matrix", "a matrix that is not orthonormal with determinant 1");
  Shape s;
  s.kind_ = ShapeKind::Box;
  s.center_ = center;
  s.half_size_ = 0.5 * size;
  s.rotation_ = rotation;
  return s;
}

Shape Shape::capsule(const Vector3d& a, const Vector3d& b, double radius) {
  shp_check_point3(a, "capsule.a");
  shp_check_point3(b, "capsule.b");
  shp_check_length(radius, "capsule.radius", "a positive radius");
  Shape s;
  s.kind_ = ShapeKind::Capsule;
  s.a_ = a;
  s.b_ = b;
  s.center_ = 0.5 * (a + b);
  s.radius_ = radius;
  return s;
}

Shape Shape::cylinder(const Vector3d& center, const Vector3d& axis, double radius, double length) {
  shp_check_point3(center, "cylinder.center");
  const Vector3d u = shp_unit_axis(axis, "cylinder.axis");
  shp_check_length(radius, "cylinder.radius", "a positive radius");
  shp_check_length(length, "cylinder.length", "a positive length");
  Shape s;
  s.kind_ = ShapeKind::Cylinder;
  s.center_ = center;
  s.axis_ = u;
  s.radius_ = radius;
  s.half_size_ = Vector3d(radius, radius, 0.5 * length);
  const Vector3d x = shp_perpendicular(u);
  s.rotation_.col(0) = x;
  s.rotation_.col(1) = u.cross(x);
  s.rotation_.col(2) = u;
  return s;
}

Shape Shape::cone(const Vector3d& center, const Vector3d& axis, double radius, double length) {
  shp_check_point3(center, "cone.center");
  shp_unit_axis(axis, "cone.axis");
  shp_check_length(radius, "cone.radius", "a positive radius");
  shp_check_length(length, "cone.length", "a positive length");
  Shape s = cylinder(center, axis, radius, length);
  s.kind_ = ShapeKind::Cone;
  return s;
}

Shape Shape::plane(const Vector3d& normal, double offset) {
  shp_check_point3(normal, "plane.normal");
  const double n = normal.norm();
  const Vector3d u = shp_unit_axis(normal, "plane.normal");
  if (!std::isfinite(offset) || std::abs(offset / n) > kMaxCoordinate)
    throw InputError("plane.offset", std::string("a distance ") + kCoordinateRangeText, format_number(offset));
  Shape s;
  s.kind_ = ShapeKind::Plane;
  s.axis_ = u;
  s.offset_ = offset / n;
  return s;
}

Shape Shape::mesh(TriangleMesh mesh) {
  if (mesh.triangles.empty()) throw InputError("mesh.triangles", "at least one triangle", "none");
  if (mesh.triangles.size() > kMaxMeshTriangles)
    throw InputError("mesh.triangles", "at most " + std::to_string(kMaxMeshTriangles) + " triangles",
                     std::to_string(mesh.triangles.size()));
  for (size_t i = 0; i < mesh.vertices.size(); ++i)
    shp_check_point3(mesh.vertices[i], "mesh.vertices[" + std::to_string(i + 1) + "]");
  auto model = std::make_shared<MeshModel>();
  model->normals.reserve(mesh.triangles.size());
  const int nv = static_cast<int>(mesh.vertices.size());
  bool any_area = false;
  for (size_t i = 0; i < mesh.triangles.size(); ++i) {
    const Eigen::Vector3i& t = mesh.triangles[i];
    if (t.minCoeff() < 0 || t.maxCoeff() >= nv)
      throw InputError("mesh.triangles[" + std::to_string(i + 1) + "]",
                       "vertex indices in [0, " + std::to_string(nv) + ")",
                       "[" + std::to_string(t[0]) + ", " + std::to_string(t[1]) + ", " + std::to_string(t[2]) + "]");
    const Vector3d& p0 = mesh.vertices[static_cast<size_t>(t[0])];
    const Vector3d c = (mesh.vertices[static_cast<size_t>(t[1])] - p0).cross(mesh.vertices[static_cast<size_t>(t[2])] - p0);
    const double cn = c.norm();
    any_area = any_area || cn > 0;
    model->normals.push_back(cn > 0 ? Vector3d(c / cn) : Vector3d::UnitZ());
  }
  if (!any_area) throw InputError("mesh.triangles", "at least one triangle of non-zero area", "only degenerate triangles");
  model->bounds.setEmpty();
  for (const Vector3d& v : mesh.vertices) model->bounds.extend(v);
  for (const Vector3d& v : mesh.vertices) model->centroid += v;
  if (!mesh.vertices.empty()) model->centroid /= static_cast<double>(mesh.vertices.size());
  model->bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> verts(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const Eigen::Vector3i& t : mesh.triangles)
    tris.emplace_back(static_cast<size_t>(t[0]), static_cast<size_t>(t[1]), static_cast<size_t>(t[2]));
  model->bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(verts.size()));
  model->bvh->addSubModel(verts, tris);
  model->bvh->endModel();
  model->bvh->computeLocalAABB();
  model->mesh = std::move(mesh);
  Shape s;
  s.kind_ = ShapeKind::Mesh;
  s.mesh_ = std::move(model);
  return s;
}

const TriangleMesh& Shape::triangles() const {
  static const TriangleMesh kNone;
  return mesh_ ? mesh_->mesh : kNone;
}

Eigen::AlignedBox3d Shape::bounds() const {
  switch (kind_) {
    case ShapeKind::Sphere:
      return {center_ - Vector3d::Constant(radius_), center_ + Vector3d::Constant(radius_)};
    case ShapeKind::Capsule:
      return {a_.cwiseMin(b_) - Vector3d::Constant(radius_), a_.cwiseMax(b_) + Vector3d::Constant(radius_)};
    case ShapeKind::Box: {
      const Vector3d e = rotation_.cwiseAbs() * half_size_;
      return {center_ - e, center_ + e};
    }
    case ShapeKind::Cone: {  // the base disc's box and the apex
      const Vector3d base = center_ - half_size_.z() * axis_, apex = center_ + half_size_.z() * axis_;
      const Vector3d e = radius_ * (Vector3d::Ones() - axis_.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      return {(base - e).cwiseMin(apex), (base + e).cwiseMax(apex)};
    }
    case ShapeKind::Cylinder: {
      const Vector3d e = (half_size_.z() * axis_.cwiseAbs() +
                          radius_ * (Vector3d::Ones() - axis_.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt());
      return {center_ - e, center_ + e};
    }
    case ShapeKind::Plane: {
      Vector3d lo = Vector3d::Constant(-kShapeInf), hi = Vector3d::Constant(kShapeInf);
      for (int i = 0; i < 3; ++i)
        if (std::abs(axis_[i]) == 1.0) {
          if (axis_[i] > 0) hi[i] = offset_; else lo[i] = -offset_;
        }
      return {lo, hi};
    }
    case ShapeKind::Mesh:
      return {mesh_->bounds.min() + mesh_offset_, mesh_->bounds.max() + mesh_offset_};
  }
  return {};
}

Vector3d reference_point(const Shape& shape) {
  switch (shape.kind()) {
    case ShapeKind::Plane: return shape.offset() * shape.axis();
    case ShapeKind::Mesh: return shape.mesh_model()->centroid + shape.mesh_offset();
    default: return shape.center();  // a capsule's is its midpoint
  }
}

ShapeProximity point_proximity(const Shape& shape, const Vector3d& p) {
  switch (shape.kind()) {
    case ShapeKind::Sphere:
      return shp_ball_result(p, shape.center(), shape.radius(), Vector3d::UnitZ());
    case ShapeKind::Capsule: {
      const Vector3d d = shape.b() - shape.a();
      const Vector3d q = shape.a() + shp_segment_param(p, shape.a(), d) * d;
      const double dn = d.norm();
      return shp_ball_result(p, q, shape.radius(), dn > 0 ? shp_perpendicular(d / dn) : Vector3d::UnitZ());
    }
    case ShapeKind::Box: return shp_point_box(shape, p);
    case ShapeKind::Cylinder: return shp_point_cylinder(shape, p);
    case ShapeKind::Cone: return shp_point_cone(shape, p);
    case ShapeKind::Plane: return shp_point_plane(shape, p);
    case ShapeKind::Mesh: {
      ShapeProximity out = shp_mesh_query(shape, p, p, kShapeInf);
      out.on_segment = p;
      return out;
    }
  }
  return {};
}

ShapeProximity segment_proximity(const Shape& shape, const Vector3d& a, const Vector3d& b, double cutoff) {
  const Vector3d d = b - a;
  const double dn = d.norm();
  switch (shape.kind()) {
    case ShapeKind::Sphere: {
      // Minus the depth: the segment's Minkowski difference with a ball is a capsule.
      const Vector3d q = a + shp_segment_param(shape.center(), a, d) * d;
      return shp_ball_result(q, shape.center(), shape.radius(), dn > 0 ? shp_perpendicular(d / dn) : Vector3d::UnitZ());
    }
    case ShapeKind::Capsule: {
      // Segment-segment distance minus the radius; where the segments meet, the
      // depth is the radius, along the normal of both.
      const Vector3d e = shape.b() - shape.a();
      double s = 0.0, t = 0.0;
      shp_closest_segment_segment(a, d, shape.a(), e, s, t);
      Vector3d fallback = d.cross(e);
      const double fn = fallback.norm();
      if (fn > 1e-12 * dn * e.norm() && fn > 0)
        fallback /= fn;
      else
        fallback = dn > 0 ? shp_perpendicular(d / dn) : (e.norm() > 0 ? shp_perpendicular(e.normalized()) : Vector3d::UnitZ());
      return shp_ball_result(a + s * d, shape.a() + t * e, shape.radius(), fallback);
    }
    case ShapeKind::Box: return shp_segment_box(shape, a, b);
    case ShapeKind::Cylinder: return shp_segment_convex(shape, a, b, cutoff, shp_point_cylinder);
    case ShapeKind::Cone: return shp_segment_convex(shape, a, b, cutoff, shp_point_cone);
    case ShapeKind::Plane: {
      // The lower end-point (depth along the normal is exact for a half-space).
      const double ha = shape.axis().dot(a), hb = shape.axis().dot(b);
      return shp_point_plane(shape, hb < ha ? b : a);
    }
    case ShapeKind::Mesh: return shp_mesh_query(shape, a, b, cutoff);
  }
  return {};
}

Shapes::Shapes(std::vector<Shape> shapes) : shapes_(std::move(shapes)) {
  bounds_.setEmpty();
  boxes_.reserve(shapes_.size());
  for (const Shape& s : shapes_) {
    boxes_.push_back(s.bounds());
    if (s.kind() != ShapeKind::Plane) bounds_.extend(boxes_.back());
  }
}

std::string Shapes::name(int i) { return "obstacles[" + std::to_string(i + 1) + "]"; }

}  // namespace varm
