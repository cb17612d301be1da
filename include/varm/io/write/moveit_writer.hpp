#pragma once
// MoveIt's message files as MotionBenchMaker distributes its problems: a
// moveit_msgs/PlanningScene (`sceneNNNN.yaml`) and a moveit_msgs/MotionPlanRequest
// (`requestNNNN.yaml`) as YAML, with the messages' field names (yaml-cpp's
// emitter). Quaternions in ROS order {x, y, z, w}; SolidPrimitive types as the
// message's constants (BOX 1, SPHERE 2, CYLINDER 3, CONE 4); every object ADD
// (operation 0). Numbers are written with at most 6 decimals.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/planning/bench_scenes_moveit.hpp"

namespace varm::io {

/// sensor_msgs/JointState (positions only).
struct JointStateMsg {
  std::string frame_id;
  std::vector<std::string> name;
  std::vector<double> position;
};

/// moveit_msgs/PlanningScene, the fields a benchmark problem needs.
struct PlanningSceneMsg {
  std::string name;
  std::string robot_model_name;
  std::string frame_id;             ///< the planning frame: headers and the identity fixed_frame_transform
  JointStateMsg joint_state;        ///< robot_state.joint_state
  std::vector<BenchObject> objects; ///< world.collision_objects
  /// allowed_collision_matrix: entry_names and the symmetric `enabled` rows.
  std::vector<std::string> acm_names;
  std::vector<std::vector<bool>> acm_enabled;
};

/// moveit_msgs/MotionPlanRequest with one joint-space goal (goal_constraints[0]).
struct MotionPlanRequestMsg {
  std::string group_name;
  std::string frame_id;
  JointStateMsg start_state;  ///< start_state.joint_state
  std::string goal_name;      ///< Constraints.name
  std::vector<std::string> goal_joints;
  std::vector<double> goal_positions;
  double tolerance = 0.001;   ///< JointConstraint.tolerance_above and tolerance_below (rad)
  double allowed_planning_time = 10.0;
  int num_planning_attempts = 1;
  double max_velocity_scaling_factor = 1.0;
  double max_acceleration_scaling_factor = 1.0;
  std::string planner_id;
  Eigen::Vector3d workspace_min = Eigen::Vector3d::Constant(-1.5);  ///< workspace_parameters
  Eigen::Vector3d workspace_max = Eigen::Vector3d::Constant(1.5);
};

/// The YAML documents; `comment` (may be empty) becomes '#' lines at the top.
std::string planning_scene_yaml(const PlanningSceneMsg& scene, const std::string& comment);
std::string motion_plan_request_yaml(const MotionPlanRequestMsg& request, const std::string& comment);

/// A generated problem as the two messages: joint states with the chain's
/// joints and the fingers (robot.finger_value each), frame panda_link0, group
/// `group`; the allowed-collision matrix of the hand and its fingers (one rigid
/// body with the SRDF's Adjacent pairs).
PlanningSceneMsg planning_scene_of(const MoveitBenchProblem& problem, const MoveitBenchRobot& robot,
                                   const std::string& name);
MotionPlanRequestMsg motion_plan_request_of(const MoveitBenchProblem& problem, const MoveitBenchRobot& robot,
                                            const std::string& group);

}  // namespace varm::io
