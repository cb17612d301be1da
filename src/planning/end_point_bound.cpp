#include "varm/planning/end_point_bound.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "varm/error.hpp"
#include "varm/interrupt.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace bound_detail {

using Eigen::Vector2d;

struct Solid {
  Points2d v;                 // vertices, closed implicitly
  Vector2d lo, hi;            // bounding box
};

double cross(const Vector2d& o, const Vector2d& a, const Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// A polyline as a thin polygon: offset by h to both sides (mitred corners),
// its ends moved out by h (capped), as scripts/end_point_bound.py thickens.
Points2d thicken(const Points2d& pts, double h) {
  const auto frame = [](const Vector2d& a, const Vector2d& b) {
    const Vector2d t = (b - a) / stable_norm(b - a);
    return std::make_pair(Vector2d(-t.y(), t.x()), t);
  };
  Points2d left, right;
  const size_t n = pts.size();
  for (size_t i = 0; i < n; ++i) {
    Vector2d p = pts[i], nrm;
    if (i == 0) {
      const auto [nn, t] = frame(pts[0], pts[1]);
      p -= h * t;
      nrm = nn;
    } else if (i == n - 1) {
      const auto [nn, t] = frame(pts[n - 2], pts[n - 1]);
      p += h * t;
      nrm = nn;
    } else {
      const Vector2d m = frame(pts[i - 1], p).first + frame(p, pts[i + 1]).first;
      const double m2 = m.squaredNorm();
      // Mitre: h / cos(half the turn); a full reversal keeps the first piece's normal.
      nrm = m2 > 1e-12 ? Vector2d(m * (2.0 / m2)) : frame(pts[i - 1], p).first;
    }
    left.push_back(p + h * nrm);
    right.push_back(p - h * nrm);
  }
  for (size_t i = n; i-- > 0;) left.push_back(right[i]);
  return left;
}

class Graph {
 public:
  Graph(const Obstacles& obstacles, const EndPointBoundOptions& o, const Deadline& deadline) : deadline_(deadline) {
    for (const Obstacle& ob : obstacles.all()) {
      Solid s;
      switch (ob.kind) {
        case ObstacleKind::Circle:
          for (int i = 0; i < o.circle_sides; ++i) {
            const double a = 2.0 * EIGEN_PI * i / o.circle_sides;
            s.v.push_back(ob.points[0] + ob.radius * Vector2d(std::cos(a), std::sin(a)));
          }
          break;
        case ObstacleKind::Polygon: s.v = ob.points; break;
        case ObstacleKind::Segment:
        case ObstacleKind::Polyline: s.v = thicken(ob.points, o.thickness); break;
      }
      s.lo = s.hi = s.v[0];
      for (const Vector2d& p : s.v) s.lo = s.lo.cwiseMin(p), s.hi = s.hi.cwiseMax(p);
      scale_ = std::max({scale_, s.lo.cwiseAbs().maxCoeff(), s.hi.cwiseAbs().maxCoeff()});
      solids_.push_back(std::move(s));
    }
  }

  // Whether p is inside solid s by more than the tolerance (even-odd rule).
  bool inside(const Solid& s, const Vector2d& p) const {
    if ((p.array() < s.lo.array()).any() || (p.array() > s.hi.array()).any()) return false;
    bool in = false;
    double near = std::numeric_limits<double>::infinity();
    const size_t n = s.v.size();
    for (size_t i = 0, k = n - 1; i < n; k = i++) {
      const Vector2d &u = s.v[i], &w = s.v[k];
      if ((u.y() > p.y()) != (w.y() > p.y()) && p.x() < u.x() + (p.y() - u.y()) * (w.x() - u.x()) / (w.y() - u.y()))
        in = !in;
      near = std::min(near, stable_norm(p - closest_point_on_segment(p, u, w)));
    }
    return in && near > len_eps();
  }

  bool inside_any(const Vector2d& p) const {
    return std::any_of(solids_.begin(), solids_.end(), [&](const Solid& s) { return inside(s, p); });
  }

  // Whether segment pq crosses no obstacle edge properly and enters no solid:
  // it may touch and run along boundaries.
  bool visible(const Vector2d& p, const Vector2d& q) {
    const Vector2d lo = p.cwiseMin(q).array() - len_eps(), hi = p.cwiseMax(q).array() + len_eps();
    const Vector2d d = q - p;
    const double e = cross_eps();
    for (const Solid& s : solids_) {
      if ((s.hi.array() < lo.array()).any() || (s.lo.array() > hi.array()).any()) continue;
      ts_.assign({0.0, 1.0});
      const size_t n = s.v.size();
      for (size_t i = 0; i < n; ++i) {
        const Vector2d &a = s.v[i], &b = s.v[(i + 1) % n];
        const double d1 = cross(p, q, a), d2 = cross(p, q, b), d3 = cross(a, b, p), d4 = cross(a, b, q);
        if (((d1 > e && d2 < -e) || (d1 < -e && d2 > e)) && ((d3 > e && d4 < -e) || (d3 < -e && d4 > e)))
          return false;  // a proper crossing
        // Touching points split pq; the pieces' midpoints are tested below.
        const double den = d.x() * (b.y() - a.y()) - d.y() * (b.x() - a.x());
        if (std::abs(den) > e) {
          const double t = ((a.x() - p.x()) * (b.y() - a.y()) - (a.y() - p.y()) * (b.x() - a.x())) / den;
          if (t > 0 && t < 1) ts_.push_back(t);
        } else {
          // Parallel: where the edge's ends project onto pq.
          const double l2 = d.squaredNorm();
          for (const Vector2d* c : {&a, &b}) {
            const double t = l2 > 0 ? (*c - p).dot(d) / l2 : 0.0;
            if (t > 0 && t < 1) ts_.push_back(t);
          }
        }
      }
      std::sort(ts_.begin(), ts_.end());
      for (size_t k = 0; k + 1 < ts_.size(); ++k) {
        if (ts_[k + 1] - ts_[k] < 1e-12) continue;
        if (inside(s, p + d * (0.5 * (ts_[k] + ts_[k + 1])))) return false;
      }
    }
    return true;
  }

  // Dijkstra over {from, to, every vertex}, edges tested for visibility only
  // when they would lower a distance.
  double shortest(const Vector2d& from, const Vector2d& to) {
    const double straight = stable_norm(to - from);
    if (inside_any(from) || inside_any(to)) return straight;  // no free path: the straight line stays a bound
    if (visible(from, to)) return straight;
    Points2d nodes{from, to};
    for (const Solid& s : solids_)
      for (const Vector2d& v : s.v)
        if (!inside_any(v)) nodes.push_back(v);  // a vertex inside another obstacle is on no free path
    const size_t n = nodes.size();
    std::vector<double> dist(n, std::numeric_limits<double>::infinity());
    std::vector<char> done(n, 0);
    using Item = std::pair<double, size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    dist[0] = 0.0;
    heap.push({0.0, 0});
    while (!heap.empty()) {
      const auto [dd, i] = heap.top();
      heap.pop();
      if (done[i]) continue;
      done[i] = 1;
      if (i == 1) return dd;
      // Every path to `to` is at least as long as the distance settled last.
      if (deadline_.expired()) return std::max(straight, dd);
      for (size_t j = 0; j < n; ++j) {
        if (done[j]) continue;
        const double w = dd + stable_norm(nodes[j] - nodes[i]);
        if (w < dist[j] && visible(nodes[i], nodes[j])) {
          dist[j] = w;
          heap.push({w, j});
        }
      }
    }
    return std::numeric_limits<double>::infinity();
  }

  void include(const Vector2d& p) { scale_ = std::max(scale_, p.cwiseAbs().maxCoeff()); }

 private:
  double len_eps() const { return 1e-9 * scale_; }
  double cross_eps() const { return 1e-9 * scale_ * scale_; }
  std::vector<Solid> solids_;
  std::vector<double> ts_;
  double scale_ = 1.0;
  Deadline deadline_;
};

}  // namespace bound_detail

