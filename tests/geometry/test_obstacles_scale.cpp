// The geometric predicates at every scale (issue 18.1): random and
// near-degenerate segments and circles from 1e-6 m to 1e6 m, anywhere within
// the accepted range, against exact rational arithmetic. The intersection
// test must agree exactly; distances to within a few roundings of the
// operands' magnitudes; no square may overflow.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

// GCC's -Wmaybe-uninitialized misfires inside boost::multiprecision's inlined
// limb code (a known false positive); the rest of the file keeps it.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <boost/multiprecision/cpp_int.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;
using Exact = boost::multiprecision::cpp_rational;

Exact ex(double v) { return Exact(v); }  // every finite double is a rational, exactly

int exact_turn(const Vector2d& a, const Vector2d& b, const Vector2d& c) {
  const Exact det = (ex(b.x()) - ex(a.x())) * (ex(c.y()) - ex(a.y())) -
                    (ex(b.y()) - ex(a.y())) * (ex(c.x()) - ex(a.x()));
  return det > 0 ? 1 : (det < 0 ? -1 : 0);
}

bool exact_on(const Vector2d& a, const Vector2d& b, const Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool exact_intersect(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  const int o1 = exact_turn(a, b, c), o2 = exact_turn(a, b, d), o3 = exact_turn(c, d, a), o4 = exact_turn(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return (o1 == 0 && exact_on(a, b, c)) || (o2 == 0 && exact_on(a, b, d)) || (o3 == 0 && exact_on(c, d, a)) ||
         (o4 == 0 && exact_on(c, d, b));
}

// Squared distance from p to [a, b], exactly.
Exact exact_point_segment2(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Exact dx = ex(b.x()) - ex(a.x()), dy = ex(b.y()) - ex(a.y());
  const Exact px = ex(p.x()) - ex(a.x()), py = ex(p.y()) - ex(a.y());
  const Exact len2 = dx * dx + dy * dy;
  Exact t = len2 == 0 ? Exact(0) : (px * dx + py * dy) / len2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const Exact ex_ = px - t * dx, ey = py - t * dy;
  return ex_ * ex_ + ey * ey;
}

double exact_segment_segment(const Vector2d& a, const Vector2d& b, const Vector2d& c, const Vector2d& d) {
  if (exact_intersect(a, b, c, d)) return 0.0;
  const Exact m = std::min({exact_point_segment2(a, c, d), exact_point_segment2(b, c, d),
                            exact_point_segment2(c, a, b), exact_point_segment2(d, a, b)});
  return static_cast<double>(std::sqrt(static_cast<long double>(m)));
}

double operand_magnitude(std::initializer_list<Vector2d> ps) {
  double m = 0;
  for (const Vector2d& p : ps) m = std::max(m, p.cwiseAbs().maxCoeff());
  return m;
}

// Random cases: a scale 1e-6..1e6 m, an offset anywhere in the range, and
// one of several shapes (generic, an end-point on the other segment as
// rounded, shared end-points, collinear overlaps, one ulp away, T-junctions).
struct CaseGenerator {
  std::mt19937_64 rng{20261215};
  std::uniform_real_distribution<double> unit{-1.0, 1.0};

  double scale() { return std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(rng)); }
  Vector2d offset(double s) {
    switch (rng() % 3) {
      case 0: return Vector2d::Zero();
      case 1: return s * Vector2d(unit(rng), unit(rng)) * 10;
      default: return kMaxCoordinate * 0.5 * Vector2d(unit(rng), unit(rng));
    }
  }
  Vector2d nudge(const Vector2d& p) {
    Vector2d q = p;
    const int k = static_cast<int>(rng() % 4);
    const double inf = std::numeric_limits<double>::infinity();
    if (k == 0) q.x() = std::nextafter(q.x(), inf);
    if (k == 1) q.x() = std::nextafter(q.x(), -inf);
    if (k == 2) q.y() = std::nextafter(q.y(), inf);
    if (k == 3) q.y() = std::nextafter(q.y(), -inf);
    return q;
  }
  void operator()(Vector2d& a, Vector2d& b, Vector2d& c, Vector2d& d) {
    const double s = scale();
    const Vector2d o = offset(s);
    auto rnd = [&] { return Vector2d(o + s * Vector2d(unit(rng), unit(rng))); };
    a = rnd();
    b = rnd();
    c = rnd();
    d = rnd();
    const double t = std::uniform_real_distribution<double>(-0.2, 1.2)(rng);
    switch (rng() % 7) {
      case 0: break;                                                   // generic
      case 1: c = a + t * (b - a); break;                              // c on line ab, rounded
      case 2: c = a + t * (b - a); c = nudge(c); break;                // and one ulp off
      case 3: c = b; break;                                            // shared end-point
      case 4: c = a + t * (b - a); d = a + (t + 0.5) * (b - a); break;  // collinear (as rounded)
      case 5: c = nudge(b); break;                                     // end-points one ulp apart
      default: {                                                       // T: c on ab, d off it
        c = a + 0.5 * (b - a);
        d = c + Vector2d(-(b - a).y(), (b - a).x());
      }
    }
  }
};

TEST(ObstaclesScale, SegmentsIntersectAgreesWithExactArithmeticFromMicrometresToMegametres) {
  CaseGenerator gen;
  int intersecting = 0;
  for (int i = 0; i < 4000; ++i) {
    Vector2d a, b, c, d;
    gen(a, b, c, d);
    const bool ref = exact_intersect(a, b, c, d);
    intersecting += ref;
    ASSERT_EQ(segments_intersect(a, b, c, d), ref)
        << "case " << i << ": [" << a.transpose() << "] [" << b.transpose() << "] vs [" << c.transpose() << "] ["
        << d.transpose() << "]";
    ASSERT_EQ(segments_intersect(c, d, a, b), ref) << "case " << i << " (swapped)";
  }
  // Both answers occur often enough for the agreement to mean something.
  EXPECT_GT(intersecting, 400);
  EXPECT_LT(intersecting, 3600);
}

TEST(ObstaclesScale, SegmentDistanceIsWithinRoundingOfTheExactDistance) {
  CaseGenerator gen;
  for (int i = 0; i < 3000; ++i) {
    Vector2d a, b, c, d;
    gen(a, b, c, d);
    const double ref = exact_segment_segment(a, b, c, d);
    const SegmentProximity s = segment_segment(a, b, c, d);
    // Relative to the operands: their coordinates' size (the far offset) bounds the rounding.
    const double tol = 16 * std::numeric_limits<double>::epsilon() * operand_magnitude({a, b, c, d});
    ASSERT_NEAR(s.distance, ref, tol) << "case " << i;
    if (ref == 0.0) {
      ASSERT_EQ(s.distance, 0.0) << "case " << i << ": crossing segments must be at distance 0";
    }
    // The reported points are on their segments (to rounding) and as far apart as reported.
    ASSERT_NEAR((s.on_segment - s.on_obstacle).norm(), s.distance, tol) << "case " << i;
    ASSERT_LE(std::sqrt(static_cast<double>(exact_point_segment2(s.on_segment, a, b))), tol) << "case " << i;
    ASSERT_LE(std::sqrt(static_cast<double>(exact_point_segment2(s.on_obstacle, c, d))), tol) << "case " << i;
  }
}

TEST(ObstaclesScale, CircleDistanceAndContainmentAgreeWithExactArithmetic) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int i = 0; i < 3000; ++i) {
    const double s = std::pow(10.0, std::uniform_real_distribution<double>(-6, 6)(rng));
    const Vector2d o = (i % 2 ? 0.5 * kMaxCoordinate : 10 * s) * Vector2d(unit(rng), unit(rng));
    const Vector2d center = o + s * Vector2d(unit(rng), unit(rng));
    const double r = s * (0.01 + std::abs(unit(rng)));
    const Vector2d p = o + 2 * s * Vector2d(unit(rng), unit(rng));
    const Obstacle circle = Obstacle::circle(center, r);
    const Exact dx = ex(p.x()) - ex(center.x()), dy = ex(p.y()) - ex(center.y());
    const double ref = static_cast<double>(std::sqrt(static_cast<long double>(dx * dx + dy * dy)) - r);
    const double tol = 8 * std::numeric_limits<double>::epsilon() * operand_magnitude({p, center, Vector2d(r, 0)});
    ASSERT_NEAR(point_distance(circle, p).distance, ref, tol) << "case " << i;
    if (std::abs(ref) > tol) {
      ASSERT_EQ(contains(circle, p), ref < 0) << "case " << i;
    }
    // A segment from p to the centre's far side: inside or crossing, so at distance 0.
    ASSERT_EQ(segment_distance(circle, p, center + (center - p)).distance, 0.0) << "case " << i;
  }
}

