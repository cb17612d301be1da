#include "varm/io/write/plan_output.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/error.hpp"
#include "varm/io/read/options_io.hpp"
#include "varm/io/write/viewer3d.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"
#include "varm/io/write/svg.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {
namespace {

using nlohmann::json;

json xy(const Eigen::Vector2d& p) { return json::array({p.x(), p.y()}); }

// A JSON number that reads back as the same double (the shortest such, with
// ".0" on whole numbers as nlohmann writes them); null when not finite.
void write_round_trip(std::ostream& out, double v) {
  if (!std::isfinite(v)) {
    out << "null";
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, res.ptr - buf);
  if (std::find_if(buf, res.ptr, [](char c) { return c == '.' || c == 'e'; }) == res.ptr) out << ".0";
}

// The figures draw at most this many waypoints, evenly spread, the first and
// the last included: more do not show at 800 px, and the HTML's frames of a
// million-step plan would take gigabytes. Ordinary plans are drawn whole.
constexpr size_t kMaxDrawnWaypoints = 5000;

// Joint and point positions along the path (at the drawn waypoints).
struct Frames {
  std::vector<Points2d> joints, points;
  std::vector<double> clearance;
};

// The drawn configurations: at most kMaxDrawnWaypoints of `path`, evenly
// spread, the first and the last included (their indices in `picked`).
Frames frames_of(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                 const std::vector<Eigen::VectorXd>& path, std::vector<size_t>* picked = nullptr) {
  Frames f;
  KinematicsData data(s.arms);
  const CollisionOptions c{o.link_radius, o.self_collision};
  const size_t n = path.size(), drawn = std::min(n, kMaxDrawnWaypoints);
  for (size_t d = 0; d < drawn; ++d) {
    const size_t index = drawn == n ? d : d * (n - 1) / (drawn - 1);
    if (picked) picked->push_back(index);
    const Eigen::VectorXd& q = path[index];
    compute_positions(s.arms, q, data);
    Points2d j, p;
    for (Eigen::Index k = 0; k < data.joint_positions.cols(); ++k)
      j.emplace_back(data.joint_positions.col(k).head<2>());
    for (Eigen::Index i = 0; i < data.points.cols(); ++i) p.emplace_back(data.points.col(i).head<2>());
    f.joints.push_back(std::move(j));
    f.points.push_back(std::move(p));
    f.clearance.push_back(clearance(s.arms, obstacles, data, c));
  }
  return f;
}

Frames frames_of(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o, const PlanResult& r) {
  return frames_of(s, obstacles, o, r.path);
}

// A timed trajectory's samples as configurations.
std::vector<Eigen::VectorXd> sample_configurations(const TimedTrajectory& tr) {
  std::vector<Eigen::VectorXd> q;
  q.reserve(static_cast<size_t>(tr.q.cols()));
  for (Eigen::Index c = 0; c < tr.q.cols(); ++c) q.emplace_back(tr.q.col(c));
  return q;
}

// Per joint, how far it travels along the path (rad, m for prismatic joints).
json joint_lengths_json(const std::vector<Eigen::VectorXd>& path) {
  json a = json::array();
  const Eigen::VectorXd per = joint_path_lengths(path);
  for (Eigen::Index k = 0; k < per.size(); ++k) a.push_back(detail::finite_or_null(per[k]));
  return a;
}

json obstacles_json(const Obstacles& obstacles) {
  json out = json::array();
  for (const Obstacle& o : obstacles.all()) {
    json pts = json::array();
    for (const auto& p : o.points) pts.push_back(xy(p));
    out.push_back({{"kind", to_string(o.kind)}, {"points", pts}, {"radius", o.radius}});
  }
  return out;
}

json options_json(const PlannerOptions& o) {
  json j = fields_json(o);
  j.erase("solver");  // the planner's numbers only, as before
  return j;
}


// One style for the plan's SVG and HTML: colours, line widths, legend.
namespace plan_style {
constexpr const char* kObstacleFill = "#9aa0a6";
constexpr const char* kObstacleStroke = "#3c4043";
constexpr const char* kStart = "#1a73e8";      // the start pose and its label
constexpr const char* kArm = "#202124";        // the last pose (SVG), the pose at step k (HTML)
constexpr const char* kIntervals = "#5b7db1";  // poses at intervals, searched areas
constexpr const char* kEndPoint = "#d93025";   // the actual end-point's trace
constexpr const char* kPoints = "#e8a33d";     // the virtual points' traces
constexpr const char* kPointsDash = "3,2";
constexpr const char* kAreasDash = "4,3";
constexpr const char* kGoal = "#188038";
constexpr double kLabelOffset = 0.03;  // m, start/goal labels up and right of their points
}  // namespace plan_style

// The legend of both figures; `animation`: the dark arm is the pose at the
// slider's step (HTML), otherwise the last pose (SVG).
std::vector<LegendKey> plan_keys(bool animation, bool areas) {
  using namespace plan_style;
  using M = LegendKey::Mark;
  std::vector<LegendKey> k = {
      {M::Line, kStart, "start pose", "", 3},
      {M::Line, kArm, animation ? "pose at this step" : "last pose", "", 3},
  };
  if (!animation) k.push_back({M::Line, kIntervals, "poses at intervals", "", 1.5});
  k.push_back({M::Line, kEndPoint, "end-point trace", "", 2});
  k.push_back({M::Line, kPoints, "virtual-point traces", kPointsDash, 1.2});
  k.push_back({M::Cross, kGoal, "goal", "", 2});
  k.push_back({M::Patch, kObstacleFill, "obstacle", "", 1});
  if (areas) k.push_back({M::Line, kIntervals, "searched areas", kAreasDash, 1});
  return k;
}

Eigen::AlignedBox2d world_box(const Scenario& s, const Obstacles& obstacles, const Frames& f,
                              double pad) {
  Eigen::AlignedBox2d box = obstacles.bounds();
  for (const auto& js : f.joints)
    for (const auto& p : js) box.extend(p);
  box.extend(s.goal);
  box.extend(box.min() - Eigen::Vector2d::Constant(pad));
  box.extend(box.max() + Eigen::Vector2d::Constant(pad));
  return box;
}

json vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json target_json(const GoalTarget& t, bool spatial) {
  json j = {{"kind", to_string(t.kind)}};
  if (t.kind == GoalKind::Joints) {
    j["joints"] = vector_json(t.joints);
    j["tolerance"] = t.joint_tolerance;
    return j;
  }
  j["position"] = spatial ? json::array({t.position.x(), t.position.y(), t.position.z()})
                          : json::array({t.position.x(), t.position.y()});
  if (t.position_tolerance) j["position_tolerance"] = *t.position_tolerance;
  if (t.kind == GoalKind::Pose) {
    const Eigen::Quaterniond q(t.orientation);
    j["quaternion"] = json::array({q.w(), q.x(), q.y(), q.z()});
    j["orientation_tolerance"] = t.orientation_tolerance;
  }
  return j;
}

// A goal other than `goal: [x, y(, z)]`: its targets, and the target met at
// the last waypoint (or the nearest) with its errors, by goal.hpp's own
// forward kinematics, not the planner's.
void add_goal_fields(json& j, const Scenario& s, const PlannerOptions& o, const PlanResult& r) {
  json targets = json::array();
  for (const GoalTarget& t : s.plan_goal.targets()) targets.push_back(target_json(t, s.spatial()));
  j["goal"] = s.plan_goal.size() == 1 ? targets[0] : targets;
  if (r.path.empty()) {
    j["goal_index"] = nullptr;
    j["orientation_error"] = nullptr;
    j["joint_error"] = nullptr;
    j["goal_met"] = false;
    return;
  }
  const GoalMatch m = match_goal(s.arms, s.plan_goal, r.path.back(), o.goal_tolerance);
  j["goal_index"] = m.index;
  j["end_error"] = detail::finite_or_null(m.error.end_error);
  j["orientation_error"] = detail::finite_or_null(m.error.orientation_error);
  j["joint_error"] = detail::finite_or_null(m.error.joint_error);
  j["goal_met"] = m.met();
}

}  // namespace

