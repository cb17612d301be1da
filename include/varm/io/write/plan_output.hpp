#pragma once
// Results of `varm plan`: JSON, CSV, an SVG like the paper's Fig. 6 and a
// self-contained HTML animation.

#include <ostream>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/planner.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm::io {

/// DESIGN.md's result object, plus the goal, the end-point trace, the Step 5
/// totals, the path check and the options used. Non-finite numbers are null.
std::string plan_json(const Scenario& scenario, const Obstacles& obstacles,
                      const PlannerOptions& options, const PlanResult& result);
/// "<status>, N steps, end error .., min clearance ..." (format_length).
std::string plan_summary(const PlanResult& result);
/// plan_json's fields, "path" and "end_point" null: to add fields before
/// write_plan_json writes them.
nlohmann::json plan_json_fields(const Scenario& scenario, const PlannerOptions& options, const PlanResult& result);
/// Streams `fields` as one JSON object (the layout of dump(1), a waypoint per
/// line), with "path" and "end_point" written from `result` when null: no DOM
/// of the path is built. Numbers read back as the same doubles.
void write_plan_json(std::ostream& out, const nlohmann::json& fields, const Scenario& scenario,
                     const PlanResult& result);
/// One row per waypoint: step, q1..qm, x, y (end-point), goal_distance, clearance.
std::string plan_csv(const Scenario& scenario, const Obstacles& obstacles,
                     const PlannerOptions& options, const PlanResult& result);
/// plan_csv streamed, a row at a time.
void write_plan_csv(std::ostream& out, const Scenario& scenario, const Obstacles& obstacles,
                    const PlannerOptions& options, const PlanResult& result);
/// The same in any world; a spatial one adds the end-point's z (columns x, y, z).
void write_plan_csv(std::ostream& out, const Scenario& scenario, const World& world, const PlanResult& result);
/// Obstacles, the arm at intervals, the traces of all points, start and goal,
/// and with `areas` the searched areas around the points at the start and the end.
std::string plan_svg(const Scenario& scenario, const Obstacles& obstacles,
                     const PlannerOptions& options, const PlanResult& result, bool areas);
/// One HTML file (no external resources) that animates the plan on a canvas,
/// with play/pause and a time slider: a waypoint per frame, or with `timed`
/// the trajectory's samples in real time (its t; "#t=SECONDS" opens it paused there).
std::string plan_html(const Scenario& scenario, const Obstacles& obstacles,
                      const PlannerOptions& options, const PlanResult& result,
                      const TimedTrajectory* timed = nullptr);
/// A spatial plan in one HTML file (io/write/viewer3d.hpp): the arm's collision
/// geometry along the path, the obstacles, the points' traces, start and goal;
/// with `timed`, the trajectory's samples at their times (real time).
std::string plan_html_3d(const Scenario& scenario, const SpatialScene& scene, const PlanResult& result,
                         const TimedTrajectory* timed = nullptr);

}  // namespace varm::io
