// `varm plan` end to end with a pose goal, a joint goal and a MoveIt problem,
// with every planner: the exit code agrees with "reached"; a reached plan's
// JSON says goal_met with errors within the target's tolerances; and, by an
// independent check (tests/support/robot_check.hpp: urdfdom's joint tree, the
// URDF's collision shapes in FCL, the scenario's obstacles read with
// yaml-cpp), the path is clear of every obstacle and its last waypoint meets
// the goal.

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include "support/robot_check.hpp"
#include "support/run_cli.hpp"
#include "varm/io/read/moveit.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm {
namespace {

const std::string kRoot = VARM_SOURCE_DIR;
const char* const kPlanners[] = {"local", "null_space", "hybrid", "global"};

Eigen::VectorXd vec(const nlohmann::json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

Eigen::VectorXd vec(const YAML::Node& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].as<double>();
  return v;
}

// What the independent check needs of a scenario: the obstacles, the joints
// outside the chain, and the target.
struct Expected {
  YAML::Node obstacles;
  std::map<std::string, double> joint_values;
  enum { Pose, Joints } kind = Joints;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  double position_tolerance = 0.001, orientation_tolerance = 0.01;
  Eigen::VectorXd joints;
  double joint_tolerance = 0.001;
};

// The scenario's own text, read by yaml-cpp alone (a document of varm's format).
Expected expected_of(const YAML::Node& doc) {
  Expected e;
  e.obstacles = doc["obstacles"];
  if (doc["arm"]["joint_values"])
    for (const auto& kv : doc["arm"]["joint_values"]) e.joint_values[kv.first.as<std::string>()] = kv.second.as<double>();
  const YAML::Node g = doc["goal"];
  if (g["joints"]) {
    e.kind = Expected::Joints;
    e.joints = vec(g["joints"]);
    if (g["tolerance"]) e.joint_tolerance = g["tolerance"].as<double>();
  } else {
    e.kind = Expected::Pose;
    e.position = vec(g["position"]);
    const Eigen::VectorXd rpy = vec(g["rpy"]);  // URDF: Rz(y) Ry(p) Rx(r)
    e.orientation = (Eigen::AngleAxisd(rpy[2], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(rpy[1], Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(rpy[0], Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    if (g["position_tolerance"]) e.position_tolerance = g["position_tolerance"].as<double>();
    if (g["orientation_tolerance"]) e.orientation_tolerance = g["orientation_tolerance"].as<double>();
  }
  return e;
}

// Runs every planner on `scenario` and checks each reached plan; `reached` counts them.
void check_every_planner(const std::string& scenario, const Expected& e, int& reached) {
  const std::string urdf = test::read_text(kRoot + "/robots/panda.urdf");
  test::RobotCheck check(urdf, "panda_hand_tcp", e.obstacles, e.joint_values);
  reached = 0;
  for (const char* planner : kPlanners) {
    SCOPED_TRACE(scenario + " --planner " + planner);
    const std::string json = test::temp_dir() + "/plan.json";
    // The time limit bounds OMPL's phases; the local planners end by their step counts.
    const test::CliRun r =
        test::run_varm({"plan", scenario, "--planner", planner, "--time-limit", "10", "--json", json});
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.exit_code << ": " << r.err;
    if (r.exit_code != 0 && r.exit_code != 1) continue;
    const nlohmann::json j = nlohmann::json::parse(test::read_text(json));
    EXPECT_EQ(j["reached"].get<bool>(), r.exit_code == 0) << r.err;
    EXPECT_EQ(j["status"] == "reached", r.exit_code == 0) << j["status"];
    if (r.exit_code != 0) continue;
    ++reached;
    // varm's own account: the goal met within the target's tolerances.
    EXPECT_EQ(j["goal_met"], true);
    EXPECT_EQ(j["goal_index"], 0);
    ASSERT_TRUE(j["path"].is_array());
    ASSERT_GE(j["path"].size(), 2u);
    std::vector<Eigen::VectorXd> path;
    for (const auto& w : j["path"]) path.push_back(vec(w));
    const Eigen::VectorXd& last = path.back();
    const Eigen::Isometry3d tip = check.link_frame(last, "panda_hand_tcp");
    if (e.kind == Expected::Pose) {
      EXPECT_LE(j["end_error"].get<double>(), e.position_tolerance);
      EXPECT_LE(j["orientation_error"].get<double>(), e.orientation_tolerance);
      EXPECT_TRUE(j["joint_error"].is_null());
      // The independent forward kinematics agrees (to rounding) that the pose is met.
      const double end = (tip.translation() - e.position).norm();
      const double angle = Eigen::AngleAxisd(e.orientation * tip.linear().transpose()).angle();
      EXPECT_LE(end, e.position_tolerance + 1e-9) << tip.translation().transpose();
      EXPECT_LE(angle, e.orientation_tolerance + 1e-9);
      EXPECT_NEAR(end, j["end_error"].get<double>(), 1e-7);
      EXPECT_NEAR(angle, j["orientation_error"].get<double>(), 1e-7);
    } else {
      EXPECT_LE(j["joint_error"].get<double>(), e.joint_tolerance);
      const double joint_error = (last - e.joints).cwiseAbs().maxCoeff();
      EXPECT_LE(joint_error, e.joint_tolerance) << last.transpose();
      EXPECT_NEAR(joint_error, j["joint_error"].get<double>(), 1e-12);
      // The tool frame is where the goal configuration puts it, by urdfdom's tree.
      const Eigen::Isometry3d at_goal = check.link_frame(e.joints, "panda_hand_tcp");
      const double end = (tip.translation() - at_goal.translation()).norm();
      EXPECT_NEAR(end, j["end_error"].get<double>(), 1e-7);
      EXPECT_LE(end, 7 * 1.3 * e.joint_tolerance);  // the Panda reaches less than 1.3 m per joint
    }
    // The path's first waypoint is the start, and it is clear for the whole robot as built.
    int piece = -1;
    std::string link;
    const double d = check.path_distance(path, 2e-3, &piece, &link);
    EXPECT_GT(d, 0.0) << link << " meets an obstacle on piece " << piece << " of " << path.size() - 1;
  }
}

TEST(PlanGoals, APoseGoalWithEveryPlanner) {
  const std::string s = kRoot + "/scenarios/panda_pose_goal.yaml";
  const Expected e = expected_of(YAML::LoadFile(s));
  ASSERT_EQ(e.kind, Expected::Pose);
  ASSERT_EQ(e.obstacles.size(), 3u);
  int reached = 0;
  check_every_planner(s, e, reached);
  RecordProperty("reached", reached);
  EXPECT_GE(reached, 1);  // the checks are not empty (the local planner, bound by its steps, reaches)
}

TEST(PlanGoals, AJointGoalWithEveryPlanner) {
  const std::string s = kRoot + "/scenarios/panda_joint_goal.yaml";
  const Expected e = expected_of(YAML::LoadFile(s));
  ASSERT_EQ(e.kind, Expected::Joints);
  ASSERT_EQ(e.joints.size(), 7);
  int reached = 0;
  check_every_planner(s, e, reached);
  RecordProperty("reached", reached);
  EXPECT_GE(reached, 1);  // the checks are not empty (the local planner, bound by its steps, reaches)
}

TEST(PlanGoals, AMoveitProblemWithEveryPlannerAgainstTheMoveitScene) {
  const std::string s = kRoot + "/scenarios/moveit_problem.yaml";
  // The scenario document the MoveIt scene and request stand for: its obstacles
  // are the scene's collision objects, its goal the request's joint constraints.
  const YAML::Node doc = io::moveit_scenario(io::load_document(s), s);
  const Expected e = expected_of(YAML::Load(YAML::Dump(doc)));
  ASSERT_EQ(e.kind, Expected::Joints);
  ASSERT_EQ(e.joints.size(), 7);
  // request0001.yaml's joint constraints, read here with yaml-cpp alone.
  const YAML::Node request = YAML::LoadFile(kRoot + "/scenarios/moveit/box/request0001.yaml");
  const YAML::Node constraints = request["goal_constraints"][0]["joint_constraints"];
  ASSERT_EQ(constraints.size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(constraints[k]["joint_name"].as<std::string>(), "panda_joint" + std::to_string(k + 1));
    EXPECT_EQ(e.joints[static_cast<Eigen::Index>(k)], constraints[k]["position"].as<double>());
  }
  // The scene's floor, stand and box are there (each box primitive one obstacle).
  EXPECT_GE(e.obstacles.size(), 7u);
  // The scene's fingers, at 0.035 m.
  EXPECT_EQ(e.joint_values.count("panda_finger_joint1"), 1u);
  // The start is clear and the straight joint-space line to the goal is not (the problem is not trivial).
  test::RobotCheck check(test::read_text(kRoot + "/robots/panda.urdf"), "panda_hand_tcp", e.obstacles, e.joint_values);
  const Eigen::VectorXd start = vec(doc["start"]);
  EXPECT_GT(check.distance(start), 0.0);
  EXPECT_GT(check.distance(e.joints), 0.0);
  EXPECT_LE(check.path_distance({start, e.joints}, 2e-3), 0.0);
  int reached = 0;
  check_every_planner(s, e, reached);
  RecordProperty("reached", reached);
  EXPECT_GE(reached, 1);  // the checks are not empty (the local planner, bound by its steps, reaches)
}

}  // namespace
}  // namespace varm
