#include "varm/simulation/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "varm/error.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

double check_positive(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0))
    throw InputError(std::string("simulation.") + name, "a positive number", format_number(v));
  return v;
}

}  // namespace

std::string to_string(SimulationStatus status) {
  switch (status) {
    case SimulationStatus::GoalReached: return "goal reached";
    case SimulationStatus::TimeLimit: return "time limit";
    case SimulationStatus::NumericalFailure: return "numerical failure";
    case SimulationStatus::Inaccurate: return "inaccurate";
    case SimulationStatus::Collision: return "collision";
    case SimulationStatus::Followed: return "followed";
    case SimulationStatus::TrackingErrorExceeded: return "tracking error exceeded";
    case SimulationStatus::EffortExceeded: return "effort exceeded";
  }
  return "unknown";
}

void validate(const SimulationOptions& o) {
  check_positive(o.energy_tolerance, "energy_tolerance");
  check_positive(o.max_joint_motion, "max_joint_motion");
  check_positive(o.duration, "duration");
  check_positive(o.step, "step");
  check_positive(o.control_period, "control_period");
  check_positive(o.tolerance, "tolerance");
  check_positive(o.rest_speed, "rest_speed");
  if (!o.gravity.allFinite())
    throw InputError("simulation.gravity", "finite numbers", "a non-finite value");
  const double ratio = o.control_period / o.step;
  const double whole = std::round(ratio);
  if (whole < 1 || std::abs(ratio - whole) > 1e-9 * ratio)
    throw InputError("simulation.control_period",
                     "a whole multiple of the integration step " + format_number(o.step),
                     format_number(o.control_period));
  const double periods = std::ceil(o.duration / o.control_period - 1e-9);
  if (periods > 1e7 || whole > 1e7)
    throw InputError("simulation.duration", "at most 10^7 control periods and 10^7 steps per period",
                     format_number(periods) + " periods of " + format_number(whole) + " steps");
}

Simulation::Simulation(PdController controller, const SimulationOptions& options,
                       std::optional<SimulationObstacles> obstacles)
    : controller_(std::move(controller)), options_(options), obstacles_(std::move(obstacles)) {
  if (obstacles_) validate(obstacles_->planner);
  validate(options_);
  const double whole = std::round(options_.control_period / options_.step);
  const double periods = std::ceil(options_.duration / options_.control_period - 1e-9);
  steps_per_period_ = static_cast<int>(whole);
  max_periods_ = std::max(1, static_cast<int>(periods));
}

CollisionOptions Simulation::collision_options() const {
  if (!obstacles_) return {};
  return {obstacles_->planner.link_radius, obstacles_->planner.self_collision};
}

Rk4Data::Rk4Data(int dof) : q(dof), qd(dof) {
  for (int s = 0; s < 4; ++s) {
    kq[s].resize(dof);
    kv[s].resize(dof);
  }
}

bool rk4_step(const Chain& chain, DynamicsData& dynamics, Rk4Data& rk4,
              const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::Vector3d& gravity,
              double h, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd) {
  // The classical RK4 on x = (q, qd), x' = (qd, qdd(q, qd, tau)).
  const double c[4] = {0.0, 0.5 * h, 0.5 * h, h};
  for (int s = 0; s < 4; ++s) {
    if (s == 0) {
      rk4.q = q;
      rk4.qd = qd;
    } else {
      rk4.q = q + c[s] * rk4.kq[s - 1];
      rk4.qd = qd + c[s] * rk4.kv[s - 1];
    }
    rk4.kq[s] = rk4.qd;
    if (!forward_dynamics(chain, dynamics, rk4.q, rk4.qd, tau, gravity, rk4.kv[s])) return false;
  }
  q += (h / 6) * (rk4.kq[0] + 2 * rk4.kq[1] + 2 * rk4.kq[2] + rk4.kq[3]);
  qd += (h / 6) * (rk4.kv[0] + 2 * rk4.kv[1] + 2 * rk4.kv[2] + rk4.kv[3]);
  return q.allFinite() && qd.allFinite();
}

