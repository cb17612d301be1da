#include "varm/hybrid_planner.hpp"

#include <algorithm>
#include <cmath>

#include "elapsed.hpp"
#include "varm/error.hpp"
#include "varm/kinematics.hpp"
#include "varm/path_shortening.hpp"

namespace varm {
namespace {

using detail::Clock;
using detail::ms_since;
using detail::seconds_since;

}  // namespace

std::string to_string(HybridStatus s) {
  switch (s) {
    case HybridStatus::ReachedLocal: return "reached";
    case HybridStatus::ReachedGlobal: return "reached_global";
    case HybridStatus::StartInCollision: return "start_in_collision";
    case HybridStatus::NoGoalConfiguration: return "no_goal_configuration";
    case HybridStatus::GlobalFailed: return "global_failed";
    case HybridStatus::PathInCollision: return "path_in_collision";
  }
  return "unknown";
}

void validate(const HybridOptions& o) {
  if (!(o.time_limit > 0 && std::isfinite(o.time_limit)))
    throw InputError("time_limit", "a positive number of seconds", format_number(o.time_limit));
  validate(o.local);
  validate(o.goals);
  validate(o.global);
  validate(o.shortening);
}

HybridResult plan_hybrid(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                         const Eigen::Vector2d& goal, const HybridOptions& options) {
  const auto t0 = Clock::now();
  validate(options);
  const PlannerOptions& lo = options.local;
  const CollisionOptions collision{lo.link_radius, lo.self_collision};
  PathCheckOptions check;
  check.resolution = lo.check_resolution;
  check.collision = collision;

  HybridResult r;
  auto done = [&](HybridStatus s) {
    r.status = s;
    r.plan.reached = s == HybridStatus::ReachedLocal || s == HybridStatus::ReachedGlobal;
    if (r.plan.reached) r.plan.status = PlanStatus::Reached;
    r.plan.time_ms = ms_since(t0);
    return r;
  };

  // The whole path shortened in the time that is left (hybrid only); the
  // final check below decides, and the unshortened path stays if it rejects.
  auto shorten = [&](const std::vector<Eigen::VectorXd>& path) {
    const double left = options.time_limit - seconds_since(t0);
    if (!options.local_first || !options.shorten || left <= 0 || path.size() < 2) return path;
    ShorteningOptions so = options.shortening;
    so.check = check;
    // Every part (local, global, finish) passed check_path with `check`, and
    // a piece's verdict depends on its two waypoints alone: so does the whole.
    so.check_input = false;
    so.seed = options.seed;
    so.time_limit = std::min(so.time_limit, left);
    const ShorteningResult s = shorten_path(arms, obstacles, path, so);
    r.phases.push_back({"shorten", to_string(s.status), s.time_ms, static_cast<int>(s.path.size())});
    return s.path;
  };

  // 1. The virtual-arm planner.
  std::vector<Eigen::VectorXd> extra_seeds;
  if (options.local_first) {
    const auto t = Clock::now();
    r.plan = plan(arms, obstacles, start, goal, lo);
    r.phases.push_back({"local", to_string(r.plan.status), ms_since(t), static_cast<int>(r.plan.path.size())});
    if (r.plan.reached) {
      std::vector<Eigen::VectorXd> shorter = shorten(r.plan.path);
      if (shorter != r.plan.path) {
        const PathCheckResult c = check_path(arms, obstacles, shorter, check);
        if (c.collision_free) {
          r.plan.path = std::move(shorter);
          r.plan.steps = static_cast<int>(r.plan.path.size()) - 1;
          r.plan.check = c;
          r.plan.min_clearance = c.min_clearance;
        }
      }
      return done(HybridStatus::ReachedLocal);
    }
    if (r.plan.status == PlanStatus::StartInCollision) return done(HybridStatus::StartInCollision);
    extra_seeds.push_back(r.plan.path.back());  // where it stopped: often near the goal
  } else {
    if (start.size() != arms.dof())
      throw InputError("start", std::to_string(arms.dof()) + " joint values", std::to_string(start.size()));
    r.plan.path = {start};
    r.plan.status = PlanStatus::StepLimit;
  }
  const PlanStatus local_status = r.plan.status;

  // 2. Goal configurations from the virtual-arm inverse kinematics.
  GoalConfigurationOptions go = options.goals;
  go.collision = collision;
  go.min_clearance = std::max(go.min_clearance, 2 * check.resolution);
  go.tolerance = std::min(go.tolerance, 0.5 * lo.goal_tolerance);
  go.seed = options.seed;
  go.extra_seeds.insert(go.extra_seeds.end(), extra_seeds.begin(), extra_seeds.end());
  const GoalConfigurations goals = goal_configurations(arms, obstacles, start, goal, go);
  r.goal_configurations = static_cast<int>(goals.configurations.size());
  r.phases.push_back({"goal_configurations", std::to_string(r.goal_configurations) + " found", goals.time_ms, 0});
  if (goals.configurations.empty()) return done(HybridStatus::NoGoalConfiguration);

  // 3. The global planner, from the start, in the time that is left.
  GlobalPlannerOptions gl = options.global;
  gl.check = check;
  gl.time_limit = options.time_limit - seconds_since(t0);
  const bool shorten_after = options.local_first && options.shorten;
  if (shorten_after) {
    // OMPL's shortening (joint space) cuts a raw RRT path down quickly; the
    // end-point's shortening of the whole path follows. Together no longer
    // than OMPL's alone, and the latter's share of the time is kept.
    gl.simplify_time = std::min(gl.simplify_time, options.shortening.time_limit);
    if (gl.time_limit > 4 * options.shortening.time_limit) gl.time_limit -= options.shortening.time_limit;
  }
  if (gl.time_limit <= 0) {
    r.phases.push_back({"global", to_string(GlobalStatus::Timeout), 0.0, 0});
    return done(HybridStatus::GlobalFailed);
  }
  const GlobalPlanResult g = plan_global(arms, obstacles, start, goals.configurations, gl, options.seed);
  r.used_global = true;
  r.phases.push_back({"global", to_string(g.status), g.time_ms, static_cast<int>(g.path.size())});
  if (g.status == GlobalStatus::StartInCollision) return done(HybridStatus::StartInCollision);
  if (!g.solved) return done(HybridStatus::GlobalFailed);
  std::vector<Eigen::VectorXd> path = g.path;

  // 4. The virtual-arm planner finishes (the goal configuration is within
  //    half the goal tolerance, so this is usually a check of zero steps).
  if (options.local_first) {
    const auto t = Clock::now();
    const PlanResult f = plan(arms, obstacles, path.back(), goal, lo);
    r.phases.push_back({"finish", to_string(f.status), ms_since(t), static_cast<int>(f.path.size()) - 1});
    if (f.reached) path.insert(path.end(), f.path.begin() + 1, f.path.end());
  }

  // The whole path, shortened, checked once more as a whole (the
  // unshortened path stays if the check rejects the shortened one).
  r.plan.path = shorten(path);
  r.plan.check = check_path(arms, obstacles, r.plan.path, check);
  if (!r.plan.check.collision_free && r.plan.path != path) {
    r.plan.path = std::move(path);
    r.plan.check = check_path(arms, obstacles, r.plan.path, check);
  }
  r.plan.steps = static_cast<int>(r.plan.path.size()) - 1;
  KinematicsData data(arms);
  compute_positions(arms, r.plan.path.back(), data);
  r.plan.end_error = (goal - data.points.col(arms.num_points() - 1).head<2>()).norm();
  r.plan.min_clearance = r.plan.check.min_clearance;
  r.plan.status = local_status;
  if (!r.plan.check.collision_free) return done(HybridStatus::PathInCollision);
  if (r.plan.end_error > lo.goal_tolerance) return done(HybridStatus::GlobalFailed);
  return done(HybridStatus::ReachedGlobal);
}

}  // namespace varm