void validate(const EndPointBoundOptions& o) {
  require_in_range(o.circle_sides, 3, 100000, "bound", "circle_sides");
  require_positive(o.thickness, "bound", "thickness");
}

namespace {

double planar_bound(const Obstacles& obstacles, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                    const EndPointBoundOptions& options, const Deadline& deadline) {
  validate(options);
  if (!from.allFinite()) throw InputError("bound.from", "a finite point", "a non-finite coordinate");
  if (!to.allFinite()) throw InputError("bound.to", "a finite point", "a non-finite coordinate");
  bound_detail::Graph g(obstacles, options, deadline);
  g.include(from);
  g.include(to);
  return g.shortest(from, to);
}

}  // namespace

double end_point_bound(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const EndPointBoundOptions& options, const Deadline& deadline) {
  if (!world.spatial()) return planar_bound(world.obstacles(), from.head<2>(), to.head<2>(), options, deadline);
  validate(options);
  if (!from.allFinite()) throw InputError("bound.from", "a finite point", "a non-finite coordinate");
  if (!to.allFinite()) throw InputError("bound.to", "a finite point", "a non-finite coordinate");
  return (to - from).norm();  // in space: the straight line (no search around 3D obstacles)
}

double end_point_bound(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                       const Eigen::Vector3d& goal, const EndPointBoundOptions& options,
                       const Deadline& deadline) {
  if (start.size() != arms.dof())
    throw InputError("start", std::to_string(arms.dof()) + " joint values", std::to_string(start.size()));
  KinematicsData data(arms);
  compute_positions(arms, start, data);
  return end_point_bound(world, data.points.col(arms.num_points() - 1), goal, options, deadline);
}

}  // namespace varm
