// The hybrid planner: on a scene the local planner solves, its result is the
// local planner's (no global phase); on the scene where it deadlocks, the
// hybrid reaches the goal; every reported success passes the final check.

#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/planar.hpp"

#include <algorithm>
#include <atomic>
#include <functional>
#include <string>
#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "support/panda_table.hpp"
#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "support/sanitize.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/bench_scenes.hpp"

namespace varm {
namespace {

// OMPL's search bounded by a count (no test depends on the clock): the
// deadlock scene is solved long before it.
constexpr long long kSearchIterations = 200000;

void expect_reached(const test::PlanningScene& s, const HybridResult& r, const HybridOptions& o) {
  ASSERT_TRUE(r.plan.reached()) << to_string(r.status);
  EXPECT_EQ(r.plan.status, PlanStatus::Reached);
  EXPECT_EQ(r.plan.path.front(), s.start);
  EXPECT_EQ(r.plan.steps + 1, static_cast<int>(r.plan.path.size()));
  PathCheckOptions c;
  c.resolution = o.local.check_resolution;
  EXPECT_TRUE(check_path(s.arms, s.obstacles, r.plan.path, c).collision_free);
  KinematicsData d(s.arms);
  compute_positions(s.arms, r.plan.path.back(), d);
  EXPECT_LE((d.points.col(s.arms.num_points() - 1).head<2>() - s.goal).norm(), o.local.goal_tolerance);
  EXPECT_LE(r.plan.end_error, o.local.goal_tolerance);
}

// validate refuses the options as `change` sets them, naming `field`.
void expect_refused(const std::string& field, const std::function<void(HybridOptions&)>& change) {
  HybridOptions o;
  change(o);
  try {
    validate(o);
    ADD_FAILURE() << field << " set is accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field);
  }
}

// The nested options plan_hybrid derives from `local` and `seed` are refused
// when set otherwise, not overwritten; their defaults and the values they get pass.
TEST(HybridPlanner, RefusesNestedOptionsItWouldOverwrite) {
  EXPECT_NO_THROW(validate(HybridOptions{}));
  const std::vector<std::pair<const char*, std::function<void(HybridOptions&)>>> set = {
      {"goals.seed", [](HybridOptions& o) { o.goals.seed = 7; }},
      {"goals.solver.limits", [](HybridOptions& o) { o.goals.solver.limits = LimitMode::Clamp; }},
      {"goals.joint_min_clearance", [](HybridOptions& o) { o.goals.joint_min_clearance = 0.01; }},
      {"goals.collision", [](HybridOptions& o) { o.goals.collision.link_radius = 0.02; }},
      {"global.check", [](HybridOptions& o) { o.global.check.resolution = 0.01; }},
      {"shortening.check", [](HybridOptions& o) { o.shortening.check.collision.self_collision = false; }},
      {"shortening.seed", [](HybridOptions& o) { o.shortening.seed = 7; }},
  };
  for (const auto& [field, change] : set) expect_refused(field, change);
  expect_refused("goals.spatial_goal_count", [](HybridOptions& o) { o.spatial_goal_count = -1; });
  HybridOptions same;  // set to what the hybrid gives them
  same.seed = 7;
  same.goals.seed = 7;
  same.shortening.seed = 7;
  same.local.solver.limits = LimitMode::Clamp;
  same.goals.solver.limits = LimitMode::Clamp;
  same.local.check_resolution = 0.004;
  same.goals.joint_min_clearance = 0.004;
  same.global.check.resolution = 0.004;
  same.shortening.check.resolution = 0.004;
  EXPECT_NO_THROW(validate(same));
  const test::PlanningScene s = test::easy_scene();
  HybridOptions bad;
  bad.goals.seed = 7;
  EXPECT_THROW(plan_hybrid(s.arms, s.obstacles, s.start, s.goal, bad), InputError);
}

TEST(HybridPlanner, KeepsTheLocalResultWhenItReachesAndShorteningIsOff) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal, hybrid_local_defaults());
  ASSERT_TRUE(local.reached());
  HybridOptions o;
  o.shorten = false;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedLocal);
  EXPECT_FALSE(r.used_global);
  ASSERT_EQ(r.phases.size(), 1u);
  EXPECT_EQ(r.phases[0].name, "local");
  EXPECT_EQ(r.plan.path, local.path);
  expect_reached(s, r, o);
}