std::string plan_summary(const PlanResult& r) {
  std::string s = to_string(r.status) + ", " + std::to_string(r.steps) + " steps, end error " +
                  format_length(r.end_error);
  if (std::isfinite(r.min_clearance)) s += ", min clearance " + format_length(r.min_clearance);
  if (!describe_nearest(r.check).empty()) s += " (" + describe_nearest(r.check) + ")";
  return s;
}

nlohmann::json plan_json_fields(const Scenario& s, const PlannerOptions& o, const PlanResult& r) {
  const json path, trace;  // null: write_plan_json streams these two arrays
  json j = {{"scenario", s.name},
            {"status", to_string(r.status)},
            {"reached", r.reached()},
            {"steps", r.steps},
            {"path", path},
            {"end_error", detail::finite_or_null(r.end_error)},
            {"min_clearance", detail::finite_or_null(r.min_clearance)},
            {"time_ms", detail::finite_or_null(r.time_ms)},
            {"goal", s.spatial() ? json::array({s.goal_point.x(), s.goal_point.y(), s.goal_point.z()}) : xy(s.goal)},
            {"end_point", trace},
            {"reweights", r.reweights},
            {"halvings", r.halvings},
            {"joint_path_length", detail::finite_or_null(joint_path_length(r.path))},
            {"joint_path_length_per_joint", joint_lengths_json(r.path)},
            {"path_check",
             {{"collision_free", r.check.collision_free},
              {"checks", r.check.checks},
              {"first_bad_piece", r.check.first_bad_piece},
              {"resolution", o.check_resolution},
              {"timed_out", r.check.timed_out}}},
            {"planner", options_json(o)}};
  if (!s.plan_goal.is_single_point()) add_goal_fields(j, s, o, r);
  // What stopped the planner (1-based), its clearance there and what frees it.
  const ArmClearance& b = r.blocking;
  if ((r.status == PlanStatus::StepBlocked || r.status == PlanStatus::MarginBlocked) && b.link >= 0) {
    json by = b.obstacle >= 0 ? json{{"link", b.link + 1}, {"obstacle", b.obstacle + 1}}
                              : json{{"links", {b.link + 1, b.other_link + 1}}};
    by["clearance"] = detail::finite_or_null(b.distance);
    j["blocked_by"] = by;
    j["hint"] = r.hint;
  }
  // What set min_clearance (1-based obstacle and links) and where along the path.
  const ArmClearance& at = r.check.nearest;
  if (at.link >= 0 && at.obstacle >= 0)
    j["min_clearance_at"] = {{"obstacle", at.obstacle + 1}, {"link", at.link + 1}, {"waypoint", r.check.nearest_at}};
  else if (at.link >= 0 && at.other_link >= 0)
    j["min_clearance_at"] = {{"links", {std::min(at.link, at.other_link) + 1, std::max(at.link, at.other_link) + 1}},
                             {"waypoint", r.check.nearest_at}};
  return j;
}

