#pragma once
// `varm solve`: one step of the virtual-arm inverse kinematics from a request.

#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

struct SolveRequest {
  VirtualArms arms;
  Eigen::VectorXd q;        ///< m
  Eigen::VectorXd dx;       ///< l n: dX_v*
  Eigen::VectorXd weights;  ///< l n: diagonal of W, all 1 if absent
  Eigen::VectorXd u;        ///< m: null-space vector, zero if absent
  SolverOptions solver;     ///< optional `solver:` (io/read/solver_io.hpp)
  Eigen::VectorXd force;    ///< l n: optional `force:` F of eq. (4) (empty when absent); the output adds tau = J^T F
  std::vector<int> levels;  ///< n: priority level of each point (the actual end-point last), all 1 if absent
  int u_level = 0;          ///< u's level; 0: below every level
  double dt = std::numeric_limits<double>::infinity();  ///< step duration for velocity limits; none if absent
};

/// Validates every key; throws InputError naming the field. `source` is the
/// request's file (relative paths such as `arm.urdf` resolve against its
/// directory; "-" or "": the working directory).
SolveRequest read_solve_request(const Field& root, const std::string& source = "");

/// Runs the request and returns the JSON text of DESIGN.md's `varm solve`
/// (solve_json(request).dump() and a newline).
std::string run_solve(const SolveRequest& request);
/// The same result as a JSON object.
nlohmann::json solve_json(const SolveRequest& request);

}  // namespace varm::io
