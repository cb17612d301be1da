#include "varm/io/scenario_checks.hpp"

#include <string>

#include "varm/kinematics.hpp"

namespace varm::io {

void check_start_and_goal(const Scenario& scenario, const Obstacles& obstacles,
                          const CollisionOptions& options) {
  const VirtualArms& arms = scenario.arms;
  const Field start = scenario.root.optional("start");
  const Field goal = scenario.root.optional("goal");
  KinematicsData data(arms);
  compute_positions(arms, scenario.start, data);
  const Clearance c = arm_clearance(arms, obstacles, data, options);
  if (c.distance <= 0) {
    const std::string what =
        c.obstacle >= 0 ? "obstacles[" + std::to_string(c.obstacle + 1) + "]"
                        : "link " + std::to_string(c.other_link + 1);
    start.fail("a start configuration free of collisions",
               "link " + std::to_string(c.link + 1) + " meeting " + what);
  }
  for (int j = 0; j < obstacles.size(); ++j)
    if (contains(obstacles[j], scenario.goal))
      goal.fail("a goal outside every obstacle", "a point inside obstacles[" + std::to_string(j + 1) + "]");
  // Reach of a revolute chain; prismatic joints have no fixed reach.
  double reach = 0;
  const Chain& chain = arms.chain();
  for (int k = 0; k < chain.dof(); ++k) {
    if (chain.link(k).joint == JointType::Prismatic) return;
    reach += chain.link(k).length + chain.link(k).origin.translation().norm();
  }
  const double d = (scenario.goal - chain.base().translation().head<2>()).norm();
  if (d > reach)
    goal.fail("a goal within the arm's reach (" + format_number(reach) + " m from the base)",
              "one " + format_number(d) + " m away");
}

}  // namespace varm::io
