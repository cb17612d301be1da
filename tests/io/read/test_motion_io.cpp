// Moving obstacles in a scenario's `obstacles:`: `velocity:` or `path:` in a
// 3D shape's mapping and in a planar circle's (beside a polygon's, segment's
// or polyline's list), a path placing its obstacle at the path's position at
// t = 0, one motion per obstacle in Scenario::motions, and errors naming the
// field and the line.

#include "varm/io/read/motion_io.hpp"

#include <string>

#include <gtest/gtest.h>

#include "support/io_section.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/shapes_io.hpp"

namespace varm {
namespace {

using Eigen::Vector3d;

Shapes motion_io_test_shapes(const std::string& text, ObstacleMotions* motions) {
  const io::Field f = io::parse_document(text, "test").required("obstacles", "obstacles");
  return motions ? io::read_shapes_and_motions(f, "", *motions) : io::read_shapes(f);
}
Obstacles motion_io_test_obstacles(const std::string& text, ObstacleMotions* motions) {
  const io::Field f = io::parse_document(text, "test").required("obstacles", "obstacles");
  return motions ? io::read_obstacles_and_motions(f, *motions) : io::read_obstacles(f);
}
std::string motion_io_test_error3(const std::string& text) {
  ObstacleMotions motions;
  return test::input_error_of([&] { motion_io_test_shapes(text, &motions); });
}
std::string motion_io_test_error2(const std::string& text) {
  ObstacleMotions motions;
  return test::input_error_of([&] { motion_io_test_obstacles(text, &motions); });
}

TEST(MotionIo, ReadsVelocitiesAndPathsOfEverySpatialKind) {
  ObstacleMotions motions;
  const Shapes shapes = motion_io_test_shapes(
      "obstacles:\n"
      "  - {sphere: {center: [0.5, -0.6, 0.4], radius: 0.1, velocity: [0, 0.5, 0]}}\n"
      "  - {box: {center: [9, 9, 9], size: [0.1, 0.2, 0.3], path: [[1, 0.4, 0, 0.2], [2, 0.4, 0.5, 0.2], [3, 0, 0.5, 0.2]]}}\n"
      "  - {capsule: {a: [0, 0, 0], b: [0, 0, 0.2], radius: 0.05}}\n"
      "  - {ground: {z: 0, velocity: [0, 0, -0.1]}}\n"
      "  - {mesh: {vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]], path: [[0, 1, 1, 1], [1, 2, 1, 1]]}}\n"
      "  - {ground: }\n",
      &motions);
  ASSERT_EQ(shapes.size(), 6);
  ASSERT_EQ(motions.size(), 6);
  EXPECT_TRUE(motions.any_moving());
  EXPECT_EQ(motions[0].kind, MotionKind::Velocity);
  EXPECT_EQ(motions[0].velocity, Vector3d(0, 0.5, 0));
  EXPECT_EQ(shapes[0].center(), Vector3d(0.5, -0.6, 0.4));  // a velocity moves it from where it is
  // A path: built where the path is at t = 0 (its first point: it starts at 1 s).
  EXPECT_EQ(motions[1].kind, MotionKind::Path);
  EXPECT_EQ(motions[1].times.size(), 3u);
  EXPECT_TRUE(shapes[1].center().isApprox(Vector3d(0.4, 0, 0.2)));
  EXPECT_TRUE(motions[1].displacement(2.0).isApprox(Vector3d(0, 0.5, 0)));
  EXPECT_FALSE(motions[2].moves());
  EXPECT_EQ(motions[3].velocity, Vector3d(0, 0, -0.1));
  // A mesh's reference point is its vertex centroid.
  EXPECT_TRUE(reference_point(shapes[4]).isApprox(Vector3d(1, 1, 1)));
  EXPECT_FALSE(motions[5].moves());
}

TEST(MotionIo, ANoMotionSceneHasAllStillMotions) {
  ObstacleMotions motions;
  const Shapes shapes = motion_io_test_shapes("obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1}}\n", &motions);
  EXPECT_EQ(motions.size(), 1);
  EXPECT_FALSE(motions.any_moving());
}

TEST(MotionIo, WithoutMotionsTheKeysAreUnknown) {
  // The readers of attached objects and of other shape lists take no motion.
  const std::string m = test::input_error_of(
      [] { motion_io_test_shapes("obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, velocity: [1, 0, 0]}}\n", nullptr); });
  EXPECT_NE(m.find("obstacles[1].sphere.velocity"), std::string::npos) << m;
  const std::string p = test::input_error_of(
      [] { motion_io_test_obstacles("obstacles:\n  - {circle: {center: [0, 0], radius: 1, velocity: [1, 0]}}\n", nullptr); });
  EXPECT_NE(p.find("obstacles[1].circle.velocity"), std::string::npos) << p;
}

TEST(MotionIo, SpatialErrorsNameTheFieldAndTheLine) {
  const std::string back = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1}}\n"
      "  - {sphere: {center: [0, 0, 0], radius: 1, path: [[0, 0, 0, 0], [2, 1, 0, 0], [1, 2, 0, 0]]}}\n");
  EXPECT_NE(back.find("obstacles[2].sphere.path[3][1] (line 3)"), std::string::npos) << back;
  EXPECT_NE(back.find("times must increase"), std::string::npos) << back;
  const std::string nan = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, velocity: [0, .nan, 0]}}\n");
  EXPECT_NE(nan.find("obstacles[1].sphere.velocity"), std::string::npos) << nan;
  EXPECT_NE(nan.find("(line 2)"), std::string::npos) << nan;
  const std::string huge = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, velocity: [0, 2e7, 0]}}\n");
  EXPECT_NE(huge.find("obstacles[1].sphere.velocity (line 2)"), std::string::npos) << huge;
  const std::string size2 = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, velocity: [0, 1]}}\n");
  EXPECT_NE(size2.find("obstacles[1].sphere.velocity (line 2): expected 3 numbers"), std::string::npos) << size2;
  const std::string point = motion_io_test_error3(
      "obstacles:\n  - {box: {center: [0, 0, 0], size: [1, 1, 1],\n          path: [[0, 0, 0, 0], [1, 0, 0]]}}\n");
  EXPECT_NE(point.find("obstacles[1].box.path[2] (line 3)"), std::string::npos) << point;
  const std::string one = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, path: [[0, 0, 0, 0]]}}\n");
  EXPECT_NE(one.find("obstacles[1].sphere.path (line 2): expected a list of at least 2 points"), std::string::npos) << one;
  const std::string negative = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, path: [[-1, 0, 0, 0], [1, 0, 0, 0]]}}\n");
  EXPECT_NE(negative.find("obstacles[1].sphere.path[1][1] (line 2)"), std::string::npos) << negative;
  const std::string far = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, path: [[0, 0, 0, 0], [1, 0, 0, 3e6]]}}\n");
  EXPECT_NE(far.find("obstacles[1].sphere.path[2][4] (line 2)"), std::string::npos) << far;
  const std::string both = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, velocity: [1, 0, 0], path: [[0, 0, 0, 0], [1, 0, 0, 0]]}}\n");
  EXPECT_NE(both.find("obstacles[1].sphere.path (line 2): expected either `velocity` or `path`"), std::string::npos)
      << both;
  const std::string beside = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1}, velocity: [1, 0, 0]}\n");
  EXPECT_NE(beside.find("obstacles[1].velocity (line 2): expected a shape's motion inside its mapping"),
            std::string::npos)
      << beside;
  const std::string text = motion_io_test_error3(
      "obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, path: fast}}\n");
  EXPECT_NE(text.find("obstacles[1].sphere.path (line 2)"), std::string::npos) << text;
}

