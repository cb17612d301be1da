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

// The Panda with virtual points on its joints only (and the tip): link 7's
// middle is 0.1 m from the nearest point.
struct ReactPandaJointPoints : ReactPanda {
  explicit ReactPandaJointPoints(std::vector<Shape> s) : ReactPanda(std::move(s)) {
    std::vector<PointSpec> pts;
    for (int k = 2; k <= 7; ++k) pts.push_back(PointSpec::on_joint(k));
    arms = VirtualArms(test::panda_chain(), pts, Task::spatial_xyz());
  }
  Eigen::Vector3d link7_middle(const Eigen::VectorXd& q) const {
    KinematicsData d(arms);
    compute_positions(arms, q, d);
    return 0.5 * (d.joint_positions.col(6) + d.joint_positions.col(7));
  }
};

struct LinkHitResult {
  double min_clearance = std::numeric_limits<double>::infinity();
  int nearest_link = -1;  // of the least clearance (0-based)
  int link_damped = 0;    // steps with a link row held
};

// A sphere of 3 cm (obstacle 0) through the middle of link 7 (3 cm off its
// axis) along y at 0.5 m/s, from 0.6 m away, with the arm holding its tip.
// (The points' dampers alone, before the link rows: it touches link 7.)
LinkHitResult link7_hit(const ReactiveOptions& o) {
  ReactPandaJointPoints s({});
  const Eigen::Vector3d start = s.link7_middle(react_ready()) + Eigen::Vector3d(0.03, -0.6, 0.0);
  const Eigen::Vector3d v(0.0, 0.5, 0.0);
  s.shapes = Shapes({Shape::sphere(start, 0.03)});
  ReactiveController c(s.arms, s.world, Goal::point(s.tip(react_ready())), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  KinematicsData kin(s.arms);
  WorldData data(c.world());
  LinkHitResult out;
  for (int k = 0; k < 1500; ++k) {
    const double t = k / o.rate;
    c.set_obstacle_pose(0, start + v * t, v);
    const ControlCommand& cmd = c.step(q, qd, t);
    compute_positions(s.arms, q, kin);
    const ArmClearance near = arm_nearest(s.arms, c.world(), kin, data);
    if (near.distance < out.min_clearance) {
      out.min_clearance = near.distance;
      out.nearest_link = near.link;
    }
    if (out.min_clearance <= 0) break;
    out.link_damped += cmd.link_active > 0;
    q += cmd.dq;
    qd = cmd.qd;
  }
  return out;
}

TEST(ReactiveController, ASphereIntoLink7AwayFromEveryPointIsAvoidedWithTheDamperAndHitsWithout) {
  // The points' dampers alone do not see it coming (their distances stay
  // above `stop` while the sphere cuts through link 7); the damper row on
  // link 7's nearest point to it does.
  ReactiveOptions o;
  o.rate = 500;
  const LinkHitResult damped = link7_hit(o);
  EXPECT_GT(damped.min_clearance, 0.0);
  EXPECT_GT(damped.link_damped, 0);
  o.damper = false;
  const LinkHitResult free = link7_hit(o);
  EXPECT_LE(free.min_clearance, 0.0);
  EXPECT_EQ(free.nearest_link, 6);
  EXPECT_EQ(free.link_damped, 0);
}

TEST(ReactiveController, ALinkRowIsTheRateOfItsNearestPointsDistance) {
  // n^T J_p(q) dq / dt against the distance's own change over a small step,
  // for every link near a box (the first-order model the damper holds).
  ReactPanda s({Shape::box({0.45, 0.0, 0.35}, {0.1, 0.3, 0.1}), Shape::sphere({0.1, 0.3, 0.6}, 0.08)});
  ReactiveOptions o;
  o.damper = false;  // the command is the planner's step alone
  ReactiveController c(s.arms, s.world, Goal::point(Eigen::Vector3d(0.3, 0.3, 0.5)), react_panda_velocity(), o);
  const Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  const ControlCommand& cmd = c.step(q, qd, 0.0);
  const Eigen::VectorXd dq = cmd.dq;
  const Eigen::VectorXd approach = cmd.link_approach, distance = cmd.link_distance;
  ASSERT_GT(dq.norm(), 0.0);
  KinematicsData kin(s.arms);
  ArmCollisionData data(s.model);
  int checked = 0;
  for (int k = 0; k < 7; ++k) {
    if (!(distance[k] < o.influence)) continue;
    // The link's distance to each shape after a step 1e-3 of dq: its least change rate
    // over the shapes nearest it equals the reported approach to first order.
    double best = std::numeric_limits<double>::infinity();
    for (int ob = 0; ob < s.shapes.size(); ++ob) {
      compute_positions(s.arms, q, kin);
      place_primitives(s.model, kin, data);
      const double d0 = link_shape_nearest_3d(s.model, s.shapes, data, k, ob).distance;
      if (std::abs(d0 - distance[k]) > 1e-12) continue;
      const double h = 1e-3;
      compute_positions(s.arms, q + h * dq, kin);
      place_primitives(s.model, kin, data);
      const double d1 = link_shape_nearest_3d(s.model, s.shapes, data, k, ob).distance;
      best = -(d1 - d0) / (h / o.rate);
    }
    ASSERT_TRUE(std::isfinite(best)) << "link " << k + 1;
    EXPECT_NEAR(approach[k], best, 1e-3 * (1.0 + std::abs(best))) << "link " << k + 1;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

// The distance of links a and b (0-based) of `model` at q: their nearest
// primitives' axes less the radii.
double react_pair_distance(const VirtualArms& arms, const ArmCollisionModel& model, const Eigen::VectorXd& q, int a,
                           int b) {
  KinematicsData kin(arms);
  ArmCollisionData data(model);
  compute_positions(arms, q, kin);
  place_primitives(model, kin, data);
  double best = std::numeric_limits<double>::infinity();
  for (int i = model.link_begin(a); i < model.link_end(a); ++i)
    for (int j = model.link_begin(b); j < model.link_end(b); ++j)
      best = std::min(best, segment_segment_3d(data.a.col(i), data.b.col(i), data.a.col(j), data.b.col(j)).distance -
                                model.primitive(i).radius - model.primitive(j).radius);
  return best;
}

TEST(ReactiveController, TheArmsOwnPairsCloseNoFasterThanTheDamperAllows) {
  // A goal behind the arm (x < 0) beside its own upper links: the tip's way
  // there brings its wrist toward them. Each checked pair within `influence` is
  // a damper row on its distance rate: the distance's own change over a
  // small part of the step keeps within the bound (to first order), and
  // self_distance is the least of those distances.
  ReactPanda s({Shape::plane({0, 0, 1}, 0.0)});
  ReactiveOptions o;
  o.rate = 500;
  ReactiveController c(s.arms, s.world, Goal::point(Eigen::Vector3d(-0.2, 0.1, 0.5)), react_panda_velocity(), o);
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  // The pairs' stop: planner.margin (at most controller.stop).
  const double stop = std::min(c.planner_options().margin, o.stop), span = o.influence - stop, h = 1e-3;
  int near = 0, held = 0;
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2000; ++k) {
    const ControlCommand& cmd = c.step(q, qd, k / o.rate);
    ASSERT_NE(cmd.status, ControlStatus::Numerical);
    double nearest = std::numeric_limits<double>::infinity();
    for (const LinkPair& pair : s.model.self_pairs()) {
      const double d0 = react_pair_distance(s.arms, s.model, q, pair[0], pair[1]);
      least = std::min(least, d0);
      if (!(d0 < o.influence)) continue;
      nearest = std::min(nearest, d0);
      ++near;
      if (!cmd.damper_met) continue;
      const Eigen::VectorXd q1 = q + h * cmd.dq;
      const double rate = -(react_pair_distance(s.arms, s.model, q1, pair[0], pair[1]) - d0) / (h / o.rate);
      EXPECT_LE(rate, o.damper_gain * std::max(d0 - stop, 0.0) / span + 1e-3)
          << "links " << pair[0] + 1 << " and " << pair[1] + 1 << ", step " << k;
    }
    if (std::isfinite(nearest))
      EXPECT_NEAR(cmd.self_distance, nearest, 1e-12) << "step " << k;
    else
      EXPECT_FALSE(std::isfinite(cmd.self_distance)) << "step " << k;
    held += cmd.self_active > 0;
    if (cmd.status == ControlStatus::AtGoal) break;
    q += cmd.dq;
    qd = cmd.qd;
  }
  EXPECT_GT(near, 0);
  EXPECT_GT(held, 0);
  EXPECT_GT(least, 0.0);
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
      // The points' bounds hold exactly (damper_met also covers the link
      // rows, which may be missed where they compete with the points' rows:
      // docs/REACTIVE.md).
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
    for (int j = 0; j < 7; ++j) within = within && cmd.link_approach[j] <= cmd.link_bound[j] + 1e-6;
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
      test::AllocationCounter count;
      c.set_obstacle_pose(1, ball.at(t), ball.velocity);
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

// Step 5's memory (ReactiveOptions::remember_step5): the step benchmark's
// scene (bench/bench_reactive_step.cpp: a table, 8 boxes, 10 spheres, two
// of them crossing), where the Panda's links 4 and 7 come to be held at
// planner.margin. A planner workspace of its own, stepped from the same
// measured q as the controller's, gives the controller's planner step
// (the same remembered steps); every step it takes, remembered or not,
// keeps Step 5's rule, checked by an exact clearance per link apart: no
// link at 0, none below the margin that came closer; a held joint stays
// exactly. The steps allocate nothing (a step near a joint limit once
// sized the planner solver's buffers); without the memory none is remembered.
struct StepBenchScene {
  ReactPanda s{std::vector<Shape>{}};
  StepBenchScene() {
    std::vector<Shape> v = {Shape::plane({0, 0, 1}, 0.0), Shape::box({0.6, 0.0, 0.1}, {0.4, 0.8, 0.2})};
    for (int i = 0; i < 8; ++i)
      v.push_back(Shape::box({0.8 + 0.1 * (i % 2), -0.35 + 0.1 * i, 0.25}, {0.05, 0.05, 0.1}));
    for (int i = 0; i < 10; ++i) v.push_back(Shape::sphere({-0.5 + 0.1 * i, 0.6, 0.9}, 0.04));
    s.shapes = Shapes(v);
  }
  // The crossing spheres (obstacles 12 and 13) at step k.
  void place(ReactiveController& c, long k) const {
    const Eigen::Vector3d a(0.45, -0.6, 0.5), b(0.3, 0.6, 0.6), v(0.0, 0.5, 0.0);
    const double t = static_cast<double>(k % 4000) / c.options().rate;
    c.set_obstacle_pose(12, a + v * t, v);
    c.set_obstacle_pose(13, b - v * t, -v);
  }
};

TEST(ReactiveController, StepsFromTheRememberedStep5OutcomeKeepStep5sRuleAndAllocateNothing) {
  StepBenchScene scene;
  ReactPanda& s = scene.s;
  const std::vector<Eigen::Vector3d> goals = {{0.5, 0.2, 0.45}, {0.45, -0.25, 0.5}};
  for (const bool remember : {true, false}) {
    ReactiveOptions o;
    o.remember_step5 = remember;
    ReactiveController c(s.arms, s.world, Goal::point(goals[0]), react_panda_velocity(), o);
    const PlannerOptions& po = c.planner_options();
    PlannerWorkspace ws(s.arms, c.world(), po);
    std::fill(ws.self_begin.begin(), ws.self_begin.end(), 0);  // as the controller's: no self push in Step 1
    ws.self_links.clear();
    ws.step5.remember = remember;
    KinematicsData kin_now(s.arms), kin_next(s.arms);
    WorldData wd(c.world());
    Eigen::VectorXd now(7), next(7);
    Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7), q_step(7);
    int goal = 0, remembered = 0, held = 0, broken = 0;
    std::size_t allocations = 0;
    for (long k = 0; k < 24000; ++k) {  // the pair comes to be held after some 19000
      scene.place(c, k);
      {
        test::AllocationCounter count;
        c.step(q, qd, static_cast<double>(k % 4000) / o.rate);
        allocations += count.count();
      }
      const ControlCommand& cmd = c.command();
      q_step = q;
      const StepResult r = planner_step(s.arms, c.world(), c.goal()[0], po, ws, q_step);
      ASSERT_EQ(r.status, cmd.planner) << "step " << k;
      ASSERT_EQ(r.remembered, cmd.remembered) << "step " << k;
      ASSERT_EQ(r.frozen, cmd.frozen) << "step " << k;
      if (r.status == StepStatus::Moved) {
        compute_positions(s.arms, q, kin_now);
        compute_positions(s.arms, q_step, kin_next);
        link_clearances(s.arms, c.world(), kin_now, wd, now);
        link_clearances(s.arms, c.world(), kin_next, wd, next);
        for (int j = 0; j < 7; ++j)
          broken += !(next[j] > 0) || (next[j] < po.margin && next[j] < now[j] - ws.rounding - 1e-12);
        if (r.remembered) {
          ++remembered;
          EXPECT_EQ(r.reweights, 0);
          EXPECT_EQ(r.halvings, 0);
          EXPECT_GT(r.frozen, 0);
          for (int j = 0; j < 7; ++j)
            if (ws.frozen[static_cast<size_t>(j)]) EXPECT_EQ(q_step[j], q[j]) << "a held joint moved, step " << k;
        }
      }
      held += r.frozen > 0;
      q += cmd.dq;
      qd = cmd.qd;
      if (cmd.status == ControlStatus::AtGoal) c.set_goal(Goal::point(goals[static_cast<size_t>(goal = 1 - goal)]));
    }
    EXPECT_EQ(broken, 0) << "remember " << remember;
    EXPECT_GT(held, 0) << "remember " << remember;  // the scene reaches the held pair
    if (remember)
      EXPECT_GT(remembered, 0);
    else
      EXPECT_EQ(remembered, 0);
    if (test::allocation_counting_available()) {
      EXPECT_EQ(allocations, 0u) << "remember " << remember;
    }
  }
}

// The damper level is solved on its active rows alone; the reference solve
// (ReactiveOptions::reference_solve) on all n + m K rows, the inactive ones
// zero, as before. From random states with spheres closing in on the arm,
// both give the same command up to rounding, with the same rows active.
TEST(ReactiveController, TheCompactDamperSolveGivesTheReferenceSolvesCommand) {
  ReactPanda s({});
  s.shapes = Shapes({Shape::plane({0, 0, 1}, 0.0), Shape::sphere({1, 1, 1}, 0.05), Shape::sphere({1, -1, 1}, 0.04),
                     Shape::sphere({-1, 1, 1}, 0.06), Shape::box({0.5, -0.3, 0.1}, {0.2, 0.2, 0.2})});
  ReactiveOptions fast_options, reference_options;
  reference_options.reference_solve = true;
  const Goal goal = Goal::point(Eigen::Vector3d(0.45, 0.2, 0.45));
  ReactiveController fast(s.arms, s.world, goal, react_panda_velocity(), fast_options);
  ReactiveController reference(s.arms, s.world, goal, react_panda_velocity(), reference_options);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  KinematicsData kin(s.arms);
  int damped = 0, several = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd q = react_ready();
    for (int j = 0; j < 7; ++j) q[j] += 0.4 * u(rng);
    const Eigen::VectorXd qd = Eigen::VectorXd::Zero(7);
    compute_positions(s.arms, q, kin);
    for (int ob = 1; ob <= 3; ++ob) {
      // Near a random point of the arm, coming at it at up to 1 m/s.
      const int i = static_cast<int>((u(rng) + 1) / 2 * (s.arms.num_points() - 1));
      const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Eigen::Vector3d at = kin.points.col(i) + (0.12 + 0.15 * (u(rng) + 1) / 2) * dir;
      const Eigen::Vector3d v = -(0.2 + 0.4 * (u(rng) + 1)) * dir;
      fast.set_obstacle_pose(ob, at, v);
      reference.set_obstacle_pose(ob, at, v);
    }
    const ControlCommand& a = fast.step(q, qd, 0.0);
    const ControlCommand& b = reference.step(q, qd, 0.0);
    const std::string where = "trial " + std::to_string(trial);
    ASSERT_EQ(a.status, b.status) << where;
    EXPECT_EQ(a.active, b.active) << where;
    EXPECT_EQ(a.link_active, b.link_active) << where;
    EXPECT_EQ(a.damper_met, b.damper_met) << where;
    EXPECT_EQ(a.damper_solves, b.damper_solves) << where;
    EXPECT_LE((a.dq - b.dq).cwiseAbs().maxCoeff(), 1e-12 + 1e-9 * b.dq.cwiseAbs().maxCoeff()) << where;
    for (int i = 0; i < s.arms.num_points(); ++i) EXPECT_NEAR(a.approach[i], b.approach[i], 1e-9) << where;
    // Per link, the least slack (bound - approach) of its pairs: which pair
    // has it may differ where two are held at their bounds (a tie up to rounding).
    for (int k = 0; k < 7; ++k)
      if (std::isfinite(b.link_bound[k])) {
        EXPECT_NEAR(a.link_bound[k] - a.link_approach[k], b.link_bound[k] - b.link_approach[k], 1e-9) << where;
      }
    damped += b.damped;
    several += b.active + b.link_active >= 3;
  }
  // The states exercise the damper, with several rows held at once.
  EXPECT_GT(damped, 50);
  EXPECT_GT(several, 10);
}

// The damper level's solve sizes the priority solver's hierarchy buffers on
// its first solve that saturates a joint bound, unless the constructor did:
// with velocity_scaling 0.01 every command saturates the velocity limits,
// from the first step on, and still nothing is allocated.
TEST(ReactiveController, StepsThatSaturateTheVelocityLimitsAllocateNothing) {
  ReactPanda s({Shape::plane({0, 0, 1}, 0.0), Shape::sphere({0.3, 0.3, 0.9}, 0.05)});
  ReactiveOptions o;
  o.velocity_scaling = 0.01;
  ReactiveController c(s.arms, s.world, Goal::point(Eigen::Vector3d(0.5, -0.3, 0.3)), react_panda_velocity(), o);
  const Eigen::VectorXd vmax = o.velocity_scaling * react_panda_velocity();
  Eigen::VectorXd q = react_ready(), qd = Eigen::VectorXd::Zero(7);
  std::size_t allocations = 0;
  int saturated = 0;
  for (int k = 0; k < 50; ++k) {
    {
      test::AllocationCounter count;
      c.step(q, qd, k / o.rate);
      allocations += count.count();
    }
    const ControlCommand& cmd = c.command();
    for (int j = 0; j < 7; ++j) saturated += std::abs(std::abs(cmd.qd[j]) - vmax[j]) < 1e-12;
    q += cmd.dq;
  }
  EXPECT_GE(saturated, 50);  // a joint at its velocity limit in every step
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
