#pragma once
// Timing a path: the joint-space path of a plan made a trajectory a robot
// controller can run, within per-joint velocity, acceleration and (optionally)
// jerk limits. The time-optimal method follows Kunz and Stilman, "Time-Optimal
// Trajectory Generation for Path Following with Bounded Acceleration and
// Velocity" (RSS 2012): circular blends of bounded deviation at the waypoints,
// then the fastest profile s(t) along the blended path by phase-plane
// integration between switching points. The baseline stops at every waypoint
// with a trapezoidal (or triangular) velocity profile per straight piece.

#include <vector>

#include <Eigen/Core>

namespace varm {

/// Per-joint limits of the timing, one value per joint (rad/s, rad/s^2,
/// rad/s^3; m for prismatic joints). velocity and acceleration finite and > 0;
/// jerk empty (no jerk limit) or finite and > 0 per joint. A jerk limit is
/// supported by the trapezoid baseline only (an S-curve per piece, not
/// scaled by the scaling factors); the time-optimal method refuses it
/// (InputError naming "limits.jerk") rather than ignore it.
struct TimingLimits {
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
  Eigen::VectorXd jerk;
};

enum class TimingMethod {
  TimeOptimal,  ///< Kunz-Stilman: blends, then the time-optimal profile
  Trapezoid,    ///< stop at every waypoint, a trapezoid per piece (the baseline; with a jerk limit an S-curve)
};

/// Every number finite; checked by time_parameterize.
struct TimingOptions {
  TimingMethod method = TimingMethod::TimeOptimal;
  /// rad (inf-norm in joint space), >= 0: the largest distance of a blend's
  /// nearest point from its waypoint (the trajectory passes every waypoint
  /// that close); 0: no blends (the path stops at every corner). Each blend
  /// also takes at most half of each piece next to it.
  double max_deviation = 0.01;
  double rate = 1000.0;                 ///< Hz, > 0: the samples' spacing is 1/rate
  double velocity_scaling = 1.0;        ///< in (0, 1], MoveIt's max_velocity_scaling_factor
  double acceleration_scaling = 1.0;    ///< in (0, 1], MoveIt's max_acceleration_scaling_factor
};

enum class TimingStatus {
  Ok,
  TooLong,  ///< more than kMaxTimingSamples samples would be needed (slow limits, high rate)
};
const char* to_string(TimingStatus status);

/// Samples at most; a timing that would need more ends TooLong with no samples.
constexpr long kMaxTimingSamples = 10'000'000;

/// A timed trajectory, sampled every 1/rate s from t = 0; the last sample is at
/// `duration` (so the last spacing may be shorter). q, qd, qdd: joints x samples.
struct TimedTrajectory {
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd;
  /// The time at which the trajectory passes each waypoint of the input path
  /// (first 0, last `duration`); a blended waypoint: the middle of its blend
  /// (its nearest point); a repeated waypoint: the time of the one it repeats.
  std::vector<double> waypoint_times;
  double duration = 0.0;
};

struct TimingResult {
  TimingStatus status = TimingStatus::Ok;
  TimedTrajectory trajectory;
  /// rad, the largest inf-norm distance of a blend's nearest point from its
  /// waypoint (<= options.max_deviation).
  double max_deviation = 0.0;
  /// The waypoints of the input after repeated ones are dropped.
  int waypoints = 0;
  /// time_parameterize_checked (timed_path_check.hpp): the blends whose
  /// deviation was halved because the blended path failed the path check,
  /// and those of them halved down to none (the path stops at that corner).
  int blends_shrunk = 0;
  int blends_removed = 0;
};

/// Times `path` (joint values, at least one waypoint, all of `limits`'
/// size). Throws InputError naming "limits.velocity", "limits.acceleration",
/// "limits.jerk", "trajectory.rate", "trajectory.max_deviation",
/// "trajectory.velocity_scaling", "trajectory.acceleration_scaling" (what
/// was expected, what was found) or "path" (empty, sizes, not finite).
/// Repeated waypoints (closer than 1e-12 rad, relative to their values) are
/// dropped; a reversal (a corner of 180 degrees) is not blended: the
/// trajectory stops there. Every sample is within the (scaled) velocity and
/// acceleration limits: on blends the limits are enforced over every
/// integration interval, not only at its ends (docs/TRAJECTORIES.md).
TimingResult time_parameterize(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                               const TimingOptions& options = {});
/// The same into `result`, whose sample buffers are reused when they have
/// the size already (a timing repeated at one rate: no fresh pages to touch).
void time_parameterize(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                       const TimingOptions& options, TimingResult& result);

}  // namespace varm
