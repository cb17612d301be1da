// Steps 1-5 in 3D (issue 14): the searched area is a ball, directions are 3D
// unit vectors, eq. (18)-(21) as in the plane. Tested on the Panda-like arm
// (capsules of 4 cm, 3 cm on link 7, links 2 and 4 ignored as in scenarios/panda_reach.yaml):
// Step 1's neighbours are what the shapes and the checked link pairs say,
// a step allocates nothing and keeps the joint limits and the joint-step
// bound, and every planner's success passes an independent 3D path check.

#include "varm/planning/planner.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/QR>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/error.hpp"
#include "varm/planning/global_planner.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

const Eigen::VectorXd& ready() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  return q;
}

struct PandaScene {
  VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  // Link 7 thinner than the rest: across the 8.8 cm wrist offset, links 4 and 7
  // keep 18 mm (with 4 cm on both, 8 mm: below the planner's 1 cm margin).
  ArmCollisionModel model{arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}}};
  Shapes shapes;
  World world{model, shapes};
  explicit PandaScene(std::vector<Shape> s) : shapes(std::move(s)) {}
};

// The ground and a box on it beside the way (as panda_reach.yaml).
std::vector<Shape> table() {
  return {Shape::plane({0, 0, 1}, 0.0), Shape::box({0.5, -0.3, 0.1}, {0.2, 0.2, 0.2})};
}

// The independent judge: every waypoint within the limits, and check_path
// of path_check.hpp (not the World's) on the model and shapes.
void expect_valid_path(const PandaScene& s, const std::vector<Eigen::VectorXd>& path, double resolution) {
  ASSERT_FALSE(path.empty());
  for (const Eigen::VectorXd& q : path)
    for (int k = 0; k < 7; ++k) {
      const JointLimits l = *s.arms.chain().link(k).limits;
      ASSERT_GE(q[k], l.lower) << "joint " << k + 1;
      ASSERT_LE(q[k], l.upper) << "joint " << k + 1;
    }
  PathCheckOptions o;
  o.resolution = resolution;
  EXPECT_TRUE(check_path(s.arms, s.model, s.shapes, path, o).collision_free);
}

double end_error(const PandaScene& s, const Eigen::VectorXd& q, const Eigen::Vector3d& goal) {
  KinematicsData d(s.arms);
  compute_positions(s.arms, q, d);
  return (d.points.col(s.arms.num_points() - 1) - goal).norm();
}

TEST(SpatialPlanner, BetweenTwoWallsTheEndPointHeadsForTheGoal) {
  // Two plates above and below the tip of the ready pose, the lower 0.2 mm
  // nearer, the goal beside it (along y). With mean_avoidance their pushes
  // nearly cancel: the end-point heads for the goal, and its direction stays
  // when the other plate becomes the nearer. With the paper's unit sum of the
  // pushes alpha is 45 degrees up or down, flipping with the nearer plate (the
  // reactive step chattered between two cage bars of
  // scenarios/bench3d/panda-cage-01).
  const Eigen::VectorXd q = ready();
  PandaScene probe({});
  KinematicsData kin(probe.arms);
  compute_positions(probe.arms, q, kin);
  const Eigen::Vector3d tip = kin.points.col(probe.arms.num_points() - 1);
  const Eigen::Vector3d goal = tip + Eigen::Vector3d(0.0, 0.3, 0.0);
  Eigen::Vector3d alpha[2], paper[2];
  for (int side = 0; side < 2; ++side) {
    const double below = side == 0 ? 0.0998 : 0.1, above = side == 0 ? 0.1 : 0.0998;
    PandaScene s({Shape::box(tip - Eigen::Vector3d(0, 0, below + 0.03 + 0.005), {0.05, 0.05, 0.01}),
                  Shape::box(tip + Eigen::Vector3d(0, 0, above + 0.03 + 0.005), {0.05, 0.05, 0.01})});
    const int n = s.arms.num_points();
    for (const bool mean : {true, false}) {
      PlannerOptions o;
      o.mean_avoidance = mean;
      PlannerWorkspace ws(s.arms, s.world, o);
      compute_kinematics(s.arms, q, ws.now);
      place_primitives(s.model, ws.now, *ws.world.arm);
      plan_point_motion(s.arms, s.world, goal, o, ws, n - 1);
      ASSERT_EQ(ws.neighbour_count[static_cast<size_t>(n - 1)], 2);
      (mean ? alpha : paper)[side] = ws.alpha.col(n - 1);
    }
    EXPECT_GT(alpha[side].dot((goal - tip).normalized()), 0.99) << "side " << side << ": " << alpha[side].transpose();
  }
  EXPECT_GT(alpha[0].dot(alpha[1]), 0.99);
  EXPECT_LT(paper[0].dot(paper[1]), 0.5) << "the paper's unit sum flips with the nearer plate";
}

