// `varm ik` requests: the target forms of DESIGN.md, seeds, posture and levels,
// options, and errors that name their field.

#include "varm/io/run/ik_request.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/panda_table.hpp"
#include "support/robot_check.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kIkTestPi = 3.14159265358979323846;
const std::string kPanda = "arm: {urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf, tip_link: panda_hand_tcp}\n";
const std::string kPlanar =
    "arm:\n  planar: {links: {count: 4, length: 0.4}}\n  limits: [[-2, 2], [-2, 2], [-2, 2], [-2, 2]]\n";

io::IkRequest read(const std::string& text) {
  return io::read_ik_request(io::parse_document(text, "request.yaml"), "request.yaml");
}

std::string field_of(const std::string& text) {
  try {
    read(text);
  } catch (const InputError& e) {
    return e.field();
  }
  return "no error";
}

TEST(IkRequest, TargetFormsAndTheTaskTheyNeed) {
  io::IkRequest r = read(kPanda + "target: [0.4, 0.1, 0.5]\n");
  EXPECT_FALSE(r.batch);
  ASSERT_EQ(r.targets.size(), 1u);
  EXPECT_FALSE(r.targets[0].orientation);
  EXPECT_FALSE(r.arms.task().has_rotation());
  EXPECT_EQ(r.targets[0].position, Eigen::Vector3d(0.4, 0.1, 0.5));
  EXPECT_EQ(r.seeds[0].size(), 0);  // the middle of the limits

  r = read(kPanda + "target: {position: [0.4, 0.1, 0.5], rpy: [0.1, -0.2, 0.3]}\n");
  ASSERT_TRUE(r.targets[0].orientation);
  EXPECT_TRUE(r.arms.task().has_rotation());
  // rpy as URDF's: R = Rz(yaw) Ry(pitch) Rx(roll); its inverse by Eigen's ZYX Euler angles.
  const Eigen::Vector3d ypr = r.targets[0].orientation->eulerAngles(2, 1, 0);
  EXPECT_NEAR(ypr[0], 0.3, 1e-12);
  EXPECT_NEAR(ypr[1], -0.2, 1e-12);
  EXPECT_NEAR(ypr[2], 0.1, 1e-12);

  // The same rotation as a quaternion [w, x, y, z].
  const Eigen::Quaterniond q(*r.targets[0].orientation);
  const io::IkRequest rq = read(kPanda + "target: {position: [0.4, 0.1, 0.5], quaternion: [" +
                                std::to_string(q.w()) + ", " + std::to_string(q.x()) + ", " +
                                std::to_string(q.y()) + ", " + std::to_string(q.z()) + "]}\n");
  EXPECT_LT((*rq.targets[0].orientation - *r.targets[0].orientation).norm(), 1e-5);

  // Planar: [x, y] and {position, phi}; angles: deg turns phi and the seed into radians.
  r = read(kPlanar + "angles: deg\ntargets: [[0.8, 0.4], {position: [0.5, 0.5], phi: 90}]\nseed: [10, 0, 0, 0]\n");
  EXPECT_TRUE(r.batch);
  ASSERT_EQ(r.targets.size(), 2u);
  EXPECT_FALSE(r.targets[0].orientation);
  ASSERT_TRUE(r.targets[1].orientation);
  EXPECT_NEAR(std::atan2((*r.targets[1].orientation)(1, 0), (*r.targets[1].orientation)(0, 0)), kIkTestPi / 2, 1e-12);
  EXPECT_NEAR(r.seeds[1][0], 10 * kIkTestPi / 180, 1e-15);
  EXPECT_EQ(r.arms.task().size(), 3);  // x, y, phi: a target has phi
}

TEST(IkRequest, OptionsPostureLevelsAndSeeds) {
  const io::IkRequest r =
      read(kPlanar +
           "points: [{joint: 2}, {joint: 3}]\nposture: [[0.3, 0.1], [0.5, 0.4]]\nlevels: [2, 3]\n"
           "targets: [[0.8, 0.4], [0.6, 0.6]]\nseeds: [[0.1, 0.1, 0.1, 0.1], [0, 0, 0, 0]]\n"
           "tolerance: 1.0e-6\ntime_limit: 0.5\nmax_iterations: 30\nmax_restarts: 4\nrandom_seed: 9\n"
           "solver: {limits: clamp, decomposition: svd}\n");
  EXPECT_EQ(r.options.tolerance, 1e-6);
  EXPECT_EQ(r.options.time_limit, 0.5);
  EXPECT_EQ(r.options.max_iterations, 30);
  EXPECT_EQ(r.options.max_restarts, 4);
  EXPECT_EQ(r.options.random_seed, 9u);
  EXPECT_EQ(r.options.solver.limits, LimitMode::Clamp);
  EXPECT_EQ(r.options.solver.decomposition, RankDecomposition::Svd);
  EXPECT_EQ(r.options.point_levels, (std::vector<int>{2, 3}));
  ASSERT_EQ(r.targets[1].posture.cols(), 2);
  EXPECT_EQ(r.targets[1].posture.col(1), Eigen::Vector3d(0.5, 0.4, 0.0));
  EXPECT_EQ(r.seeds[0], Eigen::VectorXd::Constant(4, 0.1));
}

