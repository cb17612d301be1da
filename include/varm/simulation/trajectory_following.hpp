#pragma once
// Following a timed trajectory (issue 30): the arm's dynamics, integrated as
// `simulate` integrates it (RK4, the torque held over each control period, the
// accuracy and clearance checks of integrate_period), driven toward a joint
// trajectory q_r(t) (a TimedTrajectory: t, q, qd, qdd) by eq. (17) plus the
// feed-forward of the inverse dynamics:
//
//   tau = tau_ff + K_j (q_r - q) - B_j (qd - qd_r)                       (17')
//   tau_ff = M(q_r) qdd_r + C(q_r, qd_r) qd_r + g(q_r)      (RNEA, dynamics.hpp)
//
// Eq. (17) is tau = K_j dtheta - B_j thetadot with dtheta the joint
// displacement asked for; for a joint-space reference that displacement is
// q_r - q itself (what the virtual-arm inverse kinematics, eq. 11 and 13,
// would return for the displacements of all points toward their places at
// q_r, to first order), and the damping acts on the velocity relative to the
// reference. K_j and B_j are the simulation's gains, so the stability rule of
// the held PD law (stability_margins) is unchanged. The error e = q_r - q then
// obeys M e'' + B e' + K e = 0 to first order: with an exact model and a
// start on the reference, the feed-forward alone follows it and the PD law
// only corrects the integration's and the hold's errors.
//
// Each control period [t_k, t_k + Tc]: the feedback takes the reference at
// t_k (the sample the controller measures against), the feed-forward that of
// the period's middle t_k + Tc/2, so that the held torque is the mean of the
// ideal torque over the period to O(Tc^2). Between samples the reference is
// the quintic Hermite interpolant of (q, qd, qdd) at both ends (C2, exact for
// quintic polynomials). After the last sample the final q is held at rest
// (qd_r = qdd_r = 0: tau_ff = g) for `settle_time`.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/simulation/simulation.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm {

/// Every number finite; checked by TrajectoryFollowing.
struct FollowOptions {
  double settle_time = 0.5;          ///< s, >= 0: the final reference held after the last sample
  double tracking_tolerance = 0.01;  ///< m, > 0: the largest tool error that counts as followed
  bool feed_forward = true;          ///< false: tau_ff = 0 (eq. 17 alone)
  /// With feed_forward: the gravity part of tau_ff taken at the measured q
  /// (gravity compensation), the rest of the inverse dynamics at the
  /// reference; the error then obeys M e'' + B e' + K e = 0 to first order
  /// whatever gravity's stiffness. false: all of it at the reference.
  bool gravity_at_measured = true;
  bool feedback = true;              ///< false: tau = tau_ff (the gains taken as zero)
  /// Effort limits (N m, N for prismatic joints), m entries > 0, +infinity for
  /// none (a URDF's <limit effort>); empty: none on any joint.
  Eigen::VectorXd effort;
};

/// The reference at time t: q_r, qd_r, qdd_r. `cursor` is the sample interval
/// of the previous call (start at 0); it moves forward or back as needed, so a
/// run in increasing time costs O(1) per call. t < 0 gives the first sample,
/// t beyond the last sample the last q at rest. Allocates nothing.
void sample_reference(const TimedTrajectory& reference, double t, int& cursor, Eigen::Ref<Eigen::VectorXd> q,
                      Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd);

/// Throws InputError naming "<field>.t" (empty, not finite, not starting at
/// 0, not strictly increasing), "<field>.q", "<field>.qd", "<field>.qdd" (not
/// `joints` rows or not one column per sample, or not finite), with the
/// sample (from 1) where it applies.
void validate_reference(const TimedTrajectory& reference, int joints, const std::string& field = "follow");

/// Immutable, validated description: the simulation (arm, gains, integrator,
/// checks, obstacles), the reference and the options.
class TrajectoryFollowing {
 public:
  /// Throws InputError naming "follow.*" (validate_reference against the
  /// chain's dof), "follow.settle_time", "follow.tracking_tolerance",
  /// "follow.effort" (not m entries) or "follow.effort[j]" (not > 0, j from
  /// 1), and "follow.duration" for more than 10^7 control periods in all.
  TrajectoryFollowing(Simulation simulation, TimedTrajectory reference, FollowOptions options = {});

  const Simulation& simulation() const { return simulation_; }
  const TimedTrajectory& reference() const { return reference_; }
  const FollowOptions& options() const { return options_; }
  /// s, the reference's duration (its last t)
  double duration() const { return reference_.t[reference_.t.size() - 1]; }
  /// Control periods of the run: the reference and settle_time, rounded up.
  int periods() const { return periods_; }
  /// m entries, +infinity where there is none.
  const Eigen::VectorXd& effort() const { return effort_; }

 private:
  Simulation simulation_;
  TimedTrajectory reference_;
  FollowOptions options_;
  Eigen::VectorXd effort_;
  int periods_ = 1;
};

/// What the run found about the tracking, beside the SimulationResult.
struct TrackingReport {
  double duration = 0;          ///< s, the reference's
  double settle_time = 0;       ///< s
  double tolerance = 0;         ///< m, tracking_tolerance
  bool feed_forward = true;
  bool gravity_at_measured = true;
  bool feedback = true;
  /// rad (m for prismatic joints), max over the samples and joints of |q_j - q_r,j|,
  /// its joint (0-based; -1 before any sample) and time
  double max_joint_error = 0;
  int max_joint_error_joint = -1;
  double max_joint_error_time = 0;
  /// m, max over the samples of the distance of the tool (the actual
  /// end-point) from where the reference puts it, and its time
  double max_tool_error = 0;
  double max_tool_error_time = 0;
  double final_tool_error = 0;  ///< m, at the last sample
  Eigen::VectorXd peak_torque;  ///< m: max |tau_j| over the periods (N m or N)
  Eigen::VectorXd effort;       ///< m: the effort limits (+infinity where none)
  std::vector<int> effort_exceeded;  ///< the joints (0-based) whose peak torque exceeds the limit
  /// N m/rad, with gravity and feedback: the least eigenvalue of K + dg/dq
  /// (the stiffness of the linearised error dynamics, M e'' + B e' + (K + G) e = 0)
  /// over the reference's samples (at most ~1000 of them), and its time; <= 0
  /// gives a warning (the error grows there). +infinity without gravity.
  double gravity_margin = 0;
  double gravity_margin_time = 0;
  Eigen::MatrixXd q_ref;        ///< m x samples: the reference at each sample of the run
  Eigen::VectorXd tool_error;   ///< samples: the tool error at each
};

struct FollowResult {
  /// status: Followed (every check passed, no effort limit exceeded, the
  /// tool error within tolerance throughout), EffortExceeded,
  /// TrackingErrorExceeded, or a run ended by NumericalFailure, Inaccurate or
  /// Collision; reached is status == Followed. time_to_goal, start_error and
  /// end_error are measured against the controller's goal as simulate does.
  SimulationResult run;
  TrackingReport tracking;
};

/// Runs from `start` (m joint values, at rest) for periods() control periods
/// (outcomes in the status, not exceptions; the torques are not clipped at
/// the effort limits: the report says by how much they are exceeded). Throws
/// InputError ("start") for a start of the wrong size, non-finite, or (with
/// obstacles) in collision. Allocates the trajectory once up front; a control
/// period allocates nothing.
FollowResult follow(const TrajectoryFollowing& following, const Eigen::Ref<const Eigen::VectorXd>& start);

}  // namespace varm
