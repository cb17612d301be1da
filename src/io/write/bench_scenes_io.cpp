#include "varm/io/write/bench_scenes_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "varm/error.hpp"
#include "varm/io/write/moveit_writer.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/urdf.hpp"

namespace varm::io {
namespace {

void xy(YAML::Emitter& e, const Eigen::Vector2d& p) {
  e << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
}

void points(YAML::Emitter& e, const Points2d& pts) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : pts) xy(e, p);
  e << YAML::EndSeq;
}

void xyz(YAML::Emitter& e, const Eigen::Vector3d& p) {
  e << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << p.z() << YAML::EndSeq;
}

void values(YAML::Emitter& e, const Eigen::VectorXd& v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < v.size(); ++k) e << v[k];
  e << YAML::EndSeq;
}

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (+ 0.0: no "-0" in the file).
Eigen::Vector3d rpy(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)) + 0.0, std::asin(std::clamp(-r(2, 0), -1.0, 1.0)) + 0.0,
          std::atan2(r(1, 0), r(0, 0)) + 0.0};
}

void shape(YAML::Emitter& e, const Shape& s) {
  e << YAML::Flow << YAML::BeginMap;
  switch (s.kind()) {
    case ShapeKind::Sphere:
      e << YAML::Key << "sphere" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
        << YAML::Value;
      xyz(e, s.center());
      e << YAML::Key << "radius" << YAML::Value << s.radius() << YAML::EndMap;
      break;
    case ShapeKind::Box:
      e << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      xyz(e, s.center());
      e << YAML::Key << "size" << YAML::Value;
      xyz(e, 2 * s.half_size());
      e << YAML::Key << "rpy" << YAML::Value;
      xyz(e, rpy(s.rotation()));
      e << YAML::EndMap;
      break;
    case ShapeKind::Capsule:
      e << YAML::Key << "capsule" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "a" << YAML::Value;
      xyz(e, s.a());
      e << YAML::Key << "b" << YAML::Value;
      xyz(e, s.b());
      e << YAML::Key << "radius" << YAML::Value << s.radius() << YAML::EndMap;
      break;
    case ShapeKind::Cylinder:
    case ShapeKind::Cone:
      e << YAML::Key << (s.kind() == ShapeKind::Cone ? "cone" : "cylinder") << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center"
        << YAML::Value;
      xyz(e, s.center());
      e << YAML::Key << "axis" << YAML::Value;
      xyz(e, s.axis());
      e << YAML::Key << "radius" << YAML::Value << s.radius() << YAML::Key << "length" << YAML::Value
        << 2 * s.half_size().z() << YAML::EndMap;
      break;
    case ShapeKind::Plane:
      if (s.axis() == Eigen::Vector3d::UnitZ()) {
        e << YAML::Key << "ground" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "z"
          << YAML::Value << s.offset() << YAML::EndMap;
      } else {
        e << YAML::Key << "plane" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "normal"
          << YAML::Value;
        xyz(e, s.axis());
        e << YAML::Key << "offset" << YAML::Value << s.offset() << YAML::EndMap;
      }
      break;
    case ShapeKind::Mesh:
      throw std::logic_error("bench_scene_3d_yaml: meshes are not written");
  }
  e << YAML::EndMap;
}

// `velocity: [vx, vy, vz]` or `path: [[t, x, y, z], ...]` of a moving obstacle (none when still).
void motion_keys(YAML::Emitter& e, const ObstacleMotion& m) {
  if (m.kind == MotionKind::Velocity) {
    e << YAML::Key << "velocity" << YAML::Value;
    xyz(e, m.velocity);
  } else if (m.kind == MotionKind::Path) {
    e << YAML::Key << "path" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (size_t i = 0; i < m.times.size(); ++i)
      e << YAML::Flow << YAML::BeginSeq << m.times[i] << m.positions[i].x() << m.positions[i].y()
        << m.positions[i].z() << YAML::EndSeq;
    e << YAML::EndSeq;
  }
}

