#pragma once
// `varm simulate`'s result files: JSON summary, CSV trajectory, SVG picture
// like the paper's Fig. 4 (the `simulation:` block: io/read/simulation_io.hpp).

#include <string>

#include <nlohmann/json.hpp>

#include "varm/io/read/scenario.hpp"
#include "varm/simulation/simulation.hpp"
#include "varm/simulation/trajectory_following.hpp"

namespace varm::io {

/// JSON summary: status, reached, times, errors, peaks, final state, path lengths.
std::string simulation_json(const Scenario& scenario, const Simulation& simulation,
                            const SimulationResult& result);
/// CSV trajectory: t, q1..qm, qd1..qdm, tau1..taum, x and y of every point (the end-point last);
/// with a tracking report also q_ref1..q_refm (the reference at each sample) and tool_error (m).
std::string simulation_csv(const Simulation& simulation, const SimulationResult& result,
                           const TrackingReport* tracking = nullptr);
/// The "follow" object of `varm simulate`'s JSON: the tracking errors, the
/// peak torques against the effort limits (null: none), whether the
/// clearance held (from `result`), `file` as the scenario wrote it.
nlohmann::json tracking_json(const TrackingReport& tracking, const SimulationResult& result, const std::string& file);
/// SVG: the arm at regular intervals, traces of all points, goal, base, scale.
std::string simulation_svg(const Scenario& scenario, const Simulation& simulation,
                           const SimulationResult& result);

/// Path length of point i over the trajectory (metres).
/// `dim`: coordinates per point in the trajectory, 2 (planar) or 3 (spatial).
double path_length(const Trajectory& trajectory, int point, int dim = 2);

}  // namespace varm::io
