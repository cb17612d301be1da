// The motion checker answers as the final path check: a configuration is
// valid exactly when its clearance exceeds the resolution, a motion exactly
// when check_path accepts the piece; its queries allocate nothing.

#include "varm/planning/motion_checker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "support/alloc_counter.hpp"
#include "varm/geometry/sphere_model.hpp"
#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "support/sphere_check_scenes.hpp"

namespace varm {
namespace {

TEST(MotionChecker, AgreesWithTheFinalPathCheckInThePlane) {
  const test::PlanningScene s = test::deadlock_scene();
  const World world(s.obstacles, CollisionOptions{});
  PathCheckOptions check;
  MotionChecker checker(s.arms, world, check);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-EIGEN_PI, EIGEN_PI);
  int valid = 0, motions = 0;
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd a(5), b(5);
    for (int k = 0; k < 5; ++k) a[k] = u(rng), b[k] = a[k] + 0.3 * u(rng) / EIGEN_PI;
    const bool path_ok = check_path(s.arms, world, {a, b}, check).collision_free;
    EXPECT_EQ(checker.motion_valid(a, b), path_ok) << i;
    const bool one_ok = check_path(s.arms, world, {a}, check).collision_free;
    EXPECT_EQ(checker.valid(a), one_ok) << i;
    valid += one_ok;
    motions += path_ok;
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(motions, 0);
  EXPECT_LT(motions, 200);
  EXPECT_EQ(checker.counters().motions, 200);
  EXPECT_EQ(checker.counters().motions_valid, motions);
  EXPECT_GT(checker.counters().configurations, 400);
}

TEST(MotionChecker, AgreesWithTheFinalPathCheckInSpaceAndAllocatesNothing) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(arms.chain());
  std::mt19937 rng(7);
  const Shapes shapes = test::random_shapes(rng, 20);
  const World world(model, shapes);
  PathCheckOptions check;
  MotionChecker checker(arms, world, check);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < 60; ++i) qs.push_back(test::random_within_limits(rng, arms.chain()));
  std::vector<char> expect_motion, expect_valid;
  for (size_t i = 0; i + 1 < qs.size(); ++i) {
    const Eigen::VectorXd b = qs[i] + 0.2 * (qs[i + 1] - qs[i]);
    expect_motion.push_back(check_path(arms, world, {qs[i], b}, check).collision_free);
    expect_valid.push_back(check_path(arms, world, {qs[i]}, check).collision_free);
  }
  std::vector<Eigen::VectorXd> ends;
  for (size_t i = 0; i + 1 < qs.size(); ++i) ends.push_back(qs[i] + 0.2 * (qs[i + 1] - qs[i]));
  int agree = 0;
  const bool counting = test::allocation_counting_available();  // (it allocates: not inside the count)
  {
    test::AllocationCounter counter;
    for (size_t i = 0; i + 1 < qs.size(); ++i) {
      agree += checker.motion_valid(qs[i], ends[i]) == static_cast<bool>(expect_motion[i]);
      agree += checker.valid(qs[i]) == static_cast<bool>(expect_valid[i]);
    }
    if (counting) {
      EXPECT_EQ(counter.count(), 0u);
    }
  }
  EXPECT_EQ(agree, 2 * static_cast<int>(qs.size() - 1));
}

TEST(MotionChecker, EveryMotionIsInvalidPastTheDeadline) {
  const test::PlanningScene s = test::easy_scene();
  const Obstacles none;
  const World world(none, CollisionOptions{});
  MotionChecker checker(s.arms, world, PathCheckOptions{}, Deadline::in(0.0));
  Eigen::VectorXd b = s.start;
  b[0] += 0.1;
  EXPECT_TRUE(checker.valid(s.start));
  EXPECT_FALSE(checker.motion_valid(s.start, b));
  checker.set_deadline(Deadline::none());
  EXPECT_TRUE(checker.motion_valid(s.start, b));
}