SimulationData::SimulationData(const Simulation& simulation)
    : dynamics(simulation.chain()),
      control(simulation.controller()),
      rk4(simulation.chain().dof()),
      check(simulation.arms()),
      q_before(Eigen::VectorXd::Zero(simulation.chain().dof())),
      q_span(Eigen::VectorXd::Zero(simulation.chain().dof())),
      momentum(Eigen::VectorXd::Zero(simulation.chain().dof())),
      q(Eigen::VectorXd::Zero(simulation.chain().dof())),
      qd(Eigen::VectorXd::Zero(simulation.chain().dof())),
      tau(Eigen::VectorXd::Zero(simulation.chain().dof())) {
  if (simulation.avoids_obstacles())
    avoidance.emplace(simulation.arms(), planar_world(simulation.obstacles()->obstacles, simulation.obstacles()->planner),
                      simulation.obstacles()->planner);
}

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// qd^T M qd / 2 without a temporary (kinetic_energy() allocates one for M qd).
double kinetic(const Simulation& simulation, SimulationData& data) {
  mass_matrix(simulation.chain(), data.dynamics, data.q);
  data.momentum.noalias() = data.dynamics.mass_matrix * data.qd;
  return 0.5 * data.qd.dot(data.momentum);
}

double total_energy(const Simulation& simulation, SimulationData& data) {
  return kinetic(simulation, data) + potential_energy(simulation.chain(), data.q, simulation.options().gravity);
}

// Clearance of the current state into data.checks.clearance (and nearest).
void sample_clearance(const Simulation& simulation, SimulationData& data) {
  compute_positions(simulation.arms(), data.q, data.check);
  const Clearance c =
      arm_clearance(simulation.arms(), simulation.obstacles()->obstacles, data.check, simulation.collision_options());
  data.checks.clearance = c.distance;
  if (c.distance < data.checks.nearest.distance) data.checks.nearest = c;
}

// After one RK4 step of length h from data.q_before: the clearance at the new
// state and a lower bound over the step. Every point moves at most
// b = sum_k R_k s_k (motion_bound), s_k the path length of q_k over the step,
// which is at most h max |qd_k| over the step (taken at the four RK4 stages
// and the end) and at least |dq_k|. The clearance d(t) changes at most twice as
// fast as a point moves (both links of a pair move), so between samples of
// clearance d0 and d1 it stays above (d0 + d1) / 2 - b.
void check_clearance(const Simulation& simulation, SimulationData& data, double h) {
  const double d0 = data.checks.clearance;
  sample_clearance(simulation, data);
  const double d1 = data.checks.clearance;
  for (Eigen::Index k = 0; k < data.q.size(); ++k) {
    const double dq = data.q[k] - data.q_before[k];
    double speed = std::abs(data.qd[k]);
    for (const Eigen::VectorXd& v : data.rk4.kq) speed = std::max(speed, std::abs(v[k]));
    data.q_span[k] = data.q_before[k] + std::copysign(std::max(std::abs(dq), h * speed), dq);
  }
  const double b = motion_bound(simulation.arms(), data.q_before, data.q_span);
  const double between = std::isinf(d0) || std::isinf(d1) ? std::min(d0, d1) : 0.5 * (d0 + d1) - b;
  data.checks.min_clearance = std::min({data.checks.min_clearance, d1, between});
}

}  // namespace

void reset(const Simulation& simulation, SimulationData& data,
           const Eigen::Ref<const Eigen::VectorXd>& start) {
  assert(start.size() == simulation.chain().dof());
  data.t = 0;
  data.q = start;
  data.qd.setZero();
  data.tau.setZero();
  data.checks = {};
  data.checks.energy = total_energy(simulation, data);
  data.checks.nearest.distance = kInfinity;
  data.checks.clearance = data.checks.min_clearance = kInfinity;
  if (simulation.obstacles()) {
    sample_clearance(simulation, data);
    data.checks.min_clearance = data.checks.clearance;
  }
}

IkResult update_control(const Simulation& simulation, SimulationData& data) {
  const PdController& controller = simulation.controller();
  if (!data.avoidance) return pd_torque(controller, data.control, data.q, data.qd, data.tau);
  // Steps 1-3 (eq. 18-21) for every point at the current kinematics, then eq. (17).
  const VirtualArms& arms = simulation.arms();
  const SimulationObstacles& scene = *simulation.obstacles();
  PlannerWorkspace& ws = *data.avoidance;
  compute_kinematics(arms, data.q, data.control.kinematics);
  ws.now = data.control.kinematics;
  const World world = planar_world(scene.obstacles, scene.planner);
  for (int i = 0; i < arms.num_points(); ++i)
    plan_point_motion(arms, world, planar_goal(controller.goal()), scene.planner, ws, i);
  data.control.dx_desired = ws.dx_star;
  return pd_torque_weighted(controller, data.control, ws.weights, data.qd, data.tau);
}

