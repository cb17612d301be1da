// Distance queries against brute-force sampling of the boundaries, and the
// validation of obstacle descriptions.

#include "varm/geometry/obstacles.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "varm/error.hpp"

#include "support/sanitize.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;

// Dense samples of an obstacle's boundary, spacing at most `h`.
Points2d boundary_samples(const Obstacle& o, double h) {
  Points2d out;
  if (o.kind == ObstacleKind::Circle) {
    const int n = static_cast<int>(std::ceil(2 * M_PI * o.radius / h));
    for (int i = 0; i < n; ++i) {
      const double t = 2 * M_PI * i / n;
      out.emplace_back(o.points[0] + o.radius * Vector2d(std::cos(t), std::sin(t)));
    }
    return out;
  }
  for (int e = 0; e < o.num_edges(); ++e) {
    const Vector2d a = o.edge_start(e), b = o.edge_end(e);
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / h)));
    for (int i = 0; i <= n; ++i) out.emplace_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return out;
}

// Inside by the winding number (an algorithm independent of `contains`).
bool inside_by_winding(const Obstacle& o, const Vector2d& p) {
  if (o.kind == ObstacleKind::Circle) return (p - o.points[0]).norm() < o.radius;
  if (o.kind != ObstacleKind::Polygon) return false;
  double angle = 0;
  for (int e = 0; e < o.num_edges(); ++e) {
    const Vector2d u = o.edge_start(e) - p, v = o.edge_end(e) - p;
    angle += std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
  }
  return std::abs(angle) > M_PI;
}

std::vector<Obstacle> sample_obstacles() {
  return {
      Obstacle::circle({0.3, -0.2}, 0.25),
      Obstacle::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}),                        // convex, ccw
      Obstacle::polygon({{0, 0}, {0, 1}, {0.4, 1}, {0.4, 0.3}, {0.8, 0.3}, {0.8, 1}, {1.2, 1}, {1.2, 0}}),  // U, cw
      Obstacle::polygon({{0, 0}, {1, 0.2}, {0.3, 0.4}, {0.9, 0.9}, {-0.2, 0.7}}),  // concave
      Obstacle::segment({-0.5, 0.2}, {0.7, 0.9}),
      Obstacle::polyline({{-0.6, -0.4}, {0.1, 0.5}, {0.4, -0.1}, {1.1, 0.6}}),
  };
}

TEST(Obstacles, PointDistanceMatchesBruteForceSampling) {
  const double h = 5e-4;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.8, 1.5);
  int index = 0;
  for (const Obstacle& o : sample_obstacles()) {
    const bool convex = index++ < 2;  // the circle and the square
    const Obstacles set({o});  // valid
    const Points2d samples = boundary_samples(o, h);
    for (int trial = 0; trial < 120; ++trial) {
      const Vector2d p(u(rng), u(rng));
      double brute = INFINITY;
      for (const Vector2d& s : samples) brute = std::min(brute, (p - s).norm());
      const PointProximity r = point_distance(o, p);
      // The sampled minimum is at least the true one and at most h/2 above it.
      EXPECT_LE(std::abs(r.distance), brute + 1e-12) << to_string(o.kind);
      EXPECT_GE(std::abs(r.distance), brute - h) << to_string(o.kind);
      EXPECT_EQ(r.distance < 0, inside_by_winding(o, p)) << to_string(o.kind) << " " << p.transpose();
      EXPECT_NEAR((p - r.closest).norm(), std::abs(r.distance), 1e-12);
      // The closest point lies on the boundary.
      double on = INFINITY;
      for (const Vector2d& s : samples) on = std::min(on, (r.closest - s).norm());
      EXPECT_LT(on, h);
      EXPECT_NEAR(r.away.norm(), 1.0, 1e-12);
      // The signed distance is 1-Lipschitz; for a convex obstacle, moving along
      // `away` increases it by exactly the step.
      const double moved = point_distance(o, p + 1e-3 * r.away).distance;
      EXPECT_LE(std::abs(moved - r.distance), 1e-3 + 1e-12);
      if (convex) {
        EXPECT_NEAR(moved, r.distance + 1e-3, 1e-9) << to_string(o.kind);
      }
    }
  }
}

