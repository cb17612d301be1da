// The exact check of a timed motion among moving obstacles: an obstacle that
// crosses a still arm between two clear samples is found (a check of the
// samples alone would miss it), paths with break times too; with nothing
// moving it agrees with check_path; its min_clearance is a lower bound of
// densely sampled exact clearances, within the resolution of them; the
// deadline ends it.

#include "varm/planning/moving_path_check.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "support/sanitize.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

using Eigen::Vector3d;

VirtualArms moving_test_two_link() { return VirtualArms(test::planar_arm(2, 0.5), {}, Task::planar_xy()); }

// Times and a matrix of configurations (one column per sample).
struct TimedMotion {
  Eigen::VectorXd t;
  Eigen::MatrixXd q;
};

TimedMotion moving_test_still(const Eigen::VectorXd& q, std::vector<double> times) {
  TimedMotion m{Eigen::Map<Eigen::VectorXd>(times.data(), static_cast<Eigen::Index>(times.size())),
                Eigen::MatrixXd(q.size(), static_cast<Eigen::Index>(times.size()))};
  for (Eigen::Index s = 0; s < m.q.cols(); ++s) m.q.col(s) = q;
  return m;
}

// The exact clearance at time tau: the motion's configuration there, the obstacles placed there.
double moving_test_clearance_at(const VirtualArms& arms, const World& world, const ObstacleMotions& motions,
                                const TimedMotion& m, double tau) {
  Eigen::Index j = 0;
  while (j + 2 < m.t.size() && m.t[j + 1] <= tau) ++j;
  Eigen::VectorXd q = m.q.col(j);
  if (m.t.size() > 1) {
    const double f = std::clamp((tau - m.t[j]) / (m.t[j + 1] - m.t[j]), 0.0, 1.0);
    q = m.q.col(j) + f * (m.q.col(j + 1) - m.q.col(j));
  }
  KinematicsData kin(arms);
  compute_positions(arms, q, kin);
  if (world.spatial()) {
    Shapes placed = world.shapes();
    motions.place(tau, world.shapes(), placed);
    const World here(world.model(), placed);
    WorldData data(here);
    return arm_nearest(arms, here, kin, data).distance;
  }
  Obstacles placed = world.obstacles();
  motions.place(tau, world.obstacles(), placed);
  const World here(placed, world.collision());
  WorldData data(here);
  return arm_nearest(arms, here, kin, data).distance;
}

double moving_test_dense_min(const VirtualArms& arms, const World& world, const ObstacleMotions& motions,
                             const TimedMotion& m, int samples) {
  double least = std::numeric_limits<double>::infinity();
  const double t0 = m.t[0], t1 = m.t[m.t.size() - 1];
  for (int s = 0; s <= samples; ++s)
    least = std::min(least, moving_test_clearance_at(arms, world, motions, m, t0 + (t1 - t0) * s / samples));
  return least;
}

TEST(MovingPathCheck, FindsADiscCrossingAStillArmBetweenTwoClearSamples) {
  const VirtualArms arms = moving_test_two_link();  // along x, from 0 to 1 m
  const Obstacles obstacles({Obstacle::circle({0.7, 0.5}, 0.02)});
  const World world(obstacles, CollisionOptions{0.0, true});
  const TimedMotion m = moving_test_still(Eigen::Vector2d(0.0, 0.0), {0.0, 1.0});
  const std::vector<ObstacleMotion> crossing = {
      ObstacleMotion::constant({0.0, -1.0, 0.0}),  // through the arm at t = 0.5 s
      // A path with a fast middle piece between break times: through at 0.5 s
      ObstacleMotion::path({0.0, 0.4, 0.6, 1.0},
                           Points3d{Vector3d(0.7, 0.5, 0), Vector3d(0.7, 0.4, 0), Vector3d(0.7, -0.4, 0),
                                    Vector3d(0.7, -0.5, 0)})};
  for (const ObstacleMotion& motion : crossing) {
    const ObstacleMotions motions({motion});
    // Both samples are clear: at 0 and 1 s the disc is 0.48 m from the arm.
    ASSERT_GT(moving_test_clearance_at(arms, world, motions, m, 0.0), 0.4);
    ASSERT_GT(moving_test_clearance_at(arms, world, motions, m, 1.0), 0.4);
    const MovingCheckResult r = check_moving_motion(arms, world, motions, m.t, m.q);
    EXPECT_FALSE(r.collision_free) << to_string(motion.kind);
    EXPECT_FALSE(r.timed_out);
    EXPECT_LE(r.min_clearance, 0.0);
    EXPECT_LE(r.clearance_at_time, 0.0);
    EXPECT_NEAR(r.time, 0.5, 0.05);
    EXPECT_EQ(r.nearest.obstacle, 0);
    EXPECT_GT(r.checks, 2);
  }
  // Moving along the arm, 0.48 m away: clear, and the bound is tight.
  const ObstacleMotions along({ObstacleMotion::constant({-0.5, 0.0, 0.0})});
  const MovingCheckResult ok = check_moving_motion(arms, world, along, m.t, m.q);
  EXPECT_TRUE(ok.collision_free);
  EXPECT_GT(ok.min_clearance, 0.47);
  EXPECT_LE(ok.min_clearance, ok.clearance_at_time);
  EXPECT_LE(ok.clearance_at_time, ok.min_clearance + PathCheckOptions().resolution);
}

