#pragma once
// Goal configurations for a point goal: the end-point goal is a point, not a
// configuration, so a joint-space planner needs joint values that put the
// end-point there. They come from the virtual-arm inverse kinematics (eq. 13,
// the minimum-norm step of the end-point alone) iterated from several seeds:
// the start, the start perturbed, and uniform random configurations. Only
// collision-free results are kept. Each result is then brought near the
// start in joint space, as the same end-point allows: every revolute joint by
// whole turns to the angle nearest the start's that its limits allow (a UR5
// wrist at -5.3 rad is at 0.98 rad too, when the start has it at -0.07), and
// the joints the end-point leaves free pulled toward the start's in the
// end-point's null space (eq. 12, u = the start minus q), and the
// configurations come nearest the start first. Revolute joints without
// limits are periodic: the configurations lie in [-pi, pi] (wrap_angles),
// whatever the period of the start (the global planner takes each in the
// start's period, nearest_turns).
// For any goal (goal.hpp): a point target as above; a pose target through
// the inverse kinematics with orientation (collision_free_ik.hpp, the
// solver of `varm ik`) from the same seeds, kept when collision-free and
// brought near the start by whole turns (no null-space pull: a 7-joint arm
// keeps one free joint at a pose, and the pull would have to hold the
// orientation too); a joint target is its own configuration, refused when it
// collides.

#include <vector>

#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/goal.hpp"
#include "varm/planning/world.hpp"

namespace varm {

struct GoalConfigurationOptions {
  int count = 6;              ///< configurations wanted (>= 1)
  int max_seeds = 60;         ///< seeds tried at most (>= 1): the start first, then random ones
  unsigned seed = 1;          ///< of the random seeds
  int max_iterations = 60;    ///< IK iterations per seed (>= 1)
  double tolerance = 0.002;   ///< m: the end-point is this close to the goal (> 0)
  double max_step = 0.1;      ///< m: the end-point's desired displacement per iteration (> 0)
  /// m: a kept configuration's clearance exceeds this (> 0); above the final
  /// path check's resolution, so that the check accepts it.
  double min_clearance = 0.004;
  /// m, >= 0: a joint target's configuration is refused (InputError naming
  /// "goal") when its clearance is at most this: in collision, or nearer than
  /// the final path check certifies (its resolution).
  double joint_min_clearance = 0.002;
  /// rad: kept configurations differ by more than this in some joint (>= 0).
  double min_separation = 0.05;
  /// >= 0 (0: off): iterations of the null-space pull toward the start after
  /// a seed's IK converged (eq. 12 with u = start - q, at most 0.25 rad per
  /// joint and iteration, the end-point held at the goal). After iterations
  /// 1, 2, 4, 8, ... and the last, the pulled configuration is checked: the last one within
  /// tolerance, clear and nearer the start replaces the converged one, and
  /// the pull stops at the first that collides (near the start often means
  /// in the fixture the goal lies in).
  int posture_iterations = 30;
  /// >= 0 (0: off): a seed whose end-point error has not fallen by 1 % in
  /// this many iterations is given up (stuck at a joint limit, a singularity,
  /// or out of reach from its branch), before max_iterations.
  int stall_iterations = 8;
  /// In space, the IK's step as J^T (J J^T)^-1 (dX* - J u) + u where J J^T is
  /// well conditioned and the step within its bounds (the solver's step
  /// there, eq. 11-13, up to rounding); the solver otherwise.
  bool fast_step = true;
  /// In space, with the world's sphere model: the clearance tests ask the
  /// float spheres first (what they accept the exact test accepts too), the
  /// exact clearance decides the rest. The same answers, in less time.
  bool screen = true;
  /// Extra seeds tried first (e.g. where a local planner stopped), each m values.
  std::vector<Eigen::VectorXd> extra_seeds;
  CollisionOptions collision;
  /// The IK step's solver; its `limits` say how the joint limits hold in it.
  SolverOptions solver;
};

/// Throws InputError naming "goals.<name>" for a value out of range.
void validate(const GoalConfigurationOptions& options);

struct GoalConfigurations {
  std::vector<Eigen::VectorXd> configurations;  ///< collision-free, end-point within tolerance
  /// Parallel to configurations: the goal's target each one serves (the
  /// Goal overload; 0 for the point overloads).
  std::vector<int> target_index;
  int seeds_tried = 0;
  int converged = 0;   ///< seeds whose IK reached the goal (colliding or not)
  double time_ms = 0;  ///< wall time
  bool time_limited = false;  ///< the deadline ended the search before its seeds did
};

/// q with every revolute joint without limits brought to [-pi, pi]
/// (std::remainder by 2 pi, exact); other joints as they are. The same
/// arm configuration: what the joint-space planners search in.
Eigen::VectorXd wrap_angles(const Chain& chain, const Eigen::VectorXd& q);

/// q with every revolute joint moved by whole turns (2 pi k) to the value
/// nearest to[k] that its limits allow (any, for a joint without limits);
/// other joints as they are. The same arm configuration.
Eigen::VectorXd nearest_turns(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& to);

/// Up to options.count configurations of m joint values (within the joint
/// limits when the chain has them; otherwise angles in [-pi, pi]) whose
/// end-point is within `tolerance` of `goal`. Throws InputError for a start of
/// the wrong size, a non-finite goal, a task that does not fit the world or
/// bad options. Ordered by joint-space distance to the start (nearest first;
/// whole turns of joints without limits do not count). In any world
/// (options.collision is not used: the world has its own); the goal's z is
/// not used in a planar one. For a spatial arm the tip's [x, y, z].
/// `deadline` is an outer bound: no iteration starts after it
/// (GoalConfigurations::time_limited). The seeds and iterations, not the
/// time, end the search otherwise, so a seed gives the same result whatever
/// the load.
GoalConfigurations goal_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                                       const Eigen::Vector3d& goal, const GoalConfigurationOptions& options = {},
                                       const Deadline& deadline = {});
/// Throws InputError naming "goal" ("goals[i]" in a set) for the first joint
/// target whose configuration collides or lies within `min_clearance` of
/// something (the pair named, 1-based).
void require_clear_joint_targets(const VirtualArms& arms, const World& world, const Goal& goal,
                                 double min_clearance);

/// For every target of `goal`, in order (target_index says which): a point
/// target as the overload above (to its own position_tolerance's half when
/// it has one, if that is tighter than options.tolerance); a pose target up
/// to options.count configurations whose tip meets the pose (position and
/// orientation within a tenth of the target's tolerances, at most 1e-5),
/// collision-free (clearance > min_clearance), from the same seeds (each
/// one attempt of options.max_iterations), nearest the start first; a joint
/// target its configuration as given. Throws InputError naming "goal" for a
/// goal that does not suit the arm (validate) and for a joint target whose
/// configuration collides or lies within joint_min_clearance of something
/// ("goal[i]" in a set).
GoalConfigurations goal_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                                       const Goal& goal, const GoalConfigurationOptions& options = {},
                                       const Deadline& deadline = {});

}  // namespace varm
