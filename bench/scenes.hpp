#pragma once
// A planning scenario of scenarios/ loaded for a benchmark.

#include <string>

#include "varm/io/obstacles_io.hpp"
#include "varm/io/planner_io.hpp"
#include "varm/io/scenario.hpp"
#include "varm/obstacles.hpp"
#include "varm/planner.hpp"

namespace varm::bench {

struct Scene {
  io::Scenario s;
  Obstacles obstacles;
  PlannerOptions options;
};

inline Scene load_scene(const std::string& name) {
  io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  Obstacles obs = io::read_obstacles(s.obstacles);
  const PlannerOptions o = io::read_planner_options(s.planner);
  return {std::move(s), std::move(obs), o};
}

}  // namespace varm::bench
