// MoveIt motion plan requests (src/io/read/moveit_request.cpp) and whole problems
// (src/io/read/moveit_problem.cpp): the start by joint name, joint goals with the
// smaller tolerance, pose goals of the tip or of a link fixed to it (the
// fixed transform and the point offset composed; ROS quaternions {x, y, z, w}
// to varm's [w, x, y, z]), several Constraints as a set of goals, arm.group
// from the SRDF, and bad requests refused naming the message's field,
// prefixed "moveit.request: ".

#include "varm/io/read/moveit.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/srdf.hpp"

namespace varm {
namespace {

const std::string kRequestTestDir = std::string(VARM_SOURCE_DIR) + "/tests/data/moveit/";

const io::MoveitArm& request_test_arm() {
  static const io::MoveitArm arm = [] {
    const io::Field root = io::load_document(kRequestTestDir + "arm.yaml");
    return io::moveit_arm(root.optional("arm"), kRequestTestDir + "arm.yaml");
  }();
  return arm;
}

template <typename F>
std::string request_test_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

io::MoveitRequest request_test_read(const std::string& text) {
  return io::read_moveit_request(io::parse_document(text, "request"), request_test_arm());
}

Eigen::VectorXd request_test_vec(const YAML::Node& n) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(n.size()));
  for (size_t i = 0; i < n.size(); ++i) v[static_cast<Eigen::Index>(i)] = n[i].as<double>();
  return v;
}

TEST(MoveitRequest, JointGoalWithTheSmallerTolerance) {
  const io::MoveitRequest r = io::read_moveit_request(io::load_document(kRequestTestDir + "request_joints.yaml"), request_test_arm());
  EXPECT_EQ(r.group_name, "panda_arm");
  ASSERT_EQ(r.start.size(), 8u);
  ASSERT_EQ(r.goals.size(), 1u);
  Eigen::VectorXd q(7);
  q << 0.5, -0.5, 0.1, -2.0, 0.2, 1.8, 0.6;
  EXPECT_EQ(request_test_vec(r.goals[0]["joints"]), q);
  EXPECT_EQ(r.goals[0]["tolerance"].as<double>(), 0.0005);
}

TEST(MoveitRequest, PoseGoalOfALinkFixedToTheTipAndAPositionAlone) {
  const io::MoveitRequest r = io::read_moveit_request(io::load_document(kRequestTestDir + "request_pose.yaml"), request_test_arm());
  ASSERT_EQ(r.goals.size(), 2u);
  const YAML::Node& g = r.goals[0];
  // panda_link8 points down (180 deg about x) with the point 5 cm along its z
  // at (0.45, 0.1, 0.35): the flange at z 0.40, the TCP 0.1034 m beyond it
  // (down) and turned -pi/4 about the flange's z (URDF: panda_hand_tcp_joint).
  const Eigen::Vector3d p = request_test_vec(g["position"]);
  EXPECT_LT((p - Eigen::Vector3d(0.45, 0.1, 0.40 - 0.1034)).norm(), 1e-12);
  const Eigen::VectorXd wxyz = request_test_vec(g["quaternion"]);
  const Eigen::Matrix3d R = Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]).toRotationMatrix();
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) *
                                    Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  EXPECT_LT((R - expected).norm(), 1e-12);
  EXPECT_EQ(g["position_tolerance"].as<double>(), 0.002);
  EXPECT_EQ(g["orientation_tolerance"].as<double>(), 0.01);
  // A box region: half its smallest edge; no orientation.
  EXPECT_EQ(r.goals[1]["position_tolerance"].as<double>(), 0.002);
  EXPECT_FALSE(r.goals[1]["quaternion"].IsDefined());
  EXPECT_LT((request_test_vec(r.goals[1]["position"]) - Eigen::Vector3d(0.4, -0.1, 0.3)).norm(), 1e-15);
}

TEST(MoveitRequest, BadRequestsNameTheMessageField) {
  const std::string start = "start_state:\n  joint_state:\n    name: [panda_joint1]\n    position: [0]\n";
  std::string joints = "goal_constraints:\n  - joint_constraints:\n";
  for (int k = 1; k <= 7; ++k)
    joints += "      - {joint_name: panda_joint" + std::to_string(k) + ", position: " + (k == 4 ? "-4.0" : "0.0") +
              ", tolerance_above: 0.01, tolerance_below: 0.01}\n";
  EXPECT_EQ(request_test_error([&] { request_test_read(start + joints); }),
            "goal_constraints[1].joint_constraints[4].position (line 10): expected a value within joint 'panda_joint4''s "
            "limits [-3.0718, -0.0698], found -4.0");
  EXPECT_NE(request_test_error([&] {
              request_test_read("goal_constraints:\n  - joint_constraints:\n      - {joint_name: panda_joint9, position: 0}\n");
            }).find("goal_constraints[1].joint_constraints[1].joint_name (line 3): expected a joint of the URDF, found 'panda_joint9'"),
            std::string::npos);
  EXPECT_NE(request_test_error([&] {
              request_test_read("goal_constraints:\n  - joint_constraints:\n      - {joint_name: panda_joint1, position: 0}\n");
            }).find("goal_constraints[1].joint_constraints (line 3): expected a joint constraint for every joint of the arm, found none for 'panda_joint2'"),
            std::string::npos);
  EXPECT_NE(request_test_error([&] { request_test_read("group_name: hand\ngoal_constraints: []\n"); })
                .find("group_name (line 1): expected the arm's group 'panda_arm' (arm.group), found 'hand'"),
            std::string::npos);
  EXPECT_NE(request_test_error([&] {
              request_test_read("goal_constraints:\n  - position_constraints:\n      - link_name: panda_link5\n");
            }).find("goal_constraints[1].position_constraints[1].link_name (line 3): expected the tip link 'panda_hand_tcp' or a link fixed to it"),
            std::string::npos);
  EXPECT_NE(request_test_error([&] {
              request_test_read(
                  "goal_constraints:\n  - position_constraints:\n      - link_name: panda_hand_tcp\n        constraint_region:\n"
                  "          primitives: [{type: 2, dimensions: [0.01]}]\n          primitive_poses: [{}]\n"
                  "    orientation_constraints:\n      - link_name: panda_hand_tcp\n        orientation: {x: 0, y: 0, z: 0, w: 0}\n");
            }).find("goal_constraints[1].orientation_constraints[1].orientation (line 9): expected a unit quaternion {x, y, z, w} (norm within 1e-3 of 1), found norm 0"),
            std::string::npos);
}

