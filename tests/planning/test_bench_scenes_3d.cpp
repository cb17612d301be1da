// 3D benchmark scenes: deterministic in the seed; start and goal configuration
// within the limits and more than 2 cm clear (measured again here); the goal
// is the end-point of the goal configuration; the straight joint-space line
// collides; and each family's fixture where it should be around the goal
// (probed along rays from the goal, independently of the generator's frames).

#include "varm/planning/bench_scenes_3d.hpp"

#include <map>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/io/write/bench_scenes_io.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

const io::BenchArm& loaded_bench_arm(const std::string& name) {
  static std::map<std::string, std::unique_ptr<io::BenchArm>> arms;
  auto& a = arms[name];
  if (!a)
    a = std::make_unique<io::BenchArm>(io::load_bench_arm(
        io::bench_arm_spec(name, "arm"), std::string(VARM_SOURCE_DIR) + "/robots/" + name + ".urdf"));
  return *a;
}

BenchScene3d scene3d(const std::string& arm, SceneFamily3d f, int index, unsigned seed) {
  const io::BenchArm& a = loaded_bench_arm(arm);
  return generate_bench_scene_3d(a.arms, a.model, a.arm, f, index, seed);
}

// Whether the ray p + s dir, 0 < s <= length, meets an obstacle other than the ground (2 mm steps).
bool ray_hits_obstacle(const BenchScene3d& s, const Eigen::Vector3d& p, const Eigen::Vector3d& dir, double length) {
  for (double t = 0.002; t <= length; t += 0.002)
    for (size_t i = 1; i < s.obstacles.size(); ++i)
      if (point_proximity(s.obstacles[i], p + t * dir).distance <= 0) return true;
  return false;
}

Eigen::Vector3d fixture_axis(const BenchScene3d& s, int k) { return s.fixture.linear().col(k); }

TEST(BenchScenes3d, DeterministicInTheSeed) {
  for (const char* arm : {"panda", "ur5"})
    for (SceneFamily3d f : all_scene_families_3d()) {
      SCOPED_TRACE(std::string(arm) + " " + to_string(f));
      const BenchScene3d a = scene3d(arm, f, 1, 7), b = scene3d(arm, f, 1, 7);
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.start, b.start);
      EXPECT_EQ(a.goal_configuration, b.goal_configuration);
      EXPECT_EQ(a.goal, b.goal);
      ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
      for (size_t i = 0; i < a.obstacles.size(); ++i) {
        EXPECT_EQ(a.obstacles[i].kind(), b.obstacles[i].kind());
        EXPECT_EQ(a.obstacles[i].center(), b.obstacles[i].center());
        EXPECT_EQ(a.obstacles[i].half_size(), b.obstacles[i].half_size());
      }
      EXPECT_NE(scene3d(arm, f, 1, 8).goal_configuration, a.goal_configuration);
      EXPECT_NE(scene3d(arm, f, 2, 7).goal_configuration, a.goal_configuration);
    }
}

