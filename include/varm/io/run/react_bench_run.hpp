#pragma once
// One run of `varm bench-react` as a library call: a moving scenario with one
// of the dynamic benchmark's methods, judged the same way for all of them
// (the executed motion against the moving shapes, planning/moving_path_check.hpp):
//   react            the reactive controller with its velocity damper (io::run_react)
//   react_no_damper  the same without the damper (ReactRunOptions::damper = false)
//   replan           the hybrid on the world frozen every 100 ms, its plans timed
//                    and executed open loop (trajectory/moving_replanner.hpp)

#include <string>
#include <vector>

#include "varm/io/read/scenario.hpp"
#include "varm/io/write/react_bench_report.hpp"

namespace varm::io {

enum class MovingMethod { React, ReactNoDamper, Replan };
/// "react", "react_no_damper", "replan".
std::string to_string(MovingMethod m);
/// The reverse; InputError naming `field` for another name.
MovingMethod parse_moving_method(const std::string& name, const std::string& field);
const std::vector<MovingMethod>& all_moving_methods();

struct ReactBenchOptions {
  double replan_period = 0.1;     ///< s: replan's period (ReplanOptions::period)
  double plan_time_limit = 1.0;   ///< s: replan's time limit per planner call
  unsigned seed = 1;              ///< replan's first seed
};

/// Runs `method` on the scenario (spatial, with `simulation.duration` as the
/// time limit of every method) and fills the record (scene and family are the
/// caller's). Throws InputError naming the field for a scenario the method
/// cannot run (no acceleration limits for replan, a planar arm, ...).
ReactBenchRecord run_react_bench(const Scenario& scenario, MovingMethod method, const ReactBenchOptions& options = {});

}  // namespace varm::io
