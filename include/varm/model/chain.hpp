#pragma once
// The actual arm: a serial chain of revolute and prismatic joints in 3D.
//
// Frames (paper numbering: link k and joint k, k = 1..m; joint k sits at the
// start of link k, joint 1 at the base):
//   E_0 = base,  F_k = E_{k-1} * origin_k * motion_k(q_k),  E_k = F_k * Translation(length_k, 0, 0)
// and the tip frame E_m * tip. F_k is link k's frame. Link k's segment runs
// from F_k's origin to joint k+1's origin before its motion, E_k * origin_{k+1}
// (the last link's: to the tip's origin); it has zero length where two joints
// meet. A revolute joint rotates about `axis` (in F_k), a prismatic one
// translates along it. The planar arm of the paper is origin = identity, tip =
// identity, axis = z for every joint; a URDF chain is length = 0 everywhere,
// with each joint's placement (fixed joints folded in) in origin_k.

#include <Eigen/Geometry>
#include <Eigen/StdVector>
#include <limits>
#include <optional>
#include <vector>

namespace varm {

enum class JointType { Revolute, Prismatic };

/// Position limits (rad for a revolute joint, m for a prismatic one), finite, lower < upper.
struct JointLimits {
  double lower;
  double upper;
  /// Largest |dq/dt| (rad/s or m/s), > 0; infinite when none is given.
  double velocity = std::numeric_limits<double>::infinity();
};

/// One link with the joint at its start. All quantities in SI units.
struct LinkSpec {
  JointType joint = JointType::Revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();      ///< joint axis in F_k, normalised on build
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< joint k placement in E_{k-1}
  double length = 1.0;                                   ///< >= 0, along F_k's x axis
  double mass = 0.0;                                     ///< >= 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< centre of mass in F_k
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     ///< about the com, in F_k; symmetric PSD
  std::optional<JointLimits> limits;                     ///< lower < upper
};

/// Immutable, validated description of a serial chain.
class Chain {
 public:
  /// Throws InputError naming "links" (an empty chain), "links[k].<part>" (k
  /// from 1: axis, origin, length, mass, com, inertia, limits) on invalid
  /// data: non-finite numbers, a zero axis, a rotation that is not one, a
  /// negative length or mass, a non-symmetric or indefinite inertia, limits
  /// that are not finite with lower < upper, a velocity limit not > 0, lengths,
  /// translations or the reach (sum of the lengths and origin translations)
  /// beyond ±1e6 m (kMaxCoordinate); "base" or "tip" when that transform is
  /// not rigid and finite within ±1e6 m (the tip: also the reach with it).
  explicit Chain(std::vector<LinkSpec> links,
                 const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity(),
                 const Eigen::Isometry3d& tip = Eigen::Isometry3d::Identity());

  int dof() const { return static_cast<int>(links_.size()); }
  /// Accessors by 0-based index take 0 <= index0 < dof() (not checked).
  const LinkSpec& link(int index0) const { return links_[static_cast<size_t>(index0)]; }
  const std::vector<LinkSpec>& links() const { return links_; }
  const Eigen::Isometry3d& base() const { return base_; }
  /// The tip frame (the actual end-point's) in E_m.
  const Eigen::Isometry3d& tip() const { return tip_; }
  /// End of link k's segment (0-based), in F_k: (length_k, 0, 0) plus the next
  /// joint's origin translation, or the tip's for the last link.
  const Eigen::Vector3d& segment_end(int index0) const { return segment_ends_[static_cast<size_t>(index0)]; }
  double segment_length(int index0) const { return segment_lengths_[static_cast<size_t>(index0)]; }

  /// True when every joint is revolute about z (or prismatic in the xy plane),
  /// every origin is a rotation about z plus an xy translation and the base and
  /// tip are such transforms too: the arm moves in the xy plane.
  bool is_planar() const { return planar_; }
  /// Planar chains: the angle of link k's origin rotation about z, and of the base's.
  double origin_yaw(int index0) const { return origin_yaw_[static_cast<size_t>(index0)]; }
  double base_yaw() const { return base_yaw_; }

 private:
  std::vector<LinkSpec> links_;
  Eigen::Isometry3d base_;
  Eigen::Isometry3d tip_;
  std::vector<Eigen::Vector3d, Eigen::aligned_allocator<Eigen::Vector3d>> segment_ends_;
  std::vector<double> segment_lengths_;
  bool planar_ = false;
  std::vector<double> origin_yaw_;
  double base_yaw_ = 0.0;
};

/// One link of a planar arm as in the scenario file's `arm.planar.links`.
struct PlanarLink {
  double length = 1.0;
  double mass = 0.0;
  double com = 0.0;      ///< distance of the centre of mass from the joint, along the link
  double inertia = 0.0;  ///< about the centre of mass, about z
};

/// Planar arm of the paper: links along x, revolute joints about z, relative
/// joint angles; lengths and com in m, mass in kg, inertia in kg m^2.
/// `limits`, if not empty, has one pair per joint (else InputError naming
/// "limits"); the rest is validated by Chain (InputError naming "links[k]...").
Chain make_planar_chain(const std::vector<PlanarLink>& links,
                        const Eigen::Vector2d& base = Eigen::Vector2d::Zero(),
                        const std::vector<JointLimits>& limits = {});

}  // namespace varm