// A sphere or a box with its motion.
void moving_shape(YAML::Emitter& e, const Shape& s, const ObstacleMotion& m) {
  if (!m.moves()) return shape(e, s);
  e << YAML::Flow << YAML::BeginMap;
  if (s.kind() == ShapeKind::Sphere) {
    e << YAML::Key << "sphere" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
    xyz(e, s.center());
    e << YAML::Key << "radius" << YAML::Value << s.radius();
  } else if (s.kind() == ShapeKind::Box) {
    e << YAML::Key << "box" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
    xyz(e, s.center());
    e << YAML::Key << "size" << YAML::Value;
    xyz(e, 2 * s.half_size());
    e << YAML::Key << "rpy" << YAML::Value;
    xyz(e, rpy(s.rotation()));
  } else {
    throw std::logic_error("moving_scene_3d_yaml: only spheres and boxes move");
  }
  motion_keys(e, m);
  e << YAML::EndMap << YAML::EndMap;
}

// The `arm:` block, the points and the task of a bench arm (the static and the moving scenes).
void bench_arm_block(YAML::Emitter& e, const BenchArmSpec& spec, const VirtualArms& arms, const std::string& urdf) {
  e << YAML::Key << "arm" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "urdf" << YAML::Value << urdf;
  e << YAML::Key << "base_link" << YAML::Value << spec.base_link;
  e << YAML::Key << "tip_link" << YAML::Value << spec.tip_link;
  e << YAML::Key << "link_radius" << YAML::Value;
  if (spec.link_radius.size() == 1) {
    e << spec.link_radius[0];
  } else {
    e << YAML::Flow << YAML::BeginSeq;
    for (double r : spec.link_radius) e << r;
    e << YAML::EndSeq;
  }
  e << YAML::Key << "ignore_self_pairs" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : spec.ignore_self_pairs) e << YAML::Flow << YAML::BeginSeq << p[0] << p[1] << YAML::EndSeq;
  e << YAML::EndSeq << YAML::EndMap;
  e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  const std::vector<PointSpec>& specs = arms.specs();
  for (size_t i = 0; i + 1 < specs.size(); ++i) {  // the last is the end-point
    const PointSpec& p = specs[i];
    e << YAML::Flow << YAML::BeginMap;
    if (p.kind == PointSpec::Kind::Joint) e << YAML::Key << "joint" << YAML::Value << p.index;
    else e << YAML::Key << "link" << YAML::Value << p.index << YAML::Key << "at" << YAML::Value << p.at;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "task" << YAML::Value << YAML::Flow << YAML::BeginSeq << "x" << "y" << "z" << YAML::EndSeq;
}

std::string numbers(const Eigen::VectorXd& v) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  values(e, v);
  return e.c_str();
}

}  // namespace