void write_plan_json(std::ostream& out, const nlohmann::json& fields, const Scenario& s, const PlanResult& r) {
  // The layout of json::dump(1), but the waypoints one line each and never
  // held in memory as a DOM: 16 bytes of text per number at most, plus the
  // end point (two numbers) per waypoint.
  out << "{";
  bool first = true;
  for (const auto& [key, value] : fields.items()) {
    out << (first ? "\n " : ",\n ") << json(key).dump() << ": ";
    first = false;
    if (key == "path" && value.is_null()) {
      out << "[";
      for (size_t w = 0; w < r.path.size(); ++w) {
        out << (w ? ",\n  [" : "\n  [");
        for (Eigen::Index k = 0; k < r.path[w].size(); ++k) {
          if (k) out << ", ";
          write_round_trip(out, r.path[w][k]);
        }
        out << "]";
      }
      out << (r.path.empty() ? "]" : "\n ]");
    } else if (key == "end_point" && value.is_null()) {
      KinematicsData data(s.arms);
      out << "[";
      for (size_t w = 0; w < r.path.size(); ++w) {
        compute_positions(s.arms, r.path[w], data);
        const Eigen::Index last = data.points.cols() - 1;
        out << (w ? ",\n  [" : "\n  [");
        write_round_trip(out, data.points(0, last));
        out << ", ";
        write_round_trip(out, data.points(1, last));
        if (s.spatial()) {
          out << ", ";
          write_round_trip(out, data.points(2, last));
        }
        out << "]";
      }
      out << (r.path.empty() ? "]" : "\n ]");
    } else {
      std::string text = value.dump(1);
      for (size_t p = text.find('\n'); p != std::string::npos; p = text.find('\n', p + 2)) text.insert(p + 1, " ");
      out << text;
    }
  }
  out << "\n}\n";
}

