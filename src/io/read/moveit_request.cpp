// moveit_msgs/MotionPlanRequest (YAML) -> the start and the goal(s) of a
// varm scenario (io/read/moveit.hpp).

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "varm/error.hpp"
#include "varm/io/read/moveit.hpp"

namespace varm::io {
namespace {

YAML::Node mr_seq(const Eigen::VectorXd& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < v.size(); ++i) n.push_back(v[i]);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

bool mr_nonempty(const Field& f) { return f.is_sequence() && f.node.size() > 0; }

// moveit_msgs/Constraints with joint_constraints: every chain joint's target.
YAML::Node mr_joint_goal(const Field& list, const MoveitArm& arm) {
  const UrdfArm& urdf = *arm.urdf;
  const int m = urdf.dof();
  Eigen::VectorXd q = Eigen::VectorXd::Constant(m, std::numeric_limits<double>::quiet_NaN());
  double tolerance = std::numeric_limits<double>::infinity();
  const size_t n = list.sequence_size();
  for (size_t i = 0; i < n; ++i) {
    const Field c = list.at(i);
    const Field name = c.required("joint_name", "a joint name");
    const std::string joint = name.as_string();
    const auto at = std::find(urdf.joint_names.begin(), urdf.joint_names.end(), joint);
    if (at == urdf.joint_names.end()) {
      if (arm.joints.count(joint)) continue;  // a joint off the chain (a finger): not part of the goal
      std::vector<std::string> known;
      for (const auto& kv : arm.joints) known.push_back(kv.first);
      name.fail("a joint of the URDF", "'" + joint + "'" + did_you_mean(joint, known));
    }
    const int k = static_cast<int>(at - urdf.joint_names.begin());
    const Field pos = c.required("position", "the joint's goal position");
    const double v = pos.as_double();
    const auto& l = urdf.links[static_cast<size_t>(k)].limits;
    if (l && (v < l->lower || v > l->upper))
      pos.fail("a value within joint '" + joint + "''s limits [" + format_number(l->lower) + ", " +
                   format_number(l->upper) + "]",
               pos.node.Scalar());
    q[k] = v;
    for (const char* key : {"tolerance_above", "tolerance_below"}) {
      const Field t = c.optional(key);
      if (t.node.IsDefined()) tolerance = std::min(tolerance, t.as_positive());
    }
  }
  for (int k = 0; k < m; ++k)
    if (std::isnan(q[k]))
      list.fail("a joint constraint for every joint of the arm", "none for '" + urdf.joint_names[static_cast<size_t>(k)] + "'");
  YAML::Node goal(YAML::NodeType::Map);
  goal["joints"] = mr_seq(q);
  if (std::isfinite(tolerance)) goal["tolerance"] = tolerance;
  return goal;
}

// The frame of URDF link `name` in the tip frame when it is rigidly fixed to
// the tip (the last chain link's body, through fixed joints); else fails.
Eigen::Isometry3d mr_tip_T_link(const Field& name, const MoveitArm& arm) {
  const UrdfArm& urdf = *arm.urdf;
  const std::string link = name.as_string();
  const size_t last = urdf.link_names.size() - 1;
  for (size_t i = 0; i < urdf.link_names[last].size(); ++i)
    if (urdf.link_names[last][i] == link && urdf.link_frames[last][i].fixed)
      return urdf.tip.inverse() * urdf.link_frames[last][i].pose;
  name.fail("the tip link '" + urdf.tip_link + "' or a link fixed to it", "'" + link + "'" + did_you_mean(link, urdf.link_names[last]));
}

// position_constraints + orientation_constraints: a pose of the tip.
YAML::Node mr_pose_goal(const Field& c, const MoveitArm& arm) {
  const Field pcs = c.optional("position_constraints"), ocs = c.optional("orientation_constraints");
  if (!mr_nonempty(pcs)) c.fail("position_constraints with the orientation_constraints (no orientation-only goal)", "none");
  if (pcs.node.size() > 1) pcs.fail("one position constraint", "a list of " + std::to_string(pcs.node.size()));
  if (mr_nonempty(ocs) && ocs.node.size() > 1) ocs.fail("one orientation constraint", "a list of " + std::to_string(ocs.node.size()));
  const Field pc = pcs.at(0);
  check_planning_frame(pc.optional("header"), arm);
  const Field link = pc.required("link_name", "the constrained link");
  const Eigen::Isometry3d tip_T_l = mr_tip_T_link(link, arm);
  const Eigen::Vector3d offset =
      pc.has("target_point_offset") ? read_ros_vector(pc.optional("target_point_offset")) : Eigen::Vector3d::Zero();
  const Field region = pc.required("constraint_region", "a region {primitives, primitive_poses}");
  const Field prims = region.required("primitives", "one SPHERE or BOX");
  const Field poses = region.required("primitive_poses", "the region's pose");
  if (!prims.is_sequence() || prims.node.size() != 1) prims.fail("one primitive (SPHERE or BOX)", prims.describe());
  if (!poses.is_sequence() || poses.node.size() != 1) poses.fail("one pose", poses.describe());
  const Field prim = prims.at(0);
  const Field type = prim.required("type", "1 (box) or 2 (sphere)");
  const int t = type.as_int();
  const Field dims = prim.required("dimensions", "the region's dimensions");
  double tolerance = 0.0;
  if (t == 2) {
    if (!dims.is_sequence() || dims.node.size() != 1) dims.fail("[radius]", dims.describe());
    tolerance = dims.at(0).as_positive();
  } else if (t == 1) {
    if (!dims.is_sequence() || dims.node.size() != 3) dims.fail("[x, y, z]", dims.describe());
    tolerance = 0.5 * std::min({dims.at(0).as_positive(), dims.at(1).as_positive(), dims.at(2).as_positive()});
  } else {
    type.fail("1 (box) or 2 (sphere)", type.node.Scalar());
  }
  const Eigen::Vector3d centre = read_ros_pose(poses.at(0)).translation();
  YAML::Node goal(YAML::NodeType::Map);
  if (!mr_nonempty(ocs)) {
    // A point goal: the constrained point must be the tip itself.
    const Eigen::Vector3d l_T_tip = tip_T_l.inverse().translation();
    if ((l_T_tip - offset).norm() > 1e-9)
      pc.fail("an orientation constraint too, or a target_point_offset at the tip (a position alone is a goal of the tip)",
              "an offset " + format_length((l_T_tip - offset).norm()) + " from the tip");
    goal["position"] = mr_seq(centre);
    goal["position_tolerance"] = tolerance;
    return goal;
  }
  const Field oc = ocs.at(0);
  check_planning_frame(oc.optional("header"), arm);
  const Field olink = oc.required("link_name", "the constrained link");
  if (olink.as_string() != link.as_string())
    olink.fail("the position constraint's link '" + link.as_string() + "'", "'" + olink.as_string() + "'");
  const Eigen::Matrix3d R_l = read_ros_quaternion(oc.required("orientation", "the link's orientation {x, y, z, w}")).toRotationMatrix();
  double otol = std::numeric_limits<double>::infinity();
  for (const char* key : {"absolute_x_axis_tolerance", "absolute_y_axis_tolerance", "absolute_z_axis_tolerance"}) {
    const Field f = oc.optional(key);
    if (f.node.IsDefined()) otol = std::min(otol, f.as_positive());
  }
  // world_T_tip = world_T_link * link_T_tip; the point offset lies at `centre`.
  const Eigen::Isometry3d l_T_tip = tip_T_l.inverse();
  const Eigen::Vector3d p_tip = centre + R_l * (l_T_tip.translation() - offset);
  const Eigen::Quaterniond q_tip(R_l * l_T_tip.linear());
  goal["position"] = mr_seq(p_tip);
  goal["quaternion"] = mr_seq(Eigen::Vector4d(q_tip.w(), q_tip.x(), q_tip.y(), q_tip.z()));
  goal["position_tolerance"] = tolerance;
  if (std::isfinite(otol)) goal["orientation_tolerance"] = otol;
  return goal;
}

}  // namespace

MoveitRequest read_moveit_request(const Field& request, const MoveitArm& arm) {
  if (!request.is_map()) request.fail("a moveit_msgs/MotionPlanRequest mapping", request.describe());
  MoveitRequest out;
  out.group_field = request.optional("group_name");
  if (out.group_field.node.IsDefined() && !out.group_field.node.IsNull()) {
    out.group_name = out.group_field.as_string();
    if (!arm.group.empty() && !out.group_name.empty() && out.group_name != arm.group)
      out.group_field.fail("the arm's group '" + arm.group + "' (arm.group)", "'" + out.group_name + "'");
  }
  out.start_field = request.optional("start_state");
  out.start = read_ros_joint_state(out.start_field.optional("joint_state"));
  const Field path = request.optional("path_constraints");
  for (const char* key : {"joint_constraints", "position_constraints", "orientation_constraints", "visibility_constraints"})
    if (mr_nonempty(path.optional(key))) path.optional(key).fail("no path constraints (not supported)", path.optional(key).describe());
  const Field goals = request.required("goal_constraints", "a list of moveit_msgs/Constraints");
  const size_t n = goals.sequence_size(1);
  for (size_t i = 0; i < n; ++i) {
    const Field c = goals.at(i);
    if (!c.is_map()) c.fail("a moveit_msgs/Constraints mapping", c.describe());
    if (mr_nonempty(c.optional("visibility_constraints")))
      c.optional("visibility_constraints").fail("no visibility constraints (not supported)", "some");
    const bool joints = mr_nonempty(c.optional("joint_constraints"));
    const bool pose = mr_nonempty(c.optional("position_constraints")) || mr_nonempty(c.optional("orientation_constraints"));
    if (joints && pose) c.fail("either joint_constraints or position/orientation constraints", "both");
    if (!joints && !pose) c.fail("joint_constraints, or position_constraints and orientation_constraints", "none");
    out.goals.push_back(joints ? mr_joint_goal(c.optional("joint_constraints"), arm) : mr_pose_goal(c, arm));
  }
  // allowed_planning_time and the planner fields are not read: varm's own planner options decide.
  return out;
}

}  // namespace varm::io
