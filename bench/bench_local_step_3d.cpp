// One local step (Steps 1-5, planner_step with the scene's local options) on
// Panda scenes of scenarios/bench3d (issue 29's target: at most 15 us), with
// the scene's capsule model ("ours": one 4 cm capsule per link) and with a
// many-sphere model of the same arm (the peer "spheres": each capsule as
// spheres at most 2 cm apart, test::spheres_along_capsules). The steps start,
// taken in turn, toward the scene's goal, from 64 configurations: "along",
// 48 waypoints spread over the local plan's path and configurations jittered
// from its waypoints (up to 0.3 rad per joint) more than 1 cm clear;
// "tight", jittered ones 1-3 cm clear (Step 5 re-weights and freezes more).
// Counters per step: Step 4 solves, re-weightings, frozen joints, moved (the
// share of steps that moved).

#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "comparison.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/planning/planner.hpp"

namespace varm::bench {
namespace {

struct LocalStepScene {
  io::Scenario scenario;
  ArmCollisionModel capsules;
  ArmCollisionModel spheres;
  std::vector<Eigen::VectorXd> along;  ///< the local plan's waypoints, then jittered starts
  std::vector<Eigen::VectorXd> tight;  ///< near the path, 1-3 cm from the nearest obstacle or link
  std::string plan_status;

  explicit LocalStepScene(const std::string& name)
      : scenario(io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d/" + name + ".yaml")),
        capsules(io::read_spatial_scene(scenario).model),
        spheres(test::spheres_along_capsules(scenario.arms.chain(), capsules, 0.02)) {
    const VirtualArms& arms = scenario.arms;
    const World world(capsules, scenario.shapes);
    const PlanResult local = plan(arms, world, scenario.start, scenario.goal_point, scenario.planner.local);
    plan_status = to_string(local.status);
    // 48 waypoints spread over the whole path (all of them when it is shorter).
    const size_t n = local.path.size();
    for (size_t i = 0; i < std::min<size_t>(n, 48); ++i) along.push_back(local.path[n <= 48 ? i : i * (n - 1) / 47]);
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    KinematicsData kin(arms);
    WorldData data(world);
    for (int tries = 0; (along.size() < 64 || tight.size() < 64) && tries < 20000; ++tries) {
      Eigen::VectorXd q = local.path[static_cast<size_t>(tries) % n];
      for (int k = 0; k < q.size(); ++k) q[k] += jitter(rng);
      const double c = configuration_clearance(arms, world, q, kin, data);
      if (c > 0.01 && along.size() < 64) along.push_back(q);
      if (c > 0.01 && c < 0.03 && tight.size() < 64) tight.push_back(q);
    }
  }
};

const LocalStepScene& local_step_scene(const std::string& name) {
  static std::map<std::string, std::unique_ptr<LocalStepScene>> scenes;
  auto& s = scenes[name];
  if (!s) s = std::make_unique<LocalStepScene>(name);
  return *s;
}

void local_step(benchmark::State& state, const std::string& name, bool spheres, bool tight) {
  const LocalStepScene& s = local_step_scene(name);
  const std::vector<Eigen::VectorXd>& starts = tight ? s.tight : s.along;
  const ArmCollisionModel& model = spheres ? s.spheres : s.capsules;
  const World world(model, s.scenario.shapes);
  const VirtualArms& arms = s.scenario.arms;
  const PlannerOptions& o = s.scenario.planner.local;
  PlannerWorkspace ws(arms, world, o);
  Eigen::VectorXd q(arms.dof());
  size_t i = 0;
  double solves = 0, steps = 0, moved = 0, reweights = 0, frozen = 0;
  auto run = [&] {
    q = starts[i++ % starts.size()];
    const StepResult r = planner_step(arms, world, s.scenario.goal_point, o, ws, q);
    solves += 1 + r.reweights;
    moved += r.status == StepStatus::Moved;
    reweights += r.reweights;
    frozen += r.frozen;
    ++steps;
  };
  time_and_count(state, run);
  state.counters["solves"] = solves / steps;
  state.counters["moved"] = moved / steps;  // the share of steps that moved
  state.counters["primitives"] = model.num_primitives();
  state.counters["reweights"] = reweights / steps;
  state.counters["frozen"] = frozen / steps;
  state.SetLabel(std::to_string(starts.size()) + " configurations, " + std::to_string(model.num_primitives()) +
                 (spheres ? " spheres, " : " primitives, ") + std::to_string(s.scenario.shapes.size()) + " shapes, local plan " + s.plan_status);
}

const bool local_step_registered = [] {
  for (const char* name : {"panda-tabletop-00", "panda-bookshelf-00", "panda-cage-00", "panda-box-00",
                           "panda-window-00"}) {
    const std::string n = name;
    for (const bool tight : {false, true}) {
      const std::string c = "local_step_3d/" + n + (tight ? "/tight" : "/along");
      compare(c, "ours", [n, tight](benchmark::State& st) { local_step(st, n, false, tight); });
      compare(c, "spheres", [n, tight](benchmark::State& st) { local_step(st, n, true, tight); });
    }
  }
  return true;
}();

}  // namespace
}  // namespace varm::bench
