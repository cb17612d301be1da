#include "varm/geometry/obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& u, const Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); }

// (x, y) = a + b exactly: x the rounded sum, y its error (Knuth's two-sum).
void two_sum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a;
  y = (a - (x - bv)) + (b - bv);
}

// Exact sign of the orientation determinant of a -> b -> c: the six products
// of its expansion, each exact as a rounded product plus its fma error, summed
// into a non-overlapping expansion (Shewchuk's grow-expansion) whose largest
// non-zero component has the sign of the sum. The operands are first scaled
// by one power of two (exact) so that no product overflows or underflows.
int exact_orientation(const Vector2d& a0, const Vector2d& b0, const Vector2d& c0) {
  const double big = std::max({std::abs(a0.x()), std::abs(a0.y()), std::abs(b0.x()), std::abs(b0.y()),
                               std::abs(c0.x()), std::abs(c0.y())});
  if (!(big > 0) || !std::isfinite(big)) return 0;
  const int shift = -std::ilogb(big);
  auto s = [shift](double v) { return std::ldexp(v, shift); };
  const double ax = s(a0.x()), ay = s(a0.y()), bx = s(b0.x()), by = s(b0.y()), cx = s(c0.x()), cy = s(c0.y());
  // det = bx cy - bx ay - ax cy - by cx + by ax + ay cx
  const double f[6][2] = {{bx, cy}, {-bx, ay}, {-ax, cy}, {-by, cx}, {by, ax}, {ay, cx}};
  double h[12];
  int n = 0;
  for (const auto& pq : f) {
    const double p = pq[0] * pq[1];
    const double e = std::fma(pq[0], pq[1], -p);
    for (double term : {e, p}) {
      double q = term;
      for (int i = 0; i < n; ++i) two_sum(q, h[i], q, h[i]);
      h[n++] = q;
    }
  }
  for (int i = n - 1; i >= 0; --i)
    if (h[i] != 0) return h[i] > 0 ? 1 : -1;
  return 0;
}

// Sign of the turn a -> b -> c: +1 left, -1 right, 0 exactly collinear. The
// floating-point determinant decides when it exceeds its rounding error bound
// (Shewchuk's orient2d filter, relative to the operands' magnitudes); near
// zero, overflowing or underflowing, the exact expansion decides.
int orientation(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const double l = (b.x() - a.x()) * (c.y() - a.y());
  const double r = (b.y() - a.y()) * (c.x() - a.x());
  const double det = l - r;
  const double bound = 3.3306690738754716e-16 * (std::abs(l) + std::abs(r));
  // The filter holds where no product underflowed: bound well above the smallest normal.
  if (bound > 1e-280 && bound < 1e300) {
    if (det > bound) return 1;
    if (-det > bound) return -1;
  }
  return exact_orientation(a, b, c);
}

// c on segment [a, b], given that the three are collinear.
bool within_box(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  return c.x() <= std::max(a.x(), b.x()) && c.x() >= std::min(a.x(), b.x()) &&
         c.y() <= std::max(a.y(), b.y()) && c.y() >= std::min(a.y(), b.y());
}

double signed_area(const Points2d& v) {
  double s = 0;
  for (size_t i = 0; i < v.size(); ++i) s += cross(v[i], v[(i + 1) % v.size()]);
  return 0.5 * s;
}

Vector2d left_normal(const Vector2d& d) {
  const double n = stable_norm(d);
  return n > 0 ? Vector2d(-d.y() / n, d.x() / n) : Vector2d::UnitY();
}

// Nearest boundary point over the edges of a polygon, segment or polyline.
void nearest_edge_point(const Obstacle& o, const Vector2d& p, double& dist, Vector2d& closest,
                        int& edge) {
  dist = std::numeric_limits<double>::infinity();
  edge = 0;
  for (int e = 0; e < o.num_edges(); ++e) {
    const Vector2d c = closest_point_on_segment(p, o.edge_start(e), o.edge_end(e));
    const double d = stable_norm(p - c);
    if (d < dist) {
      dist = d;
      closest = c;
      edge = e;
    }
  }
}

[[noreturn]] void bad(size_t i, const std::string& part, const std::string& expected,
                      const std::string& found) {
  throw InputError("obstacles[" + std::to_string(i + 1) + "]" + part, expected, found);
}

}  // namespace

