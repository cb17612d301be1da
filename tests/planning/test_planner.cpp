// The planner of Steps 1-5: the paper's Fig. 6 scenes reach the goal with
// positive clearance, the deadlock scene says so within its bound, the rules of
// Steps 1-3 hold, and a step allocates nothing.

#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"

namespace varm {
namespace {

struct Loaded {
  io::Scenario scenario;
  Obstacles obstacles;
  PlannerOptions options;
};

Loaded load(const std::string& name) {
  io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  Obstacles obs = s.obstacles;
  PlannerOptions o = s.planner.local;
  return {std::move(s), std::move(obs), o};
}

PlanResult run(const Loaded& l) {
  return plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, l.options);
}

class ReachingScenario : public ::testing::TestWithParam<const char*> {};

TEST_P(ReachingScenario, ReachesTheGoalWithPositiveClearance) {
  const Loaded l = load(GetParam());
  const PlanResult r = run(l);
  EXPECT_EQ(r.status, PlanStatus::Reached) << to_string(r.status);
  EXPECT_TRUE(r.reached());
  EXPECT_LE(r.end_error, l.options.goal_tolerance);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_TRUE(r.check.collision_free);
  ASSERT_EQ(r.path.size(), static_cast<size_t>(r.steps) + 1);
  EXPECT_TRUE(r.path.front().isApprox(l.scenario.start));
  // The end of the path is at the goal.
  KinematicsData d(l.scenario.arms);
  compute_positions(l.scenario.arms, r.path.back(), d);
  EXPECT_NEAR((d.points.col(d.points.cols() - 1).head<2>() - l.scenario.goal).norm(), r.end_error, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, ReachingScenario,
                         ::testing::Values("fig6a", "fig6b", "self_collision", "wall_gap",
                                           "concave", "arm10", "arm20"));

TEST(Planner, Fig6aTheArmBendsAroundTheLowerObstacle) {
  // Without obstacle avoidance the straight pull of the end-point runs the arm into the circles.
  Loaded l = load("fig6a");
  const PlanResult with = run(l);
  ASSERT_TRUE(with.reached());
  l.options.search_radius = 1e-6;  // nothing is ever near: only the goal pulls
  l.options.max_reweights = 0;
  l.options.max_halvings = 0;
  l.options.margin = 0.0;
  const PlanResult without = run(l);
  EXPECT_FALSE(without.reached()) << to_string(without.status);
}

TEST(Planner, DeadlockSceneEndsWithDeadlockWithinItsBound) {
  const Loaded l = load("deadlock");
  const PlanResult r = run(l);
  EXPECT_EQ(r.status, PlanStatus::Deadlock) << to_string(r.status);
  EXPECT_FALSE(r.reached());
  EXPECT_LT(r.steps, l.options.max_steps);
  EXPECT_TRUE(r.check.collision_free);  // stuck, but never in collision
  EXPECT_GT(r.end_error, l.options.goal_tolerance);
}

TEST(Planner, StepLimitAndStartInCollisionAreStatuses) {
  Loaded l = load("fig6a");
  l.options.max_steps = 3;
  const PlanResult r = run(l);
  EXPECT_EQ(r.status, PlanStatus::StepLimit);
  EXPECT_EQ(r.steps, 3);
  l.options.max_steps = 1000;
  const Obstacles on_arm({Obstacle::circle({0.38, 0.12}, 0.05)});
  const PlanResult c = plan(l.scenario.arms, on_arm, l.scenario.start, l.scenario.goal, l.options);
  EXPECT_EQ(c.status, PlanStatus::StartInCollision);
  EXPECT_EQ(c.steps, 0);
  EXPECT_FALSE(c.reached());
}

TEST(Planner, GoalInsideAnObstacleIsNeverReachedAndNeverHit) {
  Loaded l = load("fig6a");
  const Obstacles obs({Obstacle::circle(l.scenario.goal, 0.1)});
  const PlanResult r = plan(l.scenario.arms, obs, l.scenario.start, l.scenario.goal, l.options);
  EXPECT_FALSE(r.reached());
  EXPECT_TRUE(r.status == PlanStatus::Deadlock || r.status == PlanStatus::StepBlocked ||
              r.status == PlanStatus::MarginBlocked)
      << to_string(r.status);
  EXPECT_TRUE(r.check.collision_free);
  EXPECT_GT(r.min_clearance, 0.0);
}

TEST(Planner, StepsOneToThreeFollowEquations18To21) {
  const Loaded l = load("fig6a");
  const VirtualArms& arms = l.scenario.arms;
  const PlannerOptions& o = l.options;
  PlannerWorkspace ws(arms, planar_world(l.obstacles, o), o);
  // A configuration where some points are near the lower circle.
  const int n = arms.num_points();
  Eigen::VectorXd q = l.scenario.start;
  auto any_near = [&] {
    for (int i = 0; i < n - 1; ++i)
      if (ws.neighbour_count[static_cast<size_t>(i)] > 0) return true;
    return false;
  };
  for (int s = 0; s < 200 && !any_near(); ++s) planner_step(arms, l.obstacles, l.scenario.goal, o, ws, q);
  compute_kinematics(arms, q, ws.now);
  int near = 0;
  for (int i = 0; i < n; ++i) {
    plan_point_motion(arms, l.obstacles, l.scenario.goal, o, ws, i);
    const int count = ws.neighbour_count[static_cast<size_t>(i)];
    const Eigen::Vector2d p = ws.now.points.col(i).head<2>();
    const Eigen::Vector2d dx = ws.dx_star.segment<2>(2 * i);
    const double f = o.step * arms.arc_length(i) / arms.arc_length(n - 1);
    const double dg = (l.scenario.goal - p).norm();
    const double w = ws.weights[2 * i];
    EXPECT_EQ(ws.weights[2 * i + 1], w);
    EXPECT_LE(dx.norm(), f + 1e-15);  // eq. (19): delta <= f(i)
    double nearest = INFINITY;
    Eigen::Vector2d avoid = Eigen::Vector2d::Zero();
    for (int k = 0; k < count; ++k) {
      const Neighbour& nb = ws.neighbour(i, k);
      EXPECT_LT(nb.distance, o.search_radius);
      EXPECT_NEAR((p - nb.closest.head<2>()).norm(), nb.distance, 1e-9);
      EXPECT_EQ(nb.closest.z(), 0.0);  // a planar world
      // The arm's own links count only when the point is neither on nor next to them.
      if (nb.obstacle < 0) {
        EXPECT_GT(std::abs(nb.link - arms.point(i).link0), 1);
      }
      nearest = std::min(nearest, nb.distance);
      avoid += nb.away.head<2>() / nb.distance;
    }
    const double u = o.weight_unit;
    if (i < n - 1) {
      if (count == 0) {
        EXPECT_EQ(w, 1.0);  // nothing near: weight 1, hold still
        EXPECT_EQ(dx.norm(), 0.0);
      } else {
        ++near;
        EXPECT_NEAR(w, o.k_o / std::pow(nearest / u, 2), 1e-9 * w);  // eq. (20)
        EXPECT_LE(dx.norm(), nearest + 1e-15);
        EXPECT_GT(dx.dot(avoid), 0.0);  // away from what is near
      }
    } else {
      const double kg = o.k_g / (dg / u);
      EXPECT_NEAR(w, (count ? o.k_o / std::pow(nearest / u, 2) : 0.0) + kg, 1e-9 * w);  // eq. (21)
      EXPECT_GT(dx.dot(l.scenario.goal - p), 0.0);  // toward the goal
      EXPECT_LE(dx.norm(), dg + 1e-15);
    }
  }
  EXPECT_GT(near, 0);  // the configuration does exercise eq. (20)
}

TEST(Planner, SelfCollisionRuleFindsTheArmsOwnLinks) {
  const Loaded l = load("self_collision");
  PlannerWorkspace ws(l.scenario.arms, planar_world(l.obstacles, l.options), l.options);
  // Along the plan, points find the arm's own links within their areas.
  Eigen::VectorXd q = l.scenario.start;
  int self = 0;
  for (int s = 0; s < 100 && self == 0; ++s) {
    planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q);
    for (int i = 0; i < l.scenario.arms.num_points(); ++i)
      for (int k = 0; k < ws.neighbour_count[static_cast<size_t>(i)]; ++k) self += ws.neighbour(i, k).link >= 0;
  }
  EXPECT_GT(self, 0);
  PlannerOptions off = l.options;
  off.self_collision = false;
  PlannerWorkspace ws2(l.scenario.arms, planar_world(l.obstacles, off), off);
  compute_kinematics(l.scenario.arms, l.scenario.start, ws2.now);
  for (int i = 0; i < l.scenario.arms.num_points(); ++i) {
    plan_point_motion(l.scenario.arms, l.obstacles, l.scenario.goal, off, ws2, i);
    EXPECT_EQ(ws2.neighbour_count[static_cast<size_t>(i)], 0);
  }
}

TEST(Planner, StepFiveAloneKeepsEveryAcceptedStepOutOfCollision) {
  // Searched areas too small to see anything: only Step 5 stands between the arm and the circles.
  Loaded l = load("fig6a");
  l.options.search_radius = 1e-6;
  PlannerWorkspace ws(l.scenario.arms, planar_world(l.obstacles, l.options), l.options);
  Eigen::VectorXd q = l.scenario.start;
  KinematicsData d(l.scenario.arms);
  int retried = 0;
  for (int s = 0; s < 200; ++s) {
    const StepResult r = planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q);
    if (r.status != StepStatus::Moved) break;
    retried += r.reweights + r.halvings;
    compute_positions(l.scenario.arms, q, d);
    EXPECT_FALSE(in_collision(l.scenario.arms, l.obstacles, d));
    EXPECT_NEAR(clearance(l.scenario.arms, l.obstacles, d), r.clearance, 1e-12);
  }
  EXPECT_GT(retried, 0);  // Step 5 did re-weight or halve
}

