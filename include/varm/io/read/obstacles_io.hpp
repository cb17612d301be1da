#pragma once
// The scenario's `obstacles:` list (DESIGN.md).

#include "varm/io/read/yaml_fields.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm::io {

/// `obstacles:` (undefined or null: none). Each entry is one of
/// {circle: {center: [x, y], radius: r}}, {polygon: [[x, y], ...]},
/// {segment: [[x, y], [x, y]]}, {polyline: [[x, y], ...]}. With `motions`,
/// an obstacle may move (io/read/motion_io.hpp, one motion per obstacle into
/// *motions): `velocity: [vx, vy]` or `path: [[t, x, y], ...]` in a circle's
/// mapping, or beside the list of a polygon, segment or polyline
/// ({polygon: [...], velocity: [vx, vy]}); a path moves the obstacle so that
/// its reference_point is where the path is at t = 0. Without `motions`
/// those keys are unknown. Throws InputError naming e.g.
/// "obstacles[2].circle.radius (line 9)".
Obstacles read_obstacles(const Field& obstacles, ObstacleMotions* motions = nullptr);

}  // namespace varm::io