const char* to_string(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::Circle: return "circle";
    case ObstacleKind::Polygon: return "polygon";
    case ObstacleKind::Segment: return "segment";
    case ObstacleKind::Polyline: return "polyline";
  }
  return "unknown";
}

Obstacle Obstacle::circle(const Vector2d& center, double radius) {
  return {ObstacleKind::Circle, Points2d{center}, radius};
}
Obstacle Obstacle::polygon(Points2d vertices) {
  return {ObstacleKind::Polygon, std::move(vertices), 0.0};
}
Obstacle Obstacle::segment(const Vector2d& a, const Vector2d& b) {
  return {ObstacleKind::Segment, Points2d{a, b}, 0.0};
}
Obstacle Obstacle::polyline(Points2d vertices) {
  return {ObstacleKind::Polyline, std::move(vertices), 0.0};
}

int Obstacle::num_edges() const {
  const int n = static_cast<int>(points.size());
  switch (kind) {
    case ObstacleKind::Circle: return 0;
    case ObstacleKind::Polygon: return n;
    case ObstacleKind::Segment:
    case ObstacleKind::Polyline: return n - 1;
  }
  return 0;
}

Vector2d closest_point_on_segment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0 && d.isZero(0)) return a;
  if (len2 > 1e-290 && len2 < 1e300) return a + std::clamp((p - a).dot(d) / len2, 0.0, 1.0) * d;
  // Squares that would overflow or underflow: project with d scaled to unit size.
  const double s = d.cwiseAbs().maxCoeff();
  if (!std::isfinite(s)) return a;
  const Vector2d u = d / s;
  const double t = std::clamp(((p - a) / s).dot(u) / u.squaredNorm(), 0.0, 1.0);
  return a + t * d;
}

bool segments_intersect(const Vector2d& a, const Vector2d& b, const Vector2d& c,
                        const Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  return (o1 == 0 && within_box(a, b, c)) || (o2 == 0 && within_box(a, b, d)) ||
         (o3 == 0 && within_box(c, d, a)) || (o4 == 0 && within_box(c, d, b));
}

SegmentProximity segment_segment(const Vector2d& a, const Vector2d& b, const Vector2d& c,
                                 const Vector2d& d) {
  SegmentProximity r;
  // Segments that meet share a point, which lies in both bounding boxes.
  const bool boxes_meet =
      (box_gaps(a.cwiseMin(b), a.cwiseMax(b), c.cwiseMin(d), c.cwiseMax(d)).array() == 0.0).all();
  if (boxes_meet && segments_intersect(a, b, c, d)) {
    // They share a point (decided exactly). Its place is ill-conditioned when
    // they are nearly parallel, so of the crossing of the two lines and the
    // end-points' projections, the candidate nearest both segments is taken.
    r.distance = std::numeric_limits<double>::infinity();
    auto candidate = [&](const Vector2d& on_ab) {
      const Vector2d on_cd = closest_point_on_segment(on_ab, c, d);
      const double mismatch = stable_norm(on_ab - on_cd);
      if (mismatch < r.distance) r = {mismatch, on_ab, on_cd};
    };
    const double denom = cross(b - a, d - c);
    if (denom != 0 && std::isfinite(denom))
      candidate(a + std::clamp(cross(c - a, d - c) / denom, 0.0, 1.0) * (b - a));
    if (r.distance > 0) {
      candidate(a);
      candidate(b);
      candidate(closest_point_on_segment(c, a, b));
      candidate(closest_point_on_segment(d, a, b));
    }
    // One shared point for both (within rounding of each segment).
    r.distance = 0.0;
    r.on_obstacle = r.on_segment;
    return r;
  }
  r.distance = std::numeric_limits<double>::infinity();
  auto consider = [&r](const Vector2d& on_ab, const Vector2d& on_cd) {
    const double dist = stable_norm(on_ab - on_cd);
    if (dist < r.distance) r = {dist, on_ab, on_cd};
  };
  consider(a, closest_point_on_segment(a, c, d));
  consider(b, closest_point_on_segment(b, c, d));
  consider(closest_point_on_segment(c, a, b), c);
  consider(closest_point_on_segment(d, a, b), d);
  return r;
}

