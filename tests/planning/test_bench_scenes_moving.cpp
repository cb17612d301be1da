// Dynamic benchmark scenes: deterministic in the seed; the ground first and
// still, then spheres and boxes moving at speeds within the asked range; the
// start and the goal configuration clear of every obstacle at t = 0 (measured
// again here); the straight line free of the still world; and every obstacle
// said to be on a collision course really meets the straight line executed at
// the nominal speed, at its course time (the obstacle placed there by this
// file's own interpolation of its motion, the arm by forward kinematics).

#include "varm/planning/bench_scenes_moving.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/io/write/bench_scenes_io.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {
namespace {

const io::BenchArm& moving_bench_arm(const std::string& name) {
  static std::map<std::string, std::unique_ptr<io::BenchArm>> arms;
  auto& a = arms[name];
  if (!a)
    a = std::make_unique<io::BenchArm>(io::load_bench_arm(
        io::bench_arm_spec(name, "arm"), std::string(VARM_SOURCE_DIR) + "/robots/" + name + ".urdf"));
  return *a;
}

MovingScene3d moving(const std::string& arm, int index, unsigned seed, const MovingSceneOptions& o = {}) {
  const io::BenchArm& a = moving_bench_arm(arm);
  return generate_moving_scene_3d(a.arms, a.model, a.arm, index, seed, o);
}

// The obstacle's reference point at t, from its motion's data alone.
Eigen::Vector3d position_at(const Shape& at_zero, const ObstacleMotion& m, double t) {
  if (m.kind == MotionKind::Velocity) return at_zero.center() + t * m.velocity;
  if (m.kind == MotionKind::Still) return at_zero.center();
  if (t <= m.times.front()) return m.positions.front();
  for (size_t i = 1; i < m.times.size(); ++i)
    if (t <= m.times[i]) {
      const double u = (t - m.times[i - 1]) / (m.times[i] - m.times[i - 1]);
      return (1 - u) * m.positions[i - 1] + u * m.positions[i];
    }
  return m.positions.back();
}

Shape placed(const Shape& s, const Eigen::Vector3d& center) {
  if (s.kind() == ShapeKind::Sphere) return Shape::sphere(center, s.radius());
  return Shape::box(center, 2 * s.half_size(), s.rotation());
}

// The arm's clearance from one shape alone (no self pairs).
double clearance_from(const io::BenchArm& a, const Shape& s, const Eigen::VectorXd& q) {
  const ArmCollisionModel& model = a.model;
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(model.num_links()));
  for (int k = 0; k < model.num_links(); ++k)
    for (int p = model.link_begin(k); p < model.link_end(k); ++p) prims[static_cast<size_t>(k)].push_back(model.primitive(p));
  const ArmCollisionModel only = ArmCollisionModel::with_primitives(a.arms.chain(), prims, {}, false);
  ArmCollisionData data(only);
  KinematicsData kin(a.arms);
  compute_positions(a.arms, q, kin);
  return arm_clearance_3d(only, Shapes({s}), kin, data).distance;
}

TEST(BenchScenesMoving, DeterministicInTheSeed) {
  for (const char* arm : {"panda", "ur5"}) {
    SCOPED_TRACE(arm);
    const MovingScene3d a = moving(arm, 1, 7), b = moving(arm, 1, 7);
    EXPECT_EQ(a.name, std::string(arm) + "-moving-01");
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.start, b.start);
    EXPECT_EQ(a.goal_configuration, b.goal_configuration);
    ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
    for (size_t i = 0; i < a.obstacles.size(); ++i) {
      EXPECT_EQ(a.obstacles[i].center(), b.obstacles[i].center());
      EXPECT_EQ(a.motions[i].kind, b.motions[i].kind);
      EXPECT_EQ(a.motions[i].velocity, b.motions[i].velocity);
      EXPECT_EQ(a.motions[i].times, b.motions[i].times);
    }
    EXPECT_NE(moving(arm, 1, 8).goal_configuration, a.goal_configuration);
    EXPECT_NE(moving(arm, 2, 7).goal_configuration, a.goal_configuration);
  }
}

TEST(BenchScenesMoving, SpheresAndBoxesMoveWithinTheSpeedsAndTheGroundStaysStill) {
  MovingSceneOptions o;
  o.obstacles = 4;
  o.min_speed = 0.3;
  o.max_speed = 0.6;
  for (const char* arm : {"panda", "ur5"})
    for (int i = 0; i < 3; ++i) {
      const MovingScene3d s = moving(arm, i, 5, o);
      SCOPED_TRACE(s.name);
      ASSERT_EQ(s.obstacles.size(), 5u);
      ASSERT_EQ(s.motions.size(), 5u);
      EXPECT_EQ(s.obstacles[0].kind(), ShapeKind::Plane);
      EXPECT_FALSE(s.motions[0].moves());
      int courses = 0;
      for (size_t k = 1; k < s.obstacles.size(); ++k) {
        const ShapeKind kind = s.obstacles[k].kind();
        EXPECT_TRUE(kind == ShapeKind::Sphere || kind == ShapeKind::Box);
        const ObstacleMotion& m = s.motions[k];
        ASSERT_TRUE(m.moves());
        courses += s.on_course[k];
        if (m.kind == MotionKind::Velocity) {
          EXPECT_GE(m.velocity.norm(), o.min_speed - 1e-12);
          EXPECT_LE(m.velocity.norm(), o.max_speed + 1e-12);
          EXPECT_EQ(m.velocity.z(), 0.0);  // horizontal: never into the ground
        } else {
          ASSERT_GE(m.times.size(), 2u);
          EXPECT_EQ(m.times.front(), 0.0);
          EXPECT_EQ(m.positions.front(), s.obstacles[k].center());  // the file's centre is the path's start
          for (size_t j = 1; j < m.times.size(); ++j) {
            ASSERT_GT(m.times[j], m.times[j - 1]);
            const double v = (m.positions[j] - m.positions[j - 1]).norm() / (m.times[j] - m.times[j - 1]);
            EXPECT_GE(v, o.min_speed - 1e-9);
            EXPECT_LE(v, o.max_speed + 1e-9);
          }
        }
      }
      EXPECT_GE(courses, 1);
      EXPECT_GE(s.duration, 3 * s.nominal_duration);
    }
}

