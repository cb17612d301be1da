// Results of `varm plan`: JSON fields and finiteness, CSV rows, the SVG and the
// self-contained HTML.

#include "varm/io/write/plan_output.hpp"

#include <cmath>
#include <limits>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/alloc_counter.hpp"
#include "varm/io/write/hybrid_output.hpp"
#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/write/svg.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

struct Fixture {
  io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/fig6a.yaml");
  Obstacles obs = s.obstacles;
  PlannerOptions o = s.planner.local;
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
  EXPECT_EQ(j["planner"]["posture_gain"], 0.0);
  // issue 26 item 6: how far the joints travel, in all and per joint.
  double total = 0.0;
  std::vector<double> per(5, 0.0);
  for (size_t w = 1; w < f.r.path.size(); ++w) {
    total += (f.r.path[w] - f.r.path[w - 1]).norm();
    for (int k = 0; k < 5; ++k) per[static_cast<size_t>(k)] += std::abs(f.r.path[w][k] - f.r.path[w - 1][k]);
  }
  EXPECT_NEAR(j["joint_path_length"].get<double>(), total, 1e-9 * total);
  ASSERT_EQ(j["joint_path_length_per_joint"].size(), 5u);
  for (size_t k = 0; k < 5; ++k)
    EXPECT_NEAR(j["joint_path_length_per_joint"][k].get<double>(), per[k], 1e-9 * (1 + per[k]));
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
  // Dashed searched areas around every point, at the start and at the end,
  // and the legend's key for them.
  EXPECT_EQ(count(areas, "stroke-dasharray=\"4,3\""), 2u * f.s.arms.num_points() + 1);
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

TEST(PlanOutput, PathNumbersReadBackExactlyAndNonFiniteAsNull) {
  Fixture f;
  const double tricky[] = {0.1 + 0.2, 1e-300, 5e-324, -0.0, 1.0, -3.0, 1.7976931348623157e308, 2.0 / 3.0};
  Eigen::VectorXd q(5);
  f.r.path.clear();
  for (double v : tricky) {
    q.setConstant(v);
    f.r.path.push_back(q);
  }
  q[1] = std::numeric_limits<double>::quiet_NaN();
  q[2] = -std::numeric_limits<double>::infinity();
  f.r.path.push_back(q);
  const nlohmann::json j = nlohmann::json::parse(io::plan_json(f.s, f.obs, f.o, f.r));
  ASSERT_EQ(j["path"].size(), f.r.path.size());
  for (size_t w = 0; w + 1 < f.r.path.size(); ++w) {
    EXPECT_TRUE(j["path"][w][0].is_number_float()) << w;  // 1.0 stays a float, as nlohmann writes it
    EXPECT_EQ(j["path"][w][0].get<double>(), tricky[w]) << w;
    EXPECT_EQ(std::signbit(j["path"][w][0].get<double>()), std::signbit(tricky[w])) << w;
  }
  EXPECT_TRUE(j["path"].back()[1].is_null());
  EXPECT_TRUE(j["path"].back()[2].is_null());
}

// Discards what is written, counting the characters.
class CountingBuffer : public std::streambuf {
 public:
  size_t chars = 0;

 protected:
  int_type overflow(int_type c) override {
    ++chars;
    return traits_type::not_eof(c);
  }
  std::streamsize xsputn(const char*, std::streamsize n) override {
    chars += static_cast<size_t>(n);
    return n;
  }
};

TEST(PlanOutput, JsonAndCsvAreStreamedWithoutMemoryThatGrowsWithThePath) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocations are not counted in this build";
  Fixture f;
  HybridResult h;
  auto allocations = [&](size_t waypoints, size_t& chars) {
    f.r.path.assign(waypoints, f.s.start);
    h.plan = f.r;
    h.phases = {{"local", "step_limit", 1.0, static_cast<int>(waypoints)}};
    CountingBuffer buf;
    std::ostream out(&buf);
    const test::AllocationCounter counter;
    io::write_hybrid_plan_json(out, "hybrid", "rrt_connect", f.s, f.obs, f.o, h);
    io::write_plan_csv(out, f.s, f.obs, f.o, f.r);
    chars = buf.chars;
    return counter.count();
  };
  size_t small_chars = 0, large_chars = 0;
  const size_t small = allocations(100, small_chars), large = allocations(20000, large_chars);
  EXPECT_GT(large_chars, 100 * small_chars);  // the output grows with the path ...
  EXPECT_LT(large, small + 50);               // ... the allocations do not
}