TEST(SpatialPlanner, StepOneFindsTheShapesAndLinksWithinTheBall) {
  std::mt19937 rng(3);
  PandaScene s({Shape::plane({0, 0, 1}, 0.0), Shape::sphere({0.4, 0.1, 0.5}, 0.08), Shape::box({0.3, -0.3, 0.3}, {0.1, 0.2, 0.3}),
           Shape::capsule({0.1, 0.4, 0.2}, {0.3, 0.4, 0.6}, 0.03)});
  PlannerOptions o;
  o.search_radius = 0.25;
  PlannerWorkspace ws(s.arms, s.world, o);
  const Eigen::Vector3d goal(0.5, 0.2, 0.4);
  int neighbours = 0, self = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::VectorXd q = test::panda_random_q(rng);
    compute_kinematics(s.arms, q, ws.now);
    place_primitives(s.model, ws.now, *ws.world.arm);
    for (int i = 0; i < s.arms.num_points(); ++i) {
      plan_point_motion(s.arms, s.world, goal, o, ws, i);
      const Eigen::Vector3d p = ws.now.points.col(i);
      const double r = ws.point_radius[static_cast<size_t>(i)];
      // Every shape within the ball is listed, with its distance from the point's surface.
      for (int k = 0; k < s.shapes.size(); ++k) {
        const double d = point_proximity(s.shapes[k], p).distance - r;
        int listed = 0;
        for (int j = 0; j < ws.neighbour_count[static_cast<size_t>(i)]; ++j) {
          const Neighbour& nb = ws.neighbour(i, j);
          if (nb.obstacle != k) continue;
          ++listed;
          EXPECT_NEAR(nb.distance, std::max(d, 1e-9), 1e-12);
          EXPECT_NEAR(nb.away.norm(), 1.0, 1e-12);
        }
        EXPECT_EQ(listed, d < o.search_radius ? 1 : 0);
      }
      Eigen::Vector3d avoid = Eigen::Vector3d::Zero();
      for (int j = 0; j < ws.neighbour_count[static_cast<size_t>(i)]; ++j) {
        const Neighbour& nb = ws.neighbour(i, j);
        avoid += nb.away / nb.distance;
        if (nb.link >= 0) {
          ++self;
          // Only links checked against one of the point's own.
          const int a = ws.first_link[static_cast<size_t>(i)], b = ws.last_link[static_cast<size_t>(i)];
          auto checked = [&](int x, int y) {
            const LinkPair pair{std::min(x, y), std::max(x, y)};
            return std::find(s.model.self_pairs().begin(), s.model.self_pairs().end(), pair) !=
                   s.model.self_pairs().end();
          };
          EXPECT_TRUE(checked(a, nb.link) || checked(b, nb.link));
          // The distance is from the point's surface to the link's nearest primitive's surface.
          EXPECT_NEAR(std::max((p - nb.closest).norm() - s.model.link_radius(nb.link) - r, 1e-9), nb.distance, 1e-9);
        }
      }
      neighbours += ws.neighbour_count[static_cast<size_t>(i)];
      // Step 2-1 and eq. (18): dX_i* = delta_i alpha_i, alpha_i a unit vector (or 0).
      const Eigen::Vector3d alpha = ws.alpha.col(i);
      if (i < s.arms.num_points() - 1 && avoid.norm() > 0) {
        EXPECT_LT((alpha - avoid.normalized()).norm(), 1e-12);
      }
      EXPECT_TRUE(alpha.norm() < 1e-12 || std::abs(alpha.norm() - 1.0) < 1e-12);
      EXPECT_LE(ws.dx_star.segment<3>(3 * i).norm(), o.step + 1e-15);
    }
  }
  EXPECT_GT(neighbours, 50);
  EXPECT_GT(self, 0);
}

