#include "varm/io/read/scenario_checks.hpp"

#include <algorithm>
#include <string>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm::io {
namespace {

// "obstacles[2]" or "link 3" (1-based): what link `c.link` meets.
std::string partner_of(const Clearance& c) {
  return c.obstacle >= 0 ? "obstacles[" + std::to_string(c.obstacle + 1) + "]"
                         : "link " + std::to_string(c.other_link + 1);
}

}  // namespace

// resolution 0: only a collision is refused; goal_tolerance: the slack of
// the reach (besides a relative 1e-12 for the rounding of the file's numbers).
void check_start_and_goal(const Scenario& scenario, const Obstacles& obstacles, const CollisionOptions& options,
                          double resolution, double goal_tolerance) {
  const VirtualArms& arms = scenario.arms;
  const FieldPlace& start = scenario.start_field;
  const FieldPlace& goal = scenario.goal_field;
  if (resolution > 0) {
    const double lowest = min_check_resolution(arms);
    if (!(resolution >= lowest)) {
      const std::string expected = "at least " + format_length(lowest) + " for this arm (1e-9 of its size)";
      if (scenario.planner.sets("check_resolution"))
        scenario.planner.keys.at("check_resolution").fail(expected, format_number(resolution));
      throw InputError("planner.check_resolution", expected, format_number(resolution));
    }
  }
  KinematicsData data(arms);
  compute_positions(arms, scenario.start, data);
  const Clearance c = arm_clearance(arms, obstacles, data, options);
  if (c.distance <= 0)
    start.fail("a start configuration free of collisions",
               "link " + std::to_string(c.link + 1) + " meeting " + partner_of(c));
  // The final path check passes only above its resolution: such a start can never pass it.
  if (c.distance <= resolution)
    start.fail("a start whose clearance is above the check resolution (planner.check_resolution, " +
                   format_length(resolution) + ")",
               "clearance " + format_length(c.distance) + " (link " + std::to_string(c.link + 1) + " to " +
                   partner_of(c) + ")");
  // Pose, joint and several targets are the planners' to check (goal.hpp).
  if (!scenario.plan_goal.is_single_point()) return;
  // The end-point is the end of the last link, inside its capsule: a goal
  // inside an obstacle is refused; near or on one (within the rounding of
  // the arm's size) it is the planner's question.
  const double rounding = min_check_resolution(arms);
  for (int j = 0; j < obstacles.size(); ++j) {
    const double d = point_distance(obstacles[j], scenario.goal).distance;
    if (d < -rounding)
      goal.fail("a goal outside every obstacle (the end-point is on the last link)",
                "a point " + format_length(-d) + " inside obstacles[" + std::to_string(j + 1) + "]");
  }
  // Reach of a revolute chain; prismatic joints have no fixed reach.
  double reach = 0;
  const Chain& chain = arms.chain();
  for (int k = 0; k < chain.dof(); ++k) {
    if (chain.link(k).joint == JointType::Prismatic) return;
    reach += chain.link(k).length + chain.link(k).origin.translation().norm();
  }
  reach += chain.tip().translation().norm();
  const double d = (scenario.goal - chain.base().translation().head<2>()).norm();
  // Reached within the goal tolerance: a goal at full stretch lies beyond the
  // reach by rounding, and one up to the tolerance beyond it can be reached.
  if (d > reach + std::max(goal_tolerance, 1e-12 * reach))
    goal.fail("a goal within the arm's reach (" + format_length(reach) + " from the base" +
                  (goal_tolerance > 0 ? " plus the goal tolerance, " + format_length(goal_tolerance) : std::string()) +
                  ")",
              "one " + format_length(d) + " away");
}

void check_spatial_goal(const Scenario& scenario) {
  if (!scenario.plan_goal.is_single_point()) return;  // the planners check other goals
  const Chain& chain = scenario.arms.chain();
  double reach = chain.tip().translation().norm();
  for (const LinkSpec& l : chain.links()) {
    if (l.joint == JointType::Prismatic) return;
    reach += l.length + l.origin.translation().norm();
  }
  const double d = (scenario.goal_point - chain.base().translation()).norm();
  if (d > reach * (1 + 1e-12))
    scenario.goal_field.fail("a goal within the arm's reach (" + format_length(reach) + " from the base)",
                                        "one " + format_length(d) + " away");
}

}  // namespace varm::io
