// The planner registry: one table of names for the CLI, bench-plan and
// Python; every entry plans the same problem, and its outcome's bool is its
// status (no separate flag that could disagree).
#include "varm/planning/planner_registry.hpp"
#include "varm/planning/planar.hpp"

#include <set>

#include <gtest/gtest.h>

#include "support/planning_scenes.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

TEST(PlannerRegistry, NamesAreUniqueAndFoundAndAMisspellingIsRefusedWithTheList) {
  const std::vector<std::string> names = planner_names();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const char* must : {"local", "null_space", "hybrid", "global", "varm_rrt_connect", "rrt_connect", "rrt_connect_raw"})
    EXPECT_EQ(find_planner(must, "--planner").name, must);
  try {
    find_planner("hybird", "--planners");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("--planners", 0), 0u) << what;
    EXPECT_NE(what.find("did you mean \"hybrid\""), std::string::npos) << what;
    for (const std::string& n : names) EXPECT_NE(what.find(n), std::string::npos) << n;
  }
}

// The hybrid's global phase and "global" are varm's RRTConnect unless told
// otherwise; OMPL's stays for its names.
TEST(PlannerRegistry, TheGlobalSearchIsVarmsRrtConnectByDefault) {
  EXPECT_EQ(PlanSettings{}.global, GlobalAlgorithm::VarmRRTConnect);
  EXPECT_EQ(HybridOptions{}.global.algorithm, GlobalAlgorithm::VarmRRTConnect);
  const test::PlanningScene s = test::deadlock_scene();
  const World world = planar_world(s.obstacles, PlannerOptions{});
  const Goal goal = Goal::point(planar_goal(s.goal));
  PlanSettings settings;
  settings.time_limit = 1e12;  // the counts end every phase
  const PlannerOutcome h = find_planner("hybrid", "x").run({s.arms, world, s.start, goal}, settings);
  ASSERT_TRUE(h.hybrid);
  EXPECT_TRUE(h) << h.status;
  EXPECT_TRUE(h.hybrid->used_global);
  const PlannerOutcome v = find_planner("varm_rrt_connect", "x").run({s.arms, world, s.start, goal}, settings);
  EXPECT_TRUE(v) << v.status;
  EXPECT_TRUE(check_path(s.arms, world, v.plan.path).collision_free);
}

TEST(PlannerRegistry, EveryEntryPlansAndItsOutcomeIsItsStatus) {
  const test::PlanningScene s = test::easy_scene();
  const World world = planar_world(s.obstacles, PlannerOptions{});
  const Eigen::VectorXd start = s.start;
  const Goal goal = Goal::point(planar_goal(s.goal));
  for (const PlannerEntry& e : planner_registry()) {
    PlanSettings settings;
    settings.local = e.hybrid_defaults ? hybrid_local_defaults() : PlannerOptions{};
    settings.time_limit = 5.0;  // an outer bound only: nothing below depends on it binding
    const PlannerOutcome o = e.run({s.arms, world, start, goal}, settings);
    EXPECT_EQ(static_cast<bool>(o), o.plan.status == PlanStatus::Reached) << e.name;
    EXPECT_EQ(static_cast<bool>(o), o.plan.reached()) << e.name;
    EXPECT_FALSE(o.status.empty()) << e.name;
    EXPECT_EQ(o.hybrid.has_value(), e.name != "local" && e.name != "null_space") << e.name;
    if (o.hybrid) {
      EXPECT_EQ(static_cast<bool>(*o.hybrid), static_cast<bool>(o)) << e.name;
    }
    // The local planner reaches the easy scene's goal by its steps alone, and
    // the hybrid's local phase with it (no search whose end depends on time).
    if (e.name == "local" || e.name == "hybrid") {
      EXPECT_TRUE(o) << e.name << ": " << o.status;
      ASSERT_FALSE(o.plan.path.empty());
      EXPECT_EQ(o.plan.path.front(), start) << e.name;
    }
  }
}