TEST(IkRequest, BadInputNamesTheField) {
  const std::string t = "target: [0.4, 0.1, 0.5]\n";
  EXPECT_EQ(field_of(kPanda + t + "task: [x, y, z]\n").rfind("task", 0), 0u) << "task is not a key of ik";
  EXPECT_EQ(field_of(kPanda).rfind("target", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "targets: [[0.4, 0.1, 0.5]]\n").rfind("targets", 0), 0u);
  EXPECT_EQ(field_of(kPanda + "target: [0.4, 0.1]\n").rfind("target", 0), 0u);
  EXPECT_EQ(field_of(kPanda + "target: {position: [0.4, 0.1, 0.5], quaternion: [1, 1, 0, 0]}\n").rfind("target.quaternion", 0), 0u);
  EXPECT_EQ(field_of(kPanda + "target: {position: [0.4, 0.1, 0.5], rpy: [0, 0, 0], quaternion: [1, 0, 0, 0]}\n")
                .rfind("target.quaternion", 0), 0u);
  EXPECT_EQ(field_of(kPanda + "target: {position: [0.4, 0.1, 0.5], phi: 1}\n").rfind("target", 0), 0u);
  EXPECT_EQ(field_of(kPlanar + "target: {position: [0.4, 0.1], rpy: [0, 0, 1]}\n").rfind("target", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "seed: [0, 0]\n").rfind("seed", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "seeds: [[0, 0, 0, 0, 0, 0, 0]]\n").rfind("seeds", 0), 0u);  // seeds need targets
  EXPECT_EQ(field_of(kPanda + "targets: [[0.4, 0.1, 0.5], [0.3, 0, 0.6]]\nseeds: [[0, 0, 0, 0, 0, 0, 0]]\n")
                .rfind("seeds", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "points: [{joint: 4}]\nlevels: [1]\n").rfind("levels[1]", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "points: [{joint: 4}]\nlevels: [2, 2]\n").rfind("levels", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "posture: [[0, 0, 0]]\n").rfind("posture", 0), 0u);  // no points
  EXPECT_EQ(field_of(kPanda + t + "points: [{joint: 9}]\n").rfind("points[1]", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "tolerance: 0\n").rfind("tolerance", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "time_limit: -1\n").rfind("time_limit", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "max_iterations: 0\n").rfind("max_iterations", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "max_restarts: -1\n").rfind("max_restarts", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "solver: {limits: soft}\n").rfind("solver.limits", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "solver: {rank_tolerance: 2}\n").rfind("solver.rank_tolerance", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "targett: 1\n").rfind("targett", 0), 0u);
}

TEST(IkRequest, AnswersAreJsonLinesCheckedByForwardKinematics) {
  const io::IkRequest r = read(kPlanar + "targets: [[0.8, 0.4], {position: [0.6, 0.6], phi: 1.0}, [5, 0]]\n"
                                         "time_limit: 0.5\n");
  bool all_solved = true;
  const std::string text = io::run_ik(r, &all_solved);
  EXPECT_FALSE(all_solved);  // [5, 0] is beyond the 1.6 m arm
  std::vector<nlohmann::json> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(nlohmann::json::parse(text.substr(start, end - start)));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(start, text.size());
  KinematicsData d(r.arms);
  for (size_t i = 0; i < 3; ++i) {
    const nlohmann::json& j = lines[i];
    EXPECT_EQ(j["status"], i < 2 ? "solved" : "not_solved");
    ASSERT_EQ(j["q"].size(), 4u);
    Eigen::VectorXd q(4);
    for (int k = 0; k < 4; ++k) {
      q[k] = j["q"][static_cast<size_t>(k)];
      EXPECT_LE(std::abs(q[k]), 2.0);  // within the limits
    }
    compute_positions(r.arms, q, d);
    EXPECT_NEAR((d.tip.translation() - r.targets[i].position).norm(), j["position_error"].get<double>(), 1e-12);
    if (i < 2) {
      EXPECT_LE(j["position_error"].get<double>(), r.options.tolerance);
    }
    EXPECT_EQ(j["orientation_error"].is_null(), i != 1);
    EXPECT_GE(j["iterations"].get<int>(), 1);
    EXPECT_GE(j["restarts"].get<int>(), 0);
    EXPECT_GE(j["time_ms"].get<double>(), 0.0);
  }
  EXPECT_LE(lines[1]["orientation_error"].get<double>(), r.options.tolerance);
}

