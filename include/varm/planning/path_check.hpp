#pragma once
// The final check of a whole path, independent of the planner that made it:
// every waypoint and the straight joint-space motion between consecutive
// waypoints, sampled so finely that nothing can slip through. For planar arms
// among planar obstacles, and for spatial arms (ArmCollisionModel) among 3D
// shapes: the same conservative advancement with the motion bound of each.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

struct PathCheckOptions {
  /// Checks are spaced by the motion of the arm's points, in metres (> 0).
  /// The motion from q to q + dq is bounded by sum_k |dq_k| R_k, R_k the reach
  /// of the links beyond joint k. After a configuration of clearance c the next
  /// check is max(resolution, (c - resolution) / 2) of motion further
  /// (conservative advancement), so no point moves more than that between two
  /// checks. A path passes only when every check has a clearance above
  /// `resolution`: any configuration in between is then within half the
  /// spacing of a checked one, and its link-obstacle and link-link clearances
  /// stay positive (a link pair's distance changes by at most twice the motion).
  /// Spatial checks advance per distance: the first step (c + resolution) /
  /// (2 B) of the piece (c: the clearance of its start, B: the arm-wide
  /// bound), then each link-shape distance c_k of link k allows
  /// (c_k + resolution) / B_k and each link pair's c_ij
  /// (c_ij + resolution) / (B_i + B_j) (B_k: LinkMotionBounds on the piece,
  /// <= the arm-wide bound; a distance whose links do not move allows any),
  /// the step the least: between two samples a distance of rate L is at
  /// least (c0 + c1 - L ds) / 2 > 0 when c1 > resolution (path_check.cpp).
  double resolution = 0.002;
  /// Planar checks only: a spatial check takes the link radii and the link
  /// pairs from its ArmCollisionModel.
  CollisionOptions collision;
};

/// Samples between two polls of a check's deadline (its `deadline`
/// parameter; past it the check gives up, PathCheckResult::timed_out, never
/// collision-free then): the check overruns it by at most that many
/// clearance computations.
constexpr int kClockEvery = 32;

/// The smallest check resolution that means something for `arms`: 1e-9 of
/// its size (link lengths, origin offsets and prismatic limits summed, at
/// least 1 m). Below it the clearances are rounding noise and a piece would
/// need more samples than s has values: check_piece and check_path raise a
/// smaller PathCheckOptions::resolution to it, and the planners refuse it
/// (InputError naming "planner.check_resolution").
double min_check_resolution(const VirtualArms& arms);

/// What the rounding of joint values near configuration q can do: half the
/// spacing of doubles at each |q_k| (a revolute joint without limits: at
/// |q_k| + 2 pi, as the planners that wrap it to [-pi, pi] shift their path
/// back by multiples of 2 pi), through the motion bound below.
struct JointRounding {
  double motion = 0.0;   ///< m: the bound of the arm's points' motion from all of it
  int joint = -1;        ///< 0-based: the joint whose rounding moves them most (-1: none)
  double spacing = 0.0;  ///< the spacing of doubles at that joint's value
  double value = 0.0;    ///< that joint's value in q
};
JointRounding joint_rounding(const VirtualArms& arms, const Eigen::VectorXd& q);

/// The check of a planner's start (the field "start"): refused when
/// joint_rounding may move the end-point as far as the goal `tolerance` (a
/// path planned there, or wrapped and shifted back, ends where rounding puts
/// it). `ok` false: `expected` and `found` are the refusal's phrases.
struct StartPrecision {
  bool ok = true;
  std::string expected, found;
};
StartPrecision start_precision(const VirtualArms& arms, const Eigen::VectorXd& start, double tolerance);

/// What check_path finds, planar or spatial (planar: z = 0 in the points of `nearest`).
struct PathCheckResult {
  bool collision_free = false;
  /// Smallest clearance over all checked configurations (metres; <= 0 when one
  /// collides; +infinity when there is nothing to collide with).
  double min_clearance = 0.0;
  int first_bad_piece = -1;  ///< piece w -> w+1 (0-based w) where the check failed, or -1
  int checks = 0;            ///< configurations checked
  double min_clearance_last = 0.0;  ///< clearance of the last checked configuration
  bool timed_out = false;    ///< the deadline ended the check before its end
  /// What set min_clearance: the link and the obstacle or other link nearest
  /// there (link -1 when nothing was measured or the configuration was not
  /// finite).
  ArmClearance nearest;
  /// Where along the path: waypoint index (0-based, as in the path) plus the
  /// fraction of the piece to the next waypoint (4.25: a quarter of the way
  /// from waypoint 4 to 5); -1 when no configuration was checked.
  double nearest_at = -1.0;
};