std::string plan_json(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                      const PlanResult& r) {
  (void)obstacles;
  std::ostringstream out;
  write_plan_json(out, plan_json_fields(s, o, r), s, r);
  return out.str();
}

void write_plan_csv(std::ostream& out, const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                    const PlanResult& r) {
  write_plan_csv(out, s, planar_world(obstacles, o), r);
}

void write_plan_csv(std::ostream& out, const Scenario& s, const World& world, const PlanResult& r) {
  // One row at a time: nothing of the path is held besides the result itself.
  KinematicsData data(s.arms);
  WorldData wd(world);
  const bool spatial = world.spatial();
  out.precision(10);
  out << "step";
  for (int k = 1; k <= s.arms.dof(); ++k) out << ",q" << k;
  out << (spatial ? ",x,y,z" : ",x,y") << ",goal_distance,clearance\n";
  for (size_t w = 0; w < r.path.size(); ++w) {
    compute_positions(s.arms, r.path[w], data);
    const double gap = clearance(s.arms, world, data, wd);
    out << w;
    // The joint values exactly (as in the JSON): what was checked and measured.
    for (Eigen::Index k = 0; k < r.path[w].size(); ++k) {
      char buf[32];
      const auto res = std::to_chars(buf, buf + sizeof buf, r.path[w][k]);
      out << ",";
      out.write(buf, res.ptr - buf);
    }
    const Eigen::Vector3d e = data.points.col(data.points.cols() - 1);
    if (spatial) {
      out << "," << e.x() << "," << e.y() << "," << e.z() << "," << (s.goal_point - e).norm() << ",";
    } else {
      const Eigen::Vector2d e2 = e.head<2>();
      out << "," << e2.x() << "," << e2.y() << "," << (s.goal - e2).norm() << ",";
    }
    if (std::isfinite(gap)) out << gap;
    out << "\n";
  }
}

std::string plan_csv(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                     const PlanResult& r) {
  std::ostringstream out;
  write_plan_csv(out, s, obstacles, o, r);
  return out.str();
}