TEST(Planner, StepAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  for (const double growth : {1.0, 2.0}) {  // the paper's step and the clearance-grown one
    Loaded l = load("fig6a");
    l.options.step_growth = growth;
    PlannerWorkspace ws(l.scenario.arms, planar_world(l.obstacles, l.options), l.options);
    Eigen::VectorXd q = l.scenario.start;
    planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q);
    size_t allocations = 0;
    int moved = 0;
    for (int s = 0; s < 60; ++s) {
      test::AllocationCounter count;
      const StepResult r = planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q);
      allocations += count.count();
      moved += r.status == StepStatus::Moved;
    }
    EXPECT_EQ(allocations, 0u) << "step_growth " << growth;
    EXPECT_GT(moved, 30);
  }
}

TEST(Planner, RejectsNonPlanarTasksAndBadOptions) {
  const VirtualArms xyphi(test::paper_arm(), test::paper_points(), Task::planar_xyphi());
  try {
    PlannerWorkspace ws(xyphi, planar_world(Obstacles(), PlannerOptions{}), PlannerOptions{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "task");
  }
  const VirtualArms xy(test::paper_arm(), test::paper_points(), Task::planar_xy());
  PlannerOptions bad;
  bad.k_i = 1.0;
  try {
    plan(xy, Obstacles(), Eigen::VectorXd::Zero(5), Eigen::Vector2d(1, 1), bad);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner.k_i");
  }
  EXPECT_THROW(plan(xy, Obstacles(), Eigen::VectorXd::Zero(4), Eigen::Vector2d(1, 1)), InputError);
}

TEST(Planner, StatusNames) {
  EXPECT_EQ(to_string(PlanStatus::Reached), "reached");
  EXPECT_EQ(to_string(PlanStatus::Deadlock), "deadlock");
  EXPECT_EQ(to_string(PlanStatus::Stalled), "stalled");
  EXPECT_EQ(to_string(PlanStatus::PathInCollision), "path_in_collision");
  EXPECT_EQ(to_string(StepStatus::Blocked), "blocked");
  EXPECT_EQ(to_string(PlanStatus::MarginBlocked), "margin_blocked");
  EXPECT_EQ(to_string(StepStatus::MarginBlocked), "margin_blocked");
}

// Issue 26, item 5: two links of 1 m, the first under a disc 2 cm above it
// (margin 5 cm, a searched area of 1 mm: Steps 1-3 do not see the disc).
// Every step toward the goal turns link 1 into the disc: Step 5 holds joint
// 1 still and joint 2 moves (before: `collision` at step 0). The steps
// allocate nothing; link 1 never comes closer; the plan, which needs link 1
// where the margin forbids it, ends margin_blocked, with the pair.
TEST(Planner, APairWithinTheMarginIsHeldAndTheRestOfTheArmMoves) {
  const VirtualArms arms(test::planar_arm(2, 1.0), {}, Task::planar_xy());
  const Obstacles disc({Obstacle::circle({0.5, 0.12}, 0.1)});
  PlannerOptions o;
  o.margin = 0.05;
  o.search_radius = 0.001;
  const Eigen::Vector2d goal(1.0, 1.0);
  PlannerWorkspace ws(arms, planar_world(disc, o), o);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  size_t allocations = 0;
  int held = 0, moved = 0;
  for (int step = 0; step < 20; ++step) {
    const Eigen::VectorXd before = q;
    StepResult r;
    {
      test::AllocationCounter count;
      r = planner_step(arms, disc, goal, o, ws, q);
      allocations += count.count();
    }
    if (r.status != StepStatus::Moved) break;
    ++moved;
    if (r.frozen > 0) {
      ++held;
      EXPECT_EQ(q[0], before[0]);  // held exactly
      EXPECT_NE(q[1], before[1]);  // the rest moves
      EXPECT_EQ(r.blocking.link, 0);
      EXPECT_EQ(r.blocking.obstacle, 0);
    }
  }
  EXPECT_GT(moved, 0);
  EXPECT_GT(held, 0);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
  const PlanResult r = plan(arms, disc, Eigen::VectorXd::Zero(2), goal, o);
  EXPECT_GT(r.steps, 0);
  EXPECT_EQ(r.status, PlanStatus::MarginBlocked) << to_string(r.status);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_EQ(r.blocking.link, 0);
  EXPECT_FALSE(r.hint.empty());
  KinematicsData d(arms);
  for (const Eigen::VectorXd& w : r.path) {
    compute_positions(arms, w, d);
    EXPECT_GE(link_clearance(disc, d, 0).distance, 0.02 - 1e-9);
  }
}

// Issue 26, item 5: one link of 1 m under a disc 2 cm above it, a margin of
// 5 cm and a searched area of 1 mm (Steps 1-3 do not see the disc): every
// step toward the goal above turns the link into it. Stopped by the margin
// at positive clearance, the status is margin_blocked with the pair and a
// hint, not `collision`.
TEST(Planner, StoppedByTheMarginAtPositiveClearanceIsMarginBlocked) {
  const VirtualArms arms(test::planar_arm(1, 1.0), {}, Task::planar_xy());
  const Obstacles disc({Obstacle::circle({0.8, 0.12}, 0.1)});
  PlannerOptions o;
  o.margin = 0.05;
  o.search_radius = 0.001;
  const PlanResult r = plan(arms, disc, Eigen::VectorXd::Zero(1), Eigen::Vector2d(0.0, 1.0), o);
  EXPECT_EQ(r.status, PlanStatus::MarginBlocked) << to_string(r.status);
  EXPECT_FALSE(r.reached());
  EXPECT_EQ(r.steps, 0);
  EXPECT_GT(r.min_clearance, 0.0);
  EXPECT_EQ(r.blocking.link, 0);
  EXPECT_EQ(r.blocking.obstacle, 0);
  EXPECT_NEAR(r.blocking.distance, 0.02, 1e-9);
  EXPECT_NE(r.hint.find("planner.margin"), std::string::npos) << r.hint;
  EXPECT_NE(r.hint.find("obstacles[1]"), std::string::npos) << r.hint;
  // Without the margin the same step goes through, and the disc then ends it as a collision would.
  o.margin = 0.0;
  const PlanResult free = plan(arms, disc, Eigen::VectorXd::Zero(1), Eigen::Vector2d(0.0, 1.0), o);
  EXPECT_GT(free.steps, 0);
  EXPECT_NE(free.status, PlanStatus::MarginBlocked);
}

// The arm of issue 12 item 1: three links of 0.4 m, no virtual points, goal
// [1.1, 0], a disc at (0.6, 0.6); started nearly straight, J is nearly singular.
struct NearSingular {
  VirtualArms arms{test::planar_arm(3, 0.4), {}, Task::planar_xy()};
  Obstacles obstacles{{Obstacle::circle({0.6, 0.6}, 0.1)}};
  Eigen::Vector2d goal{1.1, 0.0};
  Eigen::VectorXd start(double bend) const { return Eigen::Vector3d(0.0, bend, 0.0); }
};

TEST(Planner, AStepNeverExceedsMaxJointStep) {
  const NearSingular scene;
  PlannerOptions o;
  for (const double bend : {1e-6, 1e-8, 1e-3}) {
    PlannerWorkspace ws(scene.arms, planar_world(scene.obstacles, o), o);
    Eigen::VectorXd q = scene.start(bend);
    for (int k = 0; k < 40; ++k) {
      const Eigen::VectorXd before = q;
      const StepResult r = planner_step(scene.arms, scene.obstacles, scene.goal, o, ws, q);
      if (r.status != StepStatus::Moved) break;
      // Issue 12: at a bend of 1e-6 the first step was |dq| = 6e4 rad.
      EXPECT_LE((q - before).cwiseAbs().maxCoeff(), o.max_joint_step * (1 + 1e-12)) << "bend " << bend;
    }
  }
  // A smaller bound holds on an ordinary scene too, and the plan still ends within its step limit.
  const Loaded l = load("fig6a");
  PlannerOptions small = l.options;
  small.max_joint_step = 0.01;
  const PlanResult r = plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, small);
  ASSERT_GT(r.path.size(), 1u);
  for (size_t w = 0; w + 1 < r.path.size(); ++w)
    EXPECT_LE((r.path[w + 1] - r.path[w]).cwiseAbs().maxCoeff(), 0.01 * (1 + 1e-12));
  EXPECT_LE(r.steps, small.max_steps);
}