// Joint 1 of the Panda-like arm turned to `angle` from a bent pose.
Eigen::VectorXd moving_test_panda_pose(double angle) {
  Eigen::VectorXd q(7);
  q << angle, 0.3, 0.0, -1.8, 0.0, 2.0, 0.8;
  return q;
}

TEST(MovingPathCheck, FindsASphereCrossingAStillPandaBetweenTwoClearSamples) {
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  compute_positions(arms, moving_test_panda_pose(0.0), kin);
  const Vector3d tip = kin.frames[6] * model.primitive(6).b;
  // A 1 cm sphere 0.5 m to the side of the tip at t = 0, crossing it at 1 m/s.
  const Shapes shapes({Shape::sphere(tip + Vector3d(0, 0.5, 0), 0.01)});
  const World world(model, shapes);
  const ObstacleMotions motions({ObstacleMotion::constant({0.0, -1.0, 0.0})});
  const TimedMotion m = moving_test_still(moving_test_panda_pose(0.0), {0.0, 1.0});
  // Both samples are clear (the nearest pair there is of links 5 and 7, 13 mm apart).
  ASSERT_GT(moving_test_clearance_at(arms, world, motions, m, 0.0), 0.01);
  ASSERT_GT(moving_test_clearance_at(arms, world, motions, m, 1.0), 0.01);
  const MovingCheckResult r = check_moving_motion(arms, world, motions, m.t, m.q);
  EXPECT_FALSE(r.collision_free);
  EXPECT_LE(r.min_clearance, 0.0);
  EXPECT_EQ(r.nearest.obstacle, 0);
  EXPECT_GE(r.nearest.link, 5);
  // The same sphere moving away is certified clear.
  const ObstacleMotions away({ObstacleMotion::constant({0.0, 1.0, 0.0})});
  const MovingCheckResult ok = check_moving_motion(arms, world, away, m.t, m.q);
  EXPECT_TRUE(ok.collision_free);
  EXPECT_GT(ok.min_clearance, 0.0);
}

TEST(MovingPathCheck, AgreesWithCheckPathWhenNothingMoves) {
  std::mt19937 rng(31);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  const double res = PathCheckOptions().resolution;
  int clear = 0, colliding = 0;
  for (int trial = 0; trial < test::sized(30, 10); ++trial) {
    const Shapes shapes = test::random_shapes(rng, 8);
    const World world(model, shapes);
    const Eigen::VectorXd a = test::random_within_limits(rng, chain);
    const Eigen::VectorXd b = a + 0.3 * test::random_q(rng, 7, 1.0), c = b + 0.3 * test::random_q(rng, 7, 1.0);
    TimedMotion m{Eigen::Vector3d(0.0, 0.4, 1.1), Eigen::MatrixXd(7, 3)};
    m.q << a, b, c;
    const PathCheckResult p = check_path(arms, world, {a, b, c});
    const int samples = 1000;
    const double dense = moving_test_dense_min(arms, world, ObstacleMotions(), m, samples);
    const double between = 2 * (motion_bound(arms, world, a, b) + motion_bound(arms, world, b, c)) * 1.1 / 0.4 / samples;
    for (const ObstacleMotions& still : {ObstacleMotions(), ObstacleMotions(std::vector<ObstacleMotion>(8))}) {
      const MovingCheckResult r = check_moving_motion(arms, world, still, m.t, m.q);
      // A lower bound of the true least clearance, which check_path's samples bound from above.
      EXPECT_LE(r.min_clearance, p.min_clearance + 1e-12);
      EXPECT_LE(r.min_clearance, dense + 1e-12);
      EXPECT_LE(r.min_clearance, r.clearance_at_time);
      EXPECT_LE(r.clearance_at_time, r.min_clearance + res);
      // The same verdicts away from contact.
      if (dense > 2 * res + between) {
        EXPECT_TRUE(r.collision_free);
        EXPECT_TRUE(p.collision_free);
      }
      if (p.min_clearance <= 0) {
        EXPECT_FALSE(r.collision_free);
      }
      if (r.collision_free) {
        EXPECT_GT(p.min_clearance, 0.0);
      }
    }
    (p.collision_free ? clear : colliding)++;
  }
  EXPECT_GT(clear, 2);
  EXPECT_GT(colliding, 2);
}

