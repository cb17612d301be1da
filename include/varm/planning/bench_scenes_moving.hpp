#pragma once
// Seeded dynamic benchmark scenes (`varm bench-scenes DIR --moving`): the
// repository's Panda or UR5 reaching a goal while spheres and boxes cross the
// workspace at 0.1-1 m/s (DESIGN.md, "Moving obstacles and reactive control").
// Each scene has the ground (still) as its first obstacle, then the moving
// ones: each a sphere or a box, on a constant horizontal velocity or on a
// piecewise-linear path (then still). Some are on a collision course with the
// arm's straight joint-space motion from the start to the goal configuration
// executed at a nominal speed (every joint at `nominal_fraction` of its
// velocity limit at most, constant speed along the line): such an obstacle's
// reference point is on a point of the arm at the course time, so the shapes
// meet there. The others cross the workspace through a random point at a
// random time. The start and the goal configuration keep more than
// `margin` from every obstacle at t = 0 and from the arm itself; the straight
// line is free of the still world (the ground, self-collision), so that only
// the moving obstacles make the problem; no obstacle comes near the base (a
// column of 15 cm radius up to 10 cm above joint 2) during the scene's
// duration, and none ends (a path's last point) on the goal configuration.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/bench_scenes_3d.hpp"

namespace varm {

/// What `--moving` varies. validate() checks it.
struct MovingSceneOptions {
  int obstacles = 3;          ///< moving obstacles per scene, 1..20
  double min_speed = 0.1;     ///< m/s, > 0
  double max_speed = 1.0;     ///< m/s, >= min_speed, <= 10
  double nominal_fraction = 0.5;  ///< of the velocity limits, the straight line's nominal speed, (0, 1]
  double margin = 0.05;       ///< m: clearance of start and goal configuration at t = 0
};
/// InputError naming "--obstacles", "--speeds" (min and max) for values out of range.
void validate(const MovingSceneOptions& options);

struct MovingScene3d {
  std::string name;  ///< "<arm>-moving-<index>", e.g. "panda-moving-03"
  Eigen::VectorXd start;
  Eigen::Vector3d goal = Eigen::Vector3d::Zero();  ///< the end-point at goal_configuration
  Eigen::VectorXd goal_configuration;              ///< within the limits
  std::vector<Shape> obstacles;                    ///< at t = 0: the ground first, then the moving ones
  std::vector<ObstacleMotion> motions;             ///< one per obstacle (the ground still)
  /// Per obstacle: on a collision course with the nominal straight-line motion.
  std::vector<bool> on_course;
  /// Per obstacle on course: the time (s) at which it meets the nominal motion (else -1).
  std::vector<double> course_time;
  double nominal_duration = 0.0;  ///< s: the straight line at the nominal speed
  double duration = 0.0;          ///< s: the scene's time limit (simulation.duration), >= 3 nominal_duration
  double start_clearance = 0.0;   ///< m, at t = 0
  double goal_clearance = 0.0;    ///< m, at t = 0
};

/// Where motion `m` has moved its obstacle's reference point at time t (s),
/// relative to t = 0: v t, or the path interpolated (still outside it).
/// Computed here, independently of ObstacleMotion's own methods.
Eigen::Vector3d moving_offset(const ObstacleMotion& m, double t);
/// Shape `s` (at t = 0) moved by `offset` (a fresh shape; spheres and boxes only).
Shape moved_shape(const Shape& s, const Eigen::Vector3d& offset);

/// Scene `index` (>= 0) for the arm (task [x, y, z], collision model `model`,
/// velocity limits from the chain's JointLimits::velocity); the same (arm,
/// index, seed, options) gives the same scene. Throws std::logic_error when no
/// scene is found in a bounded number of tries, std::invalid_argument for
/// options that fail validate().
MovingScene3d generate_moving_scene_3d(const VirtualArms& arms, const ArmCollisionModel& model,
                                       const BenchArm3d& arm, int index, unsigned seed,
                                       const MovingSceneOptions& options = {});

}  // namespace varm
