#include "varm/planning/null_space_planner.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/QR>

#include "elapsed.hpp"
#include "plan_ending.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {

NullSpaceOptions null_space_options(const PlannerOptions& p) {
  NullSpaceOptions o;
  o.step = p.step;
  o.max_point_step = p.max_point_step;
  o.activation_distance = p.search_radius;
  o.goal_tolerance = p.goal_tolerance;
  o.margin = p.margin;
  o.max_steps = p.max_steps;
  o.max_halvings = p.max_halvings;
  o.deadlock_steps = p.deadlock_steps;
  o.deadlock_progress = p.deadlock_progress;
  o.self_collision = p.self_collision;
  o.link_radius = p.link_radius;
  o.check_resolution = p.check_resolution;
  o.max_joint_step = p.max_joint_step;
  o.time_limit = p.time_limit;
  return o;
}

void validate(const NullSpaceOptions& o) {
  require_positive(o.step, "null_space", "step");
  require_positive(o.max_point_step, "null_space", "max_point_step");
  require_positive(o.activation_distance, "null_space", "activation_distance");
  require_positive(o.gain, "null_space", "gain");
  require_positive(o.goal_tolerance, "null_space", "goal_tolerance");
  require_non_negative(o.margin, "null_space", "margin");
  require_in_range(o.max_steps, 1, 1000000, "null_space", "max_steps");
  require_in_range(o.max_halvings, 0, 30, "null_space", "max_halvings");
  require(o.deadlock_steps >= 1, "null_space", "deadlock_steps", "a positive integer",
          o.deadlock_steps);
  require_non_negative(o.deadlock_progress, "null_space", "deadlock_progress");
  require_non_negative(o.link_radius, "null_space", "link_radius");
  require_positive(o.check_resolution, "null_space", "check_resolution");
  require_positive(o.max_joint_step, "null_space", "max_joint_step");
  require(o.time_limit > 0, "null_space", "time_limit", "a positive number of seconds (or infinity)", o.time_limit);
}

Eigen::VectorXd null_space_step(const VirtualArms& arms, const KinematicsData& now, const Clearance& nearest,
                                const Eigen::Vector2d& goal, const NullSpaceOptions& o) {
  return null_space_step(arms, now, to_3d(nearest), planar_goal(goal), 2, o);
}

Eigen::VectorXd null_space_step(const VirtualArms& arms, const KinematicsData& now, const ArmClearance& nearest,
                                const Eigen::Vector3d& goal, int dim, const NullSpaceOptions& o) {
  const int m = arms.dof(), n = arms.num_points();
  // The primary task: the end-point toward the goal.
  const Eigen::VectorXd e = goal.head(dim) - now.points.col(n - 1).head(dim);
  const double dg = e.norm();
  const Eigen::VectorXd dxe = dg > 0 ? Eigen::VectorXd(e * std::min(1.0, o.step / dg)) : Eigen::VectorXd::Zero(dim);
  const Eigen::MatrixXd je = now.jacobian.bottomRows(dim);
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_e(je);
  const Eigen::MatrixXd je_pinv = cod_e.pseudoInverse();
  Eigen::VectorXd dq = je_pinv * dxe;
  // The secondary task: the point nearest an obstacle, away from it, in the null space.
  if (!(nearest.distance < o.activation_distance) || nearest.link < 0) return dq;
  const Eigen::Vector3d away = nearest.on_link - nearest.on_other;
  const double len = away.norm();
  if (!(len > 0)) return dq;
  const Eigen::VectorXd dxo =
      (away / len * o.gain * o.step * (o.activation_distance - nearest.distance) / o.activation_distance).head(dim);
  Eigen::MatrixXd jo = Eigen::MatrixXd::Zero(dim, m);  // the Jacobian of the nearest point, on its link
  for (int j = 0; j <= nearest.link; ++j) {
    const Eigen::Vector3d r = nearest.on_link - now.joint_positions.col(j);
    const bool revolute = arms.chain().link(j).joint == JointType::Revolute;
    if (dim == 2)
      jo.col(j) = revolute ? Eigen::Vector2d(now.joint_axes(2, j) * Eigen::Vector2d(-r.y(), r.x()))
                           : Eigen::Vector2d(now.joint_axes.col(j).head<2>());
    else
      jo.col(j) = revolute ? Eigen::Vector3d(now.joint_axes.col(j).cross(r)) : Eigen::Vector3d(now.joint_axes.col(j));
  }
  const Eigen::MatrixXd null = Eigen::MatrixXd::Identity(m, m) - je_pinv * je;
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_o(jo * null);
  // [Jo N]^+ (dxo - Jo Je^+ dxe); its range lies in the null space of Je.
  dq += null * cod_o.solve(dxo - jo * dq);
  return dq;
}

