#pragma once
// The files of `varm plan --trajectory OUT.csv|OUT.json`: a timed trajectory
// (trajectory/time_parameterization.hpp) sampled at its rate. The layout is a
// contract (docs/FORMAT.md, "Trajectory files"): `varm simulate` follows these
// files (simulation: {follow: FILE}).
//
// CSV: a header `t,q1..qm,qd1..qdm,qdd1..qddm`, then one row per sample.
// JSON: {"rate", "duration", "method", "max_deviation", "max_velocity_scaling_factor",
//        "max_acceleration_scaling_factor", "joints", "limits": {"velocity",
//        "acceleration", "jerk" (null: none)}, "deviation", "waypoints", "samples",
//        "waypoint_times", "t", "q", "qd", "qdd"} with q, qd, qdd one row [m
//        numbers] per sample.
// Every number is written in its shortest form that reads back as the same double.

#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "varm/trajectory/time_parameterization.hpp"

namespace varm::io {

/// What a trajectory file says beside the samples.
struct TrajectoryHeader {
  TimingOptions options;               ///< rate, method, max_deviation, scaling factors as used
  TimingLimits limits;                 ///< unscaled (a sample keeps |qd| <= velocity * velocity_scaling, ...)
  std::vector<std::string> joints;     ///< the joints' names (URDF names, or joint1..jointm)
};

/// The CSV, a row at a time.
void write_trajectory_csv(std::ostream& out, const TimedTrajectory& trajectory);
/// The JSON, streamed (no DOM of the samples).
void write_trajectory_json(std::ostream& out, const TrajectoryHeader& header, const TimingResult& result);
/// "csv" or "json" by the name's extension (case-insensitive); "" for any other.
std::string trajectory_format(const std::string& path);
/// The short summary the plan JSON holds under "trajectory": status ("ok",
/// "too_long"), duration, samples, rate, method, waypoints, max_deviation (the
/// option), deviation (TimingResult::max_deviation: the largest distance of a
/// blend's nearest point from its waypoint), blends_shrunk and blends_removed
/// (the blends the path check made smaller, or removed).
nlohmann::json trajectory_summary_json(const TrajectoryHeader& header, const TimingResult& result);

}  // namespace varm::io
