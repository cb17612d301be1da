#pragma once
// The arm, its points and the task of a scenario or request file.

#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/sphere_model.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

/// Size limits of a file's arm: the solver's work grows like rows x cols x
/// min(rows, cols); these keep one solve to seconds, not minutes (the
/// measurement: docs/PERFORMANCE.md).
inline constexpr size_t kMaxLinks = 1000;
inline constexpr size_t kMaxPoints = 4000;

/// An object attached to a link of the arm (`arm.attached`, a MoveIt
/// AttachedCollisionObject): its shapes ride on chain link `link` as collision
/// primitives of that link, in F_k (enclosing where a capsule cannot be exact).
struct AttachedObject {
  std::string name;                      ///< `name`, or "attached[i]"
  std::string urdf_link;                 ///< the URDF link it rides on
  int link = 0;                          ///< the chain link of that URDF link, 1..m
  std::vector<LinkPrimitive> primitives; ///< in F_k
  /// The same shapes as solids in F_k, as they are (a cone as its cylinder, a
  /// mesh as its vertices' bounding box): what a sphere model fits.
  std::vector<SolidPrimitive> solids;
};

/// What a file says about its arm beyond the chain (URDF arms; empty for planar ones).
struct ArmInfo {
  std::shared_ptr<const UrdfArm> urdf;            ///< the URDF's data; null for a planar arm
  std::vector<double> link_radius;                ///< `arm.link_radius`: one per link (m), empty when absent
  /// `arm.ignore_self_pairs`, then the pairs `arm.srdf` disables: links i < j (0 = base_link), each once
  std::vector<std::array<int, 2>> ignore_self_pairs;
  std::string srdf;                  ///< `arm.srdf` resolved against the file's directory; empty when absent
  std::string group;                 ///< `arm.group` (the SRDF group naming the chain); empty when absent
  std::vector<AttachedObject> attached;  ///< `arm.attached`
  /// `arm.spheres`: `auto` (or {fit: auto, ...}) makes the scene's collision
  /// model spheres (io/read/spatial_scene.hpp); `none` (the default) keeps it.
  bool spheres = false;
  SphereFitOptions sphere_fit;  ///< `arm.spheres.max_excess`, `.max_spheres_per_primitive`
  std::vector<std::string> warnings; ///< legal but suspicious (an SRDF pair disabled in part)
};

/// The directory against which a file's relative paths resolve: that of
/// `source` (a path), or "" (the working directory) for "-", "stdin" or "".
std::string source_directory(const std::string& source);
/// `path` resolved against `directory` (absolute paths as they are).
std::string resolve_path(const std::string& directory, const std::string& path);

/// The readers below throw InputError naming the key's path and line (e.g.
/// "arm.planar.links[2].length (line 7)") for an unknown or missing key, a
/// wrong type, a value out of range, more than kMaxLinks links or kMaxPoints
/// points, and what Chain, VirtualArms and Task refuse.

/// `angles: rad|deg` of a scenario or request (default rad): the factor that
/// turns the file's joint angles into radians (1 or pi/180).
double read_angle_unit(const Field& root);
/// `arm:` with `planar:` (links as a list or {count, ...}, optional base) and
/// optional `limits:` (one [lower, upper] per joint, times `angle_scale`); or
/// `urdf:` (a path relative to `source`'s directory, io/read/urdf.hpp) with
/// optional `base_link`, `tip_link`, `link_radius`, `ignore_self_pairs`,
/// `joint_values` (a mapping: URDF joint name -> value, checked by parse_urdf)
/// `srdf` (a path as `urdf`; its disable_collisions, io/read/srdf.hpp) and
/// `spheres` (auto, none, or {fit, max_excess, max_spheres_per_primitive}).
/// The URDF's data and the extra keys go to `info` when given.
Chain read_arm(const Field& arm, double angle_scale = 1.0, const std::string& source = "",
               ArmInfo* info = nullptr);
/// `points:` (absent: no virtual points): {joint: k}, {link: k, at: f} or
/// {link: k, offset: [x, y]}.
std::vector<PointSpec> read_points(const Field& points);
/// `task:` [x, y], [x, y, phi], or for spatial arms x, y, z, rx, ry, rz.
Task read_task(const Field& task);
/// arm + points + task of a document, validated together.
VirtualArms read_virtual_arms(const Field& root, double angle_scale = 1.0, const std::string& source = "",
                              ArmInfo* info = nullptr);

}  // namespace varm::io
