#pragma once
// A timed trajectory from a file (`simulation.follow`), in the two formats of
// `varm plan --trajectory`: CSV with the header t,q1..qm,qd1..qdm,qdd1..qddm
// and one row per sample, or JSON, an object with "t": [...] and "q", "qd",
// "qdd": one list of m numbers per sample (other keys, such as "duration",
// "rate" and "waypoint_times", are not read).

#include <string>

#include "varm/trajectory/time_parameterization.hpp"

namespace varm::io {

/// Reads `path` (.csv or .json, by its extension, any case) for an arm of
/// `joints` joints: t finite, from 0, strictly increasing; q, qd, qdd finite,
/// `joints` values per sample. Throws InputError naming `field` (e.g.
/// "simulation.follow (line 7)") with the file and what was expected and
/// found (the CSV line or the sample, from 1, and the column): a missing, unreadable or
/// oversized file (kMaxTrajectoryFileBytes), another extension, a bad header,
/// a number that is not one, a joint count other than `joints`.
/// duration is the last t; waypoint_times is left empty.
TimedTrajectory read_trajectory_file(const std::string& path, int joints, const std::string& field);

}  // namespace varm::io
