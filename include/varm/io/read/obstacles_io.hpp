#pragma once
// The scenario's `obstacles:` list (DESIGN.md).

#include "varm/io/read/yaml_fields.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm::io {

/// `obstacles:` (undefined or null: none). Each entry is one of
/// {circle: {center: [x, y], radius: r}}, {polygon: [[x, y], ...]},
/// {segment: [[x, y], [x, y]]}, {polyline: [[x, y], ...]}. Throws InputError
/// naming e.g. "obstacles[2].circle.radius (line 9)".
Obstacles read_obstacles(const Field& obstacles);

}  // namespace varm::io