TEST(HybridPlanner, ShortensTheLocalResultWhenItReaches) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal, hybrid_local_defaults());
  ASSERT_TRUE(local.reached());
  const HybridOptions o;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedLocal);
  EXPECT_FALSE(r.used_global);
  ASSERT_EQ(r.phases.size(), 2u);
  EXPECT_EQ(r.phases[1].name, "shorten");
  EXPECT_EQ(r.plan.path.back(), local.path.back());
  EXPECT_LE(shortening_objective(s.arms, r.plan.path, o.shortening),
            shortening_objective(s.arms, local.path, o.shortening));
  EXPECT_EQ(r.plan.check.collision_free, true);
  expect_reached(s, r, o);
}

TEST(HybridPlanner, SolvesTheSceneWhereTheLocalPlannerDeadlocks) {
  const test::PlanningScene s = test::deadlock_scene();
  const PlanResult paper = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_EQ(paper.status, PlanStatus::Deadlock);
  HybridOptions o;
  // Seeded counts, not time, end the phases (under ASan on 2 busy cores this
  // run once took more than 5 s).
  // No deadline: counts end every phase, OMPL's search too
  o.global.max_iterations = kSearchIterations;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  EXPECT_TRUE(r.used_global);
  EXPECT_GT(r.goal_configurations, 0);
  ASSERT_GE(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[0].name, "local");
  // The hybrid's local phase stalls (hybrid_local_defaults), before the paper's deadlock rule ends it.
  EXPECT_EQ(r.phases[0].status, "stalled");
  EXPECT_LT(r.phases[0].waypoints, static_cast<int>(paper.path.size()));
  EXPECT_EQ(r.phases.back().name, "shorten");  // the whole path, local finish included
  expect_reached(s, r, o);
}

TEST(HybridPlanner, ItsLocalPhaseHasTheStallRuleAndTheGrownStepUnlessTurnedOff) {
  const HybridOptions o;
  EXPECT_EQ(o.local.stall_steps, hybrid_local_defaults().stall_steps);
  EXPECT_GT(o.local.stall_steps, 0);
  EXPECT_GT(o.local.step_growth, 1.0);
  EXPECT_GT(o.local.posture_gain, 0.0);
  // Off: the paper's planner in the local phase, which then ends in its deadlock.
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions off;
  off.local.stall_steps = 0;
  off.local.step_growth = 1.0;
  off.local.posture_gain = 0.0;
  // No deadline: counts end every phase, OMPL's search too
  off.global.max_iterations = kSearchIterations;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, off);
  ASSERT_FALSE(r.phases.empty());
  EXPECT_EQ(r.phases[0].status, "deadlock");
  EXPECT_EQ(r.phases[0].waypoints, static_cast<int>(plan(s.arms, s.obstacles, s.start, s.goal).path.size()));
  expect_reached(s, r, off);
}

TEST(HybridPlanner, GlobalAloneReachesToo) {
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o;
  o.local_first = false;
  // No deadline: counts end every phase, OMPL's search too
  o.global.max_iterations = kSearchIterations;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  EXPECT_EQ(r.phases.front().name, "goal_configurations");
  expect_reached(s, r, o);
}

TEST(HybridPlanner, UnreachableGoalIsAStatus) {
  const test::PlanningScene s = test::easy_scene();
  HybridOptions o;
  o.goals.max_seeds = 5;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, {5.0, 0.0}, o);
  EXPECT_EQ(r.status, HybridStatus::NoGoalConfiguration);
  EXPECT_FALSE(r.plan.reached());
}

// A deadline already past (a time limit of 0 or less) ends the run at its
// first phase: time_limit, no step taken.
TEST(HybridPlanner, APastDeadlineEndsTheRunAtOnce) {
  const test::PlanningScene s = test::easy_scene();
  for (const double limit : {-1.0, 0.0}) {
    const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, HybridOptions{}, Deadline::in(limit));
    EXPECT_EQ(r.status, HybridStatus::TimeLimit);
    EXPECT_TRUE(r.time_limited);
    ASSERT_EQ(r.plan.path.size(), 1u);
    EXPECT_EQ(r.plan.path.front(), s.start);
  }
}

