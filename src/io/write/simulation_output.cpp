#include "varm/io/write/simulation_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/error.hpp"
#include "varm/io/read/options_io.hpp"
#include "varm/io/write/svg.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {
namespace {

std::string fmt(double v) {
  return detail::printf_number("%.9g", v);
}

// The pair that set the least sampled clearance: 1-based link and obstacle or
// other link; null when there was nothing to collide with.
nlohmann::json nearest_json(const Clearance& c) {
  if (c.link < 0 || !std::isfinite(c.distance)) return nullptr;
  nlohmann::json j = {{"link", c.link + 1}};
  if (c.obstacle >= 0) j["obstacle"] = c.obstacle + 1;
  if (c.other_link >= 0) j["other_link"] = c.other_link + 1;
  return j;
}

nlohmann::json array(const Eigen::Ref<const Eigen::VectorXd>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(detail::finite_or_null(v[i]));
  return a;
}

}  // namespace

// Coordinates per point in a trajectory: 2 (planar) or 3.
static int trajectory_dim(const Simulation& simulation) { return simulation.controller().point_dim(); }

double path_length(const Trajectory& tr, int point, int d) {
  double len = 0;
  for (int s = 1; s < tr.samples; ++s)
    len += (tr.points.block(d * point, s, d, 1) - tr.points.block(d * point, s - 1, d, 1)).norm();
  return len;
}

std::string simulation_json(const Scenario& scenario, const Simulation& simulation,
                            const SimulationResult& r) {
  using nlohmann::json;
  const SimulationOptions& o = simulation.options();
  const Trajectory& tr = r.trajectory;
  const int n = simulation.arms().num_points();
  json out;
  out["scenario"] = scenario.name;
  out["status"] = to_string(r.status);
  out["reached"] = r.reached;
  out["time"] = detail::finite_or_null(r.time);
  out["time_to_goal"] = r.time_to_goal >= 0 ? detail::finite_or_null(r.time_to_goal) : json();
  out["start_error"] = detail::finite_or_null(r.start_error);
  out["end_error"] = detail::finite_or_null(r.end_error);
  out["peak_joint_speed"] = detail::finite_or_null(r.peak_speed);
  out["peak_torque"] = detail::finite_or_null(r.peak_torque);
  out["periods"] = r.periods;
  out["samples"] = tr.samples;
  out["singular_periods"] = r.singular_periods;
  out["energy_error"] = detail::finite_or_null(r.energy_error);
  out["max_joint_motion"] = detail::finite_or_null(r.max_joint_motion);
  out["min_clearance"] = detail::finite_or_null(r.min_clearance);
  out["min_clearance_between"] = nearest_json(r.nearest);
  out["avoid_obstacles"] = simulation.avoids_obstacles();
  json warnings = json::array();
  for (const std::string& w : r.warnings) warnings.push_back(w);
  out["warnings"] = warnings;
  out["start"] = array(scenario.start);
  const int d = trajectory_dim(simulation);
  out["goal"] = d == 3 ? array(scenario.goal_point) : array(scenario.goal);
  out["final_q"] = array(r.final_q);
  json points = json::array(), lengths = json::array();
  for (int i = 0; i < n; ++i) {
    points.push_back(array(Eigen::VectorXd(tr.points.block(d * i, tr.samples - 1, d, 1))));
    lengths.push_back(detail::finite_or_null(path_length(tr, i, d)));
  }
  out["final_points"] = points;
  out["path_lengths"] = lengths;
  json rules = json::array();
  for (const PointRule& rule : simulation.controller().rules()) rules.push_back(to_string(rule.rule));
  out["rules"] = rules;
  out["options"] = fields_json(o);
  out["options"]["gravity"] = array(o.gravity);
  return out.dump(2) + "\n";
}