// Step 1's culling (link boxes, primitive boxes) leaves the neighbours as
// measuring every primitive gives them: on a many-sphere model (issue 29),
// each checked link within the ball listed once, at exactly the distance of
// its nearest sphere, and no other.
TEST(SpatialPlanner, StepOneOnManySpheresListsTheLinksThatEveryPrimitiveGives) {
  std::mt19937 rng(29);
  PandaScene s(table());
  const ArmCollisionModel spheres = test::spheres_along_capsules(s.arms.chain(), s.model, 0.02);
  const World world(spheres, s.shapes);
  PlannerOptions o;
  o.search_radius = 0.2;
  PlannerWorkspace ws(s.arms, world, o);
  const Eigen::Vector3d goal(0.5, 0.2, 0.4);
  int self = 0, beyond = 0;
  for (int trial = 0; trial < 60; ++trial) {
    compute_kinematics(s.arms, test::panda_random_q(rng), ws.now);
    place_primitives(spheres, ws.now, *ws.world.arm);
    const ArmCollisionData& placed = *ws.world.arm;
    for (int i = 0; i < s.arms.num_points(); ++i) {
      plan_point_motion(s.arms, world, goal, o, ws, i);
      const Eigen::Vector3d p = ws.now.points.col(i);
      const double r = ws.point_radius[static_cast<size_t>(i)];
      for (int t = ws.self_begin[static_cast<size_t>(i)]; t < ws.self_begin[static_cast<size_t>(i) + 1]; ++t) {
        const int j = ws.self_links[static_cast<size_t>(t)];
        double nearest = std::numeric_limits<double>::infinity();
        for (int q = spheres.link_begin(j); q < spheres.link_end(j); ++q)
          nearest = std::min(nearest, (p - placed.a.col(q)).norm() - spheres.primitive(q).radius - r);
        int listed = 0;
        for (int n = 0; n < ws.neighbour_count[static_cast<size_t>(i)]; ++n) {
          const Neighbour& nb = ws.neighbour(i, n);
          if (nb.link != j) continue;
          ++listed;
          EXPECT_EQ(nb.distance, std::max(nearest, 1e-9)) << "point " << i << " link " << j;
        }
        EXPECT_EQ(listed, nearest < o.search_radius ? 1 : 0) << "point " << i << " link " << j;
        self += listed;
        beyond += nearest >= o.search_radius;
      }
    }
  }
  EXPECT_GT(self, 20);
  EXPECT_GT(beyond, 20);
}

TEST(SpatialPlanner, AStepAllocatesNothingAndKeepsTheBounds) {
  // The paper's step, and the clearance-grown one (its clearances measured farther).
  // And with the posture level (issue 26) on the second.
  for (const double growth : {1.0, 2.0}) {
  PandaScene s(table());
  PlannerOptions o;
  o.max_joint_step = 0.02;  // binds on some steps
  o.step_growth = growth;
  o.posture_gain = growth > 1 ? 0.1 : 0.0;
  PlannerWorkspace ws(s.arms, s.world, o);
  ws.posture_target = ready();
  ws.posture_target[6] += 1.0;
  Eigen::VectorXd q = ready();
  const Eigen::Vector3d goal(0.5, 0.2, 0.3);
  std::size_t allocations = 0;
  int moved = 0;
  for (int step = 0; step < 150; ++step) {
    const Eigen::VectorXd before = q;
    StepResult r;
    {
      test::AllocationCounter count;
      r = planner_step(s.arms, s.world, goal, o, ws, q);
      allocations += count.count();
    }
    if (r.status != StepStatus::Moved) break;
    ++moved;
    EXPECT_LE((q - before).cwiseAbs().maxCoeff(), o.max_joint_step * (1 + 1e-12));
    for (int k = 0; k < 7; ++k) {
      const JointLimits l = *s.arms.chain().link(k).limits;
      EXPECT_TRUE(q[k] >= l.lower && q[k] <= l.upper);
    }
    EXPECT_GT(r.clearance, 0.0);
  }
  EXPECT_GT(moved, 20);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u) << "step_growth " << growth;
  }
  }
}