TEST(BenchScenesMoving, StartAndGoalConfigurationClearOfEveryObstacleAtTimeZero) {
  for (const char* arm : {"panda", "ur5"}) {
    const io::BenchArm& a = moving_bench_arm(arm);
    const Chain& chain = a.arms.chain();
    for (int i = 0; i < 4; ++i) {
      const MovingScene3d s = moving(arm, i, 3);
      SCOPED_TRACE(s.name);
      for (int k = 0; k < chain.dof(); ++k) {
        const JointLimits l = *chain.link(k).limits;
        EXPECT_GE(s.goal_configuration[k], l.lower);
        EXPECT_LE(s.goal_configuration[k], l.upper);
        EXPECT_GE(s.start[k], l.lower);
        EXPECT_LE(s.start[k], l.upper);
      }
      // Self and ground (the whole model), then each obstacle alone.
      KinematicsData kin(a.arms);
      ArmCollisionData data(a.model);
      for (const Eigen::VectorXd* q : {&s.start, &s.goal_configuration}) {
        compute_positions(a.arms, *q, kin);
        EXPECT_GT(arm_clearance_3d(a.model, Shapes(s.obstacles), kin, data).distance, 0.02);
        for (size_t k = 1; k < s.obstacles.size(); ++k)
          EXPECT_GT(clearance_from(a, s.obstacles[k], *q), MovingSceneOptions{}.margin) << "obstacle " << k;
      }
      compute_positions(a.arms, s.goal_configuration, kin);
      EXPECT_LT((kin.tip.translation() - s.goal).norm(), 1e-12);
      // Free of the still world: only the moving obstacles make the problem.
      EXPECT_TRUE(check_path(a.arms, a.model, Shapes({s.obstacles[0]}), {s.start, s.goal_configuration}).collision_free);
    }
  }
}

TEST(BenchScenesMoving, CollisionCourseObstaclesMeetTheNominalStraightLine) {
  for (const char* arm : {"panda", "ur5"}) {
    const io::BenchArm& a = moving_bench_arm(arm);
    const Chain& chain = a.arms.chain();
    for (int i = 0; i < 4; ++i) {
      const MovingScene3d s = moving(arm, i, 11);
      SCOPED_TRACE(s.name);
      // The nominal speed: no joint above half its velocity limit, and one at it.
      double fastest = 0.0;
      for (int k = 0; k < chain.dof(); ++k) {
        const double speed = std::abs(s.goal_configuration[k] - s.start[k]) / s.nominal_duration;
        EXPECT_LE(speed, 0.5 * chain.link(k).limits->velocity + 1e-9);
        fastest = std::max(fastest, speed / (0.5 * chain.link(k).limits->velocity));
      }
      EXPECT_TRUE(s.nominal_duration == 0.5 || std::abs(fastest - 1.0) < 1e-9);
      for (size_t k = 1; k < s.obstacles.size(); ++k) {
        if (!s.on_course[k]) {
          EXPECT_LT(s.course_time[k], 0.0);
          continue;
        }
        const double t = s.course_time[k];
        ASSERT_GT(t, 0.0);
        ASSERT_LT(t, s.nominal_duration);
        const Eigen::VectorXd q = s.start + (t / s.nominal_duration) * (s.goal_configuration - s.start);
        const Shape there = placed(s.obstacles[k], position_at(s.obstacles[k], s.motions[k], t));
        EXPECT_LT(clearance_from(a, there, q), 0.0) << "obstacle " << k << " at t = " << t;
        // ... and the generator's own placement agrees with this file's.
        EXPECT_LT((moved_shape(s.obstacles[k], moving_offset(s.motions[k], t)).center() - there.center()).norm(),
                  1e-12);
      }
    }
  }
}

TEST(BenchScenesMoving, BadOptionsNameTheOption) {
  auto field_of = [](const MovingSceneOptions& o) {
    try {
      validate(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  MovingSceneOptions o;
  EXPECT_EQ(field_of(o), "");
  o.obstacles = 0;
  EXPECT_NE(field_of(o).find("--obstacles"), std::string::npos);
  o = {};
  o.min_speed = 0;
  EXPECT_NE(field_of(o).find("--speeds"), std::string::npos);
  o = {};
  o.max_speed = 0.05;  // below the lowest
  EXPECT_NE(field_of(o).find("--speeds"), std::string::npos);
  o = {};
  o.max_speed = std::numeric_limits<double>::infinity();
  EXPECT_NE(field_of(o).find("--speeds"), std::string::npos);
  o = {};
  o.obstacles = 0;
  EXPECT_THROW(moving("panda", 0, 1, o), InputError);
}

}  // namespace
}  // namespace varm
