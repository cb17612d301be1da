// Reading `goal:` and `goals:` (src/io/read/goal_io.cpp, DESIGN.md "Goals"): a
// point, a pose (quaternion [w, x, y, z] or rpy as URDF; planar arms: phi), a
// joint configuration, `angles: deg`, several targets; bad input names the
// field and its line.

#include "varm/io/read/goal_io.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/io_section.hpp"
#include "support/robot_check.hpp"
#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"

namespace varm::io {
namespace {

const std::string kPandaUrdf = std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf";
// Line 1: arm, line 2: start; the goal starts on line 3.
const std::string kPanda = "arm: {urdf: " + kPandaUrdf + ", tip_link: panda_hand_tcp}\n" +
                           "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\n";
const std::string kPandaDeg = "angles: deg\narm: {urdf: " + kPandaUrdf + ", tip_link: panda_hand_tcp}\n" +
                              "start: [0, -45, 0, -135, 0, 90, 45]\n";
const std::string kPlanar3 = "arm: {planar: {links: {count: 3, length: 0.4}}}\nstart: [0.3, 0.3, 0.3]\n";
constexpr double kPi = 3.14159265358979323846;

Scenario goal_scenario_from(const std::string& text) {
  return read_scenario(parse_document(text, "scene.yaml"), "scene.yaml");
}

std::string error_of(const std::string& text) {
  return test::input_error_of([&] { goal_scenario_from(text); });
}

// URDF's rpy, written out element by element (not through Eigen's AngleAxis as the reader does).
Eigen::Matrix3d rpy_matrix(double r, double p, double y) {
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, std::cos(r), -std::sin(r), 0, std::sin(r), std::cos(r);
  ry << std::cos(p), 0, std::sin(p), 0, 1, 0, -std::sin(p), 0, std::cos(p);
  rz << std::cos(y), -std::sin(y), 0, std::sin(y), std::cos(y), 0, 0, 0, 1;
  return rz * ry * rx;
}

#define EXPECT_STARTS_WITH(text, prefix) EXPECT_EQ((text).rfind(prefix, 0), 0u) << (text)
#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(GoalIo, APointIsAPointTargetWithoutItsOwnTolerance) {
  const Scenario s = goal_scenario_from(kPanda + "goal: [0.5, 0.2, 0.4]\n");
  ASSERT_EQ(s.plan_goal.size(), 1);
  EXPECT_EQ(s.plan_goal[0].kind, GoalKind::Point);
  EXPECT_TRUE(s.plan_goal.is_single_point());
  EXPECT_EQ(s.plan_goal[0].position, Eigen::Vector3d(0.5, 0.2, 0.4));
  EXPECT_FALSE(s.plan_goal[0].position_tolerance);
  EXPECT_EQ(s.goal_point, Eigen::Vector3d(0.5, 0.2, 0.4));
  // A planar arm's point has two coordinates, z = 0.
  const Scenario p = goal_scenario_from(kPlanar3 + "goal: [0.5, 0.6]\n");
  EXPECT_EQ(p.plan_goal[0].position, Eigen::Vector3d(0.5, 0.6, 0.0));
  EXPECT_TRUE(p.plan_goal.is_single_point());
}

TEST(GoalIo, APoseByQuaternionWXYZOrByRpyAsUrdf) {
  // [w, x, y, z] = [0, 1, 0, 0]: half a turn about x, the tool's z axis down.
  const Scenario q = goal_scenario_from(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternion: [0, 1, 0, 0]}\n");
  ASSERT_EQ(q.plan_goal.size(), 1);
  const GoalTarget& t = q.plan_goal[0];
  EXPECT_EQ(t.kind, GoalKind::Pose);
  EXPECT_FALSE(q.plan_goal.is_single_point());
  EXPECT_EQ(t.position, Eigen::Vector3d(0.5, 0.2, 0.4));
  EXPECT_TRUE(t.orientation.isApprox(Eigen::Vector3d(1, -1, -1).asDiagonal().toDenseMatrix(), 1e-12))
      << t.orientation;
  // The defaults: 1 mm and 0.01 rad.
  ASSERT_TRUE(t.position_tolerance);
  EXPECT_EQ(*t.position_tolerance, 0.001);
  EXPECT_EQ(t.orientation_tolerance, 0.01);
  EXPECT_EQ(q.goal_point, Eigen::Vector3d(0.5, 0.2, 0.4));

  // The same rotation as rpy [pi, 0, 0]; and a general rpy is Rz(y) Ry(p) Rx(r).
  const Scenario r = goal_scenario_from(kPanda + "goal: {position: [0.5, 0.2, 0.4], rpy: [3.141592653589793, 0, 0]}\n");
  EXPECT_TRUE(r.plan_goal[0].orientation.isApprox(t.orientation, 1e-12));
  const Scenario g = goal_scenario_from(kPanda +
                                   "goal: {position: [0.5, 0.2, 0.4], rpy: [0.1, -0.2, 0.3], "
                                   "position_tolerance: 0.002, orientation_tolerance: 0.02}\n");
  EXPECT_TRUE(g.plan_goal[0].orientation.isApprox(rpy_matrix(0.1, -0.2, 0.3), 1e-12)) << g.plan_goal[0].orientation;
  EXPECT_EQ(*g.plan_goal[0].position_tolerance, 0.002);
  EXPECT_EQ(g.plan_goal[0].orientation_tolerance, 0.02);

  // A quaternion of the same rotation, [w, x, y, z] of that matrix, off unit norm by 1e-4: normalised.
  const Eigen::Quaterniond e(rpy_matrix(0.1, -0.2, 0.3));
  const double k = 1.0001;
  const std::string quat = "[" + std::to_string(k * e.w()) + ", " + std::to_string(k * e.x()) + ", " +
                           std::to_string(k * e.y()) + ", " + std::to_string(k * e.z()) + "]";
  const Scenario n = goal_scenario_from(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternion: " + quat + "}\n");
  EXPECT_TRUE(n.plan_goal[0].orientation.isApprox(rpy_matrix(0.1, -0.2, 0.3), 1e-5));
  EXPECT_NEAR(std::abs(n.plan_goal[0].orientation.determinant()), 1.0, 1e-12);
}

TEST(GoalIo, AnglesInDegreesScaleRpyAndTheOrientationTolerance) {
  const Scenario s = goal_scenario_from(kPandaDeg +
                                   "goal: {position: [0.5, 0.2, 0.4], rpy: [180, 0, 90], orientation_tolerance: 1}\n");
  EXPECT_TRUE(s.plan_goal[0].orientation.isApprox(rpy_matrix(kPi, 0, kPi / 2), 1e-12));
  EXPECT_NEAR(s.plan_goal[0].orientation_tolerance, kPi / 180, 1e-15);
  // Positions and position tolerances stay metres.
  EXPECT_EQ(*s.plan_goal[0].position_tolerance, 0.001);
  EXPECT_EQ(s.plan_goal[0].position, Eigen::Vector3d(0.5, 0.2, 0.4));
}

TEST(GoalIo, APlanarPoseIsPhiAboutZ) {
  const Scenario s = goal_scenario_from(kPlanar3 + "goal: {position: [0.5, 0.6], phi: 0.5}\n");
  const GoalTarget& t = s.plan_goal[0];
  EXPECT_EQ(t.kind, GoalKind::Pose);
  EXPECT_EQ(t.position, Eigen::Vector3d(0.5, 0.6, 0.0));
  EXPECT_TRUE(t.orientation.isApprox(rpy_matrix(0, 0, 0.5), 1e-12));
  const Scenario d = goal_scenario_from("angles: deg\narm: {planar: {links: {count: 3, length: 0.4}}}\nstart: [10, 10, 10]\n"
                                   "goal: {position: [0.5, 0.6], phi: 90, orientation_tolerance: 2}\n");
  EXPECT_TRUE(d.plan_goal[0].orientation.isApprox(rpy_matrix(0, 0, kPi / 2), 1e-12));
  EXPECT_NEAR(d.plan_goal[0].orientation_tolerance, 2 * kPi / 180, 1e-15);
  // A planar pose takes phi, not a 3D orientation.
  const std::string e = error_of(kPlanar3 + "goal: {position: [0.5, 0.6], rpy: [0, 0, 1]}\n");
  EXPECT_STARTS_WITH(e, "goal.rpy (line 3): expected one of the keys position, phi,");
}

TEST(GoalIo, AConfigurationIsAJointTargetAndItsTipIsTheGoalPoint) {
  const Scenario s =
      goal_scenario_from(kPanda + "goal: {joints: [-0.64, -0.0725, 0.2515, -1.9637, 0.0195, 1.8936, 0.39], tolerance: 0.002}\n");
  ASSERT_EQ(s.plan_goal.size(), 1);
  const GoalTarget& t = s.plan_goal[0];
  EXPECT_EQ(t.kind, GoalKind::Joints);
  Eigen::VectorXd q(7);
  q << -0.64, -0.0725, 0.2515, -1.9637, 0.0195, 1.8936, 0.39;
  EXPECT_EQ(t.joints, q);
  EXPECT_EQ(t.joint_tolerance, 0.002);
  // goal_point (the marker of the outputs) is the TCP at that configuration, by urdfdom's own tree.
  test::RobotCheck urdf(test::read_text(kPandaUrdf), "panda_hand_tcp", YAML::Load("[]"));
  EXPECT_LT((s.goal_point - urdf.link_origin(q, "panda_hand_tcp")).norm(), 1e-9)
      << s.goal_point.transpose() << " vs " << urdf.link_origin(q, "panda_hand_tcp").transpose();
  // Without a tolerance: 0.001.
  const Scenario d = goal_scenario_from(kPanda + "goal: {joints: [0, 0, 0, -1, 0, 1, 0]}\n");
  EXPECT_EQ(d.plan_goal[0].joint_tolerance, 0.001);
}

TEST(GoalIo, AConfigurationInDegrees) {
  const Scenario s = goal_scenario_from(kPandaDeg + "goal: {joints: [10, -20, 30, -90, 0, 90, 45], tolerance: 0.1}\n");
  const GoalTarget& t = s.plan_goal[0];
  ASSERT_EQ(t.joints.size(), 7);
  const double deg[] = {10, -20, 30, -90, 0, 90, 45};
  for (int k = 0; k < 7; ++k) EXPECT_NEAR(t.joints[k], deg[k] * kPi / 180, 1e-15) << k;
  EXPECT_NEAR(t.joint_tolerance, 0.1 * kPi / 180, 1e-15);
  // The limit in the message is in the file's unit: panda_joint4's upper limit -0.0698 rad is -3.99925 deg.
  const std::string e = error_of(kPandaDeg + "goal: {joints: [10, -20, 30, 5, 0, 90, 45]}\n");
  EXPECT_STARTS_WITH(e, "goal.joints[4] (line 4): expected a value within joint 4's limits [");
  EXPECT_HAS(e, "] deg, found '5'");
}

TEST(GoalIo, GoalsIsAListOfAnyKindsInOrder) {
  const Scenario s = goal_scenario_from(kPanda +
                                   "goals:\n"
                                   "  - {position: [0.5, 0.2, 0.4], rpy: [3.141592653589793, 0, 0]}\n"
                                   "  - [0.4, -0.2, 0.5]\n"
                                   "  - {joints: [0, 0, 0, -1, 0, 1, 0], tolerance: 0.01}\n");
  ASSERT_EQ(s.plan_goal.size(), 3);
  EXPECT_EQ(s.plan_goal[0].kind, GoalKind::Pose);
  EXPECT_EQ(s.plan_goal[1].kind, GoalKind::Point);
  EXPECT_EQ(s.plan_goal[2].kind, GoalKind::Joints);
  EXPECT_FALSE(s.plan_goal.is_single_point());
  EXPECT_EQ(s.plan_goal[1].position, Eigen::Vector3d(0.4, -0.2, 0.5));
  EXPECT_EQ(s.plan_goal[2].joint_tolerance, 0.01);
  // The marker is the first target's position.
  EXPECT_EQ(s.goal_point, Eigen::Vector3d(0.5, 0.2, 0.4));
  // One target in a list is a list of one.
  EXPECT_EQ(goal_scenario_from(kPanda + "goals: [[0.4, -0.2, 0.5]]\n").plan_goal.size(), 1);
}

TEST(GoalIo, GoalAndGoalsTogetherOrNeitherOrAnEmptyList) {
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: [0.5, 0.2, 0.4]\ngoals: [[0.4, -0.2, 0.5]]\n"),
                     "goals (line 4): expected either goal or goals, not both, found both");
  EXPECT_STARTS_WITH(error_of(kPanda), "goal (line 1): expected the goal [x, y, z] of the actual end-point, found nothing");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals: []\n"), "goals (line 3): expected a list of at least 1");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals: {joints: [0, 0, 0, -1, 0, 1, 0]}\n"), "goals (line 3): expected a list");
}

