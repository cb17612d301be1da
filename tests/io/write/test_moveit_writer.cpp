// MoveIt's message files as written (io/write/moveit_writer.hpp): parsed back with
// yaml-cpp they have the fields of moveit_msgs/PlanningScene and
// moveit_msgs/MotionPlanRequest (with the messages' names and nesting), ROS's
// quaternion order and SolidPrimitive's type constants.

#include "varm/io/write/moveit_writer.hpp"

#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

namespace varm {
namespace {

BenchObject shelf() {
  BenchObject o;
  o.id = "shelf";
  o.position = Eigen::Vector3d(0.5, -0.25, 0);
  o.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  o.primitives.push_back({PrimitiveType::Box, {0.3, 0.6, 0.02}, Eigen::Vector3d(0.15, 0, 0.3),
                          Eigen::Quaterniond::Identity()});
  o.primitives.push_back({PrimitiveType::Cylinder, {0.4, 0.01}, Eigen::Vector3d(0, 0, 0.2),
                          Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))});
  o.primitives.push_back({PrimitiveType::Sphere, {0.03}, Eigen::Vector3d(0, 0.1, 0.45),
                          Eigen::Quaterniond::Identity()});
  return o;
}

io::PlanningSceneMsg scene_msg() {
  io::PlanningSceneMsg s;
  s.name = "bookshelf_small_0001";
  s.robot_model_name = "panda";
  s.frame_id = "panda_link0";
  s.joint_state = {"panda_link0", {"panda_joint1", "panda_finger_joint1"}, {-0.5, 0.035}};
  s.objects = {shelf()};
  s.acm_names = {"a", "b"};
  s.acm_enabled = {{false, true}, {true, false}};
  return s;
}

double num(const YAML::Node& n) { return n.as<double>(); }

TEST(MoveitWriter, PlanningSceneHasTheMessageFields) {
  const std::string text = io::planning_scene_yaml(scene_msg(), "first line\nsecond line");
  EXPECT_EQ(text.rfind("# first line\n# second line\n", 0), 0u) << text;
  const YAML::Node n = YAML::Load(text);
  EXPECT_EQ(n["name"].as<std::string>(), "bookshelf_small_0001");
  EXPECT_EQ(n["robot_model_name"].as<std::string>(), "panda");
  EXPECT_FALSE(n["is_diff"].as<bool>());
  // fixed_frame_transforms: geometry_msgs/TransformStamped, the identity.
  ASSERT_TRUE(n["fixed_frame_transforms"].IsSequence());
  const YAML::Node t = n["fixed_frame_transforms"][0];
  EXPECT_EQ(t["header"]["frame_id"].as<std::string>(), "panda_link0");
  EXPECT_EQ(t["child_frame_id"].as<std::string>(), "panda_link0");
  EXPECT_EQ(num(t["transform"]["translation"]["x"]), 0.0);
  EXPECT_EQ(num(t["transform"]["rotation"]["w"]), 1.0);
  // robot_state.joint_state by name.
  const YAML::Node js = n["robot_state"]["joint_state"];
  EXPECT_EQ(js["header"]["frame_id"].as<std::string>(), "panda_link0");
  EXPECT_EQ(js["name"].as<std::vector<std::string>>(), (std::vector<std::string>{"panda_joint1", "panda_finger_joint1"}));
  EXPECT_EQ(js["position"].as<std::vector<double>>(), (std::vector<double>{-0.5, 0.035}));
  EXPECT_TRUE(n["robot_state"]["attached_collision_objects"].IsSequence());
  EXPECT_EQ(n["robot_state"]["attached_collision_objects"].size(), 0u);
  EXPECT_FALSE(n["robot_state"]["is_diff"].as<bool>());
  // world.collision_objects: moveit_msgs/CollisionObject.
  const YAML::Node objects = n["world"]["collision_objects"];
  ASSERT_TRUE(objects.IsSequence());
  ASSERT_EQ(objects.size(), 1u);
  const YAML::Node o = objects[0];
  EXPECT_EQ(o["header"]["frame_id"].as<std::string>(), "panda_link0");
  EXPECT_EQ(o["id"].as<std::string>(), "shelf");
  EXPECT_EQ(o["operation"].as<int>(), 0);  // ADD
  EXPECT_EQ(num(o["pose"]["position"]["x"]), 0.5);
  EXPECT_EQ(num(o["pose"]["position"]["y"]), -0.25);
  EXPECT_EQ(num(o["pose"]["position"]["z"]), 0.0);
  // ROS order x, y, z, w: a quarter turn about z.
  EXPECT_EQ(num(o["pose"]["orientation"]["x"]), 0.0);
  EXPECT_EQ(num(o["pose"]["orientation"]["y"]), 0.0);
  EXPECT_EQ(num(o["pose"]["orientation"]["z"]), 0.707107);
  EXPECT_EQ(num(o["pose"]["orientation"]["w"]), 0.707107);
  ASSERT_EQ(o["primitives"].size(), 3u);
  ASSERT_EQ(o["primitive_poses"].size(), 3u);
  EXPECT_EQ(o["primitives"][0]["type"].as<int>(), 1);  // BOX
  EXPECT_EQ(o["primitives"][0]["dimensions"].as<std::vector<double>>(), (std::vector<double>{0.3, 0.6, 0.02}));
  EXPECT_EQ(o["primitives"][1]["type"].as<int>(), 3);  // CYLINDER: [height, radius]
  EXPECT_EQ(o["primitives"][1]["dimensions"].as<std::vector<double>>(), (std::vector<double>{0.4, 0.01}));
  EXPECT_EQ(o["primitives"][2]["type"].as<int>(), 2);  // SPHERE
  EXPECT_EQ(num(o["primitive_poses"][0]["position"]["x"]), 0.15);
  EXPECT_EQ(num(o["primitive_poses"][1]["orientation"]["x"]), 0.707107);
  EXPECT_EQ(num(o["primitive_poses"][1]["orientation"]["w"]), 0.707107);
  EXPECT_TRUE(o["meshes"].IsSequence());
  EXPECT_TRUE(o["mesh_poses"].IsSequence());
  // allowed_collision_matrix: entry_names and square entry_values.
  const YAML::Node acm = n["allowed_collision_matrix"];
  EXPECT_EQ(acm["entry_names"].as<std::vector<std::string>>(), (std::vector<std::string>{"a", "b"}));
  ASSERT_EQ(acm["entry_values"].size(), 2u);
  EXPECT_EQ(acm["entry_values"][0]["enabled"].as<std::vector<bool>>(), (std::vector<bool>{false, true}));
  EXPECT_EQ(acm["entry_values"][1]["enabled"].as<std::vector<bool>>(), (std::vector<bool>{true, false}));
}

