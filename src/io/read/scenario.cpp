#include "varm/io/read/scenario.hpp"

#include <cmath>
#include <cstdio>

#include "varm/input_limits.hpp"
#include "varm/io/read/goal_io.hpp"
#include "varm/io/read/model_io.hpp"
#include "varm/io/read/moveit.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/shapes_io.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {
namespace {

constexpr double kOneTurn = 2 * 3.14159265358979323846;

// An angle (radians) more than one turn from zero, by more than rounding.
bool beyond_one_turn(double radians) { return std::abs(radians) > kOneTurn * (1 + 1e-9); }

// "30 rad" or "720 deg": a number as the file wrote it, and its unit.
std::string as_written(const Field& f, double angle_scale) {
  return (f.is_scalar() ? f.node.Scalar() : f.describe()) + (angle_scale == 1.0 ? " rad" : " deg");
}

// arm.limits[k][i] of the document (undefined when absent).
Field limit_field(const Field& root, int k, size_t i) {
  // (A URDF arm has no arm.limits: const access to a missing key gives an invalid node.)
  if (!root.optional("arm").has("limits")) return Field{YAML::Node(YAML::NodeType::Undefined), ""};
  const Field limits = root.optional("arm").optional("limits");
  if (!limits.is_sequence() || static_cast<size_t>(k) >= limits.node.size()) return limits.optional("");
  return limits.at(static_cast<size_t>(k)).at(i);
}

// The file's text of a number (as the user wrote it), else the value (one
// converted from radians to degrees to 6 digits: -176.001, not -176.00117550828628).
std::string number_text(const Field& f, double value) {
  if (f.node.IsDefined() && f.is_scalar()) return f.node.Scalar();
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", value);
  return text;
}

std::string degrees_hint(double angle_scale) {
  return angle_scale == 1.0 ? "; if the file's angles are degrees, add 'angles: deg' at the top level" : "";
}

}  // namespace

namespace {

// Where the first target puts the tip: its position, or the tip at its configuration.
Eigen::Vector3d goal_marker(const VirtualArms& arms, const GoalTarget& t) {
  if (t.kind != GoalKind::Joints) return t.position;
  KinematicsData kin(arms);
  compute_positions(arms, t.joints, kin);
  Eigen::Vector3d p = kin.tip.translation();
  if (arms.chain().is_planar()) p.z() = 0.0;
  return p;
}

}  // namespace

