#pragma once
// The `goal:` and `goals:` keys of a scenario (docs/FORMAT.md, "Goals"):
// a point [x, y(, z)], a pose {position, quaternion | rpy | phi, position_tolerance,
// orientation_tolerance}, a configuration {joints, tolerance}, or a list of
// them of which any one will do.

#include <optional>
#include <string>

#include <Eigen/Core>

#include "varm/io/read/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/goal.hpp"

namespace varm::io {

/// A position [x, y, z] (planar: [x, y], z = 0) within kMaxCoordinate.
Eigen::Vector3d read_point(const Field& f, bool planar);

/// The rotation given by `f`'s `rpy: [r, p, y]` (URDF's R = Rz(y) Ry(p) Rx(r))
/// or `quaternion: [w, x, y, z]` (norm 1 within 1e-3), or on a planar arm
/// `phi` (about z); nullopt when `f` has none of them. Angles times
/// `angle_scale`. Throws InputError naming the key.
std::optional<Eigen::Matrix3d> read_orientation(const Field& f, bool planar, double angle_scale);

/// One target: a sequence is a point; a mapping with `joints` a
/// configuration, with `position` a point or (with an orientation) a pose.
GoalTarget read_goal_target(const Field& f, const VirtualArms& arms, double angle_scale);

/// `goal:` or `goals:` of `root` (exactly one of them), validated against the
/// arm (InputError naming the field, e.g. "goals[2].joints[3]").
Goal read_goal(const Field& root, const VirtualArms& arms, double angle_scale);

}  // namespace varm::io
