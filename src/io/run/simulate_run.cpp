#include "varm/io/write/collision_model.hpp"
#include "varm/io/run/simulate_run.hpp"

#include <cmath>
#include <sstream>

#include "varm/error.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/write/simulation_output.hpp"
#include "varm/io/write/viewer3d.hpp"
#include "varm/planning/path_check.hpp"

namespace varm::io {

SimulateRun run_simulate(const Scenario& scenario) {
  SimulateRun run{read_simulation(scenario), std::nullopt, {}, nullptr, {}, {}, {}};
  // Spatial arms: the 3D obstacles and the arm itself, checked at the start
  // and along the whole motion (not avoided).
  if (scenario.spatial()) {
    run.scene = read_spatial_scene(scenario);
    run.warnings = run.scene->warnings;
    check_spatial_start(scenario, *run.scene);
    if (!run.scene->shapes.empty())
      run.warnings.push_back("obstacles: a spatial arm's obstacles are checked along the motion, not avoided");
  } else {
    // The goal must be reachable and outside the obstacles (the start is
    // checked by read_simulation with the planner's collision options; on
    // spatial arms read_simulation checked the goal's reach in 3D).
    check_start_and_goal(scenario, scenario.obstacles, {});
  }
  SimulationResult& result = run.result;
  result = simulate(run.simulation, scenario.start);
  if (run.scene) {
    const PathCheckResult check =
        check_spatial_motion(scenario, *run.scene, result.trajectory.q, result.trajectory.samples);
    result.min_clearance = check.min_clearance;
    run.nearest = describe_nearest(check);
    const ArmClearance& c = check.nearest;
    if (c.link >= 0 && std::isfinite(check.min_clearance)) {
      run.min_clearance_between = {{"link", c.link + 1}};
      if (c.obstacle >= 0) run.min_clearance_between["obstacle"] = c.obstacle + 1;
      if (c.other_link >= 0) run.min_clearance_between["other_link"] = c.other_link + 1;
    }
    if (!check.collision_free) {
      result.status = SimulationStatus::Collision;
      result.reached = false;
    }
  }
  run.warnings.insert(run.warnings.end(), result.warnings.begin(), result.warnings.end());
  run.summary = std::string(to_string(result.status)) + " at t = " + format_quantity(result.time, "s") +
                ", end-point error " + format_length(result.end_error) +
                (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance)
                                                     : std::string()) +
                (run.nearest.empty() ? std::string() : " (" + run.nearest + ")");
  return run;
}

void write_simulate_run_json(std::ostream& out, const Scenario& scenario, const SimulateRun& run) {
  if (!run.scene) {
    out << simulation_json(scenario, run.simulation, run.result);
    return;
  }
  // Spatial arms: which geometry was checked, and the pair of the certified clearance.
  nlohmann::json j = nlohmann::json::parse(simulation_json(scenario, run.simulation, run.result));
  j["collision_geometry"] = run.scene->geometry;
  j["collision_model"] = collision_model_json(*run.scene, scenario.arm_info);
  j["min_clearance_between"] = run.min_clearance_between;
  out << j.dump(2) << "\n";
}

std::string simulate_run_json(const Scenario& scenario, const SimulateRun& run) {
  std::ostringstream out;
  write_simulate_run_json(out, scenario, run);
  return out.str();
}

std::string simulate_run_csv(const SimulateRun& run) { return simulation_csv(run.simulation, run.result); }

std::string simulate_run_svg(const Scenario& scenario, const SimulateRun& run) {
  return simulation_svg(scenario, run.simulation, run.result);
}

std::string simulate_run_html(const Scenario& scenario, const SimulateRun& run) {
  if (!run.scene)
    throw InputError("--html", "a spatial arm (the 3D viewer; a planar simulation has --svg)", "a planar arm");
  // The 3D viewer: the motion in real time, the arm's collision primitives and the obstacles.
  Viewer3dInput view;
  view.title = "varm simulate: " + scenario.name;
  view.arms = &scenario.arms;
  view.model = &run.scene->model;
  view.shapes = &run.scene->shapes;
  const SimulationResult& result = run.result;
  const Trajectory& tr = result.trajectory;
  for (int k = 0; k < tr.samples; ++k) {
    view.path.push_back(tr.q.col(k));
    view.times.push_back(tr.t[k]);
  }
  view.goal = scenario.goal_point;
  view.status = std::string(to_string(result.status)) + ", end-point error " + format_length(result.end_error) +
                (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance)
                                                     : std::string());
  return viewer3d_html(view);
}

}  // namespace varm::io