TEST(SpatialPlanner, ReachesGoalsAroundATableAndTheCheckAgrees) {
  PandaScene s(table());
  PlannerOptions o;
  for (const Eigen::Vector3d& goal : {Eigen::Vector3d(0.5, 0.2, 0.4), Eigen::Vector3d(0.3, 0.4, 0.3),
                                     Eigen::Vector3d(0.4, -0.1, 0.5)}) {
    const PlanResult r = plan(s.arms, s.world, ready(), goal, o);
    EXPECT_EQ(r.status, PlanStatus::Reached) << goal.transpose() << ": " << to_string(r.status);
    ASSERT_EQ(r.path.size(), static_cast<size_t>(r.steps) + 1);
    EXPECT_EQ(r.path.front(), ready());
    if (r.reached()) {
      EXPECT_LE(end_error(s, r.path.back(), goal), o.goal_tolerance);
      expect_valid_path(s, r.path, o.check_resolution);
    }
  }
}

TEST(SpatialPlanner, EverySuccessPassesTheIndependentCheck) {
  // Random clutter: whatever each planner reports, "reached" must hold up.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  int reached = 0, runs = 0;
  for (int scene = 0; scene < 6; ++scene) {
    std::vector<Shape> shapes{Shape::plane({0, 0, 1}, 0.0)};
    for (int k = 0; k < 5; ++k)
      shapes.push_back(Shape::sphere({0.45 + 0.2 * u(rng), 0.3 * u(rng), 0.4 + 0.2 * u(rng)}, 0.04 + 0.03 * u(rng)));
    PandaScene s(shapes);
    KinematicsData d(s.arms);
    ArmCollisionData work(s.model);
    compute_positions(s.arms, ready(), d);
    if (!(arm_clearance_3d(s.model, s.shapes, d, work).distance > 0.01)) continue;
    const Eigen::Vector3d goal(0.45 + 0.15 * u(rng), 0.3 * u(rng), 0.25 + 0.1 * u(rng));
    bool goal_free = true;
    for (int k = 0; k < s.shapes.size(); ++k) goal_free = goal_free && point_proximity(s.shapes[k], goal).distance > 0.06;
    if (!goal_free) continue;
    HybridOptions h;
    // No deadline: counts end every phase, not the clock
    h.global.max_iterations = 200000;
    h.seed = static_cast<unsigned>(scene + 1);
    const PlanResult local = plan(s.arms, s.world, ready(), goal, h.local);
    const PlanResult ns = plan_null_space(s.arms, s.world, ready(), goal, null_space_options(h.local));
    const HybridResult hy = plan_hybrid(s.arms, s.world, ready(), goal, h);
    for (const PlanResult* r : {&local, &ns, &hy.plan}) {
      ++runs;
      if (!r->reached()) continue;
      ++reached;
      EXPECT_LE(end_error(s, r->path.back(), goal), h.local.goal_tolerance * (1 + 1e-9));
      expect_valid_path(s, r->path, h.local.check_resolution);
    }
  }
  EXPECT_GE(runs, 9);
  EXPECT_GT(reached, 0);
}

TEST(SpatialPlanner, HybridGoesAroundAWallTheLocalPlannerCannot) {
  // A wall between the ready pose and a goal low behind it: the local planner
  // alone is stuck in front of it; the hybrid reaches through OMPL.
  PandaScene s({Shape::plane({0, 0, 1}, 0.0), Shape::box({0.4, 0.0, 0.15}, {0.04, 0.6, 0.3})});
  const Eigen::Vector3d goal(0.6, 0.0, 0.1);
  EXPECT_FALSE(plan(s.arms, s.world, ready(), goal).reached());
  HybridOptions h;
  // No deadline: seeded counts end the phases
  h.global.max_iterations = 200000;
  const HybridResult r = plan_hybrid(s.arms, s.world, ready(), goal, h);
  ASSERT_TRUE(r.plan.reached()) << to_string(r.status);
  EXPECT_EQ(r.status, HybridStatus::ReachedGlobal);
  EXPECT_TRUE(r.used_global);
  EXPECT_LE(end_error(s, r.plan.path.back(), goal), h.local.goal_tolerance);
  expect_valid_path(s, r.plan.path, h.local.check_resolution);
}

