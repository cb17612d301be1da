#include "varm/planning/hybrid_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "elapsed.hpp"
#include "plan_ending.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/end_point_bound.hpp"
#include "varm/planning/path_shortening.hpp"

namespace varm {
namespace {

using detail::Clock;
using detail::ms_since;

// s: kept back from the global search for the finish, the shortening and the
// final check when the time left is more than 4 times as long (the global
// planner keeps its own simplify_time too); and from the shortening for the
// final check (at most a quarter of what is left then).
constexpr double kReserve = 0.025;

// The hybrid planner to `goal`. `point`: the goal is its one point target,
// to options.local.goal_tolerance, planned as the Vector3d overloads always
// did (plan() to the point, the end-point bound of the shortening); every
// phase then gives what it gave before the Goal type. Otherwise the local
// phases take the Goal, the goal configurations serve every target (joint
// targets as they are) and the last waypoint is measured by match_goal.
HybridResult hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start, const Goal& goal,
                    bool point, const HybridOptions& options, const Deadline& deadline);

}  // namespace

std::string to_string(HybridStatus s) {
  switch (s) {
    case HybridStatus::ReachedLocal: return "reached";
    case HybridStatus::ReachedGlobal: return "reached_global";
    case HybridStatus::StartInCollision: return "start_in_collision";
    case HybridStatus::NoGoalConfiguration: return "no_goal_configuration";
    case HybridStatus::GlobalFailed: return "global_failed";
    case HybridStatus::PathInCollision: return "path_in_collision";
    case HybridStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

void validate(const HybridOptions& o) {
  validate(o.local);
  validate(o.goals);
  require_in_range(o.spatial_goal_seeds, 1, 100000, "goals", "spatial_goal_seeds");
  require_in_range(o.spatial_goal_count, 0, 1000, "goals", "spatial_goal_count");
  require_in_range(o.probe_steps, 0, 1000000, "hybrid", "probe_steps");
  require(o.probe_iterations >= 1, "hybrid", "probe_iterations", "an integer >= 1",
          static_cast<double>(o.probe_iterations));
  require_in_range(o.spatial_shortening_attempts, 0, 1000000, "shortening", "spatial_attempts");
  require(o.spatial_joint_weight >= 0 && std::isfinite(o.spatial_joint_weight), "shortening", "spatial_joint_weight",
          "a finite number >= 0", o.spatial_joint_weight);
  require(o.spatial_spacing > 0 && std::isfinite(o.spatial_spacing), "shortening", "spatial_spacing",
          "a finite number > 0", o.spatial_spacing);
  validate(o.global);
  validate(o.shortening);
  // What plan_hybrid sets in the nested options from `local` and `seed`: left
  // at its default or given the value it gets, never overwritten silently.
  const auto derived = [](bool ok, const char* field, const std::string& from) {
    if (!ok) throw InputError(field, "its default or " + from + " (plan_hybrid sets it from there)", "another value");
  };
  const GoalConfigurationOptions goals;
  const PathCheckOptions check;
  const ShorteningOptions shortening;
  const auto default_check = [&](const PathCheckOptions& c) {
    return (c.resolution == check.resolution || c.resolution == o.local.check_resolution) &&
           c.collision.link_radius == check.collision.link_radius &&
           c.collision.self_collision == check.collision.self_collision;
  };
  derived(o.goals.seed == goals.seed || o.goals.seed == o.seed, "goals.seed", "seed");
  derived(o.goals.solver.limits == goals.solver.limits || o.goals.solver.limits == o.local.solver.limits,
          "goals.solver.limits", "local.solver.limits");
  derived(o.goals.joint_min_clearance == goals.joint_min_clearance ||
              o.goals.joint_min_clearance == o.local.check_resolution,
          "goals.joint_min_clearance", "local.check_resolution");
  derived(default_check(o.global.check), "global.check",
          "local.check_resolution (the world gives the collision model)");
  derived(default_check(o.shortening.check), "shortening.check",
          "local.check_resolution (the world gives the collision model)");
  derived(o.goals.collision.link_radius == goals.collision.link_radius &&
              o.goals.collision.self_collision == goals.collision.self_collision,
          "goals.collision", "the world's (local.link_radius and local.self_collision in a planar world)");
  derived(o.shortening.seed == shortening.seed || o.shortening.seed == o.seed, "shortening.seed", "seed");
}

HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Goal& goal, const HybridOptions& options, const Deadline& deadline) {
  validate(goal, arms);
  // One point target: the paper's goal, as the Vector3d overload plans it
  // (its own tolerance, if it has one, the planner's goal tolerance).
  if (goal.size() == 1 && goal[0].kind == GoalKind::Point) {
    HybridOptions o = options;
    if (goal[0].position_tolerance) o.local.goal_tolerance = *goal[0].position_tolerance;
    return hybrid(arms, world, start, Goal::point(goal[0].position), true, o, deadline);
  }
  // A joint target in collision is refused before any phase runs (the
  // final check could never certify a path to it).
  world.require_arm(arms);
  require_clear_joint_targets(arms, world, goal, options.local.check_resolution);
  return hybrid(arms, world, start, goal, false, options, deadline);
}

HybridResult plan_hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                         const Eigen::Vector3d& goal, const HybridOptions& options, const Deadline& deadline) {
  return hybrid(arms, world, start, Goal::point(goal), true, options, deadline);
}

