#pragma once
// A scenario file (DESIGN.md): the arm, its points, the task, start and goal,
// and the sections that the planner and the simulation read themselves.

#include <string>

#include <Eigen/Core>

#include "varm/io/yaml_fields.hpp"
#include "varm/virtual_arms.hpp"

namespace varm::io {

struct Scenario {
  std::string source;       ///< the file it came from (for messages)
  std::string name;         ///< optional `name:`, else the file's stem
  VirtualArms arms;
  Eigen::VectorXd start;    ///< m joint values
  Eigen::Vector2d goal;     ///< goal of the actual end-point (planar)
  Field obstacles;          ///< `obstacles:` (undefined when absent), read by the planner's io
  Field planner;            ///< `planner:` (undefined when absent)
  Field simulation;         ///< `simulation:` (undefined when absent)
  Field root;               ///< the whole document
};

/// Reads and validates the common part of a scenario; unknown top-level keys,
/// a start of the wrong length, a non-finite goal etc. are InputErrors.
Scenario read_scenario(const Field& root, const std::string& source);
/// load_document + read_scenario.
Scenario load_scenario(const std::string& path);

}  // namespace varm::io