double seconds_of(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Threads that keep every core busy while they live.
class BusyThreads {
 public:
  BusyThreads() {
    const unsigned n = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i)
      threads_.emplace_back([this] {
        volatile double x = 1.0;
        while (!stop_) x = std::sqrt(x + 1.0);
      });
  }
  ~BusyThreads() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

// issue 18 item 5: 1e12 s overflowed the conversion to nanoseconds and the
// search gave up after a millisecond; a limit beyond 1e9 s is none.
TEST(HybridPlanner, AHugeTimeLimitIsNoLimit) {
  const test::PlanningScene s = test::deadlock_scene();
  for (const double limit : {1e12, 1e300, HUGE_VAL}) {
    SCOPED_TRACE(limit);
    HybridOptions o;
    const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(limit));
    EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
    EXPECT_FALSE(r.time_limited);
    expect_reached(s, r, o);
  }
}

// issue 18 item 6: the same seed gives the same path whatever the load and
// whatever ran before in the process (OMPL is seeded per call).
TEST(HybridPlanner, TheSameSeedGivesTheSamePathUnderLoadAndAfterOtherRuns) {
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o;
  // No deadline: counts end every phase, OMPL's search too
  o.global.max_iterations = kSearchIterations;
  o.seed = 1;
  const HybridResult a = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(a.status, HybridStatus::ReachedGlobal);
  ASSERT_FALSE(a.time_limited);
  HybridOptions other = o;
  other.seed = 2;
  const HybridResult b = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, other);
  ASSERT_TRUE(b.plan.reached());
  HybridResult c;
  {
    BusyThreads load;
    c = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  }
  ASSERT_FALSE(c.time_limited);
  EXPECT_EQ(c.plan.path, a.plan.path);
  EXPECT_NE(b.plan.path, a.plan.path);  // the seed matters
  // The global planner alone, the same.
  o.local_first = false;
  const HybridResult g1 = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  const HybridResult g2 = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_TRUE(g1.plan.reached());
  EXPECT_EQ(g1.plan.path, g2.plan.path);
}

// issue 18 item 7: a start shifted by 2 pi k in a joint without limits plans
// as the start itself does, its path shifted by 2 pi k, beginning exactly at
// the start given.
TEST(HybridPlanner, EquivalentStartsPlanAlike) {
  const test::PlanningScene s = test::deadlock_scene();
  for (const bool local_first : {true, false}) {
    SCOPED_TRACE(local_first);
    HybridOptions o;
    // No deadline: counts end every phase, OMPL's search too
    o.global.max_iterations = kSearchIterations;
    o.local_first = local_first;
    Eigen::VectorXd shifted = s.start;
    shifted[0] += 2 * EIGEN_PI * 159155;  // about 1e6 rad
    const Eigen::VectorXd wrapped = wrap_angles(s.arms.chain(), shifted);
    ASSERT_NEAR(wrapped[0], s.start[0], 1e-9);
    const HybridResult r = plan_hybrid(s.arms, s.obstacles, shifted, s.goal, o);
    const HybridResult w = plan_hybrid(s.arms, s.obstacles, wrapped, s.goal, o);
    ASSERT_TRUE(r.plan.reached()) << to_string(r.status);
    ASSERT_TRUE(w.plan.reached()) << to_string(w.status);
    EXPECT_EQ(r.plan.path.front(), shifted);
    test::PlanningScene t = s;
    t.start = shifted;
    expect_reached(t, r, o);
    ASSERT_EQ(r.plan.path.size(), w.plan.path.size());
    const Eigen::VectorXd offset = shifted - wrapped;
    for (size_t i = 0; i < r.plan.path.size(); ++i)
      EXPECT_LE((r.plan.path[i] - offset - w.plan.path[i]).cwiseAbs().maxCoeff(), 1e-6) << i;
  }
}