TEST(MotionIo, ReadsPlanarMotions) {
  ObstacleMotions motions;
  const Obstacles obstacles = motion_io_test_obstacles(
      "obstacles:\n"
      "  - {circle: {center: [0.6, 1.05], radius: 0.12, velocity: [0.1, -0.2]}}\n"
      "  - {polygon: [[0, 0], [2, 0], [2, 1], [0, 1]], path: [[0, 5, 5], [2, 5, 6]]}\n"
      "  - {segment: [[-0.5, 0.8], [-0.2, 1.2]]}\n"
      "  - {polyline: [[0, 0], [1, 0]], velocity: [0, 1]}\n",
      &motions);
  ASSERT_EQ(obstacles.size(), 4);
  ASSERT_EQ(motions.size(), 4);
  EXPECT_EQ(motions[0].velocity, Vector3d(0.1, -0.2, 0));
  // The polygon's vertex centroid (1, 0.5) put at the path's first point (5, 5).
  EXPECT_TRUE(obstacles[1].points[0].isApprox(Eigen::Vector2d(4, 4.5)));
  EXPECT_TRUE(motions[1].displacement(1.0).isApprox(Vector3d(0, 0.5, 0)));
  EXPECT_FALSE(motions[2].moves());
  EXPECT_EQ(motions[3].velocity, Vector3d(0, 1, 0));
}

