#include "varm/planning/collision_free_ik.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "elapsed.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {


// The chain and points of `arms` with the position task of its world.
VirtualArms position_arms(const VirtualArms& arms) {
  const std::vector<PointSpec>& specs = arms.specs();
  const std::vector<PointSpec> points(specs.begin(), specs.end() - 1);  // the end-point comes last
  return VirtualArms(arms.chain(), points, arms.chain().is_planar() ? Task::planar_xy() : Task::spatial_xyz());
}

}  // namespace

std::string to_string(CollisionFreeIkStatus status) {
  switch (status) {
    case CollisionFreeIkStatus::Clear: return "clear";
    case CollisionFreeIkStatus::Collides: return "collides";
    case CollisionFreeIkStatus::NotSolved: return "not_solved";
  }
  return "unknown";
}

std::string describe_pair(const ArmClearance& c) {
  if (c.link < 0) return "nothing near";
  const std::string distance = " (clearance " + format_length(c.distance) + ")";
  if (c.obstacle >= 0)
    return "link " + std::to_string(c.link + 1) + " and obstacles[" + std::to_string(c.obstacle + 1) + "]" + distance;
  return "links " + std::to_string(c.link + 1) + " and " + std::to_string(c.other_link + 1) + distance;
}

CollisionFreeIk::CollisionFreeIk(const VirtualArms& ik_arms, const World& world, const PositionIkOptions& ik,
                                 double min_clearance)
    : check_arms_(position_arms(ik_arms)),
      world_(world),
      ik_(ik_arms, ik),
      min_clearance_(min_clearance),
      kin_(check_arms_),
      data_(world) {
  world.require_arm(check_arms_);
  if (!std::isfinite(min_clearance))
    throw InputError("min_clearance", "a finite distance (m)", format_number(min_clearance));
}

ArmClearance CollisionFreeIk::nearest(const Eigen::VectorXd& q) {
  compute_positions(check_arms_, q, kin_);
  return arm_nearest(check_arms_, world_, kin_, data_);
}

void CollisionFreeIk::solve(const IkTarget& target, const Eigen::VectorXd& seed, CollisionFreeIkResult& out) {
  ik_.solve(target, seed, out.ik);
  out.nearest = ArmClearance{};
  if (out.ik.status != PositionIkStatus::Solved) {
    out.status = CollisionFreeIkStatus::NotSolved;
    return;
  }
  out.nearest = nearest(out.ik.q);
  out.status = out.nearest.distance > min_clearance_ ? CollisionFreeIkStatus::Clear : CollisionFreeIkStatus::Collides;
}

CollisionFreeIkResult CollisionFreeIk::solve_from_seeds(const IkTarget& target, const Eigen::VectorXd& first,
                                                        int max_seeds, unsigned random_seed,
                                                        const Deadline& deadline) {
  const Chain& chain = check_arms_.chain();
  const int m = chain.dof();
  std::mt19937 rng(random_seed);
  const auto t0 = std::chrono::steady_clock::now();
  CollisionFreeIkResult best, trial;
  int iterations = 0;
  bool time_limited = false;
  Eigen::VectorXd seed = first.size() == m ? first : ik_.middle_of_limits();
  for (int i = 0; i < max_seeds; ++i) {
    if (i > 0) {
      if (deadline.expired()) {
        time_limited = true;
        break;
      }
      for (int k = 0; k < m; ++k) {
        const auto& lim = chain.link(k).limits;
        const double half = chain.link(k).joint == JointType::Revolute ? EIGEN_PI : 1.0;
        const double lo = lim ? lim->lower : -half, hi = lim ? lim->upper : half;
        seed[k] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
    }
    solve(target, seed, trial);
    ++best.seeds_tried;
    iterations += trial.ik.iterations;
    time_limited = time_limited || trial.ik.time_limit_reached;
    if (trial.status != CollisionFreeIkStatus::NotSolved) ++best.solutions;
    if (trial.status == CollisionFreeIkStatus::Collides) ++best.collided;
    // The clear one ends the search; a colliding one replaces anything but a
    // clear one; an attempt that failed only what failed before.
    if (trial.status == CollisionFreeIkStatus::Clear || trial.status == CollisionFreeIkStatus::Collides ||
        best.status == CollisionFreeIkStatus::NotSolved) {
      best.status = trial.status;
      best.ik = trial.ik;
      best.nearest = trial.nearest;
    }
    if (trial.status == CollisionFreeIkStatus::Clear) break;
  }
  // The counts of the whole search.
  best.ik.iterations = iterations;
  best.ik.restarts = std::max(0, best.seeds_tried - 1);
  best.ik.time_limit_reached = time_limited && best.status != CollisionFreeIkStatus::Clear;
  best.ik.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return best;
}

}  // namespace varm