std::string plan_svg(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                     const PlanResult& r, bool areas) {
  using namespace plan_style;
  const Frames f = frames_of(s, obstacles, o, r);
  const double width = 800, margin = 40;
  const FigureHeader header{s.name + ": " + plan_summary(r), plan_keys(false, areas)};
  SvgCanvas svg(world_box(s, obstacles, f, areas ? o.search_radius + 0.05 : 0.1), width, margin,
                header.height(width, margin));
  for (const Obstacle& ob : obstacles.all()) {
    switch (ob.kind) {
      case ObstacleKind::Circle: svg.circle(ob.points[0], ob.radius, kObstacleFill, kObstacleStroke, 1.5); break;
      case ObstacleKind::Polygon:
        svg.polygon({ob.points.begin(), ob.points.end()}, kObstacleFill, kObstacleStroke);
        break;
      default: svg.polyline({ob.points.begin(), ob.points.end()}, kObstacleStroke, 4); break;
    }
  }
  // The arm at intervals (about 12 poses), the start and the last pose stronger.
  const size_t n = f.joints.size();  // the drawn waypoints
  const size_t every = std::max<size_t>(1, (n + 11) / 12);
  for (size_t w = 0; w < n; w += every)
    svg.polyline({f.joints[w].begin(), f.joints[w].end()}, kIntervals, 1.5, 0.45);
  // Traces of all points; the actual end-point's in red.
  const size_t np = f.points.empty() ? 0 : f.points[0].size();
  for (size_t i = 0; i < np; ++i) {
    std::vector<Eigen::Vector2d> trace;
    for (size_t w = 0; w < n; ++w) trace.push_back(f.points[w][i]);
    const bool end = i + 1 == np;
    svg.polyline(trace, end ? kEndPoint : kPoints, end ? 2.0 : 1.2, end ? 1.0 : 0.8, end ? "" : kPointsDash);
  }
  auto pose = [&](size_t w, const std::string& color, double line_px) {
    svg.polyline({f.joints[w].begin(), f.joints[w].end()}, color, line_px);
    for (const auto& j : f.joints[w]) svg.dot(j, 3, color);
    for (size_t i = 0; i < np; ++i) svg.dot(f.points[w][i], 2, "#ffffff");
    if (areas)
      for (size_t i = 0; i < np; ++i)
        svg.circle(f.points[w][i], o.search_radius, "none", kIntervals, 0.8, 0.0, kAreasDash);
  };
  const Eigen::Vector2d label(kLabelOffset, kLabelOffset);
  if (n > 0) {
    pose(0, kStart, 3);
    pose(n - 1, kArm, 3);
    svg.dot(f.joints[0][0], 6, kArm);
    svg.text(f.points[0].back() + label, "start", 13, "start", kStart);
  }
  svg.cross(s.goal, 14, kGoal);
  svg.text(s.goal + label, "goal", 13, "start", kGoal);
  header.draw(svg);
  svg.scale_bar();
  return svg.str();
}

