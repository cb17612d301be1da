#pragma once
// The scenario's `planner:` block (PlannerOptions by their names) and its
// `hybrid:` block (HybridSettings).

#include <map>
#include <string>

#include "varm/io/read/yaml_fields.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planner_registry.hpp"

namespace varm::io {

/// `planner:` (undefined or null: `defaults`, by default those of
/// PlannerOptions, the paper's planner; the hybrid's local phase reads it
/// over hybrid_local_defaults()). Unknown keys and out-of-range values are
/// InputErrors naming "planner.<key> (line N)".
PlannerOptions read_planner_options(const Field& planner, const PlannerOptions& defaults = {});

/// `planner:` as a scenario holds it (read when the scenario is loaded): the
/// file's keys over each set of defaults that a planner reads them over, and
/// where each key stood, for the checks made when planning.
struct PlannerSection {
  PlannerOptions local;   ///< over PlannerOptions{} (the paper's planner)
  PlannerOptions hybrid;  ///< over hybrid_local_defaults() (the hybrid's local phases)
  std::map<std::string, FieldPlace> keys;  ///< each key the file sets: "planner.k_o (line 12)"
  bool sets(const std::string& key) const { return keys.count(key) > 0; }
};

/// read_planner_options over both defaults; the same InputErrors.
PlannerSection read_planner_section(const Field& planner);

/// `hybrid:` (undefined or null: HybridSettings{}): the hybrid's own knobs.
/// Unknown keys and out-of-range values are InputErrors naming
/// "hybrid.<key> (line N)".
HybridSettings read_hybrid_settings(const Field& hybrid);

}  // namespace varm::io