Scenario read_scenario(const Field& root, const std::string& source) {
  // A MoveIt problem: translated into the scenario document it stands for (io/read/moveit.hpp).
  if (root.is_map() && root.has("moveit")) return read_scenario(Field{moveit_scenario(root, source), ""}, source);
  root.allow_only({"name", "description", "angles", "arm", "points", "task", "start", "goal", "goals", "obstacles",
                   "planner", "hybrid", "simulation", "limits", "trajectory", "controller"});
  const double angle_scale = read_angle_unit(root);
  ArmInfo info;
  VirtualArms arms = read_virtual_arms(root, angle_scale, source, &info);
  const int m = arms.dof();
  Scenario s{source, "", std::move(arms), {}, Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), {}, {}, {}, {}, {}, {}, {},
             angle_scale, info.warnings, std::move(info), {}, {}, {}, {}, {}};
  if (root.has("name")) s.name = root.optional("name").as_string();
  if (root.has("description")) root.optional("description").as_string();
  if (s.name.empty()) {
    const size_t slash = source.find_last_of('/');
    std::string stem = slash == std::string::npos ? source : source.substr(slash + 1);
    const size_t dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    s.name = stem;
  }
  const Field start = root.required("start", std::to_string(m) + " initial joint angles");
  if (!start.is_sequence() || static_cast<int>(start.node.size()) != m)
    start.fail(std::to_string(m) + " joint angles (one per joint)", start.describe());
  s.start = start.as_vector(m) * angle_scale;
  s.start_field = start.place();
  for (int k = 0; k < m; ++k) {
    const LinkSpec& l = s.arms.chain().link(k);
    if (l.limits && (s.start[k] < l.limits->lower || s.start[k] > l.limits->upper))
      start.at(static_cast<size_t>(k))
          .fail("a value within joint " + std::to_string(k + 1) + "'s limits [" +
                    number_text(limit_field(root, k, 0), l.limits->lower / angle_scale) + ", " +
                    number_text(limit_field(root, k, 1), l.limits->upper / angle_scale) + "]" +
                    (angle_scale == 1.0 ? "" : " deg"),
                number_text(start.at(static_cast<size_t>(k)), s.start[k] / angle_scale));
  }
  // Angles of more than one turn are legal but usually degrees written as radians.
  for (int k = 0; k < m; ++k) {
    const LinkSpec& l = s.arms.chain().link(k);
    if (l.joint != JointType::Revolute) continue;
    const std::string joint = "joint " + std::to_string(k + 1);
    if (l.limits && s.arm_info.urdf && (beyond_one_turn(l.limits->lower) || beyond_one_turn(l.limits->upper)))
      s.warnings.push_back(root.optional("arm").optional("urdf").path + ": " + joint + " (" +
                           s.arm_info.urdf->joint_names[static_cast<size_t>(k)] + ")'s limits [" +
                           format_number(l.limits->lower) + ", " + format_number(l.limits->upper) +
                           "] rad reach beyond one turn (\u00b12\u03c0)");
    else if (l.limits && (beyond_one_turn(l.limits->lower) || beyond_one_turn(l.limits->upper)))
      s.warnings.push_back("arm.limits[" + std::to_string(k + 1) + "]" +
                           root.optional("arm").optional("limits").at(static_cast<size_t>(k)).where() + ": " + joint +
                           "'s limits [" + as_written(limit_field(root, k, 0), angle_scale) + ", " +
                           as_written(limit_field(root, k, 1), angle_scale) + "] reach beyond one turn (\u00b12\u03c0)" +
                           degrees_hint(angle_scale));
    else if (!l.limits && beyond_one_turn(s.start[k]))
      s.warnings.push_back("start[" + std::to_string(k + 1) + "]" + start.at(static_cast<size_t>(k)).where() + ": " +
                           joint + " starts at " + as_written(start.at(static_cast<size_t>(k)), angle_scale) +
                           ", more than one turn (\u00b12\u03c0)" + degrees_hint(angle_scale));
  }
  s.plan_goal = read_goal(root, s.arms, angle_scale);
  s.goal_point = goal_marker(s.arms, s.plan_goal[0]);
  s.goal = s.goal_point.head<2>();
  s.goal_field = root.optional("goal").place();
  // The sections that the planners and the simulation use, read now so that
  // a bad one fails at load (the planners' and the simulation's own checks
  // of start and goal against them are theirs).
  s.planner = read_planner_section(root.optional("planner"));
  s.hybrid = read_hybrid_settings(root.optional("hybrid"));
  if (s.spatial())
    s.shapes = read_shapes_and_motions(root.optional("obstacles"), source_directory(source), s.motions);
  else
    s.obstacles = read_obstacles_and_motions(root.optional("obstacles"), s.motions);
  s.simulation =
      read_simulation_section(root.optional("simulation"), s.arms, s.spatial() ? 3 : 2, source_directory(source));
  s.limits = read_limits_section(root.optional("limits"), s.arms, s.arm_info, source, angle_scale, &s.warnings);
  s.trajectory = read_trajectory_section(root.optional("trajectory"));
  s.controller = read_controller_options(root.optional("controller"));
  return s;
}

std::string still_obstacles_warning(const Scenario& scenario, const std::string& command) {
  std::vector<int> moving;
  for (int i = 0; i < scenario.motions.size(); ++i)
    if (scenario.motions[i].moves()) moving.push_back(i);
  if (moving.empty()) return "";
  std::string which = "obstacles[" + std::to_string(moving[0] + 1) + "] moves (" +
                      to_string(scenario.motions[moving[0]].kind) + ")";
  if (moving.size() > 1) which += " and " + std::to_string(moving.size() - 1) + " more move";
  return "obstacles: " + which + "; `varm " + command +
         "` takes every obstacle where it is at t = 0 (`varm react` moves them)";
}

void print_warnings(const Scenario& scenario, std::ostream& err) {
  for (const std::string& w : scenario.warnings) err << "varm: warning: " << w << "\n";
}

Scenario load_scenario(const std::string& path) {
  return read_scenario(load_document(path), path);
}

}  // namespace varm::io
