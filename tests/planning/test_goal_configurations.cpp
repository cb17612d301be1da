// Goal configurations: every one puts the end-point at the goal, is
// collision-free with the asked clearance, respects the limits and differs
// from the others; none for an unreachable goal; bad options name the field.

#include "varm/planning/goal_configurations.hpp"

#include <algorithm>
#include <functional>
#include <string>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "support/panda_table.hpp"
#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/sphere_model.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

void expect_valid(const test::PlanningScene& s, const GoalConfigurations& g, const GoalConfigurationOptions& o) {
  KinematicsData d(s.arms);
  for (size_t i = 0; i < g.configurations.size(); ++i) {
    const Eigen::VectorXd& q = g.configurations[i];
    compute_positions(s.arms, q, d);
    EXPECT_LE((d.points.col(s.arms.num_points() - 1).head<2>() - s.goal).norm(), o.tolerance);
    EXPECT_GT(clearance(s.arms, s.obstacles, d, o.collision), o.min_clearance);
    for (int k = 0; k < s.arms.dof(); ++k) {
      const auto& lim = s.arms.chain().link(k).limits;
      if (lim) {
        EXPECT_GE(q[k], lim->lower);
        EXPECT_LE(q[k], lim->upper);
      }
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_GT((g.configurations[j] - q).cwiseAbs().maxCoeff(), o.min_separation);
  }
}

// The Panda-like arm's capsules with the hand, the pairs the bench3d scenes
// leave out ignored (the spheres' margin would block every configuration).
ArmCollisionModel panda_for_goal_spheres(const Chain& chain) {
  const ArmCollisionModel hand = test::panda_with_hand(chain);
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(hand.num_links()));
  for (int k = 0; k < hand.num_links(); ++k)
    for (int p = hand.link_begin(k); p < hand.link_end(k); ++p) prims[static_cast<size_t>(k)].push_back(hand.primitive(p));
  return ArmCollisionModel::with_primitives(chain, prims, {{2, 4}, {4, 7}, {5, 7}});
}

// In space: the fast end-point step, the spheres' screen and the stall rule
// give configurations at the goal, within the limits and clear by the exact
// model (the world without spheres measures); the screen alone changes no
// answer, so the configurations are the same as without it.
TEST(GoalConfigurations, InSpaceTheFastPathsGiveConfigurationsAtTheGoalClearByTheExactModel) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model = panda_for_goal_spheres(arms.chain());
  const std::shared_ptr<const ArmCollisionModel> spheres = covering_spheres(arms.chain(), model);
  ASSERT_NE(spheres, nullptr);
  const VirtualArms tip(arms.chain(), {}, Task::spatial_xyz());
  KinematicsData tip_data(tip), data(arms);
  std::mt19937 rng(5);
  int found_fast = 0, found_solver = 0;
  for (int scene = 0; scene < 6; ++scene) {
    const Shapes shapes = test::random_shapes(rng, 8);
    const World exact_world(model, shapes);
    const World world(model, shapes, spheres);
    WorldData world_data(exact_world);
    // A start and a goal (the tip of another configuration) both clear.
    Eigen::VectorXd start, at_goal;
    const auto clear_configuration = [&](Eigen::VectorXd& q) {
      for (int attempt = 0; attempt < 500; ++attempt) {
        q = test::random_within_limits(rng, arms.chain());
        compute_positions(arms, q, data);
        if (clearance(arms, exact_world, data, world_data) > 0.02) return true;
      }
      return false;
    };
    if (!clear_configuration(start) || !clear_configuration(at_goal)) continue;
    compute_positions(tip, at_goal, tip_data);
    const Eigen::Vector3d goal = tip_data.points.col(0);
    GoalConfigurationOptions fast_o, solver_o, screen_o;
    fast_o.max_seeds = solver_o.max_seeds = screen_o.max_seeds = 60;
    solver_o.fast_step = screen_o.fast_step = false;
    solver_o.screen = false;
    solver_o.stall_iterations = screen_o.stall_iterations = 0;
    const GoalConfigurations fast = goal_configurations(arms, world, start, goal, fast_o);
    const GoalConfigurations solver = goal_configurations(arms, world, start, goal, solver_o);
    const GoalConfigurations screened = goal_configurations(arms, world, start, goal, screen_o);
    EXPECT_EQ(screened.configurations, solver.configurations) << scene;
    EXPECT_EQ(screened.converged, solver.converged) << scene;
    for (const GoalConfigurations* g : {&fast, &solver}) {
      for (const Eigen::VectorXd& q : g->configurations) {
        compute_positions(tip, q, tip_data);
        EXPECT_LE((tip_data.points.col(0) - goal).norm(), fast_o.tolerance) << scene;
        compute_positions(arms, q, data);
        EXPECT_GT(clearance(arms, exact_world, data, world_data), fast_o.min_clearance) << scene;
        for (int k = 0; k < arms.dof(); ++k) {
          EXPECT_GE(q[k], arms.chain().link(k).limits->lower);
          EXPECT_LE(q[k], arms.chain().link(k).limits->upper);
        }
      }
    }
    found_fast += static_cast<int>(fast.configurations.size());
    found_solver += static_cast<int>(solver.configurations.size());
  }
  EXPECT_GT(found_fast, 0);
  EXPECT_GT(found_solver, 0);
}

