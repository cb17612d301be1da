#include "varm/io/write/moveit_writer.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace varm::io {
namespace {

// At most 6 decimals, trailing zeros dropped, no "-0": the same text on every machine.
std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", v);
  std::string s = buf;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

void numbers(YAML::Emitter& e, const std::vector<double>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (double x : v) e << number(x);
  e << YAML::EndSeq;
}

void strings(YAML::Emitter& e, const std::vector<std::string>& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const std::string& x : v) e << x;
  e << YAML::EndSeq;
}

void header(YAML::Emitter& e, const std::string& frame_id) {
  e << YAML::Key << "header" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "frame_id"
    << YAML::Value << frame_id << YAML::EndMap;
}

void xyz_map(YAML::Emitter& e, const char* key, const Eigen::Vector3d& v) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;
  e << YAML::Key << "x" << YAML::Value << number(v.x()) << YAML::Key << "y" << YAML::Value << number(v.y())
    << YAML::Key << "z" << YAML::Value << number(v.z());
  e << YAML::EndMap;
}

void quaternion_map(YAML::Emitter& e, const char* key, const Eigen::Quaterniond& q) {
  e << YAML::Key << key << YAML::Value << YAML::Flow << YAML::BeginMap;  // ROS order
  e << YAML::Key << "x" << YAML::Value << number(q.x()) << YAML::Key << "y" << YAML::Value << number(q.y())
    << YAML::Key << "z" << YAML::Value << number(q.z()) << YAML::Key << "w" << YAML::Value << number(q.w());
  e << YAML::EndMap;
}

// geometry_msgs/Pose.
void pose(YAML::Emitter& e, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  e << YAML::BeginMap;
  xyz_map(e, "position", p);
  quaternion_map(e, "orientation", q);
  e << YAML::EndMap;
}

void joint_state(YAML::Emitter& e, const JointStateMsg& js) {
  e << YAML::Key << "joint_state" << YAML::Value << YAML::BeginMap;
  header(e, js.frame_id);
  e << YAML::Key << "name" << YAML::Value;
  strings(e, js.name);
  e << YAML::Key << "position" << YAML::Value;
  numbers(e, js.position);
  e << YAML::EndMap;
}

std::string commented(const std::string& comment, const YAML::Emitter& e) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << e.c_str() << "\n";
  return out.str();
}

}  // namespace

std::string planning_scene_yaml(const PlanningSceneMsg& s, const std::string& comment) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "robot_model_name" << YAML::Value << s.robot_model_name;
  // geometry_msgs/TransformStamped: the planning frame to itself.
  e << YAML::Key << "fixed_frame_transforms" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  header(e, s.frame_id);
  e << YAML::Key << "child_frame_id" << YAML::Value << s.frame_id;
  e << YAML::Key << "transform" << YAML::Value << YAML::BeginMap;
  xyz_map(e, "translation", Eigen::Vector3d::Zero());
  quaternion_map(e, "rotation", Eigen::Quaterniond::Identity());
  e << YAML::EndMap << YAML::EndMap << YAML::EndSeq;
  e << YAML::Key << "robot_state" << YAML::Value << YAML::BeginMap;
  joint_state(e, s.joint_state);
  e << YAML::Key << "attached_collision_objects" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
  e << YAML::Key << "is_diff" << YAML::Value << false;
  e << YAML::EndMap;
  e << YAML::Key << "world" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "collision_objects" << YAML::Value << YAML::BeginSeq;
  for (const BenchObject& o : s.objects) {
    e << YAML::BeginMap;
    header(e, s.frame_id);
    e << YAML::Key << "pose" << YAML::Value;
    pose(e, o.position, o.orientation);
    e << YAML::Key << "id" << YAML::Value << o.id;
    e << YAML::Key << "primitives" << YAML::Value << YAML::BeginSeq;
    for (const BenchPrimitive& p : o.primitives) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << static_cast<int>(p.type)
        << YAML::Key << "dimensions" << YAML::Value;
      numbers(e, p.dimensions);
      e << YAML::EndMap;
    }
    e << YAML::EndSeq;
    e << YAML::Key << "primitive_poses" << YAML::Value << YAML::BeginSeq;
    for (const BenchPrimitive& p : o.primitives) pose(e, p.position, p.orientation);
    e << YAML::EndSeq;
    e << YAML::Key << "meshes" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    e << YAML::Key << "mesh_poses" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
    e << YAML::Key << "operation" << YAML::Value << 0;  // ADD
    e << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "allowed_collision_matrix" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "entry_names" << YAML::Value;
  strings(e, s.acm_names);
  e << YAML::Key << "entry_values" << YAML::Value << YAML::BeginSeq;
  for (const std::vector<bool>& row : s.acm_enabled) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (bool b : row) e << b;
    e << YAML::EndSeq << YAML::EndMap;
  }
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "is_diff" << YAML::Value << false;
  e << YAML::EndMap;
  return commented(comment, e);
}

