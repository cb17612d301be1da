#pragma once
// The paper's dynamic simulation (Fig. 4): the arm's dynamics, integrated by a
// fixed-step fourth-order Runge-Kutta method, driven by the PD law of eq. (17)
// that is evaluated once per control period and held in between. Among
// obstacles, Steps 1-3 of the planner (eq. 18-21) give every point's desired
// displacement and weight (Fig. 6 through the PD law), and the clearance is
// checked along the simulated motion. An accuracy check (energy balance and
// joint motion per step) ends a run whose integration cannot be trusted.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/collision.hpp"
#include "varm/dynamics/dynamics.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/dynamics/pd_control.hpp"
#include "varm/planning/planner.hpp"

namespace varm {

/// Every field finite and > 0 (gravity: finite), checked by Simulation.
struct SimulationOptions {
  double duration = 20.0;         ///< s, time limit
  double step = 0.0005;           ///< s, integration step h
  /// s, an integer multiple of `step`. The torque is held over a period, so the
  /// velocity feedback is stable only while B Tc / lambda_min(M) < 2.
  double control_period = 0.001;
  double tolerance = 0.005;       ///< m, end-point distance from the goal that counts as reached
  double rest_speed = 0.02;       ///< rad/s, largest |thetadot_j| that counts as at rest
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< m/s^2, world frame; off by default
  /// Accuracy check, energy balance: over a control period (tau held) the
  /// exact motion has E1 - E0 = tau . (q1 - q0), E = kinetic + potential
  /// energy. The run ends as Inaccurate when the residual exceeds this times
  /// T0 + T1 + |tau . (q1 - q0)| + |V1 - V0| (plus a round-off floor).
  double energy_tolerance = 1e-5;
  /// Accuracy check, motion per step: rad (m for prismatic joints), the largest
  /// |q_j(t + h) - q_j(t)| accepted over one integration step.
  double max_joint_motion = 0.05;

  /// The fields by their names in `simulation:` (varm/fields.hpp); `gravity`
  /// (true, false or a vector there) is read and written beside them.
  template <class Visitor>
  void visit_fields(Visitor& v) {
    v("duration", duration);
    v("step", step);
    v("control_period", control_period);
    v("tolerance", tolerance);
    v("rest_speed", rest_speed);
    v("energy_tolerance", energy_tolerance);
    v("max_joint_motion", max_joint_motion);
  }
};

/// Throws InputError naming "simulation.<option>" on non-positive or
/// non-finite durations, steps, tolerances, a non-finite gravity, a control
/// period that is not a whole number of steps, or more than 10^7 control
/// periods or steps per period.
void validate(const SimulationOptions& options);

/// Obstacles of a simulation and how they are used.
struct SimulationObstacles {
  Obstacles obstacles;
  /// Steps 1-3 constants (search_radius, k_o, k_g, weight_unit, step,
  /// goal_tolerance) and the collision model (link_radius, self_collision).
  PlannerOptions planner;
  /// true: every point's dX_i* and weight come from Steps 1-3 (eq. 18-21), the
  /// rules are not used; false: the rules drive the arm, the obstacles are only checked.
  bool avoid = true;
};

enum class SimulationStatus {
  GoalReached,       ///< end-point within tolerance and the arm nearly at rest
  TimeLimit,         ///< duration elapsed first
  NumericalFailure,  ///< singular mass matrix or a non-finite state, step or torque
  Inaccurate,        ///< the accuracy check failed: the integration cannot be trusted
  Collision,         ///< the clearance along the motion could fall to 0 (obstacles or the arm itself)
  // Of follow() (trajectory_following.hpp) only:
  Followed,               ///< the trajectory followed within the tracking tolerance and the effort limits
  TrackingErrorExceeded,  ///< the tool left the tracking tolerance of the reference
  EffortExceeded,         ///< a torque beyond a joint's effort limit was needed
};
std::string to_string(SimulationStatus status);

/// Immutable, validated description: controller and options.
class Simulation {
 public:
  /// Throws InputError naming "simulation.<option>" for invalid options
  /// (validate) and "planner.<option>" for invalid Steps 1-3 constants.
  Simulation(PdController controller, const SimulationOptions& options,
             std::optional<SimulationObstacles> obstacles = std::nullopt);

  const PdController& controller() const { return controller_; }
  const VirtualArms& arms() const { return controller_.arms(); }
  const Chain& chain() const { return controller_.arms().chain(); }
  const SimulationOptions& options() const { return options_; }
  int steps_per_period() const { return steps_per_period_; }
  int max_periods() const { return max_periods_; }
  /// Obstacles checked along the motion (and avoided when avoid); none when absent.
  const std::optional<SimulationObstacles>& obstacles() const { return obstacles_; }
  bool avoids_obstacles() const { return obstacles_ && obstacles_->avoid; }
  CollisionOptions collision_options() const;

