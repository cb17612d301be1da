// The final path check: rejects a motion through an obstacle between two
// collision-free waypoints, bounds the motion between checks.

#include "varm/planning/path_check.hpp"

#include <chrono>
#include <random>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"

namespace varm {
namespace {

VirtualArms two_link() { return VirtualArms(test::planar_arm(2, 0.5), {}, Task::planar_xy()); }

Eigen::VectorXd q2(double a, double b) {
  Eigen::VectorXd q(2);
  q << a, b;
  return q;
}

TEST(PathCheck, RejectsAPathThroughAnObstacleBetweenFreeWaypoints) {
  const VirtualArms arms = two_link();
  // A small disc on the x axis; the arm sweeps across it from +0.5 rad to -0.5 rad.
  const Obstacles obs({Obstacle::circle({0.7, 0.0}, 0.02)});
  const std::vector<Eigen::VectorXd> path = {q2(0.5, 0.0), q2(-0.5, 0.0)};
  KinematicsData d(arms);
  for (const auto& q : path) {
    compute_positions(arms, q, d);
    ASSERT_FALSE(in_collision(arms, obs, d));  // both waypoints are free
  }
  const PathCheckResult r = check_path(arms, obs, path);
  EXPECT_FALSE(r.collision_free);
  EXPECT_EQ(r.first_bad_piece, 0);
  EXPECT_LE(r.min_clearance, 0.0);
  // A thin segment obstacle cannot slip through either.
  const Obstacles thin({Obstacle::segment({0.9, -0.001}, {0.9, 0.001})});
  EXPECT_FALSE(check_path(arms, thin, path).collision_free);
  // The same motion around the other way, away from it, passes.
  const std::vector<Eigen::VectorXd> away = {q2(0.5, 0.0), q2(1.5, 0.0)};
  const PathCheckResult ok = check_path(arms, obs, away);
  EXPECT_TRUE(ok.collision_free);
  EXPECT_GT(ok.min_clearance, 0.0);
}

TEST(PathCheck, RejectsSelfCollisionAlongThePath) {
  const VirtualArms arms(test::planar_arm(4, 0.4), {}, Task::planar_xy());
  Eigen::VectorXd a(4), b(4);
  a << 0.0, 2.4, 0.5, 0.0;
  b << 0.0, 2.4, 3.6, 0.0;  // link 3 swings down across link 1 and up again
  const Obstacles none;
  KinematicsData d(arms);
  for (const auto& q : {a, b}) {
    compute_positions(arms, q, d);
    ASSERT_FALSE(in_collision(arms, none, d));
  }
  EXPECT_FALSE(check_path(arms, none, {a, b}).collision_free);
  PathCheckOptions no_self;
  no_self.collision.self_collision = false;
  EXPECT_TRUE(check_path(arms, none, {a, b}, no_self).collision_free);
}

TEST(PathCheck, AcceptedPathsAreFreeAtEveryDenselySampledConfiguration) {
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  const Obstacles obs({Obstacle::circle({0.9, 0.9}, 0.1), Obstacle::segment({-0.6, 0.2}, {-0.6, 1.0}),
                       Obstacle::polygon({{1.2, -0.5}, {1.5, -0.5}, {1.5, 0.0}})});
  std::mt19937 rng(9);
  KinematicsData d(arms);
  int accepted = 0, rejected = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Eigen::VectorXd a = test::random_q(rng, 5, 1.0), b = a + 0.5 * test::random_q(rng, 5, 1.0);
    const PathCheckResult r = check_path(arms, obs, {a, b});
    double brute = INFINITY;
    for (int s = 0; s <= 1500; ++s) {
      compute_positions(arms, a + (b - a) * (s / 1500.0), d);
      brute = std::min(brute, clearance(arms, obs, d));
    }
    if (r.collision_free) {
      EXPECT_GT(brute, 0.0);
      ++accepted;
    } else {
      ++rejected;
    }
    if (brute <= 0.0) {
      EXPECT_FALSE(r.collision_free);
    }
  }
  EXPECT_GT(accepted, 5);
  EXPECT_GT(rejected, 5);
}

TEST(PathCheck, MotionBoundHoldsForEveryPointOfTheArm) {
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  std::mt19937 rng(2);
  KinematicsData da(arms), db(arms);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd qa = test::random_q(rng, 5), qb = qa + 0.2 * test::random_q(rng, 5);
    const double bound = motion_bound(arms, qa, qb);
    compute_positions(arms, qa, da);
    for (int s = 1; s <= 50; ++s) {
      compute_positions(arms, qa + (qb - qa) * (s / 50.0), db);
      // Chord <= arc <= bound for every joint and point (the links are their convex hulls).
      EXPECT_LE((db.joint_positions - da.joint_positions).colwise().norm().maxCoeff(), bound + 1e-12);
      EXPECT_LE((db.points - da.points).colwise().norm().maxCoeff(), bound + 1e-12);
    }
  }
}

