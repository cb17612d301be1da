#pragma once
// Joint PD control through the virtual arms (paper, eq. 17 and Fig. 4): every
// control period each point gets a desired displacement dX_i* from a rule, the
// virtual-arm inverse kinematics (eq. 11, 13) turns dX_v* into dtheta, and
//   tau = K_j dtheta - B_j thetadot                                  (17)
// is applied. dtheta is the joint displacement that the virtual arms ask for
// from the current configuration; the simulation holds tau constant until the
// next control period (zero-order hold).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

/// How a point's desired displacement dX_i* is chosen (Fig. 4).
enum class DisplacementRule {
  Goal,   ///< toward the end-point's goal (Fig. 4a-c end-point, Fig. 4c joint 3)
  Hold,   ///< the null vector (Fig. 4a virtual points)
  Point,  ///< toward a fixed point of the plane
  Joint,  ///< toward the current position of joint k (Fig. 4b: joint 1)
};
std::string to_string(DisplacementRule rule);

/// The rule of one point and its weight in W (eq. 10). For Goal, Point and
/// Joint, dX_i* = min(step, d) u, with u the unit vector and d the distance to
/// the target: a step of `step` metres that never overshoots the target.
struct PointRule {
  DisplacementRule rule = DisplacementRule::Hold;
  double step = 0.05;                                ///< metres, > 0
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  ///< Point: world coordinates (planar arms: z = 0)
  int joint = 1;                                     ///< Joint: k in 1..m (paper numbering)
  double weight = 1.0;                               ///< w_i1 = w_i2 (eq. 10), > 0

  static PointRule hold(double weight = 1.0) {
    return {DisplacementRule::Hold, 0.05, Eigen::Vector3d::Zero(), 1, weight};
  }
  static PointRule toward_goal(double step, double weight = 1.0) {
    return {DisplacementRule::Goal, step, Eigen::Vector3d::Zero(), 1, weight};
  }
  static PointRule toward_point(const Eigen::Vector2d& p, double step, double weight = 1.0) {
    return {DisplacementRule::Point, step, {p.x(), p.y(), 0}, 1, weight};
  }
  static PointRule toward_joint(int k, double step, double weight = 1.0) {
    return {DisplacementRule::Joint, step, Eigen::Vector3d::Zero(), k, weight};
  }
};

/// Diagonal gain matrices K_j and B_j of eq. (17), one positive entry per joint.
struct PdGains {
  Eigen::VectorXd k;  ///< N m / rad (N / m for prismatic joints)
  Eigen::VectorXd b;  ///< N m s / rad
};

/// Immutable, validated description of the controller of a planar arm with
/// task [x, y], or of a spatial arm with task [x, y, z]: the rules move the
/// points in the plane or in space (l = 2 or 3 rows per point).
class PdController {
 public:
  /// `rules` has one entry per point (virtual points in order, the end-point
  /// last). Throws InputError naming the field on invalid data: "task" (other
  /// than [x, y] on a planar arm or [x, y, z] on a spatial one), "goal" (not
  /// finite), "rules" (not one per point), "rules[i].weight" (not finite > 0),
  /// "rules[i].step" (not finite > 0, unless Hold), "rules[i].point" (not
  /// finite), "rules[i].joint" (not in 1..m), "gains.k", "gains.b" (not m
  /// entries), "gains.k[j]", "gains.b[j]" (not finite > 0); i and j from 1.
  /// A planar arm's goal and targets have z = 0 (not checked).
  PdController(VirtualArms arms, std::vector<PointRule> rules, const Eigen::Vector3d& goal,
               PdGains gains, const SolverOptions& solver = {});
  PdController(VirtualArms arms, std::vector<PointRule> rules, const Eigen::Vector2d& goal,
               PdGains gains, const SolverOptions& solver = {})
      : PdController(std::move(arms), std::move(rules), Eigen::Vector3d(goal.x(), goal.y(), 0), std::move(gains),
                     solver) {}

  const VirtualArms& arms() const { return arms_; }
  const std::vector<PointRule>& rules() const { return rules_; }
  const PointRule& rule(int i) const { return rules_[static_cast<size_t>(i)]; }
  /// x, y of the goal (the planar planner's Steps 1-3 take it).
  Eigen::Vector2d goal() const { return goal_.head<2>(); }
  const Eigen::Vector3d& goal_point() const { return goal_; }
  /// Coordinates per point the rules move: 2 (planar, [x, y]) or 3 (spatial, [x, y, z]).
  int point_dim() const { return arms_.task_dim(); }
  const PdGains& gains() const { return gains_; }
  const SolverOptions& solver_options() const { return solver_; }
  /// Diagonal of W (eq. 10): each point's weight on its x, y (and z) rows.
  const Eigen::VectorXd& weights() const { return weights_; }

 private:
  VirtualArms arms_;
  std::vector<PointRule> rules_;
  Eigen::Vector3d goal_;
  PdGains gains_;
  SolverOptions solver_;
  Eigen::VectorXd weights_;
};

/// Workspace of the controller.
struct PdControlData {
  explicit PdControlData(const PdController& controller);

  KinematicsData kinematics;  ///< at the q of the last call
  VirtualArmSolver solver;
  Eigen::VectorXd dx_desired;  ///< l n: dX_v*
  Eigen::VectorXd dtheta;      ///< m: eq. (13)
  Eigen::VectorXd dx;          ///< l n: the resulting dX_v (eq. 14)
  IkResult ik;
};

/// Kinematics at q (m entries) and dX_v* (metres) from the rules, into
/// data.dx_desired; `data` was made from `controller`.
void desired_displacements(const PdController& controller, PdControlData& data,
                           const Eigen::Ref<const Eigen::VectorXd>& q);

/// Eq. (17): dX_v* from the rules, dtheta from eq. (11) and (13), then
/// tau = K dtheta - B qd (N m or N). q (rad or m), qd (rad/s or m/s) and tau
/// have m entries (asserted). Allocates nothing, throws nothing.
IkResult pd_torque(const PdController& controller, PdControlData& data,
                   const Eigen::Ref<const Eigen::VectorXd>& q,
                   const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau);

/// Eq. (17) for the dX_v* in data.dx_desired, the kinematics in
/// data.kinematics and the diagonal of W in `weights` (l n): dtheta from
/// eq. (11) and (13), then tau = K dtheta - B qd. Allocates nothing.
IkResult pd_torque_weighted(const PdController& controller, PdControlData& data,
                            const Eigen::Ref<const Eigen::VectorXd>& weights,
                            const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> tau);

/// Distance (m) of the actual end-point from the goal after a call above.
double end_point_error(const PdController& controller, const PdControlData& data);

}  // namespace varm
