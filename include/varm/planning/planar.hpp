#pragma once
// Planar shorthands: the planning functions with planar obstacles and an
// (x, y) goal in place of a World and a 3D goal. Each is a forwarder (no
// logic of its own): the world is World(obstacles, collision options of the
// call's own options), the goal (x, y, 0). The planners themselves take a
// World only.

#include <vector>

#include <Eigen/Core>

#include "varm/geometry/collision.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/end_point_bound.hpp"
#include "varm/planning/global_planner.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/path_shortening.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/world.hpp"

namespace varm {

/// The planar world the planner's options describe for `obstacles` (their
/// link radius and self-collision switch).
inline World planar_world(const Obstacles& obstacles, const PlannerOptions& options) {
  return World(obstacles, {options.link_radius, options.self_collision});
}
/// (x, y, 0).
inline Eigen::Vector3d planar_goal(const Eigen::Vector2d& goal) { return {goal.x(), goal.y(), 0.0}; }

inline PlanResult plan(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                       const Eigen::Vector2d& goal, const PlannerOptions& options = {},
                       const Deadline& deadline = {}) {
  return plan(arms, planar_world(obstacles, options), start, planar_goal(goal), options, deadline);
}

inline void plan_point_motion(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::Vector2d& goal,
                              const PlannerOptions& options, PlannerWorkspace& ws, int i) {
  plan_point_motion(arms, planar_world(obstacles, options), planar_goal(goal), options, ws, i);
}

inline StepResult planner_step(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::Vector2d& goal,
                               const PlannerOptions& options, PlannerWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                               const Deadline& deadline = {}) {
  return planner_step(arms, planar_world(obstacles, options), planar_goal(goal), options, ws, q, deadline);
}

inline PlanResult plan_null_space(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                                  const Eigen::Vector2d& goal, const NullSpaceOptions& options = {},
                                  const Deadline& deadline = {}) {
  return plan_null_space(arms, World(obstacles, {options.link_radius, options.self_collision}), start,
                         planar_goal(goal), options, deadline);
}

inline Eigen::VectorXd null_space_step(const VirtualArms& arms, const KinematicsData& now, const Clearance& nearest,
                                       const Eigen::Vector2d& goal, const NullSpaceOptions& options) {
  return null_space_step(arms, now, to_3d(nearest), planar_goal(goal), 2, options);
}

inline HybridResult plan_hybrid(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                                const Eigen::Vector2d& goal, const HybridOptions& options = {},
                                const Deadline& deadline = {}) {
  return plan_hybrid(arms, planar_world(obstacles, options.local), start, planar_goal(goal), options, deadline);
}

inline GlobalPlanResult plan_global(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& start,
                                    const std::vector<Eigen::VectorXd>& goals,
                                    const GlobalPlannerOptions& options = {}, unsigned seed = 1,
                                    const Deadline& deadline = {}) {
  return plan_global(arms, World(obstacles, options.check.collision), start, goals, options, seed, deadline);
}

inline GoalConfigurations goal_configurations(const VirtualArms& arms, const Obstacles& obstacles,
                                              const Eigen::VectorXd& start, const Eigen::Vector2d& goal,
                                              const GoalConfigurationOptions& options = {},
                                              const Deadline& deadline = {}) {
  return goal_configurations(arms, World(obstacles, options.collision), start, planar_goal(goal), options, deadline);
}

inline ShorteningResult shorten_path(const VirtualArms& arms, const Obstacles& obstacles,
                                     const std::vector<Eigen::VectorXd>& path, const ShorteningOptions& options = {},
                                     const Deadline& deadline = {}) {
  return shorten_path(arms, World(obstacles, options.check.collision), path, options, deadline);
}

inline PathCheckResult check_path(const VirtualArms& arms, const Obstacles& obstacles,
                                  const std::vector<Eigen::VectorXd>& path, const PathCheckOptions& options = {},
                                  const Deadline& deadline = {}) {
  return check_path(arms, World(obstacles, options.collision), path, options, deadline);
}

/// Allocates nothing (a planar world's WorldData is empty).
inline PieceCheckResult check_piece(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& a,
                                    const Eigen::VectorXd& b, double clearance_a, const PathCheckOptions& options,
                                    bool stop_at_failure, KinematicsData& data, Eigen::VectorXd& q,
                                    const Deadline& deadline = {}) {
  const World world(obstacles, options.collision);
  WorldData wd(world);
  return check_piece(arms, world, a, b, clearance_a, options, stop_at_failure, data, wd, q, deadline);
}

inline double configuration_clearance(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& q,
                                      const PathCheckOptions& options, KinematicsData& data) {
  const World world(obstacles, options.collision);
  WorldData wd(world);
  return configuration_clearance(arms, world, q, data, wd);
}

inline double end_point_bound(const Obstacles& obstacles, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                              const EndPointBoundOptions& options = {}, const Deadline& deadline = {}) {
  return end_point_bound(World(obstacles, {}), planar_goal(from), planar_goal(to), options, deadline);
}

}  // namespace varm
