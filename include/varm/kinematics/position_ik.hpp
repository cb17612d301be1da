#pragma once
// Positional inverse kinematics to a target: the virtual-arm step
// (PrioritySolver, eq. 11-14 per level) iterated from a seed until the tip
// reaches a position (and optionally an orientation) within a tolerance, with
// the joint limits held by every iterate, a line search on the error, random
// restarts within the limits and a time limit. The virtual points of the arms
// may hold a posture at lower priority levels.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

enum class PositionIkStatus {
  Solved,     ///< the tip is within the tolerance, checked by an independent forward kinematics
  NotSolved,  ///< the time limit or the restarts ran out first (the best iterate is returned)
};
std::string to_string(PositionIkStatus status);

struct PositionIkOptions {
  /// Position error (m, Euclidean) and orientation error (rad, angle of the
  /// rotation between target and tip) both at most this for Solved.
  double tolerance = 1e-5;
  /// Wall-clock limit of one solve (s, steady_clock, checked every iteration);
  /// infinity: none (then max_restarts bounds the work).
  double time_limit = 0.005;
  /// Iterations of one attempt (from the seed or from a restart) at most.
  int max_iterations = 100;
  /// Random restarts after the attempt from the seed at most; 0: none.
  int max_restarts = 1000;
  /// Seed of the std::mt19937 drawing restart configurations (uniform within
  /// the limits; joints without limits within [-pi, pi] or, prismatic, [-1, 1] m).
  unsigned random_seed = 0;
  /// Level of each virtual point (arms' points before the end-point, in order),
  /// each >= 2; empty: all at level 2. The tip is level 1.
  std::vector<int> point_levels;
  /// Rank decision and how the limits are held in a step: Hard (and Hold), by
  /// PrioritySolver's active set, LimitMode::Hold (a joint the step carries
  /// past a bound is held at it, the step taken again with the others; no
  /// task scaling, which made Newton stall); Clamp, each joint clipped; Off,
  /// not at all. In every mode each iterate is clamped into the limits.
  SolverOptions solver;
};

/// A target of the tip (the arms' actual end-point), in the base (world) frame.
struct IkTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< planar arms: z is ignored
  /// Orientation of the tip frame; planar arms: a rotation about z (phi).
  /// Requires rotation axes in the arms' task (planar: rz; spatial: rx, ry, rz).
  std::optional<Eigen::Matrix3d> orientation;
  /// Posture: 3 x (n - 1) desired positions of the virtual points; empty: each
  /// holds its position at the seed (of the current attempt).
  Eigen::Matrix3Xd posture;
};

struct PositionIkResult {
  PositionIkStatus status = PositionIkStatus::NotSolved;
  Eigen::VectorXd q;              ///< m joint values, always within the joint limits
  double position_error = 0.0;    ///< m, at q, by an independent forward kinematics
  /// rad, at q; NaN when the target has no orientation.
  double orientation_error = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;             ///< over all attempts
  int restarts = 0;               ///< random restarts taken
  bool time_limit_reached = false;
  double time_s = 0.0;            ///< wall-clock time of the solve
};

/// Solver object: every buffer is sized at construction from the arms; solve()
/// allocates nothing on the heap when result.q already has m entries.
/// Rows of the step: level 1 the tip's position axes of arms.task() (and its
/// rotation axes when the target has an orientation); the virtual points'
/// position axes at their levels. Throws InputError on bad options
/// ("tolerance": finite > 0, "time_limit": > 0, "max_iterations": >= 1,
/// "max_restarts": >= 0, "point_levels": one level >= 2 per virtual point),
/// and "task" when the task lacks a position axis (x, y; spatial also z).
class PositionIk {
 public:
  explicit PositionIk(const VirtualArms& arms, const PositionIkOptions& options = {});
  ~PositionIk();
  PositionIk(PositionIk&&) noexcept;
  PositionIk& operator=(PositionIk&&) noexcept;

  /// Solves from `seed` (m values, clamped into the limits; empty: middle_of_limits()).
  /// Throws InputError naming "target.position" (not finite or beyond
  /// ±1e6 m), "target.orientation" (the task has no rotation axes, not a
  /// rotation, or not about z on a planar arm), "posture" (not n - 1
  /// finite columns within ±1e6 m) or "seed" (neither empty nor m finite values).
  void solve(const IkTarget& target, const Eigen::Ref<const Eigen::VectorXd>& seed,
             PositionIkResult& result);
  PositionIkResult solve(const IkTarget& target, const Eigen::Ref<const Eigen::VectorXd>& seed);
  PositionIkResult solve(const IkTarget& target);  ///< from middle_of_limits()

  /// The middle of each joint's limits (0 for a joint without limits).
  const Eigen::VectorXd& middle_of_limits() const { return middle_; }
  const VirtualArms& arms() const;
  const PositionIkOptions& options() const { return options_; }
  /// True when targets may have an orientation (the task has rotation axes).
  bool supports_orientation() const;

 private:
  struct Impl;
  PositionIkOptions options_;
  Eigen::VectorXd middle_;
  std::unique_ptr<Impl> impl_;
};

/// Errors of a tip pose against a target (independent of the solver's
/// buffers): |p_target - p_tip| and the angle of R_target R_tip^T. For planar
/// arms only x, y and the rotation about z count. orientation_error is NaN when
/// the target has none.
struct PoseError {
  double position = 0.0;
  double orientation = std::numeric_limits<double>::quiet_NaN();
};
PoseError pose_error(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const IkTarget& target);

}  // namespace varm