bool contains(const Obstacle& o, const Vector2d& p) {
  if (o.kind == ObstacleKind::Circle) return stable_norm(p - o.points[0]) <= o.radius;
  if (o.kind != ObstacleKind::Polygon) return false;
  // Even-odd crossing rule; boundary points count as inside.
  bool inside = false;
  const size_t n = o.points.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vector2d& u = o.points[i];
    const Vector2d& v = o.points[j];
    if (orientation(u, v, p) == 0 && within_box(u, v, p)) return true;
    if ((u.y() > p.y()) != (v.y() > p.y())) {
      const double x = u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y());
      if (p.x() < x) inside = !inside;
    }
  }
  return inside;
}

PointProximity point_distance(const Obstacle& o, const Vector2d& p) {
  PointProximity r;
  if (o.kind == ObstacleKind::Circle) {
    const Vector2d d = p - o.points[0];
    const double n = stable_norm(d);
    r.away = n > 0 ? Vector2d(d / n) : Vector2d(Vector2d::UnitX());
    r.distance = n - o.radius;
    r.closest = o.points[0] + o.radius * r.away;
    return r;
  }
  double dist;
  int edge;
  nearest_edge_point(o, p, dist, r.closest, edge);
  const bool inside = o.kind == ObstacleKind::Polygon && dist > 0 && contains(o, p);
  r.distance = inside ? -dist : dist;
  if (dist > 0) {
    r.away = (inside ? Vector2d(r.closest - p) : Vector2d(p - r.closest)) / dist;
  } else {
    r.away = left_normal(o.edge_end(edge) - o.edge_start(edge));
    // Outward for a counter-clockwise polygon is the right normal.
    if (o.kind == ObstacleKind::Polygon && signed_area(o.points) > 0) r.away = -r.away;
  }
  return r;
}

double segment_box_gap(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  return box_gap(a.cwiseMin(b), a.cwiseMax(b), c.cwiseMin(d), c.cwiseMax(d));
}

SegmentProximity segment_distance(const Obstacle& o, const Vector2d& a, const Vector2d& b) {
  return segment_distance(o, a, b, std::numeric_limits<double>::infinity());
}

SegmentProximity segment_distance(const Obstacle& o, const Vector2d& a, const Vector2d& b, double cutoff) {
  if (o.kind == ObstacleKind::Circle) {
    const Vector2d& c = o.points[0];
    const Vector2d s = closest_point_on_segment(c, a, b);
    const Vector2d d = s - c;
    const double n = stable_norm(d);
    if (n <= o.radius) return {0.0, s, s};
    return {n - o.radius, s, c + o.radius * d / n};
  }
  if (o.kind == ObstacleKind::Polygon && contains(o, a)) return {0.0, a, a};
  SegmentProximity best;
  best.distance = std::numeric_limits<double>::infinity();
  const Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (int e = 0; e < o.num_edges(); ++e) {
    // The box gap is a lower bound: an edge at least that far cannot be nearer.
    const Vector2d& c = o.points[static_cast<size_t>(e)];
    const Vector2d& d = o.points[static_cast<size_t>(e + 1) % o.points.size()];
    const double limit = std::min(cutoff, best.distance);
    if (limit < std::numeric_limits<double>::infinity() &&
        boxes_apart(lo, hi, c.cwiseMin(d), c.cwiseMax(d), limit))
      continue;
    const SegmentProximity s = segment_segment(a, b, o.edge_start(e), o.edge_end(e));
    if (s.distance < best.distance) best = s;
    if (best.distance == 0.0) break;
  }
  return best;
}

