#pragma once
// A scenario file (DESIGN.md): the arm, its points, the task, start and goal,
// the obstacles, the `planner:`, `simulation:`, `limits:` and `trajectory:` sections, every one read
// and validated when the file is loaded.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/io/read/controller_io.hpp"
#include "varm/io/read/model_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/read/trajectory_io.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/goal.hpp"

namespace varm::io {

struct Scenario {
  std::string source;       ///< the file it came from (for messages)
  std::string name;         ///< optional `name:`, else the file's stem
  VirtualArms arms;
  Eigen::VectorXd start;    ///< m joint values
  Eigen::Vector2d goal;     ///< goal of the actual end-point (planar); x, y of goal_point on spatial arms
  /// The first target's tip position in 3D (planar arms: z = 0): the point of
  /// `goal: [x, y(, z)]`, a pose's position, the tip at a configuration.
  Eigen::Vector3d goal_point = Eigen::Vector3d::Zero();
  FieldPlace start_field;   ///< where `start:` stood, for the checks made when planning or simulating
  FieldPlace goal_field;    ///< where `goal:` stood ("goal" when the file has `goals:`)
  Obstacles obstacles;      ///< `obstacles:` of a planar arm (io/read/obstacles_io.hpp; empty on spatial ones)
  Shapes shapes;            ///< `obstacles:` of a spatial arm (io/read/shapes_io.hpp; empty on planar ones)
  PlannerSection planner;   ///< `planner:` (io/read/planner_io.hpp)
  HybridSettings hybrid;    ///< `hybrid:` (io/read/planner_io.hpp): the hybrid's and the global planners' knobs
  SimulationSection simulation;  ///< `simulation:` (io/read/simulation_io.hpp)
  /// `angles:` rad (1, the default) or deg (pi/180): the factor that turned
  /// the file's joint angles into radians. `start`, `arm.limits` are already
  /// in radians; a section reader with angle-valued keys multiplies by it.
  double angle_scale = 1.0;
  /// Legal but suspicious input ("start[1] (line 9): joint 1 starts at 30 rad,
  /// more than one turn ..."): the commands print each on stderr as
  /// "varm: warning: ...".
  std::vector<std::string> warnings;
  /// URDF arms: the file's data, `link_radius`, `ignore_self_pairs` (io/read/model_io.hpp).
  ArmInfo arm_info;
  /// `goal:` or `goals:` as the planners take it (goal.hpp, io/read/goal_io.hpp).
  Goal plan_goal;
  /// `limits:` with the URDF's <limit velocity> (io/read/trajectory_io.hpp).
  LimitsSection limits;
  /// `trajectory:` (io/read/trajectory_io.hpp).
  TrajectorySection trajectory;
  /// The obstacles' `velocity:` or `path:` (io/read/motion_io.hpp), one per
  /// obstacle of `obstacles` or `shapes` (which are where they are at t = 0);
  /// all still when nothing moves. `plan` and `simulate` use the obstacles
  /// at t = 0 (with a warning when any moves); `react` moves them.
  ObstacleMotions motions;
  /// `controller:` (io/read/controller_io.hpp): the reactive controller of `varm react`.
  ReactiveOptions controller;
  /// True for an arm whose points move in 3D (the goal is [x, y, z]): every
  /// chain that is not planar, URDF or not.
  bool spatial() const { return !arms.chain().is_planar(); }
};

/// Reads and validates a scenario, every section; unknown top-level keys, a
/// start of the wrong length, a non-finite goal, a bad obstacle, `planner:`
/// or `simulation:` key etc. are InputErrors. What depends on a command (a
/// start in collision, a goal out of reach) is checked by the run.
Scenario read_scenario(const Field& root, const std::string& source);
/// The warning of a command that keeps the obstacles still (`plan`,
/// `simulate`) when some move: "obstacles: obstacles[2] moves (path);
/// `varm plan` takes every obstacle where it is at t = 0 (`varm react`
/// moves them)"; "" when none moves.
std::string still_obstacles_warning(const Scenario& scenario, const std::string& command);
/// Each warning on `err` as "varm: warning: ...\n".
void print_warnings(const Scenario& scenario, std::ostream& err);
/// load_document + read_scenario.
Scenario load_scenario(const std::string& path);

}  // namespace varm::io
