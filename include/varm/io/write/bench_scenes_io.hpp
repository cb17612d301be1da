#pragma once
// Benchmark scenes (bench_scenes.hpp, bench_scenes_3d.hpp) as scenario files
// (DESIGN.md), so that `varm plan`, `varm simulate` and `varm bench-plan`
// read them like any other.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/bench_scenes.hpp"
#include "varm/planning/bench_scenes_3d.hpp"
#include "varm/planning/bench_scenes_moving.hpp"
#include "varm/planning/bench_scenes_moveit.hpp"

namespace varm::io {

/// The scene as a scenario document (YAML, through yaml-cpp's emitter);
/// reading it back with load_scenario gives the same arm, points, start, goal
/// and obstacles.
std::string bench_scene_yaml(const BenchScene& scene, unsigned seed);

/// An arm of robots/ for 3D scenes: the chain's links in the URDF, the
/// collision capsules' radii, the link pairs never checked (1-based), the
/// ready pose (rad).
struct BenchArmSpec {
  std::string name;  ///< "panda", "ur5"; robots/<name>.urdf
  std::string base_link, tip_link;
  std::vector<double> link_radius;  ///< one value, or one per link (m)
  std::vector<std::array<int, 2>> ignore_self_pairs;
  std::vector<double> ready;
  std::vector<double> acceleration;  ///< rad/s^2, one per joint: `limits.acceleration` of the moving scenes
};
/// The arms known by name: "panda", "ur5".
const std::vector<BenchArmSpec>& bench_arm_specs();
/// The spec named `name`; throws InputError naming `field` for another name.
const BenchArmSpec& bench_arm_spec(const std::string& name, const std::string& field);

/// A spec's arm read from a URDF file: its chain with a virtual point on every
/// joint and the middle of every link of non-zero length, except points that
/// coincide with the base, the previous point or the end-point; its collision
/// model (the spec's radii and pairs, as read_spatial_scene builds it from the
/// written file); and what the generator needs.
struct BenchArm {
  VirtualArms arms;
  ArmCollisionModel model;
  BenchArm3d arm;
};
/// Throws InputError naming `field` for a missing or unreadable URDF.
BenchArm load_bench_arm(const BenchArmSpec& spec, const std::string& urdf_path, const std::string& field = "--urdf");

/// The scene as a scenario document for `spec`'s arm (`arms` as load_bench_arm
/// made it): `urdf` is written as arm.urdf (relative to the file), `command`
/// (the command line that wrote it) and the goal configuration go into the
/// header comment.
std::string bench_scene_3d_yaml(const BenchScene3d& scene, const BenchArmSpec& spec, const VirtualArms& arms,
                                const std::string& urdf, unsigned seed, const std::string& command);

/// A moving scene (bench_scenes_moving.hpp) as a scenario document, as
/// bench_scene_3d_yaml writes a static one, with each moving obstacle's
/// `velocity:` or `path:`, the arm's `limits: {acceleration: ...}` (the
/// replanning peer times its plans) and `simulation: {duration: ...}`; the
/// header comment names the obstacles on a collision course and when.
std::string moving_scene_3d_yaml(const MovingScene3d& scene, const BenchArmSpec& spec, const VirtualArms& arms,
                                 const std::string& urdf, unsigned seed, const std::string& command);

/// The Panda of `varm bench-scenes --moveit`: a scenario document made in
/// memory, `arm: {urdf, srdf, base_link: panda_link0, tip_link: panda_hand_tcp,
/// joint_values: {panda_finger_joint1: 0.035}}`, read by read_scenario and
/// read_spatial_scene (the URDF's collision geometry with the fingers, the
/// SRDF's pairs ignored); `srdf_path` may be empty. Throws InputError naming
/// `field` for a missing or unreadable file.
MoveitBenchRobot load_moveit_bench_robot(const std::string& urdf_path, const std::string& srdf_path,
                                         const std::string& field = "--urdf");

/// One file of a MotionBenchMaker-layout suite: `path` relative to the
/// suite's folder ("table_pick/scene0001.yaml"), its text.
struct MoveitSuiteFile {
  std::string path;
  std::string text;
};
/// What a suite's problems took (io/write/moveit_writer.hpp writes them).
struct MoveitSuiteStats {
  MoveitFamily family = MoveitFamily::TablePick;
  int problems = 0;
  int nontrivial = 0;      ///< problems whose straight joint-space line collides
  int start_grasps = 0;    ///< starts at a grasp pose in another cell
  MoveitRejections rejected;  ///< summed over the problems
};
/// `count` problems (numbered from 1) of each family, seeded: for each, its
/// family's folder gets sceneNNNN.yaml (moveit_msgs/PlanningScene) and
/// requestNNNN.yaml (moveit_msgs/MotionPlanRequest, group panda_arm, joint goal).
/// `command` goes into each file's header comment; `stats` (when given) gets
/// one entry per family. Throws std::logic_error when a problem cannot be
/// made (generate_moveit_problem).
std::vector<MoveitSuiteFile> moveit_suite(const MoveitBenchRobot& robot, const std::vector<MoveitFamily>& families,
                                          int count, unsigned seed, const std::string& command,
                                          std::vector<MoveitSuiteStats>* stats = nullptr);

}  // namespace varm::io