// issue 18 item 8: a failed run describes the path it returns: the end
// error of its end, the clearance from a check of it; never a 0 made up.
TEST(HybridPlanner, AFailedRunHasHonestFields) {
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o;
  o.local_first = false;
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(1e-4));
  ASSERT_FALSE(r.plan.reached());
  ASSERT_FALSE(r.plan.path.empty());
  EXPECT_EQ(r.plan.path.front(), s.start);
  KinematicsData d(s.arms);
  compute_positions(s.arms, r.plan.path.back(), d);
  const double end_error = (d.points.col(s.arms.num_points() - 1).head<2>() - s.goal).norm();
  EXPECT_GT(end_error, o.local.goal_tolerance);
  EXPECT_DOUBLE_EQ(r.plan.end_error, end_error);
  PathCheckOptions c;
  c.resolution = o.local.check_resolution;
  const PathCheckResult check = check_path(s.arms, s.obstacles, r.plan.path, c);
  if (!std::isnan(r.plan.min_clearance)) {
    EXPECT_DOUBLE_EQ(r.plan.min_clearance, check.min_clearance);
  }
  EXPECT_GT(check.min_clearance, 0.0);
  EXPECT_EQ(r.plan.steps + 1, static_cast<int>(r.plan.path.size()));
}

// The local phase's path is checked only when it is the result: a run whose
// global search fails (one iteration, from the deadlock) returns the local
// path with the check of it (the same as an independent check_path), a run
// whose global phase succeeds returns the global path with its own.
TEST(HybridPlanner, ALocalPathThatIsTheResultCarriesItsCheck) {
  const test::PlanningScene s = test::deadlock_scene();
  PathCheckOptions c;
  for (const long long iterations : {1LL, 0LL}) {
    SCOPED_TRACE(iterations);
    HybridOptions o;
    o.probe_steps = 0;
    o.global.max_iterations = iterations;
    c.resolution = o.local.check_resolution;
    const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(30.0));
    ASSERT_FALSE(r.phases.empty());
    EXPECT_EQ(r.phases.front().name, "local");
    ASSERT_GT(r.plan.path.size(), 1u);
    const PathCheckResult check = check_path(s.arms, s.obstacles, r.plan.path, c);
    EXPECT_GT(r.plan.check.checks, 0);
    EXPECT_EQ(r.plan.check.checks, check.checks);
    EXPECT_EQ(r.plan.check.collision_free, check.collision_free);
    EXPECT_DOUBLE_EQ(r.plan.min_clearance, check.min_clearance);
    if (iterations == 1) {
      EXPECT_EQ(r.status, HybridStatus::GlobalFailed) << to_string(r.status);
      EXPECT_FALSE(r.plan.reached());
      EXPECT_TRUE(check.collision_free);
    } else {
      EXPECT_TRUE(r.plan.reached()) << to_string(r.status);
      EXPECT_TRUE(r.used_global);
    }
  }
}

// issue 12 item 1 / issue 18 item 5: every phase honours the time limit. A
// three-link arm 1e-8 rad from stretched (the local planner's steps are huge
// there) ran past 60 s with a 5 s limit.
TEST(HybridPlanner, EndsWithinItsTimeLimitNearASingularity) {
  const VirtualArms arms(test::planar_arm(3, 0.4), {}, Task::planar_xy());
  const Obstacles obstacles({Obstacle::circle({0.6, 0.6}, 0.1)});
  Eigen::VectorXd start(3);
  start << 0.0, 1e-8, 0.0;
  for (const bool local_first : {true, false}) {
    SCOPED_TRACE(local_first);
    HybridOptions o;
    o.local_first = local_first;
    const double time_limit = 2.0;
    HybridResult r;
    const double t =
        seconds_of([&] { r = plan_hybrid(arms, obstacles, start, {1.1, 0.0}, o, Deadline::in(time_limit)); });
    EXPECT_LE(t, time_limit + 2.0) << to_string(r.status);
    if (r.plan.reached()) {
      EXPECT_TRUE(r.plan.check.collision_free);
    }
  }
}

