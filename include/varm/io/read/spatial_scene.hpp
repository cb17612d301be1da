#pragma once
// The 3D scene of a spatial arm's scenario: the arm's collision model and the
// obstacles (io/read/shapes_io.hpp), and the checks of a start and of a motion
// against them (planning/path_check.hpp).

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/planning/path_check.hpp"

namespace varm::io {

struct SpatialScene {
  ArmCollisionModel model;
  /// Where the links' geometry came from: "link_radius" (capsules of
  /// `arm.link_radius`), "urdf" (the URDF's <collision> primitives: spheres,
  /// cylinders as capsules, boxes as the capsules enclosing them; meshes are
  /// not read), "segments" (neither: the link segments, radius 0) or
  /// "spheres" (`arm.spheres: auto`: spheres covering what `fitted_from` names).
  std::string geometry;
  int skipped_meshes = 0;  ///< URDF <collision> meshes left out ("urdf")
  Shapes shapes;           ///< `obstacles:`
  /// Every URDF link with <collision> elements that the model leaves out, and
  /// why (meshes, the fixed base, links off the tree below base_link, links
  /// carried beside a link_radius capsule, ...).
  std::vector<UrdfLeftOut> left_out;
  /// The scene's warnings (one line each): the left-out links, the bare segments.
  std::vector<std::string> warnings;
  /// Links (1..m) without a <collision> element that is read, when others
  /// have some ("urdf"): each is its bare segment (radius 0).
  std::vector<int> bare_segments;
  /// With "spheres": the geometry the spheres cover ("link_radius", "urdf",
  /// "segments"; URDF boxes and cylinders as they are, not as capsules); else "".
  std::string fitted_from = {};
  /// The spheres of the planners' fast checks (World's third argument):
  /// covering_spheres of `model` (sphere_model.hpp), nullptr when none fits.
  std::shared_ptr<const ArmCollisionModel> spheres = {};
};

/// The scene of a spatial scenario (scenario.spatial()): `arm.link_radius`
/// wins over the URDF's primitives (link k's, with those of the links it
/// carries: fixed children and the links on moving joints off the chain at
/// `arm.joint_values`); `arm.ignore_self_pairs` are never checked (pairs with
/// link 0, the fixed base_link, have nothing to ignore: the base is left out).
/// Its obstacles are the scenario's (read at load): nothing here fails on input.
SpatialScene read_spatial_scene(const Scenario& scenario);
/// The same for `chain` with `info` (read_arm's) among `obstacles` (relative
/// mesh paths against `source`'s directory): what a `varm ik` request with
/// `obstacles:` checks its solutions against.
/// Throws InputError for bad obstacles.
SpatialScene read_spatial_scene(const Chain& chain, const ArmInfo& info, const Field& obstacles,
                                const std::string& source);
/// The scene of `chain` with `info` among `shapes`, already read. With
/// `arm.spheres: auto` (info.spheres) its model is the sphere model
/// (geometry/sphere_model.hpp) of what primitive_scene's would hold, with its
/// self pairs; InputError naming "arm.spheres" for a fit its options cannot meet.
SpatialScene spatial_scene(const Chain& chain, const ArmInfo& info, Shapes shapes);
/// The scene with the primitives' model, whatever `arm.spheres` says.
SpatialScene primitive_scene(const Chain& chain, const ArmInfo& info, Shapes shapes);

/// base_link's <collision> elements as primitives in its frame, converted as
/// the links' are (meshes left out): the base of self-pair sampling
/// (planning/self_collision_pairs.hpp); the scene's model has no base.
std::vector<LinkPrimitive> urdf_base_primitives(const UrdfArm& urdf);

/// Throws InputError naming `start` when the scenario's start collides with
/// an obstacle or with itself (which pair, and by how much).
void check_spatial_start(const Scenario& scenario, const SpatialScene& scene);

/// Throws InputError naming `goal` when the goal point lies inside an
/// obstacle (signed distance < 0) while the tool point lies within one of its
/// link's own primitives: that primitive would meet the obstacle in every
/// configuration that puts the tool point there. A goal near or on a surface,
/// or inside what open fingers grasp, is left to the planner.
void check_spatial_goal_point(const Scenario& scenario, const SpatialScene& scene);

/// What `varm plan` requires of a spatial scenario: check_spatial_start, a
/// start clearance above `check_resolution` (else no path could pass the
/// final check), check_spatial_goal (the reach) and check_spatial_goal_point.
/// InputError naming `start` or `goal`.
void check_spatial_plan(const Scenario& scenario, const SpatialScene& scene, double check_resolution);

/// The whole-path check (conservative advancement) of the straight
/// joint-space pieces between the columns of `q` (m x samples, the first
/// `samples` columns).
PathCheckResult check_spatial_motion(const Scenario& scenario, const SpatialScene& scene,
                                       const Eigen::MatrixXd& q, int samples);

}  // namespace varm::io