TEST(Obstacles, SegmentDistanceMatchesSamplingAlongTheSegment) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-0.8, 1.5);
  for (const Obstacle& o : sample_obstacles()) {
    for (int trial = 0; trial < test::sized(150, 40); ++trial) {
      const Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
      const int n = 2000;
      double brute = INFINITY;
      for (int i = 0; i <= n; ++i)
        brute = std::min(brute, std::max(0.0, point_distance(o, a + (b - a) * (double(i) / n)).distance));
      const SegmentProximity r = segment_distance(o, a, b);
      // Distance is 1-Lipschitz along the segment.
      EXPECT_LE(r.distance, brute + 1e-12) << to_string(o.kind);
      EXPECT_GE(r.distance, brute - (b - a).norm() / n) << to_string(o.kind);
      EXPECT_NEAR((r.on_segment - r.on_obstacle).norm(), r.distance, 1e-12);
      EXPECT_LT((closest_point_on_segment(r.on_segment, a, b) - r.on_segment).norm(), 1e-12);
      EXPECT_LE(std::max(0.0, point_distance(o, r.on_obstacle).distance), 1e-12);
    }
  }
}

TEST(Obstacles, SegmentSegmentMatchesSampling) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const Vector2d a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng)), d(u(rng), u(rng));
    const SegmentProximity r = segment_segment(a, b, c, d);
    const int n = 3000;
    double brute = INFINITY;
    for (int i = 0; i <= n; ++i) {
      const Vector2d p = a + (b - a) * (double(i) / n);
      brute = std::min(brute, (p - closest_point_on_segment(p, c, d)).norm());
    }
    EXPECT_LE(r.distance, brute + 1e-12);
    EXPECT_GE(r.distance, brute - (b - a).norm() / n);
    EXPECT_EQ(r.distance == 0.0, segments_intersect(a, b, c, d));
    EXPECT_NEAR((r.on_segment - r.on_obstacle).norm(), r.distance, 1e-12);
  }
  // Touching end to end and collinear overlap count as meeting.
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 0}, {1, 0}, {2, 1}));
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {1.5, 0}, {3, 0}));
}

TEST(Obstacles, SegmentInsideASolidObstacleIsAtDistanceZero) {
  const Obstacle square = Obstacle::polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_EQ(segment_distance(square, {0.2, 0.2}, {0.8, 0.7}).distance, 0.0);
  const Obstacle disc = Obstacle::circle({0, 0}, 1.0);
  EXPECT_EQ(segment_distance(disc, {-0.1, 0}, {0.1, 0.2}).distance, 0.0);
  EXPECT_NEAR(point_distance(disc, {0.5, 0}).distance, -0.5, 1e-15);
}

void expect_error(std::vector<Obstacle> obs, const std::string& field, const std::string& words) {
  try {
    Obstacles set(std::move(obs));
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Obstacles, InvalidObstaclesAreInputErrorsNamingTheObstacle) {
  const Obstacle ok = Obstacle::circle({0, 0}, 1);
  expect_error({ok, Obstacle::circle({0, 0}, 0.0)}, "obstacles[2].circle.radius", "positive");
  expect_error({ok, ok, Obstacle::circle({NAN, 0}, 1)}, "obstacles[3].circle.center", "finite");
  expect_error({Obstacle::segment({1, 1}, {1, 1})}, "obstacles[1].segment", "non-zero length");
  expect_error({Obstacle::polyline({{0, 0}, {1, 0}, {1, 0}})}, "obstacles[1].polyline", "non-zero length");
  expect_error({Obstacle::polygon({{0, 0}, {1, 0}})}, "obstacles[1].polygon", "at least 3");
  expect_error({Obstacle::polygon({{0, 0}, {1, 1}, {2, 2}})}, "obstacles[1].polygon", "non-zero area");
  expect_error({Obstacle::polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}})}, "obstacles[1].polygon", "crossing");
  expect_error({Obstacle::polygon({{0, 0}, {2, 0}, {1, 0}, {1, 1}})}, "obstacles[1].polygon", "crossing");
  const Obstacles good({ok, Obstacle::segment({2, 0}, {2, 0.5})});
  EXPECT_EQ(good.size(), 2);
  EXPECT_NEAR(good.smallest_feature(), 0.5, 1e-15);
  EXPECT_TRUE(good.bounds().contains(Vector2d(2, 0.5)));
  EXPECT_TRUE(good.bounds().contains(Vector2d(-1, -1)));
}

}  // namespace
}  // namespace varm