TEST(GoalConfigurations, ReachTheGoalCollisionFreeAndDistinct) {
  const test::PlanningScene s = test::deadlock_scene();
  GoalConfigurationOptions o;
  o.count = 5;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_FALSE(g.configurations.empty());
  EXPECT_LE(static_cast<int>(g.configurations.size()), o.count);
  EXPECT_LE(g.seeds_tried, o.max_seeds + 1);
  expect_valid(s, g, o);
}

TEST(GoalConfigurations, RespectJointLimits) {
  test::PlanningScene s = test::easy_scene();
  std::vector<JointLimits> limits(5, {-1.0, 1.0});
  s.arms = VirtualArms(make_planar_chain(std::vector<PlanarLink>(5, {0.4, 0, 0, 0}), {0, 0}, limits), {},
                       Task::planar_xy());
  GoalConfigurationOptions o;
  o.count = 4;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_FALSE(g.configurations.empty());
  expect_valid(s, g, o);
}

TEST(GoalConfigurations, NoneForAGoalOutOfReach) {
  const test::PlanningScene s = test::easy_scene();
  GoalConfigurationOptions o;
  o.max_seeds = 10;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, {3.0, 0.0}, o);
  EXPECT_TRUE(g.configurations.empty());
  EXPECT_EQ(g.converged, 0);
}

TEST(GoalConfigurations, ExtraSeedsComeFirst) {
  const test::PlanningScene s = test::easy_scene();
  // A seed that already solves the problem is kept as the first configuration
  // (as it is when the posture pull is off; with it, it is pulled nearer the
  // start, as every converged seed is).
  GoalConfigurationOptions o;
  o.count = 1;
  o.posture_iterations = 0;
  const GoalConfigurations first = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(first.configurations.size(), 1u);
  o.extra_seeds = {first.configurations[0]};
  o.seed = 99;
  const GoalConfigurations again = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(again.configurations.size(), 1u);
  EXPECT_EQ(again.seeds_tried, 1);
  EXPECT_LT((again.configurations[0] - first.configurations[0]).norm(), 1e-9);
}

// issue 18 item 7: angles of joints without limits are periodic; a start
// shifted by 2 pi k gives the same configurations, all in [-pi, pi].
TEST(GoalConfigurations, AShiftedStartGivesTheSameConfigurations) {
  const test::PlanningScene s = test::deadlock_scene();
  Eigen::VectorXd shifted = s.start;
  shifted[0] += 2 * EIGEN_PI * 159155;
  shifted[2] -= 2 * EIGEN_PI * 3;
  const Eigen::VectorXd w = wrap_angles(s.arms.chain(), shifted);
  EXPECT_LE((w - s.start).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LE(w.cwiseAbs().maxCoeff(), EIGEN_PI);
  const GoalConfigurationOptions o;
  const GoalConfigurations a = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  const GoalConfigurations b = goal_configurations(s.arms, s.obstacles, shifted, s.goal, o);
  ASSERT_FALSE(a.configurations.empty());
  ASSERT_EQ(a.configurations.size(), b.configurations.size());
  for (size_t i = 0; i < a.configurations.size(); ++i) {
    EXPECT_LE((a.configurations[i] - b.configurations[i]).cwiseAbs().maxCoeff(), 1e-6) << i;
    EXPECT_LE(b.configurations[i].cwiseAbs().maxCoeff(), EIGEN_PI);
  }
}

TEST(GoalConfigurations, ADeadlineInThePastEndsTheSearchAndSaysSo) {
  const test::PlanningScene s = test::deadlock_scene();
  GoalConfigurationOptions o;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(0.0));
  EXPECT_TRUE(g.time_limited);
  EXPECT_TRUE(g.configurations.empty());
  EXPECT_FALSE(goal_configurations(s.arms, s.obstacles, s.start, s.goal).time_limited);
}

