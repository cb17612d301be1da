// The local planners serve every goal kind (issue 27): Steps 1-5 and the
// null-space baseline toward joint configurations (every virtual point toward
// its own position at the goal configuration, the posture a level below, a
// final joint-space step) and poses (the tip's rotation rows added to the
// task), and toward the nearest of several targets. The tip's rotation rows
// are its angular Jacobian (finite differences); the errors at the end are
// goal_error's (its own forward kinematics); every success passes the final
// path check, and on the URDF Panda the independent robot check
// (tests/support/robot_check.hpp). A point goal given as a Goal plans the
// paper's path, to the bit.

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/alloc_counter.hpp"
#include "support/panda_table.hpp"
#include "support/robot_check.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace goal_planning_test {  // named: the unity build puts other tests' helpers beside these
namespace {

const Eigen::VectorXd& ready() {
  static const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  return q;
}

// The Panda-like arm of test_planner_spatial.cpp: capsules, links 2 and 4 ignored.
struct PandaScene {
  VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  ArmCollisionModel model{arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}}};
  Shapes shapes;
  World world{model, shapes};
  explicit PandaScene(std::vector<Shape> s = {}) : shapes(std::move(s)) {}
};

// The ground, a table in front (top at z = 0.2) and a box on it.
std::vector<Shape> table_scene() {
  return {Shape::plane({0, 0, 1}, 0.0), Shape::box({0.55, 0.0, 0.1}, {0.3, 0.6, 0.2}),
          Shape::box({0.55, -0.2, 0.25}, {0.08, 0.08, 0.1})};
}

Eigen::VectorXd q_of(std::initializer_list<double> v) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) q[i++] = x;
  return q;
}

// Goal configurations over the table, in free space around it.
std::vector<Eigen::VectorXd> joint_goals() {
  return {q_of({0.5, -0.3, 0.2, -2.0, 0.3, 1.9, 0.3}), q_of({-0.6, -0.5, -0.3, -2.5, -0.4, 2.2, 1.5}),
          q_of({0.3, 0.1, -0.2, -1.8, 0.2, 2.0, -0.4}), q_of({-0.2, -0.9, 0.4, -2.7, 0.6, 1.4, 2.0})};
}

Eigen::Isometry3d tip_at(const VirtualArms& arms, const Eigen::VectorXd& q) {
  KinematicsData d(arms);
  compute_positions(arms, q, d);
  return d.tip;
}

// The independent judge of a success: every waypoint within the limits, and
// check_path of path_check.hpp (not the World's) on the model and shapes.
void expect_clear_path(const PandaScene& s, const PlanResult& r) {
  ASSERT_FALSE(r.path.empty());
  for (const Eigen::VectorXd& q : r.path)
    for (int k = 0; k < 7; ++k) {
      const JointLimits l = *s.arms.chain().link(k).limits;
      ASSERT_TRUE(q[k] >= l.lower && q[k] <= l.upper) << "joint " << k + 1;
    }
  PathCheckOptions o;
  o.resolution = 0.002;
  EXPECT_TRUE(check_path(s.arms, s.model, s.shapes, r.path, o).collision_free);
}

TEST(TipRotationRows, AreTheTipsAngularJacobianByFiniteDifferences) {
  std::mt19937 rng(3);
  const VirtualArms spatial(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const VirtualArms planar(test::paper_arm(), test::paper_points(), Task::planar_xy());
  for (const VirtualArms* arms : {&spatial, &planar}) {
    const bool is_planar = arms == &planar;
    const int m = arms->dof(), rows = is_planar ? 1 : 3;
    KinematicsData d(*arms), dh(*arms);
    Eigen::MatrixXd jr(rows, m);
    for (int trial = 0; trial < 20; ++trial) {
      const Eigen::VectorXd q = is_planar ? test::random_q(rng, m, 1.2) : test::panda_random_q(rng);
      compute_positions(*arms, q, d);
      tip_rotation_jacobian(*arms, d, jr);
      const double h = 1e-6;
      for (int k = 0; k < m; ++k) {
        Eigen::VectorXd qh = q;
        qh[k] += h;
        compute_positions(*arms, qh, dh);
        // The rotation from the tip at q to the tip at q + h e_k, per h.
        const Eigen::Vector3d w = tip_rotation_error(d, dh.tip.linear(), is_planar) / h;
        if (is_planar)
          EXPECT_NEAR(jr(0, k), w.z(), 1e-6) << "joint " << k + 1;
        else
          EXPECT_LT((jr.col(k) - w).norm(), 1e-6) << "joint " << k + 1;
      }
    }
  }
  // The error: the rotation vector that turns the tip onto the goal.
  KinematicsData d(spatial);
  compute_positions(spatial, ready(), d);
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, -1).normalized();
  const Eigen::Matrix3d goal = Eigen::AngleAxisd(0.3, axis).toRotationMatrix() * d.tip.linear();
  EXPECT_LT((tip_rotation_error(d, goal, false) - 0.3 * axis).norm(), 1e-12);
}

