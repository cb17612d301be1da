#pragma once
// The actual arm: a serial chain of revolute and prismatic joints in 3D.
//
// Frames (paper numbering: link k and joint k, k = 1..m; joint k sits at the
// start of link k, joint 1 at the base):
//   E_0 = base,  F_k = E_{k-1} * origin_k * motion_k(q_k),  E_k = F_k * Translation(length_k, 0, 0)
// F_k is link k's frame; the link runs along its local x axis from joint k to
// its end E_k. A revolute joint rotates about `axis` (in F_k), a prismatic one
// translates along it. The planar arm of the paper is origin = identity,
// axis = z for every joint.

#include <Eigen/Geometry>
#include <optional>
#include <vector>

namespace varm {

enum class JointType { Revolute, Prismatic };

struct JointLimits {
  double lower;
  double upper;
};

/// One link with the joint at its start. All quantities in SI units.
struct LinkSpec {
  JointType joint = JointType::Revolute;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();      ///< joint axis in F_k, normalised on build
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< joint k placement in E_{k-1}
  double length = 1.0;                                   ///< > 0, along F_k's x axis
  double mass = 0.0;                                     ///< >= 0
  Eigen::Vector3d com = Eigen::Vector3d::Zero();         ///< centre of mass in F_k
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();     ///< about the com, in F_k; symmetric PSD
  std::optional<JointLimits> limits;                     ///< lower < upper
};

/// Immutable, validated description of a serial chain.
class Chain {
 public:
  /// Throws InputError naming "links[k]" (paper numbering) on invalid data:
  /// empty chain, non-finite numbers, zero axis, non-positive length, negative
  /// mass, non-symmetric or indefinite inertia, lower >= upper limits.
  explicit Chain(std::vector<LinkSpec> links,
                 const Eigen::Isometry3d& base = Eigen::Isometry3d::Identity());

  int dof() const { return static_cast<int>(links_.size()); }
  const LinkSpec& link(int index0) const { return links_[static_cast<size_t>(index0)]; }
  const std::vector<LinkSpec>& links() const { return links_; }
  const Eigen::Isometry3d& base() const { return base_; }

  /// True when every joint is revolute about z (or prismatic in the xy plane),
  /// every origin is a rotation about z plus an xy translation and the base is
  /// such a transform too: the arm moves in the xy plane.
  bool is_planar() const { return planar_; }
  /// Planar chains: the angle of link k's origin rotation about z, and of the base's.
  double origin_yaw(int index0) const { return origin_yaw_[static_cast<size_t>(index0)]; }
  double base_yaw() const { return base_yaw_; }

 private:
  std::vector<LinkSpec> links_;
  Eigen::Isometry3d base_;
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
/// joint angles. `limits`, if not empty, has one pair per joint.
Chain make_planar_chain(const std::vector<PlanarLink>& links,
                        const Eigen::Vector2d& base = Eigen::Vector2d::Zero(),
                        const std::vector<JointLimits>& limits = {});

}  // namespace varm