// The Panda with its hand, without the link pairs that are always within
// 2 cm (links 4 and 5 across link 6 from link 7), as the bench3d scenes and
// the SRDF leave them out: the spheres' margin would block every configuration.
ArmCollisionModel panda_for_spheres(const Chain& chain) {
  const ArmCollisionModel hand = test::panda_with_hand(chain);
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(hand.num_links()));
  for (int k = 0; k < hand.num_links(); ++k)
    for (int p = hand.link_begin(k); p < hand.link_end(k); ++p) prims[static_cast<size_t>(k)].push_back(hand.primitive(p));
  return ArmCollisionModel::with_primitives(chain, prims, {{2, 4}, {4, 7}, {5, 7}});
}

// With a covering sphere model the spheres answer first: a configuration
// is valid exactly as before (the spheres accept only what the exact check
// accepts, the rest goes to it), and every motion the checker accepts passes
// the final path check of the exact model.
TEST(MotionChecker, TheSpheresAcceptOnlyWhatTheFinalPathCheckAccepts) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = panda_for_spheres(arms.chain());
  const std::shared_ptr<const ArmCollisionModel> spheres = covering_spheres(arms.chain(), model);
  ASSERT_NE(spheres, nullptr);
  std::mt19937 rng(11);
  const Shapes shapes = test::random_shapes(rng, 20);
  const World exact_world(model, shapes);
  const World world(model, shapes, spheres);
  PathCheckOptions check;
  MotionChecker fast(arms, world, check);
  MotionChecker exact(arms, exact_world, check);
  MotionChecker off(arms, world, check, {}, false);
  ASSERT_TRUE(fast.fast());
  EXPECT_FALSE(exact.fast());
  EXPECT_FALSE(off.fast());
  int valid = 0, accepted = 0, exact_accepted = 0;
  for (int i = 0; i < 150; ++i) {
    const Eigen::VectorXd a = test::random_within_limits(rng, arms.chain());
    const Eigen::VectorXd b = a + 0.3 * (test::random_within_limits(rng, arms.chain()) - a);
    const bool v = fast.valid(a);
    EXPECT_EQ(v, exact.valid(a)) << i;
    valid += v;
    const bool e = exact.motion_valid(a, b);
    exact_accepted += e;
    if (fast.motion_valid(a, b)) {
      ++accepted;
      EXPECT_TRUE(check_path(arms, exact_world, {a, b}, check).collision_free) << i;
      EXPECT_TRUE(e) << i;
    }
  }
  EXPECT_GT(valid, 0);
  EXPECT_GT(accepted, 0);
  EXPECT_LE(accepted, exact_accepted);
  EXPECT_GT(fast.counters().fast_configurations + fast.counters().fast_motions, 0);
  EXPECT_EQ(exact.counters().fast_configurations + exact.counters().fast_motions, 0);
}

// A node the spheres accepted carries NaN as its clearance; a motion from it
// is checked as from any valid configuration, and allocates nothing.
TEST(MotionChecker, ANodeTheSpheresAcceptedChainsOnWithoutAllocating) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = panda_for_spheres(arms.chain());
  const Shapes shapes;  // no obstacles: the links alone
  const World world(model, shapes, covering_spheres(arms.chain(), model));
  const World exact_world(model, shapes);
  MotionChecker checker(arms, world, PathCheckOptions{});
  ASSERT_TRUE(checker.fast());
  std::mt19937 rng(5);
  Eigen::VectorXd a = test::random_within_limits(rng, arms.chain());
  std::vector<Eigen::VectorXd> targets;
  for (int i = 0; i < 20; ++i) targets.push_back(a + 0.05 * (test::random_within_limits(rng, arms.chain()) - a));
  std::vector<char> taken(targets.size(), 0);
  const Eigen::VectorXd* last = &a;
  double ca = checker.clearance(a);
  int accepted = 0;
  const bool counting = test::allocation_counting_available();
  {
    test::AllocationCounter counter;
    for (size_t i = 0; i < targets.size(); ++i) {
      double cb = 0.0;
      if (!checker.motion_valid(*last, ca, targets[i], &cb)) continue;
      ++accepted;
      taken[i] = checker.valid_clearance(cb);
      ca = cb;
      last = &targets[i];
    }
    if (counting) {
      EXPECT_EQ(counter.count(), 0u);
    }
  }
  std::vector<Eigen::VectorXd> path{a};
  for (size_t i = 0; i < targets.size(); ++i)
    if (taken[i]) path.push_back(targets[i]);
  EXPECT_EQ(static_cast<int>(path.size()) - 1, accepted);
  EXPECT_GT(accepted, 0);
  EXPECT_GT(checker.counters().fast_motions, 0);
  EXPECT_TRUE(check_path(arms, exact_world, path, PathCheckOptions{}).collision_free);
}

