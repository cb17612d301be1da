#include "varm/io/write/bench_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/error.hpp"
#include "varm/io/write/svg.hpp"

namespace varm::io {
namespace {

using nlohmann::json;
// A table cell: "-" for a value that is not finite.
std::string fmt(const char* f, double v) {
  return std::isfinite(v) ? detail::printf_number(f, v) : "-";
}

// Planners and families in order of first appearance.
std::vector<std::string> ordered(const std::vector<BenchRecord>& records, std::string BenchRecord::*field) {
  std::vector<std::string> out;
  for (const BenchRecord& r : records)
    if (std::find(out.begin(), out.end(), r.*field) == out.end()) out.push_back(r.*field);
  return out;
}

}  // namespace

double BenchRecord::bound_ratio() const {
  return bound > 0 ? end_length / bound : std::numeric_limits<double>::quiet_NaN();
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(std::floor(pos));
  const size_t j = std::min(v.size() - 1, i + 1);
  return v[i] + (v[j] - v[i]) * (pos - static_cast<double>(i));
}

std::string bench_record_json(const BenchRecord& r) {
  const json j = {
      {"scene", r.scene},
      {"family", r.family},
      {"planner", r.planner},
      {"status", r.status},
      {"links", r.links},
      {"obstacles", r.obstacles},
      {"success", r.success},
      {"check_passed", r.check_passed},
      {"time_ms", detail::finite_or_null(r.time_ms)},
      {"goal_ms", detail::finite_or_null(r.goal_ms)},
      {"time_without_goals_ms", detail::finite_or_null(r.time_without_goals_ms())},
      {"time_limit_ms", detail::finite_or_null(r.time_limit_ms)},
      {"late", r.late()},
      {"joint_length", r.success ? detail::finite_or_null(r.joint_length) : json(nullptr)},
      {"end_length", r.success ? detail::finite_or_null(r.end_length) : json(nullptr)},
      {"min_clearance", r.success ? detail::finite_or_null(r.min_clearance) : json(nullptr)},
      {"bound_m", detail::finite_or_null(r.bound)},
      {"bound_ratio", r.success ? detail::finite_or_null(r.bound_ratio()) : json(nullptr)}};
  return j.dump() + "\n";
}

std::string bench_table(const std::vector<BenchRecord>& records) {
  std::ostringstream out;
  out << "| planner | family | runs | success % | median time ms | p90 time ms | median time without goal"
         " configurations ms | median joint length rad | median end-point length m | median end-point / bound"
         " | median min clearance mm | rejected by check | ended after the time limit |\n"
      << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
  std::vector<std::string> families = ordered(records, &BenchRecord::family);
  families.push_back("all");
  for (const std::string& planner : ordered(records, &BenchRecord::planner))
    for (const std::string& family : families) {
      std::vector<double> time, bare, joint, end, ratio, clear;
      int runs = 0, solved = 0, rejected = 0, late = 0;
      for (const BenchRecord& r : records) {
        if (r.planner != planner || (family != "all" && r.family != family)) continue;
        ++runs;
        time.push_back(r.time_ms);
        bare.push_back(r.time_without_goals_ms());
        if (r.success && !r.check_passed) ++rejected;
        late += r.late();
        if (!r.success) continue;
        ++solved;
        joint.push_back(r.joint_length);
        end.push_back(r.end_length);
        if (std::isfinite(r.bound_ratio())) ratio.push_back(r.bound_ratio());
        clear.push_back(1000 * r.min_clearance);
      }
      if (runs == 0) continue;
      out << "| " << planner << " | " << family << " | " << runs << " | " << fmt("%.0f", 100.0 * solved / runs)
          << " | " << fmt("%.2f", quantile(time, 0.5)) << " | " << fmt("%.2f", quantile(time, 0.9)) << " | "
          << fmt("%.2f", quantile(bare, 0.5)) << " | " << fmt("%.2f", quantile(joint, 0.5)) << " | "
          << fmt("%.2f", quantile(end, 0.5)) << " | " << fmt("%.3f", quantile(ratio, 0.5)) << " | "
          << fmt("%.1f", quantile(clear, 0.5)) << " | " << rejected << " | " << late << " |\n";
    }
  return out.str();
}

std::string bench_svg(const std::vector<BenchRecord>& records, double time_limit_ms) {
  // World: x = log10(time in ms), y = share solved scaled to `height` world units.
  double tmin = std::numeric_limits<double>::infinity();
  for (const BenchRecord& r : records)
    if (r.success && r.time_ms > 0) tmin = std::min(tmin, r.time_ms);
  if (!std::isfinite(tmin)) tmin = 0.01;
  const double x0 = std::floor(std::log10(tmin)), x1 = std::ceil(std::log10(std::max(time_limit_ms, 10 * tmin)));
  const double height = 0.6 * (x1 - x0);
  Eigen::AlignedBox2d world(Eigen::Vector2d(x0, 0), Eigen::Vector2d(x1, height));
  // One curve per planner; the legend stands in its own column right of the
  // plot, so that it never hides a curve.
  const char* colours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2"};
  struct Curve {
    std::vector<Eigen::Vector2d> line;
    LegendKey key;
  };
  std::vector<Curve> curves;
  for (const std::string& planner : ordered(records, &BenchRecord::planner)) {
    std::vector<double> times;
    int runs = 0;
    for (const BenchRecord& r : records) {
      if (r.planner != planner) continue;
      ++runs;
      if (r.success) times.push_back(std::max(r.time_ms, std::pow(10.0, x0)));
    }
    std::sort(times.begin(), times.end());
    Curve c;
    c.line = {{x0, 0}};
    for (size_t k = 0; k < times.size(); ++k) {
      const double x = std::log10(times[k]);
      c.line.emplace_back(x, c.line.back().y());
      c.line.emplace_back(x, height * static_cast<double>(k + 1) / runs);
    }
    c.line.emplace_back(x1, c.line.back().y());
    const std::string colour = colours[curves.size() % 7];
    c.key = {LegendKey::Mark::Line, colour,
             planner + " (" + fmt("%.0f", runs ? 100.0 * times.size() / runs : 0.0) + "%)", "", 2};
    curves.push_back(std::move(c));
  }
  std::vector<LegendKey> keys;
  for (const Curve& c : curves) keys.push_back(c.key);
  const double legend_w = keys.empty() ? 0.0 : width_of_column(keys);
  const double margin = 60, left = 30;  // left: room for the y axis title
  SvgCanvas svg(world, 720 + legend_w, margin, 0, legend_w + 20 + left);
  const Eigen::AlignedBox2d area = svg.plot_area_px();
  // The canvas maps the world from x = margin; shift everything right by `left`.
  svg.raw("<g transform=\"translate(" + fmt("%.1f", left) + ",0)\">");
  // Axes and grid.
  for (double e = x0; e <= x1 + 1e-9; e += 1) {
    svg.line({e, 0}, {e, height}, "#ddd", 1);
    svg.text({e, -0.06 * height}, format_quantity(std::pow(10.0, e), "ms"), 11, "middle");
  }
  for (int p = 0; p <= 100; p += 25) {
    svg.line({x0, height * p / 100}, {x1, height * p / 100}, "#ddd", 1);
    svg.text({x0 - 0.03 * (x1 - x0), height * p / 100}, std::to_string(p) + "%", 11, "end");
  }
  svg.line({x0, 0}, {x1, 0}, "#444", 1.5);
  svg.line({x0, 0}, {x0, height}, "#444", 1.5);
  svg.raw("<g class=\"curves\">");
  for (const Curve& c : curves) svg.polyline(c.line, c.key.colour, 2);
  svg.raw("</g>");
  svg.raw("</g>");
  // Axis titles.
  const double cx = left + (area.min().x() + area.max().x()) / 2, cy = (area.min().y() + area.max().y()) / 2;
  svg.text_px(cx, svg.height() - 12, "planning time (log scale)", 12, "middle");
  svg.raw("<text x=\"18\" y=\"" + fmt("%.1f", cy) + "\" font-size=\"12.00\" font-family=\"sans-serif\" "
          "text-anchor=\"middle\" fill=\"#222\" transform=\"rotate(-90 18 " + fmt("%.1f", cy) +
          ")\">runs solved within the time</text>");
  svg.text_px(cx, 24, "Share of runs solved within the time (per planner)", 14, "middle");
  if (!keys.empty()) draw_legend_column(svg, keys, left + area.max().x() + 20, area.min().y());
  return svg.str();
}

}  // namespace varm::io
