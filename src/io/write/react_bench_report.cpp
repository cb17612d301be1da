#include "varm/io/write/react_bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/io/write/bench_report.hpp"

namespace varm::io {
namespace {

using nlohmann::json;
// A table cell: "-" for a value that is not finite.
std::string cell(const char* f, double v) { return std::isfinite(v) ? detail::printf_number(f, v) : "-"; }

// Methods and families in order of first appearance.
std::vector<std::string> ordered(const std::vector<ReactBenchRecord>& records, std::string ReactBenchRecord::*field) {
  std::vector<std::string> out;
  for (const ReactBenchRecord& r : records)
    if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
  return out;
}

}  // namespace

std::string react_bench_record_json(const ReactBenchRecord& r) {
  const json j = {{"scene", r.scene},
                  {"family", r.family},
                  {"method", r.method},
                  {"status", r.status},
                  {"success", r.success()},
                  {"reached", r.reached},
                  {"contact", r.contact},
                  {"min_clearance", detail::finite_or_null(r.min_clearance)},
                  {"time_to_goal", r.time_to_goal >= 0 ? detail::finite_or_null(r.time_to_goal) : json(nullptr)},
                  {"duration", detail::finite_or_null(r.duration)},
                  {"step_time_us",
                   {{"median", detail::finite_or_null(r.step_median_us)},
                    {"p99", detail::finite_or_null(r.step_p99_us)},
                    {"max", detail::finite_or_null(r.step_max_us)}}},
                  {"steps", r.steps},
                  {"failed_plans", r.failed_plans},
                  {"holding_time", detail::finite_or_null(r.holding_time)}};
  return j.dump() + "\n";
}

std::string react_bench_table(const std::vector<ReactBenchRecord>& records) {
  std::ostringstream out;
  out << "| method | family | runs | success % | reached % | runs with contact | median min clearance mm"
         " | least min clearance mm | median time to goal s | median step us | median p99 step us | max step us |\n"
      << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::string> families = ordered(records, &ReactBenchRecord::family);
  if (families.size() > 1) families.push_back("all");
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::string& method : ordered(records, &ReactBenchRecord::method))
    for (const std::string& family : families) {
      int runs = 0, successes = 0, reached = 0, contacts = 0;
      std::vector<double> clearance, to_goal, median, p99;
      double least = nan, largest = nan;
      for (const ReactBenchRecord& r : records) {
        if (r.method != method || (family != "all" && r.family != family)) continue;
        ++runs;
        successes += r.success();
        reached += r.reached;
        contacts += r.contact;
        clearance.push_back(r.min_clearance);
        least = std::isnan(least) ? r.min_clearance : std::min(least, r.min_clearance);
        if (r.success()) to_goal.push_back(r.time_to_goal);
        median.push_back(r.step_median_us);
        p99.push_back(r.step_p99_us);
        largest = std::isnan(largest) ? r.step_max_us : std::max(largest, r.step_max_us);
      }
      if (runs == 0) continue;
      out << "| " << method << " | " << family << " | " << runs << " | "
          << cell("%.1f", 100.0 * successes / runs) << " | " << cell("%.1f", 100.0 * reached / runs) << " | "
          << contacts << " | " << cell("%.1f", 1000 * quantile(clearance, 0.5)) << " | "
          << cell("%.1f", 1000 * least) << " | " << cell("%.2f", quantile(to_goal, 0.5)) << " | "
          << cell("%.1f", quantile(median, 0.5)) << " | " << cell("%.1f", quantile(p99, 0.5)) << " | "
          << cell("%.1f", largest) << " |\n";
    }
  return out.str();
}

}  // namespace varm::io
