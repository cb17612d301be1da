#pragma once
// Results of `varm bench-plan`, in the manner of OMPL's benchmark tool: one
// record per run (JSON lines), a table per planner and scene family, and an
// SVG plot of the share of runs solved against planning time, per planner.

#include <string>
#include <vector>

namespace varm::io {

/// One run of one planner on one scene.
struct BenchRecord {
  std::string scene, family, planner, status;
  int links = 0, obstacles = 0;
  bool success = false;        ///< the planner reported success
  bool check_passed = false;   ///< the independent final check accepted the path
  double time_ms = 0;          ///< the whole planning time, goal configurations included
  double goal_ms = 0;          ///< of which the goal configurations (0 when not used)
  double time_limit_ms = 0;    ///< the run's time limit (0: none given)
  double joint_length = 0;     ///< rad, joint-space path length (successful runs)
  double end_length = 0;       ///< m, end-point path length (successful runs)
  double min_clearance = 0;    ///< m, along the path (successful runs)
  /// m: a lower bound of any collision-free end-point path from the start's
  /// end-point to the goal (end_point_bound.hpp; in space the straight line).
  double bound = 0;
  /// end_length / bound (successful runs; NaN when the bound is 0).
  double bound_ratio() const;
  /// time_ms - goal_ms: the planning time without the goal configurations.
  double time_without_goals_ms() const { return time_ms - goal_ms; }
  /// The run ended after its time limit.
  bool late() const { return time_limit_ms > 0 && time_ms > time_limit_ms; }
};

/// One JSON object on one line (non-finite numbers are null), with a newline.
std::string bench_record_json(const BenchRecord& record);

/// A Markdown table: per planner and family (and "all" families): runs,
/// success %, median and 90th-percentile time and median time without the
/// goal configurations (all runs), median joint and end-point path length,
/// median end-point length / bound, median of the minimum clearance
/// (successful runs), the number of reported successes that the check
/// rejected, and the number of runs that ended after their time limit.
std::string bench_table(const std::vector<BenchRecord>& records);

/// The share of runs solved within time t, against t (log scale), one line per planner.
std::string bench_svg(const std::vector<BenchRecord>& records, double time_limit_ms);

/// The q-quantile (0..1, linear between order statistics) of `values`; NaN when empty.
double quantile(std::vector<double> values, double q);

}  // namespace varm::io
