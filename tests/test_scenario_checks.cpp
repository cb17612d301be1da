#include "varm/io/scenario_checks.hpp"

#include <gtest/gtest.h>

#include "varm/error.hpp"

namespace varm::io {
namespace {

Scenario scene(const std::string& start, const std::string& goal) {
  const std::string text = "arm: {planar: {links: {count: 4, length: 0.4}}}\nstart: " + start +
                           "\ngoal: " + goal + "\n";
  return read_scenario(parse_document(text, "scene.yaml"), "scene.yaml");
}

std::string error_of(const Scenario& s, const Obstacles& o, const CollisionOptions& c = {}) {
  try {
    check_start_and_goal(s, o, c);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioChecks, AcceptsAFreeStartAndAReachableGoal) {
  const Obstacles o({Obstacle::circle({-1.0, 1.0}, 0.1)});
  EXPECT_EQ(error_of(scene("[0.3, 0.3, 0.3, 0.3]", "[0.5, 1.0]"), o), "");
}

TEST(ScenarioChecks, StartTouchingAnObstacleOrItself) {
  // The first link runs along x from the base: a circle on it is hit.
  const Obstacles on_link({Obstacle::circle({0.2, 0.0}, 0.05)});
  const std::string e = error_of(scene("[0, 0.3, 0.3, 0.3]", "[0.5, 1.0]"), on_link);
  EXPECT_NE(e.find("start (line 2)"), std::string::npos) << e;
  EXPECT_NE(e.find("obstacles[1]"), std::string::npos) << e;
  // Folded back on itself: links 1 and 3 cross.
  const Scenario folded = scene("[0, 3.0, 3.0, 0]", "[0.5, 1.0]");
  EXPECT_NE(error_of(folded, Obstacles()).find("free of collisions"), std::string::npos);
  EXPECT_EQ(error_of(folded, Obstacles(), {0.0, false}), "");  // self-collision off
}

TEST(ScenarioChecks, GoalInsideAnObstacleOrOutOfReach) {
  const Obstacles around_goal({Obstacle::circle({0.5, 1.0}, 0.1)});
  EXPECT_NE(error_of(scene("[0.3, 0.3, 0.3, 0.3]", "[0.5, 1.0]"), around_goal).find("inside obstacles[1]"),
            std::string::npos);
  // Reach 1.6 m: 1.59 m is accepted, 1.61 m is not.
  EXPECT_EQ(error_of(scene("[0.3, 0.3, 0.3, 0.3]", "[1.59, 0]"), Obstacles()), "");
  EXPECT_NE(error_of(scene("[0.3, 0.3, 0.3, 0.3]", "[1.61, 0]"), Obstacles()).find("reach"),
            std::string::npos);
}

}  // namespace
}  // namespace varm::io
