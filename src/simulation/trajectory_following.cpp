#include "varm/simulation/trajectory_following.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kFollowInfinity = std::numeric_limits<double>::infinity();

std::string reference_sample(Eigen::Index s) { return "sample " + std::to_string(s + 1); }

void check_reference_matrix(const Eigen::MatrixXd& a, int joints, Eigen::Index samples, const std::string& name) {
  if (a.rows() != joints || a.cols() != samples)
    throw InputError(name, std::to_string(joints) + " joints x " + std::to_string(samples) + " samples",
                     std::to_string(a.rows()) + " x " + std::to_string(a.cols()));
  for (Eigen::Index s = 0; s < samples; ++s)
    if (!a.col(s).allFinite()) throw InputError(name, "finite numbers", "a non-finite value at " + reference_sample(s));
}

// The quintic Hermite interpolant on [t0, t0 + h] of (q, qd, qdd) at both
// ends, at u = (t - t0) / h, and its first two derivatives in t.
void quintic_hermite(const TimedTrajectory& r, int i, double t, Eigen::Ref<Eigen::VectorXd> q,
             Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd) {
  const double t0 = r.t[i], h = r.t[i + 1] - t0;
  const double u = std::clamp((t - t0) / h, 0.0, 1.0);
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  // Basis of p0, h v0, h^2 a0, h^2 a1, h v1, p1 and its derivatives in u.
  const double b[6] = {1 - 10 * u3 + 15 * u4 - 6 * u5,  u - 6 * u3 + 8 * u4 - 3 * u5,
                       0.5 * u2 - 1.5 * u3 + 1.5 * u4 - 0.5 * u5, 0.5 * u3 - u4 + 0.5 * u5,
                       -4 * u3 + 7 * u4 - 3 * u5,       10 * u3 - 15 * u4 + 6 * u5};
  const double d[6] = {-30 * u2 + 60 * u3 - 30 * u4,  1 - 18 * u2 + 32 * u3 - 15 * u4,
                       u - 4.5 * u2 + 6 * u3 - 2.5 * u4, 1.5 * u2 - 4 * u3 + 2.5 * u4,
                       -12 * u2 + 28 * u3 - 15 * u4,   30 * u2 - 60 * u3 + 30 * u4};
  const double dd[6] = {-60 * u + 180 * u2 - 120 * u3, -36 * u + 96 * u2 - 60 * u3,
                        1 - 9 * u + 18 * u2 - 10 * u3, 3 * u - 12 * u2 + 10 * u3,
                        -24 * u + 84 * u2 - 60 * u3,   60 * u - 180 * u2 + 120 * u3};
  const auto p0 = r.q.col(i), p1 = r.q.col(i + 1);
  const auto v0 = r.qd.col(i), v1 = r.qd.col(i + 1);
  const auto a0 = r.qdd.col(i), a1 = r.qdd.col(i + 1);
  const double h2 = h * h;
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    const double c[6] = {p0[j], h * v0[j], h2 * a0[j], h2 * a1[j], h * v1[j], p1[j]};
    double x = 0, dx = 0, ddx = 0;
    for (int k = 0; k < 6; ++k) {
      x += b[k] * c[k];
      dx += d[k] * c[k];
      ddx += dd[k] * c[k];
    }
    q[j] = x;
    qd[j] = dx / h;
    qdd[j] = ddx / h2;
  }
}

// The linearised error dynamics of eq. (17'), e = q - q_r: M e'' + B e' +
// (K + G) e = 0, G = dg/dq the Hessian of the potential energy. The least
// eigenvalue of K + G at q (G by central differences); <= 0: gravity pulls
// the arm off the reference faster than K restores it.
double gravity_stiffness_margin(const Chain& chain, DynamicsData& dyn, const Eigen::VectorXd& k,
                                const Eigen::Vector3d& gravity, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Eigen::Index m = q.size();
  const double delta = 1e-6;
  Eigen::MatrixXd stiffness = k.asDiagonal();
  Eigen::VectorXd x = q, up(m), down(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    x[j] = q[j] + delta;
    gravity_torques(chain, dyn, x, gravity, up);
    x[j] = q[j] - delta;
    gravity_torques(chain, dyn, x, gravity, down);
    x[j] = q[j];
    stiffness.col(j) += (up - down) / (2 * delta);
  }
  const Eigen::MatrixXd symmetric = 0.5 * (stiffness + stiffness.transpose());
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric, Eigen::EigenvaluesOnly).eigenvalues().minCoeff();
}

}  // namespace