TEST(GoalIo, AnUnknownKeyIsNamedWithItsLineInGoalAndInGoals) {
  std::string e = error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternoin: [1, 0, 0, 0]}\n");
  EXPECT_STARTS_WITH(e, "goal.quaternoin (line 3): expected one of the keys position, quaternion, rpy,");
  EXPECT_HAS(e, "did you mean \"quaternion\"?");
  e = error_of(kPanda + "goal: {joints: [0, 0, 0, -1, 0, 1, 0], tolerence: 0.01}\n");
  EXPECT_STARTS_WITH(e, "goal.tolerence (line 3): expected one of the keys joints, tolerance");
  // A configuration takes no pose keys.
  e = error_of(kPanda + "goal: {joints: [0, 0, 0, -1, 0, 1, 0], position: [0.5, 0.2, 0.4]}\n");
  EXPECT_STARTS_WITH(e, "goal.position (line 3): expected one of the keys joints, tolerance");
  e = error_of(kPanda + "goals:\n  - [0.4, -0.2, 0.5]\n  - {position: [0.5, 0.2, 0.4], rpyy: [0, 0, 0]}\n");
  EXPECT_STARTS_WITH(e, "goals[2].rpyy (line 5): expected one of the keys");
  // Neither a point nor a mapping.
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: 0.5\n"), "goal (line 3): expected a point [x, y, z], a pose");
  // A pose without its position.
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {rpy: [0, 0, 0]}\n"), "goal.position (line 3): expected the tip's position [x, y, z] (m), found nothing");
}

