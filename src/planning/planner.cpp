#include "varm/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "elapsed.hpp"
#include "plan_ending.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-9;  // floor of distances, keeps eq. (20)-(21) finite

bool xy_task(const VirtualArms& arms) {
  const Task& t = arms.task();
  return arms.chain().is_planar() && t.size() == 2 && t.axis(0) == TaskAxis::X &&
         t.axis(1) == TaskAxis::Y;
}

Eigen::Vector2d point_xy(const KinematicsData& d, int i) { return d.points.col(i).head<2>(); }

}  // namespace

void validate(const PlannerOptions& o) {
  require_positive(o.search_radius, "planner", "search_radius");
  require_positive(o.k_o, "planner", "k_o");
  require_positive(o.k_g, "planner", "k_g");
  require(o.k_i > 1 && std::isfinite(o.k_i), "planner", "k_i", "a number > 1", o.k_i);
  require_positive(o.weight_unit, "planner", "weight_unit");
  require_positive(o.step, "planner", "step");
  require_positive(o.max_point_step, "planner", "max_point_step");
  require_positive(o.goal_tolerance, "planner", "goal_tolerance");
  require_non_negative(o.margin, "planner", "margin");
  require_in_range(o.max_steps, 1, 1000000, "planner", "max_steps");
  require_in_range(o.max_reweights, 0, 100, "planner", "max_reweights");
  require_in_range(o.max_halvings, 0, 30, "planner", "max_halvings");
  require(o.deadlock_steps >= 1, "planner", "deadlock_steps", "a positive integer",
          o.deadlock_steps);
  require_non_negative(o.deadlock_progress, "planner", "deadlock_progress");
  require_non_negative(o.link_radius, "planner", "link_radius");
  require_positive(o.check_resolution, "planner", "check_resolution");
  require_positive(o.max_joint_step, "planner", "max_joint_step");
  require(o.time_limit > 0, "planner", "time_limit", "a positive number of seconds (or infinity)", o.time_limit);
}

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Moved: return "moved";
    case StepStatus::AtGoal: return "at_goal";
    case StepStatus::Blocked: return "blocked";
    case StepStatus::Numerical: return "numerical";
    case StepStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

std::string to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached: return "reached";
    case PlanStatus::Deadlock: return "deadlock";
    case PlanStatus::Collision: return "collision";
    case PlanStatus::StepLimit: return "step_limit";
    case PlanStatus::StartInCollision: return "start_in_collision";
    case PlanStatus::PathInCollision: return "path_in_collision";
    case PlanStatus::Numerical: return "numerical";
    case PlanStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

PlannerWorkspace::PlannerWorkspace(const VirtualArms& arms, const Obstacles& obstacles,
                                   const PlannerOptions& options)
    : now(arms),
      trial(arms),
      solver(arms.rows(), arms.dof(), options.solver),
      dx_star(arms.rows()),
      weights(arms.rows()),
      dq(arms.dof()),
      dx(arms.rows()),
      q_trial(arms.dof()),
      nearest(arms.num_points()),
      alpha(2, arms.num_points()),
      neighbour_count(static_cast<size_t>(arms.num_points()), 0),
      link_clearance_now(arms.dof()),
      link_clearance_trial(arms.dof()),
      point_colliding(static_cast<size_t>(arms.num_points()), 0),
      capacity_(obstacles.size() + arms.dof()) {
  if (!xy_task(arms))
    throw InputError("task", "[x, y] on a planar arm (the planner works on planar positions)",
                     "[" + [&] {
                       std::string s;
                       for (const auto& n : arms.task().names(arms.chain().is_planar()))
                         s += (s.empty() ? "" : ", ") + n;
                       return s;
                     }() + "]" + (arms.chain().is_planar() ? "" : " on a spatial arm"));
  validate(options);
  const int n = arms.num_points(), m = arms.dof();
  neighbours.resize(static_cast<size_t>(n * capacity_));
  // The links each point lies on: its own, and the next one too when it sits on a joint.
  for (int i = 0; i < n; ++i) {
    const PointAttachment& a = arms.point(i);
    // At (or beyond) its segment's end, on the segment's line.
    const Eigen::Vector3d& end = arms.chain().segment_end(a.link0);
    const double len = arms.chain().segment_length(a.link0);
    const Eigen::Vector3d dir = len > 0 ? Eigen::Vector3d(end / len) : Eigen::Vector3d::UnitX();
    const double along = a.offset.dot(dir);
    const bool on_axis = (a.offset - along * dir).cwiseAbs().maxCoeff() < 1e-12;
    first_link.push_back(a.link0);
    last_link.push_back(on_axis && along >= len - 1e-12 && a.link0 + 1 < m ? a.link0 + 1 : a.link0);
  }
  // A link with no point on it: re-weight the point nearest to its middle along the arm.
  double start = 0.0;
  for (int k = 0; k < m; ++k) {
    const double mid = start + 0.5 * arms.chain().segment_length(k);
    int best = n - 1;
    for (int i = 0; i < n; ++i)
      if (std::abs(arms.arc_length(i) - mid) < std::abs(arms.arc_length(best) - mid)) best = i;
    fallback_point.push_back(best);
    start += arms.chain().segment_length(k);
  }
}

