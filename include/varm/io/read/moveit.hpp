#pragma once
// MoveIt problems (DESIGN.md, "MoveIt problems"; docs/FORMAT.md, "MoveIt
// problems"): a moveit_msgs/PlanningScene and a moveit_msgs/MotionPlanRequest,
// as YAML with the messages' field names, translated into varm's own scenario
// document (start, goal or goals, obstacles, arm.attached,
// arm.ignore_link_pairs, arm.joint_values), which then goes through the
// ordinary read_scenario / read_spatial_scene. One reader per format:
// moveit_scene.cpp and moveit_request.cpp; moveit_problem.cpp joins them.
//
// ROS conventions: quaternions are {x, y, z, w} mappings (varm's own order is
// [w, x, y, z]); a pose is {position: {x, y, z}, orientation: {x, y, z, w}};
// every frame_id must be the planning frame (the arm's base_link, or the
// URDF's root or "world" when base_link is the URDF's root).

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <yaml-cpp/yaml.h>

#include "varm/io/read/scenario.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {

/// What the translation knows of the arm: its chain (UrdfArm), every link and
/// moving joint of the URDF file (limits, mimic), and the names of the
/// planning frame.
struct MoveitArm {
  std::shared_ptr<const UrdfArm> urdf;
  std::vector<std::string> links;          ///< every link of the URDF file
  std::vector<std::string> frames;         ///< names of the planning frame (base_link first)
  struct Joint {
    bool moving = false;                   ///< revolute, continuous or prismatic
    bool mimic = false;
    bool limited = false;
    double lower = 0.0, upper = 0.0;
  };
  std::map<std::string, Joint> joints;     ///< every joint of the URDF file
  std::string group;                       ///< arm.group, "" when absent
};

/// The arm of a scenario's `arm:` section (read_arm, `source` for its paths).
MoveitArm moveit_arm(const Field& arm, const std::string& source);

/// A pose {position: {x, y, z}, orientation: {x, y, z, w}} (each part
/// optional: zero, identity). The quaternion is normalised when its norm is
/// within kMoveitQuaternionTolerance of 1; a zero or farther norm is an
/// InputError naming `orientation`.
inline constexpr double kMoveitQuaternionTolerance = 1e-3;
Eigen::Isometry3d read_ros_pose(const Field& pose);
/// A quaternion {x, y, z, w} as a rotation (checked as above).
Eigen::Quaterniond read_ros_quaternion(const Field& q);
/// A vector {x, y, z} (geometry_msgs/Point, Vector3).
Eigen::Vector3d read_ros_vector(const Field& v);
/// A sensor_msgs/JointState: its (name, position) fields in order; empty when
/// absent or null. InputError unless `position` has one entry per name.
std::vector<std::pair<Field, Field>> read_ros_joint_state(const Field& joint_state);
/// Throws unless `header.frame_id` (absent or "": the planning frame) names
/// the planning frame.
void check_planning_frame(const Field& header, const MoveitArm& arm);

/// What a PlanningScene gives the scenario.
struct MoveitScene {
  YAML::Node obstacles = YAML::Node(YAML::NodeType::Sequence);          ///< varm 3D shapes
  YAML::Node attached = YAML::Node(YAML::NodeType::Sequence);           ///< arm.attached entries
  YAML::Node ignore_link_pairs = YAML::Node(YAML::NodeType::Sequence);  ///< [[a, b], ...]
  /// robot_state.joint_state: (name, position) fields, in order
  std::vector<std::pair<Field, Field>> joint_state;
};
/// moveit_msgs/PlanningScene. Error paths are relative to the document
/// ("world.collision_objects[3].primitives[1].type (line 40)").
MoveitScene read_moveit_scene(const Field& scene, const MoveitArm& arm);
/// One CollisionObject's shapes as varm shapes: `base` composed before the
/// object's pose (the planning frame: identity; an attached object: none,
/// the link's frame). Appended to `out`.
void moveit_object_shapes(const Field& object, YAML::Node& out);

/// What a MotionPlanRequest gives the scenario.
struct MoveitRequest {
  std::string group_name;                                   ///< "" when absent
  Field group_field;
  std::vector<std::pair<Field, Field>> start;               ///< start_state.joint_state: (name, position) fields
  Field start_field;                                        ///< start_state (undefined when absent)
  std::vector<YAML::Node> goals;                            ///< one varm goal per goal_constraints entry
};
/// moveit_msgs/MotionPlanRequest.
MoveitRequest read_moveit_request(const Field& request, const MoveitArm& arm);

/// The scenario document of a MoveIt problem: `root` has `arm:` (and any of
/// name, description, points, task, planner, simulation) and `moveit:
/// {scene, request}` (paths relative to `source`); start, goal and obstacles
/// must be absent. Errors in the scene or request file are InputErrors
/// prefixed "moveit.scene: " / "moveit.request: " and name the message's field.
YAML::Node moveit_scenario(const Field& root, const std::string& source);
/// The same from an `arm:` section (of the file `arm_source`) and the two
/// files (`moveit.scene`, `moveit.request`), for a document read as
/// `doc_source` (the arm's urdf and srdf made absolute when the two lie in
/// different folders); `name` for the document's name ("": none).
YAML::Node moveit_document(const Field& arm, const std::string& arm_source, const std::string& scene,
                           const std::string& request, const std::string& doc_source, const std::string& name = "");
/// `varm bench-plan --arm ARM.yaml DIR`: ARM.yaml's top-level `arm:` (its
/// other keys: points, task, planner, simulation, copied) with a scene and a
/// request file: the scenario (source: the request file; name: its stem).
Scenario load_moveit_problem(const std::string& arm_yaml, const std::string& scene, const std::string& request);

}  // namespace varm::io