TEST(MovingPathCheck, MinClearanceIsALowerBoundOfDenselySampledClearances) {
  std::mt19937 rng(32);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  const double res = PathCheckOptions().resolution;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int clear = 0, colliding = 0;
  for (int trial = 0; trial < test::sized(20, 6); ++trial) {
    const Shapes shapes = test::random_shapes(rng, 6);
    const World world(model, shapes);
    std::vector<ObstacleMotion> list;
    for (int i = 0; i < shapes.size(); ++i) {
      const Vector3d v(u(rng), u(rng), u(rng));
      if (i % 3 == 0)
        list.push_back(ObstacleMotion::constant(0.8 * v));
      else if (i % 3 == 1)  // a path with breaks inside the motion, and a late start
        list.push_back(ObstacleMotion::path({0.2, 0.5, 0.55, 1.0},
                                            Points3d{reference_point(shapes[i]), reference_point(shapes[i]) + 0.3 * v,
                                                     reference_point(shapes[i]) - 0.2 * v,
                                                     reference_point(shapes[i]) + Vector3d(0.1, 0, 0)}));
      else
        list.push_back(ObstacleMotion::still());
    }
    const ObstacleMotions motions(list);
    const Eigen::VectorXd a = test::random_within_limits(rng, chain);
    const Eigen::VectorXd b = a + 0.3 * test::random_q(rng, 7, 1.0);
    TimedMotion m{Eigen::Vector3d(0.0, 0.45, 1.2), Eigen::MatrixXd(7, 3)};
    m.q << a, b, b;  // still from 0.45 s while the obstacles go on moving
    const MovingCheckResult r = check_moving_motion(arms, world, motions, m.t, m.q);
    const int samples = 1500;
    const double dense = moving_test_dense_min(arms, world, motions, m, samples);
    // Between dense samples, what can the clearance do: the arm's motion bound and the obstacles' travel.
    // (The arm moves in the first 0.45 s of the 1.2 s sampled.)
    const double between = (2 * motion_bound(arms, world, a, b) * 1.2 / 0.45 + motions.max_speed() * 1.2) / samples;
    EXPECT_LE(r.min_clearance, dense + 1e-12) << "trial " << trial;
    EXPECT_GE(r.min_clearance, dense - res - between) << "trial " << trial;
    EXPECT_NEAR(r.clearance_at_time, moving_test_clearance_at(arms, world, motions, m, r.time), 1e-12);
    if (r.collision_free) {
      EXPECT_GT(dense, 0.0);
    }
    if (dense <= 0) {
      EXPECT_FALSE(r.collision_free);
    }
    (r.collision_free ? clear : colliding)++;
  }
  EXPECT_GT(clear, 1);
  EXPECT_GT(colliding, 1);
}

