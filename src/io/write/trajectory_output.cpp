#include "varm/io/write/trajectory_output.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

#include "numbers.hpp"
#include "varm/io/read/trajectory_io.hpp"

namespace varm::io {
namespace {

using nlohmann::json;

// The shortest text that reads back as the same double ("null" in JSON,
// "nan" in CSV when not finite: a timing never gives one).
void tr_number(std::ostream& out, double v, bool json_text) {
  if (!std::isfinite(v)) {
    out << (json_text ? "null" : "nan");
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  out.write(buf, res.ptr - buf);
  // JSON: ".0" on whole numbers, as the plan's JSON writes them (a double reads back as a double).
  if (json_text && std::find_if(buf, res.ptr, [](char c) { return c == '.' || c == 'e'; }) == res.ptr) out << ".0";
}

void tr_list(std::ostream& out, const Eigen::VectorXd& v) {
  out << "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i) out << ", ";
    tr_number(out, v[i], true);
  }
  out << "]";
}

// A joints x samples matrix as one row per sample, a line each.
void tr_rows(std::ostream& out, const Eigen::MatrixXd& m) {
  out << "[";
  for (Eigen::Index s = 0; s < m.cols(); ++s) {
    out << (s ? ",\n  [" : "\n  [");
    for (Eigen::Index k = 0; k < m.rows(); ++k) {
      if (k) out << ", ";
      tr_number(out, m(k, s), true);
    }
    out << "]";
  }
  out << (m.cols() ? "\n ]" : "]");
}

json tr_vector_json(const Eigen::VectorXd& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(detail::finite_or_null(v[i]));
  return a;
}

}  // namespace

void write_trajectory_csv(std::ostream& out, const TimedTrajectory& tr) {
  const Eigen::Index m = tr.q.rows();
  out << "t";
  for (const char* name : {"q", "qd", "qdd"})
    for (Eigen::Index k = 1; k <= m; ++k) out << "," << name << k;
  out << "\n";
  for (Eigen::Index s = 0; s < tr.t.size(); ++s) {
    tr_number(out, tr.t[s], false);
    for (const Eigen::MatrixXd* x : {&tr.q, &tr.qd, &tr.qdd})
      for (Eigen::Index k = 0; k < m; ++k) {
        out << ",";
        tr_number(out, (*x)(k, s), false);
      }
    out << "\n";
  }
}

void write_trajectory_json(std::ostream& out, const TrajectoryHeader& h, const TimingResult& r) {
  const TimedTrajectory& tr = r.trajectory;
  const json limits = {{"velocity", tr_vector_json(h.limits.velocity)},
                       {"acceleration", tr_vector_json(h.limits.acceleration)},
                       {"jerk", h.limits.jerk.size() ? tr_vector_json(h.limits.jerk) : json(nullptr)}};
  // The layout of json::dump(1) for the header; the samples a row per line.
  out << "{\n \"rate\": ";
  tr_number(out, h.options.rate, true);
  out << ",\n \"duration\": ";
  tr_number(out, tr.duration, true);
  out << ",\n \"method\": " << json(timing_method_name(h.options.method)).dump();
  out << ",\n \"max_deviation\": ";
  tr_number(out, h.options.max_deviation, true);
  out << ",\n \"max_velocity_scaling_factor\": ";
  tr_number(out, h.options.velocity_scaling, true);
  out << ",\n \"max_acceleration_scaling_factor\": ";
  tr_number(out, h.options.acceleration_scaling, true);
  out << ",\n \"joints\": " << json(h.joints).dump();
  out << ",\n \"limits\": " << limits.dump();
  out << ",\n \"deviation\": ";
  tr_number(out, r.max_deviation, true);
  out << ",\n \"waypoints\": " << r.waypoints;
  out << ",\n \"samples\": " << tr.t.size();
  out << ",\n \"waypoint_times\": ";
  tr_list(out, Eigen::Map<const Eigen::VectorXd>(tr.waypoint_times.data(),
                                                 static_cast<Eigen::Index>(tr.waypoint_times.size())));
  out << ",\n \"t\": ";
  tr_list(out, tr.t);
  out << ",\n \"q\": ";
  tr_rows(out, tr.q);
  out << ",\n \"qd\": ";
  tr_rows(out, tr.qd);
  out << ",\n \"qdd\": ";
  tr_rows(out, tr.qdd);
  out << "\n}\n";
}

std::string trajectory_format(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == "csv" || ext == "json" ? ext : "";
}

nlohmann::json trajectory_summary_json(const TrajectoryHeader& h, const TimingResult& r) {
  return {{"status", to_string(r.status)},
          {"duration", detail::finite_or_null(r.trajectory.duration)},
          {"samples", r.trajectory.t.size()},
          {"rate", detail::finite_or_null(h.options.rate)},
          {"method", timing_method_name(h.options.method)},
          {"waypoints", r.waypoints},
          {"max_deviation", detail::finite_or_null(h.options.max_deviation)},
          {"deviation", detail::finite_or_null(r.max_deviation)},
          {"blends_shrunk", r.blends_shrunk},
          {"blends_removed", r.blends_removed}};
}

}  // namespace varm::io
