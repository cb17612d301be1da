#include "varm/planning/planner_registry.hpp"

#include <algorithm>

#include "varm/error.hpp"
#include "varm/planning/null_space_planner.hpp"

namespace varm {

namespace {

// The run's deadline: the settings' time limit from now.
Deadline run_deadline(const PlanSettings& s) { return Deadline::in(s.time_limit); }

PlannerOutcome local_outcome(PlanResult r) {
  PlannerOutcome out;
  out.status = to_string(r.status);
  out.plan = std::move(r);
  return out;
}

PlannerOutcome run_local(const PlanProblem& p, const PlanSettings& s) {
  return local_outcome(plan(p.arms, p.world, p.start, p.goal, s.local, run_deadline(s)));
}

PlannerOutcome run_null_space(const PlanProblem& p, const PlanSettings& s) {
  return local_outcome(
      plan_null_space(p.arms, p.world, p.start, p.goal, null_space_options(s.local), run_deadline(s)));
}

PlannerOutcome hybrid_outcome(const PlanProblem& p, const PlanSettings& s, bool local_first, GlobalAlgorithm a,
                              bool simplify = true) {
  HybridOptions h;
  apply(s.hybrid, h);
  h.local = s.local;
  h.seed = s.seed;
  h.local_first = local_first;
  h.global.algorithm = a;
  h.global.simplify = simplify;
  PlannerOutcome out;
  out.hybrid = plan_hybrid(p.arms, p.world, p.start, p.goal, h, run_deadline(s));
  out.plan = out.hybrid->plan;
  out.status = to_string(out.hybrid->status);
  return out;
}

PlannerOutcome run_hybrid(const PlanProblem& p, const PlanSettings& s) { return hybrid_outcome(p, s, true, s.global); }
PlannerOutcome run_global(const PlanProblem& p, const PlanSettings& s) { return hybrid_outcome(p, s, false, s.global); }

template <GlobalAlgorithm A>
PlannerOutcome run_alone(const PlanProblem& p, const PlanSettings& s) {
  return hybrid_outcome(p, s, false, A);
}

PlannerOutcome run_rrt_connect_raw(const PlanProblem& p, const PlanSettings& s) {
  return hybrid_outcome(p, s, false, GlobalAlgorithm::RRTConnect, false);
}

}  // namespace

void validate(const HybridSettings& s) {
  require_in_range(s.shortening_attempts, 0, 1000000, "hybrid", "shortening_attempts");
  require_in_range(s.spatial_shortening_attempts, 0, 1000000, "hybrid", "spatial_shortening_attempts");
  require_in_range(s.goal_count, 1, 1000, "hybrid", "goal_count");
  require_in_range(s.spatial_goal_count, 0, 1000, "hybrid", "spatial_goal_count");
  require_in_range(s.spatial_goal_seeds, 1, 100000, "hybrid", "spatial_goal_seeds");
  require_in_range(s.probe_steps, 0, 1000000, "hybrid", "probe_steps");
  require_in_range(s.probe_iterations, 1, 100000000, "hybrid", "probe_iterations");
}

void apply(const HybridSettings& s, HybridOptions& o) {
  o.shorten = s.shorten;
  o.shortening.max_attempts = s.shortening_attempts;
  o.spatial_shortening_attempts = s.spatial_shortening_attempts;
  o.goals.count = s.goal_count;
  o.spatial_goal_count = s.spatial_goal_count;
  o.spatial_goal_seeds = s.spatial_goal_seeds;
  o.probe_steps = s.probe_steps;
  o.probe_iterations = s.probe_iterations;
}

const std::vector<PlannerEntry>& planner_registry() {
  static const std::vector<PlannerEntry> entries = {
      {"local", "the virtual-arm planner, Steps 1-5 (the paper's)", false, &run_local},
      {"null_space", "the null-space method (Maciejewski and Klein), a baseline", false, &run_null_space},
      {"hybrid", "Steps 1-5 first, then goal configurations and a global search (--global-planner); shortened", true,
       &run_hybrid},
      {"global", "the global planner alone (the algorithm of --global-planner) with the hybrid's goal configurations",
       false, &run_global},
      {"varm_rrt_connect", "varm's RRTConnect with its shortcutting", false,
       &run_alone<GlobalAlgorithm::VarmRRTConnect>},
      {"rrt_connect", "OMPL's RRTConnect with its simplifier", false, &run_alone<GlobalAlgorithm::RRTConnect>},
      {"rrt_connect_raw", "OMPL's RRTConnect without its simplifier", false, &run_rrt_connect_raw},
      {"prm", "OMPL's PRM", false, &run_alone<GlobalAlgorithm::PRM>},
      {"kpiece1", "OMPL's KPIECE1", false, &run_alone<GlobalAlgorithm::KPIECE1>},
      {"bitrrt", "OMPL's BiTRRT", false, &run_alone<GlobalAlgorithm::BiTRRT>},
      {"rrt", "OMPL's RRT", false, &run_alone<GlobalAlgorithm::RRT>},
  };
  return entries;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> names;
  for (const PlannerEntry& e : planner_registry()) names.push_back(e.name);
  return names;
}

const PlannerEntry& find_planner(const std::string& name, const std::string& field) {
  for (const PlannerEntry& e : planner_registry())
    if (e.name == name) return e;
  const std::vector<std::string> names = planner_names();
  std::string list;
  for (size_t i = 0; i < names.size(); ++i) list += (i ? ", " : "") + names[i];
  throw InputError(field, "one of " + list, "\"" + name + "\"" + did_you_mean(name, names));
}

}  // namespace varm
