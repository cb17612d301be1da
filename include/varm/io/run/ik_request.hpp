#pragma once
// `varm ik`: positional inverse kinematics to one target or a batch, from a request.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include <Eigen/Core>

#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/yaml_fields.hpp"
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
  /// `obstacles:` (a spatial arm; the 3D shapes of a scenario): the arm's
  /// collision model and the shapes, read as a scenario's
  /// (read_spatial_scene). Null without `obstacles:`: no collision check.
  std::shared_ptr<const SpatialScene> scene;
  /// `min_clearance` (m, >= 0, default 0.004 as the planners' goal
  /// configurations): with obstacles a solution counts when the arm's
  /// clearance (obstacles and self) exceeds it.
  double min_clearance = 0.004;
  /// The scene's warnings (links left out of the collision model), one line each.
  std::vector<std::string> warnings;
};

/// One target's answer.
struct IkAnswer {
  PositionIkResult result;
  /// With obstacles: the search of collision_free_ik.hpp (the IK from the
  /// seed, then from random configurations, 1 + max_restarts in all, until a
  /// solution is clear); result.iterations and restarts count every attempt.
  bool checked = false;
  double clearance = 0.0;  ///< checked and solved: the arm's clearance at q (m; infinity: nothing near)
  int solutions = 0;       ///< checked: solutions found, clear or not
  int collided = 0;        ///< checked: of those, the ones that collide
  std::string reason;      ///< checked and not solved: why ("collides: ..." or "no solution found")
};

/// Validates every key; throws InputError naming the field. `source` is the
/// request's file (`arm.urdf` resolves against its directory).
IkRequest read_ik_request(const Field& root, const std::string& source = "");

/// Solves every target in order with one PositionIk (with obstacles: one
/// CollisionFreeIk, whose solutions are collision-free or not solved).
std::vector<IkAnswer> solve_ik(const IkRequest& request);
/// One answer: {"status", "q", "position_error", "orientation_error" (null
/// without an orientation), "iterations", "restarts", "time_ms"}; checked
/// (obstacles): also "clearance" (null when not solved or nothing is near),
/// "solutions", "collided" and, when not solved, "reason".
nlohmann::json ik_result_json(const IkAnswer& answer);
/// JSON lines: one object per answer, each followed by a newline.
std::string ik_json_lines(const std::vector<IkAnswer>& answers);
/// solve_ik and ik_json_lines; `all_solved` (optional) receives whether every target was solved.
std::string run_ik(const IkRequest& request, bool* all_solved = nullptr);

}  // namespace varm::io
