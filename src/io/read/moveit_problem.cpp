// A MoveIt problem (a PlanningScene and a MotionPlanRequest) as a varm
// scenario document: the two readers joined (io/read/moveit.hpp).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include <urdf_parser/urdf_parser.h>

#include "varm/error.hpp"
#include "varm/io/read/model_io.hpp"
#include "varm/io/read/moveit.hpp"

namespace varm::io {

Eigen::Vector3d read_ros_vector(const Field& v) {
  if (!v.is_map()) v.fail("a mapping {x, y, z}", v.describe());
  Eigen::Vector3d out;
  const char* keys[] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) out[i] = v.has(keys[i]) ? v.optional(keys[i]).as_double() : 0.0;
  return out;
}

Eigen::Quaterniond read_ros_quaternion(const Field& q) {
  if (!q.is_map()) q.fail("a quaternion {x, y, z, w}", q.describe());
  const char* keys[] = {"x", "y", "z", "w"};
  double c[4];
  for (int i = 0; i < 4; ++i) c[i] = q.has(keys[i]) ? q.optional(keys[i]).as_double() : 0.0;
  Eigen::Quaterniond out(c[3], c[0], c[1], c[2]);  // Eigen's order: w, x, y, z
  const double n = out.norm();
  if (!(std::abs(n - 1.0) <= kMoveitQuaternionTolerance))
    q.fail("a unit quaternion {x, y, z, w} (norm within 1e-3 of 1)",
           n == 0 ? "norm 0" : "norm " + format_number(n));
  out.normalize();
  return out;
}

std::vector<std::pair<Field, Field>> read_ros_joint_state(const Field& js) {
  std::vector<std::pair<Field, Field>> out;
  if (!js.node.IsDefined() || js.node.IsNull()) return out;
  const Field names = js.optional("name"), positions = js.optional("position");
  if (names.node.IsDefined() && !names.node.IsNull()) {
    const size_t n = names.sequence_size();
    if (!positions.is_sequence() || positions.node.size() != n)
      positions.fail(std::to_string(n) + " positions (one per name)", positions.describe());
    for (size_t i = 0; i < n; ++i) out.emplace_back(names.at(i), positions.at(i));
  }
  return out;
}

Eigen::Isometry3d read_ros_pose(const Field& pose) {
  if (!pose.is_map()) pose.fail("a pose {position: {x, y, z}, orientation: {x, y, z, w}}", pose.describe());
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  if (pose.has("position")) out.translation() = read_ros_vector(pose.optional("position"));
  if (pose.has("orientation")) out.linear() = read_ros_quaternion(pose.optional("orientation")).toRotationMatrix();
  return out;
}

void check_planning_frame(const Field& header, const MoveitArm& arm) {
  const Field f = header.optional("frame_id");
  if (!f.node.IsDefined() || f.node.IsNull()) return;
  const std::string frame = f.as_string();
  if (frame.empty() || std::find(arm.frames.begin(), arm.frames.end(), frame) != arm.frames.end()) return;
  std::string list;
  for (const std::string& n : arm.frames) list += (list.empty() ? "'" : ", '") + n + "'";
  f.fail("the planning frame (" + list + ")", "'" + frame + "'" + did_you_mean(frame, arm.frames));
}

MoveitArm moveit_arm(const Field& arm, const std::string& source) {
  ArmInfo info;
  read_arm(arm, 1.0, source, &info);
  if (!info.urdf) arm.fail("a URDF arm {urdf: ...} (MoveIt problems are spatial)", "a planar arm");
  MoveitArm out;
  out.urdf = info.urdf;
  out.group = info.group;
  const std::string path = resolve_path(source_directory(source), arm.optional("urdf").as_string());
  const urdf::ModelInterfaceSharedPtr model =
      urdf::parseURDF(read_description_file(path, arm.optional("urdf").path, "URDF file"));
  out.frames.push_back(info.urdf->base_link);
  if (model) {
    for (const auto& kv : model->links_) out.links.push_back(kv.first);
    for (const auto& kv : model->joints_) {
      MoveitArm::Joint j;
      const urdf::Joint& u = *kv.second;
      j.moving = u.type == urdf::Joint::REVOLUTE || u.type == urdf::Joint::CONTINUOUS || u.type == urdf::Joint::PRISMATIC;
      j.mimic = static_cast<bool>(u.mimic);
      if (u.limits && u.type != urdf::Joint::CONTINUOUS) {
        j.limited = true;
        j.lower = u.limits->lower;
        j.upper = u.limits->upper;
      }
      out.joints[kv.first] = j;
    }
    // The URDF's root (and "world") are the planning frame when base_link is the root.
    if (model->getRoot() && model->getRoot()->name == info.urdf->base_link) {
      out.frames.push_back("world");
      out.frames.push_back("/world");
    }
  }
  return out;
}

