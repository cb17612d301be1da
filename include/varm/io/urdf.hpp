#pragma once
// A serial chain from a URDF file (urdfdom): the moving joints between a base
// link and a tip link, fixed joints folded, as the general chain of
// varm/model/chain.hpp (DESIGN.md, "Spatial arms and 3D scenes").
//
// For moving joint k (revolute, continuous or prismatic, k = 1..m from the
// base) with child link L_k:
//   F_k = child link L_k's frame (the URDF joint frame),
//   origin_k = (fixed joints from L_{k-1}, or base_link, to joint k's parent) * joint k's origin,
//   length_k = 0, axis_k = the URDF axis (in F_k), base = identity,
//   tip = fixed joints from L_m to tip_link.
// Link k's rigid body is L_k and every link hanging from it through fixed
// joints only (e.g. the Panda's panda_link8, panda_hand and panda_hand_tcp on
// link 7); links behind another moving joint that is not on the chain (the
// fingers) and links off the chain before joint 1 are ignored.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "varm/model/chain.hpp"

namespace varm::io {

/// One `<collision>` element of a link's rigid body, placed in F_k (or, for
/// the base's, in base_link's frame). Meshes are recorded, never read here.
struct UrdfCollision {
  enum class Kind { Sphere, Box, Cylinder, Mesh };
  Kind kind = Kind::Sphere;
  std::string link;                                  ///< the URDF link it belongs to
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< shape frame in F_k
  double radius = 0.0;                               ///< sphere, cylinder
  double length = 0.0;                               ///< cylinder, along the shape's z
  Eigen::Vector3d size = Eigen::Vector3d::Zero();    ///< box: full edge lengths
  std::string filename;                              ///< mesh: as written (package:// kept)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();   ///< mesh
};

/// What a URDF file says about the chain between two links.
struct UrdfArm {
  std::string source;                 ///< the file (for messages)
  std::string robot;                  ///< <robot name>
  std::string base_link;
  std::string tip_link;
  std::vector<LinkSpec> links;        ///< one per moving joint; length 0, inertia folded
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  ///< tip_link's frame in F_m
  std::vector<std::string> joint_names;              ///< m
  std::vector<std::vector<std::string>> link_names;  ///< m: L_k first, then its fixed children
  std::vector<bool> continuous;                      ///< m: a continuous joint (no position limits)
  std::vector<double> velocity_limits;               ///< m: rad/s or m/s (URDF <limit velocity>; inf if absent)
  std::vector<double> effort_limits;                 ///< m: N m or N (URDF <limit effort>; inf if absent)
  std::vector<std::vector<UrdfCollision>> collisions;  ///< m: link k's rigid body, in F_k
  std::vector<UrdfCollision> base_collisions;        ///< base_link's rigid body, in its frame

  int dof() const { return static_cast<int>(links.size()); }
  /// The general chain: links, base identity, tip.
  Chain chain() const;
};

/// Parses URDF text. `field` names the file in messages ("arm.urdf"); the
/// base and tip errors name `field_prefix` + "base_link" / "tip_link"
/// ("arm.base_link"). An empty base_link means the URDF's root; an empty
/// tip_link is allowed only when the tree below the base has one leaf.
/// Throws InputError on malformed XML (with urdfdom's message), an unknown
/// link (with "did you mean"), a tip not below the base, several leaves and
/// no tip, a planar or floating joint or a mimic joint on the chain, no
/// moving joint, or joint data the chain refuses.
UrdfArm parse_urdf(const std::string& xml, const std::string& source, const std::string& base_link = "",
                   const std::string& tip_link = "", const std::string& field = "arm.urdf",
                   const std::string& field_prefix = "arm.");
/// Reads `path` and parses it; a missing or unreadable file is an InputError naming `field`.
UrdfArm load_urdf(const std::string& path, const std::string& base_link = "", const std::string& tip_link = "",
                  const std::string& field = "arm.urdf", const std::string& field_prefix = "arm.");

}  // namespace varm::io
