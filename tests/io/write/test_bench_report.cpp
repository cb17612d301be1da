// Benchmark reports: quantiles, the table's rows and counts, JSON lines, the plot.

#include "varm/io/write/bench_report.hpp"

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

// Issue 17 item 4: end-point length over the scene's lower bound, and the
// time without the goal configurations.
TEST(BenchReport, BoundRatioAndTimeWithoutGoalConfigurations) {
  std::vector<BenchRecord> rs = {record("hybrid", "wall", true, 10), record("hybrid", "wall", true, 30),
                                 record("hybrid", "wall", false, 50)};
  for (BenchRecord& r : rs) r.goal_ms = 4;
  rs[0].bound = 0.25;  // ratio 2
  rs[1].bound = 0.4;   // ratio 1.25
  rs[2].bound = 0.1;   // a failure: no ratio
  const std::string t = bench_table(rs);
  EXPECT_NE(t.find("| median end-point / bound |"), std::string::npos) << t;
  // Median time 30, p90 46, without the goal configurations 26; lengths; ratio median of {2, 1.25}.
  EXPECT_NE(t.find("| hybrid | wall | 3 | 67 | 30.00 | 46.00 | 26.00 | 1.00 | 0.50 | 1.625 |"), std::string::npos)
      << t;
  const nlohmann::json ok = nlohmann::json::parse(bench_record_json(rs[0]));
  EXPECT_DOUBLE_EQ(ok["bound_m"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(ok["bound_ratio"].get<double>(), 2.0);
  EXPECT_DOUBLE_EQ(ok["time_without_goals_ms"].get<double>(), 6.0);
  const nlohmann::json bad = nlohmann::json::parse(bench_record_json(rs[2]));
  EXPECT_TRUE(bad["bound_ratio"].is_null());
  EXPECT_DOUBLE_EQ(bad["bound_m"].get<double>(), 0.1);
  BenchRecord none = record("local", "wall", true, 1);  // no bound: no ratio
  EXPECT_TRUE(nlohmann::json::parse(bench_record_json(none))["bound_ratio"].is_null());
}

TEST(BenchReport, RunsThatEndAfterTheirTimeLimitAreCounted) {
  std::vector<BenchRecord> rs = {record("hybrid", "wall", true, 999.9), record("hybrid", "wall", false, 1000.2),
                                 record("hybrid", "wall", true, 1000.0), record("local", "wall", true, 5000)};
  for (size_t i = 0; i < 3; ++i) rs[i].time_limit_ms = 1000;  // the last has none
  EXPECT_FALSE(rs[0].late());
  EXPECT_TRUE(rs[1].late());
  EXPECT_FALSE(rs[2].late());  // at the limit is within it
  EXPECT_FALSE(rs[3].late());
  const std::string t = bench_table(rs);
  EXPECT_NE(t.find("| ended after the time limit |"), std::string::npos) << t;
  EXPECT_NE(t.find("| hybrid | wall | 3 | 67 |"), std::string::npos) << t;
  EXPECT_NE(t.find(" | 0 | 1 |\n| hybrid | all"), std::string::npos) << t;  // rejected 0, late 1
  EXPECT_EQ(nlohmann::json::parse(bench_record_json(rs[1]))["late"], true);
  EXPECT_EQ(nlohmann::json::parse(bench_record_json(rs[0]))["late"], false);
}

TEST(BenchReport, PlotNamesEveryPlanner) {
  const std::string svg = bench_svg({record("local", "wall", true, 1), record("hybrid", "wall", true, 40)}, 2000);
  EXPECT_EQ(svg.rfind("<svg", 0) == 0 || svg.find("<svg") != std::string::npos, true);
  EXPECT_NE(svg.find("local (100%)"), std::string::npos);
  EXPECT_NE(svg.find("hybrid (100%)"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

// Issue 12.7: the legend stands beside the curves, never on them, and both
// axes have titles.
TEST(BenchReport, PlotLegendIsClearOfTheCurvesAndAxesHaveTitles) {
  std::vector<BenchRecord> rs;
  for (int k = 0; k < 10; ++k) {
    rs.push_back(record("local", "wall", true, 0.5 + k));
    rs.push_back(record("a_planner_with_a_long_name", "wall", k < 7, 100.0 * (k + 1)));
    rs.push_back(record("hybrid", "wall", true, 4000.0 + k));  // at the time limit: curves reach the top right
  }
  const std::string svg = bench_svg(rs, 5000);
  auto number = [](const std::string& e, const std::string& name) {
    const size_t a = e.find(" " + name + "=\"") + name.size() + 3;
    return std::stod(e.substr(a, e.find('"', a) - a));
  };
  // The curves, drawn in <g class="curves"> inside a translate(dx, 0).
  const size_t t = svg.find("<g transform=\"translate(");
  ASSERT_NE(t, std::string::npos);
  const double dx = std::stod(svg.substr(t + 24));
  const size_t c0 = svg.find("<g class=\"curves\">"), c1 = svg.find("</g>", c0);
  ASSERT_NE(c0, std::string::npos);
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  int curves = 0;
  for (size_t p = svg.find("points=\"", c0); p < c1; p = svg.find("points=\"", p + 1)) {
    ++curves;
    std::istringstream in(svg.substr(p + 8, svg.find('"', p + 8) - p - 8));
    std::string pair;
    while (in >> pair) {
      const double x = std::stod(pair.substr(0, pair.find(','))) + dx, y = std::stod(pair.substr(pair.find(',') + 1));
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  EXPECT_EQ(curves, 3);
  const size_t l = svg.find("<g id=\"legend\">");
  ASSERT_NE(l, std::string::npos);
  const size_t r = svg.find("<rect class=\"legend-box\"", l);
  const std::string rect = svg.substr(r, svg.find("/>", r) - r);
  const double lx0 = number(rect, "x"), ly0 = number(rect, "y");
  const double lx1 = lx0 + number(rect, "width"), ly1 = ly0 + number(rect, "height");
  const bool apart = lx1 < x0 || x1 < lx0 || ly1 < y0 || y1 < ly0;
  EXPECT_TRUE(apart) << "legend [" << lx0 << ", " << lx1 << "] x [" << ly0 << ", " << ly1 << "], curves [" << x0
                     << ", " << x1 << "] x [" << y0 << ", " << y1 << "]";
  // Every planner's key in the legend, within the picture.
  const std::string legend = svg.substr(l, svg.find("</g>", l) - l);
  EXPECT_NE(legend.find("a_planner_with_a_long_name (70%)"), std::string::npos);
  EXPECT_NE(legend.find("local (100%)"), std::string::npos);
  const double width = number(svg.substr(0, svg.find('>')), "width");
  EXPECT_LE(lx1, width);
  // Axis titles.
  EXPECT_NE(svg.find(">planning time (log scale)</text>"), std::string::npos);
  EXPECT_NE(svg.find(">runs solved within the time</text>"), std::string::npos);
}

}  // namespace
}  // namespace varm::io
