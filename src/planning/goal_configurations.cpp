#include "varm/planning/goal_configurations.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <random>

#include "elapsed.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/priority_solver.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/world.hpp"

namespace varm {
namespace {

// Joints with limits clamped to them, periodic ones wrapped (wrap_angles).
void normalise(const Chain& chain, Eigen::VectorXd& q) {
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& link = chain.link(k);
    if (link.limits) {
      q[k] = std::clamp(q[k], link.limits->lower, link.limits->upper);
    } else if (link.joint == JointType::Revolute) {
      q[k] = std::remainder(q[k], 2 * EIGEN_PI);
    }
  }
}

}  // namespace

Eigen::VectorXd wrap_angles(const Chain& chain, const Eigen::VectorXd& q) {
  Eigen::VectorXd w = q;
  for (int k = 0; k < chain.dof() && k < q.size(); ++k) {
    const LinkSpec& link = chain.link(k);
    if (!link.limits && link.joint == JointType::Revolute) w[k] = std::remainder(q[k], 2 * EIGEN_PI);
  }
  return w;
}

void validate(const GoalConfigurationOptions& o) {
  require_in_range(o.count, 1, 1000, "goals", "count");
  require_in_range(o.max_seeds, 1, 100000, "goals", "max_seeds");
  require_in_range(o.max_iterations, 1, 100000, "goals", "max_iterations");
  require_positive(o.tolerance, "goals", "tolerance");
  require_positive(o.max_step, "goals", "max_step");
  require_positive(o.min_clearance, "goals", "min_clearance");
  require_non_negative(o.min_separation, "goals", "min_separation");
}

GoalConfigurations goal_configurations(const VirtualArms& arms, const Obstacles& obstacles,
                                       const Eigen::VectorXd& start, const Eigen::Vector2d& goal,
                                       const GoalConfigurationOptions& o) {
  return goal_configurations(arms, World(obstacles, o.collision), start, Eigen::Vector3d(goal.x(), goal.y(), 0.0), o);
}

GoalConfigurations goal_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                                       const Eigen::Vector3d& goal3, const GoalConfigurationOptions& o) {
  const auto t0 = detail::Clock::now();
  validate(o);
  const int m = arms.dof(), dim = world.dim();
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  const Eigen::VectorXd goal = goal3.head(dim);
  if (!goal.allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  world.require_arm(arms);
  for (const Eigen::VectorXd& s : o.extra_seeds)
    if (s.size() != m || !s.allFinite())
      throw InputError("goals.extra_seeds", std::to_string(m) + " finite joint values", "another vector");

  // Seeds near the start in the start's own period: [-pi, pi].
  const Eigen::VectorXd start_w = wrap_angles(arms.chain(), start);
  // The end-point alone: the minimum-norm step of eq. (13) with W = I.
  const VirtualArms tip(arms.chain(), {}, dim == 2 ? Task::planar_xy() : Task::spatial_xyz());
  KinematicsData tip_data(tip), arm_data(arms);
  WorldData world_data(world);
  PrioritySolver solver(m, std::vector<int>(static_cast<size_t>(dim), 1), o.solver);
  StepBounds bounds{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(m)};
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(dim);
  Eigen::VectorXd dx_star(dim), dx(dim), dq(m), q(m);
  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 0.6);
  auto random_seed = [&](bool near_start) {
    Eigen::VectorXd s(m);
    for (int k = 0; k < m; ++k) {
      const auto& lim = arms.chain().link(k).limits;
      const double lo = lim ? lim->lower : -EIGEN_PI, hi = lim ? lim->upper : EIGEN_PI;
      s[k] = near_start ? start_w[k] + normal(rng) : lo + (hi - lo) * unit(rng);
    }
    return s;
  };

  GoalConfigurations out;
  const int seeds = o.max_seeds + static_cast<int>(o.extra_seeds.size());
  for (int i = 0; i < seeds && static_cast<int>(out.configurations.size()) < o.count && !out.time_limited; ++i) {
    const int extra = static_cast<int>(o.extra_seeds.size());
    if (i < extra) q = o.extra_seeds[static_cast<size_t>(i)];
    else if (i == extra) q = start_w;
    else q = random_seed((i - extra) % 2 == 1);
    normalise(arms.chain(), q);
    ++out.seeds_tried;
    bool converged = false;
    for (int it = 0; it < o.max_iterations; ++it) {
      if (detail::past(o.deadline)) {
        out.time_limited = true;
        break;
      }
      compute_kinematics(tip, q, tip_data);
      dx_star = goal - tip_data.points.col(0).head(dim);
      const double e = dx_star.norm();
      if (e <= o.tolerance) {
        converged = true;
        break;
      }
      if (e > o.max_step) dx_star *= o.max_step / e;
      step_bounds(arms.chain(), q, std::numeric_limits<double>::infinity(), bounds);
      solver.solve(tip_data.jacobian, weights, dx_star, Eigen::VectorXd(), &bounds, dq, dx);  // eq. (11), (13)
      if (!dq.allFinite()) break;
      q += dq;
      normalise(arms.chain(), q);
    }
    if (!converged) continue;
    ++out.converged;
    compute_positions(arms, q, arm_data);
    if (!(clearance(arms, world, arm_data, world_data) > o.min_clearance)) continue;
    const bool distinct = std::none_of(out.configurations.begin(), out.configurations.end(),
                                       [&](const Eigen::VectorXd& c) {
                                         return (c - q).cwiseAbs().maxCoeff() <= o.min_separation;
                                       });
    if (distinct) out.configurations.push_back(q);
  }
  out.time_ms = detail::ms_since(t0);
  return out;
}

}  // namespace varm
