#include "varm/simulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "varm/error.hpp"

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
  }
  return "unknown";
}

Simulation::Simulation(PdController controller, const SimulationOptions& options)
    : controller_(std::move(controller)), options_(options) {
  check_positive(options_.duration, "duration");
  check_positive(options_.step, "step");
  check_positive(options_.control_period, "control_period");
  check_positive(options_.tolerance, "tolerance");
  check_positive(options_.rest_speed, "rest_speed");
  if (!options_.gravity.allFinite())
    throw InputError("simulation.gravity", "finite numbers", "a non-finite value");
  const double ratio = options_.control_period / options_.step;
  const double whole = std::round(ratio);
  if (whole < 1 || std::abs(ratio - whole) > 1e-9 * ratio)
    throw InputError("simulation.control_period",
                     "a whole multiple of the integration step " + format_number(options_.step),
                     format_number(options_.control_period));
  const double periods = std::ceil(options_.duration / options_.control_period - 1e-9);
  if (periods > 1e7 || whole > 1e7)
    throw InputError("simulation.duration", "at most 10^7 control periods and 10^7 steps per period",
                     format_number(periods) + " periods of " + format_number(whole) + " steps");
  steps_per_period_ = static_cast<int>(whole);
  max_periods_ = std::max(1, static_cast<int>(periods));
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
      q(Eigen::VectorXd::Zero(simulation.chain().dof())),
      qd(Eigen::VectorXd::Zero(simulation.chain().dof())),
      tau(Eigen::VectorXd::Zero(simulation.chain().dof())) {}

void reset(const Simulation& simulation, SimulationData& data,
           const Eigen::Ref<const Eigen::VectorXd>& start) {
  assert(start.size() == simulation.chain().dof());
  (void)simulation;
  data.t = 0;
  data.q = start;
  data.qd.setZero();
  data.tau.setZero();
}

IkResult update_control(const Simulation& simulation, SimulationData& data) {
  return pd_torque(simulation.controller(), data.control, data.q, data.qd, data.tau);
}

bool integrate_period(const Simulation& simulation, SimulationData& data) {
  const SimulationOptions& o = simulation.options();
  const double h = o.control_period / simulation.steps_per_period();
  for (int s = 0; s < simulation.steps_per_period(); ++s)
    if (!rk4_step(simulation.chain(), data.dynamics, data.rk4, data.tau, o.gravity, h, data.q,
                  data.qd))
      return false;
  data.t += o.control_period;
  return true;
}

bool control_period(const Simulation& simulation, SimulationData& data) {
  update_control(simulation, data);
  if (!data.tau.allFinite()) return false;
  return integrate_period(simulation, data);
}

SimulationResult simulate(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& start) {
  const int m = simulation.chain().dof(), n = simulation.arms().num_points();
  const SimulationOptions& o = simulation.options();
  SimulationData data(simulation);
  reset(simulation, data, start);
  SimulationResult result;
  Trajectory& tr = result.trajectory;
  const int capacity = simulation.max_periods() + 1;
  tr.t.resize(capacity);
  tr.q.resize(m, capacity);
  tr.qd.resize(m, capacity);
  tr.tau.resize(m, capacity);
  tr.points.resize(2 * n, capacity);

  for (int p = 0;; ++p) {
    const IkResult ik = update_control(simulation, data);
    if (ik.ik_case == IkCase::Singular) ++result.singular_periods;
    const double error = end_point_error(simulation.controller(), data.control);
    const bool finite = data.tau.allFinite() && std::isfinite(error);
    const int s = tr.samples++;
    tr.t[s] = data.t;
    tr.q.col(s) = data.q;
    tr.qd.col(s) = data.qd;
    tr.tau.col(s) = finite ? data.tau : Eigen::VectorXd::Zero(m);
    for (int i = 0; i < n; ++i) tr.points.block<2, 1>(2 * i, s) = data.control.kinematics.points.col(i).head<2>();
    result.time = data.t;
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
    if (!integrate_period(simulation, data)) {
      result.status = SimulationStatus::NumericalFailure;
      break;
    }
    ++result.periods;
  }
  result.final_q = tr.q.col(tr.samples - 1);  // the last finite state
  tr.t.conservativeResize(tr.samples);
  tr.q.conservativeResize(m, tr.samples);
  tr.qd.conservativeResize(m, tr.samples);
  tr.tau.conservativeResize(m, tr.samples);
  tr.points.conservativeResize(2 * n, tr.samples);
  return result;
}

}  // namespace varm