std::string motion_plan_request_yaml(const MotionPlanRequestMsg& r, const std::string& comment) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  e << YAML::Key << "workspace_parameters" << YAML::Value << YAML::BeginMap;
  header(e, r.frame_id);
  xyz_map(e, "min_corner", r.workspace_min);
  xyz_map(e, "max_corner", r.workspace_max);
  e << YAML::EndMap;
  e << YAML::Key << "start_state" << YAML::Value << YAML::BeginMap;
  joint_state(e, r.start_state);
  e << YAML::Key << "is_diff" << YAML::Value << false;
  e << YAML::EndMap;
  e << YAML::Key << "goal_constraints" << YAML::Value << YAML::BeginSeq << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << r.goal_name;
  e << YAML::Key << "joint_constraints" << YAML::Value << YAML::BeginSeq;
  for (size_t k = 0; k < r.goal_joints.size(); ++k) {
    e << YAML::Flow << YAML::BeginMap;
    e << YAML::Key << "joint_name" << YAML::Value << r.goal_joints[k];
    e << YAML::Key << "position" << YAML::Value << number(r.goal_positions[k]);
    e << YAML::Key << "tolerance_above" << YAML::Value << number(r.tolerance);
    e << YAML::Key << "tolerance_below" << YAML::Value << number(r.tolerance);
    e << YAML::Key << "weight" << YAML::Value << number(1.0);
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "position_constraints" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
  e << YAML::Key << "orientation_constraints" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
  e << YAML::Key << "visibility_constraints" << YAML::Value << YAML::Flow << YAML::BeginSeq << YAML::EndSeq;
  e << YAML::EndMap << YAML::EndSeq;
  e << YAML::Key << "pipeline_id" << YAML::Value << "ompl";
  e << YAML::Key << "planner_id" << YAML::Value << r.planner_id;
  e << YAML::Key << "group_name" << YAML::Value << r.group_name;
  e << YAML::Key << "num_planning_attempts" << YAML::Value << r.num_planning_attempts;
  e << YAML::Key << "allowed_planning_time" << YAML::Value << number(r.allowed_planning_time);
  e << YAML::Key << "max_velocity_scaling_factor" << YAML::Value << number(r.max_velocity_scaling_factor);
  e << YAML::Key << "max_acceleration_scaling_factor" << YAML::Value << number(r.max_acceleration_scaling_factor);
  e << YAML::EndMap;
  return commented(comment, e);
}

namespace {
JointStateMsg robot_joint_state(const Eigen::VectorXd& q, const MoveitBenchRobot& robot) {
  JointStateMsg js;
  js.frame_id = "panda_link0";
  js.name = robot.joint_names;
  for (Eigen::Index k = 0; k < q.size(); ++k) js.position.push_back(q[k]);
  for (const std::string& f : robot.finger_joints) {
    js.name.push_back(f);
    js.position.push_back(robot.finger_value);
  }
  return js;
}
}  // namespace

PlanningSceneMsg planning_scene_of(const MoveitBenchProblem& p, const MoveitBenchRobot& robot,
                                   const std::string& name) {
  PlanningSceneMsg s;
  s.name = name;
  s.robot_model_name = "panda";
  s.frame_id = "panda_link0";
  s.joint_state = robot_joint_state(p.start, robot);
  s.objects = p.objects;
  s.acm_names = {"panda_hand", "panda_leftfinger", "panda_rightfinger"};
  for (size_t i = 0; i < s.acm_names.size(); ++i) {
    std::vector<bool> row(s.acm_names.size(), true);
    row[i] = false;
    s.acm_enabled.push_back(row);
  }
  return s;
}

MotionPlanRequestMsg motion_plan_request_of(const MoveitBenchProblem& p, const MoveitBenchRobot& robot,
                                            const std::string& group) {
  MotionPlanRequestMsg r;
  r.group_name = group;
  r.frame_id = "panda_link0";
  r.start_state = robot_joint_state(p.start, robot);
  r.goal_name = "goal";
  r.goal_joints = robot.joint_names;
  for (Eigen::Index k = 0; k < p.goal.size(); ++k) r.goal_positions.push_back(p.goal[k]);
  r.planner_id = "RRTConnectkConfigDefault";
  return r;
}

}  // namespace varm::io
