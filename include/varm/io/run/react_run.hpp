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
};

/// Validates and runs as `varm react` does. Throws InputError naming the field.
ReactRun run_react(const Scenario& scenario, const ReactRunOptions& options = {});

std::string react_run_json(const Scenario& scenario, const ReactRun& run);
std::string react_run_csv(const ReactRun& run);
/// The 3D viewer with the obstacles moving (spatial arms; InputError naming "--html" otherwise).
std::string react_run_html(const Scenario& scenario, const ReactRun& run);

}  // namespace varm::io
