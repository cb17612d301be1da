#pragma once
// An obstacle's `velocity:` or `path:` in a scenario's `obstacles:` (DESIGN.md,
// "Moving obstacles and reactive control"; docs/FORMAT.md, "Moving obstacles").

#include "varm/geometry/obstacle_motion.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {

/// The keys `velocity: [vx, vy(, vz)]` or `path: [[t, x, y(, z)], ...]` of
/// `parent` (a mapping; neither: still), with `dim` coordinates (2 planar,
/// 3 spatial; a planar motion has z = 0). Both keys, a list of the wrong
/// length, a non-finite or out of range number, fewer than 2 path points,
/// times that do not increase or a negative first time are InputErrors
/// naming the field and line, e.g. "obstacles[2].sphere.path[3][1] (line 12)".
ObstacleMotion read_obstacle_motion(const Field& parent, int dim);

}  // namespace varm::io