// The reproduction of issue 18.1 in the predicates themselves: a link of the
// Fig. 6a arm crosses x = 0.9, and a wall x = 0.9 that is 2e15 m long was
// missed (the collinearity tolerance grew with the squared length).
TEST(ObstaclesScale, ALinkCrossingAVeryLongWallIsAtDistanceZero) {
  const Vector2d a(0.5, 0.2), b(1.3, 0.7);
  for (double half : {1.0, 1e6, 1e12, 1e13, 1e15, 1e100}) {
    SCOPED_TRACE(half);
    const Vector2d c(0.9, -half), d(0.9, half);
    EXPECT_TRUE(segments_intersect(a, b, c, d));
    EXPECT_EQ(segment_segment(a, b, c, d).distance, 0.0);
    EXPECT_EQ(segment_distance(Obstacle::segment(c, d), a, b).distance, 0.0);
  }
}

// Squares of 1e155 overflow: a circle that holds the arm was ignored.
TEST(ObstaclesScale, HugeCirclesDoNotOverflow) {
  const Obstacle huge = Obstacle::circle({0.9, 1e155}, 1e155);
  const Vector2d inside(0.9, 1e154), outside(0.9, -1e145);  // 1e-10 of the radius: resolvable
  EXPECT_TRUE(contains(huge, inside));
  EXPECT_FALSE(contains(huge, outside));
  EXPECT_LT(point_distance(huge, inside).distance, 0.0);
  EXPECT_TRUE(std::isfinite(point_distance(huge, inside).distance));
  EXPECT_EQ(segment_distance(huge, Vector2d(0.5, 1e154), Vector2d(1.3, 1e154)).distance, 0.0);
  // Far apart at 1e200: the boxes and the closest point computations stay finite.
  const Vector2d far(1e200, 1e200);
  EXPECT_TRUE(boxes_apart(Vector2d::Zero(), Vector2d::Zero(), far, far, 1e200));
  EXPECT_FALSE(boxes_apart(Vector2d::Zero(), Vector2d::Zero(), far, far, 1.5e200));
  EXPECT_NEAR(segment_segment({0, 0}, {1, 0}, far, far + Vector2d(1e200, 0)).distance / 1e200, std::sqrt(2.0), 1e-12);
  EXPECT_EQ(closest_point_on_segment({0.5e200, 1}, {0, 0}, {1e200, 0}), Vector2d(0.5e200, 0));
  EXPECT_DOUBLE_EQ(stable_norm(Vector2d(3e200, 4e200)), 5e200);
  EXPECT_DOUBLE_EQ(stable_norm(Vector2d(3e-200, 4e-200)), 5e-200);
}