TEST(GoalPlanning, JointGoalsAreReachedInFreeSpaceAndAroundATable) {
  for (const bool table : {false, true}) {
    PandaScene s(table ? table_scene() : std::vector<Shape>{});
    int reached = 0;
    for (const Eigen::VectorXd& qg : joint_goals()) {
      SCOPED_TRACE(std::string(table ? "table " : "free ") + std::to_string(reached));
      const Goal goal = Goal::joints(qg, 1e-3);
      const PlanResult r = plan(s.arms, s.world, ready(), goal);
      ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status) << " after " << r.steps << " steps, joint error "
                                               << r.joint_error;
      ++reached;
      EXPECT_EQ(r.goal_index, 0);
      // The errors are goal_error's at the last waypoint.
      const GoalError e = goal_error(s.arms, goal[0], r.path.back(), 0.005);
      EXPECT_TRUE(e.met);
      EXPECT_LE(r.joint_error, 1e-3);
      EXPECT_DOUBLE_EQ(r.joint_error, e.joint_error);
      EXPECT_DOUBLE_EQ(r.end_error, e.end_error);
      EXPECT_DOUBLE_EQ(r.orientation_error, e.orientation_error);
      EXPECT_LT(r.steps, 400);
      expect_clear_path(s, r);
      // The null-space baseline too.
      const PlanResult n = plan_null_space(s.arms, s.world, ready(), goal);
      if (n.status == PlanStatus::Reached) {
        EXPECT_LE(n.joint_error, 1e-3);
        EXPECT_TRUE(goal_error(s.arms, goal[0], n.path.back(), 0.005).met);
        expect_clear_path(s, n);
      }
    }
  }
}

TEST(GoalPlanning, PoseGoalsAreMetWithinAMillimetreAndACentiradian) {
  for (const bool table : {false, true}) {
    PandaScene s(table ? table_scene() : std::vector<Shape>{});
    for (const Eigen::VectorXd& qg : joint_goals()) {
      // A pose the arm can take clear of the shapes: the tip at a joint goal.
      const Eigen::Isometry3d pose = tip_at(s.arms, qg);
      const Goal goal = Goal::pose(pose.translation(), pose.linear());
      SCOPED_TRACE(std::string(table ? "table " : "free ") + std::to_string(pose.translation().x()));
      for (const bool null_space : {false, true}) {
        const PlanResult r = null_space ? plan_null_space(s.arms, s.world, ready(), goal)
                                        : plan(s.arms, s.world, ready(), goal);
        if (null_space && r.status != PlanStatus::Reached) continue;  // the baseline may fail; never falsely
        ASSERT_EQ(r.status, PlanStatus::Reached)
            << to_string(r.status) << " after " << r.steps << " steps, errors " << r.end_error << " m, "
            << r.orientation_error << " rad";
        const GoalError e = goal_error(s.arms, goal[0], r.path.back(), 0.005);
        EXPECT_TRUE(e.met);
        EXPECT_LE(e.end_error, 1e-3);
        EXPECT_LE(e.orientation_error, 0.01);
        EXPECT_DOUBLE_EQ(r.end_error, e.end_error);
        EXPECT_DOUBLE_EQ(r.orientation_error, e.orientation_error);
        EXPECT_TRUE(std::isnan(r.joint_error));
        expect_clear_path(s, r);
      }
    }
  }
}