std::string plan_html(const Scenario& s, const Obstacles& obstacles, const PlannerOptions& o,
                      const PlanResult& r, const TimedTrajectory* timed) {
  using namespace plan_style;
  // A timed trajectory plays in real time: its samples (at most
  // kMaxDrawnWaypoints, evenly in time) and their times; else a waypoint per frame.
  std::vector<size_t> picked;
  const Frames f = timed ? frames_of(s, obstacles, o, sample_configurations(*timed), &picked)
                         : frames_of(s, obstacles, o, r);
  json times = nullptr;
  if (timed) {
    times = json::array();
    for (size_t index : picked) times.push_back(timed->t[static_cast<Eigen::Index>(index)]);
  }
  const Eigen::AlignedBox2d box = world_box(s, obstacles, f, o.search_radius + 0.05);
  json joints = json::array(), points = json::array(), clear = json::array();
  for (size_t w = 0; w < f.joints.size(); ++w) {
    json a = json::array(), b = json::array();
    for (const auto& p : f.joints[w]) a.push_back(xy(p));
    for (const auto& p : f.points[w]) b.push_back(xy(p));
    joints.push_back(a);
    points.push_back(b);
    clear.push_back(std::isfinite(f.clearance[w]) ? json(format_length(f.clearance[w])) : json());
  }
  const double bar = round_scale_length(box.sizes().x());
  const json style = {{"obstacle_fill", kObstacleFill}, {"obstacle_stroke", kObstacleStroke},
                      {"start", kStart},                {"arm", kArm},
                      {"intervals", kIntervals},        {"end_point", kEndPoint},
                      {"points", kPoints},              {"goal", kGoal},
                      {"label_offset", kLabelOffset}};
  const json data = {{"name", s.name},        {"summary", plan_summary(r)},
                     {"obstacles", obstacles_json(obstacles)},
                     {"joints", joints},      {"points", points},
                     {"clearance", clear},    {"goal", xy(s.goal)},
                     {"time", times},
                     {"radius", o.search_radius},
                     {"scale_bar", {{"length", bar}, {"label", format_length(bar)}}},
                     {"style", style},
                     {"box", {box.min().x(), box.min().y(), box.max().x(), box.max().y()}}};
  // No "</script>" nor "<!--" in the embedded JSON: <, > and & escaped.
  const std::string text = json_for_script(data.dump());
  // The legend of the SVG, as HTML: swatches drawn as the canvas draws them.
  std::ostringstream legend;
  legend << "<div id=\"legend\">";
  for (const LegendKey& k : plan_keys(true, true)) {
    legend << "<span class=\"key\"><svg width=\"22\" height=\"12\" viewBox=\"0 0 22 12\">";
    switch (k.mark) {
      case LegendKey::Mark::Line:
        legend << "<line x1=\"0\" y1=\"6\" x2=\"22\" y2=\"6\" stroke=\"" << k.colour << "\" stroke-width=\""
               << k.width_px << "\"" << (k.dash.empty() ? "" : " stroke-dasharray=\"" + k.dash + "\"") << "/>";
        break;
      case LegendKey::Mark::Cross:
        legend << "<path d=\"M7,2 L15,10 M7,10 L15,2\" stroke=\"" << k.colour << "\" stroke-width=\"2.5\"/>";
        break;
      case LegendKey::Mark::Patch:
        legend << "<rect x=\"3\" y=\"2\" width=\"16\" height=\"8\" fill=\"" << k.colour
               << "\" stroke=\"" << kObstacleStroke << "\"/>";
        break;
      case LegendKey::Mark::Dot:
        legend << "<circle cx=\"11\" cy=\"6\" r=\"4\" fill=\"" << k.colour << "\"/>";
        break;
    }
    legend << "</svg>" << escape_xml(k.label) << "</span>";
  }
  legend << "</div>";
  std::ostringstream h;
  h << R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>varm plan: )"
    << escape_xml(s.name) << R"(</title>