TEST(Planner, NearASingularityThePlanIsQuickAndHonest) {
  // Issue 12: from a bend of 1e-8 rad the plan took about a minute (the final
  // check sampled a step of millions of radians).
  const NearSingular scene;
  PlannerOptions o;
  const PlanResult r = plan(scene.arms, scene.obstacles, scene.start(1e-8), scene.goal, o, Deadline::in(5.0));
  EXPECT_LE(r.steps, o.max_steps);
  EXPECT_LT(r.check.checks, 100000);
  if (r.reached()) {
    PathCheckOptions c;
    EXPECT_TRUE(check_path(scene.arms, scene.obstacles, r.path, c).collision_free);
  }
}

TEST(Planner, TheTimeLimitEndsThePlanWhichIsThenNotReached) {
  const Loaded l = load("arm20");
  const PlannerOptions o = l.options;
  // Over before the first step: a tiny limit, and zero, negative, NaN (a
  // deadline already past).
  for (const double limit : {1e-9, 0.0, -1.0, std::nan("")}) {
    const PlanResult r =
        plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, o, Deadline::in(limit));
    EXPECT_EQ(r.status, PlanStatus::TimeLimit) << limit;
    EXPECT_FALSE(r.reached());
    EXPECT_EQ(r.path.size(), static_cast<size_t>(r.steps) + 1);
  }
  EXPECT_EQ(to_string(PlanStatus::TimeLimit), "time_limit");
  // Huge and infinite limits are no limit (no overflow of the clock's ticks).
  for (const double big : {1e12, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, o, Deadline::in(big)).status,
              run(l).status);
  }
}

