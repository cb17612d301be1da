// The end-point lower bound: at least the straight line and equal to it when
// the segment is free, symmetric, the exact shortest path around a square,
// bracketed around a circle, and never above the end-point length of a path
// that the planners find on the bench scenes.

#include "varm/planning/end_point_bound.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/sanitize.hpp"

#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;

Obstacles bound_square(double h) {
  return Obstacles({Obstacle::polygon({{-h, -h}, {h, -h}, {h, h}, {-h, h}})});
}

// The length around a circle of radius r at the origin from (-d, 0) to (d, 0):
// two tangents and the arc between their touching points.
double around_circle(double d, double r) {
  return 2 * std::sqrt(d * d - r * r) + r * (EIGEN_PI - 2 * std::acos(r / d));
}

TEST(EndPointBound, StraightLineWhenTheSegmentIsFree) {
  const Vector2d a(-2, 0.3), b(2.5, -0.4);
  EXPECT_DOUBLE_EQ(end_point_bound(Obstacles(), a, b), (b - a).norm());
  // Obstacles beside the segment, one touching it along an edge.
  const Obstacles beside({Obstacle::circle({0, 2}, 0.5), Obstacle::polygon({{-1, -3}, {1, -3}, {0, -2}}),
                          Obstacle::segment({3, 3}, {4, 4})});
  EXPECT_DOUBLE_EQ(end_point_bound(beside, a, b), (b - a).norm());
  const Obstacles square = bound_square(1);
  EXPECT_DOUBLE_EQ(end_point_bound(square, {-3, 1}, {3, 1}), 6.0);  // along the top edge
  EXPECT_DOUBLE_EQ(end_point_bound(square, {-1, -1}, {1, 1}), 4.0) << "the diagonal is inside: along two edges";
}

TEST(EndPointBound, AroundASquareIsTheExactShortestPath) {
  const Obstacles square = bound_square(1);
  // Symmetric: over either pair of corners.
  EXPECT_NEAR(end_point_bound(square, {-3, 0}, {3, 0}), 2 * std::hypot(2.0, 1.0) + 2, 1e-12);
  // Not symmetric: the shorter of the routes over the top and under the bottom.
  const Vector2d a(-3, -0.5), b(3, 0.8);
  const Vector2d tl(-1, 1), tr(1, 1), bl(-1, -1), br(1, -1);
  const double top = (tl - a).norm() + 2 + (b - tr).norm(), bottom = (bl - a).norm() + 2 + (b - br).norm();
  EXPECT_NEAR(end_point_bound(square, a, b), std::min(top, bottom), 1e-12);
  // One corner: the segment from c to d cuts corner (1, -1) off.
  const Vector2d c(-0.2, -2), d(2, 0.2);
  EXPECT_NEAR(end_point_bound(square, c, d), (br - c).norm() + (d - br).norm(), 1e-12);
}

TEST(EndPointBound, AroundACircleItIsBetweenTheInscribedAndTheCircle) {
  const double r = 1, d = 3;
  const Obstacles circle({Obstacle::circle({0, 0}, r)});
  for (const int sides : {8, 64}) {
    EndPointBoundOptions o;
    o.circle_sides = sides;
    const double b = end_point_bound(circle, {-d, 0}, {d, 0}, o);
    EXPECT_LE(b, around_circle(d, r) + 1e-12) << sides;
    // The polygon contains the circle of radius r cos(pi / n).
    EXPECT_GE(b, around_circle(d, r * std::cos(EIGEN_PI / sides)) - 1e-12) << sides;
  }
}

TEST(EndPointBound, AThinWallIsPassedAtItsEnd) {
  const Obstacles wall({Obstacle::segment({0, -1}, {0, 1})});
  const double b = end_point_bound(wall, {-1, 0}, {1, 0});
  EXPECT_GE(b, 2 * std::sqrt(2.0));
  EXPECT_LE(b, 2 * std::sqrt(2.0) + 1e-3);
  // A polyline through the line from a to b, at its middle vertex too.
  const Obstacles bent({Obstacle::polyline({{0, -1}, {0, 0}, {0.2, 1}})});
  EXPECT_GT(end_point_bound(bent, {-1, 0}, {1, 0}), 2.0 + 1e-3);
}