// A box in pixels: x0, y0 (top left), x1, y1.
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(double x, double y) {
    x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
  }
  bool empty() const { return x0 > x1; }
  bool meets(const Box& o) const { return !(x1 < o.x0 || o.x1 < x0 || y1 < o.y0 || o.y1 < y0); }
};

double attr(const std::string& element, const std::string& name) {
  std::smatch m;
  if (!std::regex_search(element, m, std::regex("\\s" + name + "=\"([-0-9.eE]+)\""))) return NAN;
  return std::stod(m[1]);
}

// The part of `svg` inside <g id="ID"> ... </g> (no nested groups there).
std::string group(const std::string& svg, const std::string& id) {
  const size_t a = svg.find("<g id=\"" + id + "\">");
  if (a == std::string::npos) return "";
  return svg.substr(a, svg.find("</g>", a) - a);
}

// Text lines of a group: a box from baseline - size to baseline + size / 4,
// 0.6 em a character wide (the layout's own estimate is the same; a real
// sans-serif font is narrower on average).
Box text_box(const std::string& part, double* widest = nullptr) {
  Box b;
  static const std::regex text_re("<text[^>]*>[^<]*</text>");
  for (auto it = std::sregex_iterator(part.begin(), part.end(), text_re); it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    const double x = attr(e, "x"), y = attr(e, "y"), size = attr(e, "font-size");
    const std::string content = e.substr(e.find('>') + 1, e.rfind('<') - e.find('>') - 1);
    const double w = io::text_width_px(content, size);
    if (widest) *widest = std::max(*widest, x + w);
    b.add(x, y - size);
    b.add(x + w, y + size / 4);
  }
  return b;
}

// Everything drawn in the plot: the points of polylines and polygons, circles' centres.
Box drawing_box(const std::string& svg) {
  Box b;
  static const std::regex pts_re("<(polyline|polygon)[^>]* points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), pts_re); it != std::sregex_iterator(); ++it) {
    std::istringstream in((*it)[2].str());
    std::string pair;
    while (in >> pair) {
      const size_t c = pair.find(',');
      b.add(std::stod(pair.substr(0, c)), std::stod(pair.substr(c + 1)));
    }
  }
  return b;
}

// Issue 12.7: the title, wrapped to the width, stands above the legend, and
// both above the plot, whatever the length of the scenario's name.
TEST(PlanOutput, SvgTitleLegendAndPlotNeverOverlap) {
  Fixture f;
  const std::vector<std::string> names = {std::string("fig6a"), std::string(40, 'n') + " " + std::string(90, 'a'),
                                         std::string(300, 'x'),
                                         "a name with many words that goes on and on past the width of any "
                                         "picture, then on again for a while, to be sure"};
  for (const std::string& name : names) {
    f.s.name = name;
    for (bool areas : {false, true}) {
      const std::string svg = io::plan_svg(f.s, f.obs, f.o, f.r, areas);
      const double width = attr(svg.substr(0, svg.find('>')), "width");
      const std::string title = group(svg, "title"), legend = group(svg, "legend");
      ASSERT_FALSE(title.empty());
      ASSERT_FALSE(legend.empty());
      double widest = 0;
      const Box t = text_box(title, &widest);
      EXPECT_LE(widest, width) << name;
      const size_t r = legend.find("<rect class=\"legend-box\"");
      ASSERT_NE(r, std::string::npos);
      const std::string rect = legend.substr(r, legend.find("/>", r) - r);
      Box l;
      l.add(attr(rect, "x"), attr(rect, "y"));
      l.add(attr(rect, "x") + attr(rect, "width"), attr(rect, "y") + attr(rect, "height"));
      EXPECT_LE(l.x1, width);
      EXPECT_LT(t.y1, l.y0) << name;  // the title ends above the legend
      EXPECT_FALSE(t.meets(l)) << name;
      // The legend's keys stay in its box.
      const Box keys = text_box(legend);
      EXPECT_GE(keys.x0, l.x0);
      EXPECT_LE(keys.x1, l.x1 + 1e-9) << name;
      // Everything drawn in the plot lies below the legend.
      std::string rest = svg;
      rest.erase(rest.find("<g id=\"legend\">"), legend.size());
      const Box d = drawing_box(rest);
      ASSERT_FALSE(d.empty());
      EXPECT_GT(d.y0, l.y1) << name;
    }
  }
}