TEST(Planner, RefusesACheckResolutionBelowWhatTheArmAllows) {
  // Issue 18: 1e-17 m on a 1 m link looped forever in the final check.
  const VirtualArms arms(test::planar_arm(1, 1.0), {}, Task::planar_xy());
  const Obstacles obs({Obstacle::circle({0.5, 0.5}, 1e-6)});
  PlannerOptions o;
  o.check_resolution = 1e-17;
  try {
    plan(arms, obs, Eigen::VectorXd::Zero(1), Eigen::Vector2d(0.0, 1.0), o);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "planner.check_resolution");
    EXPECT_NE(std::string(e.what()).find("at least"), std::string::npos) << e.what();
  }
  o.check_resolution = min_check_resolution(arms);  // the smallest allowed plans, and ends
  const PlanResult r = plan(arms, obs, Eigen::VectorXd::Zero(1), Eigen::Vector2d(0.0, 1.0), o, Deadline::in(5.0));
  EXPECT_LE(r.steps, o.max_steps);
  o.max_joint_step = 0.0;
  EXPECT_THROW(plan(arms, obs, Eigen::VectorXd::Zero(1), Eigen::Vector2d(0.0, 1.0), o), InputError);
}

TEST(Planner, AStepPastTheDeadlineStartsNoFurtherSolve) {
  // The scene of the Step 5 test above: find a step that re-weights, then
  // take it again with its deadline passed.
  Loaded l = load("fig6a");
  l.options.search_radius = 1e-6;
  PlannerWorkspace ws(l.scenario.arms, planar_world(l.obstacles, l.options), l.options);
  Eigen::VectorXd q = l.scenario.start;
  bool found = false;
  for (int s = 0; s < 200 && !found; ++s) {
    const Eigen::VectorXd before = q;
    const StepResult r = planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q);
    if (r.status != StepStatus::Moved) break;
    if (r.reweights > 0) {
      found = true;
      q = before;
    }
  }
  ASSERT_TRUE(found);
  const Eigen::VectorXd before = q;
  const StepResult late =
      planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q, Deadline::in(0.0));
  EXPECT_EQ(late.status, StepStatus::TimeLimit);
  EXPECT_EQ(to_string(late.status), "time_limit");
  EXPECT_EQ(q, before);  // not moved
  EXPECT_EQ(planner_step(l.scenario.arms, l.obstacles, l.scenario.goal, l.options, ws, q).status, StepStatus::Moved);
}

