// `obstacles:` of a scenario: every form, and errors naming the field and line.

#include "varm/io/read/obstacles_io.hpp"

#include <gtest/gtest.h>

#include "support/io_section.hpp"

namespace varm {
namespace {

Obstacles read_obstacles_text(const std::string& text) {
  return test::read_section(text, "obstacles", io::read_obstacles);
}
std::string obstacles_error_of(const std::string& text) {
  return test::input_error_of([&] { read_obstacles_text(text); });
}

TEST(ObstaclesIo, ReadsEveryForm) {
  const Obstacles o = read_obstacles_text(R"(
obstacles:
  - {circle: {center: [0.8, 0.4], radius: 0.1}}
  - {polygon: [[1.0, 0.0], [1.2, 0.0], [1.2, 0.3]]}
  - {segment: [[0.5, 1.0], [0.9, 1.1]]}
  - {polyline: [[0.0, 1.5], [0.5, 1.6], [1.0, 1.5]]}
)");
  ASSERT_EQ(o.size(), 4);
  EXPECT_EQ(o[0].kind, ObstacleKind::Circle);
  EXPECT_EQ(o[0].radius, 0.1);
  EXPECT_EQ(o[1].kind, ObstacleKind::Polygon);
  EXPECT_EQ(o[1].points.size(), 3u);
  EXPECT_EQ(o[2].kind, ObstacleKind::Segment);
  EXPECT_EQ(o[3].kind, ObstacleKind::Polyline);
  EXPECT_EQ(o[3].points[1], Eigen::Vector2d(0.5, 1.6));
  EXPECT_TRUE(io::read_obstacles(io::Field{}).empty());
}

TEST(ObstaclesIo, ErrorsNameTheFieldTheLineAndWhatWasFound) {
  const std::string radius = obstacles_error_of(
      "obstacles:\n  - {circle: {center: [0, 0], radius: 1}}\n  - {circle: {center: [0, 0], "
      "radius: -0.1}}\n");
  EXPECT_NE(radius.find("obstacles[2].circle.radius (line 3)"), std::string::npos) << radius;
  EXPECT_NE(radius.find("positive"), std::string::npos) << radius;
  EXPECT_NE(radius.find("-0.1"), std::string::npos) << radius;
  const std::string bowtie =
      obstacles_error_of("obstacles:\n\n  - {polygon: [[0, 0], [1, 1], [1, 0], [0, 1]]}\n");
  EXPECT_NE(bowtie.find("obstacles[1].polygon (line 3)"), std::string::npos) << bowtie;
  EXPECT_NE(bowtie.find("crossing"), std::string::npos) << bowtie;
  const std::string zero = obstacles_error_of("obstacles:\n  - {segment: [[1, 1], [1, 1]]}\n");
  EXPECT_NE(zero.find("obstacles[1].segment (line 2)"), std::string::npos) << zero;
  const std::string unknown = obstacles_error_of("obstacles:\n  - {box: [1, 2]}\n");
  EXPECT_NE(unknown.find("obstacles[1].box"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  const std::string extra =
      obstacles_error_of("obstacles:\n  - {circle: {center: [0, 0], radius: 1, color: red}}\n");
  EXPECT_NE(extra.find("obstacles[1].circle.color"), std::string::npos) << extra;
  const std::string two = obstacles_error_of(
      "obstacles:\n  - {circle: {center: [0, 0], radius: 1}, segment: [[0, 0], [1, 1]]}\n");
  EXPECT_NE(two.find("obstacles[1]"), std::string::npos) << two;
  const std::string nan = obstacles_error_of("obstacles:\n  - {segment: [[0, .nan], [1, 1]]}\n");
  EXPECT_NE(nan.find("obstacles[1].segment[1][2]"), std::string::npos) << nan;
  EXPECT_NE(nan.find("finite"), std::string::npos) << nan;
  const std::string not_list = obstacles_error_of("obstacles: {circle: 1}\n");
  EXPECT_NE(not_list.find("a list of obstacles"), std::string::npos) << not_list;
}

}  // namespace
}  // namespace varm
