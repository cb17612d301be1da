#include "varm/io/planner_io.hpp"

#include "varm/io/options_io.hpp"

namespace varm::io {

PlannerOptions read_planner_options(const Field& p, const PlannerOptions& defaults) {
  PlannerOptions o = defaults;
  if (!p.node.IsDefined() || p.node.IsNull()) return o;
  read_fields(p, o);
  check_as_written(p, "planner", [&] { validate(o); });
  return o;
}

}  // namespace varm::io
