#include "ik_targets.hpp"

#include <cmath>

#include "varm/kinematics/kinematics.hpp"

namespace varm::bench {

bool LimitBox::contains(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  return q.size() == lower.size() && (q.array() >= lower.array()).all() && (q.array() <= upper.array()).all();
}

Eigen::VectorXd LimitBox::sample(std::mt19937& rng) const {
  Eigen::VectorXd q(lower.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
  return q;
}

LimitBox limit_box(const Chain& chain) {
  LimitBox box{Eigen::VectorXd(chain.dof()), Eigen::VectorXd(chain.dof())};
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& l = chain.link(k);
    const double half = l.joint == JointType::Revolute ? M_PI : 1.0;
    box.lower[k] = l.limits ? l.limits->lower : -half;
    box.upper[k] = l.limits ? l.limits->upper : half;
  }
  return box;
}

Eigen::Isometry3d varm_tip_pose(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q) {
  KinematicsData data(arms);
  compute_positions(arms, q, data);
  return data.tip;
}

PoseTargets make_targets(const VirtualArms& arms, int count, unsigned seed) {
  const LimitBox box = limit_box(arms.chain());
  std::mt19937 rng(seed);
  KinematicsData data(arms);
  PoseTargets out;
  out.reserve(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) {
    PoseTarget t;
    t.q = box.sample(rng);
    compute_positions(arms, t.q, data);
    t.pose = data.tip;
    out.push_back(t);
  }
  return out;
}

PoseDistance pose_distance(const Eigen::Isometry3d& reached, const Eigen::Isometry3d& target) {
  const Eigen::Matrix3d r = target.linear().transpose() * reached.linear();
  return {(target.translation() - reached.translation()).norm(), Eigen::AngleAxisd(r).angle()};
}

}  // namespace varm::bench
