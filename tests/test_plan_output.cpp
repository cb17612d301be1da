// Results of `varm plan`: JSON fields and finiteness, CSV rows, the SVG and the
// self-contained HTML.

#include "varm/io/plan_output.hpp"

#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "varm/io/obstacles_io.hpp"
#include "varm/io/planner_io.hpp"

namespace varm {
namespace {

struct Fixture {
  io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/fig6a.yaml");
  Obstacles obs = io::read_obstacles(s.obstacles);
  PlannerOptions o = io::read_planner_options(s.planner);
  PlanResult r = plan(s.arms, obs, s.start, s.goal, o);
};

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

TEST(PlanOutput, JsonHoldsTheContractFields) {
  const Fixture f;
  const nlohmann::json j = nlohmann::json::parse(io::plan_json(f.s, f.obs, f.o, f.r));
  EXPECT_EQ(j["status"], "reached");
  EXPECT_EQ(j["reached"], true);
  EXPECT_EQ(j["steps"], f.r.steps);
  ASSERT_EQ(j["path"].size(), f.r.path.size());
  EXPECT_EQ(j["path"][0].size(), 5u);
  EXPECT_EQ(j["path"][0][2].get<double>(), f.s.start[2]);
  EXPECT_DOUBLE_EQ(j["end_error"].get<double>(), f.r.end_error);
  EXPECT_DOUBLE_EQ(j["min_clearance"].get<double>(), f.r.min_clearance);
  EXPECT_TRUE(j["time_ms"].is_number());
  EXPECT_EQ(j["end_point"].size(), f.r.path.size());
  EXPECT_EQ(j["planner"]["k_o"], 500.0);
}

TEST(PlanOutput, NonFiniteNumbersAreNull) {
  Fixture f;
  f.r.min_clearance = std::numeric_limits<double>::infinity();
  const std::string text = io::plan_json(f.s, Obstacles(), f.o, f.r);
  EXPECT_EQ(text.find("inf"), std::string::npos);
  EXPECT_EQ(text.find("nan"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::parse(text)["min_clearance"].is_null());
}

TEST(PlanOutput, CsvHasOneRowPerWaypoint) {
  const Fixture f;
  const std::string csv = io::plan_csv(f.s, f.obs, f.o, f.r);
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "step,q1,q2,q3,q4,q5,x,y,goal_distance,clearance");
  EXPECT_EQ(count(csv, "\n"), f.r.path.size() + 1);
  std::string line;
  while (std::getline(in, line)) EXPECT_EQ(count(line, ","), 9u) << line;
}

TEST(PlanOutput, SvgShowsObstaclesArmTracesAndGoal) {
  const Fixture f;
  const std::string svg = io::plan_svg(f.s, f.obs, f.o, f.r, false);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("goal"), std::string::npos);
  EXPECT_NE(svg.find("reached"), std::string::npos);
  // Every point's trace, the arm at intervals and the start and end poses.
  EXPECT_GE(count(svg, "<polyline"), static_cast<size_t>(f.s.arms.num_points()) + 3);
  const std::string areas = io::plan_svg(f.s, f.obs, f.o, f.r, true);
  // Dashed searched areas around every point, at the start and at the end.
  EXPECT_EQ(count(areas, "stroke-dasharray=\"4,3\""), 2u * f.s.arms.num_points());
  EXPECT_EQ(count(svg, "stroke-dasharray=\"4,3\""), 0u);
}

TEST(PlanOutput, HtmlIsSelfContained) {
  const Fixture f;
  const std::string html = io::plan_html(f.s, f.obs, f.o, f.r);
  EXPECT_NE(html.find("<canvas"), std::string::npos);
  EXPECT_NE(html.find("type=\"range\""), std::string::npos);
  EXPECT_NE(html.find("id=\"play\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(count(html, "</script>"), 1u);
  // The embedded plan parses as JSON and holds every waypoint.
  const size_t a = html.find("const D = ") + 10, b = html.find(";\nconst cv");
  const nlohmann::json d = nlohmann::json::parse(html.substr(a, b - a));
  EXPECT_EQ(d["joints"].size(), f.r.path.size());
  EXPECT_EQ(d["obstacles"].size(), 2u);
}

}  // namespace
}  // namespace varm