PlanResult plan_null_space(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                           const Eigen::Vector2d& goal, const NullSpaceOptions& o) {
  return plan_null_space(arms, World(obstacles, {o.link_radius, o.self_collision}), start, planar_goal(goal), o);
}

PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Goal& goal, const NullSpaceOptions& options) {
  validate(goal, arms);
  if (goal.size() != 1 || goal[0].kind != GoalKind::Point)
    throw InputError("goal", "a point goal (the null-space planner)", to_string(goal[0].kind) + " goal");
  NullSpaceOptions o = options;
  if (goal[0].position_tolerance) o.goal_tolerance = *goal[0].position_tolerance;
  return plan_null_space(arms, world, start, goal[0].position, o);
}

PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Eigen::Vector3d& goal_in, const NullSpaceOptions& o) {
  const auto t0 = detail::Clock::now();
  validate(o);
  const int m = arms.dof(), n = arms.num_points(), dim = world.dim();
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  if (!goal_in.head(dim).allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  world.require_arm(arms);
  detail::require_check_resolution(arms, o.check_resolution);
  detail::require_start_precision(arms, start, o.goal_tolerance);
  const auto deadline = detail::deadline_after(t0, o.time_limit);
  Eigen::Vector3d goal = goal_in;
  if (dim == 2) goal.z() = 0.0;

  WorldData wd(world);
  KinematicsData now(arms), trial(arms);
  Eigen::VectorXd q = start, dq(m), q_trial(m), dx(arms.rows());

  PlanResult result;
  result.path.push_back(q);
  compute_kinematics(arms, q, now);
  auto end_point = [&](const KinematicsData& d) {
    Eigen::Vector3d p = d.points.col(n - 1);
    if (dim == 2) p.z() = 0.0;
    return p;
  };
  result.end_error = (goal - end_point(now)).norm();
  detail::PlanEnding ending(result.end_error, o.goal_tolerance, o.deadlock_progress,
                            o.deadlock_steps, o.max_steps);
  ArmClearance c_now = arm_nearest(arms, world, now, wd);
  if (!(c_now.distance > 0)) {
    result.status = PlanStatus::StartInCollision;
  } else {
    for (;;) {
      if (detail::past(deadline)) {
        result.status = PlanStatus::TimeLimit;
        break;
      }
      result.end_error = (goal - end_point(now)).norm();
      if (result.end_error <= o.goal_tolerance) {
        result.status = PlanStatus::Reached;
        break;
      }
      dq = null_space_step(arms, now, c_now, goal, dim, o);
      if (!dq.allFinite()) {
        result.status = PlanStatus::Numerical;
        break;
      }
      dx = now.jacobian * dq;
      double largest = 0.0;
      for (int i = 0; i < n; ++i) largest = std::max(largest, dx.segment(dim * i, dim).norm());
      if (largest > o.max_point_step) dq *= o.max_point_step / largest;
      const double joint = dq.cwiseAbs().maxCoeff();  // near a singularity: bound the joint step itself
      if (joint > o.max_joint_step) dq *= o.max_joint_step / joint;
      bool moved = false;
      ArmClearance c_trial;
      for (int h = 0; h <= o.max_halvings; ++h, dq *= 0.5) {
        q_trial = q + dq;
        for (int k = 0; k < m; ++k) {
          const auto& lim = arms.chain().link(k).limits;
          if (lim) q_trial[k] = std::clamp(q_trial[k], lim->lower, lim->upper);
        }
        compute_positions(arms, q_trial, trial);
        c_trial = arm_nearest(arms, world, trial, wd);
        const double c = c_trial.distance;
        if (c > 0 && !(c < o.margin && c < c_now.distance)) {
          moved = true;
          break;
        }
        ++result.halvings;
      }
      if (!moved) {
        // The last (smallest) step tried: a collision, or only the margin.
        result.status = c_trial.distance > 0 ? PlanStatus::MarginBlocked : PlanStatus::Collision;
        result.blocking = c_trial;
        if (c_trial.link >= 0 && c_trial.other_link >= 0 && c_trial.other_link < c_trial.link)
          std::swap(result.blocking.link, result.blocking.other_link);
        result.blocking.distance = c_now.distance;
        result.hint = margin_hint(result.status, result.blocking, o.margin, world.spatial());
        break;
      }
      q = q_trial;
      compute_kinematics(arms, q, now);
      c_now = c_trial;
      ++result.steps;
      result.path.push_back(q);
      const double dg = (goal - end_point(now)).norm();
      result.end_error = dg;
      if (ending.ends(result.steps, dg, result.status)) break;
    }
  }
  detail::check_plan(arms, world, o.check_resolution, deadline, goal, o.goal_tolerance, result);
  result.time_ms = detail::ms_since(t0);
  return result;
}

}  // namespace varm