TEST(PathCheck, NonFiniteWaypointsFail) {
  const VirtualArms arms = two_link();
  const PathCheckResult r = check_path(arms, Obstacles(), {q2(0, 0), q2(NAN, 0)});
  EXPECT_FALSE(r.collision_free);
  EXPECT_EQ(r.first_bad_piece, 0);
}

TEST(PathCheck, APathPassesExactlyWhenItsStartAndEveryPiecePass) {
  // check_piece is check_path's piece check: the verdict of a piece depends
  // on its two waypoints alone (its last sample is the next waypoint itself).
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  const Obstacles obs({Obstacle::circle({0.9, 0.9}, 0.1), Obstacle::segment({-0.6, 0.2}, {-0.6, 1.0})});
  std::mt19937 rng(4);
  KinematicsData d(arms);
  Eigen::VectorXd q(5);
  const PathCheckOptions o;
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<Eigen::VectorXd> path = {test::random_q(rng, 5, 1.0)};
    for (int w = 0; w < 4; ++w) path.push_back(path.back() + 0.3 * test::random_q(rng, 5, 1.0));
    bool pieces = configuration_clearance(arms, obs, path[0], o, d) > o.resolution;
    int checks = 1;
    for (size_t w = 0; w + 1 < path.size(); ++w) {
      const double ca = configuration_clearance(arms, obs, path[w], o, d);
      const PieceCheckResult full = check_piece(arms, obs, path[w], path[w + 1], ca, o, false, d, q);
      const PieceCheckResult early = check_piece(arms, obs, path[w], path[w + 1], ca, o, true, d, q);
      EXPECT_EQ(full.collision_free, early.collision_free);
      EXPECT_LE(early.checks, full.checks);
      if (full.collision_free) {
        EXPECT_EQ(full.last_free, 1.0);
        EXPECT_EQ(full.end_clearance, configuration_clearance(arms, obs, path[w + 1], o, d));
      }
      pieces = pieces && full.collision_free;
      checks += full.checks;
    }
    const PathCheckResult r = check_path(arms, obs, path, o);
    EXPECT_EQ(r.collision_free, pieces);
    EXPECT_EQ(r.checks, checks);
  }
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// The configuration at `at` along `path` (waypoint index plus fraction), as
// check_path samples it.
Eigen::VectorXd along(const std::vector<Eigen::VectorXd>& path, double at) {
  const size_t w = static_cast<size_t>(at);
  if (w + 1 >= path.size()) return path.back();
  const double s = at - static_cast<double>(w);
  return s >= 1.0 ? path[w + 1] : Eigen::VectorXd(path[w] + (path[w + 1] - path[w]) * s);
}

TEST(PathCheck, SaysWhatSetTheMinClearanceAndWhere) {
  // The arm sweeps past two discs; obstacles[2] (index 1) is the nearer one.
  const VirtualArms arms = two_link();
  const Obstacles obs({Obstacle::circle({0.0, 1.5}, 0.1), Obstacle::circle({1.05, 0.45}, 0.05)});
  const std::vector<Eigen::VectorXd> path = {q2(-0.3, 0.0), q2(0.0, 0.0), q2(0.8, 0.0)};
  const PathCheckResult r = check_path(arms, obs, path);
  ASSERT_TRUE(r.collision_free);
  EXPECT_EQ(r.nearest.obstacle, 1);
  EXPECT_EQ(r.nearest.link, 1);  // the outer link passes nearest to it
  EXPECT_EQ(describe_nearest(r), "link 2 to obstacles[2]");
  // The reported place is where min_clearance was measured, and nothing in the
  // path (densely sampled) comes nearer than the check's resolution below it.
  ASSERT_GE(r.nearest_at, 1.0);  // on the second piece, which turns toward it
  ASSERT_LE(r.nearest_at, 2.0);
  KinematicsData d(arms);
  compute_positions(arms, along(path, r.nearest_at), d);
  const Clearance there = arm_clearance(arms, obs, d);
  EXPECT_NEAR(there.distance, r.min_clearance, 1e-12);
  EXPECT_EQ(there.obstacle, 1);
  double brute = INFINITY;
  for (int s = 0; s <= 2000; ++s) {
    compute_positions(arms, along(path, 2.0 * s / 2000), d);
    brute = std::min(brute, clearance(arms, obs, d));
  }
  EXPECT_LE(brute, r.min_clearance + 1e-12);  // the samples' minimum is a true clearance
  EXPECT_GT(brute, 0.0);

  // Two links: the nearest pair is named by both (1-based, lower first).
  const VirtualArms four(test::planar_arm(4, 0.4), {}, Task::planar_xy());
  Eigen::VectorXd a(4), b(4);
  a << 0.0, 2.4, 0.5, 0.0;
  b << 0.0, 2.4, 1.2, 0.0;  // link 3 swings toward link 1
  const PathCheckResult self = check_path(four, Obstacles(), {a, b});
  ASSERT_EQ(self.nearest.obstacle, -1);
  ASSERT_GE(self.nearest.other_link, 0);
  const int lo = std::min(self.nearest.link, self.nearest.other_link) + 1;
  const int hi = std::max(self.nearest.link, self.nearest.other_link) + 1;
  EXPECT_GE(hi - lo, 2);  // adjacent links are not a pair
  EXPECT_EQ(describe_nearest(self), "links " + std::to_string(lo) + " and " + std::to_string(hi));
  KinematicsData d4(four);
  compute_positions(four, along({a, b}, self.nearest_at), d4);
  EXPECT_NEAR(clearance(four, Obstacles(), d4), self.min_clearance, 1e-12);
  // Nothing to collide with: nothing named.
  EXPECT_EQ(describe_nearest(check_path(arms, Obstacles(), path)), "");
}

