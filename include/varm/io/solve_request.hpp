#pragma once
// `varm solve`: one step of the virtual-arm inverse kinematics from a request.

#include <string>

#include <Eigen/Core>

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/io/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

struct SolveRequest {
  VirtualArms arms;
  Eigen::VectorXd q;        ///< m
  Eigen::VectorXd dx;       ///< l n: dX_v*
  Eigen::VectorXd weights;  ///< l n: diagonal of W, all 1 if absent
  Eigen::VectorXd u;        ///< m: null-space vector, zero if absent
  SolverOptions solver;     ///< optional `solver:` (io/solver_io.hpp)
};

/// Validates every key; throws InputError naming the field.
SolveRequest read_solve_request(const Field& root);

/// Runs the request and returns the JSON text of DESIGN.md's `varm solve`.
std::string run_solve(const SolveRequest& request);

}  // namespace varm::io
