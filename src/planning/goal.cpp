#include "varm/planning/goal.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {

namespace {

constexpr double kPi = 3.14159265358979323846;

double finite_or_nan(double v) { return std::isfinite(v) ? v : std::numeric_limits<double>::quiet_NaN(); }

// The angle of R_a R_b^T; planar arms: of the rotation about z alone.
double rotation_angle(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, bool planar) {
  const Eigen::Matrix3d r = a * b.transpose();
  if (planar) return std::abs(std::remainder(std::atan2(r(1, 0), r(0, 0)), 2.0 * kPi));
  return Eigen::AngleAxisd(Eigen::Quaterniond(r).normalized()).angle();
}

bool periodic(const Chain& chain, int k) {
  return chain.link(k).joint == JointType::Revolute && !chain.link(k).limits;
}

}  // namespace

std::string to_string(GoalKind kind) {
  switch (kind) {
    case GoalKind::Point: return "point";
    case GoalKind::Pose: return "pose";
    case GoalKind::Joints: return "joints";
  }
  return "?";
}

Goal Goal::point(const Eigen::Vector3d& position) {
  GoalTarget t;
  t.position = position;
  return Goal({t});
}

Goal Goal::point(const Eigen::Vector3d& position, double tolerance) {
  GoalTarget t;
  t.position = position;
  t.position_tolerance = tolerance;
  return Goal({t});
}

Goal Goal::pose(const Eigen::Vector3d& position, const Eigen::Matrix3d& orientation, double position_tolerance,
                double orientation_tolerance) {
  GoalTarget t;
  t.kind = GoalKind::Pose;
  t.position = position;
  t.orientation = orientation;
  t.position_tolerance = position_tolerance;
  t.orientation_tolerance = orientation_tolerance;
  return Goal({t});
}

Goal Goal::joints(const Eigen::VectorXd& q, double tolerance) {
  GoalTarget t;
  t.kind = GoalKind::Joints;
  t.joints = q;
  t.joint_tolerance = tolerance;
  return Goal({t});
}

bool Goal::is_single_point() const {
  return targets_.size() == 1 && targets_[0].kind == GoalKind::Point && !targets_[0].position_tolerance;
}

bool Goal::has(GoalKind kind) const {
  return std::any_of(targets_.begin(), targets_.end(), [&](const GoalTarget& t) { return t.kind == kind; });
}

void validate(const Goal& goal, const VirtualArms& arms, const std::string& field) {
  if (goal.empty()) throw InputError(field, "at least one goal", "none");
  const Chain& chain = arms.chain();
  const bool planar = chain.is_planar();
  for (int i = 0; i < goal.size(); ++i) {
    const GoalTarget& t = goal[i];
    // A set is the scenario's `goals:` list; numbered from 1, as io paths.
    const std::string f = goal.size() == 1
                              ? field
                              : (field == "goal" ? std::string("goals") : field) + "[" + std::to_string(i + 1) + "]";
    if (t.position_tolerance && !(*t.position_tolerance > 0 && std::isfinite(*t.position_tolerance)))
      throw InputError(f + ".position_tolerance", "a positive finite distance (m)",
                       format_number(*t.position_tolerance));
    if (t.kind == GoalKind::Joints) {
      if (t.joints.size() != chain.dof())
        throw InputError(f + ".joints", std::to_string(chain.dof()) + " joint values (one per joint)",
                         std::to_string(t.joints.size()) + " values");
      if (!(t.joint_tolerance > 0 && std::isfinite(t.joint_tolerance)))
        throw InputError(f + ".tolerance", "a positive finite joint tolerance", format_number(t.joint_tolerance));
      for (int k = 0; k < chain.dof(); ++k) {
        const double v = t.joints[k];
        const std::string fk = f + ".joints[" + std::to_string(k + 1) + "]";
        if (!std::isfinite(v)) throw InputError(fk, "a finite joint value", format_number(v));
        const auto& lim = chain.link(k).limits;
        if (lim && (v < lim->lower || v > lim->upper))
          throw InputError(fk, "a value within joint " + std::to_string(k + 1) + "'s limits [" +
                                   format_number(lim->lower) + ", " + format_number(lim->upper) + "]",
                           format_number(v));
        if (!lim && std::abs(v) > kMaxCoordinate)
          throw InputError(fk, "a joint value within ±1e6", format_number(v));
      }
      continue;
    }
    for (int a = 0; a < (planar ? 2 : 3); ++a)
      if (!std::isfinite(t.position[a]) || std::abs(t.position[a]) > kMaxCoordinate)
        throw InputError(f + ".position[" + std::to_string(a + 1) + "]", std::string("a coordinate ") + kCoordinateRangeText,
                         format_number(t.position[a]));
    if (t.kind != GoalKind::Pose) continue;
    if (!(t.orientation_tolerance > 0 && std::isfinite(t.orientation_tolerance)))
      throw InputError(f + ".orientation_tolerance", "a positive finite angle (rad)",
                       format_number(t.orientation_tolerance));
    const Eigen::Matrix3d& r = t.orientation;
    if (!r.allFinite() || (r.transpose() * r - Eigen::Matrix3d::Identity()).norm() > 1e-6 || r.determinant() < 0)
      throw InputError(f + ".orientation", "a rotation (orthonormal, right-handed)", "another matrix");
    if (planar && (std::abs(r(2, 2) - 1.0) > 1e-6))
      throw InputError(f + ".orientation", "a rotation about z (a planar arm)", "a rotation that tilts z");
  }
}

