// One step of Steps 1-5 in 3D (issue 14's target: under 20 us median): the
// Panda-like arm with 15 points (14 virtual points and the end-point) and its
// 8 capsules among 20 mixed primitives, from 64 collision-free
// configurations within the limits taken in turn, toward a goal ahead. The
// peer is one step of the null-space baseline (Maciejewski and Klein) on the
// same world: its nearest pair, its step, the trial configuration's clearance.

#include <random>
#include <vector>

#include "comparison.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm::bench {
namespace {

struct StepScene {
  VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_with_hand(arms.chain());
  Shapes shapes;
  World world{model, shapes};
  std::vector<Eigen::VectorXd> starts;
  Eigen::Vector3d goal{0.5, 0.2, 0.4};

  StepScene() {
    std::mt19937 rng(2024);
    shapes = test::random_shapes(rng, 20);
    KinematicsData kin(arms);
    WorldData data(world);
    while (starts.size() < 64) {
      const Eigen::VectorXd q = test::random_within_limits(rng, arms.chain());
      if (configuration_clearance(arms, world, q, kin, data) > 0.01) starts.push_back(q);
    }
  }
  std::string label() const {
    return std::to_string(arms.num_points()) + " points, " + std::to_string(model.num_primitives()) +
           " capsules, " + std::to_string(shapes.size()) + " primitives";
  }
};

const StepScene& step_scene() {
  static const StepScene scene;
  return scene;
}

void step_ours_3d(benchmark::State& state) {
  const StepScene& s = step_scene();
  const PlannerOptions o;
  PlannerWorkspace ws(s.arms, s.world, o);
  Eigen::VectorXd q(s.arms.dof());
  size_t i = 0;
  double solves = 0, steps = 0;
  auto run = [&] {
    q = s.starts[i++ % s.starts.size()];
    const StepResult r = planner_step(s.arms, s.world, s.goal, o, ws, q);
    solves += 1 + r.reweights;
    ++steps;
  };
  time_and_count(state, run);
  state.counters["solves"] = solves / steps;  // Step 4 solves per step (Step 5 re-weightings add one each)
  state.SetLabel(s.label());
}

void step_null_space_3d(benchmark::State& state) {
  const StepScene& s = step_scene();
  const NullSpaceOptions o;
  KinematicsData now(s.arms), trial(s.arms);
  WorldData data(s.world);
  Eigen::VectorXd q(s.arms.dof());
  size_t i = 0;
  auto run = [&] {
    q = s.starts[i++ % s.starts.size()];
    compute_kinematics(s.arms, q, now);
    const ArmClearance nearest = arm_nearest(s.arms, s.world, now, data);
    q += null_space_step(s.arms, now, nearest, s.goal, 3, o);
    compute_positions(s.arms, q, trial);
    benchmark::DoNotOptimize(clearance(s.arms, s.world, trial, data));
  };
  time_and_count(state, run);
  state.SetLabel(s.label());
}

const bool planner_spatial_registered = [] {
  compare("planner_step_3d/panda_15_points_20_primitives", "ours", step_ours_3d);
  compare("planner_step_3d/panda_15_points_20_primitives", "null_space", step_null_space_3d);
  return true;
}();

}  // namespace
}  // namespace varm::bench