// issue 18 item 5: 1000 links with a 1 s limit took 32.7 s (the local
// phase). One solve (a QR of a 4000 x 1000 J, seconds under ASan) is not
// interrupted, so the promise is the limit plus the workspace and one solve:
// measured here on the same arm, not assumed. Under ASan + UBSan 300 links
// (the same 2 m arm): the test took 48-55 s there with 1000, 5 s with 300.
TEST(HybridPlanner, EndsWithinItsTimeLimitWithAThousandLinks) {
  const int n = test::sized(1000, 300);
  const VirtualArms arms(test::planar_arm(n, 2.0 / n), test::paper_points(n), Task::planar_xy());
  const Obstacles obstacles({Obstacle::circle({1.0, 0.6}, 0.1), Obstacle::segment({1.5, -0.2}, {1.5, 0.6})});
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(n, 1.0 / n);  // the same 2 m arm, curled by 1 rad
  const Eigen::Vector2d goal(0.2, 1.6);
  HybridOptions o;
  const double time_limit = 1.0;
  const double one_step = seconds_of([&] {  // the workspace, the kinematics and one solve
    PlannerWorkspace ws(arms, planar_world(obstacles, o.local), o.local);
    compute_kinematics(arms, start, ws.now);
    ws.weights.setOnes();
    ws.dx_star.setConstant(1e-3);
    ws.solver.solve(ws.now.jacobian, ws.weights, ws.dx_star, Eigen::VectorXd(), nullptr, ws.dq, ws.dx);
  });
  HybridResult r;
  const double t = seconds_of([&] { r = plan_hybrid(arms, obstacles, start, goal, o, Deadline::in(time_limit)); });
  EXPECT_LE(t, time_limit + 1.5 * one_step + 2.0) << to_string(r.status) << ", one step " << one_step << " s";
  if (r.plan.reached()) {
    EXPECT_TRUE(r.plan.check.collision_free);
  }
}

// The phases that this branch bounds itself (goal configurations, OMPL, the
// shortening, the final check) end within the limit on the deadlock scene.
TEST(HybridPlanner, EndsWithinItsTimeLimitAndSaysWhenItBound) {
  const test::PlanningScene s = test::deadlock_scene();
  for (const double limit : {1e-3, 0.02, 0.2}) {
    SCOPED_TRACE(limit);
    HybridOptions o;
    o.local_first = false;
    HybridResult r;
    const double t = seconds_of([&] { r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o, Deadline::in(limit)); });
    EXPECT_LE(t, limit + 2.0);
    if (r.plan.reached()) {
      expect_reached(s, r, o);
    } else {
      EXPECT_TRUE(r.time_limited) << to_string(r.status);
    }
  }
}

// Issue 27: every goal kind, the global planner alone (local_first off; the
// hybrid's local phases take the Goal from plan(), whose joint and pose goals
// come with issue 27's local planner). A URDF arm's paths pass the
// independent check of the whole robot.
const Eigen::Matrix3d kGripperDown = Eigen::Vector3d(1, -1, -1).asDiagonal();

HybridOptions global_by_counts() {
  HybridOptions o;
  o.local_first = false;
  // No deadline: counts end every phase, OMPL's search too
  o.global.max_iterations = kSearchIterations;
  return o;
}

void expect_clear_for_the_robot(test::PandaAmong& p, const HybridResult& r) {
  int piece = -1;
  std::string link;
  const double d = p.check.path_distance(r.plan.path, 2e-3, &piece, &link);
  EXPECT_GT(d, 0.0) << link << " meets an obstacle on piece " << piece;
}

