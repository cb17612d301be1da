#include "varm/io/read/planner_io.hpp"

#include "varm/io/read/options_io.hpp"
#include "varm/planning/planner.hpp"

namespace varm::io {

PlannerOptions read_planner_options(const Field& p, const PlannerOptions& defaults) {
  PlannerOptions o = defaults;
  if (!p.node.IsDefined() || p.node.IsNull()) return o;
  read_fields(p, o);
  check_as_written(p, "planner", [&] { validate(o); });
  return o;
}

PlannerSection read_planner_section(const Field& p) {
  PlannerSection section{read_planner_options(p), read_planner_options(p, hybrid_local_defaults()), {}};
  if (p.is_map())
    for (const auto& kv : p.node) {
      const std::string key = kv.first.Scalar();
      section.keys.emplace(key, p.optional(key).place());
    }
  return section;
}

HybridSettings read_hybrid_settings(const Field& h) {
  HybridSettings o;
  if (!h.node.IsDefined() || h.node.IsNull()) return o;
  read_fields(h, o);
  check_as_written(h, "hybrid", [&] { validate(o); });
  return o;
}

}  // namespace varm::io