// issue 26 item 6: whole turns of a revolute joint give the same
// configuration; the one nearest the start that the limits allow is taken.
TEST(GoalConfigurations, NearestTurnsKeepTheConfigurationWithinTheLimits) {
  std::vector<JointLimits> limits(3, {-2 * EIGEN_PI, 2 * EIGEN_PI});
  limits[2] = {-1.0, 7.0};
  const Chain chain = make_planar_chain(std::vector<PlanarLink>(3, {0.4, 0, 0, 0}), {0, 0}, limits);
  Eigen::VectorXd q(3), start(3);
  q << 3.0, -5.3, 6.5;
  start << -3.0, -0.07, 0.2;
  const Eigen::VectorXd n = nearest_turns(chain, q, start);
  EXPECT_NEAR(n[0], 3.0 - 2 * EIGEN_PI, 1e-12);  // 0.28 from the start, not 6
  EXPECT_NEAR(n[1], -5.3 + 2 * EIGEN_PI, 1e-12);
  EXPECT_NEAR(n[2], 6.5 - 2 * EIGEN_PI, 1e-12);
  q[2] = 0.5;  // 0.5 - 2 pi is below the limit
  EXPECT_EQ(nearest_turns(chain, q, start)[2], 0.5);
  // Without limits any turn.
  const Chain free = make_planar_chain(std::vector<PlanarLink>(1, {0.4, 0, 0, 0}));
  EXPECT_NEAR(nearest_turns(free, Eigen::VectorXd::Constant(1, -3.0), Eigen::VectorXd::Constant(1, 40.0))[0],
              -3.0 + 14 * EIGEN_PI, 1e-9);
}

// issue 26 item 6: a UR5 plan turned its wrist 6 rad for nothing, because a
// goal configuration kept the random seed's wrist angle. Joints of +-2 pi:
// every configuration has each joint within pi of the start (a whole turn
// nearer is the same configuration), and they come nearest first.
TEST(GoalConfigurations, WideJointsTakeTheTurnNearestTheStart) {
  test::PlanningScene s = test::easy_scene();
  std::vector<JointLimits> limits(5, {-2 * EIGEN_PI, 2 * EIGEN_PI});
  s.arms = VirtualArms(make_planar_chain(std::vector<PlanarLink>(5, {0.4, 0, 0, 0}), {0, 0}, limits), {},
                       Task::planar_xy());
  GoalConfigurationOptions o;
  o.count = 6;
  const GoalConfigurations g = goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_GE(g.configurations.size(), 3u);
  expect_valid(s, g, o);
  double last = 0.0;
  for (const Eigen::VectorXd& q : g.configurations) {
    EXPECT_LE((q - s.start).cwiseAbs().maxCoeff(), EIGEN_PI + 1e-9);
    EXPECT_GE((q - s.start).norm(), last - 1e-12);  // nearest first
    last = (q - s.start).norm();
  }
}

// issue 26 item 6: the joints the end-point leaves free stay at the start's
// values: the Panda's flange roll (joint 7, its axis through the tool point)
// ends where the start has it, whatever the random seed put there; the
// configurations still reach the goal and are distinct.
TEST(GoalConfigurations, TheJointsTheEndPointLeavesFreeStayAtTheStart) {
  const VirtualArms arms(test::panda_chain(), {}, Task::spatial_xyz());
  const ArmCollisionModel model(arms.chain(), std::vector<double>(7, 0.03), {{2, 4}});
  const Shapes shapes({Shape::plane({0, 0, 1}, 0.0)});
  const World world(model, shapes);
  Eigen::VectorXd start(7);
  start << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  const Eigen::Vector3d goal(0.4, 0.3, 0.4);
  GoalConfigurationOptions o;
  o.count = 6;
  const GoalConfigurations g = goal_configurations(arms, world, start, goal, o);
  ASSERT_GE(g.configurations.size(), 3u);
  KinematicsData d(arms);
  for (const Eigen::VectorXd& q : g.configurations) {
    compute_positions(arms, q, d);
    EXPECT_LE((d.points.col(0) - goal).norm(), o.tolerance);
    EXPECT_NEAR(q[6], start[6], 1e-3) << q.transpose();
  }
  // Off, the seeds' wrist angles stay (the old behaviour).
  o.posture_iterations = 0;
  const GoalConfigurations off = goal_configurations(arms, world, start, goal, o);
  double worst = 0.0;
  for (const Eigen::VectorXd& q : off.configurations) worst = std::max(worst, std::abs(q[6] - start[6]));
  EXPECT_GT(worst, 0.1);
}

