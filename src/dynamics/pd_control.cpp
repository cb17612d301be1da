#include "varm/dynamics/pd_control.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "varm/error.hpp"

namespace varm {
namespace {

std::string indexed(const std::string& name, size_t i0) {
  return name + "[" + std::to_string(i0 + 1) + "]";
}

void check_gains(const Eigen::VectorXd& g, int m, const std::string& name) {
  if (g.size() != m)
    throw InputError(name, std::to_string(m) + " gains (one per joint)", std::to_string(g.size()));
  for (int j = 0; j < m; ++j)
    if (!std::isfinite(g[j]) || !(g[j] > 0))
      throw InputError(indexed(name, static_cast<size_t>(j)),
                       "a positive gain (eq. 17 needs nonsingular gain matrices)",
                       format_number(g[j]));
}

}  // namespace

std::string to_string(DisplacementRule rule) {
  switch (rule) {
    case DisplacementRule::Goal: return "goal";
    case DisplacementRule::Hold: return "hold";
    case DisplacementRule::Point: return "point";
    case DisplacementRule::Joint: return "joint";
  }
  return "unknown";
}

PdController::PdController(VirtualArms arms, std::vector<PointRule> rules,
                           const Eigen::Vector3d& goal, PdGains gains, const SolverOptions& solver)
    : arms_(std::move(arms)),
      rules_(std::move(rules)),
      goal_(goal),
      gains_(std::move(gains)),
      solver_(solver) {
  const Task& task = arms_.task();
  const bool planar = arms_.chain().is_planar();
  const bool xy = task.size() == 2 && task.axis(0) == TaskAxis::X && task.axis(1) == TaskAxis::Y;
  const bool xyz = task.size() == 3 && task.axis(0) == TaskAxis::X && task.axis(1) == TaskAxis::Y &&
                   task.axis(2) == TaskAxis::Z;
  if (planar ? !xy : !xyz)
    throw InputError("task",
                     planar ? "[x, y] on a planar arm (the rules move points in the plane)"
                            : "[x, y, z] on a spatial arm (the rules move points in space)",
                     "another task");
  if (!goal_.allFinite()) throw InputError("goal", "finite numbers", "a non-finite value");
  const int m = arms_.dof(), n = arms_.num_points();
  if (static_cast<int>(rules_.size()) != n)
    throw InputError("rules", std::to_string(n) + " rules (one per point, the end-point last)",
                     std::to_string(rules_.size()));
  for (size_t i = 0; i < rules_.size(); ++i) {
    const PointRule& r = rules_[i];
    if (!std::isfinite(r.weight) || !(r.weight > 0))
      throw InputError(indexed("rules", i) + ".weight", "a positive weight (W is nonsingular, eq. 10)",
                       format_number(r.weight));
    if (r.rule == DisplacementRule::Hold) continue;
    if (!std::isfinite(r.step) || !(r.step > 0))
      throw InputError(indexed("rules", i) + ".step", "a positive step length in metres",
                       format_number(r.step));
    if (r.rule == DisplacementRule::Point && !r.target.allFinite())
      throw InputError(indexed("rules", i) + ".point", "finite numbers", "a non-finite value");
    if (r.rule == DisplacementRule::Joint && (r.joint < 1 || r.joint > m))
      throw InputError(indexed("rules", i) + ".joint", "a joint from 1 to " + std::to_string(m),
                       std::to_string(r.joint));
  }
  check_gains(gains_.k, m, "gains.k");
  check_gains(gains_.b, m, "gains.b");
  weights_.resize(arms_.rows());
  const int l = task.size();
  for (int i = 0; i < n; ++i) weights_.segment(l * i, l).setConstant(rules_[static_cast<size_t>(i)].weight);
}

PdControlData::PdControlData(const PdController& controller)
    : kinematics(controller.arms()),
      solver(controller.arms().rows(), controller.arms().dof(), controller.solver_options()),
      dx_desired(Eigen::VectorXd::Zero(controller.arms().rows())),
      dtheta(Eigen::VectorXd::Zero(controller.arms().dof())),
      dx(Eigen::VectorXd::Zero(controller.arms().rows())) {}

namespace {

// dX_i* of every point in D = 2 (planar: x, y) or 3 (spatial) coordinates.
template <int D>
void displacements_in(const PdController& controller, PdControlData& data) {
  using Vec = Eigen::Matrix<double, D, 1>;
  const VirtualArms& arms = controller.arms();
  for (int i = 0; i < arms.num_points(); ++i) {
    const PointRule& r = controller.rule(i);
    auto out = data.dx_desired.template segment<D>(D * i);
    const Vec x = data.kinematics.points.col(i).template head<D>();
    Vec target = x;
    switch (r.rule) {
      case DisplacementRule::Hold: out.setZero(); continue;
      case DisplacementRule::Goal: target = controller.goal_point().template head<D>(); break;
      case DisplacementRule::Point: target = r.target.template head<D>(); break;
      case DisplacementRule::Joint:
        target = data.kinematics.joint_positions.col(r.joint - 1).template head<D>();
        break;
    }
    // dX_i* = min(step, d) u: a step toward the target that never overshoots it.
    const Vec to = target - x;
    const double d = to.norm();
    if (d <= r.step)
      out = to;
    else
      out = (r.step / d) * to;
  }
}

}  // namespace

void desired_displacements(const PdController& controller, PdControlData& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q) {
  compute_kinematics(controller.arms(), q, data.kinematics);
  if (controller.point_dim() == 3)
    displacements_in<3>(controller, data);
  else
    displacements_in<2>(controller, data);
}

IkResult pd_torque(const PdController& controller, PdControlData& data,
                   const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(qd.size() == controller.arms().dof() && tau.size() == qd.size());
  desired_displacements(controller, data, q);
  return pd_torque_weighted(controller, data, controller.weights(), qd, tau);
}

IkResult pd_torque_weighted(const PdController& controller, PdControlData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& weights,
                            const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau) {
  assert(weights.size() == controller.arms().rows() && tau.size() == qd.size());
  // Eq. (11) and (13): dtheta from dX_v*; eq. (14): the resulting dX_v.
  data.ik = data.solver.solve(data.kinematics.jacobian, weights, data.dx_desired, data.dtheta, data.dx);
  // Eq. (17) with diagonal K_j and B_j.
  tau = controller.gains().k.cwiseProduct(data.dtheta) - controller.gains().b.cwiseProduct(qd);
  return data.ik;
}

double end_point_error(const PdController& controller, const PdControlData& data) {
  const int n = controller.arms().num_points();
  if (controller.point_dim() == 3) return (data.kinematics.points.col(n - 1) - controller.goal_point()).norm();
  return (data.kinematics.points.col(n - 1).head<2>() - controller.goal()).norm();
}

}  // namespace varm
