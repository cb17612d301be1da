#pragma once
// Seeded 3D benchmark scenes for spatial arms (the repository's Panda and
// UR5), after MotionBenchMaker's families:
//   tabletop   a table (a block from the ground) and 4-8 boxes, cylinders and
//              spheres on it; the goal among them, just above the table
//   bookshelf  side walls, 3-4 boards (2-3 compartments) and a back; the goal
//              inside a compartment, reached through its open front
//   cage       vertical bars (cylinders), top and bottom frames and bars across
//              the top (capsules) around the goal; every gap 5 cm wider than
//              the wrist (its capsules' diameter plus its longest link before
//              the last, the Panda's 6 or the UR5's 4)
//   box        an open-top box of 5 thin walls; the goal inside near the bottom
//   window     a wall of 4 boxes around one rectangular window; the goal behind it
// Each scene is built around a goal configuration q_g drawn within the joint
// limits: the fixture is placed (and turned about z) around q_g's end-point,
// then q_g and the start (the arm's ready pose jittered) must both keep more
// than 2 cm from every obstacle and from the arm itself (arm_clearance_3d),
// and the straight joint-space line between them must collide (check_path),
// so that no scene is solved by trying the direct motion.
// Every scene has the ground (z <= 0) as its first obstacle, and no obstacle
// comes near the base (a column of 15 cm radius up to 10 cm above joint 2).

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

enum class SceneFamily3d { Tabletop, Bookshelf, Cage, Box, Window };
/// "tabletop", "bookshelf", "cage", "box", "window".
std::string to_string(SceneFamily3d f);
/// The reverse of to_string; throws InputError naming `field`.
SceneFamily3d parse_scene_family_3d(const std::string& name, const std::string& field);
const std::vector<SceneFamily3d>& all_scene_families_3d();
/// Whether `name` is a 3D family's name.
bool is_scene_family_3d(const std::string& name);

/// What the generator needs beyond the chain and its collision model.
struct BenchArm3d {
  std::string name;       ///< "panda", "ur5": the first part of the scene names
  Eigen::VectorXd ready;  ///< the arm's ready pose (within the limits); the start is it jittered
};

struct BenchScene3d {
  std::string name;  ///< "<arm>-<family>-<index>", e.g. "panda-bookshelf-03"
  SceneFamily3d family = SceneFamily3d::Tabletop;
  Eigen::VectorXd start;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< the end-point at goal_configuration
  Eigen::VectorXd goal_configuration;              ///< collision-free, within the limits
  std::vector<Shape> obstacles;                    ///< the ground first, then the fixture
  double start_clearance = 0.0;                    ///< arm_clearance_3d at start (> 0.02 m)
  double goal_clearance = 0.0;                     ///< ... at goal_configuration (> 0.02 m)
  /// The fixture's frame: x horizontal (into the shelf, through the window,
  /// away from the base), z up; its origin at the goal (bookshelf, cage, box)
  /// or at the base (tabletop, window: x is then the distance from the base).
  Eigen::Isometry3d fixture = Eigen::Isometry3d::Identity();
  /// In the fixture's frame, the free region the goal was placed in: the space
  /// over the table, the compartment, the cage's or box's inside, the space
  /// behind the wall.
  Eigen::AlignedBox3d goal_region;
};

/// Scene `index` (>= 0) of `family` for the arm `arms` (task [x, y, z]) with
/// collision model `model`; the same (arm, family, index, seed) gives the same
/// scene. Throws std::logic_error when no scene is found in a bounded number of
/// tries (an arm that cannot reach the family's regions).
BenchScene3d generate_bench_scene_3d(const VirtualArms& arms, const ArmCollisionModel& model,
                                     const BenchArm3d& arm, SceneFamily3d family, int index, unsigned seed);

}  // namespace varm