TEST(MoveitRequest, GroupsOfTheSrdfAsAChainOrAsJoints) {
  const std::string urdf = test::read_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  const std::string srdf = test::read_text(kRequestTestDir + "panda_moveit.srdf");
  const io::SrdfGroup joints = io::srdf_group(srdf, urdf, "panda_arm");
  EXPECT_EQ(joints.base_link, "panda_link0");
  EXPECT_EQ(joints.tip_link, "panda_link8");
  const io::SrdfGroup chain = io::srdf_group(srdf, urdf, "arm");
  EXPECT_EQ(chain.base_link, "panda_link0");
  EXPECT_EQ(chain.tip_link, "panda_hand_tcp");
  EXPECT_NE(request_test_error([&] { io::srdf_group(srdf, urdf, "panda_arn"); }).find("did you mean \"panda_arm\"?"), std::string::npos);
  const std::string gap = "<robot name=\"p\"><group name=\"g\"><joint name=\"panda_joint1\"/><joint name=\"panda_joint3\"/></group></robot>";
  EXPECT_NE(request_test_error([&] { io::srdf_group(gap, urdf, "g"); }).find("forming one chain"), std::string::npos);
}

TEST(MoveitProblem, ScenarioFileTranslatesIntoTheDocument) {
  const io::Field root = io::load_document(kRequestTestDir + "problem.yaml");
  const YAML::Node doc = io::moveit_scenario(root, kRequestTestDir + "problem.yaml");
  EXPECT_FALSE(doc["moveit"].IsDefined());
  EXPECT_EQ(doc["arm"]["group"].as<std::string>(), "panda_arm");
  EXPECT_EQ(doc["arm"]["urdf"].as<std::string>(), "../../../robots/panda.urdf");  // read from the same file
  EXPECT_EQ(doc["start"].size(), 7u);
  EXPECT_TRUE(doc["goal"]["joints"].IsSequence());
  EXPECT_EQ(doc["obstacles"].size(), 5u);
  EXPECT_EQ(doc["arm"]["joint_values"]["panda_finger_joint1"].as<double>(), 0.03);
  EXPECT_EQ(doc["arm"]["ignore_link_pairs"].size(), 1u);
  // With both moveit: and a start, or a missing start anywhere.
  EXPECT_NE(request_test_error([&] {
              io::moveit_scenario(io::parse_document(test::read_text(kRequestTestDir + "problem.yaml") + "start: [0, 0, 0, 0, 0, 0, 0]\n", "p"),
                                  kRequestTestDir + "problem.yaml");
            }).find("start (line 10): expected no 'start' with 'moveit:'"),
            std::string::npos);
  std::string goal = "goal_constraints:\n  - joint_constraints:\n";
  for (int k = 1; k <= 7; ++k) goal += "      - {joint_name: panda_joint" + std::to_string(k) + ", position: " + (k == 4 ? "-1.5" : k == 6 ? "1.5" : "0") + "}\n";
  const std::string request = test::temp_file(goal);
  const std::string scene = test::temp_file("world: {collision_objects: []}\n");
  EXPECT_EQ(request_test_error([&] {
              io::moveit_document(root.optional("arm"), kRequestTestDir + "problem.yaml", scene, request, kRequestTestDir + "problem.yaml");
            }),
            "moveit.request: start_state.joint_state: expected a start (the request's start_state.joint_state or the "
            "scene's robot_state.joint_state), found none");
  const std::string bad_yaml = test::temp_file("world: [unclosed\n");
  EXPECT_EQ(request_test_error([&] {
              io::moveit_document(root.optional("arm"), kRequestTestDir + "problem.yaml", bad_yaml, request, kRequestTestDir + "problem.yaml");
            }).rfind("moveit.scene: ", 0),
            0u);
}

TEST(MoveitProblem, ArmFileWithASceneAndARequestForBenchPlan) {
  // The arm's paths resolve against ARM.yaml, the document is read as the request file.
  const YAML::Node doc = io::moveit_document(io::load_document(kRequestTestDir + "arm.yaml").optional("arm"),
                                             kRequestTestDir + "arm.yaml", kRequestTestDir + "scene_all.yaml",
                                             kRequestTestDir + "request_joints.yaml", "/tmp/elsewhere/request.yaml", "r1");
  EXPECT_EQ(doc["name"].as<std::string>(), "r1");
  const std::string urdf = doc["arm"]["urdf"].as<std::string>();
  EXPECT_EQ(urdf.front(), '/');
  EXPECT_TRUE(test::file_exists(urdf));
}

}  // namespace
}  // namespace varm