void plan_point_motion(const VirtualArms& arms, const Obstacles& obstacles,
                       const Eigen::Vector2d& goal, const PlannerOptions& o, PlannerWorkspace& ws,
                       int i) {
  const int n = arms.num_points();
  const Eigen::Vector2d p = point_xy(ws.now, i);
  Neighbour* list = &ws.neighbours[static_cast<size_t>(i * ws.capacity())];
  int count = 0;
  // Step 1: obstacles within the searched area, and the arm's own links that
  // the point is neither on nor next to.
  for (int k = 0; k < obstacles.size(); ++k) {
    const PointProximity pp = point_distance(obstacles[k], p);
    const double d = pp.distance - o.link_radius;
    if (d < o.search_radius) list[count++] = {std::max(d, kTiny), pp.closest, pp.away, k, -1};
  }
  if (o.self_collision)
    for (int j = 0; j < arms.dof(); ++j) {
      if (j >= ws.first_link[static_cast<size_t>(i)] - 1 && j <= ws.last_link[static_cast<size_t>(i)] + 1)
        continue;
      const Eigen::Vector2d a = link_start(ws.now, j), b = link_end(ws.now, j);
      // A lower bound on the distance (the link lies within half its length
      // of its middle) skips links beyond the searched area.
      if ((p - 0.5 * (a + b)).norm() - 0.5 * (b - a).norm() - 2 * o.link_radius >= o.search_radius)
        continue;
      const Eigen::Vector2d c = closest_point_on_segment(p, a, b);
      const Eigen::Vector2d v = p - c;
      const double dist = v.norm();
      const double d = dist - 2 * o.link_radius;
      if (d < o.search_radius)
        list[count++] = {std::max(d, kTiny), c,
                         dist > 0 ? Eigen::Vector2d(v / dist) : Eigen::Vector2d(Eigen::Vector2d::UnitX()),
                         -1, j};
    }
  ws.neighbour_count[static_cast<size_t>(i)] = count;
  // Step 2-1: the sum of unit vectors away from each neighbour, weighted by 1/d_oi(k).
  Eigen::Vector2d avoid = Eigen::Vector2d::Zero();
  double nearest = kInf;
  for (int k = 0; k < count; ++k) {
    avoid += list[k].away / list[k].distance;
    nearest = std::min(nearest, list[k].distance);
  }
  const double an = avoid.norm();
  if (an > 0) avoid /= an;
  ws.nearest[i] = nearest;
  Eigen::Vector2d alpha = avoid;
  const double f = o.step * arms.arc_length(i) / arms.arc_length(n - 1);  // f(i), increasing in s_i
  double delta = std::min(f, nearest);                                     // eq. (19)
  const double du = nearest / o.weight_unit;
  double w = count > 0 ? o.k_o / (du * du) : 1.0;  // eq. (20)
  if (i == n - 1) {
    // The actual end-point: plus the unit direction to the goal, normalised.
    const Eigen::Vector2d g = goal - p;
    const double dg = g.norm();
    if (dg > 0) alpha += g / dg;
    const double norm = alpha.norm();
    alpha = norm > 1e-12 ? Eigen::Vector2d(alpha / norm) : Eigen::Vector2d(Eigen::Vector2d::Zero());
    delta = std::min(delta, dg);  // do not overshoot the goal
    const double kg = o.k_g / (std::max(dg, 0.5 * o.goal_tolerance) / o.weight_unit);
    w = count > 0 ? w + kg : kg;  // eq. (21)
  }
  ws.alpha.col(i) = alpha;
  ws.dx_star.segment<2>(2 * i) = delta * alpha;  // eq. (18)
  ws.weights.segment<2>(2 * i).setConstant(w);
}