TEST(MoveitWriter, MotionPlanRequestHasTheMessageFields) {
  io::MotionPlanRequestMsg r;
  r.group_name = "panda_arm";
  r.frame_id = "panda_link0";
  r.start_state = {"panda_link0", {"panda_joint1", "panda_joint2"}, {0.1, -0.2}};
  r.goal_name = "goal";
  r.goal_joints = {"panda_joint1", "panda_joint2"};
  r.goal_positions = {0.3, -1.25};
  r.planner_id = "RRTConnectkConfigDefault";
  const YAML::Node n = YAML::Load(io::motion_plan_request_yaml(r, ""));
  EXPECT_EQ(n["group_name"].as<std::string>(), "panda_arm");
  EXPECT_EQ(n["planner_id"].as<std::string>(), "RRTConnectkConfigDefault");
  EXPECT_EQ(n["num_planning_attempts"].as<int>(), 1);
  EXPECT_GT(num(n["allowed_planning_time"]), 0);
  EXPECT_EQ(num(n["max_velocity_scaling_factor"]), 1.0);
  EXPECT_EQ(num(n["max_acceleration_scaling_factor"]), 1.0);
  EXPECT_EQ(n["workspace_parameters"]["header"]["frame_id"].as<std::string>(), "panda_link0");
  EXPECT_LT(num(n["workspace_parameters"]["min_corner"]["x"]), num(n["workspace_parameters"]["max_corner"]["x"]));
  const YAML::Node js = n["start_state"]["joint_state"];
  EXPECT_EQ(js["name"].as<std::vector<std::string>>(), r.start_state.name);
  EXPECT_EQ(js["position"].as<std::vector<double>>(), r.start_state.position);
  ASSERT_TRUE(n["goal_constraints"].IsSequence());
  ASSERT_EQ(n["goal_constraints"].size(), 1u);
  const YAML::Node c = n["goal_constraints"][0];
  EXPECT_EQ(c["name"].as<std::string>(), "goal");
  ASSERT_EQ(c["joint_constraints"].size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const YAML::Node j = c["joint_constraints"][k];
    EXPECT_EQ(j["joint_name"].as<std::string>(), r.goal_joints[k]);
    EXPECT_EQ(num(j["position"]), r.goal_positions[k]);
    EXPECT_EQ(num(j["tolerance_above"]), 0.001);
    EXPECT_EQ(num(j["tolerance_below"]), 0.001);
    EXPECT_EQ(num(j["weight"]), 1.0);
  }
  EXPECT_EQ(c["position_constraints"].size(), 0u);
  EXPECT_EQ(c["orientation_constraints"].size(), 0u);
}

// Numbers: at most 6 decimals, no "-0", no exponent.
TEST(MoveitWriter, NumbersAreShortAndPlain) {
  io::PlanningSceneMsg s = scene_msg();
  s.joint_state.position = {-1e-9, 1.0 / 3.0};
  s.objects.clear();
  const std::string text = io::planning_scene_yaml(s, "");
  EXPECT_NE(text.find("position: [0, 0.333333]"), std::string::npos) << text;
  EXPECT_EQ(text.find("-0,"), std::string::npos) << text;
  EXPECT_EQ(text.find("e-"), std::string::npos) << text;
}

}  // namespace
}  // namespace varm