namespace {

// Runs `f`; an InputError comes back prefixed with the file's role.
template <class F>
auto mp_in(const std::string& role, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError& e) {
    throw InputError::about(role + (e.field().empty() ? "" : ": " + e.field()), role + ": " + e.what());
  }
}

YAML::Node mp_seq(const Eigen::VectorXd& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (Eigen::Index i = 0; i < v.size(); ++i) n.push_back(v[i]);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

}  // namespace

YAML::Node moveit_document(const Field& arm_field, const std::string& arm_source, const std::string& scene_path,
                           const std::string& request_path, const std::string& doc_source, const std::string& name) {
  const MoveitArm arm = moveit_arm(arm_field, arm_source);
  const UrdfArm& urdf = *arm.urdf;
  const std::string sr = "moveit.scene", rq = "moveit.request";
  const MoveitScene scene = mp_in(sr, [&] { return read_moveit_scene(load_document(scene_path), arm); });
  const MoveitRequest request = mp_in(rq, [&] { return read_moveit_request(load_document(request_path), arm); });

  // The start: the scene's robot_state.joint_state, then the request's
  // start_state.joint_state (it wins), by joint name.
  const int m = urdf.dof();
  Eigen::VectorXd start = Eigen::VectorXd::Constant(m, std::nan(""));
  std::map<std::string, double> values;  // joints off the chain: arm.joint_values
  const Field explicit_values = arm_field.optional("joint_values");
  auto take = [&](const std::string& role, const std::vector<std::pair<Field, Field>>& state) {
    mp_in(role, [&] {
      for (const auto& [name, pos] : state) {
        const std::string joint = name.as_string();
        const auto j = arm.joints.find(joint);
        if (j == arm.joints.end()) {
          std::vector<std::string> known;
          for (const auto& kv : arm.joints) known.push_back(kv.first);
          name.fail("joints of the URDF", "'" + joint + "'" + did_you_mean(joint, known));
        }
        const double v = pos.as_double();
        const MoveitArm::Joint& info = j->second;
        if (info.moving && info.limited && (v < info.lower || v > info.upper))
          pos.fail("a value within joint '" + joint + "''s limits [" + format_number(info.lower) + ", " +
                       format_number(info.upper) + "]",
                   pos.node.Scalar());
        const auto k = std::find(urdf.joint_names.begin(), urdf.joint_names.end(), joint);
        if (k != urdf.joint_names.end())
          start[k - urdf.joint_names.begin()] = v;
        else if (info.moving && !info.mimic && !explicit_values.has(joint) &&
                 std::any_of(urdf.joint_values.begin(), urdf.joint_values.end(),
                             [&](const UrdfJointValue& u) { return u.name == joint; }))
          values[joint] = v;  // a finger: its links ride on the chain at this value
      }
      return 0;
    });
  };
  take(sr, scene.joint_state);
  take(rq, request.start);
  for (int k = 0; k < m; ++k)
    if (std::isnan(start[k])) {
      const std::string joint = urdf.joint_names[static_cast<size_t>(k)];
      if (request.start.empty() && scene.joint_state.empty())
        throw InputError(rq + ": start_state.joint_state",
                         "a start (the request's start_state.joint_state or the scene's robot_state.joint_state)", "none");
      throw InputError(rq + ": start_state.joint_state.name",
                       "a position of every joint of the arm (here or in the scene's robot_state.joint_state)",
                       "none for '" + joint + "'");
    }

  // The document.
  YAML::Node doc(YAML::NodeType::Map), arm_node(YAML::NodeType::Map);
  for (const auto& kv : arm_field.node) arm_node[kv.first.Scalar()] = kv.second;
  if (source_directory(arm_source) != source_directory(doc_source)) {  // the arm's paths, from the file they came from
    for (const char* key : {"urdf", "srdf"})
      if (arm_field.has(key))
        arm_node[key] =
            std::filesystem::absolute(resolve_path(source_directory(arm_source), arm_field.optional(key).as_string()))
                .lexically_normal()
                .string();
  }
  if (!values.empty()) {
    YAML::Node jv(YAML::NodeType::Map);
    if (explicit_values.is_map())
      for (const auto& kv : explicit_values.node) jv[kv.first.Scalar()] = kv.second;
    for (const auto& [joint, v] : values) jv[joint] = v;
    arm_node["joint_values"] = jv;
  }
  auto append = [&](const char* key, const YAML::Node& extra) {
    if (extra.size() == 0) return;
    YAML::Node list(YAML::NodeType::Sequence);
    const Field given = arm_field.optional(key);
    if (given.is_sequence())
      for (const auto& e : given.node) list.push_back(e);
    for (const auto& e : extra) list.push_back(e);
    arm_node[key] = list;
  };
  append("attached", scene.attached);
  append("ignore_link_pairs", scene.ignore_link_pairs);
  if (!name.empty()) doc["name"] = name;
  doc["arm"] = arm_node;
  doc["start"] = mp_seq(start);
  if (request.goals.size() == 1) {
    doc["goal"] = request.goals.front();
  } else {
    YAML::Node goals(YAML::NodeType::Sequence);
    for (const YAML::Node& g : request.goals) goals.push_back(g);
    doc["goals"] = goals;
  }
  doc["obstacles"] = scene.obstacles;
  return doc;
}