TEST(GoalConfigurations, BadOptionsNameTheField) {
  const test::PlanningScene s = test::easy_scene();
  const auto expect_refused = [&](const std::string& field, const std::function<void(GoalConfigurationOptions&)>& set) {
    GoalConfigurationOptions o;
    set(o);
    try {
      goal_configurations(s.arms, s.obstacles, s.start, s.goal, o);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field);
    }
  };
  expect_refused("goals.tolerance", [](GoalConfigurationOptions& o) { o.tolerance = -1; });
  EXPECT_THROW(goal_configurations(s.arms, s.obstacles, Eigen::VectorXd::Zero(3), s.goal), InputError);
  expect_refused("goals.posture_iterations", [](GoalConfigurationOptions& o) { o.posture_iterations = -1; });
  expect_refused("goals.stall_iterations", [](GoalConfigurationOptions& o) { o.stall_iterations = -1; });
}

// Issue 27: goals of every kind. The gripper pointing down (the tool's z
// axis along -z), its tool point 10 cm above the table beside the box.
const Eigen::Matrix3d kDown = Eigen::Vector3d(1, -1, -1).asDiagonal();
const Eigen::Vector3d kBesideTheBox(0.45, 0.15, 0.30);

// Every configuration meets its target by goal.hpp's own forward kinematics,
// is clear of the obstacles by varm's model and by the independent check of
// the whole robot (hand and open fingers), and lies within the limits.
void expect_serves(test::PandaAmong& p, const Goal& goal, const GoalConfigurations& g,
                   const GoalConfigurationOptions& o) {
  const VirtualArms& arms = p.scenario.arms;
  ASSERT_EQ(g.target_index.size(), g.configurations.size());
  KinematicsData d(arms);
  WorldData w(p.world);
  for (size_t i = 0; i < g.configurations.size(); ++i) {
    const Eigen::VectorXd& q = g.configurations[i];
    const int t = g.target_index[i];
    ASSERT_GE(t, 0);
    ASSERT_LT(t, goal.size());
    EXPECT_TRUE(goal_error(arms, goal[t], q, o.tolerance).met) << "configuration " << i << " of target " << t;
    compute_positions(arms, q, d);
    if (goal[t].kind != GoalKind::Joints) {
      EXPECT_GT(clearance(arms, p.world, d, w), o.min_clearance);
    }
    EXPECT_GT(p.check.distance(q), 0.0) << "configuration " << i;
    for (int k = 0; k < arms.dof(); ++k) {
      EXPECT_GE(q[k], arms.chain().link(k).limits->lower);
      EXPECT_LE(q[k], arms.chain().link(k).limits->upper);
    }
  }
}

TEST(GoalConfigurations, PoseTargetsMeetThePoseCollisionFree) {
  test::PandaAmong p(test::kTableAndBox);
  const Goal goal = Goal::pose(kBesideTheBox, kDown);
  GoalConfigurationOptions o;
  o.count = 4;
  const GoalConfigurations g = goal_configurations(p.scenario.arms, p.world, p.scenario.start, goal, o);
  ASSERT_GE(g.configurations.size(), 2u);
  EXPECT_LE(static_cast<int>(g.configurations.size()), o.count);
  expect_serves(p, goal, g, o);
  for (const Eigen::VectorXd& q : g.configurations) {
    const GoalError e = goal_error(p.scenario.arms, goal[0], q, o.tolerance);
    EXPECT_LE(e.end_error, 1e-4);
    EXPECT_LE(e.orientation_error, 1e-3);
    // The URDF's own tree: the tool point there, the hand above it.
    EXPECT_LE((p.check.link_origin(q, "panda_hand_tcp") - kBesideTheBox).norm(), 1e-4);
    const Eigen::Vector3d approach = p.check.link_origin(q, "panda_hand_tcp") - p.check.link_origin(q, "panda_hand");
    EXPECT_NEAR(approach.normalized().z(), -1.0, 1e-6);
  }
  for (size_t i = 1; i < g.configurations.size(); ++i)  // nearest the start first
    EXPECT_GE((g.configurations[i] - p.scenario.start).norm(),
              (g.configurations[i - 1] - p.scenario.start).norm() - 1e-12);
}

