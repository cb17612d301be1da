#pragma once
// The paper's dynamic simulation (Fig. 4): the arm's dynamics, integrated by a
// fixed-step fourth-order Runge-Kutta method, driven by the PD law of eq. (17)
// that is evaluated once per control period and held in between.

#include <string>

#include <Eigen/Core>

#include "varm/dynamics.hpp"
#include "varm/pd_control.hpp"

namespace varm {

struct SimulationOptions {
  double duration = 20.0;         ///< s, time limit
  double step = 0.0005;           ///< s, integration step h
  /// s, an integer multiple of `step`. The torque is held over a period, so the
  /// velocity feedback is stable only while B Tc / lambda_min(M) < 2.
  double control_period = 0.001;
  double tolerance = 0.005;       ///< m, end-point distance from the goal that counts as reached
  double rest_speed = 0.02;       ///< rad/s, largest |thetadot_j| that counts as at rest
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< m/s^2, world frame; off by default
};

enum class SimulationStatus {
  GoalReached,       ///< end-point within tolerance and the arm nearly at rest
  TimeLimit,         ///< duration elapsed first
  NumericalFailure,  ///< singular mass matrix or a non-finite state, step or torque
};
std::string to_string(SimulationStatus status);

/// Immutable, validated description: controller and options.
class Simulation {
 public:
  /// Throws InputError naming "simulation.<option>" on non-positive or
  /// non-finite durations, steps, tolerances, a control period that is not a
  /// whole number of steps, or more than 10^7 control periods.
  Simulation(PdController controller, const SimulationOptions& options);

  const PdController& controller() const { return controller_; }
  const VirtualArms& arms() const { return controller_.arms(); }
  const Chain& chain() const { return controller_.arms().chain(); }
  const SimulationOptions& options() const { return options_; }
  int steps_per_period() const { return steps_per_period_; }
  int max_periods() const { return max_periods_; }

 private:
  PdController controller_;
  SimulationOptions options_;
  int steps_per_period_ = 1;
  int max_periods_ = 1;
};

/// Buffers of one RK4 step.
struct Rk4Data {
  explicit Rk4Data(int dof);
  Eigen::VectorXd q, qd;          ///< stage state
  Eigen::VectorXd kq[4], kv[4];   ///< stage derivatives of q and qd
};

/// One RK4 step of length h of M qdd + C qd + g = tau with tau constant.
/// Returns false when the forward dynamics fails (state unchanged) or the new
/// state is not finite. Allocates nothing.
bool rk4_step(const Chain& chain, DynamicsData& dynamics, Rk4Data& rk4,
              const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::Vector3d& gravity,
              double h, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd);

/// Workspace and state of a run.
struct SimulationData {
  explicit SimulationData(const Simulation& simulation);

  DynamicsData dynamics;
  PdControlData control;
  Rk4Data rk4;
  double t = 0;
  Eigen::VectorXd q, qd, tau;  ///< state and the torque held over the current period
};

/// Sets t = 0, q = start, qd = 0, tau = 0.
void reset(const Simulation& simulation, SimulationData& data,
           const Eigen::Ref<const Eigen::VectorXd>& start);

/// Eq. (17) at the current state into data.tau (kinematics of all points in data.control).
IkResult update_control(const Simulation& simulation, SimulationData& data);
/// steps_per_period() RK4 steps with data.tau held. False on numerical failure.
bool integrate_period(const Simulation& simulation, SimulationData& data);
/// One control period: update_control, then integrate_period. False on a
/// non-finite torque or a failure of the dynamics. Allocates nothing.
bool control_period(const Simulation& simulation, SimulationData& data);

/// The run, sampled once per control period at its start (and at the end):
/// column s of each matrix is sample s.
struct Trajectory {
  Eigen::VectorXd t;       ///< s
  Eigen::MatrixXd q;       ///< m x samples
  Eigen::MatrixXd qd;      ///< m x samples
  Eigen::MatrixXd tau;     ///< m x samples, the torque applied from that sample on
  Eigen::MatrixXd points;  ///< 2 n x samples: x, y of every point, the end-point last
  int samples = 0;
};

struct SimulationResult {
  SimulationStatus status = SimulationStatus::TimeLimit;
  bool reached = false;
  double time = 0;             ///< s, when the run ended
  double time_to_goal = -1;    ///< s, first sample within tolerance; < 0 when never
  double start_error = 0;      ///< m, end-point distance from the goal at the start
  double end_error = 0;        ///< m, at the end
  double peak_speed = 0;       ///< rad/s, max |thetadot_j| over the samples
  double peak_torque = 0;      ///< N m, max |tau_j|
  int periods = 0;             ///< control periods integrated
  int singular_periods = 0;      ///< control periods whose J was rank deficient
  Eigen::VectorXd final_q;
  Trajectory trajectory;
};

/// Runs from `start` (at rest) until the goal is reached, the time limit or a
/// numerical failure. Allocates the trajectory once up front.
SimulationResult simulate(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& start);

}  // namespace varm
