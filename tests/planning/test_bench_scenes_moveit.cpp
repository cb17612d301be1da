// MotionBenchMaker-layout Panda problems: deterministic in the seed; start and
// goal within the limits and at least the margin clear for the whole robot
// (measured again here through a World of their own shapes); the goal's tool
// frame is the grasp pose the IK was asked for, pointing into the family's
// target region; objects are composed of several primitives at their own
// poses, and the composition puts them where the object's pose says.

#include "varm/planning/bench_scenes_moveit.hpp"

#include <memory>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/io/write/bench_scenes_io.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/world.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

const MoveitBenchRobot& robot() {
  static const std::unique_ptr<MoveitBenchRobot> r = std::make_unique<MoveitBenchRobot>(io::load_moveit_bench_robot(
      std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf", std::string(VARM_SOURCE_DIR) + "/robots/panda.srdf"));
  return *r;
}

TEST(BenchScenesMoveit, FamilyNames) {
  EXPECT_EQ(all_moveit_families().size(), 7u);
  std::set<std::string> names;
  for (MoveitFamily f : all_moveit_families()) {
    names.insert(to_string(f));
    EXPECT_EQ(parse_moveit_family(to_string(f), "--families"), f);
  }
  EXPECT_EQ(names, (std::set<std::string>{"table_pick", "table_under_pick", "box", "bookshelf_small",
                                          "bookshelf_tall", "bookshelf_thin", "cage"}));
  try {
    parse_moveit_family("bookshelf", "--families");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--families"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bookshelf_small"), std::string::npos) << e.what();
  }
}

TEST(BenchScenesMoveit, TheRobotIsThePandaWithItsFingers) {
  const MoveitBenchRobot& r = robot();
  EXPECT_EQ(r.arms.dof(), 7);
  EXPECT_EQ(r.joint_names.front(), "panda_joint1");
  EXPECT_EQ(r.joint_names.back(), "panda_joint7");
  EXPECT_EQ(r.finger_joints, (std::vector<std::string>{"panda_finger_joint1", "panda_finger_joint2"}));
  EXPECT_EQ(r.pose_arms.task_dim(), 6);
  // The model holds the URDF's primitives, the fingers among link 7's.
  EXPECT_GT(r.model.link_end(6) - r.model.link_begin(6), 4);
}

// A primitive at a pose of its own inside an object turned by its pose lands
// where object pose * primitive pose puts it.
TEST(BenchScenesMoveit, ObjectAndPrimitivePosesCompose) {
  BenchObject o;
  o.position = Eigen::Vector3d(1, 2, 3);
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  BenchPrimitive b{PrimitiveType::Box, {0.1, 0.2, 0.3}, Eigen::Vector3d(0.5, 0, 0), Eigen::Quaterniond::Identity()};
  BenchPrimitive c{PrimitiveType::Cylinder, {0.4, 0.05}, Eigen::Vector3d(0, 0, 1),
                   Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))};
  o.primitives = {b, c};
  const std::vector<Shape> s = bench_object_shapes({o});
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].kind(), ShapeKind::Box);
  EXPECT_LT((s[0].center() - Eigen::Vector3d(1, 2.5, 3)).norm(), 1e-12);
  EXPECT_LT((s[0].half_size() - Eigen::Vector3d(0.05, 0.1, 0.15)).norm(), 1e-12);
  EXPECT_EQ(s[1].kind(), ShapeKind::Cylinder);
  EXPECT_LT((s[1].center() - Eigen::Vector3d(1, 2, 4)).norm(), 1e-12);
  // The cylinder's axis: its z, turned onto x by the primitive, onto y by the object.
  EXPECT_GT(std::abs(s[1].rotation().col(2).dot(Eigen::Vector3d::UnitY())), 1 - 1e-12);
  EXPECT_NEAR(s[1].radius(), 0.05, 1e-15);
  BenchObject cone = o;
  cone.primitives = {{PrimitiveType::Cone, {0.1, 0.05}, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()}};
  EXPECT_THROW(bench_object_shapes({cone}), std::logic_error);
}

