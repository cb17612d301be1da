#include "varm/planning/null_space_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/QR>

#include "elapsed.hpp"
#include "plan_ending.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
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

namespace {

// rad per step: the tip's rotation toward a pose, f(n) over the activation distance.
double ns_rotation_step(const NullSpaceOptions& o) { return o.step / o.activation_distance; }
// 1/step: the posture's gain toward a joint target (the joints the primary
// and obstacle tasks leave free), at most kNsPostureStep rad per joint and step.
constexpr double kNsPostureGain = 0.5;
constexpr double kNsPostureStep = 0.05;
constexpr double kNsFullTurn = 2.0 * 3.14159265358979323846;

// The tip's target of a pose or joint goal: its pose (joints: at the goal
// configuration), the points' positions there (joints), the tolerances.
struct NsTarget {
  const GoalTarget* t = nullptr;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  Eigen::Matrix3Xd points;  // joints: every point at the goal configuration
};

struct NsError {
  double measure = 0.0;
  double tip = 0.0, orientation = 0.0;
  double joint = std::numeric_limits<double>::quiet_NaN();
  bool met = false, points_near = false;
};

NsError ns_error(const VirtualArms& arms, int dim, const NsTarget& g, const KinematicsData& now,
                 const Eigen::VectorXd& q, const NullSpaceOptions& o) {
  NsError e;
  const int n = arms.num_points();
  e.tip = (g.position - now.points.col(n - 1)).head(dim).norm();
  e.orientation = tip_rotation_error(now, g.orientation, dim == 2).norm();
  if (g.t->kind == GoalKind::Pose) {
    e.measure = e.tip + o.activation_distance * e.orientation;
    e.met = e.tip <= g.t->position_tolerance.value_or(0.001) && e.orientation <= g.t->orientation_tolerance;
    return e;
  }
  // The final joint-space step once the primary task is done to a step.
  e.points_near = e.tip <= o.step && e.orientation <= ns_rotation_step(o);
  for (int i = 0; i < n; ++i) e.measure += (g.points.col(i) - now.points.col(i)).head(dim).norm();
  double worst = 0.0;
  for (int k = 0; k < arms.dof(); ++k) {
    const LinkSpec& link = arms.chain().link(k);
    const double d = q[k] - g.t->joints[k];
    worst = std::max(worst,
                     std::abs(!link.limits && link.joint == JointType::Revolute ? std::remainder(d, kNsFullTurn) : d));
  }
  e.joint = worst;
  e.met = worst <= g.t->joint_tolerance;
  return e;
}

// The step toward a pose or joint target: the primary task the tip's pose
// error (position rows and rotation rows, each limited per step), the
// nearest point's push away in its null space (as null_space_step), and for a
// joint target the posture toward the goal configuration in what remains.
Eigen::VectorXd ns_goal_step(const VirtualArms& arms, const KinematicsData& now, const ArmClearance& nearest,
                             const NsTarget& g, int dim, const Eigen::VectorXd& q, const NullSpaceOptions& o) {
  const int m = arms.dof(), n = arms.num_points();
  const int rot = dim == 2 ? 1 : 3;
  const Eigen::VectorXd ep = (g.position - now.points.col(n - 1)).head(dim);
  const Eigen::Vector3d er = tip_rotation_error(now, g.orientation, dim == 2);
  Eigen::VectorXd dxe(dim + rot);
  const double dp = ep.norm(), dr = er.norm();
  dxe.head(dim) = dp > 0 ? Eigen::VectorXd(ep * std::min(1.0, o.step / dp)) : Eigen::VectorXd::Zero(dim);
  const Eigen::Vector3d r = dr > 0 ? Eigen::Vector3d(er * std::min(1.0, ns_rotation_step(o) / dr)) : Eigen::Vector3d::Zero();
  if (rot == 1)
    dxe[dim] = r.z();
  else
    dxe.tail<3>() = r;
  Eigen::MatrixXd je(dim + rot, m);
  je.topRows(dim) = now.jacobian.bottomRows(dim);
  tip_rotation_jacobian(arms, now, je.bottomRows(rot));
  const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_e(je);
  const Eigen::MatrixXd je_pinv = cod_e.pseudoInverse();
  Eigen::VectorXd dq = je_pinv * dxe;
  Eigen::MatrixXd null = Eigen::MatrixXd::Identity(m, m) - je_pinv * je;
  if (nearest.distance < o.activation_distance && nearest.link >= 0) {
    const Eigen::Vector3d away = nearest.on_link - nearest.on_other;
    const double len = away.norm();
    if (len > 0) {
      const Eigen::VectorXd dxo =
          (away / len * o.gain * o.step * (o.activation_distance - nearest.distance) / o.activation_distance)
              .head(dim);
      Eigen::MatrixXd jo = Eigen::MatrixXd::Zero(dim, m);
      for (int j = 0; j <= nearest.link; ++j) {
        const Eigen::Vector3d a = nearest.on_link - now.joint_positions.col(j);
        const bool revolute = arms.chain().link(j).joint == JointType::Revolute;
        if (dim == 2)
          jo.col(j) = revolute ? Eigen::Vector2d(now.joint_axes(2, j) * Eigen::Vector2d(-a.y(), a.x()))
                               : Eigen::Vector2d(now.joint_axes.col(j).head<2>());
        else
          jo.col(j) = revolute ? Eigen::Vector3d(now.joint_axes.col(j).cross(a)) : Eigen::Vector3d(now.joint_axes.col(j));
      }
      const Eigen::MatrixXd jon = jo * null;
      const Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod_o(jon);
      dq += null * cod_o.solve(dxo - jo * dq);
      // What the obstacle task leaves: N (I - (Jo N)^+ (Jo N)).
      null = null * (Eigen::MatrixXd::Identity(m, m) - cod_o.pseudoInverse() * jon);
    }
  }
  if (g.t->kind == GoalKind::Joints) {
    Eigen::VectorXd u(m);
    for (int k = 0; k < m; ++k) {
      const LinkSpec& link = arms.chain().link(k);
      const double d = g.t->joints[k] - q[k];
      const double to = !link.limits && link.joint == JointType::Revolute ? std::remainder(d, kNsFullTurn) : d;
      u[k] = std::clamp(kNsPostureGain * to, -kNsPostureStep, kNsPostureStep);
    }
    dq += null * u;
  }
  return dq;
}

// The planner toward `goal_in` (t == nullptr: a point) or the pose or joint target *t.
PlanResult ns_plan(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                   const Eigen::Vector3d& goal_in, const GoalTarget* t, const NullSpaceOptions& o,
                   const Deadline& deadline) {
  const auto t0 = detail::Clock::now();
  validate(o);
  const int m = arms.dof(), n = arms.num_points(), dim = world.dim();
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  if (!goal_in.head(dim).allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  world.require_arm(arms);
  detail::require_check_resolution(arms, o.check_resolution);
  detail::require_start_precision(arms, start, o.goal_tolerance);
  Eigen::Vector3d goal = goal_in;
  if (dim == 2) goal.z() = 0.0;

  WorldData wd(world);
  KinematicsData now(arms), trial(arms);
  Eigen::VectorXd q = start, dq(m), q_trial(m), dx(arms.rows());

  NsTarget target;
  if (t) {
    target.t = t;
    target.position = t->position;
    target.orientation = t->orientation;
    if (t->kind == GoalKind::Joints) {
      KinematicsData at_goal(arms);
      compute_positions(arms, t->joints, at_goal);
      target.position = at_goal.tip.translation();
      target.orientation = at_goal.tip.linear();
      target.points = at_goal.points;
    }
    if (dim == 2) target.position.z() = 0.0;
  }
  PlanResult result;
  result.path.push_back(q);
  compute_kinematics(arms, q, now);
  auto end_point = [&](const KinematicsData& d) {
    Eigen::Vector3d p = d.points.col(n - 1);
    if (dim == 2) p.z() = 0.0;
    return p;
  };
  result.end_error = (goal - end_point(now)).norm();
  // Pose and joint targets: the deadlock rule on the target's error measure;
  // the target met ends the plan.
  detail::PlanEnding ending(t ? ns_error(arms, dim, target, now, q, o).measure : result.end_error,
                            t ? -std::numeric_limits<double>::infinity() : o.goal_tolerance, o.deadlock_progress,
                            o.deadlock_steps, o.max_steps);
  PathCheckOptions piece_options;
  piece_options.resolution = o.check_resolution;
  ArmClearance c_now = arm_nearest(arms, world, now, wd);
  if (!(c_now.distance > 0)) {
    result.status = PlanStatus::StartInCollision;
  } else {
    for (;;) {
      if (deadline.expired()) {
        result.status = PlanStatus::TimeLimit;
        break;
      }
      result.end_error = (goal - end_point(now)).norm();
      NsError e;
      if (t) e = ns_error(arms, dim, target, now, q, o);
      if (t ? e.met : result.end_error <= o.goal_tolerance) {
        result.status = PlanStatus::Reached;
        break;
      }
      if (t && t->kind == GoalKind::Joints && e.points_near) {
        // Every point near its goal: the straight joint-space motion to the
        // goal configuration, when the world's piece check finds it clear.
        const double c0 = clearance(arms, world, now, wd);
        const PieceCheckResult piece = check_piece(arms, world, q, t->joints, c0, piece_options, true, trial, wd, q_trial, deadline);
        if (piece.collision_free) {
          q = t->joints;
          compute_kinematics(arms, q, now);
          c_now = arm_nearest(arms, world, now, wd);
          ++result.steps;
          result.path.push_back(q);
          continue;  // met at the next check
        }
      }
      dq = t ? ns_goal_step(arms, now, c_now, target, dim, q, o) : null_space_step(arms, now, c_now, goal, dim, o);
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
        result.status = c_trial.distance > 0 ? PlanStatus::MarginBlocked : PlanStatus::StepBlocked;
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
      if (t) {
        const NsError after = ns_error(arms, dim, target, now, q, o);
        if (after.met) {
          result.status = PlanStatus::Reached;
          break;
        }
        if (ending.ends(result.steps, after.measure, result.status)) break;
        continue;
      }
      if (ending.ends(result.steps, dg, result.status)) break;
    }
  }
  detail::check_plan(arms, world, o.check_resolution, deadline, goal, t, o.goal_tolerance, result);
  result.time_ms = detail::ms_since(t0);
  return result;
}

}  // namespace

PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Eigen::Vector3d& goal, const NullSpaceOptions& o, const Deadline& deadline) {
  return ns_plan(arms, world, start, goal, nullptr, o, deadline);
}

PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Goal& goal, const NullSpaceOptions& options, const Deadline& deadline) {
  return detail::plan_goal(arms, world, start, goal, options, options.activation_distance, deadline,
                           [&](const Eigen::Vector3d& p, const GoalTarget* t, const NullSpaceOptions& o) {
                             return ns_plan(arms, world, start, p, t, o, deadline);
                           });
}

}  // namespace varm
