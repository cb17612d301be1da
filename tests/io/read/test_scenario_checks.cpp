#include "varm/io/read/scenario_checks.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "varm/error.hpp"
#include "varm/io/read/planner_io.hpp"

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

std::string planner_error_of(const Scenario& s, const Obstacles& o, const PlannerOptions& p = {}) {
  try {
    check_start_and_goal(s, o, {p.link_radius, p.self_collision}, p.check_resolution, p.goal_tolerance);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioChecks, AStartNoClearerThanTheCheckResolutionIsRefused) {
  // The arm lies along x; a disc 1 mm above it: free, but the final path check
  // (resolution 2 mm) could never pass.
  const Scenario s = scene("[0, 0, 0, 0]", "[0.5, 1.0]");
  const Obstacles close({Obstacle::circle({0.8, 0.101}, 0.1)});
  const std::string e = planner_error_of(s, close);
  EXPECT_NE(e.find("start (line 2)"), std::string::npos) << e;
  EXPECT_NE(e.find("check resolution"), std::string::npos) << e;
  EXPECT_NE(e.find("2 mm"), std::string::npos) << e;      // the resolution
  EXPECT_NE(e.find("obstacles[1]"), std::string::npos) << e;
  EXPECT_EQ(error_of(s, close), "");  // a simulation has no path check
  PlannerOptions fine;
  fine.check_resolution = 0.0005;
  EXPECT_EQ(planner_error_of(s, close, fine), "");
  EXPECT_EQ(planner_error_of(s, Obstacles({Obstacle::circle({0.8, 0.103}, 0.1)})), "");
}

// Issue 26, item 4: a goal near an obstacle or on it is the planner's
// question (answered by its status); only one inside an obstacle is refused.
TEST(ScenarioChecks, AGoalOnOrNearAnObstacleIsLeftToThePlannerOneInsideIsRefused) {
  const Scenario s = scene("[0.3, 0.3, 0.3, 0.3]", "[0.5, 1.0]");
  PlannerOptions thick;
  thick.link_radius = 0.05;
  // On a segment, on a polyline, on a circle's rim, 1 cm from a disc: with capsules of 5 cm too.
  for (const Obstacles& near :
       {Obstacles({Obstacle::circle({-1.0, -1.0}, 0.1), Obstacle::segment({0.4, 1.0}, {0.6, 1.0})}),
        Obstacles({Obstacle::polyline({{0.0, 1.2}, {0.5, 1.0}, {0.9, 1.3}})}),
        Obstacles({Obstacle::circle({0.5, 0.75}, 0.25)}), Obstacles({Obstacle::circle({0.5, 0.89}, 0.1)}),
        Obstacles({Obstacle::circle({0.5, 0.9}, 0.1)})}) {  // the last: on the rim but for rounding
    EXPECT_EQ(error_of(s, near), "");
    EXPECT_EQ(planner_error_of(s, near), "");
    EXPECT_EQ(planner_error_of(s, near, thick), "");
  }
  // Inside a square by 1 cm: refused, with the depth, never "-0 mm".
  const Obstacles square({Obstacle::polygon({{0.4, 0.6}, {0.6, 0.6}, {0.6, 1.01}, {0.4, 1.01}})});
  const std::string e = planner_error_of(s, square, thick);
  EXPECT_NE(e.find("goal (line 3)"), std::string::npos) << e;
  EXPECT_NE(e.find("10 mm inside obstacles[1]"), std::string::npos) << e;
  EXPECT_EQ(e.find("-0"), std::string::npos) << e;
  EXPECT_EQ(e.find("link radius"), std::string::npos) << e;
}

std::string coordinates(const Eigen::Vector2d& p) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", p.x(), p.y());
  return buf;
}

TEST(ScenarioChecks, AGoalAtFullStretchIsReachable) {
  // OMPL's KinematicChainBenchmark goal: the chain stretched straight, its
  // end-point summed link by link; rounding puts it a little beyond the reach.
  const std::string arm = "arm: {planar: {links: {count: 10, length: 0.1}}}\nstart: [0.1, 0, 0, 0, 0, 0, 0, 0, 0, 0]\n";
  auto stretched = [&](const std::string& goal) {
    return read_scenario(parse_document(arm + "goal: " + goal + "\n", "chain.yaml"), "chain.yaml");
  };
  double reach = 0;
  for (int i = 0; i < 10; ++i) reach += 0.1;  // as the check sums it
  int beyond = 0;
  for (int k = 0; k < 64; ++k) {
    const double a = 2 * EIGEN_PI * k / 64;
    Eigen::Vector2d g = Eigen::Vector2d::Zero();
    for (int i = 0; i < 10; ++i) g += 0.1 * Eigen::Vector2d(std::cos(a), std::sin(a));
    beyond += g.norm() > reach;
    EXPECT_EQ(planner_error_of(stretched(coordinates(g)), Obstacles()), "") << coordinates(g);
    EXPECT_EQ(error_of(stretched(coordinates(g)), Obstacles()), "") << coordinates(g);
  }
  EXPECT_GT(beyond, 0);  // some of them do lie beyond the reach
  // The 2.5e-13 m beyond, and up to the goal tolerance beyond: within reach.
  const PlannerOptions o;
  EXPECT_EQ(planner_error_of(stretched("[1.00000000000025, 0]"), Obstacles()), "");
  EXPECT_EQ(planner_error_of(stretched("[1.0049, 0]"), Obstacles()), "");
  const std::string e = planner_error_of(stretched("[1.0051, 0]"), Obstacles());
  EXPECT_NE(e.find("goal"), std::string::npos) << e;
  EXPECT_NE(e.find("goal tolerance"), std::string::npos) << e;
  EXPECT_EQ(o.goal_tolerance, 0.005);
}

TEST(ScenarioChecks, ACheckResolutionBelowWhatTheArmAllowsIsRefused) {
  const std::string text =
      "arm: {planar: {links: {count: 1, length: 1.0}}}\nstart: [0]\ngoal: [0, 1]\n"
      "obstacles: [{circle: {center: [0.5, 0.5], radius: 1e-6}}]\nplanner: {check_resolution: 1e-17}\n";
  const Scenario s = read_scenario(parse_document(text, "tiny.yaml"), "tiny.yaml");
  const PlannerOptions o = s.planner.local;
  const std::string e = planner_error_of(s, Obstacles({Obstacle::circle({0.5, 0.5}, 1e-6)}), o);
  EXPECT_NE(e.find("planner.check_resolution"), std::string::npos) << e;
  EXPECT_NE(e.find("at least"), std::string::npos) << e;
}

}  // namespace
}  // namespace varm::io
