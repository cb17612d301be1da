#pragma once
// Benchmark scenes (bench_scenes.hpp) as scenario files (DESIGN.md), so that
// `varm plan` and `varm bench-plan` read them like any other.

#include <string>

#include "varm/planning/bench_scenes.hpp"

namespace varm::io {

/// The scene as a scenario document (YAML, through yaml-cpp's emitter);
/// reading it back with load_scenario gives the same arm, points, start, goal
/// and obstacles.
std::string bench_scene_yaml(const BenchScene& scene, unsigned seed);

}  // namespace varm::io