// A motion from a start near an obstacle (refused by the spheres, clear for
// the exact check) to an end the spheres accept: the exact samples only until
// the spheres accept one, their motion check from there, and the motion still
// passes the final path check of the exact model.
TEST(MotionChecker, AMotionFromARefusedStartHandsOverToTheSpheres) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = panda_for_spheres(arms.chain());
  const std::shared_ptr<const ArmCollisionModel> spheres = covering_spheres(arms.chain(), model);
  ASSERT_NE(spheres, nullptr);
  Eigen::VectorXd a(7), b(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;  // the Panda's ready pose
  b = a;
  b[0] += 1.0;  // the hand swings about the vertical axis, away from above its start
  KinematicsData kin(arms);
  compute_positions(arms, a, kin);
  const Eigen::Vector3d centre = kin.tip.translation() + Eigen::Vector3d(0, 0, 0.3);
  PathCheckOptions check;
  // A ball above the hand, grown until the arm's clearance to it is 4 mm:
  // above the resolution, below the spheres' margin.
  const double free_clearance = [&] {
    const Shapes probe(std::vector<Shape>{Shape::sphere(centre, 0.05)});
    const World w(model, probe);
    return MotionChecker(arms, w, check).clearance(a) + 0.05;
  }();
  const Shapes shapes(std::vector<Shape>{Shape::sphere(centre, free_clearance - 0.004)});
  const World world(model, shapes, spheres);
  const World exact_world(model, shapes);
  MotionChecker fast(arms, world, check);
  MotionChecker exact(arms, exact_world, check);
  ASSERT_TRUE(fast.fast());
  const double ca = fast.screened_clearance(a);
  ASSERT_FALSE(std::isnan(ca));  // refused by the spheres, measured exactly
  ASSERT_NEAR(ca, 0.004, 1e-9);
  ASSERT_TRUE(std::isnan(fast.screened_clearance(b)));  // clear for the spheres
  const auto before = fast.counters();
  ASSERT_TRUE(exact.motion_valid(a, ca, b));
  EXPECT_TRUE(fast.motion_valid(a, ca, b));
  EXPECT_EQ(fast.counters().handoffs - before.handoffs, 1);
  EXPECT_TRUE(check_path(arms, exact_world, {a, b}, check).collision_free);
  // Fewer exact samples than the exact checker's (b's own included in both).
  EXPECT_LT(fast.counters().configurations - before.configurations, exact.counters().configurations);
  // The other way the refused configuration is the end: no handoff (the
  // exact samples from b would differ from check_path's of b -> a beyond it).
  const auto mid = fast.counters();
  EXPECT_TRUE(fast.piece_valid(b, std::numeric_limits<double>::quiet_NaN(), a));
  EXPECT_EQ(fast.counters().handoffs, mid.handoffs);
}


