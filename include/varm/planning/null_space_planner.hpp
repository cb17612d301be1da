#pragma once
// The classical null-space method of obstacle avoidance (Maciejewski and
// Klein, 1985), a baseline for the virtual-arm planner: the end-point's motion
// toward the goal is the primary task, and the arm's point nearest an
// obstacle (or another link) is pushed away through the null space of the
// end-point's Jacobian:
//   dq = Je^+ dxe + [Jo (I - Je^+ Je)]^+ (dxo - Jo Je^+ dxe)
// with the pseudo-inverses of Eigen's complete orthogonal decomposition.

#include <limits>

#include <Eigen/Core>

#include "varm/geometry/collision.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/planning/planner.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

struct NullSpaceOptions {
  double step = 0.015;                ///< m, > 0: the end-point's desired displacement per step
  double max_point_step = 0.03;       ///< m, > 0: the step is scaled so that no point moves more (first order)
  double activation_distance = 0.12;  ///< m, > 0: d0; nearer obstacles are avoided
  /// > 0: the nearest point's desired displacement away is gain * step * (d0 - d) / d0.
  double gain = 2.0;
  double goal_tolerance = 0.005;      ///< m, > 0
  double margin = 0.01;               ///< m, >= 0: a step whose clearance falls below this and below the last is halved
  int max_steps = 1000;               ///< >= 1
  int max_halvings = 4;               ///< >= 0: then Collision
  int deadlock_steps = 60;            ///< >= 1: no progress over this many steps is Deadlock
  double deadlock_progress = 0.002;   ///< m, >= 0
  bool self_collision = true;
  double link_radius = 0.0;           ///< m, >= 0
  double check_resolution = 0.002;    ///< m, > 0: of the final path check
  double max_joint_step = 1.5707963267948966;  ///< rad, > 0: the largest joint step |dq|_inf (scaled down beyond it)
};

/// The same limits, tolerances and collision model as the virtual-arm
/// planner's options (activation distance = search radius).
NullSpaceOptions null_space_options(const PlannerOptions& planner);

/// Throws InputError naming "null_space.<name>" for a value out of range.
void validate(const NullSpaceOptions& options);

/// The step at the configuration whose kinematics `now` holds
/// (compute_kinematics), with `nearest` its pair from World's arm_nearest
/// (planar: z = 0) and `dim` task rows per point (2: planar, 3: spatial): the
/// end-point's desired displacement (step toward the goal) through Je^+,
/// plus the nearest point's push away (when nearer than the activation
/// distance) through the null space of Je, so Je dq is unchanged by it.
/// Before the scaling to max_point_step. Allocates.
Eigen::VectorXd null_space_step(const VirtualArms& arms, const KinematicsData& now, const ArmClearance& nearest,
                                const Eigen::Vector3d& goal, int dim, const NullSpaceOptions& options);

/// Plans from `start` toward the end-point `goal`; the result and its
/// statuses are those of the virtual-arm planner's plan() (Reached only when
/// the final path check passes; `deadline` bounds everything, final check
/// included: TimeLimit when it binds). Throws InputError as plan() does. In
/// any world (a planar one with its own link radius and self-collision: the
/// options' are not used; a spatial one with its collision model).
PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Eigen::Vector3d& goal, const NullSpaceOptions& options = {},
                           const Deadline& deadline = {});
/// To any goal kind (goal.hpp): a pose target's primary task is the tip's
/// pose error (position and rotation rows, each limited per step: step, and
/// step / activation_distance rad); a joint target's the tip's pose at the
/// goal configuration, the posture toward it in what the primary and the
/// obstacle tasks leave, and a final joint-space step once the tip is within
/// `step` (and one rotation step) of that pose and the piece check finds the
/// motion clear; several targets as plan() of planner.hpp, which see for the result.
PlanResult plan_null_space(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                           const Goal& goal, const NullSpaceOptions& options = {}, const Deadline& deadline = {});

}  // namespace varm