StepResult planner_step(const VirtualArms& arms, const Obstacles& obstacles,
                        const Eigen::Vector2d& goal, const PlannerOptions& o, PlannerWorkspace& ws,
                        Eigen::Ref<Eigen::VectorXd> q) {
  const int n = arms.num_points(), m = arms.dof();
  const CollisionOptions copt{o.link_radius, o.self_collision};
  StepResult r;
  compute_kinematics(arms, q, ws.now);
  ws.goal_distance = (goal - point_xy(ws.now, n - 1)).norm();
  link_clearances(arms, obstacles, ws.now, copt, ws.link_clearance_now);
  r.goal_distance = ws.goal_distance;
  r.clearance = ws.link_clearance_now.minCoeff();
  if (ws.goal_distance <= o.goal_tolerance) {
    r.status = StepStatus::AtGoal;
    return r;
  }
  // Steps 1-3, point by point.
  for (int i = 0; i < n; ++i) plan_point_motion(arms, obstacles, goal, o, ws, i);
  const int tries = o.max_reweights + o.max_halvings;
  bool solve = true;
  for (int attempt = 0; attempt <= tries; ++attempt) {
    // Step 4: eq. (11), (13), (14). After a halving of dX* alone W and J are
    // unchanged, and the step, linear in dX*, is halved without a new solve.
    if (solve) {
      // A re-weighted solve costs as much as the first: not past the deadline.
      if (attempt > 0 && ws.deadline != detail::Clock::time_point::max() && detail::Clock::now() >= ws.deadline) {
        r.status = StepStatus::TimeLimit;
        return r;
      }
      const IkResult ik = ws.solver.solve(ws.now.jacobian, ws.weights, ws.dx_star, ws.dq, ws.dx);
      r.rank = ik.rank;
      if (!ws.dq.allFinite() || !ws.dx.allFinite()) {
        r.status = StepStatus::Numerical;
        return r;
      }
    }
    // The step is first order: keep the largest predicted point motion bounded,
    // and the joint step itself (near a singularity a small J dq can need a huge dq).
    double largest = 0.0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, ws.dx.segment<2>(2 * i).norm());
    const double joint = ws.dq.cwiseAbs().maxCoeff();
    const double scale = std::min(largest > o.max_point_step ? o.max_point_step / largest : 1.0,
                                  joint > o.max_joint_step ? o.max_joint_step / joint : 1.0);
    ws.q_trial = q + scale * ws.dq;
    for (int k = 0; k < m; ++k) {
      const auto& lim = arms.chain().link(k).limits;
      if (lim) ws.q_trial[k] = std::clamp(ws.q_trial[k], lim->lower, lim->upper);
    }
    // Step 5: the points' new positions and the links between them.
    compute_positions(arms, ws.q_trial, ws.trial);
    link_clearances(arms, obstacles, ws.trial, copt, ws.link_clearance_trial);
    std::fill(ws.point_colliding.begin(), ws.point_colliding.end(), 0);
    bool colliding = false;
    for (int k = 0; k < m; ++k) {
      const double c = ws.link_clearance_trial[k];
      if (!(c > 0.0) || (c < o.margin && c < ws.link_clearance_now[k])) {
        colliding = true;
        bool marked = false;
        for (int i = 0; i < n; ++i)
          if (ws.first_link[static_cast<size_t>(i)] <= k && k <= ws.last_link[static_cast<size_t>(i)]) {
            ws.point_colliding[static_cast<size_t>(i)] = 1;
            marked = true;
          }
        if (!marked) ws.point_colliding[static_cast<size_t>(ws.fallback_point[static_cast<size_t>(k)])] = 1;
      }
    }
    if (!colliding) {
      q = ws.q_trial;
      r.status = StepStatus::Moved;
      r.goal_distance = (goal - point_xy(ws.trial, n - 1)).norm();
      r.clearance = ws.link_clearance_trial.minCoeff();
      return r;
    }
    if (attempt < o.max_reweights) {
      for (int i = 0; i < n; ++i)
        if (ws.point_colliding[static_cast<size_t>(i)]) ws.weights.segment<2>(2 * i) *= o.k_i;
      ++r.reweights;
      solve = true;
    } else {
      ws.dx_star *= 0.5;
      ws.dq *= 0.5;
      ws.dx *= 0.5;
      ++r.halvings;
      solve = false;
    }
  }
  r.status = StepStatus::Blocked;
  return r;
}

