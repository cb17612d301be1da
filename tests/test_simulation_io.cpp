#include "varm/io/simulation_io.hpp"

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics.hpp"

namespace varm {
namespace {

// scenarios/ next to this file's folder (CMake compiles it by its absolute path).
const std::string kScenarios = [] {
  const std::string file = __FILE__;
  return file.substr(0, file.find_last_of('/')) + "/../scenarios/";
}();

struct SimulationRun {
  io::Scenario scenario;
  Simulation simulation;
  SimulationResult result;
};

SimulationRun run_file(const std::string& name) {
  io::Scenario s = io::load_scenario(kScenarios + name);
  Simulation sim = io::read_simulation(s);
  SimulationResult r = simulate(sim, s.start);
  return {std::move(s), std::move(sim), std::move(r)};
}

SimulationRun run_document(const io::Field& root, const std::string& name) {
  io::Scenario s = io::read_scenario(root, name);
  Simulation sim = io::read_simulation(s);
  SimulationResult r = simulate(sim, s.start);
  return {std::move(s), std::move(sim), std::move(r)};
}

// Positions of the nine virtual points of Fig. 4a along a run's joint trajectory.
std::vector<Eigen::Matrix2Xd> fig4_point_traces(const Trajectory& tr) {
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  KinematicsData kin(arms);
  std::vector<Eigen::Matrix2Xd> traces(9, Eigen::Matrix2Xd(2, tr.samples));
  for (int s = 0; s < tr.samples; ++s) {
    compute_positions(arms, tr.q.col(s), kin);
    for (int i = 0; i < 9; ++i) traces[static_cast<size_t>(i)].col(s) = kin.points.col(i).head<2>();
  }
  return traces;
}

double length(const Eigen::Matrix2Xd& trace) {
  double l = 0;
  for (Eigen::Index s = 1; s < trace.cols(); ++s) l += (trace.col(s) - trace.col(s - 1)).norm();
  return l;
}

Eigen::Matrix2Xd end_trace(const Trajectory& tr) {
  return tr.points.block(tr.points.rows() - 2, 0, 2, tr.samples);
}

// Mean distance of the virtual points of Fig. 4a from joint 1 (the base) at the end.
double mean_distance_to_base(const SimulationRun& r) {
  const Trajectory& tr = r.result.trajectory;
  double sum = 0;
  for (int i = 0; i < 9; ++i) sum += tr.points.block<2, 1>(2 * i, tr.samples - 1).norm();
  return sum / 9;
}

TEST(SimulationIo, Fig4aEndPointReachesTheGoalAndTheVirtualPointsHold) {
  const SimulationRun a = run_file("fig4a.yaml");
  ASSERT_EQ(a.result.status, SimulationStatus::GoalReached);
  EXPECT_LT(a.result.end_error, 0.005);
  // The same start and goal with the end-point alone (n = 1).
  io::Field root = io::load_document(kScenarios + "fig4a.yaml");
  root.node.remove("points");
  root.node["simulation"].remove("virtual_points");
  const SimulationRun alone = run_document(root, "fig4a-alone");
  ASSERT_EQ(alone.scenario.arms.num_points(), 1);
  ASSERT_EQ(alone.result.status, SimulationStatus::GoalReached);
  // Every virtual point's path is compared on the same points.
  const auto held = fig4_point_traces(a.result.trajectory);
  const auto free = fig4_point_traces(alone.result.trajectory);
  double held_total = 0, free_total = 0;
  for (size_t i = 0; i < 9; ++i) {
    held_total += length(held[i]);
    free_total += length(free[i]);
  }
  EXPECT_LT(held_total, free_total);
  // The run's own traces are the same points.
  for (int i = 0; i < 9; ++i)
    EXPECT_NEAR(io::path_length(a.result.trajectory, i), length(held[static_cast<size_t>(i)]), 1e-9);
}

TEST(SimulationIo, Fig4bFollowsFig4aWhileTheArmFoldsTowardJoint1) {
  const SimulationRun a = run_file("fig4a.yaml");
  const SimulationRun b = run_file("fig4b.yaml");
  ASSERT_EQ(b.result.status, SimulationStatus::GoalReached);
  EXPECT_LT(b.result.end_error, 0.005);
  // Every sample of (b)'s end-point path lies within 5 cm (an eighth of a link) of (a)'s path.
  const Eigen::Matrix2Xd pa = end_trace(a.result.trajectory), pb = end_trace(b.result.trajectory);
  double worst = 0;
  for (Eigen::Index s = 0; s < pb.cols(); ++s)
    worst = std::max(worst, (pa.colwise() - pb.col(s)).colwise().norm().minCoeff());
  EXPECT_LT(worst, 0.05);
  EXPECT_LT(mean_distance_to_base(b), mean_distance_to_base(a));
}

TEST(SimulationIo, Fig4cJoint3AndTheEndPointMoveToTheGoal) {
  const SimulationRun c = run_file("fig4c.yaml");
  ASSERT_EQ(c.scenario.arms.num_points(), 2);
  ASSERT_EQ(c.result.status, SimulationStatus::GoalReached);
  EXPECT_LT(c.result.end_error, 0.005);
  const Trajectory& tr = c.result.trajectory;
  const Eigen::Vector2d goal = c.scenario.goal;
  for (int i = 0; i < 2; ++i) {
    const double before = (tr.points.block<2, 1>(2 * i, 0) - goal).norm();
    const double after = (tr.points.block<2, 1>(2 * i, tr.samples - 1) - goal).norm();
    EXPECT_LT(after, before) << "point " << i + 1;
  }
}

TEST(SimulationIo, DefaultsApplyWithoutASimulationBlock) {
  io::Field root = io::load_document(kScenarios + "fig4c.yaml");
  root.node.remove("simulation");
  const io::Scenario s = io::read_scenario(root, "defaults");
  const Simulation sim = io::read_simulation(s);
  const SimulationOptions defaults;
  EXPECT_EQ(sim.options().control_period, defaults.control_period);
  EXPECT_EQ(sim.options().gravity, Eigen::Vector3d::Zero());
  EXPECT_EQ(sim.controller().rule(0).rule, DisplacementRule::Hold);
  EXPECT_EQ(sim.controller().rule(1).rule, DisplacementRule::Goal);
}

// A scenario text: the fig4c arm with `simulation` replaced.
std::string scenario_with(const std::string& simulation_block) {
  return "arm:\n  planar:\n    links: {count: 3, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}\n"
         "points:\n  - {joint: 2}\n"
         "task: [x, y]\nstart: [0.3, 0.3, 0.3]\ngoal: [0.5, 0.6]\n" +
         simulation_block;
}

TEST(SimulationIo, CliWritesAllResults) {
  const std::string dir = test::temp_dir();
  const std::string in = test::temp_file(scenario_with("simulation:\n  duration: 10\n"
                                                       "  gains: {k: 20, b: [2, 1, 0.5]}\n"));
  const test::CliRun r = test::run_varm(
      {"simulate", in, "--json", dir + "/r.json", "--csv", dir + "/r.csv", "--svg", dir + "/r.svg"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir + "/r.json"));
  EXPECT_EQ(j["status"], "goal reached");
  EXPECT_TRUE(j["reached"].get<bool>());
  EXPECT_LT(j["end_error"].get<double>(), 0.005);
  EXPECT_LE(j["time_to_goal"].get<double>(), j["time"].get<double>());
  // CSV: a header and one row per sample, 1 + 3 m + 2 n columns.
  std::istringstream csv(test::read_text(dir + "/r.csv"));
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,q1,q2,q3,qd1", 0), 0u);
  const auto columns = [](const std::string& l) { return 1 + std::count(l.begin(), l.end(), ','); };
  EXPECT_EQ(columns(line), 1 + 9 + 4);
  while (std::getline(csv, line)) {
    EXPECT_EQ(columns(line), 14);
    EXPECT_EQ(line.find("nan"), std::string::npos);
    ++rows;
  }
  EXPECT_EQ(rows, j["samples"].get<int>());
  const std::string svg = test::read_text(dir + "/r.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
}

TEST(SimulationIo, CliTimeLimitExitsOne) {
  const std::string dir = test::temp_dir();
  const std::string in = test::temp_file(scenario_with("simulation:\n  duration: 0.05\n"));
  const test::CliRun r = test::run_varm({"simulate", in, "--json", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir + "/r.json"));
  EXPECT_EQ(j["status"], "time limit");
  EXPECT_TRUE(j["time_to_goal"].is_null());
}

TEST(SimulationIo, GravityMakesThePdLawSag) {
  // Eq. (17) has no gravity term: under gravity the arm settles short of the goal.
  const std::string dir = test::temp_dir();
  const std::string in = test::temp_file(scenario_with("simulation:\n  duration: 3\n  gravity: true\n"));
  const test::CliRun r = test::run_varm({"simulate", in, "--json", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir + "/r.json"));
  EXPECT_EQ(j["status"], "time limit");
  EXPECT_EQ(j["options"]["gravity"][1].get<double>(), -9.81);
  EXPECT_GT(j["end_error"].get<double>(), 0.005);
}

TEST(SimulationIo, CliBadSimulationBlocksExitTwoAndWriteNothing) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulation:\n  speed: 3\n", "simulation.speed (line 10)"},
      {"simulation:\n  gains: {k: -1}\n", "simulation.gains.k (line 10)"},
      {"simulation:\n  gains: {k: [1, 2]}\n", "simulation.gains.k (line 10)"},
      {"simulation:\n  step: 0.001\n  control_period: 0.0015\n", "simulation.control_period"},
      {"simulation:\n  gravity: [0, 1]\n", "simulation.gravity (line 10)"},
      {"simulation:\n  gravity: maybe\n", "simulation.gravity (line 10)"},
      {"simulation:\n  end_point: {rule: fly}\n", "simulation.end_point.rule (line 10)"},
      {"simulation:\n  end_point: {rule: hold, step: 1}\n", "simulation.end_point.step"},
      {"simulation:\n  virtual_points: {rule: joint, joint: 4}\n", "simulation.virtual_points.joint"},
      {"simulation:\n  virtual_points: {rule: point}\n", "simulation.virtual_points.point"},
      {"simulation:\n  rules: [{rule: hold}, {rule: hold}]\n", "simulation.rules (line 10)"},
      {"simulation:\n  rules: [{rule: goal, weight: 0}]\n", "simulation.rules[1].weight (line 10)"},
      {"simulation:\n  tolerance: .nan\n", "simulation.tolerance (line 10)"},
      {"simulation:\n  duration: 1e300\n", "simulation.duration"},
  };
  for (const auto& [block, field] : cases) {
    const std::string dir = test::temp_dir();
    const std::string in = test::temp_file(scenario_with(block));
    const test::CliRun r = test::run_varm(
        {"simulate", in, "--json", dir + "/r.json", "--csv", dir + "/r.csv", "--svg", dir + "/r.svg"});
    EXPECT_EQ(r.exit_code, 2) << block;
    EXPECT_NE(r.err.find(field), std::string::npos) << block << " -> " << r.err;
    EXPECT_EQ(r.err.find("nan nan"), std::string::npos);
    for (const char* f : {"/r.json", "/r.csv", "/r.svg"}) EXPECT_FALSE(test::file_exists(dir + f)) << block;
  }
}

TEST(SimulationIo, MasslessLinksAreRejected) {
  const std::string text =
      "arm:\n  planar:\n    links: [{length: 0.4, mass: 1, com: 0.2}, {length: 0.4}]\n"
      "task: [x, y]\nstart: [0.3, 0.3]\ngoal: [0.5, 0.3]\n";
  const test::CliRun r = test::run_varm({"simulate", test::temp_file(text)});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("arm.planar.links[2].mass"), std::string::npos) << r.err;
}

TEST(SimulationIo, UnwritableOutputLeavesNoOtherFile) {
  const std::string dir = test::temp_dir();
  const std::string in = test::temp_file(scenario_with(""));
  const test::CliRun r =
      test::run_varm({"simulate", in, "--json", dir + "/r.json", "--svg", dir + "/missing/r.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(test::file_exists(dir + "/r.json"));
}

}  // namespace
}  // namespace varm