// issue 26 item 6: the posture level (PlannerOptions::posture_gain) acts in
// the points' null space: a step's dX of eq. (14) is the one without it, to
// rounding, and the difference of the joint steps moves no point (J d = 0)
// and goes toward the start. Over a plan of the end-point alone (a position
// task: 4 of the Panda's 7 joints left free), the joints end nearer the
// start in that null space, the task reached as before.
TEST(SpatialPlanner, ThePostureLevelPullsTowardTheStartInTheNullSpaceOnly) {
  const VirtualArms arms(test::panda_chain(), {}, Task::spatial_xyz());
  const ArmCollisionModel model(arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}});
  const Shapes shapes({Shape::plane({0, 0, 1}, 0.0)});
  const World world(model, shapes);
  const Eigen::Vector3d goal(0.4, 0.35, 0.35);
  PlannerOptions off, on;
  on.posture_gain = 0.1;
  // One step from a configuration away from the target.
  Eigen::VectorXd q = ready();
  q[2] += 0.4;
  q[6] -= 0.5;
  PlannerWorkspace ws0(arms, world, off), ws1(arms, world, on);
  ws0.posture_target = ws1.posture_target = ready();
  Eigen::VectorXd q0 = q, q1 = q;
  ASSERT_EQ(planner_step(arms, world, goal, off, ws0, q0).status, StepStatus::Moved);
  ASSERT_EQ(planner_step(arms, world, goal, on, ws1, q1).status, StepStatus::Moved);
  EXPECT_LE((ws1.dx - ws0.dx).norm(), 1e-10 * (1 + ws0.dx.norm()));
  const Eigen::VectorXd d = q1 - q0;
  EXPECT_GT(d.norm(), 1e-3);
  EXPECT_LE((ws1.now.jacobian * d).norm(), 1e-9);
  EXPECT_GT(d.dot(ready() - q), 0.0);
  EXPECT_LT(std::abs(q1[6] - ready()[6]), std::abs(q0[6] - ready()[6]));  // the flange roll moves no point
  // A whole plan from a start whose null-space joints are off the nearest.
  const PlanResult a = plan(arms, world, ready(), goal, off), b = plan(arms, world, ready(), goal, on);
  ASSERT_TRUE(a.reached());
  ASSERT_TRUE(b.reached());
  EXPECT_LE(b.end_error, on.goal_tolerance);
  // The null-space part of q_end - start: N = I - J+ J at the end.
  auto null_offset = [&](const Eigen::VectorXd& qe) {
    KinematicsData kd(arms);
    compute_kinematics(arms, qe, kd);
    const Eigen::MatrixXd pinv = kd.jacobian.completeOrthogonalDecomposition().pseudoInverse();
    const Eigen::MatrixXd n = Eigen::MatrixXd::Identity(7, 7) - pinv * kd.jacobian;
    return (n * (qe - ready())).norm();
  };
  EXPECT_LT(null_offset(b.path.back()), 0.5 * null_offset(a.path.back()))
      << null_offset(b.path.back()) << " " << null_offset(a.path.back());
}

// PlannerOptions::posture_step caps the posture level's u per joint.
TEST(SpatialPlanner, PostureStepCapsThePostureLevelPerJoint) {
  const VirtualArms arms(test::panda_chain(), {}, Task::spatial_xyz());
  const ArmCollisionModel model(arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}});
  const Shapes shapes({Shape::plane({0, 0, 1}, 0.0)});
  const World world(model, shapes);
  const Eigen::Vector3d goal(0.4, 0.35, 0.35);
  for (const double cap : {0.05, 0.01}) {
    PlannerOptions o;
    o.posture_gain = 1.0;
    o.posture_step = cap;
    Eigen::VectorXd q = ready();
    q[6] -= 0.5;  // u of joint 7 would be 0.5 uncapped
    PlannerWorkspace ws(arms, world, o);
    ws.posture_target = ready();
    ASSERT_EQ(planner_step(arms, world, goal, o, ws, q).status, StepStatus::Moved);
    EXPECT_DOUBLE_EQ(ws.posture_u.cwiseAbs().maxCoeff(), cap);
  }
}

