#pragma once
// `varm simulate`: the `simulation:` block of a scenario (its result files:
// io/write/simulation_output.hpp). Keys and defaults: docs/SIMULATION.md.

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "varm/dynamics/pd_control.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/simulation/simulation.hpp"
#include "varm/simulation/trajectory_following.hpp"

namespace varm::io {

struct Scenario;

/// `simulation:` as a scenario holds it (read when the scenario is loaded):
/// every key read and range-checked; read_simulation builds the Simulation.
struct SimulationSection {
  bool present = false;        ///< the block is there (and not null)
  SimulationOptions options;
  PdGains gains;               ///< `gains:` (default k 20 N m/rad, b 2 N m s/rad on every joint)
  /// `gains.k` / `gains.b` written (`varm react` derives the others from the
  /// arm's inertia: dynamics/inertia_gains.hpp).
  bool k_written = false, b_written = false;
  std::vector<PointRule> rules;  ///< one per point, the end-point's last
  SolverOptions solver;
  std::optional<bool> avoid_obstacles;  ///< `avoid_obstacles:` when set
  FieldPlace avoid_obstacles_place;
  /// virtual_points, rules and end_point as set, in that order, and where (refused among avoided obstacles).
  std::vector<std::pair<std::string, FieldPlace>> rule_keys;
  /// `follow:` (io/read/trajectory_file.hpp), read when the scenario is loaded;
  /// null when absent. `varm simulate` then follows it (trajectory_following.hpp).
  std::shared_ptr<const TimedTrajectory> follow;
  std::string follow_path;     ///< `follow:` resolved against the scenario's directory
  std::string follow_written;  ///< `follow:` as written
  FieldPlace follow_place;
  /// `settle_time`, `tracking_tolerance`, `feed_forward` (only with `follow`);
  /// the effort limits are the arm's (read_following).
  FollowOptions follow_options;
};

/// `simulation:` (undefined or null: all defaults) of an arm with `dim` (2 or 3)
/// coordinates per point; `follow:` resolves against `source_dir` (source_directory).
/// Throws InputError naming "simulation.<key>" and the line.
SimulationSection read_simulation_section(const Field& simulation, const VirtualArms& arms, int dim,
                                          const std::string& source_dir = "");

/// The simulation of a scenario: its arms, goal, obstacles and `simulation:`
/// block. Throws InputError for an arm without mass, a start in collision, and
/// the rules or avoid_obstacles that the scenario's obstacles exclude.
Simulation read_simulation(const Scenario& scenario);

/// With `simulation.follow`: read_simulation and the trajectory, the options
/// and the arm's effort limits (a URDF's <limit effort>; none on a planar
/// arm). Throws InputError naming "simulation.<key>" (what TrajectoryFollowing
/// refuses, e.g. too many control periods), as read_simulation. Without
/// `follow`: an InputError naming "simulation.follow" (the caller asks first).
TrajectoryFollowing read_following(const Scenario& scenario);

}  // namespace varm::io
