#include "varm/io/run/react_bench_run.hpp"

#include <algorithm>
#include <cmath>

#include "varm/error.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/trajectory_io.hpp"
#include "varm/io/run/react_run.hpp"
#include "varm/planning/moving_path_check.hpp"
#include "varm/trajectory/moving_replanner.hpp"

namespace varm::io {

std::string to_string(MovingMethod m) {
  switch (m) {
    case MovingMethod::React: return "react";
    case MovingMethod::ReactNoDamper: return "react_no_damper";
    case MovingMethod::Replan: return "replan";
  }
  return "unknown";
}

const std::vector<MovingMethod>& all_moving_methods() {
  static const std::vector<MovingMethod> all = {MovingMethod::React, MovingMethod::ReactNoDamper,
                                                MovingMethod::Replan};
  return all;
}

MovingMethod parse_moving_method(const std::string& name, const std::string& field) {
  for (MovingMethod m : all_moving_methods())
    if (to_string(m) == name) return m;
  throw InputError(field, "one of react, react_no_damper, replan", "\"" + name + "\"");
}

namespace {
namespace react_bench {  // distinct names in the unity build (react_run.cpp has its own quantile)

// The q-quantile (0..1, linear between order statistics) of `v`; 0 when empty.
double plan_time_quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (v[j] - v[i]) * (pos - static_cast<double>(i));
}

ReactBenchRecord replan_record(const Scenario& s, const ReactBenchOptions& options) {
  if (!s.spatial()) throw InputError("arm", "a spatial arm (replan runs on 3D scenes)", "a planar arm");
  const SpatialScene scene = read_spatial_scene(s);
  ReplanOptions o;
  o.period = options.replan_period;
  o.duration = s.simulation.options.duration;
  o.plan_time_limit = options.plan_time_limit;
  o.seed = options.seed;
  o.local = s.planner.hybrid;
  o.hybrid = s.hybrid;
  o.limits = timing_limits(s);
  o.timing = timing_options(s);
  const ReplanResult r =
      run_replanning(s.arms, scene.model, scene.shapes, scene.spheres, s.motions, s.start, s.plan_goal, o);
  // The judge: the executed motion against the moving shapes.
  PathCheckOptions check;
  check.resolution = o.local.check_resolution;
  check.collision = {o.local.link_radius, o.local.self_collision};
  const World world(scene.model, scene.shapes);
  const MovingCheckResult c = check_moving_motion(s.arms, world, s.motions, r.t, r.q, check);
  ReactBenchRecord rec;
  rec.method = to_string(MovingMethod::Replan);
  rec.reached = r.reached();
  rec.contact = !c.collision_free;
  rec.status = rec.contact ? (c.timed_out ? "check_timed_out" : "collision") : to_string(r.status);
  rec.min_clearance = c.min_clearance;
  rec.time_to_goal = r.time_to_goal;
  rec.duration = o.duration;
  std::vector<double> us;
  for (double p : r.plan_times_s) us.push_back(1e6 * p);
  rec.step_median_us = plan_time_quantile(us, 0.5);
  rec.step_p99_us = plan_time_quantile(us, 0.99);
  rec.step_max_us = us.empty() ? 0.0 : *std::max_element(us.begin(), us.end());
  rec.steps = r.plans;
  rec.failed_plans = r.failed_plans;
  rec.holding_time = r.holding_time;
  return rec;
}

}  // namespace react_bench
}  // namespace

ReactBenchRecord run_react_bench(const Scenario& s, MovingMethod method, const ReactBenchOptions& options) {
  if (method == MovingMethod::Replan) return react_bench::replan_record(s, options);
  ReactRunOptions o;
  o.damper = method == MovingMethod::React;
  const ReactRun run = run_react(s, o);
  ReactBenchRecord rec;
  rec.method = to_string(method);
  // The goal met and the arm at rest there (varm react's goal_reached); a run
  // with a contact is "collision" whatever else happened, so it counts as
  // reached when the goal was met at some sample (the contact counted apart).
  rec.reached = run.reached() || (run.contact() && run.result.time_to_goal >= 0);
  rec.contact = run.contact();
  rec.status = to_string(run.result.status);
  rec.min_clearance = run.check.min_clearance;
  rec.time_to_goal = run.result.time_to_goal;
  rec.duration = s.simulation.options.duration;
  rec.step_median_us = run.step_time_median_us;
  rec.step_p99_us = run.step_time_p99_us;
  rec.step_max_us = run.step_time_max_us;
  rec.steps = run.result.periods;
  return rec;
}

}  // namespace varm::io
