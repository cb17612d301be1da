// The replanning peer of the dynamic benchmark: the executed motion starts
// at the start, at t = 0, its times strictly increase, and it ends where the
// goal is met; the planning time passes with the arm holding still; a plan
// that an obstacle moves onto is replaced (the world checked again every
// period), and the motion then passes the exact moving check; bad options
// name their field. Planning times are fixed (ReplanOptions::fixed_plan_time):
// nothing here depends on the machine's speed.

#include "varm/trajectory/moving_replanner.hpp"

#include <map>
#include <memory>

#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/io/write/bench_scenes_io.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/moving_path_check.hpp"
#include "varm/planning/world.hpp"

namespace varm {
namespace {

const io::BenchArm& replan_arm() {
  static const io::BenchArm arm =
      io::load_bench_arm(io::bench_arm_spec("panda", "arm"), std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  return arm;
}

ReplanOptions panda_options() {
  const io::BenchArm& a = replan_arm();
  const io::BenchArmSpec& spec = io::bench_arm_spec("panda", "arm");
  ReplanOptions o;
  const int m = a.arms.dof();
  o.limits.velocity.resize(m);
  o.limits.acceleration.resize(m);
  for (int k = 0; k < m; ++k) {
    o.limits.velocity[k] = a.arms.chain().link(k).limits->velocity;
    o.limits.acceleration[k] = spec.acceleration[static_cast<size_t>(k)];
  }
  o.duration = 8.0;
  o.fixed_plan_time = 0.02;
  return o;
}

struct Problem {
  Eigen::VectorXd start, goal_q;
  Goal goal;
};

Problem reach() {
  const io::BenchArm& a = replan_arm();
  Problem p;
  p.start = a.arm.ready;
  p.goal_q = a.arm.ready;
  p.goal_q[0] += 0.9;
  p.goal_q[1] += 0.3;
  p.goal_q[3] += 0.4;
  KinematicsData kin(a.arms);
  compute_positions(a.arms, p.goal_q, kin);
  p.goal = Goal::point(kin.tip.translation(), 0.005);
  return p;
}

void expect_well_formed(const ReplanResult& r, const Eigen::VectorXd& start) {
  ASSERT_GE(r.t.size(), 2);
  ASSERT_EQ(r.q.cols(), r.t.size());
  EXPECT_EQ(r.t[0], 0.0);
  EXPECT_EQ(Eigen::VectorXd(r.q.col(0)), start);
  for (Eigen::Index k = 1; k < r.t.size(); ++k) ASSERT_GT(r.t[k], r.t[k - 1]) << k;
}

TEST(MovingReplanner, StillWorldOnePlanReachesAfterThePlanningTime) {
  const io::BenchArm& a = replan_arm();
  const Problem p = reach();
  const Shapes ground({Shape::plane(Eigen::Vector3d::UnitZ(), 0.0)});
  const ReplanOptions o = panda_options();
  const ReplanResult r = run_replanning(a.arms, a.model, ground, nullptr, ObstacleMotions(), p.start, p.goal, o);
  expect_well_formed(r, p.start);
  ASSERT_TRUE(r.reached()) << to_string(r.status);
  EXPECT_EQ(r.plans, 1);  // the plan stays valid: no replan
  EXPECT_EQ(r.failed_plans, 0);
  EXPECT_GE(r.cycles, 2);
  EXPECT_DOUBLE_EQ(r.holding_time, o.fixed_plan_time);
  // Standing still while planning: the second sample is the start at the planning time.
  EXPECT_DOUBLE_EQ(r.t[1], o.fixed_plan_time);
  EXPECT_EQ(Eigen::VectorXd(r.q.col(1)), p.start);
  EXPECT_GT(r.time_to_goal, o.fixed_plan_time);
  EXPECT_DOUBLE_EQ(r.time_to_goal, r.t[r.t.size() - 1]);  // the run ends at the goal
  EXPECT_TRUE(match_goal(a.arms, p.goal, r.q.col(r.q.cols() - 1), o.local.goal_tolerance).met());
  // A longer planning time delays the arrival by as much.
  ReplanOptions slow = o;
  slow.fixed_plan_time = 0.5;
  const ReplanResult late = run_replanning(a.arms, a.model, ground, nullptr, ObstacleMotions(), p.start, p.goal, slow);
  ASSERT_TRUE(late.reached());
  EXPECT_NEAR(late.time_to_goal - r.time_to_goal, 0.48, 0.1 / 1000 + 1e-9);
}

TEST(MovingReplanner, APlanThatAnObstacleMovesOntoIsReplaced) {
  const io::BenchArm& a = replan_arm();
  const Problem p = reach();
  const ReplanOptions o = panda_options();
  const Shapes ground({Shape::plane(Eigen::Vector3d::UnitZ(), 0.0)});
  // Where the first plan takes the tip half-way: a sphere comes to rest there
  // (from farther out, at 10 m/s) before the arm gets near.
  const ReplanResult free = run_replanning(a.arms, a.model, ground, nullptr, ObstacleMotions(), p.start, p.goal, o);
  ASSERT_TRUE(free.reached());
  KinematicsData kin(a.arms);
  compute_positions(a.arms, free.q.col(free.q.cols() / 2), kin);
  const Eigen::Vector3d mid = kin.tip.translation();
  Eigen::Vector3d out(mid.x(), mid.y(), 0.0);
  out.normalize();
  const Eigen::Vector3d from = mid + 0.5 * out;
  const Shapes world({Shape::plane(Eigen::Vector3d::UnitZ(), 0.0), Shape::sphere(from, 0.05)});
  const ObstacleMotions motions(
      {ObstacleMotion::still(), ObstacleMotion::path({0.0, 0.05}, Points3d{from, mid})});
  const ReplanResult r = run_replanning(a.arms, a.model, world, nullptr, motions, p.start, p.goal, o);
  expect_well_formed(r, p.start);
  EXPECT_GE(r.plans, 2);  // the first plan collides once the sphere is there
  ASSERT_TRUE(r.reached()) << to_string(r.status);
  const MovingCheckResult c = check_moving_motion(a.arms, World(a.model, world), motions, r.t, r.q);
  EXPECT_TRUE(c.collision_free) << "clearance " << c.min_clearance << " at t = " << c.time;
}

TEST(MovingReplanner, BadOptionsNameTheField) {
  const io::BenchArm& a = replan_arm();
  const Problem p = reach();
  const Shapes ground({Shape::plane(Eigen::Vector3d::UnitZ(), 0.0)});
  auto message = [&](const ReplanOptions& o) {
    try {
      run_replanning(a.arms, a.model, ground, nullptr, ObstacleMotions(), p.start, p.goal, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ReplanOptions o = panda_options();
  o.period = 0;
  EXPECT_NE(message(o).find("period"), std::string::npos) << message(o);
  o = panda_options();
  o.duration = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(o).find("duration"), std::string::npos) << message(o);
  o = panda_options();
  o.planner = "hybird";
  EXPECT_NE(message(o).find("planner"), std::string::npos) << message(o);
  o = panda_options();
  o.limits.acceleration.resize(0);
  EXPECT_NE(message(o).find("limits.acceleration"), std::string::npos) << message(o);
  o = panda_options();
  o.hybrid.goal_count = 0;
  EXPECT_NE(message(o).find("hybrid.goal_count"), std::string::npos) << message(o);
  o = panda_options();
  EXPECT_THROW(run_replanning(a.arms, a.model, ground, nullptr, ObstacleMotions(), Eigen::VectorXd::Zero(3), p.goal, o),
               InputError);
}

}  // namespace
}  // namespace varm
