#pragma once
// Every planner varm offers, by name (OMPL's PlannerAllocator): the CLI's
// `varm plan --planner`, `varm bench-plan --planners` and Python's varm.plan
// all read this one table. Each takes the same problem (an arm in a world, a
// start, a Goal) and gives the same outcome type.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/model/virtual_arms.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm {

/// What is planned. Holds references: they must outlive the call.
struct PlanProblem {
  const VirtualArms& arms;
  const World& world;
  const Eigen::VectorXd& start;
  const Goal& goal;
};

/// The hybrid's own knobs that a scenario's `hybrid:` section sets: the
/// HybridOptions of the same names (defaults: HybridOptions{}'s). The rest
/// of HybridOptions stays at its defaults or is derived (validate).
struct HybridSettings {
  bool shorten = HybridOptions{}.shorten;
  int shortening_attempts = HybridOptions{}.shortening.max_attempts;  ///< planar worlds
  int spatial_shortening_attempts = HybridOptions{}.spatial_shortening_attempts;
  int goal_count = HybridOptions{}.goals.count;  ///< planar worlds (spatial: at most spatial_goal_count)
  int spatial_goal_count = HybridOptions{}.spatial_goal_count;
  int spatial_goal_seeds = HybridOptions{}.spatial_goal_seeds;
  int probe_steps = HybridOptions{}.probe_steps;
  int probe_iterations = static_cast<int>(HybridOptions{}.probe_iterations);

  template <class Visitor>
  void visit_fields(Visitor& v) {
    v("shorten", shorten);
    v("shortening_attempts", shortening_attempts);
    v("spatial_shortening_attempts", spatial_shortening_attempts);
    v("goal_count", goal_count);
    v("spatial_goal_count", spatial_goal_count);
    v("spatial_goal_seeds", spatial_goal_seeds);
    v("probe_steps", probe_steps);
    v("probe_iterations", probe_iterations);
  }
};

/// Throws InputError naming "hybrid.<name>" for a value out of range (the
/// ranges of validate(HybridOptions)).
void validate(const HybridSettings& settings);

/// `options` with the settings' values in their places.
void apply(const HybridSettings& settings, HybridOptions& options);

/// How: the local planner's options (for an entry with hybrid_defaults,
/// read over hybrid_local_defaults()), the time limit of the whole run (s,
/// > 0; beyond 1e9: none; the run's Deadline starts with it) and the seed of
/// the seeded phases.
struct PlanSettings {
  PlannerOptions local;
  double time_limit = 5.0;
  unsigned seed = 1;
  /// The global search of "hybrid" and "global" (the entries named after an
  /// algorithm use their own).
  GlobalAlgorithm global = GlobalAlgorithm::VarmRRTConnect;
  /// The hybrid's and the global entries' knobs (`hybrid:`; the goal
  /// configurations' count also serves "global" and the entries named after
  /// an algorithm).
  HybridSettings hybrid;
};

/// Every planner's outcome. True when the goal was reached and the final
/// path check passed (plan.status == Reached).
struct PlannerOutcome {
  PlanResult plan;                     ///< the path and its summary
  std::optional<HybridResult> hybrid;  ///< the hybrid's (or OMPL alone's) phases, when it ran
  std::string status;                  ///< the planner's own status (to_string of PlanStatus or HybridStatus)
  explicit operator bool() const { return plan.status == PlanStatus::Reached; }
};

struct PlannerEntry {
  std::string name;
  std::string description;
  /// The scenario's `planner:` section is read over hybrid_local_defaults()
  /// (the stall rule, the grown step, the posture level), not PlannerOptions{}.
  bool hybrid_defaults = false;
  PlannerOutcome (*run)(const PlanProblem& problem, const PlanSettings& settings) = nullptr;
};

/// local, null_space, hybrid, global (the global planner alone, PlanSettings::global), varm_rrt_connect (varm's
/// RRTConnect with its shortcutting), rrt_connect, rrt_connect_raw (without OMPL's simplifier), prm, kpiece1,
/// bitrrt, rrt (each alone, with the hybrid's goal configurations).
const std::vector<PlannerEntry>& planner_registry();
std::vector<std::string> planner_names();
/// The entry called `name`; InputError naming `field` (with the list and a
/// "did you mean") for another name.
const PlannerEntry& find_planner(const std::string& name, const std::string& field);

}  // namespace varm
