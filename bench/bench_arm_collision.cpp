// Whole-arm clearance in 3D (issue 13's target: at least 3x faster than FCL's
// broadphase + distance on the same geometry): the Panda-like arm's 8
// capsules against 20 mixed primitives (spheres, boxes, capsules, cylinders)
// and against its own links (the checked self pairs), at 64 configurations
// within the limits taken in turn. Both sides start from the same link frames
// (forward kinematics is not timed) and return the minimum distance.

#include <random>
#include <vector>

#include "comparison.hpp"
#include "support/fcl_arm.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/geometry/arm_collision.hpp"

namespace varm::bench {
namespace {

struct ArmScene {
  Chain chain = test::panda_like_chain();
  VirtualArms arms{chain, {}, Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_with_hand(chain);
  Shapes shapes;
  std::vector<KinematicsData> configurations;

  ArmScene() {
    std::mt19937 rng(2024);
    shapes = test::random_shapes(rng, 20);
    for (int i = 0; i < 64; ++i) {
      configurations.emplace_back(arms);
      compute_positions(arms, test::random_within_limits(rng, chain), configurations.back());
    }
  }
  std::string label() const {
    return std::to_string(model.num_primitives()) + " capsules, " + std::to_string(shapes.size()) +
           " primitives, " + std::to_string(model.self_pairs().size()) + " self pairs";
  }
};

const ArmScene& arm_scene() {
  static const ArmScene scene;
  return scene;
}

void clearance_ours(benchmark::State& state) {
  const ArmScene& s = arm_scene();
  ArmCollisionData work(s.model);
  size_t i = 0;
  auto run = [&] {
    const KinematicsData& kin = s.configurations[i++ % s.configurations.size()];
    benchmark::DoNotOptimize(arm_clearance_3d(s.model, s.shapes, kin, work).distance);
  };
  time_and_count(state, run);
  state.SetLabel(s.label());
}

void clearance_fcl(benchmark::State& state) {
  const ArmScene& s = arm_scene();
  test::FclArmScene fcl_scene(s.model, s.shapes);
  size_t i = 0;
  auto run = [&] {
    fcl_scene.update(s.configurations[i++ % s.configurations.size()]);
    benchmark::DoNotOptimize(fcl_scene.distance());
  };
  time_and_count(state, run);
  state.SetLabel(s.label());
}

const bool arm_collision_registered = [] {
  compare("arm_clearance_3d/panda_8_capsules_20_primitives", "ours", clearance_ours);
  compare("arm_clearance_3d/panda_8_capsules_20_primitives", "fcl_broadphase", clearance_fcl);
  return true;
}();

}  // namespace
}  // namespace varm::bench
