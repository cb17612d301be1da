// varm's RRTConnect with its shortcutting against OMPL's RRTConnect with its
// simplifier (issue 29's target: a median at least 30x faster at the same or
// higher success), both through plan_global with the same World as `varm
// plan` builds (spatial scenes with their sphere model: varm's RRTConnect
// screens with it, OMPL's validity checker and motion validator are the
// exact checks: clearance above the resolution, check_piece), the
// same bounds and goal configurations (the hybrid's: from the virtual-arm
// inverse kinematics, computed once, not timed), the same final check. Each
// iteration plans with the next of 16 seeds; the counters give the median
// time of a plan over them (median_ms), the success rate and the median
// joint-space length of the paths found. Scenes: some of scenarios/bench3d
// and of the planar scenarios/bench (not channel-00: neither solves it in 5 s).

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "comparison.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/planning/global_planner.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"

namespace varm::bench {
namespace {

struct GlobalScene {
  io::Scenario s;
  std::unique_ptr<io::SpatialScene> spatial;  // what the World refers to (spatial scenes)
  std::unique_ptr<World> world;
  PathCheckOptions check;
  std::vector<Eigen::VectorXd> goals;
  std::string label;
};

const GlobalScene& global_scene(const std::string& name) {
  static std::vector<std::unique_ptr<GlobalScene>> cache;
  static std::vector<std::string> names;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return *cache[i];
  auto g = std::make_unique<GlobalScene>(GlobalScene{
      io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml"), nullptr, nullptr, {}, {}, ""});
  const PlannerOptions& local = g->s.planner.local;
  if (g->s.spatial()) {
    g->spatial = std::make_unique<io::SpatialScene>(io::read_spatial_scene(g->s));
    g->world = std::make_unique<World>(g->spatial->model, g->spatial->shapes, g->spatial->spheres);
  } else {
    g->world = std::make_unique<World>(planar_world(g->s.obstacles, local));
  }
  g->check.resolution = local.check_resolution;
  // The hybrid's goal configurations (HybridOptions' defaults).
  GoalConfigurationOptions go;
  go.min_clearance = std::max(go.min_clearance, 2 * local.check_resolution);
  go.tolerance = std::min(go.tolerance, 0.5 * local.goal_tolerance);
  go.joint_min_clearance = local.check_resolution;
  go.solver.limits = local.solver.limits;
  if (g->s.spatial()) go.max_seeds = std::max(go.max_seeds, HybridOptions{}.spatial_goal_seeds);
  g->goals = goal_configurations(g->s.arms, *g->world, g->s.start, g->s.plan_goal, go).configurations;
  g->label = std::to_string(g->goals.size()) + " goal configurations";
  names.push_back(name);
  cache.push_back(std::move(g));
  return *cache.back();
}

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void plan_with(benchmark::State& state, const std::string& name, GlobalAlgorithm a) {
  const GlobalScene& g = global_scene(name);
  GlobalPlannerOptions o;
  o.algorithm = a;
  o.check = g.check;
  std::vector<double> times, lengths, search, shorten;
  int solved = 0, runs = 0;
  unsigned seed = 0;
  for (auto _ : state) {
    const GlobalPlanResult r =
        plan_global(g.s.arms, *g.world, g.s.start, g.goals, o, 1 + seed++ % 16, Deadline::in(5.0));
    times.push_back(r.time_ms);
    search.push_back(r.planning_ms);
    shorten.push_back(r.simplify_ms);
    ++runs;
    if (r.solved()) ++solved, lengths.push_back(joint_path_length(r.path));
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["median_ms"] = median_of(times);
  state.counters["search_ms"] = median_of(search);     // the search alone
  state.counters["simplify_ms"] = median_of(shorten);  // the shortcutting (OMPL: its simplifier)
  state.counters["success"] = runs ? static_cast<double>(solved) / runs : 0.0;
  state.counters["length"] = median_of(lengths);
  state.SetLabel(g.label);
}

const bool rrt_connect_registered = [] {
  for (const char* scene : {"bench3d/panda-tabletop-00", "bench3d/panda-bookshelf-00", "bench3d/panda-cage-00",
                            "bench3d/panda-box-00", "bench3d/panda-window-00", "bench3d/ur5-bookshelf-00",
                            "bench/passage-00", "bench/random-00", "bench/wall-00", "bench/wall-01"}) {
    const std::string name = scene;
    const std::string comparison = "global/rrt_connect/" + name.substr(name.find('/') + 1);
    compare(comparison, "ours", [name](benchmark::State& st) { plan_with(st, name, GlobalAlgorithm::VarmRRTConnect); })
        ->Iterations(16)
        ->Unit(benchmark::kMillisecond);
    compare(comparison, "ompl_rrtconnect",
            [name](benchmark::State& st) { plan_with(st, name, GlobalAlgorithm::RRTConnect); })
        ->Iterations(16)
        ->Unit(benchmark::kMillisecond);
  }
  return true;
}();

}  // namespace
}  // namespace varm::bench