void validate_reference(const TimedTrajectory& r, int joints, const std::string& field) {
  const Eigen::Index samples = r.t.size();
  if (samples < 1) throw InputError(field + ".t", "at least one sample", "none");
  for (Eigen::Index s = 0; s < samples; ++s) {
    if (!std::isfinite(r.t[s]))
      throw InputError(field + ".t", "finite times", "a non-finite value at " + reference_sample(s));
    if (s > 0 && !(r.t[s] > r.t[s - 1]))
      throw InputError(field + ".t", "strictly increasing times",
                       format_number(r.t[s]) + " s at " + reference_sample(s) + " after " + format_number(r.t[s - 1]) +
                           " s");
  }
  if (r.t[0] != 0) throw InputError(field + ".t", "a first sample at t = 0", format_number(r.t[0]) + " s");
  check_reference_matrix(r.q, joints, samples, field + ".q");
  check_reference_matrix(r.qd, joints, samples, field + ".qd");
  check_reference_matrix(r.qdd, joints, samples, field + ".qdd");
}

void sample_reference(const TimedTrajectory& r, double t, int& cursor, Eigen::Ref<Eigen::VectorXd> q,
                      Eigen::Ref<Eigen::VectorXd> qd, Eigen::Ref<Eigen::VectorXd> qdd) {
  const int last = static_cast<int>(r.t.size()) - 1;
  if (t <= r.t[0] && last > 0) {  // before the first sample: the first sample
    q = r.q.col(0);
    qd = r.qd.col(0);
    qdd = r.qdd.col(0);
    return;
  }
  if (t > r.t[last] || last == 0) {  // after the last sample (or only one): its q, at rest
    q = r.q.col(last);
    qd.setZero();
    qdd.setZero();
    return;
  }
  // The interval [t_i, t_i+1] holding t, from the cursor on.
  int i = std::clamp(cursor, 0, last - 1);
  while (i + 1 < last && r.t[i + 1] < t) ++i;
  while (i > 0 && r.t[i] > t) --i;
  cursor = i;
  quintic_hermite(r, i, t, q, qd, qdd);
}

TrajectoryFollowing::TrajectoryFollowing(Simulation simulation, TimedTrajectory reference, FollowOptions options)
    : simulation_(std::move(simulation)), reference_(std::move(reference)), options_(std::move(options)) {
  const int m = simulation_.chain().dof();
  validate_reference(reference_, m, "follow");
  if (!std::isfinite(options_.settle_time) || !(options_.settle_time >= 0))
    throw InputError("follow.settle_time", "a number >= 0 (s)", format_number(options_.settle_time));
  if (!std::isfinite(options_.tracking_tolerance) || !(options_.tracking_tolerance > 0))
    throw InputError("follow.tracking_tolerance", "a positive number (m)", format_number(options_.tracking_tolerance));
  if (options_.effort.size() == 0) {
    effort_ = Eigen::VectorXd::Constant(m, kFollowInfinity);
  } else {
    if (options_.effort.size() != m)
      throw InputError("follow.effort", std::to_string(m) + " effort limits (one per joint)",
                       std::to_string(options_.effort.size()));
    for (int j = 0; j < m; ++j)
      if (!(options_.effort[j] > 0))  // +infinity: no limit; NaN refused
        throw InputError("follow.effort[" + std::to_string(j + 1) + "]", "a positive effort limit (N m or N)",
                         format_number(options_.effort[j]));
    effort_ = options_.effort;
  }
  const double tc = simulation_.options().control_period;
  const double periods = std::ceil((duration() + options_.settle_time) / tc - 1e-9);
  if (!(periods <= 1e7))
    throw InputError("follow.duration", "at most 10^7 control periods (the trajectory and settle_time)",
                     format_number(periods) + " periods of " + format_number(tc) + " s");
  periods_ = std::max(1, static_cast<int>(periods));
}

