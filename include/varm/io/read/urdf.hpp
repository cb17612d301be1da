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
// link 7): its mass and inertia are folded into link k. Links hanging from it
// through moving joints that are not on the chain (the Panda's fingers, on
// prismatic and mimic joints) ride on link k at their `joint_values` (default:
// 0 clamped into the joint's limits; a mimic joint follows its master with
// multiplier and offset): their collision elements are link k's too (their
// mass is not folded). The same holds for the base: base_link and what hangs
// from it before joint 1. Every walk of the tree is iterative (any depth).

#include <map>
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

/// A link whose collision elements no chain link (nor the base) carries.
struct UrdfLeftOut {
  std::string link;    ///< the URDF link
  std::string reason;  ///< why, for messages and JSON
};

/// A moving joint off the chain (a finger) and the value it was placed at.
struct UrdfJointValue {
  std::string name;    ///< URDF joint name
  double value = 0.0;  ///< rad or m
  std::string mimics;  ///< the master joint of a mimic joint, else ""
};

/// Where a URDF link of a rigid body lies: its frame in the body's frame
/// (F_k, or base_link's), and whether only fixed joints lead to it (else it
/// rides on moving joints off the chain, at their joint_values).
struct UrdfLinkFrame {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  bool fixed = true;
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
  /// m: L_k first, then the links hanging from it through fixed joints
  /// only, then those it carries through moving joints off the chain (the
  /// Panda's link 7: panda_link7, panda_link8, panda_hand_tcp, panda_hand,
  /// panda_leftfinger, panda_rightfinger).
  std::vector<std::vector<std::string>> link_names;
  std::vector<std::string> base_link_names;          ///< base_link first, then what it carries (as link_names)
  std::vector<std::vector<UrdfLinkFrame>> link_frames;  ///< m, parallel to link_names: each link's frame in F_k
  std::vector<UrdfLinkFrame> base_link_frames;          ///< parallel to base_link_names, in base_link's frame
  std::vector<bool> continuous;                      ///< m: a continuous joint (no position limits)
  std::vector<double> velocity_limits;               ///< m: rad/s or m/s (URDF <limit velocity>; inf if absent)
  std::vector<double> effort_limits;                 ///< m: N m or N (URDF <limit effort>; inf if absent)
  std::vector<std::vector<UrdfCollision>> collisions;  ///< m: of link_names[k], in F_k (at joint_values)
  std::vector<UrdfCollision> base_collisions;        ///< of base_link_names, in base_link's frame
  std::vector<UrdfJointValue> joint_values;          ///< every moving joint off the chain that places a link, by name
  /// Links with <collision> elements that no chain link or the base carries
  /// (not below base_link, or behind a floating or planar joint, or a joint
  /// mimicking a chain joint), by name.
  std::vector<UrdfLeftOut> left_out;

  int dof() const { return static_cast<int>(links.size()); }
  /// The general chain: links, base identity, tip.
  Chain chain() const;
};

/// Parses URDF text. `field` names the file in messages ("arm.urdf"); the
/// base and tip errors name `field_prefix` + "base_link" / "tip_link"
/// ("arm.base_link"), a joint value `field_prefix` + "joint_values.<name>".
/// An empty base_link means the URDF's root; an empty tip_link is allowed
/// only when the tree below the base has one leaf. `joint_values`: values of
/// moving joints off the chain, by URDF joint name.
/// Throws InputError on malformed XML (with urdfdom's message), any error
/// urdfdom logs, or a <collision> element urdfdom dropped (naming the link
/// and the element), an unknown link (with "did you mean"), a tip not below
/// the base, several leaves and no tip, a planar or floating joint or a mimic
/// joint on the chain, no moving joint, an axis, origin or collision number
/// out of range (beyond ±1e6, a zero axis: naming the joint or link), joint
/// data the chain refuses, or a joint value that is not of a moving joint off
/// the chain (did you mean), of a mimic joint, or outside the joint's limits.
UrdfArm parse_urdf(const std::string& xml, const std::string& source, const std::string& base_link = "",
                   const std::string& tip_link = "", const std::string& field = "arm.urdf",
                   const std::string& field_prefix = "arm.",
                   const std::map<std::string, double>& joint_values = {});
/// The text of a robot description file (URDF, SRDF) at `path`: at most
/// kMaxInputBytes, read so that a device without end is refused. InputError
/// naming `field` ("a readable <what>") for a missing, looping, unreadable or
/// oversized file.
std::string read_description_file(const std::string& path, const std::string& field, const std::string& what);
/// Reads `path` and parses it; a missing or unreadable file is an InputError naming `field`.
UrdfArm load_urdf(const std::string& path, const std::string& base_link = "", const std::string& tip_link = "",
                  const std::string& field = "arm.urdf", const std::string& field_prefix = "arm.",
                  const std::map<std::string, double>& joint_values = {});

}  // namespace varm::io