TEST(GoalIo, JointsOfTheWrongCountOrOutsideTheirLimits) {
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {joints: [0, 0, 0, -1, 0, 1]}\n"),
                     "goal.joints (line 3): expected 7 joint values (one per joint), found a list of 6");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals:\n  - [0.4, -0.2, 0.5]\n  - {joints: [1, 2]}\n"),
                     "goals[2].joints (line 5): expected 7 joint values");
  // Joint 3 (panda_joint3, limits [-2.8973, 2.8973] rad) at 3 rad: 1-based as every list position.
  const std::string e = error_of(kPanda + "goal: {joints: [0, 0, 3, -1, 0, 1, 0]}\n");
  EXPECT_STARTS_WITH(e, "goal.joints[3] (line 3): expected a value within joint 3's limits [-2.8973, 2.8973], found '3'");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals:\n  - {joints: [0, 0, 0, 0.5, 0, 1, 0]}\n"),
                     "goals[1].joints[4] (line 4): expected a value within joint 4's limits");
  // A tolerance must be positive.
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {joints: [0, 0, 0, -1, 0, 1, 0], tolerance: 0}\n"),
                     "goal.tolerance (line 3): expected");
}

TEST(GoalIo, AJointValueOfAnArmWithoutLimitsIsNamedOneBasedWithItsLine) {
  // A planar arm has no joint limits: the reader's range check is validate's (goal.cpp), whose
  // message must still count from 1 and give the line like every other.
  const std::string e = error_of(kPlanar3 + "goal: {joints: [0.1, 1e7, 0.1]}\n");
  EXPECT_STARTS_WITH(e, "goal.joints[2] (line 3): expected a joint value within \u00b11e6, found '1e7'");
  const std::string g = error_of(kPlanar3 + "goals:\n  - [0.5, 0.5]\n  - {joints: [1e7, 0.1, 0.1]}\n");
  EXPECT_STARTS_WITH(g, "goals[2].joints[1] (line 5): expected a joint value within \u00b11e6");
}

