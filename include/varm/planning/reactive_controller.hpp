#pragma once
// Reactive whole-arm control (DESIGN.md, "Moving obstacles and reactive
// control"): the virtual-arm step of Steps 1-5 (eq. 18-21) every control
// period, in closed loop, among obstacles that move between steps, with the
// joint position and velocity limits as strict levels of the priority solver
// and a velocity damper on the approach speed of each point to its nearest
// obstacle and of each link's nearest point to each near obstacle (distance
// and closing speed, so that a moving obstacle is avoided before it is
// near). docs/REACTIVE.md states the law.

#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "varm/geometry/obstacle_motion.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm {

/// Constants of the controller; the scenario's `controller:` block sets them by these names.
struct ReactiveOptions {
  double rate = 1000.0;  ///< Hz, > 0: control periods per second
  /// The velocity damper (NEO's form): a point at distance d < influence
  /// from its nearest obstacle, and (spatial arms) a link's nearest point to
  /// an obstacle at distance d < influence, may approach it at most at
  /// damper_gain (d - stop) / (influence - stop) m/s.
  bool damper = true;
  double influence = 0.3;     ///< m, > stop
  double stop = 0.02;         ///< m, >= 0
  double damper_gain = 1.0;   ///< m/s, > 0
  /// Joint speeds at most this fraction of the velocity limits (0, 1].
  double velocity_scaling = 1.0;
  /// m/s, > 0: the actual end-point's desired speed: f(n) of eq. (19) is
  /// speed / rate per period (planner.step is not used).
  double speed = 0.25;
  /// Step 5's memory across periods (PlannerWorkspace::step5; docs/REACTIVE.md,
  /// "Step time"): after a period whose Step 5 moved only with joints held
  /// still, the next period whose first attempt fails on pairs those joints
  /// hold tries that outcome at once instead of re-doing its re-weightings
  /// and halvings; Step 5's check decides as before. false: every period's
  /// Step 5 runs the paper's sequence from scratch.
  bool remember_step5 = true;
  /// Not a scenario key (tests): the damper level solved on all its n + m K
  /// rows, the inactive ones zero, instead of on its active rows alone (the
  /// same step up to rounding, at the cost of the larger decomposition).
  bool reference_solve = false;
  template <class Visitor>
  void visit_fields(Visitor& v) {
    v("rate", rate);
    v("speed", speed);
    v("damper", damper);
    v("influence", influence);
    v("stop", stop);
    v("damper_gain", damper_gain);
    v("velocity_scaling", velocity_scaling);
    v("remember_step5", remember_step5);
  }
};
/// Throws InputError naming "controller.<name>" for a value out of range.
void validate(const ReactiveOptions& options);

enum class ControlStatus {
  Moving,     ///< a command toward the goal
  AtGoal,     ///< the goal is met; the command holds the arm
  Blocked,    ///< no step keeps the clearance; the command stops the arm
  Numerical,  ///< the solver gave a non-finite step; the command stops the arm
};
std::string to_string(ControlStatus s);

