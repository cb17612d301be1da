// The reactive controller (issue 31): the virtual-arm step of Steps 1-5 in
// closed loop among moving obstacles. Properties: the damper's bound on each
// point's approach speed holds at every step, the joint position and velocity
// limits are never exceeded, a sphere on a collision course with an arm still
// at its goal is avoided with the damper and hits without it, a step
// allocates nothing, bad input names its field.

#include "varm/planning/reactive_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

const Eigen::VectorXd& react_ready() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  return q;
}

Eigen::VectorXd react_panda_velocity() {
  return (Eigen::VectorXd(7) << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
}

struct ReactPanda {
  VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  ArmCollisionModel model{arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}}};
  Shapes shapes;
  World world{model, shapes};
  explicit ReactPanda(std::vector<Shape> s) : shapes(std::move(s)) {}
  Eigen::Vector3d tip(const Eigen::VectorXd& q) const {
    KinematicsData d(arms);
    compute_positions(arms, q, d);
    return d.points.col(arms.num_points() - 1);
  }
  double clearance_at(const World& w, const Eigen::VectorXd& q) const {
    KinematicsData d(arms);
    WorldData data(w);
    return configuration_clearance(arms, w, q, d, data);
  }
};

// A sphere coming at the tip of the ready pose along y at `speed` from 0.6 m away.
struct IncomingSphere {
  Eigen::Vector3d start;
  Eigen::Vector3d velocity;
  IncomingSphere(const ReactPanda& s, double speed)
      : start(s.tip(react_ready()) - Eigen::Vector3d(0.0, 0.6, 0.0)), velocity(0.0, speed, 0.0) {}
  Eigen::Vector3d at(double t) const { return start + velocity * t; }
};

// Runs the controller for `steps` periods with perfect tracking (q += dq),
// the sphere (obstacle 0) moved each period; returns the least clearance of
// the arm seen (at the sampled periods) and checks the damper and the limits
// at every step.
struct ReactLoopResult {
  double min_clearance = std::numeric_limits<double>::infinity();
  int damped = 0;
  int violations = 0;       // steps where a point's approach exceeded its bound
  int limit_violations = 0; // joint speeds or positions beyond the limits
};