nlohmann::json tracking_json(const TrackingReport& t, const SimulationResult& r, const std::string& file) {
  using nlohmann::json;
  json out;
  out["file"] = file;
  out["followed"] = r.status == SimulationStatus::Followed;
  out["duration"] = detail::finite_or_null(t.duration);
  out["settle_time"] = detail::finite_or_null(t.settle_time);
  out["tracking_tolerance"] = detail::finite_or_null(t.tolerance);
  out["feed_forward"] = t.feed_forward;
  out["gravity_compensation"] = t.feed_forward ? json(t.gravity_at_measured ? "measured" : "reference") : json();
  out["max_tool_error"] = detail::finite_or_null(t.max_tool_error);
  out["max_tool_error_time"] = detail::finite_or_null(t.max_tool_error_time);
  out["final_tool_error"] = detail::finite_or_null(t.final_tool_error);
  out["max_joint_error"] = detail::finite_or_null(t.max_joint_error);
  out["max_joint_error_joint"] = t.max_joint_error_joint >= 0 ? json(t.max_joint_error_joint + 1) : json();
  out["max_joint_error_time"] = detail::finite_or_null(t.max_joint_error_time);
  out["peak_torques"] = array(t.peak_torque);
  out["effort_limits"] = array(t.effort);  // null where there is none
  json exceeded = json::array();
  for (int j : t.effort_exceeded) exceeded.push_back(j + 1);
  out["effort_exceeded_joints"] = exceeded;
  out["gravity_margin"] = detail::finite_or_null(t.gravity_margin);
  out["gravity_margin_time"] = std::isfinite(t.gravity_margin) ? json(t.gravity_margin_time) : json();
  out["clearance_held"] = r.status != SimulationStatus::Collision && !(r.min_clearance <= 0);
  return out;
}

std::string simulation_csv(const Simulation& simulation, const SimulationResult& r, const TrackingReport* tracking) {
  const int m = simulation.chain().dof(), n = simulation.arms().num_points();
  const Trajectory& tr = r.trajectory;
  std::string out = "t";
  for (const char* name : {"q", "qd", "tau"})
    for (int j = 1; j <= m; ++j) out += std::string(",") + name + std::to_string(j);
  for (int i = 1; i <= n; ++i) {
    const std::string p = i == n ? "end" : "p" + std::to_string(i);
    out += "," + p + "_x," + p + "_y" + (trajectory_dim(simulation) == 3 ? "," + p + "_z" : "");
  }
  if (tracking) {
    for (int j = 1; j <= m; ++j) out += ",q_ref" + std::to_string(j);
    out += ",tool_error";
  }
  out += "\n";
  for (int s = 0; s < tr.samples; ++s) {
    out += fmt(tr.t[s]);
    for (const Eigen::MatrixXd* mat : {&tr.q, &tr.qd, &tr.tau, &tr.points})
      for (Eigen::Index j = 0; j < mat->rows(); ++j) out += "," + fmt((*mat)(j, s));
    if (tracking) {
      for (int j = 0; j < m; ++j) out += "," + fmt(tracking->q_ref(j, s));
      out += "," + fmt(tracking->tool_error[s]);
    }
    out += "\n";
  }
  return out;
}