<style>
body{font-family:sans-serif;margin:16px;color:#202124}
h3{font-size:14px;font-weight:normal;margin:0 0 6px 0;max-width:900px;overflow-wrap:anywhere}
#legend{display:flex;flex-wrap:wrap;gap:4px 16px;font-size:11px;margin:4px 0;max-width:900px}
#legend .key{display:inline-flex;align-items:center;gap:5px}
#bar{display:flex;gap:12px;align-items:center;margin:8px 0}
#t{flex:1;max-width:640px}
canvas{border:1px solid #dadce0}
</style></head><body>
<h3 id="title"></h3>
)" << legend.str() << R"(
<div id="bar"><button id="play">Pause</button><input id="t" type="range" min="0" value="0">
<span id="info"></span><label><input id="areas" type="checkbox"> searched areas</label></div>
<canvas id="c" width="900" height="640"></canvas>
<script>
const D = )" << text << R"(;
const cv = document.getElementById('c'), g = cv.getContext('2d');
const slider = document.getElementById('t'), info = document.getElementById('info');
const playBtn = document.getElementById('play'), areas = document.getElementById('areas');
const S = D.style;
document.getElementById('title').textContent = D.name + ': ' + D.summary;
const N = D.joints.length; slider.max = Math.max(0, N - 1);
// m: margin; mb: the band under the plot that holds the scale bar.
const [x0, y0, x1, y1] = D.box, m = 20, mb = 34;
const s = Math.min((cv.width - 2 * m) / (x1 - x0), (cv.height - m - mb) / (y1 - y0));
cv.width = Math.ceil((x1 - x0) * s + 2 * m); cv.height = Math.ceil((y1 - y0) * s + m + mb);
const P = p => [m + (p[0] - x0) * s, m + (y1 - p[1]) * s];
function path(pts, close) {
  g.beginPath(); pts.forEach((p, i) => { const q = P(p); i ? g.lineTo(q[0], q[1]) : g.moveTo(q[0], q[1]); });
  if (close) g.closePath();
}
function label(p, text, colour) {
  const q = P([p[0] + S.label_offset, p[1] + S.label_offset]);
  g.fillStyle = colour; g.font = '13px sans-serif'; g.textAlign = 'left'; g.fillText(text, q[0], q[1]);
}
// The scale bar, as in the SVG: a round length, bottom left, under the plot.
function scaleBar() {
  const L = D.scale_bar.length * s, x = m, y = cv.height - 12;
  g.strokeStyle = '#222'; g.lineWidth = 1.5; g.setLineDash([]);
  g.beginPath(); g.moveTo(x, y - 4); g.lineTo(x, y); g.lineTo(x + L, y); g.lineTo(x + L, y - 4); g.stroke();
  g.fillStyle = '#222'; g.font = '11px sans-serif'; g.textAlign = 'center';
  g.fillText(D.scale_bar.label, x + L / 2, y - 7);
}
function pose(q, colour, width) {
  g.strokeStyle = colour; g.lineWidth = width; path(q, false); g.stroke();
  g.fillStyle = colour;
  for (const j of q) { const p = P(j); g.beginPath(); g.arc(p[0], p[1], 3, 0, 2 * Math.PI); g.fill(); }
}
function draw(k) {
  g.clearRect(0, 0, cv.width, cv.height);
  g.lineJoin = 'round'; g.lineCap = 'round';
  for (const o of D.obstacles) {
    g.fillStyle = S.obstacle_fill; g.strokeStyle = S.obstacle_stroke; g.lineWidth = 1.5;
    if (o.kind === 'circle') {
      const c = P(o.points[0]); g.beginPath(); g.arc(c[0], c[1], o.radius * s, 0, 2 * Math.PI); g.fill(); g.stroke();
    } else if (o.kind === 'polygon') { path(o.points, true); g.fill(); g.stroke(); }
    else { g.lineWidth = 4; path(o.points, false); g.stroke(); }
  }
  const np = D.points[0].length;
  for (let i = 0; i < np; ++i) {
    const end = i === np - 1;
    g.strokeStyle = end ? S.end_point : S.points; g.lineWidth = end ? 2 : 1.2;
    g.setLineDash(end ? [] : [3, 2]);
    path(D.points.slice(0, k + 1).map(f => f[i]), false); g.stroke();
  }
  g.setLineDash([]);
  pose(D.joints[0], S.start, 3);
  pose(D.joints[k], S.arm, 3);
  const b = P(D.joints[0][0]); g.fillStyle = S.arm; g.beginPath(); g.arc(b[0], b[1], 6, 0, 2 * Math.PI); g.fill();
  for (const p of D.points[k]) {
    const q = P(p); g.fillStyle = '#fff'; g.beginPath(); g.arc(q[0], q[1], 2, 0, 2 * Math.PI); g.fill();
    if (areas.checked) {
      g.strokeStyle = S.intervals; g.lineWidth = 0.8; g.setLineDash([4, 3]);
      g.beginPath(); g.arc(q[0], q[1], D.radius * s, 0, 2 * Math.PI); g.stroke(); g.setLineDash([]);
    }
  }
  const G = P(D.goal); g.strokeStyle = S.goal; g.lineWidth = 2.5;
  g.beginPath(); g.moveTo(G[0] - 7, G[1] - 7); g.lineTo(G[0] + 7, G[1] + 7);
  g.moveTo(G[0] - 7, G[1] + 7); g.lineTo(G[0] + 7, G[1] - 7); g.stroke();
  label(D.points[0][np - 1], 'start', S.start);
  label(D.goal, 'goal', S.goal);
  scaleBar();
  const c = D.clearance[k];
  info.textContent = (T ? 't = ' + T[k].toFixed(3) + ' s / ' + T[N - 1].toFixed(3) + ' s'
                        : 'step ' + k + ' / ' + (N - 1)) + (c === null ? '' : ', clearance ' + c);
  // For tests and tools: the frame shown and its time (s; "" when untimed).
  document.body.dataset.frame = k;
  document.body.dataset.time = T ? T[k] : '';
}
// A timed trajectory (D.time, s) plays in real time, else a step every 40 ms.
const T = D.time;
let playing = true, k = 0, last = null, now = 0, hold = 0;
function frameAt(t) {  // the last frame at or before t
  let lo = 0, hi = N - 1;
  while (lo < hi) { const h = (lo + hi + 1) >> 1; if (T[h] <= t) lo = h; else hi = h - 1; }
  return lo;
}
// "#frame=K" in the address opens the plan paused at step K; "#t=SECONDS" at that time.
const start = location.hash.match(/frame=(\d+)/), at = location.hash.match(/^#t=([0-9.eE+-]+)$/);
if (start) k = Math.min(N - 1, +start[1]);
if (at && T) { now = Math.min(Math.max(+at[1], 0), T[N - 1]); k = frameAt(now); }
if (start || (at && T)) { playing = false; playBtn.textContent = 'Play'; slider.value = k; }
function tick(ms) {
  if (playing && T) {
    if (last !== null) {
      const dt = Math.min((ms - last) / 1000, 0.1);
      if (k === N - 1) { hold += dt; if (hold > 1) { hold = 0; now = 0; } }  // hold the end a second
      else now += dt;
      const j = frameAt(now);
      if (j !== k) { k = j; slider.value = k; draw(k); }
    }
    last = ms;
  } else if (playing && (last === null || ms - last > 40)) {
    last = ms; k = k + 1 >= N ? 0 : k + 1; slider.value = k; draw(k);
  }
  requestAnimationFrame(tick);
}
playBtn.onclick = () => {
  playing = !playing; last = null; playBtn.textContent = playing ? 'Pause' : 'Play';
  if (playing && T) now = T[k];
};
slider.oninput = () => { k = +slider.value; if (T) now = T[k]; playing = false; playBtn.textContent = 'Play'; draw(k); };
areas.onchange = () => draw(k);
draw(k); requestAnimationFrame(tick);
</script></body></html>
)";
  return h.str();
}

std::string plan_html_3d(const Scenario& scenario, const SpatialScene& scene, const PlanResult& result,
                         const TimedTrajectory* timed) {
  Viewer3dInput in;
  in.title = "varm plan: " + scenario.name;
  in.arms = &scenario.arms;
  in.model = &scene.model;
  in.shapes = &scene.shapes;
  // The straight joint-space pieces between waypoints (a shortened path has
  // few, long ones), subdivided so that no point moves more than 1 cm.
  constexpr double kSpacing = 0.01;
  constexpr size_t kMaxFrames = 20000;
  // A timed trajectory: its samples (at most kMaxFrames, evenly in time) at their times, in real time.
  const size_t samples = timed ? static_cast<size_t>(timed->t.size()) : 0;
  const size_t kept = std::min(samples, kMaxFrames);
  for (size_t d = 0; d < kept; ++d) {
    const Eigen::Index index = static_cast<Eigen::Index>(kept == samples ? d : d * (samples - 1) / (kept - 1));
    in.path.push_back(timed->q.col(index));
    in.times.push_back(timed->t[index]);
  }
  for (size_t w = 0; !timed && w < result.path.size(); ++w) {
    if (w > 0) {
      const Eigen::VectorXd& a = result.path[w - 1];
      const Eigen::VectorXd& b = result.path[w];
      const double bound = motion_bound(scenario.arms, scene.model, a, b);
      const int pieces = std::isfinite(bound) ? static_cast<int>(std::min(1000.0, std::ceil(bound / kSpacing))) : 1;
      for (int k = 1; k < pieces && in.path.size() < kMaxFrames; ++k)
        in.path.push_back(a + (b - a) * (static_cast<double>(k) / pieces));
    }
    in.path.push_back(result.path[w]);
  }
  in.goal = scenario.goal_point;
  in.status = to_string(result.status);
  return viewer3d_html(in);
}

}  // namespace varm::io