GoalError goal_error(const VirtualArms& arms, const GoalTarget& target, const Eigen::VectorXd& q,
                     double point_tolerance) {
  const Chain& chain = arms.chain();
  const bool planar = chain.is_planar();
  KinematicsData data(arms);
  compute_positions(arms, q, data);
  const Eigen::Isometry3d tip = data.tip;
  GoalError e;
  Eigen::Vector3d position = target.position;
  Eigen::Matrix3d orientation = target.orientation;
  if (target.kind == GoalKind::Joints) {
    KinematicsData at_goal(arms);
    compute_positions(arms, target.joints, at_goal);
    position = at_goal.tip.translation();
    orientation = at_goal.tip.linear();
    double worst = 0.0;
    for (int k = 0; k < chain.dof(); ++k) {
      double d = q[k] - target.joints[k];
      if (periodic(chain, k)) d = std::remainder(d, 2.0 * kPi);
      worst = std::max(worst, std::abs(d));
    }
    e.joint_error = finite_or_nan(worst);
  }
  const Eigen::Vector3d dp = position - tip.translation();
  e.end_error = planar ? dp.head<2>().norm() : dp.norm();
  if (target.kind != GoalKind::Point) e.orientation_error = rotation_angle(orientation, tip.linear(), planar);
  switch (target.kind) {
    case GoalKind::Point:
      e.met = e.end_error <= target.position_tolerance.value_or(point_tolerance);
      break;
    case GoalKind::Pose:
      e.met = e.end_error <= target.position_tolerance.value_or(0.001) &&
              e.orientation_error <= target.orientation_tolerance;
      break;
    case GoalKind::Joints:
      e.met = e.joint_error <= target.joint_tolerance;
      break;
  }
  return e;
}

GoalMatch match_goal(const VirtualArms& arms, const Goal& goal, const Eigen::VectorXd& q, double point_tolerance) {
  GoalMatch best;
  double best_ratio = std::numeric_limits<double>::infinity();
  for (int i = 0; i < goal.size(); ++i) {
    const GoalTarget& t = goal[i];
    const GoalError e = goal_error(arms, t, q, point_tolerance);
    if (e.met) return {i, e};
    double ratio = 0.0;
    switch (t.kind) {
      case GoalKind::Point: ratio = e.end_error / t.position_tolerance.value_or(point_tolerance); break;
      case GoalKind::Pose:
        ratio = std::max(e.end_error / t.position_tolerance.value_or(0.001),
                         e.orientation_error / t.orientation_tolerance);
        break;
      case GoalKind::Joints: ratio = e.joint_error / t.joint_tolerance; break;
    }
    if (best.index < 0 || ratio < best_ratio) {
      best = {i, e};
      best_ratio = ratio;
    }
  }
  return best;
}

}  // namespace varm
