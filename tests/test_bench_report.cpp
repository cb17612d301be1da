// Benchmark reports: quantiles, the table's rows and counts, JSON lines, the plot.

#include "varm/io/bench_report.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace varm::io {
namespace {

BenchRecord record(const std::string& planner, const std::string& family, bool success, double ms) {
  BenchRecord r;
  r.scene = family + "-00";
  r.family = family;
  r.planner = planner;
  r.status = success ? "reached" : "deadlock";
  r.success = success;
  r.check_passed = success;
  r.time_ms = ms;
  r.joint_length = 1.0;
  r.end_length = 0.5;
  r.min_clearance = 0.01;
  return r;
}

TEST(BenchReport, Quantiles) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({5}, 0.9), 5.0);
  EXPECT_DOUBLE_EQ(quantile({0, 10}, 0.9), 9.0);
  EXPECT_TRUE(std::isnan(quantile({}, 0.5)));
}

TEST(BenchReport, TableHasAPlannerFamilyRowAndCounts) {
  const std::vector<BenchRecord> rs = {record("local", "wall", true, 1), record("local", "wall", false, 3),
                                       record("local", "random", true, 2), record("hybrid", "wall", true, 4)};
  const std::string t = bench_table(rs);
  EXPECT_NE(t.find("| local | wall | 2 | 50 | 2.00 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| local | random | 1 | 100 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| local | all | 3 | 67 | 2.00 |"), std::string::npos) << t;
  EXPECT_NE(t.find("| hybrid | wall | 1 | 100 | 4.00 |"), std::string::npos) << t;
  EXPECT_EQ(t.find("| hybrid | random"), std::string::npos) << t;  // no runs, no row
}

TEST(BenchReport, RecordIsOneJsonLineWithNullsForFailures) {
  const std::string ok = bench_record_json(record("local", "wall", true, 1));
  EXPECT_EQ(ok.find('\n'), ok.size() - 1);
  EXPECT_EQ(nlohmann::json::parse(ok)["end_length"], 0.5);
  const nlohmann::json bad = nlohmann::json::parse(bench_record_json(record("local", "wall", false, 1)));
  EXPECT_TRUE(bad["end_length"].is_null());
  EXPECT_EQ(bad["success"], false);
}

TEST(BenchReport, PlotNamesEveryPlanner) {
  const std::string svg = bench_svg({record("local", "wall", true, 1), record("hybrid", "wall", true, 40)}, 2000);
  EXPECT_EQ(svg.rfind("<svg", 0) == 0 || svg.find("<svg") != std::string::npos, true);
  EXPECT_NE(svg.find("local (100%)"), std::string::npos);
  EXPECT_NE(svg.find("hybrid (100%)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace varm::io
