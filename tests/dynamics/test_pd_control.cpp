#include "varm/dynamics/pd_control.hpp"

#include <random>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

VirtualArms fig4_arms() { return VirtualArms(test::paper_arm(), test::paper_points(), Task::planar_xy()); }

PdGains gains(int m, double k = 20, double b = 2) {
  return {Eigen::VectorXd::Constant(m, k), Eigen::VectorXd::Constant(m, b)};
}

// One of each rule, over the ten points of Fig. 4a.
std::vector<PointRule> mixed_rules() {
  std::vector<PointRule> r;
  for (int i = 0; i < 9; ++i) {
    switch (i % 4) {
      case 0: r.push_back(PointRule::hold(2.0)); break;
      case 1: r.push_back(PointRule::toward_joint(1, 0.03)); break;
      case 2: r.push_back(PointRule::toward_point(Eigen::Vector2d(-0.3, 0.2), 0.04, 0.5)); break;
      default: r.push_back(PointRule::toward_goal(0.02)); break;
    }
  }
  r.push_back(PointRule::toward_goal(0.05, 10));
  return r;
}

TEST(PdControl, RulesStepTowardTheirTargetWithoutOvershoot) {
  std::mt19937 rng(31);
  const Eigen::Vector2d goal(0.4, 0.9);
  const PdController c(fig4_arms(), mixed_rules(), goal, gains(5));
  PdControlData data(c);
  for (int trial = 0; trial < 20; ++trial) {
    desired_displacements(c, data, test::random_q(rng, 5, 2.5));
    for (int i = 0; i < 10; ++i) {
      const PointRule& r = c.rule(i);
      const Eigen::Vector2d dx = data.dx_desired.segment<2>(2 * i);
      if (r.rule == DisplacementRule::Hold) {
        EXPECT_EQ(dx.norm(), 0.0);
        continue;
      }
      const Eigen::Vector2d x = data.kinematics.points.col(i).head<2>();
      const Eigen::Vector2d target = r.rule == DisplacementRule::Goal    ? goal
                                     : r.rule == DisplacementRule::Point ? Eigen::Vector2d(r.target.head<2>())
                                                                         : data.kinematics.joint_positions.col(0).head<2>();
      const Eigen::Vector2d to = target - x;
      // Length min(step, distance), direction toward the target.
      EXPECT_NEAR(dx.norm(), std::min(r.step, to.norm()), 1e-12);
      EXPECT_NEAR(dx.x() * to.y() - dx.y() * to.x(), 0.0, 1e-12);
      EXPECT_GT(dx.dot(to), 0.0);
    }
  }
  // Within a step of its target a point steps exactly onto it.
  std::vector<PointRule> rules(10, PointRule::hold());
  desired_displacements(c, data, Eigen::VectorXd::Zero(5));
  const Eigen::Vector2d tip = data.kinematics.points.col(9).head<2>();
  rules.back() = PointRule::toward_point(tip + Eigen::Vector2d(0.01, -0.02), 0.05);
  const PdController near(fig4_arms(), rules, goal, gains(5));
  PdControlData near_data(near);
  desired_displacements(near, near_data, Eigen::VectorXd::Zero(5));
  EXPECT_LT((near_data.dx_desired.tail<2>() - Eigen::Vector2d(0.01, -0.02)).norm(), 1e-12);
}