PeriodOutcome integrate_period(const Simulation& simulation, SimulationData& data) {
  const SimulationOptions& o = simulation.options();
  const int steps = simulation.steps_per_period();
  const double h = o.control_period / steps, t0 = data.t;
  SimulationChecks& c = data.checks;
  const double energy0 = c.energy;
  const double work0 = data.tau.dot(data.q);
  const double kinetic0 = c.energy - potential_energy(simulation.chain(), data.q, o.gravity);
  for (int s = 0; s < steps; ++s) {
    data.q_before = data.q;
    if (!rk4_step(simulation.chain(), data.dynamics, data.rk4, data.tau, o.gravity, h, data.q, data.qd))
      return PeriodOutcome::NumericalFailure;
    data.t = t0 + (s + 1) * h;
    // Accuracy check 1: the joint motion of one step.
    const double motion = (data.q - data.q_before).cwiseAbs().maxCoeff();
    c.joint_motion = std::max(c.joint_motion, motion);
    if (!(motion <= o.max_joint_motion)) {
      c.accurate = false;
      c.energy = total_energy(simulation, data);
      return PeriodOutcome::Inaccurate;
    }
    if (simulation.obstacles()) {
      check_clearance(simulation, data, h);
      if (!(c.min_clearance > 0)) {
        c.energy = total_energy(simulation, data);
        return PeriodOutcome::Collision;
      }
    }
  }
  data.t = t0 + o.control_period;
  // Accuracy check 2, the energy balance of the period: with tau held, the
  // exact motion has E1 - E0 = tau . (q1 - q0) (the work of tau; the PD law's
  // damping is part of tau).
  const double potential1 = potential_energy(simulation.chain(), data.q, o.gravity);
  const double kinetic1 = kinetic(simulation, data);
  const double energy1 = kinetic1 + potential1;
  const double work = data.tau.dot(data.q) - work0;
  const double scale = kinetic0 + kinetic1 + std::abs(work) + std::abs(potential1 - (energy0 - kinetic0));
  // Round-off floor: a few ulps of the energies involved, and 1e-15 J.
  const double floor = 1e-12 * (std::abs(energy0) + std::abs(energy1) + scale) + 1e-15;
  const double error = std::abs(energy1 - energy0 - work) / (scale + floor / o.energy_tolerance);
  c.energy = energy1;
  c.energy_error = std::max(c.energy_error, std::isfinite(error) ? error : kInfinity);
  if (!(error <= o.energy_tolerance)) {
    c.accurate = false;
    return PeriodOutcome::Inaccurate;
  }
  return PeriodOutcome::Ok;
}

PeriodOutcome control_period(const Simulation& simulation, SimulationData& data) {
  update_control(simulation, data);
  if (!data.tau.allFinite()) return PeriodOutcome::NumericalFailure;
  return integrate_period(simulation, data);
}

StabilityMargins stability_margins(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const Chain& chain = simulation.chain();
  const PdGains& g = simulation.controller().gains();
  const double tc = simulation.options().control_period;
  DynamicsData dyn(chain);
  mass_matrix(chain, dyn, q);
  // B v = lambda M v: the eigenvalues of M^-1 B.
  const Eigen::MatrixXd b = g.b.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(b, dyn.mass_matrix, Eigen::EigenvaluesOnly);
  StabilityMargins r;
  r.damping = eig.info() == Eigen::Success ? tc * eig.eigenvalues().maxCoeff() : kInfinity;
  r.stiffness = tc * g.k.cwiseQuotient(g.b).maxCoeff();
  return r;
}

std::vector<std::string> stability_warnings(const Simulation& simulation,
                                            const Eigen::Ref<const Eigen::VectorXd>& q) {
  const StabilityMargins m = stability_margins(simulation, q);
  std::vector<std::string> out;
  auto number = [](double v) {
    std::string t = format_quantity(v, "");
    t.pop_back();  // the space before the (empty) unit
    return t;
  };
  auto rule = [&](double v, const std::string& what, const std::string& advice) {
    if (v >= 2)
      out.push_back(what + " = " + number(v) + " at the start, not below 2: the held PD law (eq. 17) " +
                    "is predicted to be unstable; " + advice);
  };
  rule(m.damping, "Tc lambda_max(M^-1 B)", "lower simulation.gains.b or simulation.control_period");
  rule(m.stiffness, "Tc max K_j/B_j", "lower simulation.gains.k or raise simulation.gains.b");
  return out;
}

