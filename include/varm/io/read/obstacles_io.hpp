#pragma once
// The scenario's `obstacles:` list (DESIGN.md).

#include "varm/io/read/yaml_fields.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm::io {

/// `obstacles:` (undefined or null: none). Each entry is one of
/// {circle: {center: [x, y], radius: r}}, {polygon: [[x, y], ...]},
/// {segment: [[x, y], [x, y]]}, {polyline: [[x, y], ...]}. Throws InputError
/// naming e.g. "obstacles[2].circle.radius (line 9)".
Obstacles read_obstacles(const Field& obstacles);
/// The same list where an obstacle may move (a scenario's; io/read/motion_io.hpp),
/// one motion per obstacle into `motions`: `velocity: [vx, vy]` or
/// `path: [[t, x, y], ...]` in a circle's mapping, or beside the list of a
/// polygon, segment or polyline ({polygon: [...], velocity: [vx, vy]}); a
/// path moves the obstacle so that its reference_point is where the path is
/// at t = 0. (read_obstacles refuses those keys.)
Obstacles read_obstacles_and_motions(const Field& obstacles, ObstacleMotions& motions);

}  // namespace varm::io