/// What one step returns (owned by the controller, valid until the next step).
struct ControlCommand {
  ControlStatus status = ControlStatus::Moving;
  Eigen::VectorXd qd;  ///< m: joint velocity for the next period (rad/s or m/s)
  Eigen::VectorXd dq;  ///< m: the position increment qd / rate
  double clearance = 0.0;     ///< m, of the arm at the measured q (exact below influence)
  double closing_speed = 0.0; ///< m/s, the fastest approach of a point or a link to a near obstacle (>= 0)
  double goal_distance = 0.0; ///< the target's measure at q (goal_measure)
  bool damped = false;        ///< the damper bound some point or link this step
  double step_time_us = 0.0;  ///< wall time of this step
  StepStatus planner = StepStatus::Moved;  ///< what the planner's step (Steps 1-5) returned
  /// Per point (n each): the distance d to its nearest obstacle (+infinity
  /// beyond `influence` or with no obstacle), the command's approach speed
  /// to it (m/s, first order: n . v_obstacle - n . J_i qd, n the unit vector
  /// from the obstacle to the point; 0 where d is infinite) and the damper's
  /// bound on it (+infinity where d is, or with the damper off).
  Eigen::VectorXd distance, approach, bound;
  int active = 0;  ///< points whose bound the step holds at equality (the damper level's rows)
  /// Per link (m each; spatial arms): the damper on each link's nearest point
  /// to each obstacle within `influence` (the point of the link's primitives
  /// nearest the shape). Of link k's pairs, the one whose approach is nearest
  /// its bound (or farthest beyond): its distance, approach and bound, as per
  /// point above (+infinity, 0, +infinity when no obstacle is near, and on a planar arm).
  Eigen::VectorXd link_distance, link_approach, link_bound;
  int link_active = 0;  ///< link-obstacle pairs whose bound the step holds at equality
  /// The arm's own checked link pairs (spatial arms; ArmCollisionModel::
  /// self_pairs) within `influence`, each a damper row on the rate of its
  /// distance (docs/REACTIVE.md): the least distance (+infinity when none is
  /// near) and the rows held at equality.
  double self_distance = std::numeric_limits<double>::infinity();
  int self_active = 0;
  /// The damper level was met within the joint bounds (false: no command
  /// within the limits keeps every bound; the limits win).
  bool damper_met = true;
  /// The work of this step, counted (what its time depends on): Step 5's
  /// re-weightings, halvings and joints held still in the planner's step
  /// (StepResult), the damper level's solves (active-set passes) and the
  /// link-obstacle pairs within `influence` (spatial).
  int reweights = 0, halvings = 0, frozen = 0;
  /// The planner's step moved by the previous period's Step 5 outcome
  /// (StepResult::remembered; ReactiveOptions::remember_step5).
  bool remembered = false;
  int damper_solves = 0;
  int link_pairs = 0;
};

/// Holds its own copies of the world's obstacles (placed by set_obstacle_pose
/// or place_obstacles) and every buffer; `arms` and the world's model must
/// outlive it.
/// The planner options of the controller's step unless a scenario gives them:
/// hybrid_local_defaults() with Step 2-1's mean avoidance (mean_avoidance: the
/// unit sum of two nearly opposite pushes flips every period between two
/// walls, and the step chatters).
PlannerOptions reactive_planner_defaults();

class ReactiveController {
 public:
  /// Throws InputError naming the field ("controller.<name>", "planner.<name>",
  /// "goal", "velocity_limits" (not m finite values > 0)).
  ReactiveController(const VirtualArms& arms, const World& world, const Goal& goal,
                     const Eigen::VectorXd& velocity_limits, const ReactiveOptions& options = {},
                     const PlannerOptions& planner = reactive_planner_defaults());

  /// The command from the measured state at time t (s). InputError naming
  /// "q" / "qd" for a size other than m or a non-finite value. Allocates nothing.
  const ControlCommand& step(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qd,
                             double t);
  /// Obstacle i (0-based) now has its reference point (reference_point) at
  /// `position`, moving at `velocity`. InputError naming "obstacle" / "position"
  /// / "velocity". Allocates nothing.
  void set_obstacle_pose(int i, const Eigen::Vector3d& position,
                         const Eigen::Vector3d& velocity = Eigen::Vector3d::Zero());
  /// Every obstacle where `motions` puts it at time t, with its velocity there. Allocates nothing.
  void place_obstacles(const ObstacleMotions& motions, double t);
  /// A new goal (may move). InputError naming "goal". Allocates when the goal's kind changes.
  void set_goal(const Goal& goal);

  ~ReactiveController();
  ReactiveController(ReactiveController&&) noexcept;
  ReactiveController& operator=(ReactiveController&&) noexcept;

  const ReactiveOptions& options() const { return options_; }
  const World& world() const;  ///< the world at the obstacles' current poses
  const Goal& goal() const;
  const ControlCommand& command() const;  ///< the last step's
  int num_obstacles() const;
  /// Obstacle i's velocity as last set (m/s).
  Eigen::Vector3d obstacle_velocity(int i) const;
  /// The planner options the step runs with (step = speed / rate, ...).
  const PlannerOptions& planner_options() const;

 private:
  ReactiveOptions options_;
  struct Impl;
  std::unique_ptr<Impl> impl_;  // Implementation in src/planning/reactive_controller.cpp.
};

}  // namespace varm
