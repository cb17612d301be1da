// The JSON of varm plan --planner: DESIGN.md's keys stay, the planner and the
// phases are added, and the status stays the local planner's when not reached.

#include "varm/io/write/hybrid_output.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "varm/io/read/scenario.hpp"

namespace varm::io {
namespace {

Scenario scene() {
  return read_scenario(parse_document(R"(
arm: {planar: {links: {count: 3, length: 0.4}}}
points: []
task: [x, y]
start: [0.1, 0.1, 0.1]
goal: [0.5, 0.5]
)", "s.yaml"), "s.yaml");
}

TEST(HybridOutput, KeepsTheContractAndAddsPhases) {
  const Scenario s = scene();
  HybridResult r;
  r.status = HybridStatus::GlobalFailed;
  r.plan.status = PlanStatus::Deadlock;
  r.plan.path = {s.start};
  r.phases = {{"local", "deadlock", 1.0, 1}, {"goal_configurations", "2 found", 0.5, 0}, {"global", "timeout", 9, 0}};
  const nlohmann::json j = nlohmann::json::parse(hybrid_plan_json("hybrid", "rrt_connect", s, Obstacles(), {}, r));
  for (const char* key : {"status", "reached", "steps", "path", "end_error", "min_clearance", "time_ms"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "deadlock");
  EXPECT_EQ(j["planner_status"], "global_failed");
  EXPECT_EQ(j["planner"], "hybrid");
  ASSERT_EQ(j["phases"].size(), 3u);
  EXPECT_EQ(j["phases"][2]["status"], "timeout");
  EXPECT_NE(hybrid_summary(r).find("local deadlock"), std::string::npos);
  // Without a local phase the status is the planner's own.
  r.phases.erase(r.phases.begin());
  EXPECT_EQ(nlohmann::json::parse(hybrid_plan_json("global", "prm", s, Obstacles(), {}, r))["status"],
            "global_failed");
  EXPECT_EQ(nlohmann::json::parse(plan_json_for("local", s, Obstacles(), {}, r.plan))["planner"], "local");
}

}  // namespace
}  // namespace varm::io