TEST(BenchScenes3d, StartAndGoalConfigurationClearWithinLimitsAndNotJoinedByAStraightLine) {
  for (const char* arm : {"panda", "ur5"}) {
    const io::BenchArm& a = loaded_bench_arm(arm);
    const Chain& chain = a.arms.chain();
    for (SceneFamily3d f : all_scene_families_3d())
      for (int i = 0; i < 2; ++i) {
        const BenchScene3d s = scene3d(arm, f, i, 3);
        SCOPED_TRACE(s.name);
        EXPECT_EQ(s.name, std::string(arm) + "-" + to_string(f) + "-0" + std::to_string(i));
        ASSERT_EQ(s.start.size(), chain.dof());
        ASSERT_EQ(s.goal_configuration.size(), chain.dof());
        for (int k = 0; k < chain.dof(); ++k) {
          const JointLimits l = *chain.link(k).limits;
          EXPECT_TRUE(l.lower <= s.start[k] && s.start[k] <= l.upper) << "start, joint " << k + 1;
          EXPECT_TRUE(l.lower <= s.goal_configuration[k] && s.goal_configuration[k] <= l.upper)
              << "goal configuration, joint " << k + 1;
        }
        // Clearances measured again, self pairs included.
        const Shapes shapes(s.obstacles);
        KinematicsData kin(a.arms);
        ArmCollisionData work(a.model);
        compute_positions(a.arms, s.start, kin);
        // The ground first; nothing within 15 cm of the base's axis up to 10 cm above joint 2.
        ASSERT_FALSE(s.obstacles.empty());
        EXPECT_EQ(s.obstacles[0].kind(), ShapeKind::Plane);
        EXPECT_EQ(s.obstacles[0].axis(), Eigen::Vector3d::UnitZ());
        const Eigen::Vector3d column(0, 0, kin.joint_positions(2, 1) + 0.1);
        for (size_t o = 1; o < s.obstacles.size(); ++o)
          EXPECT_GT(segment_proximity(s.obstacles[o], Eigen::Vector3d::Zero(), column).distance, 0.15)
              << "obstacle " << o;
        EXPECT_GT(arm_clearance_3d(a.model, shapes, kin, work).distance, 0.02);
        compute_positions(a.arms, s.goal_configuration, kin);
        EXPECT_GT(arm_clearance_3d(a.model, shapes, kin, work).distance, 0.02);
        EXPECT_LT((kin.tip.translation() - s.goal).norm(), 1e-12);
        EXPECT_FALSE(check_path(a.arms, a.model, shapes, {s.start, s.goal_configuration}).collision_free);
        EXPECT_TRUE(s.goal_region.contains(s.fixture.inverse() * s.goal));
      }
  }
}

