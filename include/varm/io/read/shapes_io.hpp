#pragma once
// The 3D scenario's `obstacles:` list (DESIGN.md, "Spatial arms and 3D
// scenes"; docs/FORMAT.md, "3D obstacles").

#include <string>

#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {

/// `obstacles:` (undefined or null: none). Each entry is one of
///   {sphere: {center: [x, y, z], radius: r}}
///   {box: {center: [x, y, z], size: [sx, sy, sz], rpy: [r, p, y]}}      (rpy optional, 0)
///   {capsule: {a: [x, y, z], b: [x, y, z], radius: r}}
///   {cylinder: {center: [x, y, z], axis: [x, y, z], radius: r, length: l}}
///   {plane: {normal: [x, y, z], offset: d}}    (solid: normal . x <= offset)
///   {ground: {z: h}}                           (solid: z <= h; `ground: {}` is z <= 0)
///   {mesh: {file: f, xyz: [x, y, z], rpy: [r, p, y], scale: s | [sx, sy, sz]}}
/// Mesh files are relative to `base_dir` (the scenario's directory; "" for the
/// working directory). Throws InputError naming e.g.
/// "obstacles[2].sphere.radius (line 9)".
Shapes read_shapes(const Field& obstacles, const std::string& base_dir = "");
/// The same list where a shape may move (a scenario's; io/read/motion_io.hpp):
/// each shape's mapping may also hold `velocity: [vx, vy, vz]` or
/// `path: [[t, x, y, z], ...]`, one motion per shape into `motions`; a shape
/// with a path is moved so that its reference_point is where the path is at
/// t = 0. (read_shapes refuses those keys: attached objects, MoveIt scenes.)
Shapes read_shapes_and_motions(const Field& obstacles, const std::string& base_dir, ObstacleMotions& motions);

}  // namespace varm::io
