// The dynamic benchmark's report: success is a reached goal without contact;
// a row per method and family, and "all" when there are several families;
// the time to goal over successful runs only; JSON lines with null for what
// a run does not have.

#include "varm/io/write/react_bench_report.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace varm::io {
namespace {

ReactBenchRecord record(const std::string& method, const std::string& family, bool reached, bool contact,
                        double to_goal, double clearance) {
  ReactBenchRecord r;
  r.scene = family + "-00";
  r.family = family;
  r.method = method;
  r.status = reached ? "goal_reached" : "time_limit";
  r.reached = reached;
  r.contact = contact;
  r.time_to_goal = reached ? to_goal : -1;
  r.min_clearance = clearance;
  r.step_median_us = 10;
  r.step_p99_us = 20;
  r.step_max_us = 30;
  r.steps = 100;
  return r;
}

// The cells of the row that starts with "| method | family |".
std::vector<std::string> row(const std::string& table, const std::string& method, const std::string& family) {
  const std::string head = "| " + method + " | " + family + " |";
  const size_t at = table.find(head);
  if (at == std::string::npos) return {};
  const std::string line = table.substr(at, table.find('\n', at) - at);
  std::vector<std::string> cells;
  size_t from = 1;
  while (from < line.size()) {
    const size_t bar = line.find('|', from);
    if (bar == std::string::npos) break;
    std::string c = line.substr(from, bar - from);
    c.erase(0, c.find_first_not_of(' '));
    c.erase(c.find_last_not_of(' ') + 1);
    cells.push_back(c);
    from = bar + 1;
  }
  return cells;
}

TEST(ReactBenchReport, SuccessNeedsTheGoalAndNoContact) {
  EXPECT_TRUE(record("react", "a", true, false, 1, 0.1).success());
  EXPECT_FALSE(record("react", "a", true, true, 1, -0.01).success());
  EXPECT_FALSE(record("react", "a", false, false, 1, 0.1).success());
}

TEST(ReactBenchReport, TableHasARowPerMethodAndFamilyAndAll) {
  const std::vector<ReactBenchRecord> records = {
      record("react", "panda-moving", true, false, 2.0, 0.05),
      record("react", "panda-moving", true, true, 1.0, -0.01),  // reached with a contact: not a success
      record("react", "ur5-moving", false, false, 0, 0.2),
      record("replan", "panda-moving", true, false, 4.0, 0.03),
  };
  const std::string t = react_bench_table(records);
  const std::vector<std::string> react_panda = row(t, "react", "panda-moving");
  ASSERT_EQ(react_panda.size(), 12u) << t;
  EXPECT_EQ(react_panda[2], "2");       // runs
  EXPECT_EQ(react_panda[3], "50.0");    // success %
  EXPECT_EQ(react_panda[4], "100.0");   // reached %
  EXPECT_EQ(react_panda[5], "1");       // with contact
  EXPECT_EQ(react_panda[7], "-10.0");   // least clearance, mm
  EXPECT_EQ(react_panda[8], "2.00");    // time to goal of the successful run only
  const std::vector<std::string> react_all = row(t, "react", "all");
  ASSERT_EQ(react_all.size(), 12u);
  EXPECT_EQ(react_all[2], "3");
  EXPECT_EQ(row(t, "replan", "panda-moving")[3], "100.0");
  EXPECT_TRUE(row(t, "replan", "ur5-moving").empty());  // no runs, no row
  // One family: no "all" row.
  EXPECT_TRUE(row(react_bench_table({records[3]}), "replan", "all").empty());
  // No successful run: no time to goal.
  EXPECT_EQ(row(react_bench_table({records[2]}), "react", "ur5-moving")[8], "-");
}

TEST(ReactBenchReport, JsonLineHasNullWhereARunHasNothing) {
  const nlohmann::json reached = nlohmann::json::parse(react_bench_record_json(record("replan", "f", true, false, 3, 0.1)));
  EXPECT_EQ(reached["success"], true);
  EXPECT_EQ(reached["time_to_goal"], 3.0);
  EXPECT_EQ(reached["step_time_us"]["p99"], 20.0);
  const nlohmann::json missed = nlohmann::json::parse(react_bench_record_json(record("replan", "f", false, false, 0, 0.1)));
  EXPECT_TRUE(missed["time_to_goal"].is_null());
  EXPECT_EQ(missed["success"], false);
}

}  // namespace
}  // namespace varm::io