PlanResult plan(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                const Eigen::Vector2d& goal, const PlannerOptions& options) {
  const auto t0 = detail::Clock::now();
  if (start.size() != arms.dof())
    throw InputError("start", std::to_string(arms.dof()) + " joint values",
                     std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  if (!goal.allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  PlannerWorkspace ws(arms, obstacles, options);
  detail::require_check_resolution(arms, options.check_resolution);
  const auto deadline = detail::deadline_after(t0, options.time_limit);
  ws.deadline = deadline;
  PlanResult result;
  result.path.reserve(static_cast<size_t>(std::min(options.max_steps, 100000)) + 1);
  Eigen::VectorXd q = start;
  result.path.push_back(q);
  const CollisionOptions copt{options.link_radius, options.self_collision};
  compute_positions(arms, q, ws.now);
  result.end_error = (goal - ws.now.points.col(arms.num_points() - 1).head<2>()).norm();
  detail::PlanEnding ending(result.end_error, options.goal_tolerance, options.deadlock_progress,
                            options.deadlock_steps, options.max_steps);
  if (in_collision(arms, obstacles, ws.now, copt)) {
    result.status = PlanStatus::StartInCollision;
  } else {
    for (;;) {
      if (detail::Clock::now() >= deadline) {  // once per step: a clock reading costs far less
        result.status = PlanStatus::TimeLimit;
        break;
      }
      const StepResult s = planner_step(arms, obstacles, goal, options, ws, q);
      result.end_error = s.goal_distance;
      result.reweights += s.reweights;
      result.halvings += s.halvings;
      if (s.status == StepStatus::AtGoal) {
        result.status = PlanStatus::Reached;
        break;
      }
      if (s.status == StepStatus::Blocked) {
        result.status = PlanStatus::Collision;
        break;
      }
      if (s.status == StepStatus::Numerical) {
        result.status = PlanStatus::Numerical;
        break;
      }
      if (s.status == StepStatus::TimeLimit) {
        result.status = PlanStatus::TimeLimit;
        break;
      }
      ++result.steps;
      result.path.push_back(q);
      if (ending.ends(result.steps, s.goal_distance, result.status)) break;
    }
  }
  detail::check_plan(arms, obstacles, copt, options.check_resolution, deadline, result);
  result.time_ms = detail::ms_since(t0);
  return result;
}

}  // namespace varm