TEST(MotionIo, PlanarErrorsNameTheFieldAndTheLine) {
  const std::string back = motion_io_test_error2(
      "obstacles:\n  - {circle: {center: [0, 0], radius: 1, path: [[1, 0, 0], [0.5, 1, 0]]}}\n");
  EXPECT_NE(back.find("obstacles[1].circle.path[2][1] (line 2)"), std::string::npos) << back;
  const std::string beside = motion_io_test_error2(
      "obstacles:\n  - {circle: {center: [0, 0], radius: 1}, velocity: [1, 0]}\n");
  EXPECT_NE(beside.find("obstacles[1].velocity (line 2): expected a circle's motion inside its mapping"),
            std::string::npos)
      << beside;
  const std::string three = motion_io_test_error2(
      "obstacles:\n  - {polygon: [[0, 0], [1, 0], [1, 1]], velocity: [1, 0, 0]}\n");
  EXPECT_NE(three.find("obstacles[1].velocity (line 2): expected 2 numbers"), std::string::npos) << three;
  const std::string point = motion_io_test_error2(
      "obstacles:\n  - {segment: [[0, 0], [1, 0]], path: [[0, 0, 0], [1, 0, 0, 0]]}\n");
  EXPECT_NE(point.find("obstacles[1].path[2] (line 2)"), std::string::npos) << point;
  const std::string alone = motion_io_test_error2("obstacles:\n  - {velocity: [1, 0]}\n");
  EXPECT_NE(alone.find("obstacles[1] (line 2)"), std::string::npos) << alone;
  const std::string inf = motion_io_test_error2(
      "obstacles:\n  - {polyline: [[0, 0], [1, 0]], velocity: [.inf, 0]}\n");
  EXPECT_NE(inf.find("obstacles[1].velocity"), std::string::npos) << inf;
}

TEST(MotionIo, ScenarioHoldsOneMotionPerObstacleAndTheStillCommandsWarn) {
  const std::string arm = "arm: {planar: {links: {count: 2, length: 0.4, mass: 1}}}\nstart: [0.1, 0.2]\ngoal: [0.5, 0.2]\n";
  const io::Scenario still = io::read_scenario(
      io::parse_document(arm + "obstacles:\n  - {circle: {center: [0.6, 0.6], radius: 0.1}}\n", "t"), "t");
  EXPECT_EQ(still.motions.size(), 1);
  EXPECT_FALSE(still.motions.any_moving());
  EXPECT_EQ(io::still_obstacles_warning(still, "plan"), "");
  const io::Scenario moving = io::read_scenario(
      io::parse_document(arm + "obstacles:\n  - {circle: {center: [0.6, 0.6], radius: 0.1}}\n"
                               "  - {circle: {center: [-0.6, 0.6], radius: 0.1, velocity: [0.1, 0]}}\n",
                         "t"),
      "t");
  EXPECT_EQ(moving.motions.size(), 2);
  EXPECT_TRUE(moving.motions[1].moves());
  const std::string w = io::still_obstacles_warning(moving, "plan");
  EXPECT_NE(w.find("obstacles[2] moves (velocity)"), std::string::npos) << w;
  EXPECT_NE(w.find("t = 0"), std::string::npos) << w;
  EXPECT_NE(w.find("`varm plan`"), std::string::npos) << w;
}

}  // namespace
}  // namespace varm