TEST(HybridPlanner, GlobalReachesAJointGoalOnThePandaAmongObstacles) {
  test::PandaAmong p(test::kTableAndBox);
  // The hand pointing down 7 cm above the table, 12 cm to one side of the box
  // and then to the other (goal configurations of those poses): the straight
  // joint-space motion takes the hand through the box.
  Eigen::VectorXd from(7), goal_q(7);
  from << 0.015382387280215465, -0.031901732371754796, 0.21920724511771042, -2.2640540123521942,
      0.0087942079154608045, 2.2328964391537829, 1.014473454351817;
  goal_q << -0.0156069075418835, -0.031900141208925238, -0.21898373029319093, -2.2640540292782854,
      -0.0087849464536479682, 2.232896499993716, 0.55631605958389907;
  ASSERT_GT(p.check.distance(from), 0.0);
  ASSERT_GT(p.check.distance(goal_q), 0.0);
  ASSERT_LT(p.check.path_distance({from, goal_q}, 2e-3), 0.0);
  const HybridOptions o = global_by_counts();
  const HybridResult r = plan_hybrid(p.scenario.arms, p.world, from, Goal::joints(goal_q), o);
  ASSERT_EQ(r.status, HybridStatus::ReachedGlobal) << to_string(r.status);
  EXPECT_TRUE(r.plan.reached());
  EXPECT_GT(r.plan.path.size(), 2u);  // around the box
  EXPECT_EQ(r.plan.path.front(), from);
  EXPECT_LE((r.plan.path.back() - goal_q).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(r.plan.goal_index, 0);
  EXPECT_LE(r.plan.joint_error, 0.001);
  EXPECT_LE(r.plan.end_error, 1e-9);
  EXPECT_TRUE(r.plan.check.collision_free);
  EXPECT_EQ(r.goal_configurations, 1);
  expect_clear_for_the_robot(p, r);
}

TEST(HybridPlanner, GlobalMeetsAPoseGoalWithinAMillimetreAndAHundredthOfARadian) {
  test::PandaAmong p(test::kTableAndBox);
  const Eigen::Vector3d position(0.45, 0.15, 0.30);  // 10 cm above the table beside the box
  const Goal goal = Goal::pose(position, kGripperDown, 0.001, 0.01);
  HybridOptions o = global_by_counts();
  o.spatial_goal_seeds = 40;
  const HybridResult r = plan_hybrid(p.scenario.arms, p.world, p.scenario.start, goal, o);
  ASSERT_EQ(r.status, HybridStatus::ReachedGlobal) << to_string(r.status);
  EXPECT_LE(r.plan.end_error, 0.001);
  EXPECT_LE(r.plan.orientation_error, 0.01);
  EXPECT_TRUE(std::isnan(r.plan.joint_error));
  const GoalError e = goal_error(p.scenario.arms, goal[0], r.plan.path.back(), 0.005);
  EXPECT_TRUE(e.met);
  EXPECT_DOUBLE_EQ(e.end_error, r.plan.end_error);
  // The URDF's own tree agrees: the tool point there, the hand above it.
  const Eigen::Vector3d tcp = p.check.link_origin(r.plan.path.back(), "panda_hand_tcp");
  EXPECT_LE((tcp - position).norm(), 0.001);
  EXPECT_NEAR((tcp - p.check.link_origin(r.plan.path.back(), "panda_hand")).normalized().z(), -1.0, 1e-4);
  expect_clear_for_the_robot(p, r);
}

TEST(HybridPlanner, TheGoalIndexIsTheTargetsNotTheConfigurations) {
  test::PandaAmong p(test::kTableAndBox);
  Eigen::VectorXd goal_q(7);
  goal_q << 0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 0.785;
  // Target 0 is out of reach: the one configuration (index 0) serves target 1.
  const Goal goal({Goal::pose(Eigen::Vector3d(1.5, 0.0, 0.5), kGripperDown)[0], Goal::joints(goal_q)[0]});
  HybridOptions o = global_by_counts();
  o.spatial_goal_seeds = 10;
  const HybridResult r = plan_hybrid(p.scenario.arms, p.world, p.scenario.start, goal, o);
  ASSERT_EQ(r.status, HybridStatus::ReachedGlobal) << to_string(r.status);
  EXPECT_EQ(r.plan.goal_index, 1);
  EXPECT_LE(r.plan.joint_error, 0.001);
  EXPECT_LE((r.plan.path.back() - goal_q).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(HybridPlanner, NoTargetWithAConfigurationIsNoGoalConfiguration) {
  test::PandaAmong p(test::kTableAndBox);
  HybridOptions o = global_by_counts();
  o.spatial_goal_seeds = 10;
  const HybridResult r =
      plan_hybrid(p.scenario.arms, p.world, p.scenario.start, Goal::pose({1.5, 0.0, 0.5}, kGripperDown), o);
  EXPECT_EQ(r.status, HybridStatus::NoGoalConfiguration);
  EXPECT_FALSE(r.plan.reached());
  EXPECT_FALSE(r.used_global);
}

TEST(HybridPlanner, AJointGoalInCollisionIsRefusedNamingTheGoal) {
  test::PandaAmong p(test::kTableAndBox);
  Eigen::VectorXd into_table(7);
  into_table << 0.0, 1.2, 0.0, -0.8, 0.0, 1.5, 0.785;
  for (const bool local_first : {false, true}) {
    HybridOptions o = global_by_counts();
    o.local_first = local_first;
    try {
      plan_hybrid(p.scenario.arms, p.world, p.scenario.start, Goal::joints(into_table), o);
      FAIL() << "no exception";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "goal") << e.what();
      EXPECT_NE(std::string(e.what()).find("in collision"), std::string::npos) << e.what();
    }
  }
}

TEST(HybridPlanner, APlanarJointGoalEndsAtItModuloWholeTurns) {
  // Revolute joints without limits are periodic: a goal 2 pi away in joint 1
  // is the same configuration; the path ends at it modulo 2 pi, joint_error 0.
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o = global_by_counts();
  const World world = planar_world(s.obstacles, o.local);
  const HybridResult reach = plan_hybrid(s.arms, world, s.start, planar_goal(s.goal), o);
  ASSERT_TRUE(reach.plan.reached());
  Eigen::VectorXd goal_q = reach.plan.path.back();
  goal_q[0] += 2 * EIGEN_PI;
  const HybridResult r = plan_hybrid(s.arms, world, s.start, Goal::joints(goal_q), o);
  ASSERT_EQ(r.status, HybridStatus::ReachedGlobal) << to_string(r.status);
  EXPECT_LE(r.plan.joint_error, 1e-9);
  EXPECT_NEAR(std::remainder(r.plan.path.back()[0] - goal_q[0], 2 * EIGEN_PI), 0.0, 1e-9);
  expect_reached(s, r, o);  // also within the point tolerance of the point goal: the same end-point
}

// Needs plan() to take joint and pose goals (issue 27's local planner): the
// hybrid's local phases serve them.
TEST(HybridPlanner, TheHybridReachesJointAndPoseGoalsOnThePanda) {
  test::PandaAmong p(test::kTableAndBox);
  Eigen::VectorXd goal_q(7);
  goal_q << 0.3, 0.2, 0.0, -2.0, 0.0, 2.2, 0.785;
  HybridOptions o;
  o.global.max_iterations = kSearchIterations;
  o.spatial_goal_seeds = 40;
  for (const Goal& goal : {Goal::joints(goal_q), Goal::pose({0.45, 0.15, 0.30}, kGripperDown)}) {
    const HybridResult r = plan_hybrid(p.scenario.arms, p.world, p.scenario.start, goal, o);
    ASSERT_TRUE(r.plan.reached()) << to_string(r.status);
    EXPECT_TRUE(goal_error(p.scenario.arms, goal[0], r.plan.path.back(), 0.005).met);
    if (goal[0].kind == GoalKind::Joints) {
      EXPECT_LE((r.plan.path.back() - goal_q).cwiseAbs().maxCoeff(), 0.001);
    } else {
      EXPECT_LE(r.plan.end_error, 0.001);
      EXPECT_LE(r.plan.orientation_error, 0.01);
    }
    expect_clear_for_the_robot(p, r);
  }
}


// The probe (HybridOptions::probe_steps): bench scenes drawn with a seed other
// than the committed ones' (varm bench-scenes --seed 777).
test::PlanningScene bench_scene(SceneFamily family, int index, unsigned seed) {
  const BenchScene b = generate_bench_scene(family, index, seed);
  return {b.arms(), Obstacles(b.obstacles), b.start, b.goal};
}

// Whether `steps` is one of the probe's steps: probe_steps * 2^k.
bool probe_step(int steps, int first) {
  for (int s = first; s > 0 && s <= steps; s *= 2)
    if (s == steps) return true;
  return false;
}

TEST(HybridPlanner, TheProbeEndsALocalPhaseThatCreepsAndTheHybridStillReaches) {
  // random-01: the arm folds through itself toward a goal behind its base;
  // the local phase approaches at a fraction of its commanded motion.
  const test::PlanningScene s = bench_scene(SceneFamily::Random, 1, 777);
  HybridOptions o;
  o.global.max_iterations = kSearchIterations;
  ASSERT_GT(o.probe_steps, 0);
  HybridOptions off = o;
  off.probe_steps = 0;
  const HybridResult without = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, off);
  ASSERT_FALSE(without.phases.empty());
  ASSERT_NE(without.phases[0].status, "reached");
  ASSERT_GT(without.phases[0].waypoints - 1, o.probe_steps);  // the scene is one the probe is for
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  ASSERT_GE(r.phases.size(), 3u);
  EXPECT_EQ(r.phases[0].name, "local");
  EXPECT_EQ(r.phases[0].status, "probe_solved");
  // It ended at a probe's step, before the local phase's own end without it.
  EXPECT_TRUE(probe_step(r.phases[0].waypoints - 1, o.probe_steps)) << r.phases[0].waypoints;
  EXPECT_LT(r.phases[0].waypoints, without.phases[0].waypoints);
  const auto solved = std::find_if(r.phases.begin(), r.phases.end(), [](const PhaseInfo& p) {
    return p.name == "probe" && p.status == "solved";
  });
  EXPECT_NE(solved, r.phases.end());
  EXPECT_EQ(std::count_if(r.phases.begin(), r.phases.end(), [](const PhaseInfo& p) { return p.name == "global"; }), 0);
  expect_reached(s, r, o);
  // Deterministic per seed: the same path again, and under load.
  HybridResult again;
  {
    BusyThreads load;
    again = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  }
  ASSERT_FALSE(r.time_limited);
  ASSERT_FALSE(again.time_limited);
  EXPECT_EQ(again.plan.path, r.plan.path);
}

TEST(HybridPlanner, AProbeThatFindsNothingLeavesTheLocalPhaseAsItWas) {
  // channel-01: the local planner reaches after several probes' steps; the
  // global search finds nothing in the probes' few iterations.
  const test::PlanningScene s = bench_scene(SceneFamily::Channel, 1, 777);
  HybridOptions o;
  o.global.max_iterations = kSearchIterations;
  HybridOptions off = o;
  off.probe_steps = 0;
  const HybridResult without = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, off);
  const HybridResult r = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  ASSERT_EQ(without.status, HybridStatus::ReachedLocal);
  EXPECT_EQ(r.status, HybridStatus::ReachedLocal);
  ASSERT_FALSE(r.phases.empty());
  EXPECT_EQ(r.phases[0].waypoints, without.phases[0].waypoints);
  EXPECT_EQ(r.plan.path, without.plan.path);  // the same local path, shortened alike
  EXPECT_FALSE(r.used_global);
}

TEST(HybridPlanner, WhereTheLocalPhaseEndsBeforeTheFirstProbeNothingChanges) {
  // The deadlock scene: the local phase stalls before probe_steps.
  const test::PlanningScene s = test::deadlock_scene();
  HybridOptions o;
  o.global.max_iterations = kSearchIterations;
  HybridOptions off = o;
  off.probe_steps = 0;
  const HybridResult a = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, o);
  const HybridResult b = plan_hybrid(s.arms, s.obstacles, s.start, s.goal, off);
  ASSERT_FALSE(a.phases.empty());
  ASSERT_LT(a.phases[0].waypoints - 1, o.probe_steps);
  EXPECT_EQ(a.plan.path, b.plan.path);
  ASSERT_EQ(a.phases.size(), b.phases.size());
  for (size_t i = 0; i < a.phases.size(); ++i) EXPECT_EQ(a.phases[i].name, b.phases[i].name);
}

TEST(HybridPlanner, RefusesAProbeOutOfRange) {
  expect_refused("hybrid.probe_steps", [](HybridOptions& o) { o.probe_steps = -1; });
  expect_refused("hybrid.probe_iterations", [](HybridOptions& o) { o.probe_iterations = 0; });
}

}  // namespace
}  // namespace varm
