#pragma once
// Results of `varm bench-react` (the dynamic benchmark): one record per run
// of one method on one moving scene (JSON lines), and a Markdown table per
// method and scene family in the manner of `varm bench-plan`'s.

#include <string>
#include <vector>

namespace varm::io {

/// One run of one method on one scene.
struct ReactBenchRecord {
  std::string scene, family, method, status;
  bool reached = false;   ///< the goal was met within the scene's duration
  bool contact = false;   ///< the exact moving check found a contact (or could not finish)
  bool success() const { return reached && !contact; }
  double min_clearance = 0;   ///< m, over the whole executed motion (exact moving check)
  double time_to_goal = -1;   ///< s; < 0 when never reached
  double duration = 0;        ///< s, the scene's time limit
  /// The method's step: the controller's step (react) or one planner call (replan), us.
  double step_median_us = 0, step_p99_us = 0, step_max_us = 0;
  int steps = 0;              ///< controller steps or planner calls
  int failed_plans = 0;       ///< replan: planner calls that found no plan
  double holding_time = 0;    ///< replan: s the arm stood still while planning
};

/// One JSON object on one line (non-finite numbers are null), with a newline.
std::string react_bench_record_json(const ReactBenchRecord& record);

/// A Markdown table: per method and family (and "all" families): runs,
/// success % (goal reached and no contact), reached %, runs with a contact,
/// median and smallest minimum clearance (all runs), median time to goal
/// (successful runs), the median over runs of each run's median and 99th
/// percentile step time, and the largest step time.
std::string react_bench_table(const std::vector<ReactBenchRecord>& records);

}  // namespace varm::io
