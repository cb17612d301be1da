#pragma once
// The inverse kinematics among obstacles, shared by the planners' goal
// configurations (goal_configurations.hpp, pose targets) and `varm ik` with
// `obstacles:`: PositionIk (the tip's position, and its orientation when the
// target has one) from a seed, and the solution kept only when it is
// collision-free: the arm's clearance in the world (every link against the
// obstacles and, as the world's self pairs say, against the arm's own links)
// above a minimum.

#include <string>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/arm_collision.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/kinematics/position_ik.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/world.hpp"

namespace varm {

enum class CollisionFreeIkStatus {
  Clear,      ///< solved, and the clearance exceeds the minimum
  Collides,   ///< solved, but the arm meets something (or comes within the minimum)
  NotSolved,  ///< the IK did not reach the target
};
/// "clear", "collides", "not_solved".
std::string to_string(CollisionFreeIkStatus status);

struct CollisionFreeIkResult {
  CollisionFreeIkStatus status = CollisionFreeIkStatus::NotSolved;
  PositionIkResult ik;   ///< the IK's answer (q within the joint limits)
  /// Solved: the nearest pair at ik.q (its distance is the clearance).
  ArmClearance nearest;
  int solutions = 0;     ///< solve_from_seeds: solutions found (clear or not)
  int collided = 0;      ///< solve_from_seeds: of those, the ones that collide
  int seeds_tried = 0;   ///< solve_from_seeds: seeds the IK started from
};

/// "link 7 and obstacles[1] (clearance -3 mm)", "links 2 and 6 (clearance
/// 1 mm)": the pair of `c` (links and obstacles 1-based, as in messages).
std::string describe_pair(const ArmClearance& c);

/// Buffers sized once; the world (and what it refers to) must outlive it.
class CollisionFreeIk {
 public:
  /// `ik_arms`: the chain and points the IK solves for, its task with the
  /// rotation axes when targets have an orientation (Task::spatial_full,
  /// planar_xyphi); the clearance is that of the same chain in `world`
  /// (World::require_arm of the chain with the task [x, y, z] or [x, y]).
  /// `ik.max_restarts` random restarts from within solve(): 0 lets the
  /// caller choose every seed. Throws InputError for bad options or an arm
  /// that does not fit the world.
  CollisionFreeIk(const VirtualArms& ik_arms, const World& world, const PositionIkOptions& ik,
                  double min_clearance);

  /// The IK from `seed`, then the clearance of its solution.
  void solve(const IkTarget& target, const Eigen::VectorXd& seed, CollisionFreeIkResult& out);
  /// From `first` (empty: the middle of the limits), then from uniform random
  /// configurations within the limits (joints without limits in [-pi, pi],
  /// or [-1, 1] m), `max_seeds` in all, until a solution is clear or the
  /// deadline passes; the result is the clear one, else the last solution
  /// that collided (status Collides), else the last attempt (NotSolved).
  /// Counts in solutions, collided, seeds_tried; ik.iterations, restarts
  /// (seeds_tried - 1) and time_s of the whole search.
  CollisionFreeIkResult solve_from_seeds(const IkTarget& target, const Eigen::VectorXd& first, int max_seeds,
                                         unsigned random_seed, const Deadline& deadline = {});

  /// The nearest pair at q (the clearance check alone).
  ArmClearance nearest(const Eigen::VectorXd& q);
  /// nearest(q).distance > min_clearance.
  bool clear(const Eigen::VectorXd& q) { return nearest(q).distance > min_clearance_; }

  double min_clearance() const { return min_clearance_; }
  const VirtualArms& check_arms() const { return check_arms_; }
  PositionIk& ik() { return ik_; }

 private:
  VirtualArms check_arms_;  // the chain with the task [x, y, z] ([x, y]): what the world checks
  const World& world_;
  PositionIk ik_;
  double min_clearance_;
  KinematicsData kin_;
  WorldData data_;
};

}  // namespace varm