TEST(PlannerRegistry, ThePlanResultsBoolFollowsItsStatus) {
  PlanResult r;
  for (PlanStatus st : {PlanStatus::Reached, PlanStatus::Deadlock, PlanStatus::PathInCollision, PlanStatus::TimeLimit}) {
    r.status = st;
    EXPECT_EQ(r.reached(), st == PlanStatus::Reached);
    EXPECT_EQ(static_cast<bool>(r), st == PlanStatus::Reached);
  }
  GlobalPlanResult g;
  g.status = GlobalStatus::Solved;
  EXPECT_TRUE(g.solved());
  g.status = GlobalStatus::Timeout;
  EXPECT_FALSE(static_cast<bool>(g));
}

// HybridSettings{} is HybridOptions{}: applying it changes nothing.
TEST(PlannerRegistry, DefaultHybridSettingsAreTheLibrarysOptions) {
  HybridOptions o;
  apply(HybridSettings{}, o);
  const HybridOptions d;
  EXPECT_EQ(o.shorten, d.shorten);
  EXPECT_EQ(o.shortening.max_attempts, d.shortening.max_attempts);
  EXPECT_EQ(o.spatial_shortening_attempts, d.spatial_shortening_attempts);
  EXPECT_EQ(o.goals.count, d.goals.count);
  EXPECT_EQ(o.spatial_goal_count, d.spatial_goal_count);
  EXPECT_EQ(o.spatial_goal_seeds, d.spatial_goal_seeds);
  EXPECT_EQ(o.probe_steps, d.probe_steps);
  EXPECT_EQ(o.probe_iterations, d.probe_iterations);
  EXPECT_NO_THROW(validate(HybridSettings{}));
}

// The settings reach the run: no shortening phase without `shorten`, and the
// goal configurations at most `goal_count`.
TEST(PlannerRegistry, HybridSettingsReachTheHybrid) {
  const test::PlanningScene s = test::deadlock_scene();
  const World world = planar_world(s.obstacles, PlannerOptions{});
  const Goal goal = Goal::point(planar_goal(s.goal));
  PlanSettings settings;
  settings.local = hybrid_local_defaults();
  settings.time_limit = 1e12;  // the counts end every phase
  const auto has_phase = [](const PlannerOutcome& o, const std::string& name) {
    for (const PhaseInfo& p : o.hybrid->phases)
      if (p.name == name) return true;
    return false;
  };
  const PlannerOutcome with = find_planner("hybrid", "x").run({s.arms, world, s.start, goal}, settings);
  ASSERT_TRUE(with.hybrid);
  ASSERT_TRUE(with) << with.status;
  ASSERT_TRUE(has_phase(with, "shorten"));
  settings.hybrid.shorten = false;
  settings.hybrid.goal_count = 1;
  const PlannerOutcome without = find_planner("hybrid", "x").run({s.arms, world, s.start, goal}, settings);
  ASSERT_TRUE(without.hybrid);
  EXPECT_TRUE(without) << without.status;
  EXPECT_FALSE(has_phase(without, "shorten"));
  EXPECT_LE(without.hybrid->goal_configurations, 1);
  EXPECT_TRUE(check_path(s.arms, world, without.plan.path).collision_free);
}

TEST(PlannerRegistry, HybridSettingsOutOfRangeAreRefusedByName) {
  const auto refused = [](void (*set)(HybridSettings&), const std::string& field) {
    HybridSettings h;
    set(h);
    try {
      validate(h);
      ADD_FAILURE() << field << ": no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  refused([](HybridSettings& h) { h.goal_count = 0; }, "hybrid.goal_count");
  refused([](HybridSettings& h) { h.shortening_attempts = -1; }, "hybrid.shortening_attempts");
  refused([](HybridSettings& h) { h.spatial_shortening_attempts = -1; }, "hybrid.spatial_shortening_attempts");
  refused([](HybridSettings& h) { h.spatial_goal_count = -1; }, "hybrid.spatial_goal_count");
  refused([](HybridSettings& h) { h.spatial_goal_seeds = 0; }, "hybrid.spatial_goal_seeds");
  refused([](HybridSettings& h) { h.probe_steps = -1; }, "hybrid.probe_steps");
  refused([](HybridSettings& h) { h.probe_iterations = 0; }, "hybrid.probe_iterations");
}

}  // namespace
}  // namespace varm