TEST(GoalPlanning, SeveralTargetsGoToTheNearestAndNameIt) {
  PandaScene s(table_scene());
  const std::vector<Eigen::VectorXd> qs = joint_goals();
  // Listed far first: the ready pose moved a little is the nearest.
  Eigen::VectorXd near = ready();
  near[0] += 0.2;
  near[3] += 0.2;
  const Goal goal({Goal::joints(qs[1])[0], Goal::joints(near)[0], Goal::joints(qs[3])[0]});
  {
    const PlanResult r = plan(s.arms, s.world, ready(), goal);
    ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status);
    EXPECT_EQ(r.goal_index, 1);
    EXPECT_LE((r.path.back() - near).cwiseAbs().maxCoeff(), 1e-3);
    expect_clear_path(s, r);
  }
  // The null-space baseline on the curled planar arm (on the Panda its push
  // away from the wrist's own links drives joint 2 into its limit): the end
  // of the paper's plan and, nearer, half way, listed far first.
  {
    io::Scenario sc = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/self_collision.yaml");
    const Obstacles obstacles = sc.obstacles;
    const PlannerOptions o = sc.planner.local;
    const PlanResult paper = plan(sc.arms, obstacles, sc.start, sc.goal, o);
    ASSERT_EQ(paper.status, PlanStatus::Reached);
    const Eigen::VectorXd half = paper.path[paper.path.size() / 2];
    const Goal two({Goal::joints(paper.path.back())[0], Goal::joints(half)[0]});
    const PlanResult r = plan_null_space(sc.arms, planar_world(obstacles, o), sc.start, two, null_space_options(o));
    ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status);
    EXPECT_EQ(r.goal_index, 1);
    EXPECT_LE(r.joint_error, 1e-3);
    EXPECT_LE((r.path.back() - half).cwiseAbs().maxCoeff(), 1e-3);
    EXPECT_TRUE(r.check.collision_free);
  }
  // A pose and a point: the point, nearer, is reached and named.
  const Eigen::Isometry3d far = tip_at(s.arms, qs[1]);
  const Eigen::Vector3d point = tip_at(s.arms, ready()).translation() + Eigen::Vector3d(0.0, 0.05, 0.03);
  const Goal mixed({Goal::pose(far.translation(), far.linear())[0], Goal::point(point)[0]});
  const PlanResult r = plan(s.arms, s.world, ready(), mixed);
  ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status);
  EXPECT_EQ(r.goal_index, 1);
  EXPECT_LE(r.end_error, 0.005);
}

TEST(GoalPlanning, APointGoalAsAGoalPlansThePapersPathToTheBit) {
  for (const char* name : {"fig6a", "fig6b", "wall_gap", "self_collision", "concave", "arm10", "deadlock"}) {
    SCOPED_TRACE(name);
    io::Scenario sc = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const Obstacles obstacles = sc.obstacles;
    const PlannerOptions o = sc.planner.local;
    const World world = planar_world(obstacles, o);
    const PlanResult paper = plan(sc.arms, obstacles, sc.start, sc.goal, o);
    const Eigen::Vector3d g = planar_goal(sc.goal);
    // One target, and the same among farther ones (listed first): the nearest is planned.
    const Goal one = Goal::point(g);
    const Eigen::Vector3d tip = tip_at(sc.arms, sc.start).translation();
    const Goal several({Goal::point(g + 2.0 * (g - Eigen::Vector3d(tip.x(), tip.y(), 0.0)))[0], one[0]});
    for (const Goal* goal : {&one, &several}) {
      const PlanResult r = plan(sc.arms, world, sc.start, *goal, o);
      EXPECT_EQ(r.status, paper.status);
      EXPECT_EQ(r.steps, paper.steps);
      EXPECT_EQ(r.goal_index, goal == &one ? 0 : 1);
      EXPECT_EQ(r.end_error, paper.end_error);
      ASSERT_EQ(r.path.size(), paper.path.size());
      for (size_t i = 0; i < r.path.size(); ++i)
        ASSERT_EQ(r.path[i], paper.path[i]) << "waypoint " << i;  // bit for bit
      const PlanResult n = plan_null_space(sc.arms, world, sc.start, *goal, null_space_options(o));
      const PlanResult np = plan_null_space(sc.arms, obstacles, sc.start, sc.goal, null_space_options(o));
      EXPECT_EQ(n.status, np.status);
      ASSERT_EQ(n.path.size(), np.path.size());
      for (size_t i = 0; i < n.path.size(); ++i) ASSERT_EQ(n.path[i], np.path[i]) << "null space, waypoint " << i;
    }
  }
}

