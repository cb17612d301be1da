#pragma once
// Checks of a scenario's start and goal against its obstacles, made when the
// file is read: a start in collision, a goal inside an obstacle or out of the
// arm's reach are mistakes in the file (exit 2), not outcomes of a run.

#include "varm/collision.hpp"
#include "varm/io/scenario.hpp"
#include "varm/obstacles.hpp"

namespace varm::io {

/// Throws InputError naming "start" when the start configuration collides with
/// an obstacle or (options.self_collision) with itself, and "goal" when the
/// goal lies inside or on a circle or polygon or farther from the base than
/// the arm reaches (planar arms: the sum of link lengths and origin offsets).
void check_start_and_goal(const Scenario& scenario, const Obstacles& obstacles,
                          const CollisionOptions& options);

}  // namespace varm::io