TEST(BenchScenesMoveit, DeterministicInTheSeed) {
  for (MoveitFamily f : {MoveitFamily::TablePick, MoveitFamily::BookshelfThin}) {
    SCOPED_TRACE(to_string(f));
    const MoveitBenchProblem a = generate_moveit_problem(robot(), f, 2, 5);
    const MoveitBenchProblem b = generate_moveit_problem(robot(), f, 2, 5);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal, b.goal);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t i = 0; i < a.objects.size(); ++i) {
      EXPECT_EQ(a.objects[i].id, b.objects[i].id);
      EXPECT_EQ(a.objects[i].position, b.objects[i].position);
      ASSERT_EQ(a.objects[i].primitives.size(), b.objects[i].primitives.size());
      for (size_t j = 0; j < a.objects[i].primitives.size(); ++j)
        EXPECT_EQ(a.objects[i].primitives[j].dimensions, b.objects[i].primitives[j].dimensions);
    }
    const MoveitBenchProblem c = generate_moveit_problem(robot(), f, 2, 6);
    EXPECT_NE(a.goal, c.goal);
    const MoveitBenchProblem d = generate_moveit_problem(robot(), f, 3, 5);
    EXPECT_NE(a.goal, d.goal);
  }
}

// Every family: the start and goal within the limits, clear by the margin for
// the whole robot, the goal at the grasp pose with the gripper pointing into
// the target's side of the scene; objects of several primitives, some at
// non-identity poses.
TEST(BenchScenesMoveit, StartAndGoalAreClearAndTheGoalIsTheGrasp) {
  const MoveitBenchRobot& r = robot();
  const MoveitBenchOptions options;
  for (MoveitFamily f : all_moveit_families()) {
    SCOPED_TRACE(to_string(f));
    const MoveitBenchProblem p = generate_moveit_problem(r, f, 1, 11, options);
    EXPECT_EQ(p.family, f);
    EXPECT_EQ(p.index, 1);
    for (int k = 0; k < 7; ++k) {
      const JointLimits l = *r.arms.chain().link(k).limits;
      EXPECT_GE(p.start[k], l.lower);
      EXPECT_LE(p.start[k], l.upper);
      EXPECT_GE(p.goal[k], l.lower);
      EXPECT_LE(p.goal[k], l.upper);
    }
    const std::vector<Shape> list = bench_object_shapes(p.objects);
    const Shapes shapes(list);
    const World world(r.model, shapes);
    WorldData data(world);
    KinematicsData kin(r.arms);
    EXPECT_GE(configuration_clearance(r.arms, world, p.start, kin, data), options.margin);
    EXPECT_GE(configuration_clearance(r.arms, world, p.goal, kin, data), options.margin);
    EXPECT_EQ(p.straight_line_collides, !check_path(r.arms, world, {p.start, p.goal}).collision_free);
    // The goal configuration's tool frame is the grasp pose (to the rounding of the joints).
    compute_positions(r.arms, p.goal, kin);
    EXPECT_LT((kin.tip.translation() - p.goal_pose.translation()).norm(), 1e-4);
    EXPECT_LT(Eigen::AngleAxisd(kin.tip.linear().transpose() * p.goal_pose.linear()).angle(), 1e-4);
    // Pointing in: down into the box, horizontally elsewhere (away from the base).
    const Eigen::Vector3d approach = kin.tip.linear().col(2);
    if (f == MoveitFamily::Box) {
      EXPECT_LT(approach.z(), -0.9);
    } else if (f != MoveitFamily::TablePick) {
      EXPECT_LT(std::abs(approach.z()), 0.2);
      EXPECT_GT(approach.head<2>().dot(kin.tip.translation().head<2>()), 0.0);
    }
    // The floor, then objects of several primitives; some at a pose of their own.
    ASSERT_GE(p.objects.size(), 2u);
    EXPECT_EQ(p.objects.front().id, "floor");
    bool several = false, posed = false;
    for (const BenchObject& o : p.objects) {
      several = several || o.primitives.size() > 1;
      for (const BenchPrimitive& q : o.primitives)
        posed = posed || q.position.norm() > 0 || !q.orientation.isApprox(Eigen::Quaterniond::Identity());
    }
    EXPECT_TRUE(several);
    EXPECT_TRUE(posed);
  }
}

TEST(BenchScenesMoveit, MostStraightLinesCollide) {
  int collides = 0, total = 0;
  for (MoveitFamily f : {MoveitFamily::BookshelfSmall, MoveitFamily::Cage})
    for (int i = 1; i <= 3; ++i) {
      collides += generate_moveit_problem(robot(), f, i, 1).straight_line_collides ? 1 : 0;
      ++total;
    }
  EXPECT_GT(2 * collides, total);
}

// The draws are bounded: a margin no configuration can keep ends them with an error.
TEST(BenchScenesMoveit, DrawsThatRunOutThrow) {
  MoveitBenchOptions options;
  options.margin = 1.0;  // m: every configuration comes nearer than that to the floor
  options.scene_draws = 2;
  options.goal_draws = 2;
  try {
    generate_moveit_problem(robot(), MoveitFamily::Box, 1, 1, options);
    FAIL() << "no error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("box"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2 scenes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace varm
