// moveit_msgs/PlanningScene (YAML) -> obstacles, attached objects and
// ignored link pairs of a varm scenario (io/read/moveit.hpp).

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "varm/error.hpp"
#include "varm/io/read/moveit.hpp"

namespace varm::io {
namespace {

YAML::Node ms_vec(const Eigen::Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (int i = 0; i < 3; ++i) n.push_back(v[i]);
  n.SetStyle(YAML::EmitterStyle::Flow);
  return n;
}

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's, as `box.rpy` reads it).
Eigen::Vector3d ms_rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

// The poses of `list` (a sequence, or absent when `count` is 0), one per shape.
Field ms_pose_of(const Field& object, const char* poses_key, const char* shapes_key, size_t i, size_t count) {
  const Field poses = object.optional(poses_key);
  if (!poses.node.IsDefined() || poses.node.IsNull() || !poses.is_sequence() || poses.node.size() != count)
    (poses.node.IsDefined() ? poses : object)
        .fail(std::string(poses_key) + ": one pose per entry of " + shapes_key + " (" + std::to_string(count) + ")",
              poses.node.IsDefined() ? poses.describe() : "none");
  return poses.at(i);
}

// shape_msgs/SolidPrimitive at `pose` (the world) as a varm shape.
YAML::Node ms_primitive(const Field& p, const Eigen::Isometry3d& pose) {
  const Field type = p.required("type", "1 (box), 2 (sphere), 3 (cylinder) or 4 (cone)");
  int t = 0;
  if (type.is_scalar()) {
    try {
      t = type.as_int();
    } catch (const InputError&) {
      type.fail("1 (box), 2 (sphere), 3 (cylinder) or 4 (cone)", type.describe());
    }
  }
  if (t < 1 || t > 4)
    type.fail("1 (box), 2 (sphere), 3 (cylinder) or 4 (cone)", type.is_scalar() ? type.node.Scalar() : type.describe());
  const Field dims = p.required("dimensions", "the primitive's dimensions");
  const size_t need = t == 1 ? 3 : t == 2 ? 1 : 2;
  if (!dims.is_sequence() || dims.node.size() != need)
    dims.fail(std::to_string(need) + " dimensions (" +
                  (t == 1 ? "[x, y, z]" : t == 2 ? "[radius]" : "[height, radius]") + ")",
              dims.describe());
  for (size_t i = 0; i < need; ++i) dims.at(i).as_positive();
  const Eigen::Vector3d c = pose.translation();
  const Eigen::Matrix3d R = pose.linear();
  YAML::Node shape(YAML::NodeType::Map), body(YAML::NodeType::Map);
  body["center"] = ms_vec(c);
  if (t == 1) {
    body["size"] = ms_vec(Eigen::Vector3d(dims.at(0).as_double(), dims.at(1).as_double(), dims.at(2).as_double()));
    body["rpy"] = ms_vec(ms_rpy(R));
    shape["box"] = body;
  } else if (t == 2) {
    body["radius"] = dims.at(0).as_double();
    shape["sphere"] = body;
  } else {
    body["axis"] = ms_vec(R.col(2));
    body["radius"] = dims.at(1).as_double();
    body["length"] = dims.at(0).as_double();
    shape[t == 3 ? "cylinder" : "cone"] = body;
  }
  shape.SetStyle(YAML::EmitterStyle::Flow);
  return shape;
}

// shape_msgs/Mesh at `pose` as a varm inline mesh.
YAML::Node ms_mesh(const Field& m, const Eigen::Isometry3d& pose) {
  const Field vs = m.required("vertices", "the mesh's vertices [{x, y, z}, ...]");
  const Field ts = m.required("triangles", "the mesh's triangles [{vertex_indices: [a, b, c]}, ...]");
  if (!vs.is_sequence() || vs.node.size() == 0) vs.fail("a mesh with at least one vertex", vs.describe());
  if (!ts.is_sequence() || ts.node.size() == 0) ts.fail("a mesh with at least one triangle", ts.describe());
  YAML::Node vertices(YAML::NodeType::Sequence), triangles(YAML::NodeType::Sequence);
  for (size_t i = 0; i < vs.node.size(); ++i) vertices.push_back(ms_vec(read_ros_vector(vs.at(i))));
  for (size_t i = 0; i < ts.node.size(); ++i) {
    const Field t = ts.at(i);
    const Field idx = t.required("vertex_indices", "three vertex indices");
    if (!idx.is_sequence() || idx.node.size() != 3) idx.fail("three vertex indices [a, b, c]", idx.describe());
    YAML::Node tri(YAML::NodeType::Sequence);
    for (size_t e = 0; e < 3; ++e) {
      const int k = idx.at(e).as_int();
      if (k < 0 || static_cast<size_t>(k) >= vs.node.size())
        idx.at(e).fail("a vertex index from 0 to " + std::to_string(vs.node.size() - 1), std::to_string(k));
      tri.push_back(k);
    }
    tri.SetStyle(YAML::EmitterStyle::Flow);
    triangles.push_back(tri);
  }
  YAML::Node body(YAML::NodeType::Map), shape(YAML::NodeType::Map);
  body["vertices"] = vertices;
  body["triangles"] = triangles;
  body["xyz"] = ms_vec(pose.translation());
  body["rpy"] = ms_vec(ms_rpy(pose.linear()));
  shape["mesh"] = body;
  return shape;
}

// `operation`: ADD (0; MotionBenchMaker's files write the byte as "\0" or "").
void ms_check_operation(const Field& object) {
  const Field op = object.optional("operation");
  if (!op.node.IsDefined() || op.node.IsNull()) return;
  if (op.is_scalar()) {
    const std::string v = op.node.Scalar();
    if (v.empty() || v == std::string(1, '\0') || v == "0" || v == "\\0") return;
  }
  op.fail("ADD (0, or the byte \"\\0\"); REMOVE, APPEND and MOVE are not supported", op.describe());
}

}  // namespace

void moveit_object_shapes(const Field& object, YAML::Node& out) {
  ms_check_operation(object);
  const Field pose_field = object.optional("pose");
  const Eigen::Isometry3d world_T_object =
      pose_field.node.IsDefined() && !pose_field.node.IsNull() ? read_ros_pose(pose_field) : Eigen::Isometry3d::Identity();
  const Field planes = object.optional("planes");
  if (planes.is_sequence() && planes.node.size() > 0)
    planes.fail("no planes (shape_msgs/Plane is not supported; use a box)", planes.describe());
  size_t before = out.size();
  const Field prims = object.optional("primitives");
  if (prims.node.IsDefined() && !prims.node.IsNull()) {
    const size_t n = prims.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      // world_T_prim = world_T_object * object_T_prim
      const Eigen::Isometry3d pose = world_T_object * read_ros_pose(ms_pose_of(object, "primitive_poses", "primitives", i, n));
      out.push_back(ms_primitive(prims.at(i), pose));
    }
  }
  const Field meshes = object.optional("meshes");
  if (meshes.node.IsDefined() && !meshes.node.IsNull()) {
    const size_t n = meshes.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Isometry3d pose = world_T_object * read_ros_pose(ms_pose_of(object, "mesh_poses", "meshes", i, n));
      out.push_back(ms_mesh(meshes.at(i), pose));
    }
  }
  if (out.size() == before) object.fail("a collision object with primitives or meshes", "none");
}