TEST(GoalPlanning, PlanarPoseAndJointGoals) {
  // The paper's arm: joint goals at configurations known to be clear (half
  // way along the paper's plan in Fig. 6a and 6b, the end of the curled arm's),
  // and the tip's pose there.
  for (const auto& [name, fraction] : std::vector<std::pair<const char*, double>>{
           {"fig6a", 0.5}, {"fig6b", 0.5}, {"self_collision", 1.0}}) {
    io::Scenario sc = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    const Obstacles obstacles = sc.obstacles;
    const PlannerOptions o = sc.planner.local;
    const World world = planar_world(obstacles, o);
    const PlanResult paper = plan(sc.arms, obstacles, sc.start, sc.goal, o);
    ASSERT_EQ(paper.status, PlanStatus::Reached);
    const Eigen::VectorXd qg = paper.path[static_cast<size_t>(fraction * static_cast<double>(paper.path.size() - 1))];
    const Eigen::Isometry3d tip = tip_at(sc.arms, qg);
    for (const Goal& goal : {Goal::joints(qg), Goal::pose(tip.translation(), tip.linear())}) {
      SCOPED_TRACE(std::string(name) + " " + to_string(goal[0].kind));
      const PlanResult r = plan(sc.arms, world, sc.start, goal, o);
      ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status) << " " << r.end_error << " "
                                               << r.orientation_error;
      const GoalError e = goal_error(sc.arms, goal[0], r.path.back(), o.goal_tolerance);
      EXPECT_TRUE(e.met);
      EXPECT_EQ(r.end_error, e.end_error);
      EXPECT_TRUE(r.check.collision_free);
      EXPECT_GT(r.min_clearance, 0.0);
    }
  }
}

TEST(GoalPlanning, AStepAllocatesNothingForJointAndPoseGoals) {
  PandaScene s(table_scene());
  const Eigen::Isometry3d pose = tip_at(s.arms, joint_goals()[0]);
  const Goal joints = Goal::joints(joint_goals()[1]);
  const Goal posed = Goal::pose(pose.translation(), pose.linear());
  for (const Goal* goal : {&joints, &posed}) {
    PlannerOptions o;
    PlannerWorkspace ws(s.arms, s.world, o);
    ws.set_goal(s.arms, (*goal)[0]);
    Eigen::VectorXd q = ready();
    std::size_t allocations = 0;
    int moved = 0;
    bool met = false;
    for (int step = 0; step < 400; ++step) {
      StepResult r;
      {
        test::AllocationCounter count;
        r = planner_step(s.arms, s.world, (*goal)[0], o, ws, q);
        allocations += count.count();
      }
      if (r.status != StepStatus::Moved) {
        met = r.status == StepStatus::AtGoal;
        break;
      }
      ++moved;
    }
    EXPECT_TRUE(met) << to_string((*goal)[0].kind);
    EXPECT_GT(moved, 10);
    if (test::allocation_counting_available()) {
      EXPECT_EQ(allocations, 0u) << to_string((*goal)[0].kind);
    }
  }
}

TEST(GoalPlanning, AJointGoalOutOfTheLimitsOrOfTheWrongSizeIsRefusedNamingGoal) {
  PandaScene s;
  Eigen::VectorXd beyond = ready();
  beyond[3] = 0.5;  // joint 4's upper limit is -0.0698
  for (const Goal& goal : {Goal::joints(beyond), Goal::joints(Eigen::VectorXd::Zero(6))}) {
    for (const bool null_space : {false, true}) {
      try {
        if (null_space)
          plan_null_space(s.arms, s.world, ready(), goal);
        else
          plan(s.arms, s.world, ready(), goal);
        ADD_FAILURE() << "no InputError";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
      }
    }
  }
  // ... while a valid joint goal is planned.
  EXPECT_EQ(plan(s.arms, s.world, ready(), Goal::joints(joint_goals()[2])).status, PlanStatus::Reached);
}

