#pragma once
// The scenario's `planner:` block: PlannerOptions by their names.

#include "varm/io/yaml_fields.hpp"
#include "varm/planning/planner.hpp"

namespace varm::io {

/// `planner:` (undefined or null: the defaults of PlannerOptions). Unknown keys
/// and out-of-range values are InputErrors naming "planner.<key> (line N)".
PlannerOptions read_planner_options(const Field& planner);

}  // namespace varm::io
