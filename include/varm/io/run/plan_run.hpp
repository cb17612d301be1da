#pragma once
// `varm plan` as a library call: the validation and the run of the command in
// one function, then the writers of its outputs. The CLI and the Python module
// call the same code, so that their outputs agree byte for byte.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/obstacles.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/trajectory_io.hpp"
#include "varm/io/write/trajectory_output.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm::io {

/// The choices of PlanRunOptions::global_planner (::planner: planner_names()
/// of planning/planner_registry.hpp).
inline const std::vector<std::string> kPlanRunGlobalPlanners = {"varm_rrt_connect", "rrt_connect", "prm",
                                                                  "kpiece1", "bitrrt", "rrt"};

/// The command-line options of `varm plan` (same names and defaults).
struct PlanRunOptions {
  std::string planner = "hybrid";            ///< --planner: a name of planner_registry()
  std::string global_planner = "varm_rrt_connect";  ///< --global-planner: one of kPlanRunGlobalPlanners
  double time_limit = 5.0;                   ///< --time-limit, s, > 0 (beyond 1e9: none)
  unsigned seed = 1;                         ///< --seed
  /// --trajectory: time the path when it reaches its goal (limits: and
  /// trajectory: of the scenario, io/read/trajectory_io.hpp).
  bool trajectory = false;
  /// Python's trajectory={...}: the scenario's `trajectory:` with these keys replaced.
  std::optional<TrajectorySection> trajectory_options;
};

/// Throws InputError naming "--planner", "--global-planner" or "--time-limit"
/// for an option out of its range (run_plan calls it first).
void check_plan_run_options(const PlanRunOptions& options);

/// Everything the outputs of one `varm plan` need.
struct PlanRun {
  PlanRunOptions options;
  PlannerOptions planner;                  ///< `planner:` (the time limit is options.time_limit)
  Obstacles obstacles;                     ///< planar arms (empty on spatial ones)
  std::optional<SpatialScene> scene;       ///< spatial arms
  PlanResult result;                       ///< the path (hybrid/global: hybrid->plan)
  std::optional<HybridResult> hybrid;      ///< when the planner was "hybrid" or "global"
  std::string summary;                     ///< the stderr line after "varm plan: <name>: "
  std::vector<std::string> warnings;       ///< the spatial scene's (Scenario::warnings are the scenario's)
  /// options.trajectory: the limits, options and joint names of the timing
  /// (set before planning), and the timing of a plan that reached its goal.
  TrajectoryHeader timing_header;
  std::optional<TimingResult> timing;
  /// A trajectory file can be written: the timing ran and its status is Ok.
  bool timed() const { return timing && timing->status == TimingStatus::Ok; }
  bool reached() const { return result.reached(); }
  /// The world planned in: views of `obstacles` or `scene`, valid while this run lives unmoved.
  World world() const;
};

/// The `planner:` section as run_plan reads it: the scenario's (read at load;
/// over hybrid_local_defaults() for the planner "hybrid"), and on spatial arms the refusal
/// of planner.link_radius and planner.self_collision (InputError naming them).
PlannerOptions read_plan_run_planner(const Scenario& scenario, const PlanRunOptions& options);

/// Validates and runs, as `varm plan` does: check_plan_run_options,
/// read_plan_run_planner; on spatial arms read_spatial_scene and
/// check_spatial_plan; on planar arms read_obstacles and check_start_and_goal. Throws InputError
/// naming the field. The `--svg` refusal on spatial arms is the caller's.
/// With options.trajectory, timing_limits and timing_options first (an
/// InputError naming "limits.acceleration" and the like before any
/// planning), then, when the plan reached its goal, the timing of its path
/// in the plan's world (every blended configuration checked as the path was).
PlanRun run_plan(const Scenario& scenario, const PlanRunOptions& options = {});

/// The JSON of `varm plan` (plan_output.hpp, hybrid_output.hpp), streamed.
void write_plan_run_json(std::ostream& out, const Scenario& scenario, const PlanRun& run);
std::string plan_run_json(const Scenario& scenario, const PlanRun& run);
/// The CSV of `varm plan --csv`.
void write_plan_run_csv(std::ostream& out, const Scenario& scenario, const PlanRun& run);
/// The SVG of `varm plan --svg` (`areas`: --areas). Planar arms only:
/// InputError naming "--svg" on a spatial one.
std::string plan_run_svg(const Scenario& scenario, const PlanRun& run, bool areas = false);
/// The file of `varm plan --trajectory OUT`: `format` "csv" or "json"
/// (trajectory_format; trajectory_output.hpp). Only for a run that timed().
void write_plan_run_trajectory(std::ostream& out, const PlanRun& run, const std::string& format);
std::string plan_run_trajectory_json(const PlanRun& run);
/// The HTML of `varm plan --html`: the canvas animation (planar) or the 3D
/// viewer (spatial); a run that timed() plays its trajectory in real time.
std::string plan_run_html(const Scenario& scenario, const PlanRun& run);

}  // namespace varm::io
