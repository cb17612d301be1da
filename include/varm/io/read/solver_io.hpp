#pragma once
// `solver:` of a solve request or a planner section: how eq. (5)-(14) are solved.

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {

/// {decomposition: qr|lu|svd, rank_tolerance: 0 < t < 1, absolute_tolerance: >= 0,
///  max_step_norm: > 0, limits: hard|hold|clamp|off}; absent keys keep SolverOptions' defaults.
/// Throws InputError naming the key (e.g. planner.solver.rank_tolerance) when unknown or out of range.
SolverOptions read_solver_options(const Field& solver);

}  // namespace varm::io