TEST(GoalIo, BadOrientationsNameTheirField) {
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternion: [0, 0, 0, 0]}\n"),
                     "goal.quaternion (line 3): expected a unit quaternion [w, x, y, z] (norm 1 within 1e-3), found norm 0");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternion: [1, 1, 0, 0]}\n"),
                     "goal.quaternion (line 3): expected a unit quaternion");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], quaternion: [1, 0, 0]}\n"),
                     "goal.quaternion (line 3): expected [w, x, y, z]");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], rpy: [0, 0]}\n"),
                     "goal.rpy (line 3): expected [roll, pitch, yaw]");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], rpy: [0, 0, 0], quaternion: [1, 0, 0, 0]}\n"),
                     "goal.quaternion (line 3): expected either rpy or quaternion, not both");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 0.2, 0.4], orientation_tolerance: 0.01}\n"),
                     "goal.orientation_tolerance (line 3): expected an orientation (quaternion or rpy) beside it, found none");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals:\n  - {position: [0.5, 0.2, 0.4], quaternion: [0, 0, 0, 0]}\n"),
                     "goals[1].quaternion (line 4): expected a unit quaternion");
  EXPECT_STARTS_WITH(error_of(kPlanar3 + "goal: {position: [0.5, 0.6], orientation_tolerance: 0.01}\n"),
                     "goal.orientation_tolerance (line 3): expected an orientation (phi) beside it");
}

TEST(GoalIo, PointsOfTheWrongDimensionOrOutOfRange) {
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: [0.5, 0.2]\n"), "goal (line 3): expected the goal [x, y, z]");
  EXPECT_STARTS_WITH(error_of(kPlanar3 + "goal: [0.5, 0.2, 0.1]\n"), "goal (line 3): expected the goal [x, y]");
  EXPECT_STARTS_WITH(error_of(kPanda + "goal: {position: [0.5, 2e6, 0.4], rpy: [0, 0, 0]}\n"),
                     "goal.position[2] (line 3): expected a coordinate");
  EXPECT_STARTS_WITH(error_of(kPanda + "goals:\n  - [0.5, 0.2]\n"), "goals[1] (line 4): expected the goal [x, y, z]");
}

}  // namespace
}  // namespace varm::io
