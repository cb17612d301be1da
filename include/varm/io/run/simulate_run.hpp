#pragma once
// `varm simulate` as a library call: the validation and the run of the command
// in one function, then the writers of its outputs (the CLI and the Python
// module call the same code).

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/simulation/simulation.hpp"
#include "varm/simulation/trajectory_following.hpp"

namespace varm::io {

/// Everything the outputs of one `varm simulate` need.
struct SimulateRun {
  Simulation simulation;              ///< read_simulation(scenario)
  std::optional<SpatialScene> scene;  ///< spatial arms: the arm's geometry and the 3D obstacles
  /// The result; on spatial arms min_clearance comes from the whole-motion
  /// check, and a collision there sets status Collision and reached false.
  SimulationResult result;
  /// Spatial arms: the pair that set min_clearance, {"link", "obstacle" | "other_link"}
  /// (1-based), null when none (no geometry or no finite clearance). Planar: null.
  nlohmann::json min_clearance_between;
  std::string nearest;                ///< spatial arms: describe_nearest of the check ("" when none)
  std::string summary;                ///< the stderr line after "varm simulate: <name>: "
  /// The run's own warnings, in the CLI's order (the spatial scene's, spatial
  /// obstacles are checked, not avoided; then result.warnings); the scenario's are Scenario::warnings.
  std::vector<std::string> warnings;
  /// With `simulation.follow`: the tracking report of follow() (result is
  /// then the run of follow(), its status Followed when the trajectory was followed).
  std::optional<TrackingReport> tracking;
  bool reached() const { return result.reached; }
};

/// Validates and runs, as `varm simulate` does: read_simulation (with
/// `simulation.follow`: read_following, and follow() instead of simulate()); on spatial
/// arms read_spatial_scene, check_spatial_start and after the run
/// check_spatial_motion; on planar arms check_start_and_goal. Throws
/// InputError naming the field. The `--html` refusal on planar arms is the caller's.
SimulateRun run_simulate(const Scenario& scenario);

/// The JSON of `varm simulate` (simulation_json; spatial arms add
/// "collision_geometry" and "min_clearance_between").
void write_simulate_run_json(std::ostream& out, const Scenario& scenario, const SimulateRun& run);
std::string simulate_run_json(const Scenario& scenario, const SimulateRun& run);
/// The CSV of `varm simulate --csv` (simulation_csv).
std::string simulate_run_csv(const SimulateRun& run);
/// The SVG of `varm simulate --svg` (simulation_svg).
std::string simulate_run_svg(const Scenario& scenario, const SimulateRun& run);
/// The 3D viewer of `varm simulate --html`. Spatial arms only: InputError
/// naming "--html" on a planar one.
std::string simulate_run_html(const Scenario& scenario, const SimulateRun& run);

}  // namespace varm::io