 private:
  PdController controller_;
  SimulationOptions options_;
  std::optional<SimulationObstacles> obstacles_;
  int steps_per_period_ = 1;
  int max_periods_ = 1;
};

/// Buffers of one RK4 step.
struct Rk4Data {
  explicit Rk4Data(int dof);
  Eigen::VectorXd q, qd;          ///< stage state
  Eigen::VectorXd kq[4], kv[4];   ///< stage derivatives of q and qd
};

/// One RK4 step of length h (s, > 0) of M qdd + C qd + g = tau with tau constant
/// (units and sizes as dynamics.hpp).
/// Returns false when the forward dynamics fails (state unchanged) or the new
/// state is not finite. Allocates nothing.
bool rk4_step(const Chain& chain, DynamicsData& dynamics, Rk4Data& rk4,
              const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::Vector3d& gravity,
              double h, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qd);

/// What the checks of the run found so far (reset() clears it).
struct SimulationChecks {
  double energy = 0;            ///< J, kinetic + potential energy at the current state
  double energy_error = 0;      ///< worst relative energy-balance residual of a period
  double joint_motion = 0;      ///< largest |dq_j| of one integration step
  bool accurate = true;         ///< both within their limits at every step so far
  /// m, a lower bound of the clearance over the motion so far (+infinity
  /// without obstacles); <= 0 ends the run (Collision).
  double min_clearance = 0;
  Clearance nearest;            ///< the pair at the sample of least clearance
  double clearance = 0;         ///< m, clearance of the current state
};

/// Workspace and state of a run.
struct SimulationData {
  explicit SimulationData(const Simulation& simulation);

  /// After reset() and after integrate_period() returns Ok: its mass_matrix
  /// is M(q) at the state's q (the energy check's), for a caller's use.
  DynamicsData dynamics;
  PdControlData control;
  Rk4Data rk4;
  std::optional<PlannerWorkspace> avoidance;  ///< Steps 1-3 buffers, when obstacles are avoided
  KinematicsData check;                       ///< positions for the clearance check
  Eigen::VectorXd q_before, q_span;           ///< motion bound of one step
  Eigen::VectorXd momentum;                   ///< M qd, for the kinetic energy
  double t = 0;
  Eigen::VectorXd q, qd, tau;  ///< state and the torque held over the current period
  SimulationChecks checks;
};

/// Sets t = 0, q = start, qd = 0, tau = 0 and clears the checks (the
/// clearance is that of the start). start has m entries (asserted; not
/// checked otherwise: simulate() checks it); `data` was made from `simulation`.
void reset(const Simulation& simulation, SimulationData& data,
           const Eigen::Ref<const Eigen::VectorXd>& start);

/// reset() from a start given by the user: throws InputError ("start") for a
/// start of the wrong size, non-finite, or (after the reset) in collision.
void reset_checked(const Simulation& simulation, SimulationData& data,
                   const Eigen::Ref<const Eigen::VectorXd>& start);

/// Eq. (17) at the current state into data.tau (kinematics of all points in
/// data.control): dX_v* and W from the rules, or among obstacles that are
/// avoided from Steps 1-3 (eq. 18-21). Allocates nothing.
IkResult update_control(const Simulation& simulation, SimulationData& data);

/// How integrate_period ended.
enum class PeriodOutcome { Ok, NumericalFailure, Inaccurate, Collision };

/// steps_per_period() RK4 steps with data.tau held, each checked (joint
/// motion per step; clearance, when there are obstacles), then the energy
/// balance of the period. Stops at the first failed check. Allocates nothing.
PeriodOutcome integrate_period(const Simulation& simulation, SimulationData& data);
/// One control period: update_control, then integrate_period. A non-finite
/// torque is a NumericalFailure. Allocates nothing.
PeriodOutcome control_period(const Simulation& simulation, SimulationData& data);

/// The stability rule for the held PD law, at configuration q (docs/SIMULATION.md):
/// a scalar mass m under tau = -k x - b v held over Tc is stable exactly when
/// b Tc / m < 2 and k Tc / b < 2.
struct StabilityMargins {
  double damping = 0;    ///< Tc lambda_max(M^-1 B) (the generalised eigenvalue; < 2 needed)
  double stiffness = 0;  ///< Tc max_j K_j / B_j (< 2 needed)
};
StabilityMargins stability_margins(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& q);
/// Warnings (plain sentences) for the margins that the rule predicts to fail (>= 2).
std::vector<std::string> stability_warnings(const Simulation& simulation,
                                            const Eigen::Ref<const Eigen::VectorXd>& q);

/// The run, sampled once per control period at its start (and at the end):
/// column s of each matrix is sample s.
struct Trajectory {
  Eigen::VectorXd t;       ///< s
  Eigen::MatrixXd q;       ///< m x samples
  Eigen::MatrixXd qd;      ///< m x samples
  Eigen::MatrixXd tau;     ///< m x samples, the torque applied from that sample on
  Eigen::MatrixXd points;  ///< d n x samples: x, y (and z, d = 3 on spatial arms) of every point, the end-point last
  int samples = 0;
  /// Room for `capacity` samples of m joints and `point_rows` (d n) point coordinates.
  void resize(int m, int point_rows, int capacity) {
    t.resize(capacity);
    q.resize(m, capacity);
    qd.resize(m, capacity);
    tau.resize(m, capacity);
    points.resize(point_rows, capacity);
  }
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
  double energy_error = 0;       ///< worst relative energy-balance residual of a period
  double max_joint_motion = 0;   ///< rad, largest |dq_j| of one integration step
  /// m, lower bound of the clearance along the whole motion (+infinity without obstacles)
  double min_clearance = 0;
  Clearance nearest;             ///< the pair at the sample of least clearance
  std::vector<std::string> warnings;  ///< stability_warnings at the start
  Eigen::VectorXd final_q;
  Trajectory trajectory;
};

/// Runs from `start` (m joint values, rad or m, at rest) until the goal is
/// reached, the time limit, a failed check or a numerical failure (outcomes
/// in the status, not exceptions). Throws InputError ("start") for a start
/// of the wrong size, non-finite, or (with obstacles) in collision.
/// Allocates the trajectory once up front.
SimulationResult simulate(const Simulation& simulation, const Eigen::Ref<const Eigen::VectorXd>& start);

}  // namespace varm
