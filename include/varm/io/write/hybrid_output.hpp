#pragma once
// `varm plan --planner ...` results: the JSON of plan_output.hpp plus which
// planner ran and, for the hybrid and global planners, the phases.

#include <ostream>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "varm/planning/hybrid_planner.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/planner.hpp"

namespace varm::io {

/// plan_json plus "planner": `planner` ("local", "null_space").
std::string plan_json_for(const std::string& planner, const Scenario& scenario, const Obstacles& obstacles,
                          const PlannerOptions& options, const PlanResult& result);

/// plan_json_for and hybrid_plan_json streamed (write_plan_json); a spatial
/// arm's `scene` adds "collision_model" (collision_model_json); `extra`'s
/// fields (an object) are added last (the trajectory's summary).
void write_plan_json_for(std::ostream& out, const std::string& planner, const Scenario& scenario,
                         const Obstacles& obstacles, const PlannerOptions& options, const PlanResult& result,
                         const SpatialScene* scene = nullptr, const nlohmann::json* extra = nullptr);
void write_hybrid_plan_json(std::ostream& out, const std::string& planner, const std::string& global_algorithm,
                            const Scenario& scenario, const Obstacles& obstacles, const PlannerOptions& options,
                            const HybridResult& result, const SpatialScene* scene = nullptr,
                            const nlohmann::json* extra = nullptr);

/// plan_json of result.plan plus "planner" ("hybrid" or "global"),
/// "planner_status" (to_string(HybridStatus)), "global_algorithm",
/// "goal_configurations" and "phases": [{"name", "status", "time_ms",
/// "waypoints"}, ...]. "status" stays DESIGN.md's: "reached" when reached,
/// else the virtual-arm planner's status (or the planner status when the
/// local planner did not run).
std::string hybrid_plan_json(const std::string& planner, const std::string& global_algorithm,
                             const Scenario& scenario, const Obstacles& obstacles, const PlannerOptions& options,
                             const HybridResult& result);

/// One line for stderr: "<status>, N waypoints, end error .. mm, ..., phases ...".
std::string hybrid_summary(const HybridResult& result);

}  // namespace varm::io
