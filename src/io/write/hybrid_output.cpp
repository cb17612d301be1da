#include "varm/io/write/collision_model.hpp"
#include "varm/io/write/hybrid_output.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/error.hpp"
#include "varm/io/write/plan_output.hpp"

namespace varm::io {
namespace {

using nlohmann::json;

}  // namespace

void write_plan_json_for(std::ostream& out, const std::string& planner, const Scenario& scenario,
                         const Obstacles& obstacles, const PlannerOptions& options, const PlanResult& result,
                         const SpatialScene* scene, const json* extra) {
  (void)obstacles;
  json j = plan_json_fields(scenario, options, result);
  j["planner"] = planner;
  if (scene) j["collision_model"] = collision_model_json(*scene, scenario.arm_info);
  if (extra) j.update(*extra);
  write_plan_json(out, j, scenario, result);
}

std::string plan_json_for(const std::string& planner, const Scenario& scenario, const Obstacles& obstacles,
                          const PlannerOptions& options, const PlanResult& result) {
  std::ostringstream out;
  write_plan_json_for(out, planner, scenario, obstacles, options, result);
  return out.str();
}

void write_hybrid_plan_json(std::ostream& out, const std::string& planner, const std::string& global_algorithm,
                            const Scenario& scenario, const Obstacles& obstacles, const PlannerOptions& options,
                            const HybridResult& r, const SpatialScene* scene, const json* extra) {
  (void)obstacles;
  json j = plan_json_fields(scenario, options, r.plan);
  j["planner"] = planner;
  if (scene) j["collision_model"] = collision_model_json(*scene, scenario.arm_info);
  j["planner_status"] = to_string(r.status);
  const bool local_ran = !r.phases.empty() && r.phases.front().name == "local";
  if (!r.plan.reached() && !local_ran) j["status"] = to_string(r.status);
  if (r.used_global) j.erase("hint");  // the local phase's hint: the global search has been tried
  j["global_algorithm"] = global_algorithm;
  j["goal_configurations"] = r.goal_configurations;
  j["used_global"] = r.used_global;
  json phases = json::array();
  for (const PhaseInfo& p : r.phases)
    phases.push_back({{"name", p.name},
                      {"status", p.status},
                      {"time_ms", detail::finite_or_null(p.time_ms)},
                      {"waypoints", p.waypoints}});
  j["phases"] = phases;
  if (extra) j.update(*extra);
  write_plan_json(out, j, scenario, r.plan);
}

std::string hybrid_plan_json(const std::string& planner, const std::string& global_algorithm,
                             const Scenario& scenario, const Obstacles& obstacles, const PlannerOptions& options,
                             const HybridResult& r) {
  std::ostringstream out;
  write_hybrid_plan_json(out, planner, global_algorithm, scenario, obstacles, options, r);
  return out.str();
}

std::string hybrid_summary(const HybridResult& r) {
  std::string s = to_string(r.status) + ", " + std::to_string(r.plan.path.size()) +
                  " waypoints, end error " + format_length(r.plan.end_error);
  if (std::isfinite(r.plan.min_clearance)) s += ", min clearance " + format_length(r.plan.min_clearance);
  if (!describe_nearest(r.plan.check).empty()) s += " (" + describe_nearest(r.plan.check) + ")";
  s += ", " + format_quantity(r.plan.time_ms, "ms") + " (";
  for (size_t i = 0; i < r.phases.size(); ++i)
    s += (i ? ", " : "") + r.phases[i].name + " " + r.phases[i].status + " " +
         format_quantity(r.phases[i].time_ms, "ms");
  return s + ")";
}

}  // namespace varm::io