// Issue 27: `obstacles:` makes the answers collision-free. The Panda with open
// fingers reaching level (the tool along +x) under a shelf board 21 cm above
// a table: where the IK's first solutions meet the board, the answer is a
// clear one found from another seed, clear for the whole robot by the
// independent check; where every solution meets it, the target is not solved
// and the answer says why. Without obstacles the first answer collides.
std::vector<nlohmann::json> answer_lines(const std::string& text) {
  std::vector<nlohmann::json> lines;
  size_t start = 0;
  for (size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(nlohmann::json::parse(text.substr(start, end - start)));
  return lines;
}

Eigen::VectorXd q_of(const nlohmann::json& j) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(j["q"].size()));
  for (Eigen::Index k = 0; k < q.size(); ++k) q[k] = j["q"][static_cast<size_t>(k)];
  return q;
}

TEST(IkRequest, ObstaclesMakeTheAnswersCollisionFree) {
  const std::string targets =
      "targets:\n"
      "  - {position: [0.45, 0.15, 0.3], rpy: [0, 1.5707963267948966, 0]}\n"
      "  - {position: [0.55, -0.15, 0.3], rpy: [0, 1.5707963267948966, 0]}\n"
      "  - {position: [0.55, 0.15, 0.3], rpy: [0, 1.5707963267948966, 0]}\n"
      "time_limit: 3600\nmax_restarts: 60\nrandom_seed: 3\n";
  const std::string obstacles = std::string("obstacles:\n") + test::kTableAndShelf;
  const io::IkRequest r = read(test::panda_arm_yaml() + targets + obstacles);
  ASSERT_TRUE(r.scene);
  bool all_solved = true;
  const std::vector<nlohmann::json> lines = answer_lines(io::run_ik(r, &all_solved));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_FALSE(all_solved);
  test::RobotCheck check(test::read_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf"), "panda_hand_tcp",
                         YAML::Load(obstacles)["obstacles"], {{"panda_finger_joint1", 0.04}});
  int solved = 0, solved_after_collisions = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    const nlohmann::json& j = lines[i];
    SCOPED_TRACE(j.dump());
    ASSERT_TRUE(j.contains("collided"));
    EXPECT_GE(j["solutions"].get<int>(), j["collided"].get<int>());
    if (j["status"] == "solved") {
      ++solved;
      solved_after_collisions += j["collided"].get<int>() > 0;
      EXPECT_GT(check.distance(q_of(j)), 0.0);
      EXPECT_GT(j["clearance"].get<double>(), r.min_clearance);
      EXPECT_LE(j["position_error"].get<double>(), r.options.tolerance);
      EXPECT_LE(j["orientation_error"].get<double>(), r.options.tolerance);
      EXPECT_FALSE(j.contains("reason"));
    } else {
      EXPECT_TRUE(j["clearance"].is_null());
      EXPECT_EQ(j["reason"].get<std::string>().rfind("collides", 0), 0u);
      EXPECT_EQ(j["restarts"].get<int>(), 60);
    }
  }
  EXPECT_GE(solved, 2);
  EXPECT_GE(solved_after_collisions, 1);
  EXPECT_EQ(lines[2]["status"], "not_solved");  // the forearm meets the board in every solution
  // Without obstacles, the IK's answer to target 2 meets the board.
  const std::vector<nlohmann::json> plain = answer_lines(io::run_ik(read(test::panda_arm_yaml() + targets)));
  ASSERT_EQ(plain[2]["status"], "solved");
  EXPECT_FALSE(plain[2].contains("collided"));
  EXPECT_LE(check.distance(q_of(plain[2])), 0.0);
}

TEST(IkRequest, ObstaclesNeedASpatialArmAndMinClearanceNeedsObstacles) {
  const std::string t = "target: [0.4, 0.1, 0.5]\n";
  EXPECT_EQ(field_of(kPlanar + "target: [0.5, 0.1]\nobstacles: []\n").rfind("obstacles", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "min_clearance: 0.01\n").rfind("min_clearance", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "obstacles: []\nmin_clearance: -1\n").rfind("min_clearance", 0), 0u);
  EXPECT_EQ(field_of(kPanda + t + "obstacles: [{box: {center: [0, 0, 0]}}]\n").rfind("obstacles[1]", 0), 0u);
  EXPECT_EQ(read(kPanda + t + "obstacles: []\nmin_clearance: 0.01\n").min_clearance, 0.01);
}

}  // namespace
}  // namespace varm