TEST(BenchScenes3d, EachFamilysFixtureSurroundsTheGoal) {
  for (const char* arm : {"panda", "ur5"}) {
    const io::BenchArm& a = loaded_bench_arm(arm);
    const double wrist = a.model.link_radius(a.arms.dof() - 1);
    // The wrist's width: its capsules' diameter and its longest link before the last (the Panda's 6: 0.088 m,
    // the UR5's 4: 0.0946 m).
    const double wrist_width = 2 * wrist + (std::string(arm) == "panda" ? 0.088 : 0.09465);
    for (int i = 0; i < 2; ++i) {
      SCOPED_TRACE(std::string(arm) + " " + std::to_string(i));
      const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
      {  // box: walls on four sides and below, open above
        const BenchScene3d s = scene3d(arm, SceneFamily3d::Box, i, 2);
        EXPECT_EQ(s.obstacles.size(), 6u);
        for (int k = 0; k < 2; ++k) {
          EXPECT_TRUE(ray_hits_obstacle(s, s.goal, fixture_axis(s, k), 0.5));
          EXPECT_TRUE(ray_hits_obstacle(s, s.goal, -fixture_axis(s, k), 0.5));
        }
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, -up, 0.3));
        EXPECT_FALSE(ray_hits_obstacle(s, s.goal, up, 1.0));
      }
      {  // bookshelf: sides, back, boards above and below; open toward -x
        const BenchScene3d s = scene3d(arm, SceneFamily3d::Bookshelf, i, 2);
        EXPECT_GE(s.obstacles.size(), 1u + 3u + 3u);
        EXPECT_LE(s.obstacles.size(), 1u + 4u + 3u);
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, fixture_axis(s, 1), 0.8));
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, -fixture_axis(s, 1), 0.8));
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, fixture_axis(s, 0), 0.5));
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, up, 0.4));
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, -up, 0.4));
        EXPECT_FALSE(ray_hits_obstacle(s, s.goal, -fixture_axis(s, 0), 0.6));
      }
      {  // window: four boxes in one slab; the goal behind it, the start and the base in front
        const BenchScene3d s = scene3d(arm, SceneFamily3d::Window, i, 2);
        ASSERT_EQ(s.obstacles.size(), 5u);
        const Eigen::Vector3d n = fixture_axis(s, 0);
        double near = 1e9, far = -1e9;
        for (size_t o = 1; o < 5; ++o) {
          const Shape& b = s.obstacles[o];
          ASSERT_EQ(b.kind(), ShapeKind::Box);
          EXPECT_LT((b.rotation().col(0) - n).norm(), 1e-12);
          near = std::min(near, n.dot(b.center()) - b.half_size().x());
          far = std::max(far, n.dot(b.center()) + b.half_size().x());
        }
        EXPECT_LT(far - near, 0.07);
        EXPECT_GT(n.dot(s.goal), far);
        EXPECT_GT(near, 0.2);
        KinematicsData kin(a.arms);
        compute_positions(a.arms, s.start, kin);
        for (Eigen::Index k = 0; k < kin.joint_positions.cols(); ++k)
          EXPECT_LT(n.dot(kin.joint_positions.col(k)), near);
      }
      {  // cage: bars around the goal, every two vertical bars a wrist's width and more apart
        const BenchScene3d s = scene3d(arm, SceneFamily3d::Cage, i, 2);
        EXPECT_GE(s.obstacles.size(), 1u + 12u);
        Eigen::AlignedBox3d bars;
        std::vector<const Shape*> posts;
        for (size_t o = 1; o < s.obstacles.size(); ++o) {
          const Shape& b = s.obstacles[o];
          EXPECT_TRUE(b.kind() == ShapeKind::Cylinder || b.kind() == ShapeKind::Capsule);
          bars.extend(s.fixture.inverse() * b.center());
          if (b.kind() == ShapeKind::Cylinder) posts.push_back(&b);
        }
        const Eigen::Vector3d g = s.fixture.inverse() * s.goal;
        EXPECT_TRUE((g.array() > bars.min().array() + wrist).all() && (g.array() < bars.max().array() - wrist).all())
            << g.transpose();
        EXPECT_GE(posts.size(), 4u);
        for (size_t p = 0; p < posts.size(); ++p)
          for (size_t q = p + 1; q < posts.size(); ++q)
            EXPECT_GT((posts[p]->center() - posts[q]->center()).head<2>().norm() - posts[p]->radius() -
                          posts[q]->radius(),
                      wrist_width + 0.04);
      }
      {  // tabletop: the goal just above the table, among 4-8 items standing on it
        const BenchScene3d s = scene3d(arm, SceneFamily3d::Tabletop, i, 2);
        ASSERT_GE(s.obstacles.size(), 2u + 4u);
        EXPECT_LE(s.obstacles.size(), 2u + 8u);
        const Shape& table = s.obstacles[1];
        ASSERT_EQ(table.kind(), ShapeKind::Box);
        const Eigen::AlignedBox3d top = table.bounds();
        EXPECT_NEAR(top.min().z(), 0.0, 1e-12);
        EXPECT_GT(s.goal.z() - top.max().z(), wrist);
        EXPECT_LT(s.goal.z() - top.max().z(), 0.2);
        EXPECT_TRUE(ray_hits_obstacle(s, s.goal, -up, 0.2));
        for (size_t o = 2; o < s.obstacles.size(); ++o) {
          EXPECT_NEAR(s.obstacles[o].bounds().min().z(), top.max().z(), 1e-9) << "item " << o;
          EXPECT_LT((s.obstacles[o].center() - s.goal).head<2>().norm(), 0.4) << "item " << o;
        }
      }
    }
  }
}

TEST(BenchScenes3d, FamilyNamesAndAnArmThatCannotReachThrow) {
  for (SceneFamily3d f : all_scene_families_3d()) EXPECT_EQ(parse_scene_family_3d(to_string(f), "--families"), f);
  EXPECT_FALSE(is_scene_family_3d("wall"));
  try {
    parse_scene_family_3d("shelf", "--families");
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--families");
  }
  // A spatial arm 10 cm long reaches no family's region: a bounded search, then logic_error.
  LinkSpec l1, l2;
  l1.length = 0.05;
  l2.length = 0.05;
  l2.axis = Eigen::Vector3d::UnitY();
  l1.limits = l2.limits = JointLimits{-3, 3};
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = Eigen::Vector3d(0, 0, 0.5);  // clear of the ground: the goal draws run
  const Chain chain({l1, l2}, base);
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model(chain, {0.01});
  BenchArm3d small{"small", Eigen::Vector2d(0, 0)};
  EXPECT_THROW(generate_bench_scene_3d(arms, model, small, SceneFamily3d::Box, 0, 1), std::logic_error);
}

}  // namespace
}  // namespace varm