namespace {

HybridResult hybrid(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                    const Goal& goal_set, bool point, const HybridOptions& options, const Deadline& deadline) {
  const auto t0 = Clock::now();
  validate(options);
  world.require_arm(arms);
  const int dim = world.dim();
  Eigen::Vector3d goal = goal_set[0].position;  // the point (`point`)
  if (dim == 2) goal.z() = 0.0;
  const auto left = [&deadline] { return deadline.seconds_left(); };
  detail::require_start_precision(arms, start, options.local.goal_tolerance);
  // Periodic joints are wrapped to [-pi, pi] before planning, so that every
  // start of the same configuration plans alike; the path is shifted back
  // at the end and begins exactly at the given start.
  const Eigen::VectorXd start_w = start.allFinite() ? wrap_angles(arms.chain(), start) : start;
  const Eigen::VectorXd offset = start - start_w;  // multiples of 2 pi
  const bool shifted = start.size() == arms.dof() && start.allFinite() && (offset.array() != 0.0).any();
  // The shift rounds every waypoint: the phases plan to the goal tolerance
  // less what that rounding may move the end-point (below the tolerance:
  // require_start_precision), so that the path returned ends within it.
  PlannerOptions lo = options.local;
  if (shifted) lo.goal_tolerance -= joint_rounding(arms, start).motion;
  PathCheckOptions check;  // the final check's; every check stops at the deadline
  check.resolution = lo.check_resolution;

  HybridResult r;
  // The target the global path ends at (target_index), -1 when none: its
  // errors are measured first.
  int preferred = -1;
  // Not `point`: r.plan's goal_index and errors at q by match_goal (the
  // preferred target when it meets), the point targets to `tolerance`;
  // whether q meets a target.
  const auto measure = [&](const Eigen::VectorXd& q, double tolerance) {
    GoalMatch match;
    if (preferred >= 0) match = {preferred, goal_error(arms, goal_set[preferred], q, tolerance)};
    if (!match.met()) match = match_goal(arms, goal_set, q, tolerance);
    r.plan.goal_index = match.index;
    r.plan.end_error = match.error.end_error;
    r.plan.orientation_error = match.error.orientation_error;
    r.plan.joint_error = match.error.joint_error;
    return match.met();
  };
  // The local phase's path when it did not reach: its check is left until
  // the result is that path (a global path replaces it, through describe).
  bool local_unchecked = false;
  auto done = [&](HybridStatus s) {
    if (local_unchecked && !r.plan.path.empty() && (!shifted || s == HybridStatus::TimeLimit)) {
      r.plan.check = check_path(arms, world, r.plan.path, check, deadline);
      r.plan.min_clearance =
          r.plan.check.timed_out ? std::numeric_limits<double>::quiet_NaN() : r.plan.check.min_clearance;
    }
    if (shifted && !r.plan.path.empty()) {
      for (Eigen::VectorXd& q : r.plan.path) q += offset;
      r.plan.path.front() = start;
      // The path returned is the one certified and measured (past the
      // deadline its check would be cut: the unshifted path's stays).
      if (point) r.plan.end_error = detail::path_end_error(arms, world, r.plan.path, goal);
      if (s != HybridStatus::TimeLimit) {
        r.plan.check = check_path(arms, world, r.plan.path, check, deadline);
        r.plan.min_clearance = r.plan.check.timed_out ? std::numeric_limits<double>::quiet_NaN()
                                                      : r.plan.check.min_clearance;
      }
      if (s == HybridStatus::ReachedLocal || s == HybridStatus::ReachedGlobal) {
        if (!r.plan.check.collision_free)
          s = r.plan.check.timed_out ? HybridStatus::TimeLimit : HybridStatus::PathInCollision;
        else if (point && !(r.plan.end_error <= options.local.goal_tolerance))
          s = HybridStatus::GlobalFailed;  // by rounding only: the phases planned within the tolerance less it
        if (s != HybridStatus::ReachedLocal && s != HybridStatus::ReachedGlobal &&
            r.plan.status == PlanStatus::Reached)
          r.plan.status = PlanStatus::StepLimit;
      }
    }
    // Any goal: reached only when the last waypoint meets a target.
    if (!point && !r.plan.path.empty() && !measure(r.plan.path.back(), options.local.goal_tolerance) &&
        (s == HybridStatus::ReachedLocal || s == HybridStatus::ReachedGlobal)) {
      s = HybridStatus::GlobalFailed;
      if (r.plan.status == PlanStatus::Reached) r.plan.status = PlanStatus::StepLimit;
    }
    r.status = s;
    if (r) r.plan.status = PlanStatus::Reached;
    r.time_limited = r.time_limited || s == HybridStatus::TimeLimit;
    r.plan.time_ms = ms_since(t0);
    return r;
  };
  // The fields of r.plan for `path`, from a check of it (a single waypoint
  // is checked whatever the time: one clearance).
  auto describe = [&](std::vector<Eigen::VectorXd> path, const PathCheckResult* checked) {
    local_unchecked = false;
    r.plan.path = std::move(path);
    r.plan.steps = static_cast<int>(r.plan.path.size()) - 1;
    if (checked) {
      r.plan.check = *checked;
    } else {
      r.plan.check = check_path(arms, world, r.plan.path, check, r.plan.path.size() == 1 ? Deadline::none() : deadline);
    }
    r.plan.min_clearance =
        r.plan.check.timed_out ? std::numeric_limits<double>::quiet_NaN() : r.plan.check.min_clearance;
    if (!point) {
      measure(r.plan.path.back(), lo.goal_tolerance);
      return;
    }
    KinematicsData data(arms);
    compute_positions(arms, r.plan.path.back(), data);
    r.plan.end_error = (goal.head(dim) - data.points.col(arms.num_points() - 1).head(dim)).norm();
  };

  // The whole path shortened (hybrid only); the final check decides, and the
  // unshortened path stays if it rejects.
  auto shorten = [&](const std::vector<Eigen::VectorXd>& path) {
    if (!options.local_first || !options.shorten || path.size() < 2) return path;
    if (left() <= 0) {
      r.time_limited = true;
      r.phases.push_back({"shorten", to_string(ShorteningStatus::TimeLimit), 0.0, static_cast<int>(path.size())});
      return path;
    }
    ShorteningOptions so = options.shortening;
    if (world.spatial()) {
      so.max_attempts = std::min(so.max_attempts, options.spatial_shortening_attempts);
      so.stall_attempts = std::min(so.stall_attempts, std::max(1, so.max_attempts / 3));
      so.joint_weight = std::max(so.joint_weight, options.spatial_joint_weight);
      so.spacing = std::max(so.spacing, options.spatial_spacing);
    }
    so.check = check;
    // Every part (local, global, finish) passed check_path with `check`, and
    // a piece's verdict depends on its two waypoints alone: so does the whole.
    so.check_input = false;
    so.seed = options.seed;
    // The final check of the whole path keeps its share (the reserve, at most a
    // quarter of what is left): a shortening cut by the deadline then still
    // ends in a certified path, before it.
    const Deadline shortening_deadline = deadline.sooner(std::max(1e-9, left() - std::min(kReserve, 0.25 * left())));
    if (point && !world.spatial() && options.shorten_to_bound && so.end_length_bound == 0) {
      const double b = end_point_bound(arms, world, path.front(), goal, EndPointBoundOptions{}, deadline);
      if (std::isfinite(b)) so.end_length_bound = b;
    }
    const ShorteningResult s = shorten_path(arms, world, path, so, shortening_deadline);
    r.time_limited = r.time_limited || s.status == ShorteningStatus::TimeLimit;
    r.phases.push_back({"shorten", to_string(s.status), s.time_ms, static_cast<int>(s.path.size())});
    return s.path;
  };

  // The goal configurations (2.) and the global search (3.), as the probe
  // and after the local phase use them; `extra` seeds the goal
  // configurations besides the start (where the local phase is).
  GoalConfigurations goals;
  bool have_goals = false;
  const auto find_goals = [&](const std::vector<Eigen::VectorXd>& extra) {
    GoalConfigurationOptions go = options.goals;
    go.min_clearance = std::max(go.min_clearance, 2 * check.resolution);
    go.tolerance = std::min(go.tolerance, 0.5 * lo.goal_tolerance);
    go.seed = options.seed;
    go.solver.limits = lo.solver.limits;  // the planner's solver section decides for both
    go.joint_min_clearance = check.resolution;  // a joint target below it could not pass the final check
    // In space most IK solutions of a point goal meet the fixture around it
    // (the end-point's 3 coordinates leave 4 of 7 joints free): more seeds.
    if (world.spatial()) go.max_seeds = std::max(go.max_seeds, options.spatial_goal_seeds);
    if (world.spatial() && options.spatial_goal_count > 0) go.count = std::min(go.count, options.spatial_goal_count);
    go.extra_seeds.insert(go.extra_seeds.end(), extra.begin(), extra.end());
    goals = point ? goal_configurations(arms, world, start_w, goal, go, deadline)
                  : goal_configurations(arms, world, start_w, goal_set, go, deadline);
    have_goals = true;
    r.goal_configurations = static_cast<int>(goals.configurations.size());
    r.time_limited = r.time_limited || goals.time_limited;
    r.phases.push_back({"goal_configurations",
                        std::to_string(r.goal_configurations) + " found" + (goals.time_limited ? ", time_limit" : ""),
                        goals.time_ms, 0});
  };
  GlobalPlannerOptions gl = options.global;
  gl.check = check;
  const bool shorten_after = options.local_first && options.shorten;
  // The shortening that follows does the simplifier's work, and more per ms
  // (on the planar bench scenes the hybrid's median time fell from about 1.4
  // to about 1.0 times RRTConnect's without it, for the same end-point lengths).
  if (shorten_after) gl.simplify = false;
  // The path is checked once, at the end (describe below: the shortened path,
  // else this one), not also here: with the shortening's share of the time.
  gl.certify = !shorten_after;
  // The global search from the start, at most `iterations` (0: its own
  // bound), under `name`; false when there was no time for it.
  GlobalPlanResult g;
  const auto run_global = [&](long long iterations, const char* name) {
    double global_time = left();
    // The finish, the shortening and the final check keep their share.
    if (global_time > 4 * kReserve && std::isfinite(global_time)) global_time -= kReserve;
    if (!(global_time > 0)) {
      r.phases.push_back({name, to_string(GlobalStatus::Timeout), 0.0, 0});
      return false;
    }
    GlobalPlannerOptions o = gl;
    if (iterations > 0) o.max_iterations = o.max_iterations > 0 ? std::min(o.max_iterations, iterations) : iterations;
    g = plan_global(arms, world, start_w, goals.configurations, o, options.seed, deadline.sooner(global_time));
    // A probe that found nothing leaves the path to the local phase.
    r.used_global = r.used_global || std::string(name) == "global" || g.solved();
    r.time_limited = r.time_limited || g.time_limited;
    r.phases.push_back({name, to_string(g.status) + (g.solved() && g.time_limited ? ", time_limit" : ""),
                        g.time_ms, static_cast<int>(g.path.size())});
    return true;
  };

  // 1. The virtual-arm planner, with the probe (HybridOptions::probe_steps)
  //    in a planar world toward a point.
  std::vector<Eigen::VectorXd> extra_seeds;
  bool probe_solved = false;
  if (options.local_first) {
    const auto t = Clock::now();
    const size_t first_phase = r.phases.size();
    double probe_ms = 0.0;
    int next_probe = options.probe_steps;
    long long probe_iterations = options.probe_iterations;
    // The end-point's distance to the goal at the last check (the start's at
    // first): the pace over the window since then predicts the steps left.
    KinematicsData kin(arms);
    compute_positions(arms, start_w, kin);
    const auto goal_distance = [&] { return (goal.head(dim) - kin.points.col(arms.num_points() - 1).head(dim)).norm(); };
    double last_distance = goal_distance();
    int last_check = 0;
    const detail::StepProbe probe = [&](int steps, const Eigen::VectorXd& q) {
      if (steps != next_probe || left() <= 0) return false;
      const auto t_probe = Clock::now();
      next_probe = steps <= std::numeric_limits<int>::max() / 2 ? 2 * steps : -1;
      compute_positions(arms, q, kin);
      const double d = goal_distance();
      const double pace = (last_distance - d) / (steps - last_check);  // m per step
      last_distance = d;
      last_check = steps;
      // At this pace the goal is reached within the step limit: no probe.
      if (pace > 0 && steps + (d - lo.goal_tolerance) / pace <= lo.max_steps) {
        probe_ms += ms_since(t_probe);
        return false;
      }
      if (!have_goals) find_goals({q});
      if (goals.configurations.empty()) {
        // None from here: found again where the local phase stops.
        have_goals = false;
        next_probe = -1;
      } else if (run_global(probe_iterations, "probe")) {
        probe_solved = g.solved();
        if (g.status == GlobalStatus::StartInCollision) next_probe = -1;
      }
      probe_iterations = probe_iterations <= std::numeric_limits<long long>::max() / 2 ? 2 * probe_iterations
                                                                                         : probe_iterations;
      probe_ms += ms_since(t_probe);
      return probe_solved;
    };
    const bool probing = point && dim == 2 && options.probe_steps > 0;
    r.plan = point ? detail::plan_probed(arms, world, start_w, goal, lo, deadline,
                                         probing ? probe : detail::StepProbe{}, false)
                   : plan(arms, world, start_w, goal_set, lo, deadline);
    local_unchecked = point && !r.plan.reached();
    r.phases.insert(r.phases.begin() + static_cast<std::ptrdiff_t>(first_phase),  // before the probes'
                    PhaseInfo{"local", probe_solved ? "probe_solved" : to_string(r.plan.status),
                              ms_since(t) - probe_ms, static_cast<int>(r.plan.path.size())});
    if (r.plan.reached()) {
      std::vector<Eigen::VectorXd> shorter = shorten(r.plan.path);
      if (shorter != r.plan.path) {
        const PathCheckResult c = check_path(arms, world, shorter, check, deadline);
        if (c.collision_free) describe(std::move(shorter), &c);
        else r.time_limited = r.time_limited || c.timed_out;  // the local path, checked, stays
      }
      return done(HybridStatus::ReachedLocal);
    }
    if (r.plan.status == PlanStatus::StartInCollision) return done(HybridStatus::StartInCollision);
    if (r.plan.status == PlanStatus::TimeLimit) return done(HybridStatus::TimeLimit);
    extra_seeds.push_back(r.plan.path.back());  // where it stopped: often near the goal
  } else {
    if (start.size() != arms.dof())
      throw InputError("start", std::to_string(arms.dof()) + " joint values", std::to_string(start.size()));
    if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
    describe({start_w}, nullptr);
    r.plan.status = PlanStatus::StepLimit;
  }
  const PlanStatus local_status = r.plan.status;

  // 2. Goal configurations from the virtual-arm inverse kinematics (those
  //    of a probe, when one found them).
  if (!probe_solved) {
    if (!have_goals) find_goals(extra_seeds);
    if (goals.configurations.empty())
      return done(goals.time_limited ? HybridStatus::TimeLimit : HybridStatus::NoGoalConfiguration);

    // 3. The global planner, from the start, in the time that is left.
    if (!run_global(0, "global")) return done(HybridStatus::TimeLimit);
  }
  if (g.status == GlobalStatus::StartInCollision) return done(HybridStatus::StartInCollision);
  if (!g.solved()) return done(HybridStatus::GlobalFailed);
  std::vector<Eigen::VectorXd> path = g.path;
  if (!point) preferred = goals.target_index[static_cast<size_t>(g.goal_index)];

  // 4. The virtual-arm planner finishes (the goal configuration is within
  //    half the goal tolerance, so this is usually a check of zero steps;
  //    for other goals it runs only when the end does not meet its target,
  //    toward that target).
  const bool finish = point || !goal_error(arms, goal_set[preferred], path.back(), lo.goal_tolerance).met;
  if (options.local_first && finish && left() > 0) {
    const auto t = Clock::now();
    const PlanResult f = point ? plan(arms, world, path.back(), goal, lo, deadline)
                               : plan(arms, world, path.back(), Goal({goal_set[preferred]}), lo, deadline);
    r.time_limited = r.time_limited || f.status == PlanStatus::TimeLimit;
    r.phases.push_back({"finish", to_string(f.status), ms_since(t), static_cast<int>(f.path.size()) - 1});
    if (f.reached()) path.insert(path.end(), f.path.begin() + 1, f.path.end());
  }

  // The whole path, shortened, checked once more as a whole (the
  // unshortened path stays if the check rejects the shortened one).
  std::vector<Eigen::VectorXd> shorter = shorten_after ? shorten(path) : path;
  const bool shortened = shorter != path;
  describe(std::move(shorter), nullptr);
  if (!r.plan.check.collision_free && !r.plan.check.timed_out && shortened) describe(std::move(path), nullptr);
  r.plan.status = local_status;
  if (r.plan.check.timed_out) return done(HybridStatus::TimeLimit);
  if (!r.plan.check.collision_free) return done(HybridStatus::PathInCollision);
  const bool met = point ? !(r.plan.end_error > lo.goal_tolerance) : measure(r.plan.path.back(), lo.goal_tolerance);
  if (!met) return done(r.time_limited ? HybridStatus::TimeLimit : HybridStatus::GlobalFailed);
  return done(HybridStatus::ReachedGlobal);
}

}  // namespace

}  // namespace varm
