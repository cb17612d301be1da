#pragma once
// The collision questions of a sampling-based planner, asked of a World with
// the final path check's semantics (path_check.hpp), so that every path
// built from its answers passes check_path:
//  - a configuration is valid when its clearance exceeds check.resolution;
//  - a straight joint-space motion a -> b is valid when check_piece accepts
//    it (conservative advancement, stopping at the first sample that fails).
// A concrete class (no virtual calls) that owns its buffers: no query
// allocates. The exact path (World's clearance, check_piece) is the default
// and the certificate; a fast conservative pre-check (e.g. a float SIMD
// sphere checker) may later reject before it, never accept in its place.
// Not thread-safe: one checker per thread.

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/world.hpp"

namespace varm {

class MotionChecker {
 public:
  /// Holds references to `arms` and `world`, which must outlive it; the arm
  /// must fit the world (World::require_arm, which the planners call first).
  /// options.collision is not used (the world has its own). `deadline`
  /// bounds every motion check: past it a motion is invalid.
  MotionChecker(const VirtualArms& arms, const World& world, const PathCheckOptions& check,
                const Deadline& deadline = {});

  const VirtualArms& arms() const { return arms_; }
  const World& world() const { return world_; }
  const PathCheckOptions& check() const { return check_; }
  int dof() const { return arms_.dof(); }
  double resolution() const { return check_.resolution; }
  const Deadline& deadline() const { return deadline_; }
  void set_deadline(const Deadline& deadline) { deadline_ = deadline; }

  /// The clearance of q (m values; compute_positions + World's clearance).
  double clearance(const Eigen::VectorXd& q);
  /// clearance(q) > resolution: what check_path asks of every sample.
  bool valid(const Eigen::VectorXd& q) { return valid_clearance(clearance(q)); }
  bool valid_clearance(double c) const { return c > check_.resolution; }

  /// Whether check_path would accept the straight piece a -> b (a and b
  /// included): b first (a motion into an obstacle fails after one
  /// clearance), then a, then check_piece. False past the deadline.
  bool motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
  /// The same when a's clearance `clearance_a` is known (e.g. kept with a
  /// tree node: one clearance fewer); b's clearance goes to *clearance_b
  /// when given (-infinity when the deadline ended the check before it).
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
  };
  const Counters& counters() const { return counters_; }
  void reset_counters() { counters_ = {}; }

 private:
  // check_piece from a (valid, of clearance clearance_a) to b (valid).
  bool piece(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b);

  const VirtualArms& arms_;
  const World& world_;
  PathCheckOptions check_;
  Deadline deadline_;
  KinematicsData kin_;
  WorldData data_;
  Eigen::VectorXd q_;  // check_piece's sample
  Counters counters_;
};

}  // namespace varm