// Tiny geometry (1e-300) still decides crossings exactly.
TEST(ObstaclesScale, TinySegmentsStillIntersectExactly) {
  const double u = 1e-300;
  EXPECT_TRUE(segments_intersect({0, 0}, {2 * u, 2 * u}, {0, 2 * u}, {2 * u, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {2 * u, 2 * u}, {3 * u, 0}, {5 * u, 0}));
  EXPECT_EQ(segment_segment({0, 0}, {2 * u, 2 * u}, {0, 2 * u}, {2 * u, 0}).distance, 0.0);
}

TEST(ObstaclesScale, CoordinatesBeyondTheRangeAreRefusedNamingIt) {
  auto message = [](std::vector<Obstacle> o) {
    try {
      Obstacles checked(std::move(o));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string wall = message({Obstacle::segment({0.9, -1e15}, {0.9, 1e15})});
  EXPECT_NE(wall.find("obstacles[1].segment[1]"), std::string::npos) << wall;
  EXPECT_NE(wall.find("1e6 m"), std::string::npos) << wall;
  const std::string circle = message({Obstacle::circle({0.9, 1e155}, 1e155)});
  EXPECT_NE(circle.find("obstacles[1].circle.center"), std::string::npos) << circle;
  const std::string radius = message({Obstacle::circle({0, 0}, 2e6)});
  EXPECT_NE(radius.find("obstacles[1].circle.radius"), std::string::npos) << radius;
  EXPECT_EQ(message({Obstacle::segment({0.9, -1e6}, {0.9, 1e6}), Obstacle::circle({-1e6, 0}, 1e6)}), "");
}

}  // namespace
}  // namespace varm
