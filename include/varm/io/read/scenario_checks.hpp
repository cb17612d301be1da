#pragma once
// Checks of a scenario's start and goal against its obstacles, made when the
// file is read: a start in collision, a goal inside an obstacle or out of the
// arm's reach are mistakes in the file (exit 2), not outcomes of a run.

#include "varm/geometry/collision.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/geometry/obstacles.hpp"

namespace varm::io {

/// Throws InputError naming "start" when the start configuration collides with
/// an obstacle or (options.self_collision) with itself, or (check_resolution
/// > 0) has a clearance at or below check_resolution, so that the final path
/// check could never pass; "planner.check_resolution" (when > 0) below
/// min_check_resolution(arms); and "goal" when the goal lies inside an
/// obstacle (signed distance < 0: the end-point is the end of the last link,
/// within its own capsule; near or on an obstacle is the planner's question,
/// answered by its status) or farther from the base than
/// the arm reaches plus goal_tolerance (planar arms: the sum of link lengths
/// and origin offsets; 1e-12 of it is allowed for rounding).
void check_start_and_goal(const Scenario& scenario, const Obstacles& obstacles, const CollisionOptions& options,
                          double check_resolution = 0.0, double goal_tolerance = 0.0);

/// Throws InputError naming `goal` when the goal lies beyond the arm's
/// reach: the sum of the link lengths and of the translations between the
/// joints and the tip (no configuration reaches farther). Arms with a
/// prismatic joint are not checked.
void check_spatial_goal(const Scenario& scenario);

}  // namespace varm::io
