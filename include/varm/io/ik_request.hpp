#pragma once
// `varm ik`: positional inverse kinematics to one target or a batch, from a request.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include "varm/io/yaml_fields.hpp"
#include "varm/kinematics/position_ik.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

struct IkRequest {
  /// The arm and its virtual points; the task is x, y (planar) or x, y, z,
  /// with the rotation axes (phi; rx, ry, rz) when a target has an orientation.
  VirtualArms arms;
  std::vector<IkTarget> targets;       ///< `target` (one) or `targets` (the batch), in order
  std::vector<Eigen::VectorXd> seeds;  ///< one per target (radians); empty vectors: the middle of the limits
  PositionIkOptions options;           ///< tolerance, time_limit, restarts, levels, solver
  bool batch = false;                  ///< the request gave `targets:`
};

/// Validates every key; throws InputError naming the field. `source` is the
/// request's file (`arm.urdf` resolves against its directory).
IkRequest read_ik_request(const Field& root, const std::string& source = "");

/// Solves every target in order with one PositionIk.
std::vector<PositionIkResult> solve_ik(const IkRequest& request);
/// One answer: {"status", "q", "position_error", "orientation_error" (null
/// without an orientation), "iterations", "restarts", "time_ms"}.
nlohmann::json ik_result_json(const PositionIkResult& result);
/// JSON lines: one object per result, each followed by a newline.
std::string ik_json_lines(const std::vector<PositionIkResult>& results);
/// solve_ik and ik_json_lines; `all_solved` (optional) receives whether every target was solved.
std::string run_ik(const IkRequest& request, bool* all_solved = nullptr);

}  // namespace varm::io