// The stall rule and the clearance-grown step (PlannerOptions::stall_steps,
// ::step_growth): off in the paper's planner, on in the hybrid's local phase.

PlannerOptions with_stall(PlannerOptions o, double growth) {
  o.stall_steps = 30;
  o.stall_approach = 0.01;
  o.stall_motion = 0.05;
  o.step_growth = growth;
  return o;
}

TEST(Planner, ThePapersPlannerHasNeitherTheStallRuleNorTheGrownStep) {
  const PlannerOptions o;
  EXPECT_EQ(o.stall_steps, 0);
  EXPECT_EQ(o.step_growth, 1.0);
}

TEST(Planner, TheStallRuleEndsTheDeadlockSceneSoonerOnTheSamePath) {
  const Loaded l = load("deadlock");
  const PlanResult paper = run(l);
  ASSERT_EQ(paper.status, PlanStatus::Deadlock);
  const PlannerOptions o = with_stall(l.options, 1.0);
  const PlanResult r = plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, o);
  EXPECT_EQ(r.status, PlanStatus::Stalled) << to_string(r.status);
  EXPECT_FALSE(r.reached());
  // Sooner than the deadlock rule ends it (deadlock_steps after the last progress).
  EXPECT_LT(r.steps, paper.steps);
  EXPECT_GE(r.steps, o.stall_steps);
  // The rule only ends the plan: its path is the start of the paper's.
  ASSERT_LE(r.path.size(), paper.path.size());
  for (size_t w = 0; w < r.path.size(); ++w) EXPECT_EQ(r.path[w], paper.path[w]) << w;
  EXPECT_TRUE(r.check.collision_free);
}

