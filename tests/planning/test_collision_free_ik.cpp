// The inverse kinematics among obstacles (goal configurations, `varm ik`
// with obstacles): a solution is returned as clear only when it is, for
// varm's model and for the independent check of the whole robot; one that
// collides is named with the pair it collides by.

#include "varm/planning/collision_free_ik.hpp"
#include "varm/planning/planar.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/panda_table.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

// The gripper level, pointing along +x (the tool's z axis), its tool point
// 10 cm above the table and 12 cm below the shelf board.
IkTarget under_the_shelf(double x, double y) {
  IkTarget t;
  t.position = Eigen::Vector3d(x, y, 0.30);
  t.orientation = Eigen::AngleAxisd(EIGEN_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  return t;
}

VirtualArms oriented(const VirtualArms& arms) { return VirtualArms(arms.chain(), {}, Task::spatial_full()); }

PositionIkOptions one_attempt() {
  PositionIkOptions o;
  o.time_limit = HUGE_VAL;  // iterations and seeds bound it
  o.max_restarts = 0;
  return o;
}

TEST(CollisionFreeIk, OnlyClearSolutionsCountAndTheRobotCheckAgrees) {
  test::PandaAmong p(test::kTableAndShelf);
  CollisionFreeIk ik(oriented(p.scenario.arms), p.world, one_attempt(), 0.004);
  // Seeds past the first colliding solutions: the clear one is clear for
  // the whole robot too, and meets the target.
  const IkTarget target = under_the_shelf(0.55, -0.15);
  const CollisionFreeIkResult r = ik.solve_from_seeds(target, Eigen::VectorXd(), 50, 3);
  ASSERT_EQ(r.status, CollisionFreeIkStatus::Clear);
  EXPECT_GE(r.collided, 1);  // a plain IK would have returned one of these
  EXPECT_EQ(r.solutions, r.collided + 1);
  EXPECT_EQ(r.ik.restarts, r.seeds_tried - 1);
  EXPECT_GT(r.nearest.distance, 0.004);
  EXPECT_GT(p.check.distance(r.ik.q), 0.0);
  EXPECT_LE(pose_error(ik.ik().arms(), r.ik.q, target).position, 1e-5);
  EXPECT_LE(pose_error(ik.ik().arms(), r.ik.q, target).orientation, 1e-5);
  // Another target: the plain solution from the middle of the limits
  // collides, for the robot as built too: the check is what removes it.
  const IkTarget other = under_the_shelf(0.55, 0.15);
  PositionIk plain(oriented(p.scenario.arms), one_attempt());
  const PositionIkResult first = plain.solve(other);
  ASSERT_EQ(first.status, PositionIkStatus::Solved);
  EXPECT_FALSE(ik.clear(first.q));
  EXPECT_LE(p.check.distance(first.q), 0.0);
}

TEST(CollisionFreeIk, ATargetOnlyCollidingSolutionsReachSaysWhatItMeets) {
  test::PandaAmong p(test::kTableAndShelf);
  CollisionFreeIk ik(oriented(p.scenario.arms), p.world, one_attempt(), 0.004);
  // Deep under the shelf: the forearm meets the board in every solution.
  const CollisionFreeIkResult r = ik.solve_from_seeds(under_the_shelf(0.65, -0.15), Eigen::VectorXd(), 40, 3);
  EXPECT_NE(r.status, CollisionFreeIkStatus::Clear);
  ASSERT_EQ(r.status, CollisionFreeIkStatus::Collides);
  EXPECT_EQ(r.solutions, r.collided);
  EXPECT_EQ(r.seeds_tried, 40);
  EXPECT_LE(r.nearest.distance, 0.004);
  EXPECT_NE(describe_pair(r.nearest).find("obstacles["), std::string::npos) << describe_pair(r.nearest);
}

TEST(CollisionFreeIk, DescribesPairs) {
  ArmClearance c;
  c.link = 6;
  c.obstacle = 2;
  c.distance = -0.003;
  EXPECT_EQ(describe_pair(c), "link 7 and obstacles[3] (clearance -3 mm)");  // 1-based, as the scenario reader names them
  c.obstacle = -1;
  c.link = 1;
  c.other_link = 5;
  c.distance = 0.001;
  EXPECT_EQ(describe_pair(c), "links 2 and 6 (clearance 1 mm)");
}

TEST(CollisionFreeIk, AnArmThatDoesNotFitTheWorldIsAnInputError) {
  test::PandaAmong p(test::kTableAndShelf);
  const VirtualArms planar(make_planar_chain(std::vector<PlanarLink>(3, {0.4, 0, 0, 0})), {}, Task::planar_xyphi());
  EXPECT_THROW(CollisionFreeIk(planar, p.world, one_attempt(), 0.004), InputError);
}

}  // namespace
}  // namespace varm