void reset_checked(const Simulation& simulation, SimulationData& data,
                   const Eigen::Ref<const Eigen::VectorXd>& start) {
  const int m = simulation.chain().dof();
  if (start.size() != m)
    throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  reset(simulation, data, start);
  if (!(data.checks.clearance > 0))
    throw InputError("start", "a configuration clear of the obstacles and of itself",
                     "clearance " + format_length(data.checks.clearance));
}

SimulationResult simulate(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& start) {
  const int m = simulation.chain().dof(), n = simulation.arms().num_points();
  const SimulationOptions& o = simulation.options();
  SimulationData data(simulation);
  reset_checked(simulation, data, start);
  SimulationResult result;
  result.warnings = stability_warnings(simulation, start);
  Trajectory& tr = result.trajectory;
  const int capacity = simulation.max_periods() + 1;
  const int d = simulation.controller().point_dim();  // 2 (planar) or 3 coordinates per point
  tr.resize(m, d * n, capacity);
  auto sample = [&](bool finite) {
    const int s = tr.samples++;
    tr.t[s] = data.t;
    tr.q.col(s) = data.q;
    tr.qd.col(s) = data.qd;
    tr.tau.col(s) = finite ? data.tau : Eigen::VectorXd::Zero(m);
    for (int i = 0; i < n; ++i) tr.points.block(d * i, s, d, 1) = data.control.kinematics.points.col(i).head(d);
    result.time = data.t;
  };

  for (int p = 0;; ++p) {
    const IkResult ik = update_control(simulation, data);
    if (ik.ik_case == IkCase::Singular) ++result.singular_periods;
    const double error = end_point_error(simulation.controller(), data.control);
    const bool finite = data.tau.allFinite() && std::isfinite(error);
    sample(finite);
    if (!finite) {
      result.status = SimulationStatus::NumericalFailure;
      break;
    }
    if (p == 0) result.start_error = error;
    result.end_error = error;
    result.peak_speed = std::max(result.peak_speed, data.qd.cwiseAbs().maxCoeff());
    result.peak_torque = std::max(result.peak_torque, data.tau.cwiseAbs().maxCoeff());
    if (error <= o.tolerance && result.time_to_goal < 0) result.time_to_goal = data.t;
    if (error <= o.tolerance && data.qd.cwiseAbs().maxCoeff() <= o.rest_speed) {
      result.status = SimulationStatus::GoalReached;
      result.reached = true;
      break;
    }
    if (p == simulation.max_periods()) {
      result.status = SimulationStatus::TimeLimit;
      break;
    }
    const PeriodOutcome outcome = integrate_period(simulation, data);
    if (outcome == PeriodOutcome::NumericalFailure) {
      result.status = SimulationStatus::NumericalFailure;
      break;
    }
    if (outcome != PeriodOutcome::Ok) {
      // The state where the check failed (finite) is the last sample.
      result.status =
          outcome == PeriodOutcome::Collision ? SimulationStatus::Collision : SimulationStatus::Inaccurate;
      compute_positions(simulation.arms(), data.q, data.control.kinematics);
      sample(true);
      result.end_error = end_point_error(simulation.controller(), data.control);
      result.peak_speed = std::max(result.peak_speed, data.qd.cwiseAbs().maxCoeff());
      break;
    }
    ++result.periods;
  }
  result.energy_error = data.checks.energy_error;
  result.max_joint_motion = data.checks.joint_motion;
  result.min_clearance = data.checks.min_clearance;
  result.nearest = data.checks.nearest;
  result.final_q = tr.q.col(tr.samples - 1);  // the last finite state
  tr.t.conservativeResize(tr.samples);
  tr.q.conservativeResize(m, tr.samples);
  tr.qd.conservativeResize(m, tr.samples);
  tr.tau.conservativeResize(m, tr.samples);
  tr.points.conservativeResize(d * n, tr.samples);
  return result;
}

}  // namespace varm
