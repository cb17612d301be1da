#pragma once
// Lengths of a joint-space path, for comparing planners: in joint space, and
// of the end-point's trace in the task space (the straight joint-space
// pieces sampled finely, since the end-point moves on a curve between them).

#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

/// Sum of |q_{i+1} - q_i| (Euclidean, rad for revolute joints); 0 for fewer than two waypoints.
double joint_path_length(const std::vector<Eigen::VectorXd>& path);
/// Per joint k, the sum of |q_{i+1}[k] - q_i[k]|: how far each joint travels
/// (size of the first waypoint; empty for an empty path).
Eigen::VectorXd joint_path_lengths(const std::vector<Eigen::VectorXd>& path);

/// Length of the end-point's trace, m: every piece is sampled so that no
/// point of the arm moves more than `spacing` (> 0, m) between samples
/// (motion_bound of path_check.hpp).
double end_point_path_length(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                             double spacing = 0.002);

/// Buffers of end_point_piece_length, sized once.
struct TraceWorkspace {
  explicit TraceWorkspace(const VirtualArms& arms);
  KinematicsData data;
  Eigen::VectorXd q;
  /// Per link: planar revolute chains, its rotating vector and its turn per
  /// sample; spatial chains, per revolute joint the (cos, sin) of its angle
  /// at the current sample and of its turn per sample.
  Eigen::Matrix2Xd link, turn;
  bool rotating = false;        ///< the chain is planar with revolute joints only
  /// end_point_piece_length_adaptive's segments still to refine (depth first):
  /// [t0, t0 + 2^-depth] of the piece, its end-points and its chord; in
  /// `pending_rot`, per segment s the (cos, sin) of every joint at t0
  /// (columns s dof ..), and in `half_turn`, per depth d the (cos, sin) of
  /// every joint's motion over 2^-(d+1) (columns d dof ..).
  struct Segment {
    double t0 = 0.0, chord = 0.0;
    int depth = 0;
    Eigen::Vector3d p0, p1;
  };
  static constexpr int kMaxDepth = 48;
  std::array<Segment, kMaxDepth + 2> pending;
  Eigen::Matrix2Xd pending_rot, half_turn;
};

/// The end-point's trace along one straight piece a -> b, sampled as
/// end_point_path_length samples it; it stops as soon as the length exceeds
/// `limit` (and returns that partial length, > limit). Allocates nothing.
/// On a planar chain of revolute joints every link angle is linear in the
/// piece's parameter, so the end-point is a sum of vectors turning at
/// constant rates: each sample turns them (no trigonometry) instead of
/// running the forward kinematics. On a spatial chain each revolute joint's
/// rotation is turned by a constant rotation per sample in the same way, and
/// only the frames up to the end-point's link are composed.
double end_point_piece_length(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double spacing, TraceWorkspace& ws,
                              double limit = std::numeric_limits<double>::infinity());

/// The end-point's trace along a -> b sampled adaptively: the piece is cut
/// into segments of at most 8 `spacing` of motion bound (motion_bound of
/// path_check.hpp), and a segment of more than `spacing` is halved again
/// while its two halves' chords h exceed its own chord c by more than
/// `tolerance` (> 0) times h. A smooth trace's length is then within about
/// tolerance / 3 of the polygon's (the error of a chord falls with the square
/// of its length, so L ~ h + (h - c) / 3); where the end-point moves on a
/// straight line or an arc of small turn, a few samples do what
/// end_point_piece_length's fixed ones do. The result is the length of a
/// polygon inscribed in the trace (at least the chord |x(b) - x(a)|, at most
/// the trace's length) whose vertices include those of every coarser one:
/// the running sum of the taken segments and the pending chords only grows,
/// and the sampling stops once it exceeds `limit` (returning it, > limit).
/// Allocates nothing.
double end_point_piece_length_adaptive(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                       double spacing, double tolerance, TraceWorkspace& ws,
                                       double limit = std::numeric_limits<double>::infinity());

}  // namespace varm