TEST(SpatialPlanner, GlobalPlannerAndGoalConfigurationsWorkInSpace) {
  PandaScene s(table());
  const Eigen::Vector3d goal(0.3, 0.4, 0.3);
  GoalConfigurationOptions go;
  const GoalConfigurations g = goal_configurations(s.arms, s.world, ready(), goal, go);
  ASSERT_FALSE(g.configurations.empty());
  KinematicsData d(s.arms);
  ArmCollisionData work(s.model);
  for (const Eigen::VectorXd& q : g.configurations) {
    EXPECT_LE(end_error(s, q, goal), go.tolerance);
    compute_positions(s.arms, q, d);
    EXPECT_GT(arm_clearance_3d(s.model, s.shapes, d, work).distance, go.min_clearance);
  }
  GlobalPlannerOptions o;
  // No deadline: a count bounds the search
  o.max_iterations = 200000;
  const GlobalPlanResult r = plan_global(s.arms, s.world, ready(), g.configurations, o);
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  EXPECT_EQ(r.path.front(), ready());
  expect_valid_path(s, r.path, o.check.resolution);
}

TEST(SpatialPlanner, TheTimeLimitEndsEveryPlanner) {
  PandaScene s({Shape::plane({0, 0, 1}, 0.0), Shape::box({0.45, 0.0, 0.3}, {0.04, 0.6, 0.6})});
  const Eigen::Vector3d goal(0.62, 0.0, 0.25);
  HybridOptions h;
  const auto t0 = std::chrono::steady_clock::now();
  const HybridResult r = plan_hybrid(s.arms, s.world, ready(), goal, h, Deadline::in(0.05));
  const PlanResult l = plan(s.arms, s.world, ready(), goal, h.local, Deadline::in(0.05));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // Two runs of 50 ms each, with room for a loaded machine (the bound is the
  // limits plus the last clearance computations, not a speed claim).
  EXPECT_LT(seconds, 1.0);
  if (!r.plan.reached()) {
    EXPECT_NE(r.status, HybridStatus::ReachedGlobal);
  }
  EXPECT_NE(l.status, PlanStatus::Reached);
}

