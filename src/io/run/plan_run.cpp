#include "varm/io/run/plan_run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "varm/error.hpp"
#include "varm/io/write/hybrid_output.hpp"
#include "varm/io/write/plan_output.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/planning/planar.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/io/write/trajectory_output.hpp"
#include "varm/trajectory/timed_path_check.hpp"

namespace varm::io {

void check_plan_run_options(const PlanRunOptions& options) {
  check_choice("--planner", options.planner, planner_names());
  check_choice("--global-planner", options.global_planner, kPlanRunGlobalPlanners);
  // As the command line's check (positive_seconds): finite, so that Python's
  // time_limit=inf is refused as --time-limit inf is (beyond 1e9 s: no limit).
  if (!(options.time_limit > 0) || !std::isfinite(options.time_limit))
    throw InputError("--time-limit", "a positive finite number of seconds", format_number(options.time_limit));
}

World PlanRun::world() const {
  return scene ? World(scene->model, scene->shapes, scene->spheres) : planar_world(obstacles, planner);
}

namespace {

bool plan_run_is_local(const PlanRun& run) { return !run.hybrid; }

// The timing of the plan's path in its world, every blend checked as the
// path was (trajectory/timed_path_check.hpp).
TimingResult plan_run_timing(const Scenario& s, const PlanRun& run, const World& world) {
  PathCheckOptions check;
  check.resolution = run.planner.check_resolution;
  check.collision = {run.planner.link_radius, run.planner.self_collision};
  return time_parameterize_checked(s.arms, world, run.result.path, run.timing_header.limits,
                                   run.timing_header.options, check, nullptr);
}

// ", trajectory 2.345 s, 2346 samples at 1000 Hz" or why there is none.
std::string timing_summary(const PlanRun& run) {
  if (!run.options.trajectory) return "";
  if (!run.timing) return "; no trajectory: the plan did not reach its goal";
  const TimingResult& t = *run.timing;
  if (t.status != TimingStatus::Ok)
    return "; no trajectory: more than " + std::to_string(kMaxTimingSamples) +
           " samples would be needed (a lower trajectory.rate, or higher limits)";
  return "; trajectory " + format_quantity(t.trajectory.duration, "s") + ", " +
         std::to_string(t.trajectory.t.size()) + " samples at " + format_quantity(run.timing_header.options.rate, "Hz");
}

}  // namespace

PlannerOptions read_plan_run_planner(const Scenario& s, const PlanRunOptions& options) {
  // The hybrid's local phases have their own defaults (stall rule, grown step on).
  const bool hybrid = find_planner(options.planner, "--planner").hybrid_defaults;
  PlannerOptions planner = hybrid ? s.planner.hybrid : s.planner.local;
  if (s.spatial())
    for (const char* key : {"link_radius", "self_collision"})
      if (s.planner.sets(key))
        s.planner.keys.at(key).fail(
            "no such key on a spatial arm (arm.link_radius and arm.ignore_self_pairs set its geometry)",
            "'" + std::string(key) + "'");
  return planner;
}

PlanRun run_plan(const Scenario& s, const PlanRunOptions& options) {
  check_plan_run_options(options);
  PlanRun run;
  run.options = options;
  run.planner = read_plan_run_planner(s, options);
  // The limits of a trajectory before any planning: a missing one is bad input.
  if (options.trajectory) {
    run.timing_header.limits = timing_limits(s);
    run.timing_header.options = timing_options(s, options.trajectory_options.value_or(s.trajectory));
    run.timing_header.joints = limit_joint_names(s.arms, s.arm_info);
    // What the timing refuses (a jerk limit, for now) is refused before
    // planning too: the timing of the start alone checks limits and options.
    time_parameterize({s.start}, run.timing_header.limits, run.timing_header.options);
  }
  // A start whose joint values lose more than the goal tolerance to rounding
  // (wrapped and shifted back, or stepped) ends where rounding puts it.
  const StartPrecision precision = start_precision(s.arms, s.start, run.planner.goal_tolerance);
  if (!precision.ok) s.start_field.fail(precision.expected, precision.found);
  // A planar arm among planar obstacles, or a spatial one (URDF) among 3D shapes.
  if (s.spatial()) {
    run.scene = read_spatial_scene(s);
    run.warnings = run.scene->warnings;
    check_spatial_plan(s, *run.scene, run.planner.check_resolution);
  } else {
    run.obstacles = s.obstacles;
    check_start_and_goal(s, run.obstacles, {run.planner.link_radius, run.planner.self_collision},
                         run.planner.check_resolution, run.planner.goal_tolerance);
  }
  const std::string still = still_obstacles_warning(s, "plan");
  if (!still.empty()) run.warnings.push_back(still);
  const World world = run.world();
  // "global" is OMPL alone with --global-planner's algorithm.
  const PlannerEntry& entry = find_planner(options.planner, "--planner");
  PlanSettings settings;
  settings.local = run.planner;
  settings.time_limit = options.time_limit;
  settings.seed = options.seed;
  settings.global = parse_global_algorithm(options.global_planner, "--global-planner");
  settings.hybrid = s.hybrid;
  PlannerOutcome outcome = entry.run({s.arms, world, s.start, s.plan_goal}, settings);
  run.result = std::move(outcome.plan);
  run.hybrid = std::move(outcome.hybrid);
  run.summary = run.hybrid ? options.planner + ": " + hybrid_summary(*run.hybrid)
                           : plan_summary(run.result) + ", " + format_quantity(run.result.time_ms, "ms");
  // Stopped by Step 5 (the local planner's status stays the plan's): what frees it.
  const PlanStatus st = run.result.status;
  if (plan_run_is_local(run) && (st == PlanStatus::StepBlocked || st == PlanStatus::MarginBlocked) &&
      !run.result.hint.empty())
    run.summary += "; " + run.result.hint;
  if (options.trajectory && run.reached()) run.timing = plan_run_timing(s, run, world);
  run.summary += timing_summary(run);
  return run;
}

void write_plan_run_json(std::ostream& out, const Scenario& scenario, const PlanRun& run) {
  // "trajectory": the timing's summary when one was asked for (null: the plan did not reach).
  nlohmann::json extra = nlohmann::json::object();
  if (run.options.trajectory)
    extra["trajectory"] = run.timing ? trajectory_summary_json(run.timing_header, *run.timing) : nlohmann::json();
  if (run.hybrid)
    write_hybrid_plan_json(out, run.options.planner, run.options.global_planner, scenario, run.obstacles,
                           run.planner, *run.hybrid, run.scene ? &*run.scene : nullptr, &extra);
  else
    write_plan_json_for(out, run.options.planner, scenario, run.obstacles, run.planner, run.result,
                        run.scene ? &*run.scene : nullptr, &extra);
}

void write_plan_run_trajectory(std::ostream& out, const PlanRun& run, const std::string& format) {
  if (!run.timed()) throw std::logic_error("write_plan_run_trajectory: the run has no trajectory");
  if (format == "csv")
    write_trajectory_csv(out, run.timing->trajectory);
  else
    write_trajectory_json(out, run.timing_header, *run.timing);
}

std::string plan_run_trajectory_json(const PlanRun& run) {
  std::ostringstream out;
  write_plan_run_trajectory(out, run, "json");
  return out.str();
}

std::string plan_run_json(const Scenario& scenario, const PlanRun& run) {
  std::ostringstream out;
  write_plan_run_json(out, scenario, run);
  return out.str();
}

void write_plan_run_csv(std::ostream& out, const Scenario& scenario, const PlanRun& run) {
  write_plan_csv(out, scenario, run.world(), run.result);
}

std::string plan_run_svg(const Scenario& scenario, const PlanRun& run, bool areas) {
  if (run.scene) throw InputError("--svg", "a planar arm (a spatial plan is drawn with --html)", "a spatial arm");
  return plan_svg(scenario, run.obstacles, run.planner, run.result, areas);
}

std::string plan_run_html(const Scenario& scenario, const PlanRun& run) {
  const TimedTrajectory* timed = run.timed() ? &run.timing->trajectory : nullptr;
  return run.scene ? plan_html_3d(scenario, *run.scene, run.result, timed)
                   : plan_html(scenario, run.obstacles, run.planner, run.result, timed);
}

}  // namespace varm::io