// The SVG's labels: start, goal, the scale bar (a round length in the one
// number format) and a legend key for every kind of mark drawn.
TEST(PlanOutput, SvgHasLabelsLegendAndScaleBar) {
  const Fixture f;
  const std::string svg = io::plan_svg(f.s, f.obs, f.o, f.r, true);
  EXPECT_NE(svg.find(">start</text>"), std::string::npos);
  EXPECT_NE(svg.find(">goal</text>"), std::string::npos);
  EXPECT_NE(svg.find("class=\"scale-bar\""), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, std::regex(">([0-9.]+ (mm|m))</text>")));
  const std::string legend = group(svg, "legend");
  for (const char* label : {"start pose", "last pose", "poses at intervals", "end-point trace",
                            "virtual-point traces", "goal", "obstacle", "searched areas"})
    EXPECT_NE(legend.find(std::string(">") + label + "</text>"), std::string::npos) << label;
}

// The HTML has the SVG's style: the same legend (as HTML), scale bar, start
// and goal labels and colours, and its markup is balanced.
TEST(PlanOutput, HtmlHasTheLegendScaleBarAndLabelsOfTheSvg) {
  const Fixture f;
  const std::string html = io::plan_html(f.s, f.obs, f.o, f.r);
  const std::string svg = io::plan_svg(f.s, f.obs, f.o, f.r, true);
  const size_t a = html.find("const D = ") + 10, b = html.find(";\nconst cv");
  const nlohmann::json d = nlohmann::json::parse(html.substr(a, b - a));
  // The scale bar: a round length, labelled in the one number format, drawn by the script.
  const double bar = d["scale_bar"]["length"].get<double>();
  EXPECT_GT(bar, 0);
  EXPECT_EQ(d["scale_bar"]["label"], format_length(bar));
  const double mantissa = bar / std::pow(10.0, std::floor(std::log10(bar)));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 || std::abs(mantissa - 5) < 1e-9);
  const std::string script = html.substr(html.find("<script>"));
  EXPECT_NE(script.find("function scaleBar()"), std::string::npos);
  EXPECT_NE(script.find("scaleBar();"), std::string::npos);
  EXPECT_NE(script.find("label(D.points[0][np - 1], 'start', S.start)"), std::string::npos);
  EXPECT_NE(script.find("label(D.goal, 'goal', S.goal)"), std::string::npos);
  // One palette: every colour of the HTML's style is the SVG's.
  for (const auto& [key, value] : d["style"].items())
    if (value.is_string()) {
      EXPECT_NE(svg.find(value.get<std::string>()), std::string::npos) << key;
    }
  // The legend, with the SVG's labels (the animation's dark arm is the pose at the slider's step).
  const size_t l = html.find("<div id=\"legend\">");
  ASSERT_NE(l, std::string::npos);
  const std::string legend = html.substr(l, html.find("</div>", l) - l);
  for (const char* label : {"start pose", "pose at this step", "end-point trace", "virtual-point traces", "goal",
                            "obstacle", "searched areas"})
    EXPECT_NE(legend.find(std::string("</svg>") + label + "</span>"), std::string::npos) << label;
  // Balanced markup outside the script.
  const std::string markup = html.substr(0, html.find("<script>"));
  for (const char* tag : {"div", "span", "svg", "label", "h3", "style", "head"})
    EXPECT_EQ(count(markup, std::string("<") + tag + ">") + count(markup, std::string("<") + tag + " "),
              count(markup, std::string("</") + tag + ">"))
        << tag;
}


