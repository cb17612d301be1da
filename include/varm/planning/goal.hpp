#pragma once
// What a plan is to reach (OMPL's GoalRegion, GoalStates): the tip at a
// point, the tip frame at a pose within tolerances, a joint configuration
// within a tolerance, or any one of several such targets. Every planner takes
// a Goal; the result names the target reached (goal_index) and its errors,
// measured at the last waypoint by goal_error, which runs its own forward
// kinematics (not a planner's buffers).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/model/virtual_arms.hpp"

namespace varm {

enum class GoalKind { Point, Pose, Joints };
/// "point", "pose", "joints".
std::string to_string(GoalKind kind);

/// One target. Positions and orientations are of the tip frame (the actual
/// end-point's, Chain::tip), in the world (base) frame.
struct GoalTarget {
  GoalKind kind = GoalKind::Point;
  /// Point, Pose: the tip's position, m (planar arms: z = 0, not used).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  /// Pose: the tip frame's rotation, orthonormal (planar arms: about z only).
  Eigen::Matrix3d orientation = Eigen::Matrix3d::Identity();
  /// Joints: m joint values (rad or m).
  Eigen::VectorXd joints;
  /// m, > 0: Point: unset means the planner's goal_tolerance; Pose: default 1 mm.
  std::optional<double> position_tolerance;
  double orientation_tolerance = 0.01;  ///< rad, > 0 (Pose)
  double joint_tolerance = 0.001;       ///< rad or m, > 0 (Joints): max |q_k - goal_k|
};

/// A set of targets of which reaching any one is enough; the common case
/// holds one.
class Goal {
 public:
  Goal() = default;
  explicit Goal(std::vector<GoalTarget> targets) : targets_(std::move(targets)) {}
  static Goal point(const Eigen::Vector3d& position);
  static Goal point(const Eigen::Vector3d& position, double tolerance);
  static Goal pose(const Eigen::Vector3d& position, const Eigen::Matrix3d& orientation,
                   double position_tolerance = 0.001, double orientation_tolerance = 0.01);
  static Goal joints(const Eigen::VectorXd& q, double tolerance = 0.001);

  const std::vector<GoalTarget>& targets() const { return targets_; }
  int size() const { return static_cast<int>(targets_.size()); }
  bool empty() const { return targets_.empty(); }
  const GoalTarget& operator[](int i) const { return targets_[static_cast<size_t>(i)]; }
  /// One point target without its own tolerance: the paper's goal.
  bool is_single_point() const;
  bool has(GoalKind kind) const;

 private:
  std::vector<GoalTarget> targets_;
};

/// Throws InputError naming `field` (a single target) or, in a set of
/// several, "goals[i]" (`field`[i] for another field) unless the goal suits the arm: at least one target, finite
/// values, positions within kMaxCoordinate (input_limits.hpp), an orthonormal
/// right-handed orientation (planar arms: a rotation about z), m joint
/// values within the joint limits, tolerances > 0.
void validate(const Goal& goal, const VirtualArms& arms, const std::string& field = "goal");

/// The errors of a configuration against one target.
struct GoalError {
  /// m: |tip - position| (Point, Pose); Joints: |tip - tip at the goal
  /// configuration|. Planar arms: in x, y.
  double end_error = 0.0;
  /// rad: the angle of R_goal R_tip^T (Pose; Joints: against the tip's
  /// orientation at the goal configuration); NaN for a point target.
  double orientation_error = std::numeric_limits<double>::quiet_NaN();
  /// Joints: max_k |q_k - goal_k| (a revolute joint without limits modulo
  /// 2 pi); NaN otherwise.
  double joint_error = std::numeric_limits<double>::quiet_NaN();
  bool met = false;  ///< within the target's tolerances
};

/// The errors at q by a forward kinematics of its own. `point_tolerance`:
/// a point target's tolerance when it has none. Allocates.
GoalError goal_error(const VirtualArms& arms, const GoalTarget& target, const Eigen::VectorXd& q,
                     double point_tolerance);

/// The target met at q (the first such), else the one nearest (the least
/// end_error for Point/Pose, joint_error for Joints, normalised by their
/// tolerances).
struct GoalMatch {
  int index = -1;
  GoalError error;
  bool met() const { return error.met; }
};
GoalMatch match_goal(const VirtualArms& arms, const Goal& goal, const Eigen::VectorXd& q, double point_tolerance);

}  // namespace varm
