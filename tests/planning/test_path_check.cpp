// The final path check: rejects a motion through an obstacle between two
// collision-free waypoints, bounds the motion between checks.

#include "varm/planning/path_check.hpp"
#include "varm/planning/planar.hpp"

#include <chrono>
#include <random>
#include <type_traits>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "support/sanitize.hpp"
#include "support/spatial_scenes.hpp"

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

// One result type for planar and spatial checks: a planar check reports its
// nearest pair in 3D, z = 0, the same as the planar forwarder's.
TEST(PathCheck, PlanarResultIsTheSpatialTypeWithZeroZ) {
  static_assert(std::is_same<decltype(PathCheckResult::nearest), ArmClearance>::value, "one result type");
  static_assert(std::is_same<decltype(PieceCheckResult::nearest), ArmClearance>::value, "one result type");
  const VirtualArms arms = two_link();
  const Obstacles obs({Obstacle::circle({0.7, 0.3}, 0.02)});
  const std::vector<Eigen::VectorXd> path = {q2(-0.5, 0.0), q2(0.0, 0.0)};
  const PathCheckResult r = check_path(arms, World(obs, {}), path);
  ASSERT_GE(r.nearest.link, 0);
  EXPECT_EQ(r.nearest.obstacle, 0);
  EXPECT_EQ(r.nearest.on_link.z(), 0.0);
  EXPECT_EQ(r.nearest.on_other.z(), 0.0);
  const PathCheckResult f = check_path(arms, obs, path);  // planar.hpp
  EXPECT_EQ(f.min_clearance, r.min_clearance);
  EXPECT_EQ(f.checks, r.checks);
  EXPECT_EQ(f.nearest_at, r.nearest_at);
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
  // Under ASan + UBSan the first 20 of the 60 seeded trials.
  for (int trial = 0; trial < test::sized(60, 20); ++trial) {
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
  const PieceCheckResult p = check_piece(arms, obs, a, far, configuration_clearance(arms, obs, a, soon, d), soon,
                                         false, d, q, Deadline::in(0.05));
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
    const PathCheckResult r = check_path(arms, obs, path, o, Deadline::after(t0, wait));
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

// Spatial arms among 3D shapes (issue 13, item 6).
namespace varm {
namespace {

// A random point of primitive p (surface or inside) in its link's frame.
Eigen::Vector3d point_of_primitive(std::mt19937& rng, const LinkPrimitive& prim) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), f(0.0, 1.0);
  const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  const double depth = f(rng) < 0.5 ? 1.0 : f(rng);  // half on the surface
  return prim.a + f(rng) * (prim.b - prim.a) + depth * prim.radius * dir;
}

// motion_bound for the whole arm, LinkMotionBounds (arm_collision.hpp) per link.
TEST(PathCheck3d, MotionBoundHoldsForEveryPointOfThePrimitives) {
  std::mt19937 rng(21);
  const Chain panda = test::panda_like_chain();
  std::vector<std::pair<Chain, ArmCollisionModel>> arms_and_models;
  arms_and_models.emplace_back(panda, ArmCollisionModel(panda, {0.05}));
  arms_and_models.emplace_back(panda, test::panda_with_hand(panda));
  for (int c = 0; c < 6; ++c) {
    // Random spatial chains (prismatic joints too), with primitives off the links' axes.
    const Chain chain = test::random_chain(rng, 5, false);
    std::vector<std::vector<LinkPrimitive>> prims(5);
    std::uniform_real_distribution<double> u(-0.3, 0.3);
    for (auto& link : prims) {
      link.push_back(LinkPrimitive::capsule({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 0.1 + u(rng) / 3));
      link.push_back(LinkPrimitive::sphere({u(rng), u(rng), u(rng)}, 0.05));
    }
    arms_and_models.emplace_back(chain, ArmCollisionModel::with_primitives(chain, prims));
    arms_and_models.emplace_back(chain, ArmCollisionModel(chain, {0.02}));
  }
  for (const auto& [chain, model] : arms_and_models) {
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    KinematicsData d0(arms), d1(arms);
    const LinkMotionBounds per_link(chain, model);
    Eigen::VectorXd link_bound(chain.dof());
    double tightest = 0.0, tightest_link = 0.0;  // the largest ratios of a displacement to its bounds
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::VectorXd qa = test::random_q(rng, chain.dof(), 1.5);
      const Eigen::VectorXd qb = qa + test::random_q(rng, chain.dof(), trial % 2 ? 0.05 : 1.0);
      const double bound = motion_bound(arms, model, qa, qb);
      per_link.compute(qa, qb, link_bound);
      // The arm-wide bound holds every link's; the first link moves with its own joint alone.
      EXPECT_LE(link_bound.maxCoeff(), bound * (1 + 1e-12));
      const double turn0 = std::abs(qb[0] - qa[0]);
      EXPECT_DOUBLE_EQ(link_bound[0], chain.link(0).joint == JointType::Revolute ? turn0 * model.link_reach(0) : turn0);
      for (int sample = 0; sample < 20; ++sample) {
        const double s0 = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        const double s1 = std::uniform_real_distribution<double>(s0, 1.0)(rng);
        compute_positions(arms, qa + (qb - qa) * s0, d0);
        compute_positions(arms, qa + (qb - qa) * s1, d1);
        for (int p = 0; p < model.num_primitives(); ++p) {
          const Eigen::Vector3d local = point_of_primitive(rng, model.primitive(p));
          const size_t k = static_cast<size_t>(model.primitive_link(p));
          const double moved = (d1.frames[k] * local - d0.frames[k] * local).norm();
          // Chord <= arc <= (s1 - s0) * bound: no point moves further on any part of the piece.
          ASSERT_LE(moved, (s1 - s0) * bound * (1 + 1e-12) + 1e-15);
          ASSERT_LE(moved, (s1 - s0) * link_bound[static_cast<Eigen::Index>(k)] * (1 + 1e-12) + 1e-15);
          if (s1 - s0 > 1e-3) {
            tightest = std::max(tightest, moved / ((s1 - s0) * bound));
            tightest_link = std::max(tightest_link, moved / ((s1 - s0) * link_bound[static_cast<Eigen::Index>(k)]));
          }
        }
      }
    }
    EXPECT_GT(tightest, 0.05);  // and the bounds are not vacuous
    EXPECT_GT(tightest_link, tightest);
  }
}

// Joint 1 of the Panda-like arm turned to `angle` from a bent pose.
Eigen::VectorXd panda_pose(double angle) {
  Eigen::VectorXd q(7);
  q << angle, 0.3, 0.0, -1.8, 0.0, 2.0, 0.8;
  return q;
}

TEST(PathCheck3d, RejectsAPathThatGrazesAnObstacleBetweenFreeWaypoints) {
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  // A 2 mm sphere and a 1 mm plate where the tip passes at angle 0, swept from -0.4 to 0.4 rad.
  compute_positions(arms, panda_pose(0.0), kin);
  const Eigen::Vector3d tip = kin.frames[6] * model.primitive(6).b;  // the far end of link 7's axis
  const std::vector<Eigen::VectorXd> path = {panda_pose(-0.4), panda_pose(0.4)};
  for (const Shapes& shapes : {Shapes({Shape::sphere(tip, 0.002)}),
                               Shapes({Shape::box(tip, Eigen::Vector3d(0.1, 0.001, 0.1))})}) {
    for (const Eigen::VectorXd& q : path) {
      compute_positions(arms, q, kin);
      ASSERT_GT(arm_clearance_3d(model, shapes, kin, work).distance, 0.01);  // the waypoints are free
    }
    const PathCheckResult r = check_path(arms, model, shapes, path);
    EXPECT_FALSE(r.collision_free);
    EXPECT_EQ(r.first_bad_piece, 0);
    EXPECT_LE(r.min_clearance, 0.0);
    EXPECT_EQ(describe_nearest(r), "link 7 to obstacles[1]");
    // The same turn away from it is certified.
    const PathCheckResult away = check_path(arms, model, shapes, {panda_pose(0.4), panda_pose(1.4)});
    EXPECT_TRUE(away.collision_free);
    EXPECT_GT(away.min_clearance, 0.0);
  }
}

TEST(PathCheck3d, AcceptedPathsAreFreeAtEveryDenselySampledConfiguration) {
  std::mt19937 rng(22);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  int accepted = 0, rejected = 0;
  // Under ASan + UBSan the first 20 of the 60 seeded trials.
  for (int trial = 0; trial < test::sized(60, 20); ++trial) {
    const Shapes shapes = test::random_shapes(rng, 8);
    const Eigen::VectorXd a = test::random_within_limits(rng, chain);
    const Eigen::VectorXd b = a + 0.3 * test::random_q(rng, 7, 1.0);
    const PathCheckResult r = check_path(arms, model, shapes, {a, b});
    double brute = INFINITY;
    for (int s = 0; s <= 1000; ++s) {
      compute_positions(arms, a + (b - a) * (s / 1000.0), kin);
      brute = std::min(brute, arm_clearance_3d(model, shapes, kin, work).distance);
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

TEST(PathCheck3d, APathPassesExactlyWhenItsStartAndEveryPiecePass) {
  std::mt19937 rng(23);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  Eigen::VectorXd q(7);
  const PathCheckOptions o;
  for (int trial = 0; trial < 20; ++trial) {
    const Shapes shapes = test::random_shapes(rng, 6);
    std::vector<Eigen::VectorXd> path = {test::random_within_limits(rng, chain)};
    for (int w = 0; w < 3; ++w) path.push_back(path.back() + 0.2 * test::random_q(rng, 7, 1.0));
    bool pieces = configuration_nearest(arms, model, shapes, path[0], kin, work).distance > o.resolution;
    int checks = 1;
    for (size_t w = 0; w + 1 < path.size(); ++w) {
      const double ca = configuration_nearest(arms, model, shapes, path[w], kin, work).distance;
      const PieceCheckResult full = check_piece(arms, model, shapes, path[w], path[w + 1], ca, o, false, kin, work, q);
      const PieceCheckResult early = check_piece(arms, model, shapes, path[w], path[w + 1], ca, o, true, kin, work, q);
      EXPECT_EQ(full.collision_free, early.collision_free);
      EXPECT_LE(early.checks, full.checks);
      pieces = pieces && full.collision_free;
      checks += full.checks;
    }
    const PathCheckResult r = check_path(arms, model, shapes, path, o);
    EXPECT_EQ(r.collision_free, pieces);
    EXPECT_EQ(r.checks, checks);
  }
}

TEST(PathCheck3d, TheDeadlineEndsTheCheck) {
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model(chain, {0.04}, {{2, 4}});
  const Shapes far({Shape::sphere({3.0, 0.0, 0.0}, 0.1)});
  Eigen::VectorXd huge = panda_pose(0.0);
  huge[0] = 1e8;  // about 1e9 samples
  for (const double wait : {0.0, 0.05}) {
    PathCheckOptions o;
    const auto t0 = std::chrono::steady_clock::now();
    const PathCheckResult r = check_path(arms, model, far, {panda_pose(0.0), panda_pose(0.3), huge}, o, Deadline::after(t0, wait));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_TRUE(r.timed_out);
    EXPECT_FALSE(r.collision_free);
    EXPECT_EQ(r.first_bad_piece, -1);
    EXPECT_LT(seconds, wait + 2.0);
    EXPECT_GE(r.checks, 1);
  }
}

// A handoff ends the exact samples at the first one above its clearance that
// it accepts: those samples are check_piece's own up to there, it is asked
// only of samples above `above` before b, and one that accepts nothing
// changes nothing.
TEST(PathCheck3d, AHandoffTakesTheRestOfThePieceAtTheFirstSampleItAccepts) {
  std::mt19937 rng(29);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  Eigen::VectorXd q(7);
  const PathCheckOptions o;
  struct Asked {
    KinematicsData* kin;
    ArmCollisionData* work;
    const VirtualArms* arms;
    const ArmCollisionModel* model;
    const Shapes* shapes;
    int calls = 0;
    int accept_at = 0;  // accepts its accept_at-th call (from 1); 0: none
    double lowest = std::numeric_limits<double>::infinity();
  };
  const auto ask = [](const void* context, const Eigen::VectorXd& config) {
    auto* a = const_cast<Asked*>(static_cast<const Asked*>(context));
    ++a->calls;
    a->lowest = std::min(a->lowest, configuration_nearest(*a->arms, *a->model, *a->shapes, config, *a->kin, *a->work).distance);
    return a->calls == a->accept_at;
  };
  int handed = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Shapes shapes = test::random_shapes(rng, 6);
    const Eigen::VectorXd a = test::random_within_limits(rng, chain);
    const Eigen::VectorXd b = a + 0.3 * test::random_q(rng, 7, 1.0);
    const double ca = configuration_nearest(arms, model, shapes, a, kin, work).distance;
    if (!(ca > o.resolution)) continue;
    const PieceCheckResult plain = check_piece(arms, model, shapes, a, b, ca, o, true, kin, work, q);
    EXPECT_LT(plain.handed_off, 0.0);
    KinematicsData kin2(arms);
    ArmCollisionData work2(model);
    Asked none{&kin2, &work2, &arms, &model, &shapes};
    const PieceHandoff h_none{0.01, ask, &none};
    const PieceCheckResult same = check_piece(arms, model, shapes, a, b, ca, o, true, kin, work, q, {}, &h_none);
    EXPECT_EQ(same.collision_free, plain.collision_free);
    EXPECT_EQ(same.checks, plain.checks);
    EXPECT_LT(same.handed_off, 0.0);
    EXPECT_GT(none.lowest, 0.01);  // asked only above `above`
    if (none.calls < 2) continue;
    Asked second{&kin2, &work2, &arms, &model, &shapes};
    second.accept_at = 2;
    const PieceHandoff h_second{0.01, ask, &second};
    const PieceCheckResult r = check_piece(arms, model, shapes, a, b, ca, o, true, kin, work, q, {}, &h_second);
    EXPECT_TRUE(r.collision_free);
    EXPECT_GT(r.handed_off, 0.0);
    EXPECT_LT(r.handed_off, 1.0);
    EXPECT_LT(r.checks, plain.checks);
    EXPECT_EQ(second.calls, 2);
    // q holds the configuration at handed_off.
    EXPECT_LT((q - (a + (b - a) * r.handed_off)).lpNorm<Eigen::Infinity>(), 1e-12);
    ++handed;
  }
  EXPECT_GT(handed, 0);
}


// The least clearance over 2000 evenly spaced configurations of the motion
// a -> b (its end included): the reference an accepted piece must keep above 0.
static double densely_sampled_clearance(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                                 const Eigen::VectorXd& a, const Eigen::VectorXd& b, KinematicsData& kin,
                                 ArmCollisionData& work) {
  double least = INFINITY;
  for (int i = 1; i <= 2000; ++i)
    least = std::min(least, configuration_nearest(arms, model, shapes, a + (b - a) * (i / 2000.0), kin, work).distance);
  return least;
}
// Per-link conservative advancement is sound: on random chains (prismatic
// joints too) and Panda models among random shapes, every piece that
// check_piece accepts is free at 2000 configurations spread along it (a
// rule that steps by the slowest link's bound, or by the largest step of
// any link, accepts pieces through obstacles here).
TEST(PathCheck3d, PiecesAcceptedPerLinkAreFreeAtEveryDenselySampledConfiguration) {
  std::mt19937 rng(2929);
  const Chain panda = test::panda_like_chain();
  std::vector<std::pair<Chain, ArmCollisionModel>> arms_and_models;
  arms_and_models.emplace_back(panda, test::panda_with_hand(panda));
  arms_and_models.emplace_back(panda, ArmCollisionModel(panda, {0.03}, {{2, 4}}));
  for (int c = 0; c < 4; ++c) {
    const Chain chain = test::random_chain(rng, 5, false);
    std::vector<std::vector<LinkPrimitive>> prims(5);
    std::uniform_real_distribution<double> u(-0.2, 0.2);
    for (auto& link : prims) {
      link.push_back(LinkPrimitive::capsule({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 0.04 + u(rng) / 10));
      link.push_back(LinkPrimitive::sphere({u(rng), u(rng), u(rng)}, 0.03));
    }
    arms_and_models.emplace_back(chain, ArmCollisionModel::with_primitives(chain, prims));
  }
  const PathCheckOptions o;
  const int trials = test::sized(60, 15);  // per model
  int accepted = 0, near_misses = 0, rejected = 0;
  for (const auto& [chain, model] : arms_and_models) {
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    KinematicsData kin(arms);
    ArmCollisionData work(model);
    Eigen::VectorXd q(chain.dof());
    for (int trial = 0; trial < trials; ++trial) {
      const Shapes shapes = test::random_shapes(rng, 10);
      const Eigen::VectorXd a = test::random_q(rng, chain.dof(), 1.5);
      const Eigen::VectorXd b = a + test::random_q(rng, chain.dof(), trial % 3 ? 0.5 : 0.1);
      const double ca = configuration_nearest(arms, model, shapes, a, kin, work).distance;
      if (!(ca > o.resolution)) continue;
      const PieceCheckResult p = check_piece(arms, model, shapes, a, b, ca, o, true, kin, work, q);
      if (!p.collision_free) {
        ++rejected;
        continue;
      }
      ++accepted;
      const double brute = densely_sampled_clearance(arms, model, shapes, a, b, kin, work);
      EXPECT_GT(brute, 0.0) << "trial " << trial << ": accepted with " << p.checks << " samples";
      near_misses += brute < 0.02;
    }
  }
  // The set tests something: of 6 x 60 trials (fewer in sanitizer builds)
  // more than 40 accepted, 10 rejected and 5 near misses, in proportion.
  EXPECT_GT(accepted, 40 * trials / 60);
  EXPECT_GT(rejected, 10 * trials / 60);
  EXPECT_GT(near_misses, 5 * trials / 60);  // pieces that pass close to something
}

// Where a slow link is near an obstacle and the fast ones are far from
// everything, the per-link rule needs far fewer samples than the arm-wide one
// (max(res, (c - res) / 2) / motion_bound from the arm's clearance c): the
// Panda's first two links 5 mm above a table, its wrist turning (capsules
// without self pairs: the table alone).
TEST(PathCheck3d, ASlowLinkNearAnObstacleDoesNotSlowTheFastOnes) {
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model(chain, {0.06, 0.06, 0.05, 0.04, 0.035, 0.045, 0.035}, {}, false);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  Eigen::VectorXd q(7), links(7);
  Eigen::VectorXd a(7);
  a << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // the ready pose
  Eigen::VectorXd b = a;
  b[4] += 1.0;
  b[5] -= 0.5;
  b[6] += 1.5;
  // The table's top 5 mm below link 1's sphere (joint 1 at z = 0.333).
  compute_positions(arms, a, kin);
  const double top = kin.frames[0].translation().z() - model.link_radius(0) - 0.005;
  const Shapes table({Shape::plane(Eigen::Vector3d::UnitZ(), top)});
  for (const Eigen::VectorXd& end : {a, b}) {
    compute_positions(arms, end, kin);
    link_clearances_3d(model, table, kin, work, links);
    ASSERT_NEAR(links[0], 0.005, 1e-9);
    ASSERT_GT(links.tail(3).minCoeff(), 0.1) << links.transpose();  // the wrist's links far from it
  }
  const PathCheckOptions o;
  const double ca = configuration_nearest(arms, model, table, a, kin, work).distance;
  const PieceCheckResult p = check_piece(arms, model, table, a, b, ca, o, false, kin, work, q);
  EXPECT_TRUE(p.collision_free);
  EXPECT_NEAR(p.min_clearance, 0.005, 1e-9);
  // The arm-wide rule's samples on the same piece.
  const double bound = motion_bound(arms, model, a, b);
  int arm_wide = 0;
  for (double s = 0.0, c = ca; s < 1.0; ++arm_wide) {
    s = std::min(1.0, s + std::max(o.resolution, 0.5 * (c - o.resolution)) / bound);
    c = configuration_nearest(arms, model, table, a + (b - a) * s, kin, work).distance;
  }
  EXPECT_GT(arm_wide, 100);
  EXPECT_LT(p.checks * 10, arm_wide) << p.checks << " samples per link, " << arm_wide << " arm-wide";
  // check_path takes the same samples.
  const PathCheckResult r = check_path(arms, model, table, {a, b}, o);
  EXPECT_TRUE(r.collision_free);
  EXPECT_EQ(r.checks, 1 + p.checks);
}

// The pair rule (path_check.cpp, SpatialCheckScene::step) is sound for self
// pairs, where both links move: with no shapes at all, on the Panda with its
// hand (links 4 and 5 pass within 13 mm of link 7) and on random chains of
// overlapping capsules, every piece that check_piece accepts is free at 2000
// configurations along it (a rule that leaves the pairs out accepts pieces
// through self-collisions here; pair steps 3 times too long did not show:
// random pieces seldom graze; PiecesThatGrazeBetweenSamplesAreRejected does).
TEST(PathCheck3d, PiecesAcceptedPerPairAreFreeOfSelfCollision) {
  std::mt19937 rng(2930);
  const Chain panda = test::panda_like_chain();
  std::vector<std::pair<Chain, ArmCollisionModel>> arms_and_models;
  arms_and_models.emplace_back(panda, test::panda_with_hand(panda));
  for (int c = 0; c < 3; ++c) {
    const Chain chain = test::random_chain(rng, 6, false);
    std::vector<std::vector<LinkPrimitive>> prims(6);
    std::uniform_real_distribution<double> u(-0.25, 0.25);
    for (auto& link : prims)
      link.push_back(LinkPrimitive::capsule({u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}, 0.03));
    arms_and_models.emplace_back(chain, ArmCollisionModel::with_primitives(chain, prims));
  }
  const Shapes none;
  const PathCheckOptions o;
  const int trials = test::sized(80, 20);  // per model
  int accepted = 0, near_misses = 0, rejected = 0;
  for (const auto& [chain, model] : arms_and_models) {
    ASSERT_FALSE(model.self_pairs().empty());
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    KinematicsData kin(arms);
    ArmCollisionData work(model);
    Eigen::VectorXd q(chain.dof());
    for (int trial = 0; trial < trials; ++trial) {
      const Eigen::VectorXd a = test::random_q(rng, chain.dof(), 2.5);
      const Eigen::VectorXd b = a + test::random_q(rng, chain.dof(), trial % 2 ? 1.0 : 0.3);
      const double ca = configuration_nearest(arms, model, none, a, kin, work).distance;
      if (!(ca > o.resolution)) continue;
      const PieceCheckResult p = check_piece(arms, model, none, a, b, ca, o, true, kin, work, q);
      if (!p.collision_free) {
        ++rejected;
        continue;
      }
      ++accepted;
      const double brute = densely_sampled_clearance(arms, model, none, a, b, kin, work);
      EXPECT_GT(brute, 0.0) << "trial " << trial << ": accepted with " << p.checks << " samples";
      near_misses += brute < 0.01;
    }
  }
  // The set tests something: of 4 x 80 trials (fewer in sanitizer builds)
  // more than 40 accepted, 20 rejected and 5 near misses, in proportion.
  EXPECT_GT(accepted, 40 * trials / 80);
  EXPECT_GT(rejected, 20 * trials / 80);
  EXPECT_GT(near_misses, 3 * trials / 80);
}

// The samples of the per-link rule that the pair rule replaced:
// max(res, (c - res) / 2) / motion_bound from a's clearance c first, then
// min over links of max(res, (c_k - res) / 2) / B_k, every clearance exact.
int old_per_link_samples(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                         const Eigen::VectorXd& a, const Eigen::VectorXd& b, double res) {
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  Eigen::VectorXd links(model.num_links()), bounds(model.num_links());
  model.motion_bounds().compute(a, b, bounds);
  const double ca = configuration_nearest(arms, model, shapes, a, kin, work).distance;
  double ds = std::max(res, 0.5 * (ca - res)) / motion_bound(arms, model, a, b);
  int samples = 0;
  for (double s = 0.0; s < 1.0; ++samples) {
    s = std::min(1.0, s + ds);
    compute_positions(arms, a + (b - a) * s, kin);
    link_clearances_3d(model, shapes, kin, work, links);
    ds = INFINITY;
    for (int k = 0; k < model.num_links(); ++k)
      if (bounds[k] > 0) ds = std::min(ds, std::max(res, 0.5 * (links[k] - res)) / bounds[k]);
  }
  return samples;
}

// Where the arm moves along an obstacle at a few cm, the pair rule takes
// far fewer samples than the per-link rule with its halves: the Panda's
// capsules (no self pairs) turning about joint 1 with the lowest 3 cm above
// a table (its distance to the table constant), and the Panda with its hand
// (self pairs checked) turning its wrist beside a box.
TEST(PathCheck3d, ALinkMovingAlongAnObstacleNeedsFewerSamplesThanWithHalfSteps) {
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel capsules(chain, {0.06, 0.06, 0.05, 0.04, 0.035, 0.045, 0.035}, {}, false);
  KinematicsData kin(arms);
  ArmCollisionData work(capsules);
  Eigen::VectorXd q(7);
  const Eigen::VectorXd a = panda_pose(-0.6), b = panda_pose(0.6);
  const ArmCollisionModel& model = capsules;
  compute_positions(arms, a, kin);
  const Shapes far({Shape::plane(Eigen::Vector3d::UnitZ(), -10.0)});
  const double lowest = -10.0 + configuration_nearest(arms, model, far, a, kin, work).distance;
  const Shapes table({Shape::plane(Eigen::Vector3d::UnitZ(), lowest - 0.03)});
  const PathCheckOptions o;
  const double ca = configuration_nearest(arms, model, table, a, kin, work).distance;
  ASSERT_NEAR(ca, 0.03, 1e-9);
  const PieceCheckResult p = check_piece(arms, model, table, a, b, ca, o, false, kin, work, q);
  EXPECT_TRUE(p.collision_free);
  EXPECT_NEAR(p.min_clearance, 0.03, 1e-6);
  const int before = old_per_link_samples(arms, model, table, a, b, o.resolution);
  EXPECT_GT(before, 20);
  EXPECT_LT(p.checks * 3, before * 2) << p.checks << " samples, " << before << " with the half steps";
  // The wrist turning 1 rad beside a box 2 cm from the hand's far end.
  const ArmCollisionModel hand_model = test::panda_with_hand(chain);
  ArmCollisionData hand_work(hand_model);
  Eigen::VectorXd c = panda_pose(0.0), d = c;
  d[6] += 1.0;
  compute_positions(arms, c, kin);
  const Eigen::Vector3d hand = kin.frames[6] * hand_model.primitive(7).b;
  const Shapes box({Shape::box(hand + Eigen::Vector3d(0, 0, 0.03 + 0.02 + 0.05), Eigen::Vector3d(0.1, 0.1, 0.1))});
  const double cc = configuration_nearest(arms, hand_model, box, c, kin, hand_work).distance;
  ASSERT_GT(cc, 0.005);
  const PieceCheckResult w = check_piece(arms, hand_model, box, c, d, cc, o, false, kin, hand_work, q);
  const int wrist_before = old_per_link_samples(arms, hand_model, box, c, d, o.resolution);
  EXPECT_GT(wrist_before, 10);
  EXPECT_LT(w.checks * 3, wrist_before * 2) << w.checks << " samples, " << wrist_before << " with the half steps";
}

// A sphere of radius r carried by joint 2 at R from its axis (link 3) passes a
// sphere of radius r held still, either link 1's (a self pair, link 1 at rest:
// L = B_1 + B_3 = B_3) or an obstacle (L = B_3), `gap` below its circle: the
// distance is sqrt(gap^2 + (2 R sin(phi / 2))^2) - 2 r, a V as sharp as a
// distance of rate L can be (its slope R |dphi| against B_3 = (R + r) |dphi|),
// least, gap - 2 r, at phi = 0 inside the piece.
struct GrazingSpheres {
  static constexpr double R = 0.4, r = 0.01;
  Chain chain;
  ArmCollisionModel pair, lone;
  GrazingSpheres(double gap)
      : chain(links()),
        pair(ArmCollisionModel::with_self_pairs(chain, primitives(gap, true), {{0, 2}})),
        lone(ArmCollisionModel::with_self_pairs(chain, primitives(gap, false), {})) {}
  static std::vector<LinkSpec> links() {
    std::vector<LinkSpec> l(3);
    l[0].length = 0.0;
    l[1].origin = Eigen::Translation3d(0, 0, 0.5) * Eigen::Isometry3d::Identity();
    l[1].length = 0.0;
    l[2].length = 0.0;
    return l;
  }
  static std::vector<std::vector<LinkPrimitive>> primitives(double gap, bool self) {
    std::vector<std::vector<LinkPrimitive>> p(3);
    if (self) p[0].push_back(LinkPrimitive::sphere({R, 0, 0.5 - gap}, r));
    p[2].push_back(LinkPrimitive::sphere({R, 0, 0}, r));  // F_3's origin is on joint 2's axis
    return p;
  }
  static Shapes obstacle(double gap) { return Shapes({Shape::sphere({R, 0, 0.5 - gap}, r)}); }
};

// Conservative advancement with the per-distance steps of path_check.cpp
// ((c + res) / L after the first sample) never steps over such a dip: every
// piece through phi = 0 whose least distance is below 0 is rejected, for the
// self pair and for the obstacle, from starts and ends spread over 0.1-1.5
// rad on either side (the samples fall anywhere on the V). Steps 1.5 times
// longer, in the pair rule or in the link rule, accept most of those pieces
// (tried by hand: 141 and 136 of the 160 each).
TEST(PathCheck3d, PiecesThatGrazeBetweenSamplesAreRejected) {
  const PathCheckOptions o;
  std::mt19937 rng(2931);
  std::uniform_real_distribution<double> side(0.1, 1.5);
  int rejected = 0, accepted = 0;
  for (const double depth : {-0.003, -0.001, -0.0003, -0.00005, 0.0005, 0.003, 0.01}) {
    const double gap = 2 * GrazingSpheres::r + depth;
    const GrazingSpheres g(gap);
    const VirtualArms arms(g.chain, {}, Task::spatial_xyz());
    KinematicsData kin(arms);
    const Shapes none, obstacle = GrazingSpheres::obstacle(gap);
    for (const bool self : {true, false}) {
      const ArmCollisionModel& model = self ? g.pair : g.lone;
      const Shapes& shapes = self ? none : obstacle;
      ArmCollisionData work(model);
      Eigen::VectorXd q(3);
      // At phi = 0 the distance is the dip's least.
      ASSERT_NEAR(configuration_nearest(arms, model, shapes, Eigen::Vector3d::Zero(), kin, work).distance, depth,
                  1e-12);
      for (int trial = 0; trial < 40; ++trial) {
        const Eigen::Vector3d a(0.0, -side(rng), 0.0), b(0.0, side(rng), 0.0);
        const double ca = configuration_nearest(arms, model, shapes, a, kin, work).distance;
        ASSERT_GT(ca, o.resolution);
        const PieceCheckResult p = check_piece(arms, model, shapes, a, b, ca, o, true, kin, work, q);
        if (depth <= 0) {
          EXPECT_FALSE(p.collision_free) << (self ? "self pair" : "obstacle") << ", least distance " << depth
                                         << " m, accepted with " << p.checks << " samples";
        }
        p.collision_free ? ++accepted : ++rejected;
      }
    }
  }
  // Clear dips of 3 and 10 mm pass (the check is not so strict that it refuses all).
  EXPECT_GT(accepted, 100);
  EXPECT_GT(rejected, 4 * 2 * 40 - 1);
}

TEST(PathCheck3d, ACheckedPieceAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable here";
  std::mt19937 rng(24);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  const Shapes shapes = test::random_shapes(rng, 20);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  Eigen::VectorXd q(7);
  const Eigen::VectorXd a = panda_pose(-0.2), b = panda_pose(0.2);
  const PathCheckOptions o;
  test::AllocationCounter counter;
  const double ca = configuration_nearest(arms, model, shapes, a, kin, work).distance;
  const PieceCheckResult p = check_piece(arms, model, shapes, a, b, ca, o, false, kin, work, q);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_GT(p.checks, 1);
}

}  // namespace
}  // namespace varm