TEST(PdControl, TorqueIsEq17WithTheWeightedLeastSquaresStep) {
  std::mt19937 rng(32);
  const Eigen::VectorXd k = (Eigen::VectorXd(5) << 80, 60, 40, 20, 10).finished();
  const Eigen::VectorXd b = k / 10;
  const PdController c(fig4_arms(), mixed_rules(), Eigen::Vector2d(0.4, 0.9), PdGains{k, b});
  PdControlData data(c);
  const Eigen::VectorXd q = test::random_q(rng, 5), qd = test::random_q(rng, 5);
  Eigen::VectorXd tau(5);
  const IkResult ik = pd_torque(c, data, q, qd, tau);
  EXPECT_EQ(ik.ik_case, IkCase::OverConstrained);  // 20 rows, 5 joints (Fig. 4a)
  EXPECT_LT((tau - (k.cwiseProduct(data.dtheta) - b.cwiseProduct(qd))).norm(), 1e-12);
  // dtheta minimises (dX* - J dtheta)^T W (dX* - J dtheta) (eq. 9): the gradient vanishes.
  const Eigen::MatrixXd& J = data.kinematics.jacobian;
  const Eigen::VectorXd grad = J.transpose() * c.weights().asDiagonal() * (data.dx_desired - J * data.dtheta);
  EXPECT_LT(grad.norm(), 1e-10 * std::max(1.0, data.dx_desired.norm()));
  EXPECT_LT((data.dx - J * data.dtheta).norm(), 1e-12);  // eq. (14)
}

TEST(PdControl, RedundantCaseMeetsEveryDesiredDisplacement) {
  // Fig. 4c: joint 3 and the end-point (4 rows, 5 joints): J dtheta = dX* (eq. 15).
  const VirtualArms arms(test::paper_arm(), {PointSpec::on_joint(3)}, Task::planar_xy());
  const PdController c(arms, {PointRule::toward_goal(0.05), PointRule::toward_goal(0.05)},
                       Eigen::Vector2d(0.0, 0.7), gains(5));
  PdControlData data(c);
  Eigen::VectorXd tau(5);
  const Eigen::VectorXd q = (Eigen::VectorXd(5) << 1.2, -0.6, -0.6, -0.6, -0.6).finished();
  const IkResult ik = pd_torque(c, data, q, Eigen::VectorXd::Zero(5), tau);
  EXPECT_EQ(ik.ik_case, IkCase::Redundant);
  EXPECT_LT((data.kinematics.jacobian * data.dtheta - data.dx_desired).norm(), 1e-12);
  EXPECT_NEAR(data.dx_desired.norm(), std::sqrt(2.0) * 0.05, 1e-12);
  EXPECT_LT((tau - 20 * data.dtheta).norm(), 1e-12);  // at rest only K acts
}

TEST(PdControl, PdTorqueAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const PdController c(fig4_arms(), mixed_rules(), Eigen::Vector2d(0.4, 0.9), gains(5));
  PdControlData data(c);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(5, 0.3), qd = Eigen::VectorXd::Constant(5, 0.1);
  Eigen::VectorXd tau(5);
  pd_torque(c, data, q, qd, tau);
  test::AllocationCounter counter;
  pd_torque(c, data, q, qd, tau);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(tau.allFinite());
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PdControl, InvalidDescriptionsNameTheField) {
  const Eigen::Vector2d goal(0.4, 0.9);
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), std::vector<PointRule>(3), goal, gains(5)); })
                .find("rules: expected 10 rules"),
            std::string::npos);
  auto rules = mixed_rules();
  rules[1].step = 0;
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), rules, goal, gains(5)); }).find("rules[2].step"),
            std::string::npos);
  rules = mixed_rules();
  rules[1].joint = 6;
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), rules, goal, gains(5)); }).find("rules[2].joint"),
            std::string::npos);
  rules = mixed_rules();
  rules[0].weight = -1;
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), rules, goal, gains(5)); }).find("rules[1].weight"),
            std::string::npos);
  PdGains g = gains(5);
  g.b[3] = 0;
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), mixed_rules(), goal, g); }).find("gains.b[4]"),
            std::string::npos);
  EXPECT_NE(error_of([&] { PdController(fig4_arms(), mixed_rules(), goal, gains(4)); }).find("gains.k"),
            std::string::npos);
  const VirtualArms with_phi(test::paper_arm(), {}, Task::planar_xyphi());
  EXPECT_NE(error_of([&] { PdController(with_phi, {PointRule::toward_goal(0.05)}, goal, gains(5)); })
                .find("task"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              PdController(VirtualArms(test::paper_arm(), {}, Task::planar_xy()),
                           {PointRule::toward_goal(0.05)}, Eigen::Vector2d(NAN, 0), gains(5));
            }).find("goal"),
            std::string::npos);
}