// A timed trajectory (issue 30): the canvas animation plays its samples at
// their times; the 3D viewer's frames are in seconds.
TimedTrajectory timed_along(const std::vector<Eigen::VectorXd>& path, double dt) {
  TimedTrajectory tr;
  const Eigen::Index n = static_cast<Eigen::Index>(path.size());
  tr.t.resize(n);
  tr.q.resize(path.front().size(), n);
  for (Eigen::Index i = 0; i < n; ++i) {
    tr.t[i] = i * dt;
    tr.q.col(i) = path[static_cast<size_t>(i)];
  }
  tr.qd = tr.qdd = Eigen::MatrixXd::Zero(tr.q.rows(), n);
  tr.duration = tr.t[n - 1];
  return tr;
}

TEST(PlanOutput, HtmlOfATimedTrajectoryHoldsItsTimes) {
  const Fixture f;
  auto data = [](const std::string& html) {
    const size_t a = html.find("const D = ") + 10, b = html.find(";\nconst cv");
    return nlohmann::json::parse(html.substr(a, b - a));
  };
  EXPECT_TRUE(data(io::plan_html(f.s, f.obs, f.o, f.r))["time"].is_null());
  std::vector<Eigen::VectorXd> samples;  // the path's waypoints, each twice: a sample every 4 ms
  for (const Eigen::VectorXd& q : f.r.path) samples.insert(samples.end(), {q, q});
  const TimedTrajectory tr = timed_along(samples, 0.004);
  const nlohmann::json d = data(io::plan_html(f.s, f.obs, f.o, f.r, &tr));
  ASSERT_EQ(d["time"].size(), samples.size());
  ASSERT_EQ(d["joints"].size(), samples.size());
  for (size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(d["time"][i].get<double>(), tr.t[static_cast<Eigen::Index>(i)]);
  // The script plays it in real time and says the time shown.
  const std::string html = io::plan_html(f.s, f.obs, f.o, f.r, &tr);
  EXPECT_NE(html.find("document.body.dataset.time = T ? T[k] : '';"), std::string::npos);
}

TEST(PlanOutput, Html3dOfATimedTrajectoryIsInSeconds) {
  const io::Scenario s = io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/panda_reach.yaml");
  const io::SpatialScene scene = io::read_spatial_scene(s);
  PlanResult r;
  Eigen::VectorXd end = s.start;
  end[0] += 0.2;
  r.path = {s.start, end};
  std::vector<Eigen::VectorXd> samples;
  for (int i = 0; i <= 40; ++i) samples.push_back(s.start + (end - s.start) * (i / 40.0));
  const TimedTrajectory tr = timed_along(samples, 0.025);
  auto data = [](const std::string& html) {
    const std::string head = "id=\"varm-data\">";
    const size_t a = html.find(head) + head.size(), b = html.find("</script>", a);
    return nlohmann::json::parse(html.substr(a, b - a));
  };
  const nlohmann::json timed = data(io::plan_html_3d(s, scene, r, &tr));
  EXPECT_EQ(timed["unit"], "s");
  EXPECT_EQ(timed["path_frames"], 41);
  EXPECT_EQ(timed["time"].front(), 0.0);
  EXPECT_EQ(timed["time"].back().get<double>(), tr.duration);
  EXPECT_EQ(data(io::plan_html_3d(s, scene, r))["unit"], "step");
}

}  // namespace
}  // namespace varm