std::string bench_scene_yaml(const BenchScene& s, unsigned seed) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "description" << YAML::Value
    << "varm bench-scenes: family " + to_string(s.family) + ", seed " + std::to_string(seed);
  e << YAML::Key << "arm" << YAML::Value << YAML::BeginMap << YAML::Key << "planar" << YAML::Value << YAML::BeginMap
    << YAML::Key << "links" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "count" << YAML::Value
    << s.links << YAML::Key << "length" << YAML::Value << s.link_length << YAML::EndMap << YAML::EndMap
    << YAML::EndMap;
  e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const PointSpec& p : s.points) {
    e << YAML::Flow << YAML::BeginMap;
    if (p.kind == PointSpec::Kind::Joint) e << YAML::Key << "joint" << YAML::Value << p.index;
    else e << YAML::Key << "link" << YAML::Value << p.index << YAML::Key << "at" << YAML::Value << p.at;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "task" << YAML::Value << YAML::Flow << YAML::BeginSeq << "x" << "y" << YAML::EndSeq;
  e << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < s.start.size(); ++k) e << s.start[k];
  e << YAML::EndSeq;
  e << YAML::Key << "goal" << YAML::Value;
  xy(e, s.goal);
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : s.obstacles) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << to_string(o.kind) << YAML::Value;
    if (o.kind == ObstacleKind::Circle) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      xy(e, o.points[0]);
      e << YAML::Key << "radius" << YAML::Value << o.radius << YAML::EndMap;
    } else {
      points(e, o.points);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

const std::vector<BenchArmSpec>& bench_arm_specs() {
  // Panda: one 4 cm capsule per link as scenarios/panda_reach.yaml; links 2
  // and 4 overlap at the elbow, and links 4 and 5 are within 0.088 m of link 7
  // (across link 6) in every configuration, so these pairs can never keep 2 cm.
  // UR5: links 3 and 5, 4 and 6 are within one wrist link of each other
  // always (robots/README.md); the wrist's capsules are thinner than the arm's.
  // Accelerations (rad/s^2, the moving scenes' `limits:`): the Panda's of
  // robots/panda_joint_limits.yaml; the UR5's URDF and ur_description give
  // none, so pi rad/s^2 per joint, of the order of the Panda's.
  static const std::vector<BenchArmSpec> specs = {
      {"panda", "panda_link0", "panda_hand_tcp", {0.04}, {{2, 4}, {4, 7}, {5, 7}},
       {0, -0.785, 0, -2.356, 0, 1.571, 0.785},
       {3.75, 1.875, 2.5, 3.125, 3.75, 5.0, 5.0}},
      {"ur5", "base_link", "tool0", {0.06, 0.06, 0.05, 0.045, 0.045, 0.045}, {{3, 5}, {4, 6}},
       {0, -1.571, 1.571, -1.571, -1.571, 0},
       {3.14, 3.14, 3.14, 3.14, 3.14, 3.14}},
  };
  return specs;
}

const BenchArmSpec& bench_arm_spec(const std::string& name, const std::string& field) {
  for (const BenchArmSpec& s : bench_arm_specs())
    if (s.name == name) return s;
  throw InputError(field, "one of panda, ur5", "\"" + name + "\"");
}

BenchArm load_bench_arm(const BenchArmSpec& spec, const std::string& urdf_path, const std::string& field) {
  const UrdfArm urdf = load_urdf(urdf_path, spec.base_link, spec.tip_link, field, field + ": ");
  const Chain chain = urdf.chain();
  const int m = chain.dof();
  auto zero = [&](int k) { return chain.segment_length(k - 1) < 1e-9; };  // link k (1-based)
  auto zero_to_tip = [&](int k) {  // links k..m all of zero length: joint k is the end-point
    for (int j = k; j <= m; ++j)
      if (!zero(j)) return false;
    return true;
  };
  std::vector<PointSpec> points;
  for (int k = 1; k <= m; ++k) {
    if (!zero(k)) points.push_back(PointSpec::on_link(k, 0.5));
    // Joint k+1 sits where joint k does when link k has zero length (joint 2 of
    // a zero-length link 1 is on the base), or on the end-point.
    if (k < m && !zero(k) && !zero_to_tip(k + 1)) points.push_back(PointSpec::on_joint(k + 1));
  }
  std::vector<LinkPair> ignore;
  for (const auto& p : spec.ignore_self_pairs) ignore.push_back({p[0], p[1]});
  BenchArm3d arm;
  arm.name = spec.name;
  arm.ready = Eigen::Map<const Eigen::VectorXd>(spec.ready.data(), static_cast<Eigen::Index>(spec.ready.size()));
  if (arm.ready.size() != m)
    throw InputError(field, "the URDF of " + spec.name + " (" + std::to_string(spec.ready.size()) + " joints)",
                     std::to_string(m) + " joints");
  return {VirtualArms(chain, points, Task::spatial_xyz()), ArmCollisionModel(chain, spec.link_radius, ignore), arm};
}

std::string bench_scene_3d_yaml(const BenchScene3d& s, const BenchArmSpec& spec, const VirtualArms& arms,
                                const std::string& urdf, unsigned seed, const std::string& command) {
  std::ostringstream head;
  head << "# A 3D benchmark scene (" << to_string(s.family) << ") for robots/" << spec.name
       << ".urdf, written by\n#   " << command
       << "\n# The start and the goal configuration keep more than 2 cm from the obstacles and from\n"
          "# the arm itself; the straight joint-space line between them collides.\n"
          "# goal configuration (rad; its end-point is the goal): "
       << numbers(s.goal_configuration) << "\n";
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "description" << YAML::Value
    << "varm bench-scenes: family " + to_string(s.family) + ", arm " + spec.name + ", seed " + std::to_string(seed);
  bench_arm_block(e, spec, arms, urdf);
  e << YAML::Key << "start" << YAML::Value;
  values(e, s.start);
  e << YAML::Key << "goal" << YAML::Value;
  xyz(e, s.goal);
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Shape& o : s.obstacles) shape(e, o);
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return head.str() + e.c_str() + "\n";
}