TEST(Planner, TheStallRuleAndTheGrownStepReachWhereThePapersPlannerReaches) {
  // The paper's reaching scenes and the planar benchmark (scenarios/bench):
  // every scene the paper's planner reaches is still reached, and certified.
  std::vector<std::string> names = {"fig6a", "fig6b", "self_collision", "wall_gap", "concave", "arm10", "arm20"};
  for (const char* family : {"channel", "passage", "random", "wall"})
    for (int i = 0; i < 5; ++i) names.push_back(std::string("bench/") + family + "-0" + std::to_string(i));
  int reached = 0;
  for (const std::string& name : names) {
    const Loaded l = load(name);
    if (!run(l).reached()) continue;
    ++reached;
    for (const double growth : {1.0, 2.0}) {
      const PlanResult r =
          plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, with_stall(l.options, growth));
      EXPECT_EQ(r.status, PlanStatus::Reached) << name << ", step_growth " << growth << ": " << to_string(r.status);
      PathCheckOptions c;
      c.resolution = l.options.check_resolution;
      EXPECT_TRUE(check_path(l.scenario.arms, l.obstacles, r.path, c).collision_free) << name;
    }
  }
  EXPECT_GE(reached, 15);  // the paper's 7 and most of the benchmark's 20
}

TEST(Planner, AGrownStepFollowsTheClearanceWithinItsBounds) {
  // wall-01 keeps clearances above the searched radius for most of its steps.
  for (const double max_point_step : {0.03, 0.06}) {
    for (const double growth : {1.0, 2.0, 10.0}) {
      Loaded l = load("bench/wall-01");
      PlannerOptions& o = l.options;
      o.step_growth = growth;
      o.max_point_step = max_point_step;
      const VirtualArms& arms = l.scenario.arms;
      PlannerWorkspace ws(arms, planar_world(l.obstacles, o), o);
      Eigen::VectorXd q = l.scenario.start;
      double before = std::nan("");  // the arm's clearance before the step, as the last step left it
      const double cap = std::max(1.0, std::min(growth, max_point_step / o.step));
      int grown = 0;
      for (int k = 0; k < 400; ++k) {
        const Eigen::VectorXd q0 = q;
        const StepResult r = planner_step(arms, l.obstacles, l.scenario.goal, o, ws, q);
        if (r.status != StepStatus::Moved) break;
        // f(n) = step * clamp(c / r, 1, min(step_growth, max_point_step / step)).
        if (k > 0) {
          EXPECT_NEAR(ws.step_scale, std::clamp(before / o.search_radius, 1.0, cap), 1e-12);
        }
        EXPECT_GE(ws.step_scale, 1.0);
        EXPECT_LE(ws.step_scale, cap);
        EXPECT_LE(r.commanded, o.step * ws.step_scale * (1 + 1e-12));
        EXPECT_LE(r.commanded, std::max(o.step, o.max_point_step) * (1 + 1e-12));
        EXPECT_LE((q - q0).cwiseAbs().maxCoeff(), o.max_joint_step * (1 + 1e-12));
        grown += r.commanded > o.step * (1 + 1e-9);
        before = r.clearance;
      }
      if (growth > 1) {
        EXPECT_GT(grown, 0) << growth;
      } else {
        EXPECT_EQ(grown, 0);
      }
    }
  }
}

TEST(Planner, RejectsBadStallAndGrowthOptions) {
  const Loaded l = load("fig6a");
  auto field_of = [&](PlannerOptions o) {
    try {
      plan(l.scenario.arms, l.obstacles, l.scenario.start, l.scenario.goal, o);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  PlannerOptions o = l.options;
  o.stall_steps = -1;
  EXPECT_EQ(field_of(o), "planner.stall_steps");
  for (const double bad : {0.0, 1.5, std::nan("")}) {
    o = l.options;
    o.stall_approach = bad;
    EXPECT_EQ(field_of(o), "planner.stall_approach");
    o = l.options;
    o.stall_motion = bad;
    EXPECT_EQ(field_of(o), "planner.stall_motion");
  }
  for (const double bad : {0.5, std::numeric_limits<double>::infinity(), std::nan("")}) {
    o = l.options;
    o.step_growth = bad;
    EXPECT_EQ(field_of(o), "planner.step_growth");
  }
}

}  // namespace
}  // namespace varm