ReactLoopResult react_loop(ReactPanda& s, const ReactiveOptions& o, const IncomingSphere& ball, int steps) {
  ReactiveController c(s.arms, s.world, Goal::point(s.tip(react_ready())), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd vmax = o.velocity_scaling * react_panda_velocity();
  ReactLoopResult out;
  for (int k = 0; k < steps; ++k) {
    const double t = k / o.rate;
    c.set_obstacle_pose(0, ball.at(t), ball.velocity);
    const ControlCommand& cmd = c.step(q, qd, t);
    out.min_clearance = std::min(out.min_clearance, s.clearance_at(c.world(), q));
    if (out.min_clearance <= 0) break;
    out.damped += cmd.damped;
    for (int i = 0; i < s.arms.num_points(); ++i)
      if (cmd.approach[i] > cmd.bound[i] + 1e-6) ++out.violations;
    for (int j = 0; j < 7; ++j) {
      const JointLimits l = *s.arms.chain().link(j).limits;
      if (std::abs(cmd.qd[j]) > vmax[j] * (1 + 1e-9)) ++out.limit_violations;
      if (q[j] + cmd.dq[j] < l.lower - 1e-12 || q[j] + cmd.dq[j] > l.upper + 1e-12) ++out.limit_violations;
    }
    q += cmd.dq;
    qd = cmd.qd;
  }
  return out;
}

TEST(ReactiveController, ASphereOnACollisionCourseIsAvoidedWithTheDamperAndHitsWithout) {
  ReactiveOptions o;
  o.rate = 500;
  ReactPanda with({});
  const IncomingSphere ball(with, 0.5);  // 1.2 s to reach the tip
  with.shapes = Shapes({Shape::sphere(ball.at(0), 0.05)});
  const ReactLoopResult damped = react_loop(with, o, ball, 1500);
  EXPECT_GT(damped.min_clearance, 0.0);
  EXPECT_GT(damped.damped, 0);
  EXPECT_EQ(damped.violations, 0);
  EXPECT_EQ(damped.limit_violations, 0);
  o.damper = false;
  ReactPanda without({Shape::sphere(ball.at(0), 0.05)});
  const ReactLoopResult free = react_loop(without, o, ball, 1500);
  EXPECT_LE(free.min_clearance, 0.0);
  EXPECT_EQ(free.damped, 0);
}

TEST(ReactiveController, TheDamperBoundHoldsAtEveryStepForSlowerAndFasterObstacles) {
  for (const double speed : {0.2, 0.5}) {
    ReactiveOptions o;
    o.rate = 500;
    ReactPanda s({});
    const IncomingSphere ball(s, speed);
    s.shapes = Shapes({Shape::plane({0, 0, 1}, 0.0), Shape::sphere(ball.at(0), 0.05)});
    // The sphere is obstacle 1 here: move it through a scene of its own.
    ReactiveController c(s.arms, s.world, Goal::point(s.tip(react_ready())), react_panda_velocity(), o);
    Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
    int damped = 0;
    for (int k = 0; k < 1500; ++k) {
      const double t = k / o.rate;
      c.set_obstacle_pose(1, ball.at(t), ball.velocity);
      const ControlCommand& cmd = c.step(q, qd, t);
      ASSERT_TRUE(cmd.damper_met) << "speed " << speed << " step " << k;
      for (int i = 0; i < s.arms.num_points(); ++i) {
        ASSERT_LE(cmd.approach[i], cmd.bound[i] + 1e-6) << "point " << i << " step " << k;
        if (cmd.distance[i] < o.influence) {
          EXPECT_NEAR(cmd.bound[i], o.damper_gain * (cmd.distance[i] - o.stop) / (o.influence - o.stop), 1e-12);
        }
      }
      damped += cmd.damped;
      EXPECT_GE(cmd.closing_speed, 0.0);
      q += cmd.dq;
      qd = cmd.qd;
    }
    EXPECT_GT(damped, 0) << "speed " << speed;
  }
}

TEST(ReactiveController, AnObstacleTooFastToEscapeIsReportedAndTheLimitsStillHold) {
  // At 1.5 m/s the arm cannot keep every point's approach within its bound
  // at its velocity limits: damper_met says so; the limits win.
  ReactiveOptions o;
  o.rate = 500;
  ReactPanda s({});
  const IncomingSphere ball(s, 1.5);
  s.shapes = Shapes({Shape::sphere(ball.at(0), 0.05)});
  ReactiveController c(s.arms, s.world, Goal::point(s.tip(react_ready())), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  int unmet = 0;
  for (int k = 0; k < 400; ++k) {
    const double t = k / o.rate;
    c.set_obstacle_pose(0, ball.at(t), ball.velocity);
    const ControlCommand& cmd = c.step(q, qd, t);
    bool within = true;
    for (int i = 0; i < s.arms.num_points(); ++i) within = within && cmd.approach[i] <= cmd.bound[i] + 1e-6;
    EXPECT_EQ(within, cmd.damper_met) << "step " << k;
    unmet += !cmd.damper_met;
    for (int j = 0; j < 7; ++j) ASSERT_LE(std::abs(cmd.qd[j]), react_panda_velocity()[j] * (1 + 1e-9));
    q += cmd.dq;
    qd = cmd.qd;
  }
  EXPECT_GT(unmet, 0);
}

TEST(ReactiveController, ItReachesAPointGoalAndKeepsTheLimits) {
  ReactPanda s({Shape::plane({0, 0, 1}, 0.0), Shape::box({0.5, -0.3, 0.1}, {0.2, 0.2, 0.2})});
  ReactiveOptions o;
  o.velocity_scaling = 0.3;
  const Eigen::Vector3d goal(0.5, 0.2, 0.4);
  ReactiveController c(s.arms, s.world, Goal::point(goal), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  const Eigen::VectorXd vmax = o.velocity_scaling * react_panda_velocity();
  bool at_goal = false;
  for (int k = 0; k < 20000 && !at_goal; ++k) {
    const ControlCommand& cmd = c.step(q, qd, k / o.rate);
    ASSERT_NE(cmd.status, ControlStatus::Numerical);
    at_goal = cmd.status == ControlStatus::AtGoal;
    for (int j = 0; j < 7; ++j) {
      ASSERT_LE(std::abs(cmd.qd[j]), vmax[j] * (1 + 1e-9)) << "joint " << j + 1;
      const JointLimits l = *s.arms.chain().link(j).limits;
      ASSERT_GE(q[j] + cmd.dq[j], l.lower - 1e-12);
      ASSERT_LE(q[j] + cmd.dq[j], l.upper + 1e-12);
    }
    EXPECT_NEAR((cmd.qd / o.rate - cmd.dq).norm(), 0.0, 1e-12);
    q += cmd.dq;
    qd = cmd.qd;
  }
  EXPECT_TRUE(at_goal);
  EXPECT_LE((s.tip(q) - goal).norm(), s.arms.num_points() > 0 ? 0.005 : 0.0);
  EXPECT_GT(s.clearance_at(s.world, q), 0.0);
}

TEST(ReactiveController, ItReachesAJointGoal) {
  ReactPanda s({Shape::plane({0, 0, 1}, 0.0)});
  Eigen::VectorXd goal = react_ready();
  goal[0] += 0.4;
  goal[3] += 0.3;
  ReactiveController c(s.arms, s.world, Goal::joints(goal, 0.01), react_panda_velocity());
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  bool at_goal = false;
  for (int k = 0; k < 20000 && !at_goal; ++k) {
    const ControlCommand& cmd = c.step(q, qd, k * 1e-3);
    at_goal = cmd.status == ControlStatus::AtGoal;
    q += cmd.dq;
  }
  EXPECT_TRUE(at_goal);
  EXPECT_LE((q - goal).cwiseAbs().maxCoeff(), 0.01 + 1e-9);
}

TEST(ReactiveController, AStepAndAnObstacleUpdateAllocateNothing) {
  ReactPanda s({});
  const IncomingSphere ball(s, 0.5);
  s.shapes = Shapes({Shape::plane({0, 0, 1}, 0.0), Shape::sphere(ball.at(0), 0.05),
                     Shape::box({0.5, -0.3, 0.1}, {0.2, 0.2, 0.2})});
  ReactiveOptions o;
  o.rate = 500;
  ReactiveController c(s.arms, s.world, Goal::point(Eigen::Vector3d(0.45, 0.2, 0.45)), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  std::size_t allocations = 0;
  int damped = 0;
  for (int k = 0; k < 900; ++k) {
    const double t = k / o.rate;
    {
      c.set_obstacle_pose(1, ball.at(t), ball.velocity);
      test::AllocationCounter count;
      const ControlCommand& cmd = c.step(q, qd, t);
      allocations += count.count();
      damped += cmd.damped;
      EXPECT_GE(cmd.step_time_us, 0.0);
    }
    q += c.command().dq;
    qd = c.command().qd;
  }
  EXPECT_GT(damped, 0);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
}

template <class F>
std::string react_error_field(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(ReactiveController, BadInputNamesTheField) {
  ReactPanda s({Shape::sphere({0.3, -0.6, 0.55}, 0.05)});
  const Goal goal = Goal::point(s.tip(react_ready()));
  const Eigen::VectorXd v = react_panda_velocity();
  auto make = [&](ReactiveOptions o) { ReactiveController c(s.arms, s.world, goal, v, o); };
  ReactiveOptions o;
  o.rate = 0;
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.rate");
  o = {};
  o.rate = std::nan("");
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.rate");
  o = {};
  o.influence = o.stop;
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.influence");
  o = {};
  o.damper_gain = 0;
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.damper_gain");
  o = {};
  o.velocity_scaling = 1.5;
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.velocity_scaling");
  o = {};
  o.speed = -1;
  EXPECT_EQ(react_error_field([&] { make(o); }), "controller.speed");
  EXPECT_EQ(react_error_field([&] { ReactiveController c(s.arms, s.world, goal, Eigen::VectorXd::Ones(6)); }),
            "velocity_limits");
  Eigen::VectorXd bad = v;
  bad[2] = 0;
  EXPECT_EQ(react_error_field([&] { ReactiveController c(s.arms, s.world, goal, bad); }), "velocity_limits");
  EXPECT_EQ(react_error_field([&] { ReactiveController c(s.arms, s.world, Goal::point({NAN, 0, 0}), v); }).rfind("goal", 0), 0u);

  ReactiveController c(s.arms, s.world, goal, v);
  const Eigen::VectorXd qd = Eigen::VectorXd::Zero(7);
  EXPECT_EQ(react_error_field([&] { c.step(Eigen::VectorXd::Zero(6), qd, 0.0); }), "q");
  Eigen::VectorXd q = react_ready();
  EXPECT_EQ(react_error_field([&] { c.step(q, Eigen::VectorXd::Zero(8), 0.0); }), "qd");
  q[3] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(react_error_field([&] { c.step(q, qd, 0.0); }), "q");
  EXPECT_EQ(react_error_field([&] { c.step(react_ready(), qd, std::nan("")); }), "t");
  EXPECT_EQ(react_error_field([&] { c.set_obstacle_pose(1, Eigen::Vector3d::Zero()); }), "obstacle");
  EXPECT_EQ(react_error_field([&] { c.set_obstacle_pose(-1, Eigen::Vector3d::Zero()); }), "obstacle");
  EXPECT_EQ(react_error_field([&] { c.set_obstacle_pose(0, Eigen::Vector3d(NAN, 0, 0)); }), "position");
  EXPECT_EQ(react_error_field([&] { c.set_obstacle_pose(0, Eigen::Vector3d::Zero(), Eigen::Vector3d(0, INFINITY, 0)); }),
            "velocity");
  EXPECT_EQ(react_error_field([&] { c.set_goal(Goal::joints(Eigen::VectorXd::Zero(3))); }).rfind("goal", 0), 0u);
}

TEST(ReactiveController, APlanarArmAmongMovingCirclesKeepsClear) {
  // The planar case falls out of World: a 5-link arm (the paper's Fig. 4), a
  // circle coming down on its still end-point.
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  const Obstacles obstacles({Obstacle::circle({1.13, 2.0}, 0.1)});
  PlannerOptions p = hybrid_local_defaults();
  const World world = planar_world(obstacles, p);
  Eigen::VectorXd q = Eigen::VectorXd::Constant(arms.dof(), 0.3);
  KinematicsData kin(arms);
  compute_positions(arms, q, kin);
  const Eigen::Vector3d tip(kin.points(0, arms.num_points() - 1), kin.points(1, arms.num_points() - 1), 0.0);
  ReactiveOptions o;
  o.rate = 500;
  ReactiveController c(arms, world, Goal::point(tip), Eigen::VectorXd::Constant(arms.dof(), 2.0), o, p);
  const Eigen::Vector3d v(0.0, -0.5, 0.0);
  double least = std::numeric_limits<double>::infinity();
  int damped = 0;
  Eigen::VectorXd qd = Eigen::VectorXd::Zero(arms.dof());
  WorldData data(c.world());
  for (int k = 0; k < 1000; ++k) {
    const double t = k / o.rate;
    c.set_obstacle_pose(0, Eigen::Vector3d(1.13, 2.0, 0.0) + v * t, v);
    const ControlCommand& cmd = c.step(q, qd, t);
    damped += cmd.damped;
    for (int i = 0; i < arms.num_points(); ++i) ASSERT_LE(cmd.approach[i], cmd.bound[i] + 1e-6);
    q += cmd.dq;
    qd = cmd.qd;
    least = std::min(least, configuration_clearance(arms, c.world(), q, kin, data));
  }
  EXPECT_GT(damped, 0);
  EXPECT_GT(least, 0.0);
}

}  // namespace
}  // namespace varm
