// `varm simulate` on URDF arms (src/cli/simulate_command.cpp, issue 13 item 5):
// the Panda of scenarios/panda_reach.yaml reaches its 3D goal, checked with
// the Panda's DH table (robots/README.md) instead of the URDF; gravity along
// -z of the base frame; bad scenario input exits 2 naming its field.

#include <algorithm>
#include <cmath>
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

}  // namespace
}  // namespace varm
