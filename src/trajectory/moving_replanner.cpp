#include "varm/trajectory/moving_replanner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "varm/error.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/planning/world.hpp"
#include "varm/trajectory/timed_path_check.hpp"

namespace varm {
namespace {
namespace replanning {  // distinct names in the unity build

constexpr double kMinHold = 1e-6;  // s: a planner call takes at least this (strictly increasing times)
constexpr int kCheckStride = 20;   // the rest of a trajectory is checked at every 20th sample (and its last)

// The executed motion, grown sample by sample.
struct Executed {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
  void add(double time, const Eigen::VectorXd& config) {
    if (!t.empty() && !(time > t.back())) return;  // a repeated sample (the same time) adds nothing
    t.push_back(time);
    q.push_back(config);
  }
};

}  // namespace replanning
}  // namespace

std::string to_string(ReplanStatus s) {
  switch (s) {
    case ReplanStatus::GoalReached: return "goal_reached";
    case ReplanStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

void validate(const ReplanOptions& o, int dof) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(o.period)) throw InputError("period", "a finite time > 0 s", format_number(o.period));
  if (!positive(o.duration)) throw InputError("duration", "a finite time > 0 s", format_number(o.duration));
  if (!positive(o.plan_time_limit))
    throw InputError("plan_time_limit", "a finite time > 0 s", format_number(o.plan_time_limit));
  if (!(std::isfinite(o.fixed_plan_time) && o.fixed_plan_time >= 0))
    throw InputError("fixed_plan_time", "a finite time >= 0 s", format_number(o.fixed_plan_time));
  find_planner(o.planner, "planner");
  validate(o.hybrid);
  // The limits and the timing options, as the timing itself checks them.
  time_parameterize({Eigen::VectorXd::Zero(dof)}, o.limits, o.timing);
}

ReplanResult run_replanning(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                            std::shared_ptr<const ArmCollisionModel> spheres, const ObstacleMotions& motions,
                            const Eigen::VectorXd& start, const Goal& goal, const ReplanOptions& options) {
  using namespace replanning;
  const int m = arms.dof();
  validate(options, m);
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  const PlannerEntry& entry = find_planner(options.planner, "planner");
  Shapes frozen = shapes;  // the obstacles where they are at the cycle's time
  const World world(model, frozen, std::move(spheres));
  PathCheckOptions check;
  check.resolution = options.local.check_resolution;
  check.collision = {options.local.link_radius, options.local.self_collision};

  ReplanResult r;
  Executed ex;
  Eigen::VectorXd q = start;
  double t = 0.0;
  ex.add(t, q);
  // The current trajectory, started at traj_t0; `at` its sample the arm is on.
  TimingResult timing;
  bool have = false;
  double traj_t0 = 0.0;
  Eigen::Index at = 0;
  auto met = [&](const Eigen::VectorXd& config) { return match_goal(arms, goal, config, options.local.goal_tolerance).met(); };
  auto arrive = [&](double time) {
    r.status = ReplanStatus::GoalReached;
    r.time_to_goal = time;
  };
  if (met(q)) arrive(0.0);
  int calls = 0;
  while (!r.reached() && t < options.duration) {
    ++r.cycles;
    motions.place(t, shapes, frozen);
    bool valid = have;
    if (have) {
      // The rest of the trajectory on the world as it is now.
      const TimedTrajectory& tr = timing.trajectory;
      std::vector<Eigen::VectorXd> rest;
      for (Eigen::Index k = at; k < tr.t.size(); k += kCheckStride) rest.push_back(tr.q.col(k));
      rest.push_back(tr.q.col(tr.t.size() - 1));
      valid = check_path(arms, model, frozen, rest, check).collision_free;
    }
    if (!valid) {
      have = false;
      PlanSettings settings;
      settings.local = options.local;
      settings.time_limit = options.plan_time_limit;
      settings.seed = options.seed + static_cast<unsigned>(calls++);
      settings.hybrid = options.hybrid;
      const auto clock0 = std::chrono::steady_clock::now();
      const PlannerOutcome outcome = entry.run({arms, world, q, goal}, settings);
      std::optional<TimingResult> timed;
      if (outcome) {
        timed = time_parameterize_checked(arms, world, outcome.plan.path, options.limits, options.timing, check);
        if (timed->status != TimingStatus::Ok || timed->trajectory.t.size() == 0) timed.reset();
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
      const double took = std::max(kMinHold, options.fixed_plan_time > 0 ? options.fixed_plan_time : wall);
      ++r.plans;
      r.plan_times_s.push_back(took);
      // The arm holds still while the planner runs.
      const double resume = std::min(t + took, options.duration);
      r.holding_time += resume - t;
      t = resume;
      ex.add(t, q);
      if (timed) {
        timing = std::move(*timed);
        have = true;
        traj_t0 = t;
        at = 0;
      } else {
        ++r.failed_plans;
      }
      if (t >= options.duration) break;
    }
    // Open loop until the next cycle: the trajectory's samples, or standing still.
    const double next = std::min(t + options.period, options.duration);
    if (have) {
      const TimedTrajectory& tr = timing.trajectory;
      const Eigen::Index last = tr.t.size() - 1;
      while (at < last && traj_t0 + tr.t[at + 1] <= next + 1e-12) {
        ++at;
        q = tr.q.col(at);
        ex.add(traj_t0 + tr.t[at], q);
        if (met(q)) {
          arrive(traj_t0 + tr.t[at]);
          break;
        }
      }
      if (r.reached()) break;
      if (at == last) {
        // The trajectory's end: its last waypoint met the goal on the frozen world.
        if (met(q)) {
          arrive(ex.t.back());
          break;
        }
        have = false;
      }
    }
    t = std::max(next, ex.t.back());
    ex.add(t, q);  // standing still up to the next cycle
  }
  const Eigen::Index samples = static_cast<Eigen::Index>(ex.t.size());
  r.t.resize(samples);
  r.q.resize(m, samples);
  for (Eigen::Index k = 0; k < samples; ++k) {
    r.t[k] = ex.t[static_cast<size_t>(k)];
    r.q.col(k) = ex.q[static_cast<size_t>(k)];
  }
  return r;
}

}  // namespace varm
