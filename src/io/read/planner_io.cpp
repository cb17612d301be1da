#include "varm/io/read/planner_io.hpp"

#include <cmath>

#include "varm/io/read/solver_io.hpp"
#include "varm/planning/hybrid_planner.hpp"

namespace varm::io {
namespace {

void positive(const Field& p, const char* key, double& out) {
  if (p.has(key)) out = p.optional(key).as_positive();
}
void non_negative(const Field& p, const char* key, double& out) {
  if (p.has(key)) out = p.optional(key).as_non_negative();
}
void count(const Field& p, const char* key, int lo, int hi, int& out) {
  if (!p.has(key)) return;
  const Field f = p.optional(key);
  const int v = f.as_int();
  if (v < lo || v > hi)
    f.fail("an integer from " + std::to_string(lo) + " to " + std::to_string(hi), std::to_string(v));
  out = v;
}

void fraction(const Field& p, const char* key, double& out) {
  if (!p.has(key)) return;
  const Field f = p.optional(key);
  const double v = f.as_double();
  if (!(v > 0 && v <= 1)) f.fail("a number in (0, 1]", format_number(v));
  out = v;
}

}  // namespace

PlannerOptions read_planner_options(const Field& p, const PlannerOptions& defaults) {
  PlannerOptions o = defaults;
  if (!p.node.IsDefined() || p.node.IsNull()) return o;
  p.allow_only({"search_radius", "k_o", "k_g", "k_i", "weight_unit", "step", "max_point_step", "goal_tolerance",
                "margin", "max_steps", "max_reweights", "max_halvings", "deadlock_steps", "deadlock_progress",
                "stall_steps", "stall_approach", "stall_motion", "step_growth", "self_collision", "link_radius",
                "check_resolution", "max_joint_step", "posture_gain", "solver"});
  positive(p, "search_radius", o.search_radius);
  positive(p, "k_o", o.k_o);
  positive(p, "k_g", o.k_g);
  if (p.has("k_i")) {
    const Field f = p.optional("k_i");
    o.k_i = f.as_double();
    if (!(o.k_i > 1)) f.fail("a number > 1", format_number(o.k_i));
  }
  positive(p, "weight_unit", o.weight_unit);
  positive(p, "step", o.step);
  positive(p, "max_point_step", o.max_point_step);
  positive(p, "goal_tolerance", o.goal_tolerance);
  non_negative(p, "margin", o.margin);
  count(p, "max_steps", 1, 1000000, o.max_steps);
  count(p, "max_reweights", 0, 100, o.max_reweights);
  count(p, "max_halvings", 0, 30, o.max_halvings);
  count(p, "deadlock_steps", 1, 1000000, o.deadlock_steps);
  non_negative(p, "deadlock_progress", o.deadlock_progress);
  count(p, "stall_steps", 0, 1000000, o.stall_steps);
  fraction(p, "stall_approach", o.stall_approach);
  fraction(p, "stall_motion", o.stall_motion);
  if (p.has("step_growth")) {
    const Field f = p.optional("step_growth");
    o.step_growth = f.as_double();
    if (!(o.step_growth >= 1 && std::isfinite(o.step_growth)))
      f.fail("a finite number >= 1", format_number(o.step_growth));
  }
  if (p.has("self_collision")) o.self_collision = p.optional("self_collision").as_bool();
  non_negative(p, "link_radius", o.link_radius);
  positive(p, "check_resolution", o.check_resolution);
  positive(p, "max_joint_step", o.max_joint_step);
  if (p.has("posture_gain")) {
    const Field f = p.optional("posture_gain");
    o.posture_gain = f.as_double();
    if (!(o.posture_gain >= 0 && o.posture_gain <= 1)) f.fail("a number in [0, 1]", format_number(o.posture_gain));
  }
  if (p.has("solver")) o.solver = read_solver_options(p.optional("solver"));
  validate(o);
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

}  // namespace varm::io