std::string moving_scene_3d_yaml(const MovingScene3d& s, const BenchArmSpec& spec, const VirtualArms& arms,
                                 const std::string& urdf, unsigned seed, const std::string& command) {
  std::ostringstream head;
  head.precision(3);
  head << "# A dynamic benchmark scene for robots/" << spec.name << ".urdf, written by\n#   " << command
       << "\n# Spheres and boxes cross the workspace (obstacles[2] and after; obstacles[1] is the ground). The\n"
          "# start and the goal configuration keep more than 5 cm from every obstacle at t = 0 and 2 cm\n"
          "# from the arm itself; the straight joint-space line between them is free of the ground. At the\n"
          "# nominal speed (every joint at most half its velocity limit) it takes "
       << s.nominal_duration << " s, and these obstacles\n# meet it:";
  int courses = 0;
  for (size_t i = 0; i < s.obstacles.size(); ++i)
    if (s.on_course[i]) {
      head << (courses++ ? "," : "") << " obstacles[" << i + 1 << "] at t = " << s.course_time[i] << " s";
    }
  head << "\n# goal configuration (rad; its end-point is the goal): " << numbers(s.goal_configuration) << "\n";
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "description" << YAML::Value
    << "varm bench-scenes --moving: arm " + spec.name + ", seed " + std::to_string(seed);
  bench_arm_block(e, spec, arms, urdf);
  e << YAML::Key << "start" << YAML::Value;
  values(e, s.start);
  e << YAML::Key << "goal" << YAML::Value;
  xyz(e, s.goal);
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (size_t i = 0; i < s.obstacles.size(); ++i) moving_shape(e, s.obstacles[i], s.motions[i]);
  e << YAML::EndSeq;
  e << YAML::Key << "limits" << YAML::Value << YAML::BeginMap << YAML::Key << "acceleration" << YAML::Value
    << YAML::Flow << spec.acceleration << YAML::EndMap;
  e << YAML::Key << "simulation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "duration"
    << YAML::Value << s.duration << YAML::EndMap;
  e << YAML::EndMap;
  return head.str() + e.c_str() + "\n";
}