YAML::Node moveit_scenario(const Field& root, const std::string& source) {
  const Field mv = root.optional("moveit");
  if (!mv.is_map()) mv.fail("a mapping {scene: FILE, request: FILE}", mv.describe());
  mv.allow_only({"scene", "request"});
  for (const char* key : {"start", "goal", "goals", "obstacles"})
    if (root.has(key))
      root.optional(key).fail(std::string("no '") + key + "' with 'moveit:' (the MoveIt files give it)", "both");
  if (root.has("angles") && root.optional("angles").as_string() != "rad")
    root.optional("angles").fail("rad with 'moveit:' (MoveIt's joint values are radians)", root.optional("angles").describe());
  std::string files[2];
  const char* keys[] = {"scene", "request"};
  for (int i = 0; i < 2; ++i) {
    const Field f = mv.required(keys[i], std::string("the path of a moveit_msgs/") +
                                             (i == 0 ? "PlanningScene" : "MotionPlanRequest") + " YAML file");
    files[i] = f.as_string();
    if (files[i].empty()) f.fail("a file name", "an empty string");
    files[i] = resolve_path(source_directory(source), files[i]);
  }
  const Field arm = root.required("arm", "the arm {urdf: ..., srdf: ..., group: ...}");
  YAML::Node doc = moveit_document(arm, source, files[0], files[1], source);
  for (const auto& kv : root.node) {
    const std::string key = kv.first.Scalar();
    if (key != "moveit" && key != "arm" && key != "angles") doc[key] = kv.second;
  }
  return doc;
}

Scenario load_moveit_problem(const std::string& arm_yaml, const std::string& scene, const std::string& request) {
  const Field root = load_document(arm_yaml);
  root.allow_only({"arm", "points", "task", "planner", "hybrid", "simulation", "description"});
  const Field arm = root.required("arm", "the arm {urdf: ..., srdf: ..., group: ...}");
  const size_t slash = request.find_last_of('/');
  std::string stem = slash == std::string::npos ? request : request.substr(slash + 1);
  if (stem.find('.') != std::string::npos && stem.find('.') > 0) stem = stem.substr(0, stem.rfind('.'));
  YAML::Node doc = moveit_document(arm, arm_yaml, scene, request, request, stem);
  for (const auto& kv : root.node) {
    const std::string key = kv.first.Scalar();
    if (key != "arm") doc[key] = kv.second;
  }
  return read_scenario(Field{doc, ""}, request);
}

}  // namespace varm::io
