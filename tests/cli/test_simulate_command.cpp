// `varm simulate` on URDF arms (src/cli/simulate_command.cpp, issue 13 item 5):
// the Panda of scenarios/panda_reach.yaml reaches its 3D goal, checked with
// the Panda's DH table (robots/README.md) instead of the URDF; gravity along
// -z of the base frame; bad scenario input exits 2 naming its field.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/simulation_io.hpp"

namespace varm {
namespace {

using test::run_varm;

const std::string kPandaReach = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_reach.yaml";

// The Panda's TCP by Craig's modified DH table of robots/README.md:
// T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(q_i) Tz(d_i), flange Tz(0.107), TCP Rz(-pi/4) Tz(0.1034).
Eigen::Vector3d panda_dh_tcp(const Eigen::VectorXd& q) {
  const double pi = 3.14159265358979323846;
  const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[] = {0, -pi / 2, pi / 2, pi / 2, -pi / 2, pi / 2, pi / 2};
  auto rx = [](double t) { return Eigen::Affine3d(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitX())); };
  auto rz = [](double t) { return Eigen::Affine3d(Eigen::AngleAxisd(t, Eigen::Vector3d::UnitZ())); };
  auto tx = [](double s) { return Eigen::Affine3d(Eigen::Translation3d(s, 0, 0)); };
  auto tz = [](double s) { return Eigen::Affine3d(Eigen::Translation3d(0, 0, s)); };
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  for (int i = 0; i < 7; ++i) t = t * rx(alpha[i]) * tx(a[i]) * rz(q[i]) * tz(d[i]);
  t = t * tz(0.107) * rz(-pi / 4) * tz(0.1034);
  return t.translation();
}

TEST(SimulateCommand, PandaReachesItsGoalInSpace) {
  const std::string out = test::temp_dir() + "/panda.json";
  const std::string csv = test::temp_dir() + "/panda.csv";
  const test::CliRun r = run_varm({"simulate", kPandaReach, "--json", out, "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(out));
  EXPECT_EQ(j["status"], "goal reached");
  EXPECT_TRUE(j["reached"].get<bool>());
  ASSERT_EQ(j["goal"].size(), 3u);
  ASSERT_EQ(j["final_q"].size(), 7u);
  Eigen::VectorXd q(7);
  for (int k = 0; k < 7; ++k) q[k] = j["final_q"][static_cast<size_t>(k)].get<double>();
  const Eigen::Vector3d goal(j["goal"][0].get<double>(), j["goal"][1].get<double>(), j["goal"][2].get<double>());
  const Eigen::Vector3d tcp = panda_dh_tcp(q);
  const double tolerance = j["options"]["tolerance"].get<double>();
  EXPECT_LE((tcp - goal).norm(), tolerance);
  EXPECT_NEAR((tcp - goal).norm(), j["end_error"].get<double>(), 1e-9);
  // The end-point's final point is the TCP, in 3D; the CSV has its z.
  const auto& end = j["final_points"].back();
  ASSERT_EQ(end.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(end[static_cast<size_t>(i)].get<double>(), tcp[i], 1e-9);
  const std::string header = test::read_text(csv).substr(0, test::read_text(csv).find('\n'));
  EXPECT_NE(header.find(",end_x,end_y,end_z"), std::string::npos) << header;
  // It starts away from the goal and the accuracy checks held.
  EXPECT_GT(j["start_error"].get<double>(), 0.1);
  EXPECT_LE(j["energy_error"].get<double>(), j["options"]["energy_tolerance"].get<double>());
}

std::string panda_scenario(const std::string& extra_simulation = "", const std::string& start = "",
                           const std::string& goal = "") {
  std::string s = test::read_text(kPandaReach);
  s.replace(s.find("../robots/panda.urdf"), 20, std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  if (!start.empty()) s.replace(s.find("start: ["), s.find('\n', s.find("start: [")) - s.find("start: ["), "start: " + start);
  if (!goal.empty()) s.replace(s.find("goal: ["), s.find('\n', s.find("goal: [")) - s.find("goal: ["), "goal: " + goal);
  if (!extra_simulation.empty()) s.replace(s.find("simulation:\n"), 12, "simulation:\n  " + extra_simulation + "\n");
  return s;
}

TEST(SimulateCommand, GravityOfASpatialArmPointsDownTheBaseZ) {
  const io::Scenario s = io::read_scenario(io::parse_document(panda_scenario("gravity: true"), "test"), "test");
  EXPECT_TRUE(s.spatial());
  EXPECT_EQ(io::read_simulation(s).options().gravity, Eigen::Vector3d(0, 0, -9.81));
  const io::Scenario off = io::read_scenario(io::parse_document(panda_scenario(), "test"), "test");
  EXPECT_EQ(io::read_simulation(off).options().gravity, Eigen::Vector3d::Zero());
}

TEST(SimulateCommand, BadSpatialScenariosExitTwoNamingTheField) {
  struct Case {
    std::string text;
    const char* field;
  };
  const Case cases[] = {
      // Joint 4 of the Panda allows -3.0718 .. -0.0698.
      {panda_scenario("", "[0, -0.785, 0, 0, 0, 1.571, 0.785]"), "start[4]"},
      {panda_scenario("", "[0, -0.785, 0, -2.356, 0, 1.571]"), "start"},
      {panda_scenario("", "", "[0.5, 0.2]"), "goal"},
      {panda_scenario("virtual_points: {rule: point, point: [0.1, 0.2]}"), "simulation.virtual_points.point"},
      {panda_scenario("gravity: [0, -9.81]"), "simulation.gravity"},
      {panda_scenario("", "", "[1.5, 0.2, 0.4]"), "goal"},  // beyond the reach
  };
  for (const Case& c : cases) {
    const test::CliRun r = run_varm({"simulate", test::temp_file(c.text)});
    EXPECT_EQ(r.exit_code, 2) << c.field << ": " << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(c.field), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// simulation.follow (issue 30): a quintic joint trajectory of the Panda from
// the ready pose, q(t) = q0 + (q1 - q0) s(t / T), in a CSV next to the scenario.
const Eigen::VectorXd kReady = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
const Eigen::VectorXd kAside = (Eigen::VectorXd(7) << 0.6, -0.5, 0.1, -2.0, 0.2, 1.8, 0.6).finished();

void write_quintic_csv(const std::string& path, double duration) {
  std::ofstream out(path);
  out << "t";
  for (const char* name : {"q", "qd", "qdd"})
    for (int j = 1; j <= 7; ++j) out << "," << name << j;
  out << "\n";
  out.precision(17);
  const int samples = static_cast<int>(std::round(duration * 1000));
  for (int k = 0; k <= samples; ++k) {
    const double t = duration * k / samples, u = t / duration;
    const double p = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    const double v = (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / duration;
    const double a = (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (duration * duration);
    const Eigen::VectorXd d = kAside - kReady;
    out << t;
    for (int j = 0; j < 7; ++j) out << "," << kReady[j] + p * d[j];
    for (int j = 0; j < 7; ++j) out << "," << v * d[j];
    for (int j = 0; j < 7; ++j) out << "," << a * d[j];
    out << "\n";
  }
}

std::string follow_scenario(const std::string& file, const std::string& obstacles) {
  return "name: panda_follow\narm:\n  urdf: " + std::string(VARM_SOURCE_DIR) +
         "/robots/panda.urdf\n  base_link: panda_link0\n  tip_link: panda_hand_tcp\n  link_radius: 0.04\n"
         "  ignore_self_pairs: [[2, 4]]\ntask: [x, y, z]\n"
         "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n"
         "simulation:\n  follow: " + file + "\n  gravity: true\n  gains: {k: 40, b: 4}\n  settle_time: 0.2\n"
         "obstacles:\n  - {ground: {z: 0}}\n" + obstacles;
}

TEST(SimulateCommand, FollowsATimedTrajectoryWithinTheEffortLimits) {
  const std::string dir = test::temp_dir();
  write_quintic_csv(dir + "/slow.csv", 2.0);
  std::ofstream(dir + "/s.yaml") << follow_scenario("slow.csv", "  - {box: {center: [0.5, -0.3, 0.1], size: [0.2, 0.2, 0.2]}}\n");
  const test::CliRun r = run_varm({"simulate", dir + "/s.yaml", "--json", dir + "/s.json", "--csv", dir + "/s.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("followed at t = 2.2 s, max tool error"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(test::read_text(dir + "/s.json"));
  EXPECT_EQ(j["status"], "followed");
  EXPECT_TRUE(j["reached"].get<bool>());
  const nlohmann::json& f = j["follow"];
  EXPECT_EQ(f["file"], "slow.csv");
  EXPECT_TRUE(f["followed"].get<bool>());
  EXPECT_TRUE(f["clearance_held"].get<bool>());
  EXPECT_GT(j["min_clearance"].get<double>(), 0);
  EXPECT_LT(f["max_tool_error"].get<double>(), 1e-3);
  EXPECT_LE(f["max_tool_error"].get<double>(), f["tracking_tolerance"].get<double>());
  EXPECT_EQ(f["tracking_tolerance"].get<double>(), 0.01);
  EXPECT_EQ(f["duration"].get<double>(), 2.0);
  EXPECT_TRUE(f["effort_exceeded_joints"].empty());
  ASSERT_EQ(f["effort_limits"].size(), 7u);
  EXPECT_EQ(f["effort_limits"][0].get<double>(), 87.0);  // robots/panda.urdf
  EXPECT_EQ(f["effort_limits"][6].get<double>(), 12.0);
  ASSERT_EQ(f["peak_torques"].size(), 7u);
  for (size_t k = 0; k < 7; ++k) {
    EXPECT_LE(f["peak_torques"][k].get<double>(), f["effort_limits"][k].get<double>());
    EXPECT_GT(f["peak_torques"][k].get<double>(), 0.0);
  }
  // The arm ends where the trajectory does (the TCP by the DH table).
  Eigen::VectorXd q(7);
  for (int k = 0; k < 7; ++k) q[k] = j["final_q"][static_cast<size_t>(k)].get<double>();
  EXPECT_LT((panda_dh_tcp(q) - panda_dh_tcp(kAside)).norm(), 1e-3);
  const std::string csv = test::read_text(dir + "/s.csv");
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",q_ref1,"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - 11), ",tool_error") << header;
}

TEST(SimulateCommand, FollowReportsTheEffortTheCollisionAndBadFiles) {
  const std::string dir = test::temp_dir();
  // Twenty times as fast: the effort limits (87 and 12 N m) do not suffice.
  write_quintic_csv(dir + "/fast.csv", 0.1);
  std::ofstream(dir + "/fast.yaml") << follow_scenario("fast.csv", "");
  const test::CliRun fast = run_varm({"simulate", dir + "/fast.yaml"});
  EXPECT_EQ(fast.exit_code, 1) << fast.err;
  const nlohmann::json j = nlohmann::json::parse(fast.out);
  EXPECT_EQ(j["status"], "effort exceeded");
  EXPECT_FALSE(j["follow"]["followed"].get<bool>());
  ASSERT_FALSE(j["follow"]["effort_exceeded_joints"].empty());
  for (const auto& joint : j["follow"]["effort_exceeded_joints"]) {
    const size_t k = joint.get<size_t>() - 1;
    EXPECT_GT(j["follow"]["peak_torques"][k].get<double>(), j["follow"]["effort_limits"][k].get<double>());
  }
  EXPECT_NE(fast.err.find("effort exceeded"), std::string::npos) << fast.err;
  EXPECT_NE(fast.err.find("(effort limit "), std::string::npos) << fast.err;

  // A box where the trajectory ends: the clearance along the executed motion fails.
  write_quintic_csv(dir + "/slow.csv", 2.0);
  const Eigen::Vector3d end = panda_dh_tcp(kAside);
  std::ofstream(dir + "/box.yaml") << follow_scenario(
      "slow.csv", "  - {box: {center: [" + std::to_string(end.x()) + ", " + std::to_string(end.y()) + ", " +
                      std::to_string(end.z()) + "], size: [0.06, 0.06, 0.06]}}\n");
  const test::CliRun hit = run_varm({"simulate", dir + "/box.yaml"});
  EXPECT_EQ(hit.exit_code, 1) << hit.err;
  const nlohmann::json h = nlohmann::json::parse(hit.out);
  EXPECT_EQ(h["status"], "collision");
  EXPECT_FALSE(h["follow"]["clearance_held"].get<bool>());
  EXPECT_LE(h["min_clearance"].get<double>(), 0.0);

  // A trajectory of another arm: exit 2 naming simulation.follow, no output.
  std::ofstream(dir + "/two.csv") << "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,0\n";
  std::ofstream(dir + "/bad.yaml") << follow_scenario("two.csv", "");
  const test::CliRun bad = run_varm({"simulate", dir + "/bad.yaml", "--json", dir + "/bad.json"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("simulation.follow (line 12): expected the header t,q1,q2,q3"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("found the header of 2 joints"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::file_exists(dir + "/bad.json"));
}

}  // namespace
}  // namespace varm
