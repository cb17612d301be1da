// Benchmark scenes as scenario files: read back, they are the same scene.

#include "varm/io/bench_scenes_io.hpp"

#include <gtest/gtest.h>

#include "varm/io/obstacles_io.hpp"
#include "varm/io/scenario.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

TEST(BenchScenesIo, RoundTripThroughTheScenarioReader) {
  for (SceneFamily f : all_scene_families()) {
    SCOPED_TRACE(to_string(f));
    const BenchScene s = generate_bench_scene(f, 1, 3);
    const std::string text = io::bench_scene_yaml(s, 3);
    const io::Scenario back = io::read_scenario(io::parse_document(text, "scene.yaml"), "scene.yaml");
    const Obstacles obstacles = io::read_obstacles(back.obstacles);
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.start, s.start);
    EXPECT_EQ(back.goal, s.goal);
    EXPECT_EQ(back.arms.dof(), s.links);
    EXPECT_EQ(back.arms.num_points(), static_cast<int>(s.points.size()) + 1);
    ASSERT_EQ(obstacles.size(), static_cast<int>(s.obstacles.size()));
    for (int i = 0; i < obstacles.size(); ++i) {
      EXPECT_EQ(obstacles[i].kind, s.obstacles[static_cast<size_t>(i)].kind);
      EXPECT_EQ(obstacles[i].radius, s.obstacles[static_cast<size_t>(i)].radius);
      ASSERT_EQ(obstacles[i].points.size(), s.obstacles[static_cast<size_t>(i)].points.size());
      for (size_t k = 0; k < obstacles[i].points.size(); ++k)
        EXPECT_EQ(obstacles[i].points[k], s.obstacles[static_cast<size_t>(i)].points[k]);
    }
    // The same arm: the same positions at the start.
    const VirtualArms arms = s.arms();
    KinematicsData a(arms), b(back.arms);
    compute_positions(arms, s.start, a);
    compute_positions(back.arms, back.start, b);
    EXPECT_LT((a.points - b.points).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace varm