MoveitScene read_moveit_scene(const Field& scene, const MoveitArm& arm) {
  if (!scene.is_map()) scene.fail("a moveit_msgs/PlanningScene mapping", scene.describe());
  MoveitScene out;
  const UrdfArm& urdf = *arm.urdf;
  // fixed_frame_transforms: only identities between names of the planning frame.
  const Field fixed = scene.optional("fixed_frame_transforms");
  if (fixed.node.IsDefined() && !fixed.node.IsNull()) {
    const size_t n = fixed.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Field t = fixed.at(i);
      const Field tr = t.optional("transform");
      const Eigen::Vector3d p = tr.has("translation") ? read_ros_vector(tr.optional("translation")) : Eigen::Vector3d::Zero();
      const Eigen::Quaterniond q =
          tr.has("rotation") ? read_ros_quaternion(tr.optional("rotation")) : Eigen::Quaterniond::Identity();
      if (p.norm() > 1e-9 || q.angularDistance(Eigen::Quaterniond::Identity()) > 1e-9)
        tr.fail("the identity (varm plans in the base link's frame; other fixed frames are not supported)",
                tr.describe());
    }
  }
  // world.collision_objects: the obstacles, in the planning frame.
  std::set<std::string> world_ids;
  const Field world = scene.optional("world");
  const Field objects = world.optional("collision_objects");
  if (objects.node.IsDefined() && !objects.node.IsNull()) {
    const size_t n = objects.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Field o = objects.at(i);
      if (!o.is_map()) o.fail("a moveit_msgs/CollisionObject mapping", o.describe());
      check_planning_frame(o.optional("header"), arm);
      if (o.has("id")) world_ids.insert(o.optional("id").as_string());
      moveit_object_shapes(o, out.obstacles);
    }
  }
  const Field octomap = world.optional("octomap");
  if (octomap.optional("octomap").optional("data").is_sequence() && octomap.optional("octomap").optional("data").node.size() > 0)
    octomap.fail("no octomap (not supported)", "an octomap with data");
  // robot_state: the joint state (a start) and the attached objects.
  const Field state = scene.optional("robot_state");
  out.joint_state = read_ros_joint_state(state.optional("joint_state"));
  std::set<std::string> attached_ids;
  const Field att = state.optional("attached_collision_objects");
  if (att.node.IsDefined() && !att.node.IsNull()) {
    const size_t n = att.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Field a = att.at(i);
      const Field link = a.required("link_name", "the link the object is attached to");
      const std::string link_name = link.as_string();
      if (std::find(arm.links.begin(), arm.links.end(), link_name) == arm.links.end())
        link.fail("a link of the URDF", "'" + link_name + "'" + did_you_mean(link_name, arm.links));
      const Field object = a.required("object", "the attached moveit_msgs/CollisionObject");
      const std::string frame = object.optional("header").optional("frame_id").node.IsDefined()
                                    ? object.optional("header").optional("frame_id").as_string()
                                    : "";
      if (!frame.empty() && frame != link_name)
        object.optional("header").optional("frame_id").fail("the attach link '" + link_name + "' (an attached object's poses are in its link's frame)",
                                                            "'" + frame + "'");
      YAML::Node entry(YAML::NodeType::Map), shapes(YAML::NodeType::Sequence);
      moveit_object_shapes(object, shapes);
      entry["link"] = link_name;
      const std::string id = object.has("id") ? object.optional("id").as_string() : "";
      entry["name"] = id.empty() ? "attached[" + std::to_string(i + 1) + "]" : id;
      attached_ids.insert(entry["name"].as<std::string>());
      entry["shapes"] = shapes;
      const Field touch = a.optional("touch_links");
      if (touch.node.IsDefined() && !touch.node.IsNull() && touch.sequence_size() > 0) {
        YAML::Node tl(YAML::NodeType::Sequence);
        for (size_t t = 0; t < touch.node.size(); ++t) tl.push_back(touch.at(t).as_string());
        tl.SetStyle(YAML::EmitterStyle::Flow);
        entry["touch_links"] = tl;
      }
      out.attached.push_back(entry);
    }
  }
  // allowed_collision_matrix: allowed pairs of robot links (and attached
  // objects) are ignored pairs; a pair of a world object and the robot is refused.
  const Field acm = scene.optional("allowed_collision_matrix");
  if (acm.node.IsDefined() && !acm.node.IsNull()) {
    const Field names = acm.optional("entry_names"), values = acm.optional("entry_values");
    std::vector<std::string> entry;
    if (names.node.IsDefined() && !names.node.IsNull())
      for (size_t i = 0; i < names.sequence_size(); ++i) entry.push_back(names.at(i).as_string());
    const size_t n = entry.size();
    if (n > 0 && (!values.is_sequence() || values.node.size() != n))
      values.fail(std::to_string(n) + " entries (one per entry name)", values.describe());
    auto robot = [&](const std::string& s) {
      return attached_ids.count(s) > 0 || std::find(arm.links.begin(), arm.links.end(), s) != arm.links.end();
    };
    for (size_t i = 0; i < n; ++i) {
      const Field enabled = values.at(i).optional("enabled");
      if (!enabled.is_sequence() || enabled.node.size() != n)
        enabled.fail(std::to_string(n) + " booleans (one per entry name)", enabled.describe());
      for (size_t j = i + 1; j < n; ++j) {
        if (!enabled.at(j).as_bool() && !values.at(j).optional("enabled").at(i).as_bool()) continue;
        const bool ri = robot(entry[i]), rj = robot(entry[j]);
        if (ri && rj) {
          YAML::Node pair(YAML::NodeType::Sequence);
          pair.push_back(entry[i]);
          pair.push_back(entry[j]);
          pair.SetStyle(YAML::EmitterStyle::Flow);
          out.ignore_link_pairs.push_back(pair);
        } else if (ri != rj && world_ids.count(ri ? entry[j] : entry[i])) {
          enabled.at(j).fail("false for a world object and a robot link (allowed collisions between the robot and "
                             "the world are not supported: the object would not be checked against the link)",
                             "true for '" + entry[i] + "' and '" + entry[j] + "'");
        }
      }
    }
    const Field dv = acm.optional("default_entry_values");
    if (dv.is_sequence())
      for (size_t i = 0; i < dv.node.size(); ++i)
        if (dv.at(i).as_bool()) dv.at(i).fail("false (default-allowed entries are not supported)", "true");
  }
  (void)urdf;
  return out;
}

}  // namespace varm::io