TEST(SpatialPlanner, ArmsThatDoNotFitTheWorldAreRefused) {
  PandaScene s(table());
  const VirtualArms planar(test::paper_arm(), test::paper_points(), Task::planar_xy());
  EXPECT_THROW(PlannerWorkspace(planar, s.world, PlannerOptions{}), InputError);
  const Obstacles none;
  EXPECT_THROW(PlannerWorkspace(s.arms, planar_world(none, PlannerOptions{}), PlannerOptions{}), InputError);
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// With `solver.limits: hard` the step of eq. (11), (13) holds the joint limits
// itself: starting at random configurations on or near the limits, every
// solver step lies within the bounds (before any clamping) and every q within
// the limits; with `off` the same steps leave them (else this proves nothing).
TEST(SpatialPlanner, HardLimitsHoldInsideEveryStep) {
  PandaScene s({Shape::plane({0, 0, 1}, -0.5)});
  std::mt19937 rng(17);
  int outside_off = 0, saturated = 0;
  for (LimitMode mode : {LimitMode::Hard, LimitMode::Off}) {
    PlannerOptions o;
    o.solver.limits = mode;
    PlannerWorkspace ws(s.arms, s.world, o);
    std::mt19937 r2(5);
    for (int trial = 0; trial < 20; ++trial) {
      Eigen::VectorXd q = test::panda_random_q(r2);
      for (int k = 0; k < 7; k += 2) q[k] = r2() % 2 ? s.arms.chain().link(k).limits->upper : s.arms.chain().link(k).limits->lower;
      std::uniform_real_distribution<double> u(-0.6, 0.6);
      const Eigen::Vector3d goal(u(r2), u(r2), 0.3 + 0.5 * std::abs(u(r2)));
      for (int step = 0; step < 40; ++step) {
        const Eigen::VectorXd before = q;
        const StepResult r = planner_step(s.arms, s.world, goal, o, ws, q);
        if (r.status != StepStatus::Moved) break;
        StepBounds b;
        step_bounds(s.arms.chain(), before, std::numeric_limits<double>::infinity(), b);
        const bool inside = (ws.dq.array() >= b.lower.array()).all() && (ws.dq.array() <= b.upper.array()).all();
        if (mode == LimitMode::Hard) {
          EXPECT_TRUE(inside) << "trial " << trial << " step " << step;
          saturated += ws.solver.saturated().cwiseAbs().sum() > 0;
        } else {
          outside_off += !inside;
        }
        for (int k = 0; k < 7; ++k) {
          EXPECT_GE(q[k], s.arms.chain().link(k).limits->lower);
          EXPECT_LE(q[k], s.arms.chain().link(k).limits->upper);
        }
      }
    }
  }
  EXPECT_GT(outside_off, 0);
  EXPECT_GT(saturated, 0);
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// The distance of links i and j (0-based) at q, their primitives' surfaces.
double pair_distance(const VirtualArms& arms, const ArmCollisionModel& model, const Eigen::VectorXd& q, int i,
                     int j) {
  KinematicsData d(arms);
  ArmCollisionData work(model);
  compute_positions(arms, q, d);
  place_primitives(model, d, work);
  double best = std::numeric_limits<double>::infinity();
  for (int p = model.link_begin(i); p < model.link_end(i); ++p)
    for (int r = model.link_begin(j); r < model.link_end(j); ++r)
      best = std::min(best, segment_segment_3d(work.a.col(p), work.b.col(p), work.a.col(r), work.b.col(r)).distance -
                                model.primitive(p).radius - model.primitive(r).radius);
  return best;
}

// Issue 26, item 5: with 4 cm on link 7 too, the Panda's links 4 and 7 start
// 8 mm apart, below the 1 cm margin (the MotionBenchMaker starts had one
// such pair). The pair may not come closer, but the rest of the arm moves:
// the plan gets on toward the goal (it stopped at step 0 with `collision`).
TEST(SpatialPlanner, APairBelowTheMarginAtTheStartDoesNotStopTheRestOfTheArm) {
  PandaScene s(table());
  const ArmCollisionModel thick(s.arms.chain(), {0.04}, {{2, 4}});
  const World world(thick, s.shapes);
  const double start_gap = pair_distance(s.arms, thick, ready(), 3, 6);
  PlannerOptions o;
  ASSERT_GT(start_gap, 0.0);
  ASSERT_LT(start_gap, o.margin);
  const Eigen::Vector3d goal(0.5, 0.2, 0.4);
  const PlanResult r = plan(s.arms, world, ready(), goal, o);
  EXPECT_NE(r.status, PlanStatus::StepBlocked) << to_string(r.status);
  EXPECT_GT(r.steps, 10) << to_string(r.status);
  KinematicsData d(s.arms);
  compute_positions(s.arms, ready(), d);
  const double start_error = (d.points.col(s.arms.num_points() - 1) - goal).norm();
  EXPECT_LT(r.end_error, 0.5 * start_error) << to_string(r.status);
  // The pair never came closer than it started (but for rounding).
  for (const Eigen::VectorXd& q : r.path) EXPECT_GE(pair_distance(s.arms, thick, q, 3, 6), start_gap - 1e-9);
  EXPECT_GT(r.min_clearance, 0.0);
  if (r.reached()) {
    EXPECT_LE(r.end_error, o.goal_tolerance);
  }
}

TEST(SpatialPlanner, AStepBesideAPairWithinTheMarginAllocatesNothing) {
  PandaScene s(table());
  const ArmCollisionModel thick(s.arms.chain(), {0.04}, {{2, 4}});
  const World world(thick, s.shapes);
  PlannerOptions o;
  PlannerWorkspace ws(s.arms, world, o);
  Eigen::VectorXd q = ready();
  std::size_t allocations = 0;
  int moved = 0;
  for (int step = 0; step < 60; ++step) {
    StepResult r;
    {
      test::AllocationCounter count;
      r = planner_step(s.arms, world, Eigen::Vector3d(0.5, 0.2, 0.4), o, ws, q);
      allocations += count.count();
    }
    if (r.status != StepStatus::Moved) break;
    ++moved;
  }
  EXPECT_GT(moved, 10);
  if (test::allocation_counting_available()) {
    EXPECT_EQ(allocations, 0u);
  }
}

}  // namespace
}  // namespace varm
