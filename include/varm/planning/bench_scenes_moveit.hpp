#pragma once
// Seeded Panda problems in MotionBenchMaker's families (Chamzas et al. 2022),
// written as MoveIt messages by io/write/moveit_writer.hpp (`varm bench-scenes
// --moveit DIR`):
//   table_pick        a table (top and four legs) with 3-6 cans and boxes on
//                     it; the goal grasps one of them from the side or above
//   table_under_pick  a high table; the goal reaches under its top to an
//                     object on a low stand below it
//   box               an open box (floor and four walls) on a stand; the goal
//                     points down into it
//   bookshelf_small   a low shelf of 2-3 cells on a stand; the goal reaches
//                     horizontally into one cell
//   bookshelf_tall    a shelf from the floor up, 4-5 cells
//   bookshelf_thin    a shelf of 3-4 cells with thin boards and narrow cells
//   cage              bars (cylinders) around a volume on a stand, with a
//                     top frame; the goal reaches between the front bars
// Every object is one collision object of several primitives at their own
// poses, the object placed by its own pose (turned about z), so a reader must
// compose the two. A problem: the scene (placed within the family's ranges),
// a goal configuration whose tool frame (panda_hand_tcp) is at a grasp pose in
// the family's target region with the gripper pointing in (solved by the IK
// with orientation, PositionIk over Task::spatial_full()), and a start (the
// ready pose perturbed, or a grasp pose in another cell); both within the
// joint limits and at least `margin` from the scene and from the robot itself
// (the URDF's collision geometry with the fingers, as read_spatial_scene
// builds it), and preferably the straight joint-space line between them
// collides. Everything is rounded to 1e-6 before it is checked, so that what
// is written is what was checked.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

enum class MoveitFamily { TablePick, TableUnderPick, Box, BookshelfSmall, BookshelfTall, BookshelfThin, Cage };
/// "table_pick", "table_under_pick", "box", "bookshelf_small", "bookshelf_tall", "bookshelf_thin", "cage".
std::string to_string(MoveitFamily f);
/// The reverse of to_string; throws InputError naming `field`.
MoveitFamily parse_moveit_family(const std::string& name, const std::string& field);
const std::vector<MoveitFamily>& all_moveit_families();

/// shape_msgs/SolidPrimitive's types (the message's constants).
enum class PrimitiveType { Box = 1, Sphere = 2, Cylinder = 3, Cone = 4 };

/// A primitive of a collision object: dimensions as the message's (box [x, y,
/// z], sphere [r], cylinder and cone [height, radius]), `pose` in the object's
/// frame (a cylinder's axis is its z).
struct BenchPrimitive {
  PrimitiveType type = PrimitiveType::Box;
  std::vector<double> dimensions;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< as written (rounded; normalise to use)
};

/// A moveit_msgs/CollisionObject: the object's pose in the planning frame,
/// its primitives in the object's frame.
struct BenchObject {
  std::string id;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  std::vector<BenchPrimitive> primitives;
};

/// The shapes of `objects` in the planning frame (object pose * primitive
/// pose); cones are refused (std::logic_error: varm has no cone shape).
std::vector<Shape> bench_object_shapes(const std::vector<BenchObject>& objects);

/// The robot the problems are for: the chain and its collision model as
/// read_spatial_scene builds them from the URDF (+ SRDF), and the joints
/// (io::load_moveit_bench_robot reads it).
struct MoveitBenchRobot {
  VirtualArms arms;                    ///< Task::spatial_xyz(): collision and path checks
  VirtualArms pose_arms;               ///< the same chain, Task::spatial_full(): the IK with orientation
  ArmCollisionModel model;             ///< URDF geometry, fingers at finger_value, SRDF pairs ignored
  std::vector<std::string> joint_names;   ///< the chain's moving joints, base to tip
  std::vector<std::string> finger_joints; ///< panda_finger_joint1, panda_finger_joint2
  double finger_value = 0.035;            ///< m, each finger
  Eigen::VectorXd ready;                  ///< the ready pose
};

/// Why candidates were rejected, over one problem's draws.
struct MoveitRejections {
  int scene = 0;        ///< a scene whose obstacles were not placed
  int goal_ik = 0;      ///< the IK found no goal configuration within the limits
  int goal_clear = 0;   ///< the goal configuration came within the margin
  int start_ik = 0;     ///< a start grasp pose without an IK solution
  int start_clear = 0;  ///< the start came within the margin
  int trivial = 0;      ///< the straight line from start to goal was free (rejected while draws were left)
  int total() const { return scene + goal_ik + goal_clear + start_ik + start_clear + trivial; }
};

struct MoveitBenchProblem {
  MoveitFamily family = MoveitFamily::TablePick;
  int index = 1;                      ///< 1-based: sceneNNNN.yaml
  std::vector<BenchObject> objects;   ///< the scene
  Eigen::VectorXd start, goal;        ///< the chain's joints, within the limits
  Eigen::Isometry3d goal_pose = Eigen::Isometry3d::Identity();  ///< the tool frame at `goal`
  bool start_is_grasp = false;        ///< the start is a grasp pose in another cell
  double start_clearance = 0.0;       ///< whole robot, self included (>= margin)
  double goal_clearance = 0.0;
  bool straight_line_collides = false;  ///< the straight joint-space line start -> goal fails check_path
  MoveitRejections rejected;
};

struct MoveitBenchOptions {
  double margin = 0.01;       ///< m: the clearance of start and goal
  int scene_draws = 200;      ///< scenes tried per problem at most
  int goal_draws = 8;         ///< goal poses per scene
  int start_draws = 6;        ///< starts per goal configuration
  int ik_restarts = 30;       ///< PositionIk's restarts (no time limit: deterministic)
  /// The first this fraction of the scene draws rejects a problem whose
  /// straight line is free; later draws accept it.
  double nontrivial_fraction = 0.75;
};

/// Problem `index` (>= 1) of `family`; the same (family, index, seed, robot,
/// options) gives the same problem. Throws std::logic_error when the draws
/// run out.
MoveitBenchProblem generate_moveit_problem(const MoveitBenchRobot& robot, MoveitFamily family, int index,
                                           unsigned seed, const MoveitBenchOptions& options = {});

}  // namespace varm
