#pragma once
// Vectorized validity checks of a sphere model (issue 29, "Vectorized
// checking"; VAMP, Thomason et al., ICRA 2024): forward kinematics of the
// sphere centres and the sphere-shape and sphere-sphere tests in float, for
// W configurations at once in SIMD lanes (structure of arrays, W = 8 with
// AVX2, else one at a time), with early exit at the first hit and nothing
// allocated. A float answer is never a certificate (the exact path check
// is): it is conservative, so that a planner built on it finds paths that
// the exact check of the same sphere model accepts.
//
// Conservative in float: every sphere radius is inflated by float_bound(),
//   eps = 64 (m + 4) 2^-24 S,
// S the scene's size: |base| + the lengths and origin translations of the
// links + the largest link reach + the prismatic joints' limits, plus the
// largest |coordinate| + size of a shape, the margin and the largest radius.
// The float forward kinematics moves a point by at most about 20 (m + 1)
// units in the last place of S (each of m + 1 rigid compositions adds ~20
// roundings of numbers <= S, the float sin/cos <= 2e-7 rad, the
// reduction of q to [-pi, pi] is exact in double); the tests add a few more;
// 64 (m + 4) covers both with room to spare. Hence (checked by the tests):
//   valid(q) true  =>  the exact clearance (arm_clearance_3d) of the same
//                      sphere model is > margin;
//   exact clearance > margin + 4 eps  =>  valid(q) true.
//
// Shapes: spheres, boxes, capsules, cylinders and planes exactly; a cone by
// its enclosing cylinder (same centre, axis, radius and length); a mesh by
// its bounding box, and then supported() is false: the answers stay
// conservative but coarse, and a caller should use the exact checker.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/chain.hpp"

namespace varm {

struct SphereCheckOptions {
  /// A configuration is valid when every checked pair's clearance is above
  /// this (m, finite, in [0, 1e3]).
  double margin = 0.0;
  /// motion_valid samples a motion so that every configuration of it is
  /// within this much point motion of a sample (m, finite, in [1e-6, 1e3]),
  /// and checks each link and each link pair at a margin of its own. With
  /// B_k link k's bound over the motion (LinkMotionBounds, arm_collision.hpp)
  /// it takes n = max(1, ceil(max_k B_k / (2 motion_step))) samples: link k
  /// moves at most x_k = B_k / n <= 2 motion_step between two, and every
  /// configuration in between is within half a sample interval of a sample,
  /// where link k has moved at most x_k / 2. Its spheres are checked against
  /// the shapes with margin
  ///   m_k = max(0, margin - motion_step + x_k / 2)   (<= margin),
  /// so that its clearance to a shape in between is > m_k - x_k / 2 >=
  /// margin - motion_step. A link pair i < j is checked at its relative
  /// motion: their distance moves only with the joints i+1 .. j (the joints
  /// before move both links together), whose bound P_ij on link j (as
  /// LinkMotionBounds, the sums over those joints alone; <= B_j) gives the
  /// pair's margin max(0, margin - motion_step + P_ij / (2 n)) (<= margin), and
  /// in between its distance is > margin - motion_step likewise. So with
  /// margin >= resolution + motion_step, motion_valid(a, b) true (a valid, or
  /// checked with check_start) implies that check_piece (path_check.hpp)
  /// with that resolution passes a -> b on the same sphere model. A link
  /// that hardly moves (the base links in a motion of the wrist) is checked
  /// at about margin - motion_step.
  double motion_step = 0.005;
  /// The portable kernel even when the CPU has AVX2 (tests, benchmarks).
  bool force_scalar = false;
};

/// Immutable checker of one chain's sphere model among fixed shapes.
class SphereChecker {
 public:
  /// `model` built on `chain` (m lists) with sphere primitives only.
  /// Throws InputError naming "arm.collision" (not m lists, or more than 512
  /// spheres and links in all), "arm.collision[k]" (k from 1: a primitive
  /// that is not a sphere), "sphere_check.margin" or
  /// "sphere_check.motion_step" (out of range).
  SphereChecker(const Chain& chain, const ArmCollisionModel& model, const Shapes& shapes,
                const SphereCheckOptions& options = {});
  ~SphereChecker();
  SphereChecker(const SphereChecker&) = delete;
  SphereChecker& operator=(const SphereChecker&) = delete;
  SphereChecker(SphereChecker&&) noexcept;
  SphereChecker& operator=(SphereChecker&&) noexcept;

  /// False when a shape was replaced by a coarse enclosure (a mesh by its box).
  bool supported() const { return supported_; }
  /// Configurations per kernel call: 8 with the AVX2 kernel, 1 with the portable one.
  int lanes() const { return lanes_; }
  bool simd() const { return lanes_ > 1; }
  int dof() const { return dof_; }
  int num_spheres() const { return num_spheres_; }
  /// The sphere pairs checked for self-collision.
  int num_sphere_pairs() const;
  double float_bound() const { return eps_; }
  const SphereCheckOptions& options() const { return options_; }

  /// Whether configuration q (dof entries) is valid: every sphere's clearance
  /// to every shape, and of every sphere pair of the model's self pairs, above
  /// the margin (inflated by float_bound()). Non-finite q: false. Runs the
  /// portable kernel (one lane); allocates nothing.
  bool valid(const Eigen::Ref<const Eigen::VectorXd>& q) const;
  /// Columns of qs (dof x n, n <= 64) at once, lanes() at a time: bit i of
  /// the result set when column i is valid (as valid()). Allocates nothing.
  std::uint64_t valid_batch(const Eigen::Ref<const Eigen::MatrixXd>& qs) const;
  /// The straight joint motion a -> b: valid at motion_samples(a, b)
  /// configurations a + (i / n)(b - a), i = 1..n (b itself last), or i = 0..n
  /// with check_start (a assumed checked otherwise: valid() implies it), each
  /// at the motion's margins per link (motion_margins; SphereCheckOptions::
  /// motion_step), lanes() at a time in VAMP's rake order (the first call
  /// spreads its lanes over the whole motion), stopping at the first that is
  /// not valid. False when a or b is not finite or n would exceed 1e9.
  /// Allocates nothing.
  bool motion_valid(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                    bool check_start = false) const;
  /// The margins m_k of motion_valid(a, b) against the shapes, link by link,
  /// into out (dof entries; SphereCheckOptions::motion_step). False (out
  /// unchanged) when motion_valid would refuse a -> b as not finite or too long.
  /// Allocates nothing.
  bool motion_margins(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                      Eigen::Ref<Eigen::VectorXd> out) const;
  /// n = max(1, ceil(max_k B_k / (2 motion_step))), B_k the LinkMotionBounds
  /// of a -> b on this model (SphereCheckOptions::motion_step); -1 when it is
  /// not finite or above 1e9.
  std::int64_t motion_samples(const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b) const;

 private:
  struct Impl;  // the float model (sphere_check.cpp)
  // motion_samples(a, b), and B_k into bounds (dof entries).
  std::int64_t motion_plan(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                           double* bounds) const;

  SphereCheckOptions options_;
  int dof_ = 0;
  int num_spheres_ = 0;
  int lanes_ = 1;
  bool supported_ = true;
  double eps_ = 0.0;
  std::unique_ptr<const Impl> impl_;
};

}  // namespace varm