// A motion that ends at a configuration the fine spheres refuse (4.5 mm from
// a ball: inside their margin of resolution + 4 mm) but the near spheres
// accept (margin resolution + 1 mm) is decided by the near spheres, not by
// check_piece, and the exact final check passes it; with the ball 2.5 mm
// away the near spheres refuse the end too and check_piece decides.
TEST(MotionChecker, AMotionToAnEndNearAnObstacleIsDecidedByTheNearSpheres) {
  const Chain chain = test::panda_urdf_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const auto model = std::make_shared<const ArmCollisionModel>(test::panda_sphere_model(chain));
  Eigen::VectorXd a(7), b(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;  // the Panda's ready pose
  b = a;
  b[0] += 1.0;  // the hand swings about the vertical axis, away from above its end
  KinematicsData kin(arms);
  compute_positions(arms, a, kin);
  const Eigen::Vector3d centre = kin.tip.translation() + Eigen::Vector3d(0, 0, 0.3);
  PathCheckOptions check;  // resolution 2 mm
  const double free_clearance = [&] {
    const Shapes probe(std::vector<Shape>{Shape::sphere(centre, 0.05)});
    const World w(*model, probe);
    return MotionChecker(arms, w, check).clearance(a) + 0.05;
  }();
  for (const double gap : {0.0045, 0.0025}) {
    const Shapes shapes(std::vector<Shape>{Shape::sphere(centre, free_clearance - gap)});
    const World world(*model, shapes, model);  // the model is its own sphere model
    MotionChecker fast(arms, world, check);
    ASSERT_TRUE(fast.fast());
    const double ca = fast.screened_clearance(a);
    ASSERT_NEAR(ca, gap, 1e-9);  // refused by the fine spheres, measured exactly
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ASSERT_TRUE(std::isnan(fast.screened_clearance(b)));
    const auto before = fast.counters();
    EXPECT_TRUE(fast.motion_valid(b, nan, a));
    EXPECT_TRUE(fast.piece_valid(b, nan, a));
    const long long near = fast.counters().near_motions - before.near_motions;
    EXPECT_EQ(near, gap > 0.003 ? 2 : 0) << "gap " << gap;
    EXPECT_TRUE(check_path(arms, world, {b, a}, check).collision_free);
  }
}

// The MotionBenchMaker layout: the base links 14 mm above a table, inside the
// coarse check's full margin (resolution + 16 mm) at every configuration. A
// motion of the wrist leaves them at rest: the coarse samples accept it (the
// margins per link), and the final path check of the exact model agrees.
TEST(MotionChecker, TheCoarseCheckAcceptsAWristMotionAboveATable) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = panda_for_spheres(arms.chain());
  const std::shared_ptr<const ArmCollisionModel> spheres = covering_spheres(arms.chain(), model);
  ASSERT_NE(spheres, nullptr);
  Eigen::VectorXd a(7);
  a << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;  // the Panda's ready pose
  Eigen::VectorXd b = a;
  b.tail(3) += Eigen::Vector3d(0.7, -0.6, 1.2);
  // The table's top 14 mm below the lowest sphere of link 1.
  KinematicsData kin(arms);
  ArmCollisionData placed(*spheres);
  compute_positions(arms, a, kin);
  place_primitives(*spheres, kin, placed);
  double lowest = std::numeric_limits<double>::infinity();
  for (int p = spheres->link_begin(0); p < spheres->link_end(0); ++p)
    lowest = std::min(lowest, placed.a(2, p) - spheres->primitive(p).radius);
  const double top = lowest - 0.014;
  const Shapes shapes(std::vector<Shape>{Shape::box(Eigen::Vector3d(0, 0, top - 0.05), Eigen::Vector3d(1.6, 1.6, 0.1))});
  const World world(model, shapes, spheres);
  const World exact_world(model, shapes);
  PathCheckOptions check;
  MotionChecker fast(arms, world, check);
  ASSERT_TRUE(fast.fast());
  ASSERT_TRUE(std::isnan(fast.screened_clearance(a)));  // clear for the fine spheres
  ASSERT_TRUE(std::isnan(fast.screened_clearance(b)));
  fast.reset_counters();
  EXPECT_TRUE(fast.motion_valid(a, b));
  EXPECT_TRUE(fast.motion_valid(b, std::numeric_limits<double>::quiet_NaN(), a));
  EXPECT_EQ(fast.counters().fast_motions, 2);
  EXPECT_EQ(fast.counters().coarse_motions, 2);
  EXPECT_EQ(fast.counters().configurations, 0);  // nothing measured exactly
  EXPECT_TRUE(check_path(arms, exact_world, {a, b}, check).collision_free);
}

}  // namespace
}  // namespace varm