TEST(EndPointBound, AtLeastTheStraightLineAndSymmetric) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  const Obstacles obs({Obstacle::circle({0.5, 0.5}, 0.4), Obstacle::polygon({{-1, -1}, {0, -1.2}, {-0.5, 0}}),
                       Obstacle::polygon({{0.5, -1}, {1.5, -1}, {1.5, 0}, {1.0, -0.5}, {0.5, 0}}),
                       Obstacle::polyline({{-1.5, 0.5}, {-0.5, 1.0}, {-1.0, 1.6}}),
                       Obstacle::segment({1, 1.5}, {2, 1})});
  int around = 0;
  for (int k = 0; k < 100; ++k) {
    const Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
    bool free_ends = true;
    for (const Obstacle& o : obs.all()) free_ends = free_ends && !contains(o, a) && !contains(o, b);
    if (!free_ends) continue;
    const double ab = end_point_bound(obs, a, b), ba = end_point_bound(obs, b, a);
    EXPECT_GE(ab, (b - a).norm());
    EXPECT_NEAR(ab, ba, 1e-9 * (1 + ab));
    EXPECT_TRUE(std::isfinite(ab));
    around += ab > (b - a).norm() + 1e-9;
  }
  EXPECT_GT(around, 10);  // the obstacles were in the way often
}

TEST(EndPointBound, ADeadlineGivesAWeakerBoundStill) {
  const Obstacles square = bound_square(1);
  const Vector2d a(-3, -0.5), b(3, 0.8);
  const double full = end_point_bound(square, a, b), cut = end_point_bound(square, a, b, {}, Deadline::in(0.0));
  EXPECT_GE(cut, (b - a).norm());
  EXPECT_LE(cut, full);
}

TEST(EndPointBound, SpatialWorldsAndBadInput) {
  EndPointBoundOptions bad;
  bad.circle_sides = 2;
  EXPECT_THROW(end_point_bound(Obstacles(), {0, 0}, {1, 0}, bad), InputError);
  bad = {};
  bad.thickness = 0;
  EXPECT_THROW(end_point_bound(Obstacles(), {0, 0}, {1, 0}, bad), InputError);
  EXPECT_THROW(end_point_bound(Obstacles(), {0, NAN}, {1, 0}), InputError);
}

// A property over real plans: no path that a planner finds (and the final
// check accepts) has a shorter end-point trace than the bound between its
// end-points; the bound to the goal is symmetric there too.
// OMPL's search on these scenes, bounded by a count (a search that finds a
// path stops at its first one, long before).
constexpr long long kEndPointBoundSearchIterations = 200000;

TEST(EndPointBound, NoPlannedPathOnTheBenchScenesIsShorter) {
  int paths = 0;
  // Under ASan + UBSan three of the five scenes (the slowest ASan test with all five).
  std::vector<const char*> names = {"wall-00", "passage-01", "random-00", "channel-01", "random-01"};
  names.resize(static_cast<size_t>(test::sized(5, 3)));
  for (const char* name : names) {
    const io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/bench/" + name + ".yaml");
    const PlannerOptions po = s.planner.local;
    const Obstacles obstacles = s.obstacles;
    const World world = planar_world(obstacles, po);
    KinematicsData data(s.arms);
    const auto tip = [&](const Eigen::VectorXd& q) -> Vector2d {
      compute_positions(s.arms, q, data);
      return data.points.col(s.arms.num_points() - 1).head<2>();
    };
    const double to_goal = end_point_bound(s.arms, world, s.start, planar_goal(s.goal));
    EXPECT_NEAR(to_goal, end_point_bound(obstacles, s.goal, tip(s.start)), 1e-9 * (1 + to_goal)) << name;
    EXPECT_GE(to_goal, (s.goal - tip(s.start)).norm()) << name;
    for (const bool local_first : {true, false})
      for (const bool simplify : {true, false}) {
        if (local_first && !simplify) continue;
        HybridOptions h;
        h.local = po;
        // Counts end every phase (the local planner's steps, the goal
        // configurations' seeds, OMPL's iterations, the shortening's attempts),
        // not the clock: 2 s once cut a hybrid run short under ASan (9 paths of 10).
        h.global.max_iterations = kEndPointBoundSearchIterations;
        h.local_first = local_first;
        h.global.simplify = simplify;
        const HybridResult r = plan_hybrid(s.arms, world, s.start, planar_goal(s.goal), h);
        if (!r.plan.reached()) continue;
        ASSERT_TRUE(r.plan.check.collision_free) << name;
        ++paths;
        const double length = end_point_path_length(s.arms, r.plan.path);
        EXPECT_LE(end_point_bound(obstacles, tip(r.plan.path.front()), tip(r.plan.path.back())), length)
            << name << (local_first ? " hybrid" : simplify ? " rrt_connect" : " rrt_connect_raw");
      }
  }
  EXPECT_GE(paths, 2 * static_cast<int>(names.size()));
}

}  // namespace
}  // namespace varm
