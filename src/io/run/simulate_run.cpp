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

namespace {

// The trajectory should start where the arm does, at rest: a warning when not.
void check_follow_start(const Scenario& scenario, std::vector<std::string>& warnings) {
  const TimedTrajectory& r = *scenario.simulation.follow;
  const std::string where = scenario.simulation.follow_place.name + " ('" + scenario.simulation.follow_written + "')";
  Eigen::Index j = 0;
  const double off = (r.q.col(0) - scenario.start).cwiseAbs().maxCoeff(&j);
  if (off > 1e-6)
    warnings.push_back(where + ": the trajectory starts " + format_number(off) + " rad (m) from `start` at joint " +
                       std::to_string(j + 1) + ": the arm starts off its reference");
  const double speed = r.qd.col(0).cwiseAbs().maxCoeff(&j);
  if (speed > 1e-6)
    warnings.push_back(where + ": the trajectory starts moving (" + format_number(speed) + " rad/s at joint " +
                       std::to_string(j + 1) + ") while the arm starts at rest");
}

// ", peak torque 92 N m at joint 2, effort limit 87 N m" (the joint of the largest peak/limit ratio).
std::string effort_text(const TrackingReport& t) {
  Eigen::Index j = 0;
  const Eigen::VectorXd ratio = t.peak_torque.cwiseQuotient(t.effort);
  if (ratio.size() == 0) return "";
  ratio.maxCoeff(&j);
  if (!std::isfinite(t.effort[j])) return "";
  return ", peak torque " + format_quantity(t.peak_torque[j], "N m") + " at joint " + std::to_string(j + 1) +
         " (effort limit " + format_quantity(t.effort[j], "N m") + ")";
}

}  // namespace

SimulateRun run_simulate(const Scenario& scenario) {
  std::optional<TrajectoryFollowing> following;
  if (scenario.simulation.follow) following.emplace(read_following(scenario));
  SimulateRun run{following ? following->simulation() : read_simulation(scenario), std::nullopt, {}, nullptr, {}, {},
                  {}, std::nullopt};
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
  const std::string still = still_obstacles_warning(scenario, "simulate");
  if (!still.empty()) run.warnings.push_back(still);
  if (following) check_follow_start(scenario, run.warnings);
  SimulationResult& result = run.result;
  if (following) {
    FollowResult followed = follow(*following, scenario.start);
    result = std::move(followed.run);
    run.tracking = std::move(followed.tracking);
  } else {
    result = simulate(run.simulation, scenario.start);
  }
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
  const std::string errors =
      run.tracking ? ", max tool error " + format_length(run.tracking->max_tool_error) + ", max joint error " +
                         format_quantity(run.tracking->max_joint_error, "rad") + effort_text(*run.tracking)
                   : ", end-point error " + format_length(result.end_error);
  run.summary = std::string(to_string(result.status)) + " at t = " + format_quantity(result.time, "s") + errors +
                (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance)
                                                     : std::string()) +
                (run.nearest.empty() ? std::string() : " (" + run.nearest + ")");
  return run;
}

void write_simulate_run_json(std::ostream& out, const Scenario& scenario, const SimulateRun& run) {
  if (!run.scene && !run.tracking) {
    out << simulation_json(scenario, run.simulation, run.result);
    return;
  }
  nlohmann::json j = nlohmann::json::parse(simulation_json(scenario, run.simulation, run.result));
  if (run.scene) {
    // Spatial arms: which geometry was checked, and the pair of the certified clearance.
    j["collision_geometry"] = run.scene->geometry;
    j["collision_model"] = collision_model_json(*run.scene, scenario.arm_info);
    j["min_clearance_between"] = run.min_clearance_between;
  }
  if (run.tracking) j["follow"] = tracking_json(*run.tracking, run.result, scenario.simulation.follow_written);
  out << j.dump(2) << "\n";
}

std::string simulate_run_json(const Scenario& scenario, const SimulateRun& run) {
  std::ostringstream out;
  write_simulate_run_json(out, scenario, run);
  return out.str();
}

std::string simulate_run_csv(const SimulateRun& run) {
  return simulation_csv(run.simulation, run.result, run.tracking ? &*run.tracking : nullptr);
}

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