TEST(GoalConfigurations, APoseOnlyCollidingConfigurationsReachGetsNone) {
  // The tool point 1 cm above the table, pointing down: the fingers (4.6 cm
  // below the hand's base) are in the table in every configuration.
  test::PandaAmong p(test::kTableAndBox);
  const Goal goal = Goal::pose(Eigen::Vector3d(0.45, 0.15, 0.21), kDown);
  GoalConfigurationOptions o;
  o.max_seeds = 30;
  const GoalConfigurations g = goal_configurations(p.scenario.arms, p.world, p.scenario.start, goal, o);
  EXPECT_TRUE(g.configurations.empty());
  EXPECT_GT(g.converged, 0);  // the IK reached it: collisions ruled them out
  EXPECT_EQ(g.seeds_tried, o.max_seeds);  // the start and random ones, all tried
}

TEST(GoalConfigurations, AJointTargetIsItselfAndOneInCollisionIsRefusedNamingTheGoal) {
  test::PandaAmong p(test::kTableAndBox);
  const VirtualArms& arms = p.scenario.arms;
  Eigen::VectorXd free(7), into_table(7);
  free << 0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 0.785;
  into_table << 0.0, 1.2, 0.0, -0.8, 0.0, 1.5, 0.785;  // leaning forward, the hand in the table
  ASSERT_GT(p.check.distance(free), 0.01);
  ASSERT_LT(p.check.distance(into_table), 0.0);
  const GoalConfigurations g = goal_configurations(arms, p.world, p.scenario.start, Goal::joints(free));
  ASSERT_EQ(g.configurations.size(), 1u);
  EXPECT_EQ(g.configurations[0], free);
  EXPECT_EQ(g.target_index, std::vector<int>{0});
  try {
    goal_configurations(arms, p.world, p.scenario.start, Goal::joints(into_table));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goal");
    EXPECT_NE(std::string(e.what()).find("collision-free goal configuration"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacles[2]"), std::string::npos) << e.what();  // the table (1-based)
  }
  // In a set, the target's own index.
  const Goal set({Goal::joints(free)[0], Goal::joints(into_table)[0]});
  try {
    goal_configurations(arms, p.world, p.scenario.start, set);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "goals[2]");
  }
}

TEST(GoalConfigurations, SeveralTargetsSayWhichTargetEachConfigurationServes) {
  test::PandaAmong p(test::kTableAndBox);
  Eigen::VectorXd free(7);
  free << 0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 0.785;
  // A pose out of reach (no configuration), a reachable pose, a joint
  // target and a point: configurations of targets 1, 2 and 3 only.
  const Goal goal({Goal::pose(Eigen::Vector3d(1.5, 0.0, 0.5), kDown)[0], Goal::pose(kBesideTheBox, kDown)[0],
                   Goal::joints(free)[0], Goal::point(Eigen::Vector3d(0.45, -0.15, 0.32))[0]});
  GoalConfigurationOptions o;
  o.count = 3;
  o.max_seeds = 20;
  const GoalConfigurations g = goal_configurations(p.scenario.arms, p.world, p.scenario.start, goal, o);
  expect_serves(p, goal, g, o);
  for (const int t : {1, 2, 3})
    EXPECT_NE(std::find(g.target_index.begin(), g.target_index.end(), t), g.target_index.end()) << t;
  EXPECT_EQ(std::find(g.target_index.begin(), g.target_index.end(), 0), g.target_index.end());
  EXPECT_TRUE(std::is_sorted(g.target_index.begin(), g.target_index.end()));
  EXPECT_EQ(std::count(g.target_index.begin(), g.target_index.end(), 2), 1);
}

TEST(GoalConfigurations, APlanarPoseTarget) {
  // A planar arm's pose: the tip at a point with its angle phi.
  const test::PlanningScene s = test::easy_scene();
  const World world(s.obstacles, {});
  const double phi = 0.7;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Goal goal = Goal::pose(Eigen::Vector3d(s.goal.x(), s.goal.y(), 0.0), r);
  GoalConfigurationOptions o;
  o.count = 3;
  const GoalConfigurations g = goal_configurations(s.arms, world, s.start, goal, o);
  ASSERT_FALSE(g.configurations.empty());
  KinematicsData d(s.arms);
  WorldData w(world);
  for (const Eigen::VectorXd& q : g.configurations) {
    EXPECT_TRUE(goal_error(s.arms, goal[0], q, o.tolerance).met);
    compute_positions(s.arms, q, d);
    EXPECT_LE((d.tip.translation().head<2>() - s.goal).norm(), 1e-4);
    EXPECT_NEAR(std::remainder(std::atan2(d.tip.linear()(1, 0), d.tip.linear()(0, 0)) - phi, 2 * EIGEN_PI), 0.0, 1e-3);
    EXPECT_GT(clearance(s.arms, world, d, w), o.min_clearance);
  }
}

}  // namespace
}  // namespace varm
