#pragma once
// `varm react` as a library call: the reactive controller
// (planning/reactive_controller.hpp) in closed loop on the arm's dynamics
// (eq. 17 and the integrator of `simulate`, with its accuracy checks) among
// the scenario's moving obstacles; then the exact check of the executed
// motion against the moving shapes (planning/moving_path_check.hpp).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/planning/moving_path_check.hpp"
#include "varm/planning/reactive_controller.hpp"
#include "varm/simulation/simulation.hpp"

namespace varm::io {

struct ReactRunOptions {
  std::optional<bool> damper;  ///< overrides `controller.damper` (the bench's peer without it)
};

/// Everything the outputs of one `varm react` need.
struct ReactRun {
  /// status GoalReached only when the goal is met at the end and the exact
  /// moving check found no contact; Collision when it did; TimeLimit, ...
  SimulationResult result;
  MovingCheckResult check;          ///< the executed motion against the moving shapes
  bool contact() const { return !check.collision_free; }
  double step_time_median_us = 0, step_time_p99_us = 0, step_time_max_us = 0;
  std::string summary;              ///< the stderr line after "varm react: <name>: "
  std::vector<std::string> warnings;
  bool reached() const { return result.reached; }
  /// The dynamics and integrator (simulate's, control_period = 1 / controller.rate, no obstacles).
  std::optional<Simulation> simulation;
  std::optional<SpatialScene> scene;  ///< spatial arms: the arm's geometry and the obstacles as built
  ReactiveOptions controller;         ///< the options run with (ReactRunOptions applied)
  int damped_periods = 0;             ///< periods whose command the damper bound
  int blocked_periods = 0;            ///< periods the planner's step was blocked (Step 5)
  int damper_unmet_periods = 0;       ///< periods where no command within the limits kept every damper bound
  double peak_closing_speed = 0.0;    ///< m/s, the largest commanded approach of a point to its nearest obstacle
  PdGains gains;                      ///< K_j, B_j of the run (eq. 17')
  /// "inertia": both derived from the arm's inertia at the start (inertia_gains),
  /// "partly inertia": one of k, b written, "written": both as the scenario writes them.
  std::string gains_rule = "written";
  double bandwidth = 0.0;             ///< rad/s, omega of the derived gains (0 when written)
  double damping_margin = 0.0;        ///< Tc lambda_max(M^-1 B) at the start (< 2 for a stable held law)
};

/// Validates and runs as `varm react` does. Throws InputError naming the field.
ReactRun run_react(const Scenario& scenario, const ReactRunOptions& options = {});

/// The controller of a scenario as run_react builds it, with the world and
/// geometry it refers to (Python's varm.Controller). Neither copied nor moved:
/// the controller holds references into it.
class ScenarioController {
 public:
  /// Throws InputError naming the field, as run_react does before its run.
  explicit ScenarioController(Scenario scenario, const ReactRunOptions& options = {});
  ScenarioController(const ScenarioController&) = delete;
  ScenarioController& operator=(const ScenarioController&) = delete;

  const Scenario& scenario() const { return scenario_; }
  ReactiveController& controller() { return *controller_; }
  const ReactiveController& controller() const { return *controller_; }
  /// The velocity limits the controller holds (rad/s or m/s per joint).
  const Eigen::VectorXd& velocity_limits() const { return velocity_limits_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  Scenario scenario_;
  std::optional<SpatialScene> scene_;
  std::optional<World> world_;
  Eigen::VectorXd velocity_limits_;
  std::vector<std::string> warnings_;
  std::optional<ReactiveController> controller_;
};

std::string react_run_json(const Scenario& scenario, const ReactRun& run);
std::string react_run_csv(const ReactRun& run);
/// The 3D viewer with the obstacles moving (spatial arms; InputError naming "--html" otherwise).
std::string react_run_html(const Scenario& scenario, const ReactRun& run);

}  // namespace varm::io