Obstacles::Obstacles(std::vector<Obstacle> obstacles) : obstacles_(std::move(obstacles)) {
  smallest_feature_ = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    const std::string kind = to_string(o.kind);
    for (size_t v = 0; v < o.points.size(); ++v)
      if (!o.points[v].allFinite())
        bad(i, "." + kind + (o.kind == ObstacleKind::Circle ? ".center" : "[" + std::to_string(v + 1) + "]"),
            "finite coordinates", "a non-finite value");
    for (size_t v = 0; v < o.points.size(); ++v)
      if (o.points[v].cwiseAbs().maxCoeff() > kMaxCoordinate)
        bad(i, "." + kind + (o.kind == ObstacleKind::Circle ? ".center" : "[" + std::to_string(v + 1) + "]"),
            std::string("coordinates ") + kCoordinateRangeText,
            format_number(o.points[v].cwiseAbs().maxCoeff() == std::abs(o.points[v].x()) ? o.points[v].x()
                                                                                        : o.points[v].y()));
    if (o.kind == ObstacleKind::Circle && std::isfinite(o.radius) && o.radius > kMaxCoordinate)
      bad(i, ".circle.radius", std::string("a radius ") + kCoordinateRangeText, format_number(o.radius));
    for (const Vector2d& p : o.points) bounds_.extend(p);
    Eigen::AlignedBox2d own;
    for (const Vector2d& p : o.points) own.extend(p);
    if (o.kind == ObstacleKind::Circle && o.points.size() == 1 && std::isfinite(o.radius)) {
      own.extend(o.points[0] + Vector2d::Constant(std::abs(o.radius)));
      own.extend(o.points[0] - Vector2d::Constant(std::abs(o.radius)));
    }
    boxes_.push_back(own);
    switch (o.kind) {
      case ObstacleKind::Circle:
        if (o.points.size() != 1) bad(i, ".circle.center", "one center", std::to_string(o.points.size()));
        if (!std::isfinite(o.radius) || !(o.radius > 0))
          bad(i, ".circle.radius", "a positive radius", format_number(o.radius));
        bounds_.extend(o.points[0] + Vector2d::Constant(o.radius));
        bounds_.extend(o.points[0] - Vector2d::Constant(o.radius));
        smallest_feature_ = std::min(smallest_feature_, 2 * o.radius);
        continue;
      case ObstacleKind::Segment:
        if (o.points.size() != 2)
          bad(i, ".segment", "2 end-points", std::to_string(o.points.size()));
        break;
      case ObstacleKind::Polyline:
        if (o.points.size() < 2)
          bad(i, ".polyline", "at least 2 vertices", std::to_string(o.points.size()));
        break;
      case ObstacleKind::Polygon:
        if (o.points.size() < 3)
          bad(i, ".polygon", "at least 3 vertices", std::to_string(o.points.size()));
        break;
    }
    const int edges = o.num_edges();
    for (int e = 0; e < edges; ++e) {
      const double len = stable_norm(o.edge_end(e) - o.edge_start(e));
      if (!(len > 0))
        bad(i, "." + kind, "pieces of non-zero length",
            "vertices " + std::to_string(e + 1) + " and " +
                std::to_string((e + 1) % static_cast<int>(o.points.size()) + 1) + " at the same place");
      smallest_feature_ = std::min(smallest_feature_, len);
    }
    if (o.kind != ObstacleKind::Polygon) continue;
    bool collinear = true;
    for (size_t v = 2; v < o.points.size(); ++v)
      collinear = collinear && orientation(o.points[0], o.points[1], o.points[v]) == 0;
    if (collinear) bad(i, ".polygon", "a polygon of non-zero area", "all vertices on one line");
    for (int e = 0; e < edges; ++e)
      for (int f = e + 1; f < edges; ++f) {
        const bool adjacent = f == e + 1 || (e == 0 && f == edges - 1);
        const Vector2d a = o.edge_start(e), b = o.edge_end(e), c = o.edge_start(f), d = o.edge_end(f);
        bool crossing;
        if (adjacent) {
          // Adjacent edges share one vertex; they must not fold back over each other.
          const Vector2d shared = f == e + 1 ? b : a;
          const Vector2d u = (f == e + 1 ? a : b) - shared, w = (f == e + 1 ? d : c) - shared;
          crossing = orientation(shared, shared + u, shared + w) == 0 && u.dot(w) > 0;
        } else {
          crossing = segments_intersect(a, b, c, d);
        }
        if (crossing)
          bad(i, ".polygon", "a simple polygon (edges that do not cross)",
              "edges " + std::to_string(e + 1) + " and " + std::to_string(f + 1) + " crossing");
      }
    const Eigen::AlignedBox2d box = [&] {
      Eigen::AlignedBox2d b;
      for (const Vector2d& p : o.points) b.extend(p);
      return b;
    }();
    if (std::abs(signed_area(o.points)) <= 1e-12 * box.sizes().squaredNorm())
      bad(i, ".polygon", "a polygon of non-zero area", "an area of zero");
  }
}

}  // namespace varm