std::string simulation_svg(const Scenario& scenario, const Simulation& simulation,
                           const SimulationResult& r) {
  const VirtualArms& arms = simulation.arms();
  const int m = arms.dof(), n = arms.num_points();
  const Trajectory& tr = r.trajectory;
  const int d = trajectory_dim(simulation);  // spatial arms: drawn from above (x, y)
  KinematicsData kin(arms);
  // Poses to draw: about a dozen at regular times, and the last one.
  std::vector<int> poses;
  const int count = 12;
  const int stride = std::max(1, (tr.samples - 1) / count);
  for (int s = 0; s < tr.samples; s += stride) poses.push_back(s);
  if (poses.back() != tr.samples - 1) poses.push_back(tr.samples - 1);

  auto joints_at = [&](int s) {
    compute_positions(arms, tr.q.col(s), kin);
    std::vector<Eigen::Vector2d> pts;
    for (int k = 0; k <= m; ++k) pts.push_back(kin.joint_positions.col(k).head<2>());
    return pts;
  };
  static const Obstacles kNone;
  const Obstacles& obstacles = simulation.obstacles() ? simulation.obstacles()->obstacles : kNone;
  Eigen::AlignedBox2d box = obstacles.bounds();
  const Eigen::Vector2d base = arms.chain().base().translation().head<2>();
  box.extend(base);
  box.extend(scenario.goal);
  for (int s : poses)
    for (const auto& p : joints_at(s)) box.extend(p);
  for (int s = 0; s < tr.samples; ++s)
    for (int i = 0; i < n; ++i) box.extend(Eigen::Vector2d(tr.points.block<2, 1>(d * i, s)));
  box.extend(box.min() - Eigen::Vector2d(0.05, 0.05));
  box.extend(box.max() + Eigen::Vector2d(0.05, 0.05));

  // 56 px margins: the title and the legend each get a line above the picture.
  SvgCanvas svg(box, 720, 56);
  for (const Obstacle& ob : obstacles.all()) {
    switch (ob.kind) {
      case ObstacleKind::Circle: svg.circle(ob.points[0], ob.radius, "#9aa0a6", "#3c4043", 1.5); break;
      case ObstacleKind::Polygon: svg.polygon({ob.points.begin(), ob.points.end()}, "#9aa0a6", "#3c4043"); break;
      default: svg.polyline({ob.points.begin(), ob.points.end()}, "#3c4043", 4); break;
    }
  }
  // The arm at regular intervals, light to dark.
  for (size_t k = 0; k < poses.size(); ++k) {
    const bool ends = k == 0 || k + 1 == poses.size();
    const double shade = poses.size() > 1 ? static_cast<double>(k) / static_cast<double>(poses.size() - 1) : 1.0;
    const std::vector<Eigen::Vector2d> pts = joints_at(poses[k]);
    svg.polyline(pts, ends ? "#222" : "#777", ends ? 2.5 : 1.2, ends ? 1.0 : 0.35 + 0.4 * shade);
    for (size_t j = 0; j + 1 < pts.size(); ++j) svg.dot(pts[j], ends ? 3.0 : 2.0, "#444", ends ? 1.0 : 0.6);
  }
  // Traces: virtual points thin blue, the end-point thick red.
  for (int i = 0; i < n; ++i) {
    std::vector<Eigen::Vector2d> trace;
    for (int s = 0; s < tr.samples; ++s) trace.emplace_back(tr.points.block<2, 1>(d * i, s));
    const bool end = i == n - 1;
    svg.polyline(trace, end ? "#c0392b" : "#2e6fd8", end ? 2.2 : 1.4, end ? 1.0 : 0.85);
    svg.dot(trace.back(), end ? 3.5 : 2.5, end ? "#c0392b" : "#2e6fd8");
  }
  // Base (a hatched ground mark) and goal.
  const double u = 0.03 * std::max(box.sizes().x(), box.sizes().y());
  svg.polygon({base, base + Eigen::Vector2d(-u, -u), base + Eigen::Vector2d(u, -u)}, "#999", "#222");
  svg.cross(scenario.goal, 12, "#0a7d2c");
  svg.circle(scenario.goal, simulation.options().tolerance, "none", "#0a7d2c", 1.0);
  svg.text(scenario.goal + Eigen::Vector2d(0.02, 0.02), "goal", 12, "start", "#0a7d2c");
  svg.text(base + Eigen::Vector2d(1.4 * u, -u), "base (joint 1)", 11);
  // The start and end arms, labelled at their tips.
  const Eigen::Vector2d tip0 = tr.points.block<2, 1>(d * (n - 1), 0);
  const Eigen::Vector2d tip1 = tr.points.block<2, 1>(d * (n - 1), tr.samples - 1);
  // A label toward the middle of the picture, so that it stays inside.
  auto label = [&](const Eigen::Vector2d& at, const std::string& text) {
    const bool right = svg.to_px(at).x() > 0.5 * svg.width();
    const double dx = 1.5 * u / 3;
    svg.text(at + Eigen::Vector2d(right ? -dx : dx, -dx), text, 11, right ? "end" : "start", "#222");
  };
  label(tip0, "start (t = 0)");
  label(tip1, "end (t = " + format_quantity(r.time, "s") + ")");
  if (r.status == SimulationStatus::Collision && r.nearest.link >= 0) {
    svg.circle(r.nearest.on_link, 0.02, "none", "#d93025", 2.0);
    svg.text(r.nearest.on_link + Eigen::Vector2d(0.03, 0.0), "collision", 11, "start", "#d93025");
  }
  svg.scale_bar();
  // Title (the name shortened so that it fits its line) and, on the next line, the legend.
  std::string name = scenario.name;
  if (name.size() > 40) name = name.substr(0, 39) + "...";
  std::string caption = name + (d == 3 ? " (top view)" : "") + ": " + to_string(r.status) + ", t = " + format_quantity(r.time, "s") +
                        ", end-point error " + format_length(r.end_error);
  if (std::isfinite(r.min_clearance)) caption += ", min clearance " + format_length(r.min_clearance);
  svg.text_px(56, 20, caption, 13);
  const std::string legend =
      "red: end-point; blue: the " + std::to_string(n - 1) + " virtual points (n = " + std::to_string(n) +
      " points in all); grey: the arm at regular times (dark: start and end)";
  svg.text_px(56, 38, legend, 10.5, "start", "#555");
  return svg.str();
}

}  // namespace varm::io