TEST(PathCheck, ATinyResolutionEndsAndStillFindsTheCollision) {
  // Issue 18: a 1 m link, a disc of radius 1e-6 in its way and a resolution
  // of 1e-17 m, below the rounding of s: the check looped forever.
  const VirtualArms arms(test::planar_arm(1, 1.0), {}, Task::planar_xy());
  const Obstacles obs({Obstacle::circle({0.9, 0.0}, 1e-6)});
  Eigen::VectorXd a(1), b(1);
  a << 0.1;
  b << -0.1;
  PathCheckOptions o;
  o.resolution = 1e-17;
  const auto t0 = std::chrono::steady_clock::now();
  const PathCheckResult r = check_path(arms, obs, {a, b}, o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(r.collision_free);
  EXPECT_FALSE(r.timed_out);
  EXPECT_EQ(r.first_bad_piece, 0);
  EXPECT_LT(seconds, 60.0);
  // The resolution used is at least min_check_resolution (1e-9 of the arm's size).
  EXPECT_DOUBLE_EQ(min_check_resolution(arms), 1e-9);
  EXPECT_LT(r.checks, 10 * 2e-6 / min_check_resolution(arms) + 1000);
  // Past the rounding of s: a piece of 1e12 rad takes steps below one ulp of s.
  KinematicsData d(arms);
  Eigen::VectorXd q(1), far(1);
  far << 1e12;
  PathCheckOptions soon;
  soon.deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
  const PieceCheckResult p = check_piece(arms, obs, a, far, configuration_clearance(arms, obs, a, soon, d), soon,
                                         false, d, q);
  EXPECT_TRUE(p.timed_out);
  EXPECT_FALSE(p.collision_free);
}

TEST(PathCheck, TheDeadlineEndsTheCheck) {
  // A piece across 1e8 rad needs about 1e9 samples; the deadline ends it.
  const VirtualArms arms = two_link();
  const Obstacles obs({Obstacle::circle({3.0, 0.0}, 0.1)});  // far: samples about 1 m of motion apart
  const std::vector<Eigen::VectorXd> path = {q2(0, 0), q2(0.5, 0.0), q2(1e8, 0.3)};
  for (const double wait : {0.0, 0.05}) {
    PathCheckOptions o;
    const auto t0 = std::chrono::steady_clock::now();
    o.deadline = t0 + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(wait));
    const PathCheckResult r = check_path(arms, obs, path, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(r.timed_out);
    EXPECT_FALSE(r.collision_free);
    EXPECT_EQ(r.first_bad_piece, -1);  // no collision found, only the deadline
    EXPECT_LT(seconds, wait + 2.0);
    EXPECT_GE(r.checks, 1);  // the start is always checked
  }
  // Without a deadline, a short path is checked whole and not timed out.
  const PathCheckResult whole = check_path(arms, obs, {q2(0, 0), q2(0.5, 0.0)});
  EXPECT_FALSE(whole.timed_out);
  EXPECT_TRUE(whole.collision_free);
}

}  // namespace
}  // namespace varm
