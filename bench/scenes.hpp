#pragma once
// A planning scenario of scenarios/ loaded for a benchmark.

#include <string>

#include <benchmark/benchmark.h>

#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm::bench {

struct Scene {
  io::Scenario s;
  Obstacles obstacles;
  PlannerOptions options;
};

inline Scene load_scene(const std::string& name) {
  io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  Obstacles obs = s.obstacles;
  const PlannerOptions o = s.planner.local;
  return {std::move(s), std::move(obs), o};
}

/// A whole plan of the scene, the steps and the status in the report.
inline void plan_scene(benchmark::State& state, const Scene& sc) {
  PlanResult r;
  for (auto _ : state) {
    r = plan(sc.s.arms, sc.obstacles, sc.s.start, sc.s.goal, sc.options);
    benchmark::DoNotOptimize(r.steps);
  }
  state.counters["steps"] = r.steps;
  state.SetLabel(to_string(r.status));
}

}  // namespace varm::bench
