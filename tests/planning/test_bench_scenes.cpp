// Benchmark scenes: deterministic in the seed, a collision-free start, a goal
// with a collision-free goal configuration, and the shapes each family
// promises (links, obstacle kinds and counts, the curled chain).

#include "varm/planning/bench_scenes.hpp"

#include <set>

#include <gtest/gtest.h>

#include "varm/geometry/collision.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/planar.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

TEST(BenchScenes, StartFreeGoalReachableAndDeterministic) {
  for (SceneFamily f : all_scene_families())
    for (int i = 0; i < 3; ++i) {
      SCOPED_TRACE(to_string(f) + " " + std::to_string(i));
      const BenchScene s = generate_bench_scene(f, i, 5);
      EXPECT_EQ(s.name.substr(0, s.name.find('-')), to_string(f));
      const VirtualArms arms = s.arms();
      const Obstacles obstacles(s.obstacles);
      KinematicsData d(arms);
      compute_positions(arms, s.start, d);
      EXPECT_GT(clearance(arms, obstacles, d), 0.02);
      GoalConfigurationOptions g;
      g.count = 1;
      EXPECT_FALSE(goal_configurations(arms, obstacles, s.start, s.goal, g).configurations.empty());
      const BenchScene again = generate_bench_scene(f, i, 5);
      EXPECT_EQ(again.start, s.start);
      EXPECT_EQ(again.goal, s.goal);
      ASSERT_EQ(again.obstacles.size(), s.obstacles.size());
      EXPECT_NE(generate_bench_scene(f, i, 6).goal, s.goal);
    }
}

TEST(BenchScenes, RandomScenesCoverTheirRanges) {
  std::set<ObstacleKind> kinds;
  for (int i = 0; i < 12; ++i) {
    const BenchScene s = generate_bench_scene(SceneFamily::Random, i, 1);
    EXPECT_GE(s.links, 3);
    EXPECT_LE(s.links, 20);
    EXPECT_GE(s.obstacles.size(), 2u);
    EXPECT_LE(s.obstacles.size(), 8u);
    EXPECT_NEAR(s.links * s.link_length, 2.0, 1e-12);
    for (const Obstacle& o : s.obstacles) kinds.insert(o.kind);
  }
  EXPECT_EQ(kinds.size(), 4u);
}

TEST(BenchScenes, ChannelChainIsCurledBetweenTwoArcs) {
  const BenchScene s = generate_bench_scene(SceneFamily::Channel, 0, 1);
  ASSERT_EQ(s.obstacles.size(), 2u);
  for (const Obstacle& o : s.obstacles) EXPECT_EQ(o.kind, ObstacleKind::Polyline);
  for (int k = 2; k < s.links; ++k) EXPECT_DOUBLE_EQ(s.start[k], s.start[1]);
  EXPECT_GT(s.start[1], 0.2);
}

TEST(BenchScenes, UnknownFamilyNamesTheField) {
  EXPECT_EQ(parse_scene_family("wall", "--families"), SceneFamily::Wall);
  try {
    parse_scene_family("maze", "--families");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--families");
  }
}

}  // namespace
}  // namespace varm
