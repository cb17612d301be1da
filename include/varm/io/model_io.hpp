#pragma once
// The arm, its points and the task of a scenario or request file.

#include <cstddef>
#include <vector>

#include "varm/io/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

/// Size limits of a file's arm: the solver's work grows like rows x cols x
/// min(rows, cols), so 1000 links with a point on every link (J 2002 x 1000)
/// take about a second; ten times that would run for many minutes.
inline constexpr size_t kMaxLinks = 1000;
inline constexpr size_t kMaxPoints = 4000;

/// `angles: rad|deg` of a scenario or request (default rad): the factor that
/// turns the file's joint angles into radians (1 or pi/180).
double read_angle_unit(const Field& root);
/// `arm:` with `planar:` (links as a list or {count, ...}, optional base) and
/// optional `limits:` (one [lower, upper] per joint, times `angle_scale`).
Chain read_arm(const Field& arm, double angle_scale = 1.0);
/// `points:` (absent: no virtual points): {joint: k}, {link: k, at: f} or
/// {link: k, offset: [x, y]}.
std::vector<PointSpec> read_points(const Field& points);
/// `task:` [x, y], [x, y, phi], or for spatial arms x, y, z, rx, ry, rz.
Task read_task(const Field& task);
/// arm + points + task of a document, validated together.
VirtualArms read_virtual_arms(const Field& root, double angle_scale = 1.0);

}  // namespace varm::io