std::string file_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GoalPlanning, OnTheUrdfPandaJointAndPoseGoalsAreClearForTheWholeRobot) {
  const std::string source = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_table_box.yaml";
  const std::string text = file_text(source);
  const io::Scenario sc = io::read_scenario(io::parse_document(text, source), source);
  const io::SpatialScene scene = io::read_spatial_scene(sc);
  const World world(scene.model, scene.shapes);
  PlannerOptions o = sc.planner.local;
  test::RobotCheck check(file_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf"), "panda_hand_tcp",
                         YAML::Load(text)["obstacles"]);
  // Beside the box over the table, and to the other side of it.
  // Over the table beside the box, and on its other side.
  const std::vector<Eigen::VectorXd> goals = {q_of({0.4, -0.2, 0.1, -2.0, 0.0, 1.9, 0.9}),
                                              q_of({-0.4, 0.0, -0.1, -2.1, 0.1, 2.1, 0.5})};
  int reached = 0;
  for (const Eigen::VectorXd& qg : goals) {
    const Eigen::Isometry3d tip = tip_at(sc.arms, qg);
    for (const Goal& goal : {Goal::joints(qg), Goal::pose(tip.translation(), tip.linear())}) {
      SCOPED_TRACE(to_string(goal[0].kind) + " " + std::to_string(qg[0]));
      ASSERT_GT(check.path_distance({qg}), 0.0) << "the goal itself";
      const PlanResult r = plan(sc.arms, world, sc.start, goal, o);
      ASSERT_EQ(r.status, PlanStatus::Reached) << to_string(r.status) << " " << r.end_error << " "
                                               << r.orientation_error << " " << r.joint_error;
      ++reached;
      const GoalError e = goal_error(sc.arms, goal[0], r.path.back(), o.goal_tolerance);
      EXPECT_TRUE(e.met);
      if (goal[0].kind == GoalKind::Pose) {
        EXPECT_LE(e.end_error, 1e-3);
        EXPECT_LE(e.orientation_error, 0.01);
      }
      EXPECT_GT(check.path_distance(r.path, 2e-3), 0.0);
      // The null-space baseline: a success is as clear.
      const PlanResult n = plan_null_space(sc.arms, world, sc.start, goal, null_space_options(o));
      if (n.status == PlanStatus::Reached) {
        EXPECT_TRUE(goal_error(sc.arms, goal[0], n.path.back(), o.goal_tolerance).met);
        EXPECT_GT(check.path_distance(n.path, 2e-3), 0.0);
      }
    }
  }
  EXPECT_EQ(reached, 4);
}

}  // namespace
}  // namespace goal_planning_test
}  // namespace varm

namespace varm {
namespace {

TEST(GoalPlanning, AJointGoalInCollisionIsRefusedByEveryPlannerNamingGoal) {
  test::PandaAmong s(test::kTableAndBox);
  // The ready pose with joint 2 leaned forward until the hand meets the table
  // or the box, by the independent check (urdfdom + FCL).
  Eigen::VectorXd q = s.scenario.start;
  while (q[1] < 1.7 && s.check.distance(q) > -0.01) q[1] += 0.05;
  ASSERT_LT(s.check.distance(q), 0.0) << q.transpose();
  for (const Goal& goal : {Goal::joints(q), Goal({Goal::joints(s.scenario.start + Eigen::VectorXd::Constant(7, 0.01))[0],
                                                  Goal::joints(q)[0]})}) {
    const std::string field = goal.size() == 1 ? "goal" : "goals[2]";
    auto refused = [&](auto&& run) {
      try {
        run();
      } catch (const InputError& e) {
        return std::string(e.what()).rfind(field + ": ", 0) == 0 &&
               std::string(e.what()).find("collision") != std::string::npos;
      }
      return false;
    };
    EXPECT_TRUE(refused([&] { plan(s.scenario.arms, s.world, s.scenario.start, goal); })) << field;
    EXPECT_TRUE(refused([&] { plan_null_space(s.scenario.arms, s.world, s.scenario.start, goal); })) << field;
    HybridOptions h;
    for (const bool local_first : {true, false}) {
      h.local_first = local_first;
      EXPECT_TRUE(refused([&] { plan_hybrid(s.scenario.arms, s.world, s.scenario.start, goal, h); })) << field;
    }
  }
}

}  // namespace
}  // namespace varm