TEST(MovingPathCheck, PlanarLowerBoundWithSelfPairs) {
  std::mt19937 rng(33);
  const VirtualArms arms(test::planar_arm(4, 0.3), {}, Task::planar_xy());
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < test::sized(20, 6); ++trial) {
    const Obstacles obstacles({Obstacle::circle({u(rng), u(rng)}, 0.05),
                               Obstacle::polygon(Points2d{{0.6, 0.6}, {0.8, 0.6}, {0.8, 0.8}})});
    const World world(obstacles, CollisionOptions{0.02, true});
    const ObstacleMotions motions({ObstacleMotion::constant({u(rng), u(rng), 0}),
                                   ObstacleMotion::path({0.0, 0.5, 1.0}, Points3d{reference_point(obstacles[1]),
                                                                                  Vector3d(u(rng), u(rng), 0),
                                                                                  Vector3d(u(rng), u(rng), 0)})});
    const Eigen::VectorXd a = test::random_q(rng, 4, 1.5), b = test::random_q(rng, 4, 1.5);
    TimedMotion m{Eigen::Vector2d(0.0, 1.0), Eigen::MatrixXd(4, 2)};
    m.q << a, b;
    const MovingCheckResult r = check_moving_motion(arms, world, motions, m.t, m.q);
    const int samples = 2000;
    const double dense = moving_test_dense_min(arms, world, motions, m, samples);
    const double between = (2 * motion_bound(arms, world, a, b) + motions.max_speed()) / samples;
    EXPECT_LE(r.min_clearance, dense + 1e-12);
    EXPECT_GE(r.min_clearance, dense - PathCheckOptions().resolution - between);
    if (r.collision_free) {
      EXPECT_GT(dense, 0.0);
    }
  }
}

TEST(MovingPathCheck, TheDeadlineEndsTheCheck) {
  const VirtualArms arms = moving_test_two_link();
  const Obstacles obstacles({Obstacle::circle({0.5, 0.5}, 0.02)});
  const World world(obstacles, CollisionOptions{0.0, true});
  // 1000 s of a disc going to and fro along the still arm, 0.48 m from it:
  // some 100 checks a second, far more than kClockEvery.
  std::vector<double> times;
  Points3d positions;
  for (int k = 0; k <= 1000; ++k) {
    times.push_back(k);
    positions.emplace_back(k % 2 ? 0.6 : 0.5, 0.5, 0.0);
  }
  const ObstacleMotions motions({ObstacleMotion::path(times, positions)});
  const TimedMotion m = moving_test_still(Eigen::Vector2d(0.0, 0.0), {0.0, 1000.0});
  const MovingCheckResult r =
      check_moving_motion(arms, world, motions, m.t, m.q, {}, Deadline::after(Deadline::Clock::now(), 0.0));
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.collision_free);
  EXPECT_LE(r.checks, kClockEvery);
  EXPECT_GE(r.checks, 1);
  // Without a deadline, a short motion is checked whole.
  const TimedMotion short_one = moving_test_still(Eigen::Vector2d(0.0, 0.0), {0.0, 2.0});
  const MovingCheckResult whole = check_moving_motion(arms, world, motions, short_one.t, short_one.q);
  EXPECT_FALSE(whole.timed_out);
  EXPECT_TRUE(whole.collision_free);
}

TEST(MovingPathCheck, SelfPairsAndEdgeCases) {
  const VirtualArms arms(test::planar_arm(4, 0.3), {}, Task::planar_xy());
  // Folding onto itself with no obstacle at all: the link pairs are checked.
  const Obstacles none;
  const World world(none, CollisionOptions{0.02, true});
  TimedMotion fold{Eigen::Vector2d(0.0, 1.0), Eigen::MatrixXd(4, 2)};
  fold.q.col(0) << 0.0, 0.0, 0.0, 0.0;
  fold.q.col(1) << 0.0, 2.9, 2.9, 0.0;
  const MovingCheckResult r = check_moving_motion(arms, world, ObstacleMotions(), fold.t, fold.q);
  EXPECT_FALSE(r.collision_free);
  EXPECT_GE(r.nearest.other_link, 0);
  // Nothing to collide with: +infinity.
  const World empty(none, CollisionOptions{0.0, false});
  const MovingCheckResult free = check_moving_motion(arms, empty, ObstacleMotions(), fold.t, fold.q);
  EXPECT_TRUE(free.collision_free);
  EXPECT_TRUE(std::isinf(free.min_clearance));
  // One sample: its clearance.
  const MovingCheckResult one = check_moving_motion(arms, world, ObstacleMotions(), fold.t.head(1), fold.q.leftCols(1));
  EXPECT_EQ(one.checks, 1);
  EXPECT_EQ(one.min_clearance, one.clearance_at_time);
  // Times that do not increase: nothing certified.
  TimedMotion back = fold;
  back.t << 1.0, 0.5;
  const MovingCheckResult bad = check_moving_motion(arms, world, ObstacleMotions(), back.t, back.q);
  EXPECT_FALSE(bad.collision_free);
  EXPECT_EQ(bad.min_clearance, -std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace varm