FollowResult follow(const TrajectoryFollowing& following, const Eigen::Ref<const Eigen::VectorXd>& start) {
  const Simulation& simulation = following.simulation();
  const VirtualArms& arms = simulation.arms();
  const Chain& chain = simulation.chain();
  const int m = chain.dof(), n = arms.num_points();
  const SimulationOptions& o = simulation.options();
  const FollowOptions& fo = following.options();
  const TimedTrajectory& ref = following.reference();
  const PdGains& gains = simulation.controller().gains();
  SimulationData data(simulation);
  reset_checked(simulation, data, start);

  FollowResult out;
  SimulationResult& result = out.run;
  TrackingReport& report = out.tracking;
  if (fo.feedback) result.warnings = stability_warnings(simulation, start);
  report.gravity_margin = kFollowInfinity;
  // Gravity compensated at the measured q leaves the gains nothing to hold against.
  if (fo.feedback && o.gravity.squaredNorm() > 0 && !(fo.feed_forward && fo.gravity_at_measured)) {
    // The gains against gravity along the reference (at most ~1000 of its samples).
    DynamicsData dyn(chain);
    const Eigen::Index samples = ref.t.size(), stride = std::max<Eigen::Index>(1, samples / 1000);
    for (Eigen::Index s = 0; s < samples; s += stride) {
      const double margin = gravity_stiffness_margin(chain, dyn, gains.k, o.gravity, ref.q.col(s));
      if (margin < report.gravity_margin) {
        report.gravity_margin = margin;
        report.gravity_margin_time = ref.t[s];
      }
    }
    if (!(report.gravity_margin > 0))
      result.warnings.push_back(
          "K_j + dg/dq has the eigenvalue " + format_quantity(report.gravity_margin, "N m/rad") + " at t = " +
          format_quantity(report.gravity_margin_time, "s") +
          " of the trajectory, not above 0: gravity pulls the arm off the reference faster than eq. (17') "
          "restores it (the tracking error grows there); raise simulation.gains.k");
  }
  report.duration = following.duration();
  report.settle_time = fo.settle_time;
  report.tolerance = fo.tracking_tolerance;
  report.feed_forward = fo.feed_forward;
  report.gravity_at_measured = fo.feed_forward && fo.gravity_at_measured;
  report.feedback = fo.feedback;
  report.peak_torque = Eigen::VectorXd::Zero(m);
  report.effort = following.effort();

  const int capacity = following.periods() + 2;
  const int d = simulation.controller().point_dim();
  Trajectory& tr = result.trajectory;
  tr.resize(m, d * n, capacity);
  report.q_ref.resize(m, capacity);
  report.tool_error.resize(capacity);

  // Workspace of the control law (nothing below allocates per period).
  DynamicsData inverse(chain);
  KinematicsData reference_kinematics(arms);
  Eigen::VectorXd q_r(m), qd_r(m), qdd_r(m), q_m(m), qd_m(m), qdd_m(m), tau_ff = Eigen::VectorXd::Zero(m);
  Eigen::VectorXd g_measured = Eigen::VectorXd::Zero(m);
  const bool compensate = fo.feed_forward && fo.gravity_at_measured && o.gravity.squaredNorm() > 0;
  int cursor = 0, cursor_mid = 0;
  const double tc = o.control_period;
  KinematicsData& kin = data.control.kinematics;

  // The torque of eq. (17') for the period starting at data.t, into data.tau.
  auto control = [&] {
    sample_reference(ref, data.t, cursor, q_r, qd_r, qdd_r);
    if (fo.feed_forward) {
      sample_reference(ref, data.t + 0.5 * tc, cursor_mid, q_m, qd_m, qdd_m);
      if (compensate) {
        // M qdd + C qd of the reference, gravity where the arm is at the
        // period's middle (extrapolated from the measured state: the held
        // torque stays the period's mean to O(Tc^2)).
        inverse_dynamics(chain, inverse, q_m, qd_m, qdd_m, Eigen::Vector3d::Zero(), tau_ff);
        q_m = data.q + (0.5 * tc) * data.qd;
        gravity_torques(chain, inverse, q_m, o.gravity, g_measured);
        tau_ff += g_measured;
      } else {
        inverse_dynamics(chain, inverse, q_m, qd_m, qdd_m, o.gravity, tau_ff);
      }
    }
    data.tau = tau_ff;
    if (fo.feedback) data.tau += gains.k.cwiseProduct(q_r - data.q) - gains.b.cwiseProduct(data.qd - qd_r);
  };
  // A sample of the state at data.t (q_r: the reference there), its errors and peaks.
  auto sample = [&](bool with_torque) {
    const int s = tr.samples++;
    compute_positions(arms, data.q, kin);
    compute_positions(arms, q_r, reference_kinematics);
    tr.t[s] = data.t;
    tr.q.col(s) = data.q;
    tr.qd.col(s) = data.qd;
    if (with_torque)
      tr.tau.col(s) = data.tau;
    else
      tr.tau.col(s).setZero();
    for (int i = 0; i < n; ++i) tr.points.block(d * i, s, d, 1) = kin.points.col(i).head(d);
    report.q_ref.col(s) = q_r;
    const double tool = (kin.points.col(n - 1) - reference_kinematics.points.col(n - 1)).norm();
    report.tool_error[s] = tool;
    report.final_tool_error = tool;
    if (!(tool <= report.max_tool_error)) {
      report.max_tool_error = std::isnan(tool) ? kFollowInfinity : tool;
      report.max_tool_error_time = data.t;
    }
    for (int j = 0; j < m; ++j) {
      const double e = std::abs(data.q[j] - q_r[j]);
      if (!(e <= report.max_joint_error)) {
        report.max_joint_error = std::isnan(e) ? kFollowInfinity : e;
        report.max_joint_error_joint = j;
        report.max_joint_error_time = data.t;
      }
    }
    const double error = end_point_error(simulation.controller(), data.control);
    if (s == 0) result.start_error = error;
    result.end_error = error;
    if (error <= o.tolerance && result.time_to_goal < 0) result.time_to_goal = data.t;
    result.peak_speed = std::max(result.peak_speed, data.qd.cwiseAbs().maxCoeff());
    if (with_torque) {
      report.peak_torque = report.peak_torque.cwiseMax(data.tau.cwiseAbs());
      result.peak_torque = std::max(result.peak_torque, data.tau.cwiseAbs().maxCoeff());
    }
    result.time = data.t;
  };

  bool ended = false;  // by a failed check
  for (int p = 0;; ++p) {
    control();
    const bool finite = data.tau.allFinite();
    sample(finite);
    if (!finite) {
      result.status = SimulationStatus::NumericalFailure;
      ended = true;
      break;
    }
    if (p == following.periods()) break;
    const PeriodOutcome outcome = integrate_period(simulation, data);
    if (outcome != PeriodOutcome::Ok) {
      ended = true;
      if (outcome == PeriodOutcome::NumericalFailure) {
        result.status = SimulationStatus::NumericalFailure;
        break;
      }
      // The state where the check failed (finite) is the last sample.
      result.status =
          outcome == PeriodOutcome::Collision ? SimulationStatus::Collision : SimulationStatus::Inaccurate;
      sample_reference(ref, data.t, cursor, q_r, qd_r, qdd_r);
      sample(false);
      break;
    }
    ++result.periods;
  }
  for (int j = 0; j < m; ++j)
    if (report.peak_torque[j] > report.effort[j]) report.effort_exceeded.push_back(j);
  if (!ended)
    result.status = !report.effort_exceeded.empty()                        ? SimulationStatus::EffortExceeded
                    : !(report.max_tool_error <= report.tolerance)        ? SimulationStatus::TrackingErrorExceeded
                                                                          : SimulationStatus::Followed;
  result.reached = result.status == SimulationStatus::Followed;
  result.energy_error = data.checks.energy_error;
  result.max_joint_motion = data.checks.joint_motion;
  result.min_clearance = data.checks.min_clearance;
  result.nearest = data.checks.nearest;
  result.final_q = tr.q.col(tr.samples - 1);
  tr.t.conservativeResize(tr.samples);
  tr.q.conservativeResize(m, tr.samples);
  tr.qd.conservativeResize(m, tr.samples);
  tr.tau.conservativeResize(m, tr.samples);
  tr.points.conservativeResize(d * n, tr.samples);
  report.q_ref.conservativeResize(m, tr.samples);
  report.tool_error.conservativeResize(tr.samples);
  return out;
}

}  // namespace varm
