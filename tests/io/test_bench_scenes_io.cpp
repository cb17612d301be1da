// Benchmark scenes as scenario files: read back, they are the same scene
// (planar, and 3D with the URDF arm, its collision model and the shapes).

#include "varm/io/bench_scenes_io.hpp"

#include <random>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "varm/error.hpp"
#include "varm/io/obstacles_io.hpp"
#include "varm/io/scenario.hpp"
#include "varm/io/spatial_scene.hpp"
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

std::string robot_file(const std::string& name) { return std::string(VARM_SOURCE_DIR) + "/robots/" + name + ".urdf"; }

TEST(BenchScenesIo, ThreeDimensionalSceneReadsBackAsTheSameScene) {
  // Parsed as if it were scenarios/bench3d/x.yaml, so that ../../robots resolves.
  const std::string source = std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d/x.yaml";
  for (const io::BenchArmSpec& spec : io::bench_arm_specs())
    for (SceneFamily3d f : all_scene_families_3d()) {
      SCOPED_TRACE(spec.name + " " + to_string(f));
      const io::BenchArm arm = io::load_bench_arm(spec, robot_file(spec.name));
      const BenchScene3d s = generate_bench_scene_3d(arm.arms, arm.model, arm.arm, f, 0, 5);
      const std::string text =
          io::bench_scene_3d_yaml(s, spec, arm.arms, "../../robots/" + spec.name + ".urdf", 5, "varm bench-scenes ...");
      const io::Scenario back = io::read_scenario(io::parse_document(text, source), source);
      ASSERT_TRUE(back.spatial());
      EXPECT_EQ(back.name, s.name);
      EXPECT_EQ(back.start, s.start);
      EXPECT_EQ(back.goal_point, s.goal);
      ASSERT_EQ(back.arms.num_points(), arm.arms.num_points());
      const io::SpatialScene scene = io::read_spatial_scene(back);
      EXPECT_EQ(scene.geometry, "link_radius");
      EXPECT_NO_THROW(io::check_spatial_start(back, scene));
      EXPECT_EQ(scene.model.self_pairs(), arm.model.self_pairs());
      // The same shapes: the same signed distance at random points around the goal.
      ASSERT_EQ(scene.shapes.size(), static_cast<int>(s.obstacles.size()));
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> u(-0.4, 0.4);
      for (int i = 0; i < scene.shapes.size(); ++i) {
        EXPECT_EQ(scene.shapes[i].kind(), s.obstacles[static_cast<size_t>(i)].kind());
        for (int k = 0; k < 20; ++k) {
          const Eigen::Vector3d p = s.goal + Eigen::Vector3d(u(rng), u(rng), u(rng));
          EXPECT_NEAR(point_proximity(scene.shapes[i], p).distance,
                      point_proximity(s.obstacles[static_cast<size_t>(i)], p).distance, 1e-12);
        }
      }
      // The same arm: the same points and clearance at the start and at the goal configuration.
      KinematicsData a(arm.arms), b(back.arms);
      ArmCollisionData work(scene.model);
      for (const Eigen::VectorXd& q : {s.start, s.goal_configuration}) {
        compute_positions(arm.arms, q, a);
        compute_positions(back.arms, q, b);
        EXPECT_LT((a.points - b.points).norm(), 1e-12);
      }
      EXPECT_NEAR(arm_clearance_3d(scene.model, scene.shapes, b, work).distance, s.goal_clearance, 1e-12);
      // The goal configuration is in the header comment, in full.
      EXPECT_NE(text.find("# goal configuration"), std::string::npos);
      const size_t at = text.find('[', text.find("# goal configuration"));
      const YAML::Node q = YAML::Load(text.substr(at, text.find('\n', at) - at));
      ASSERT_EQ(q.size(), static_cast<size_t>(s.goal_configuration.size()));
      for (size_t k = 0; k < q.size(); ++k)
        EXPECT_EQ(q[k].as<double>(), s.goal_configuration[static_cast<Eigen::Index>(k)]);
    }
}

TEST(BenchScenesIo, ThreeDimensionalArmsHaveAPointOnEveryJointAndLinkButNoTwoAtOnePlace) {
  for (const io::BenchArmSpec& spec : io::bench_arm_specs()) {
    SCOPED_TRACE(spec.name);
    const io::BenchArm arm = io::load_bench_arm(spec, robot_file(spec.name));
    const VirtualArms& v = arm.arms;
    KinematicsData d(v);
    compute_positions(v, arm.arm.ready, d);
    const int n = v.num_points(), m = v.dof();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) EXPECT_GT((d.points.col(i) - d.points.col(j)).norm(), 1e-6) << i << " " << j;
    auto has_point = [&](const Eigen::Vector3d& p) {
      for (int i = 0; i < n; ++i)
        if ((d.points.col(i) - p).norm() < 1e-12) return true;
      return false;
    };
    const Eigen::Vector3d base = d.joint_positions.col(0);
    for (int k = 1; k <= m; ++k) {  // joint k+1 (the tip for k = m), the middle of link k
      const Eigen::Vector3d from = d.joint_positions.col(k - 1), to = d.joint_positions.col(k);
      if ((to - base).norm() > 1e-9) {
        EXPECT_TRUE(has_point(to)) << "joint " << k + 1;
      }
      if ((to - from).norm() > 1e-9) {
        EXPECT_TRUE(has_point(0.5 * (from + to))) << "link " << k;
      }
    }
    EXPECT_EQ(v.task().size(), 3);
  }
  EXPECT_THROW(io::bench_arm_spec("kuka", "--arm"), InputError);
}

}  // namespace
}  // namespace varm
