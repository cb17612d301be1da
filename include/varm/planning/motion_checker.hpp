#pragma once
// The collision questions of a sampling-based planner, asked of a World with
// the final path check's semantics (path_check.hpp), so that every path
// built from its answers passes check_path:
//  - a configuration is valid when its clearance exceeds check.resolution;
//  - a straight joint-space motion a -> b is valid when check_piece accepts
//    it (conservative advancement, stopping at the first sample that fails).
// A concrete class (no virtual calls) that owns its buffers: no query
// allocates. In a spatial world with a sphere model (World::sphere_model) the
// float SphereChecker (sphere_check.hpp) answers first, on spheres that cover
// the exact model, with margin resolution + kFastMotionStep and its motions
// sampled so that every configuration is within kFastMotionStep of point
// motion of a sample (SphereCheckOptions::motion_step): what it accepts the
// exact check accepts too (the spheres hold the model, the float bound is
// inside the margin, and in between no link's distance to a shape and no
// link pair's distance moves more than the step). A configuration it refuses
// is measured exactly. A motion goes to the exact check only when one of its
// ends is refused by the spheres (a start or goal near an obstacle, kept by
// the exact check); from a refused start it hands over to the spheres at the
// first exact sample they accept, when they accept the end (PieceHandoff);
// a motion to an end they refuse is decided by spheres of a smaller margin
// (resolution + kNearMotionStep, samples as dense) when those accept both
// ends, so that only ends within about 3 mm of an obstacle go to check_piece;
// a motion between two configurations clear for the
// spheres is decided by them (the coarse samples of kCoarseMotionStep
// first, its start among them, then the fine ones where those refuse), so
// it may be refused where check_piece would pass it (within about 2 cm of
// an obstacle). Both sample a motion with a margin per link
// (SphereCheckOptions::motion_step): a link that moves little in the motion
// is checked at little more than the resolution (a base link above a
// table), one that moves most at the full margin. The final path check is
// exact whatever answered here.
// Not thread-safe: one checker per thread.

#include <memory>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/sphere_check.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/world.hpp"

namespace varm {

/// m: the fast motion check's step (SphereCheckOptions::motion_step: every
/// configuration of a motion within this much point motion of a sample).
constexpr double kFastMotionStep = 0.004;
/// m: the same for the coarse check that a motion between configurations
/// clear for the spheres meets first, with margin resolution + this (per
/// link k: resolution + B_k / (2 n), at most this times the link's share
/// B_k / max_j B_j; its start checked at those margins too): where it
/// accepts, the fine samples are not needed (a quarter of them far from obstacles).
constexpr double kCoarseMotionStep = 0.016;
/// m: the same for the near check of a motion that ends at a configuration
/// the fine spheres refuse (within resolution + kFastMotionStep of an
/// obstacle) where both ends are clear for spheres at margin resolution +
/// this: it decides such a motion instead of check_piece (whose steps are
/// as short there, each an exact clearance).
constexpr double kNearMotionStep = 0.001;

class MotionChecker {
 public:
  /// Holds references to `arms` and `world`, which must outlive it; the arm
  /// must fit the world (World::require_arm, which the planners call first).
  /// options.collision is not used (the world has its own). `deadline`
  /// bounds every motion check: past it a motion is invalid.
  /// `fast` false: the exact checks alone, even with a sphere model.
  MotionChecker(const VirtualArms& arms, const World& world, const PathCheckOptions& check,
                const Deadline& deadline = {}, bool fast = true);
  ~MotionChecker();
  MotionChecker(const MotionChecker&) = delete;
  MotionChecker& operator=(const MotionChecker&) = delete;

  /// Whether the float sphere checks answer first.
  bool fast() const { return fast_ != nullptr; }

  const VirtualArms& arms() const { return arms_; }
  const World& world() const { return world_; }
  const PathCheckOptions& check() const { return check_; }
  int dof() const { return arms_.dof(); }
  double resolution() const { return check_.resolution; }
  const Deadline& deadline() const { return deadline_; }
  void set_deadline(const Deadline& deadline) { deadline_ = deadline; }

  /// The clearance of q (m values; compute_positions + World's clearance).
  double clearance(const Eigen::VectorXd& q);
  /// clearance(q) > resolution: what check_path asks of every sample
  /// (the spheres first when fast()).
  bool valid(const Eigen::VectorXd& q);
  /// NaN when the spheres accept q (valid, not measured), else clearance(q).
  double screened_clearance(const Eigen::VectorXd& q);
  /// c > resolution, or c NaN: the value motion_valid gives for a
  /// configuration that the spheres accepted without measuring it.
  bool valid_clearance(double c) const { return c > check_.resolution || c != c; }

  /// Whether check_path would accept the straight piece a -> b (a and b
  /// included): b first (a motion into an obstacle fails after one
  /// clearance), then a, then check_piece. False past the deadline.
  bool motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// The same when a's clearance `clearance_a` is known (e.g. kept with a
  /// tree node: one clearance fewer; NaN: a configuration the spheres
  /// accepted); b's clearance goes to *clearance_b when given (-infinity when
  /// the deadline ended the check before it; NaN when the spheres accepted
  /// the motion without measuring it).
  bool motion_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b,
                    double* clearance_b = nullptr);

  /// check_piece alone from a (valid, of clearance `clearance_a`) to b, which
  /// the caller knows to be valid (e.g. a tree node): its last sample.
  bool piece_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b);
  /// A quick test before a motion check: false when a configuration inside
  /// the motion a -> b (at 1/2, then 1/4 and 3/4) touches something, which a
  /// valid motion never does (check_piece keeps its clearance positive
  /// throughout); true says nothing. `buffer` (dof values) holds the samples.
  bool inner_clear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& buffer);

  /// Counters since construction (or reset_counters).
  struct Counters {
    long long configurations = 0;  ///< clearance computations (check_piece's samples included)
    long long motions = 0;         ///< motion checks
    long long motions_valid = 0;   ///< of which valid
    long long fast_configurations = 0;  ///< configurations the spheres answered (motions' samples not counted)
    long long fast_motions = 0;         ///< motions the spheres answered
    long long coarse_motions = 0;       ///< of which the coarse samples accepted
    /// exact motion checks from an end refused by the spheres, finished by
    /// them from the first sample they accept (PieceHandoff, path_check.hpp)
    long long handoffs = 0;
    /// motions to an end refused by the spheres decided by the near spheres
    /// (kNearMotionStep) instead of check_piece
    long long near_motions = 0;
  };
  const Counters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }

 private:
  // Both motion_valid: `a_checked` false when clearance_a was not given (NaN).
  bool motion_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b, double* clearance_b,
                    bool a_checked);
  // check_piece from a (valid, of clearance clearance_a) to b (valid).
  bool piece(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b, bool b_fast);

  const VirtualArms& arms_;
  const World& world_;
  PathCheckOptions check_;
  Deadline deadline_;
  KinematicsData kin_;
  WorldData data_;
  Eigen::VectorXd q_;  // check_piece's sample
  Counters counters_;
  std::unique_ptr<const SphereChecker> fast_;
  std::unique_ptr<const SphereChecker> coarse_;
  std::unique_ptr<const SphereChecker> near_;
  // a -> b (b refused by fast_) by near_ when it accepts both ends: 1 valid,
  // 0 invalid, -1 not decided (check_piece decides).
  int near_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  // The spheres' check of a -> b (a and b clear for fast_): coarse_ first.
  bool fast_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
};

}  // namespace varm