// A spatial arm (issue 13): joint axes z, y, x, y with offsets out of the
// plane; the rules then move the points in space, task [x, y, z].
Chain spatial_chain() {
  std::vector<LinkSpec> links(4);
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX(),
                                  Eigen::Vector3d::UnitY()};
  for (size_t k = 0; k < links.size(); ++k) {
    links[k].axis = axes[k];
    links[k].length = 0.3;
    links[k].mass = 1.0;
    links[k].com = Eigen::Vector3d(0.15, 0, 0);
    links[k].inertia = Eigen::Vector3d(0.001, 0.01, 0.01).asDiagonal();
    if (k > 0) links[k].origin.translation() = Eigen::Vector3d(0, 0.02, 0.05);
  }
  return Chain(links);
}

TEST(PdControl, SpatialRulesStepTowardTheirTargetInSpace) {
  const VirtualArms arms(spatial_chain(), {PointSpec::on_joint(3), PointSpec::on_link(2, 0.5), PointSpec::on_joint(4)},
                         Task::spatial_xyz());
  ASSERT_FALSE(arms.chain().is_planar());
  PointRule to_point = PointRule::toward_point(Eigen::Vector2d(0, 0), 0.04, 0.5);
  to_point.target = Eigen::Vector3d(0.1, -0.2, 0.5);
  const std::vector<PointRule> rules = {PointRule::hold(), PointRule::toward_joint(2, 0.03), to_point,
                                        PointRule::toward_goal(0.05, 10)};
  const Eigen::Vector3d goal(0.4, 0.3, 0.6);
  const PdController c(arms, rules, goal, gains(4));
  EXPECT_EQ(c.point_dim(), 3);
  EXPECT_EQ(c.weights().size(), 12);
  EXPECT_EQ(c.weights()[9], 10.0);
  EXPECT_EQ(c.weights()[11], 10.0);
  PdControlData data(c);
  std::mt19937 rng(5);
  for (int trial = 0; trial < 10; ++trial) {
    desired_displacements(c, data, test::random_q(rng, 4, 2.5));
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d dx = data.dx_desired.segment<3>(3 * i);
      if (rules[static_cast<size_t>(i)].rule == DisplacementRule::Hold) {
        EXPECT_EQ(dx.norm(), 0.0);
        continue;
      }
      const Eigen::Vector3d x = data.kinematics.points.col(i);
      const Eigen::Vector3d target = i == 1 ? Eigen::Vector3d(data.kinematics.joint_positions.col(1))
                                     : i == 2 ? to_point.target
                                              : goal;
      const Eigen::Vector3d to = target - x;
      EXPECT_NEAR(dx.norm(), std::min(rules[static_cast<size_t>(i)].step, to.norm()), 1e-12);
      EXPECT_LT(dx.cross(to).norm(), 1e-12);
      EXPECT_GT(dx.dot(to), 0.0);
    }
  }
  // The end-point error is the distance in space.
  Eigen::VectorXd tau(4);
  pd_torque(c, data, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Zero(4), tau);
  EXPECT_NEAR(end_point_error(c, data), (Eigen::Vector3d(data.kinematics.points.col(3)) - goal).norm(), 1e-15);
  // A planar task on a spatial arm is refused.
  EXPECT_NE(error_of([&] {
              PdController(VirtualArms(spatial_chain(), {}, Task::planar_xy()), {PointRule::toward_goal(0.05)}, goal,
                           gains(4));
            }).find("task: expected [x, y, z] on a spatial arm"),
            std::string::npos);
}

TEST(PdControl, RuleNames) {
  EXPECT_EQ(to_string(DisplacementRule::Goal), "goal");
  EXPECT_EQ(to_string(DisplacementRule::Hold), "hold");
  EXPECT_EQ(to_string(DisplacementRule::Point), "point");
  EXPECT_EQ(to_string(DisplacementRule::Joint), "joint");
}

}  // namespace
}  // namespace varm
