#pragma once
// Scenes shared by the tests of the goal configurations, the global, hybrid
// and null-space planners: the paper's five-link arm with its nine points.

#include <Eigen/Core>

#include "support/sample_arms.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::test {

struct PlanningScene {
  VirtualArms arms;
  Obstacles obstacles;
  Eigen::VectorXd start;
  Eigen::Vector2d goal;
};

/// The goal behind a wall that the arm must reach around below (the start of
/// scenarios/deadlock.yaml, a shorter wall): the virtual-arm planner
/// deadlocks here, and a way exists.
inline PlanningScene deadlock_scene() {
  Eigen::VectorXd start(5);
  start << 1.6, -0.5, -0.5, -0.5, -0.5;
  return {VirtualArms(paper_arm(), paper_points(), Task::planar_xy()),
          Obstacles({Obstacle::segment({1.45, 0.2}, {1.45, 1.6})}), start, Eigen::Vector2d(1.65, 0.5)};
}

/// The paper's Fig. 6a (scenarios/fig6a.yaml): the virtual-arm planner reaches the goal.
inline PlanningScene easy_scene() {
  Eigen::VectorXd start = Eigen::VectorXd::Constant(5, 0.3);
  return {VirtualArms(paper_arm(), paper_points(), Task::planar_xy()),
          Obstacles({Obstacle::circle({0.6, 1.05}, 0.12), Obstacle::circle({0.55, 1.6}, 0.12)}), start,
          Eigen::Vector2d(0.3, 1.4)};
}

}  // namespace varm::test
