#include "varm/io/run/plan_run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "varm/error.hpp"
#include "varm/io/write/hybrid_output.hpp"
#include "varm/io/write/plan_output.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/planning/planar.hpp"
#include "varm/planning/planner_registry.hpp"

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
  const World world = run.world();
  // "global" is OMPL alone with --global-planner's algorithm.
  const PlannerEntry& entry = find_planner(options.planner, "--planner");
  PlanSettings settings;
  settings.local = run.planner;
  settings.time_limit = options.time_limit;
  settings.seed = options.seed;
  settings.global = parse_global_algorithm(options.global_planner, "--global-planner");
  PlannerOutcome outcome = entry.run({s.arms, world, s.start, s.plan_goal}, settings);
  run.result = std::move(outcome.plan);
  run.hybrid = std::move(outcome.hybrid);
  run.summary = run.hybrid ? options.planner + ": " + hybrid_summary(*run.hybrid)
                           : plan_summary(run.result) + ", " + format_quantity(run.result.time_ms, "ms");
  // Stopped by Step 5 (the local planner's status stays the plan's): what frees it.
  const PlanStatus st = run.result.status;
  if (plan_run_is_local(run) && (st == PlanStatus::Collision || st == PlanStatus::MarginBlocked) &&
      !run.result.hint.empty())
    run.summary += "; " + run.result.hint;
  return run;
}

void write_plan_run_json(std::ostream& out, const Scenario& scenario, const PlanRun& run) {
  if (run.hybrid)
    write_hybrid_plan_json(out, run.options.planner, run.options.global_planner, scenario, run.obstacles,
                           run.planner, *run.hybrid, run.scene ? &*run.scene : nullptr);
  else
    write_plan_json_for(out, run.options.planner, scenario, run.obstacles, run.planner, run.result,
                        run.scene ? &*run.scene : nullptr);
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
  return run.scene ? plan_html_3d(scenario, *run.scene, run.result)
                   : plan_html(scenario, run.obstacles, run.planner, run.result);
}

}  // namespace varm::io
