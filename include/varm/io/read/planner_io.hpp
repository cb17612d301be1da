#pragma once
// The scenario's `planner:` block: PlannerOptions by their names.

#include "varm/io/read/yaml_fields.hpp"
#include "varm/planning/planner.hpp"

namespace varm::io {

/// `planner:` (undefined or null: `defaults`, by default those of
/// PlannerOptions, the paper's planner; the hybrid's local phase reads it
/// over hybrid_local_defaults()). Unknown keys and out-of-range values are
/// InputErrors naming "planner.<key> (line N)".
PlannerOptions read_planner_options(const Field& planner, const PlannerOptions& defaults = {});

}  // namespace varm::io
