// Whole plans next to OMPL RRTConnect (given the same goal configurations),
// and the growth of a planner step's cost with the arm's size.

#include <algorithm>

#include "comparison.hpp"
#include "support/sample_arms.hpp"
#include "varm/planning/global_planner.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/planar.hpp"
#include "scenes.hpp"

namespace varm::bench {
namespace {

void plan_ours(benchmark::State& state, const std::string& name) { plan_scene(state, load_scene(name)); }

// RRTConnect alone, from the same start to goal configurations computed
// beforehand (not timed), certified by the same path check.
void plan_rrtconnect(benchmark::State& state, const std::string& name) {
  const Scene sc = load_scene(name);
  GoalConfigurationOptions g;
  g.collision.self_collision = sc.options.self_collision;
  g.collision.link_radius = sc.options.link_radius;
  const GoalConfigurations goals =
      goal_configurations(sc.s.arms, sc.obstacles, sc.s.start, sc.s.goal, g);
  GlobalPlannerOptions o;
  GlobalPlanResult r;
  int solved = 0, runs = 0;
  for (auto _ : state) {
    r = plan_global(sc.s.arms, sc.obstacles, sc.s.start, goals.configurations, o, 1, Deadline::in(2.0));
    solved += r.solved();
    ++runs;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["success"] = runs ? static_cast<double>(solved) / runs : 0.0;
  state.SetLabel(to_string(r.status));
}

// A planar arm of m links of 2/m m with the paper's 2m - 1 virtual points,
// curled in a gentle arc between two circles.
struct ScalingScene {
  VirtualArms arms;
  Obstacles obstacles;
  Eigen::VectorXd q;
  Eigen::Vector2d goal;
};

ScalingScene scaling_scene(int m) {
  VirtualArms arms(test::planar_arm(m, 2.0 / m), test::paper_points(m), Task::planar_xy());
  Eigen::VectorXd q = Eigen::VectorXd::Constant(m, 1.2 / m);
  q[0] = 0.3;
  Obstacles obs({Obstacle::circle({1.3, 0.55}, 0.1), Obstacle::circle({0.45, 1.35}, 0.1)});
  return {std::move(arms), std::move(obs), q, Eigen::Vector2d(0.9, 1.3)};
}

void scaling_step(benchmark::State& state, int m) {
  const ScalingScene sc = scaling_scene(m);
  // The default margin (1 cm) is as long as a link of the 200-link arm, whose
  // links two apart are then always "too near": the step would be blocked.
  PlannerOptions options;
  options.margin = std::min(options.margin, 0.25 * 2.0 / m);
  PlannerWorkspace ws(sc.arms, planar_world(sc.obstacles, options), options);
  Eigen::VectorXd q = sc.q;
  StepResult last;
  auto run = [&] {
    q = sc.q;
    last = planner_step(sc.arms, sc.obstacles, sc.goal, options, ws, q);
    benchmark::DoNotOptimize(last);
  };
  time_and_count(state, run);
  state.counters["n"] = m;
  state.counters["solves"] = 1 + last.reweights + last.halvings;
  state.SetLabel(to_string(last.status) + ", " + std::to_string(sc.arms.rows()) + "x" + std::to_string(m) + " J");
}

const bool scaling_registered = [] {
  compare("planner/plan/fig6a", "ompl_rrtconnect",
          [](benchmark::State& st) { plan_rrtconnect(st, "fig6a"); });
  compare("planner/plan/arm20", "ours", [](benchmark::State& st) { plan_ours(st, "arm20"); });
  compare("planner/plan/arm20", "ompl_rrtconnect",
          [](benchmark::State& st) { plan_rrtconnect(st, "arm20"); });
  for (int m : {5, 10, 20, 50, 100, 200})
    compare("scaling/planner_step/" + std::to_string(m), "ours",
            [m](benchmark::State& st) { scaling_step(st, m); });
  return true;
}();

}  // namespace
}  // namespace varm::bench