MoveitBenchRobot load_moveit_bench_robot(const std::string& urdf_path, const std::string& srdf_path,
                                         const std::string& field) {
  const double finger = 0.035;
  const std::vector<double> ready = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "arm" << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "urdf" << YAML::Value << urdf_path;
  if (!srdf_path.empty()) e << YAML::Key << "srdf" << YAML::Value << srdf_path;
  e << YAML::Key << "base_link" << YAML::Value << "panda_link0";
  e << YAML::Key << "tip_link" << YAML::Value << "panda_hand_tcp";
  e << YAML::Key << "joint_values" << YAML::Value << YAML::BeginMap << YAML::Key << "panda_finger_joint1"
    << YAML::Value << finger << YAML::EndMap;
  e << YAML::EndMap;
  e << YAML::Key << "start" << YAML::Value << YAML::Flow << ready;
  e << YAML::Key << "goal" << YAML::Value << YAML::Flow << std::vector<double>{0.3, 0.0, 0.5};
  e << YAML::EndMap;
  const Scenario s = [&] {
    try {
      return read_scenario(parse_document(e.c_str(), "bench-scenes --moveit"), "");
    } catch (const InputError& error) {
      throw InputError(field, "the Panda's URDF (and SRDF)", error.what());
    }
  }();
  const SpatialScene scene = read_spatial_scene(s);
  const Chain& chain = s.arms.chain();
  MoveitBenchRobot robot{s.arms, VirtualArms(chain, {}, Task::spatial_full()), scene.model,
                         s.arm_info.urdf->joint_names, {"panda_finger_joint1", "panda_finger_joint2"}, finger,
                         Eigen::Map<const Eigen::VectorXd>(ready.data(), static_cast<Eigen::Index>(ready.size()))};
  return robot;
}

std::vector<MoveitSuiteFile> moveit_suite(const MoveitBenchRobot& robot, const std::vector<MoveitFamily>& families,
                                          int count, unsigned seed, const std::string& command,
                                          std::vector<MoveitSuiteStats>* stats) {
  std::vector<MoveitSuiteFile> files;
  std::vector<MoveitSuiteStats> all;
  for (MoveitFamily f : families) {
    MoveitSuiteStats st;
    st.family = f;
    for (int i = 1; i <= count; ++i) {
      const MoveitBenchProblem p = generate_moveit_problem(robot, f, i, seed);
      char num[16];
      std::snprintf(num, sizeof num, "%04d", i);
      const std::string family = to_string(f);
      const Eigen::Quaterniond q(p.goal_pose.linear());
      const Eigen::Vector3d t = p.goal_pose.translation();
      std::ostringstream c;
      c << "A MotionBenchMaker-layout problem for robots/panda.urdf: " << family << " " << num
        << ", written by\n  " << command << "\n"
        << "Start and goal keep " << 100 * MoveitBenchOptions{}.margin
        << " cm from the scene and from the robot itself (its URDF collision geometry,\nthe fingers at "
        << robot.finger_value << " m); the start is "
        << (p.start_is_grasp ? "a grasp pose in another cell" : "the ready pose perturbed")
        << "; the straight joint-space line between them "
        << (p.straight_line_collides ? "collides" : "is free") << ".\n";
      std::ostringstream goal;
      goal.precision(6);
      goal << std::fixed << "The goal's tool frame (panda_hand_tcp in panda_link0): position [" << t.x() << ", "
           << t.y() << ", " << t.z() << "], orientation {x, y, z, w} [" << q.x() << ", " << q.y() << ", " << q.z()
           << ", " << q.w() << "]";
      files.push_back({family + "/scene" + num + ".yaml",
                       planning_scene_yaml(planning_scene_of(p, robot, family + "_" + num), c.str())});
      files.push_back({family + "/request" + num + ".yaml",
                       motion_plan_request_yaml(motion_plan_request_of(p, robot, "panda_arm"), c.str() + goal.str())});
      ++st.problems;
      st.nontrivial += p.straight_line_collides ? 1 : 0;
      st.start_grasps += p.start_is_grasp ? 1 : 0;
      st.rejected.scene += p.rejected.scene;
      st.rejected.goal_ik += p.rejected.goal_ik;
      st.rejected.goal_clear += p.rejected.goal_clear;
      st.rejected.start_ik += p.rejected.start_ik;
      st.rejected.start_clear += p.rejected.start_clear;
      st.rejected.trivial += p.rejected.trivial;
    }
    all.push_back(st);
  }
  if (stats) *stats = all;
  return files;
}

}  // namespace varm::io