/// What set a check's min_clearance, for messages: "link 3 to obstacles[2]",
/// "links 2 and 4" (1-based), or "" when nothing did.
std::string describe_nearest(const PathCheckResult& result);

/// What check_path finds on one straight piece a -> b (a not included).
/// A check_piece may hand the rest of its piece to a faster check: at a
/// sample q before b whose clearance is above `above`, accept(context, q)
/// true ends the exact samples there (PieceCheckResult::handed_off, q left
/// in the check's q workspace). The caller then owes the check of q -> b;
/// when that check guarantees every configuration of q -> b a clearance
/// above the resolution (the SphereChecker with a margin of resolution +
/// motion_step), check_path's samples of a -> b beyond s pass too, so the
/// piece passes check_path: up to s its samples are these ones.
struct PieceHandoff {
  double above = 0.0;
  bool (*accept)(const void* context, const Eigen::VectorXd& q) = nullptr;
  const void* context = nullptr;
};

struct PieceCheckResult {
  bool collision_free = false;  ///< every sample has a clearance above the resolution
  /// Smallest clearance over the samples checked (+infinity when none was).
  double min_clearance = 0.0;
  double end_clearance = 0.0;   ///< of the last sample checked (b when all were)
  double last_free = 0.0;       ///< fraction s in (0, 1] of the last sample that passed, 0 when none did
  int checks = 0;               ///< samples checked
  bool timed_out = false;       ///< the deadline ended the piece (then not collision-free)
  ArmClearance nearest;         ///< what set min_clearance (link -1 when no sample was checked; planar: z = 0)
  double nearest_s = 0.0;       ///< fraction s of the piece where it was set
  /// Fraction s of the sample where a PieceHandoff took the rest, -1 when none did.
  double handed_off = -1.0;
};

// The samples of a piece (check_piece of world.hpp, and the spatial one
// below) from a (whose clearance is `clearance_a`: the first step is
// arm-wide, from it) to b, by conservative advancement (per link in space,
// see PathCheckOptions::resolution); the last sample is b itself, so a piece's verdict depends on
// a and b alone and a path passes check_path exactly when its first waypoint
// and every piece pass. With `stop_at_failure` it stops at the first sample
// that fails (what a motion validator needs); check_path measures the whole
// piece. Each sample advances s by at least one unit in its last place, and
// the deadline is polled every kClockEvery samples. a and b must be finite.
// check_path throws nothing; non-finite waypoints fail it; its first
// waypoint is always checked; past the deadline it stops with timed_out (and
// min_clearance over what it checked).

/// The bound of the largest point motion between configurations qa and qb (see
/// PathCheckOptions::resolution).
double motion_bound(const VirtualArms& arms, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb);

// Spatial arms among 3D shapes: the same check, with the clearance of
// arm_clearance_3d and the motion bound below. options.collision is not used.

/// The bound of the largest motion of any point of the model's primitives
/// (surfaces included) between configurations qa and qb of `arms`' chain,
/// along the straight joint-space motion: sum_k |dq_k| R_k, R_k the reach of
/// the primitives beyond joint k from its origin (1 for a prismatic joint).
double motion_bound(const VirtualArms& arms, const ArmCollisionModel& model, const Eigen::VectorXd& qa,
                    const Eigen::VectorXd& qb);

/// The nearest pair of configuration q (compute_positions + arm_clearance_3d).
ArmClearance configuration_nearest(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                                   const Eigen::VectorXd& q, KinematicsData& data, ArmCollisionData& work);

/// check_piece for a spatial arm: `data`, `work` and `q` are workspaces; allocates nothing.
PieceCheckResult check_piece(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                             const Eigen::VectorXd& a, const Eigen::VectorXd& b, double clearance_a,
                             const PathCheckOptions& options, bool stop_at_failure, KinematicsData& data,
                             ArmCollisionData& work, Eigen::VectorXd& q, const Deadline& deadline = {},
                             const PieceHandoff* handoff = nullptr);

/// check_path for a spatial arm (`model` built on arms.chain()).
PathCheckResult check_path(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                           const std::vector<Eigen::VectorXd>& path, const PathCheckOptions& options = {},
                           const Deadline& deadline = {});

}  // namespace varm
