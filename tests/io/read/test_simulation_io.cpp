#include "varm/io/read/simulation_io.hpp"
#include "varm/io/write/simulation_output.hpp"

#include <cmath>
#include <sstream>


#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sample_arms.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

const std::string kScenarios = std::string(VARM_SOURCE_DIR) + "/scenarios/";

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

// The options' ranges are validate(SimulationOptions)'s alone; the file's
// errors name the key as written with its line, the rules between keys too.
TEST(SimulationIo, OptionErrorsAreValidatesWithTheLineOfTheKey) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulation:\n  step: 0.001\n  control_period: 0.0015\n",
       "simulation.control_period (line 11): expected a whole multiple of the integration step 0.001, found 0.0015"},
      {"simulation:\n  duration: 1e300\n", "simulation.duration (line 10): expected at most 10^7 control periods"},
      {"simulation:\n  rest_speed: 0\n", "simulation.rest_speed (line 10): expected a positive number, found 0"},
  };
  for (const auto& [block, message] : cases) {
    const test::CliRun r = test::run_varm({"simulate", test::temp_file(scenario_with(block))});
    EXPECT_EQ(r.exit_code, 2) << block;
    EXPECT_NE(r.err.find(message), std::string::npos) << block << " -> " << r.err;
  }
  SimulationOptions o;
  EXPECT_NO_THROW(validate(o));
  o.control_period = 0.0013;
  try {
    validate(o);
    ADD_FAILURE() << "validate accepts a control period of 2.6 steps";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "simulation.control_period");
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

TEST(SimulationIo, Fig6aNeverReportsReachedWithANegativeClearance) {
  // simulate used to ignore obstacles: "goal reached" through a circle (-0.12 m).
  const SimulationRun r = run_file("fig6a.yaml");
  ASSERT_TRUE(r.simulation.avoids_obstacles());
  EXPECT_TRUE(std::isfinite(r.result.min_clearance));
  EXPECT_FALSE(r.result.reached && r.result.min_clearance <= 0);
  EXPECT_EQ(r.result.min_clearance > 0, r.result.status != SimulationStatus::Collision);
  // The reported clearance bounds that of every sample from below.
  KinematicsData kin(r.simulation.arms());
  for (int s = 0; s < r.result.trajectory.samples; ++s) {
    compute_positions(r.simulation.arms(), r.result.trajectory.q.col(s), kin);
    ASSERT_GE(clearance(r.simulation.arms(), r.simulation.obstacles()->obstacles, kin,
                        r.simulation.collision_options()),
              r.result.min_clearance);
  }
  // Driven by the rules alone, the same arm runs into the lower circle.
  io::Field root = io::load_document(kScenarios + "fig6a.yaml");
  root.node["simulation"]["avoid_obstacles"] = false;
  const SimulationRun straight = run_document(root, "fig6a-straight");
  EXPECT_EQ(straight.result.status, SimulationStatus::Collision);
  EXPECT_FALSE(straight.result.reached);
}

TEST(SimulationIo, SolverAndCheckKeysAreRead) {
  const io::Scenario s = io::read_scenario(
      io::parse_document(scenario_with("simulation:\n  solver: {decomposition: svd, max_step_norm: 0.5}\n"
                                       "  energy_tolerance: 1e-4\n  max_joint_motion: 0.02\n"),
                         "keys"),
      "keys");
  const Simulation sim = io::read_simulation(s);
  EXPECT_EQ(sim.controller().solver_options().decomposition, RankDecomposition::Svd);
  EXPECT_EQ(sim.controller().solver_options().max_step_norm, 0.5);
  EXPECT_EQ(sim.options().energy_tolerance, 1e-4);
  EXPECT_EQ(sim.options().max_joint_motion, 0.02);
  EXPECT_FALSE(sim.obstacles().has_value());
}

TEST(SimulationIo, CliRefusesBadNewKeysRulesAmongObstaclesAndAStartInCollision) {
  const std::string circle = "obstacles:\n  - {circle: {center: [0.2, 0.6], radius: 0.1}}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"simulation:\n  solver: {decomposition: cholesky}\n", "simulation.solver.decomposition"},
      {"simulation:\n  energy_tolerance: 0\n", "simulation.energy_tolerance"},
      {"simulation:\n  max_joint_motion: -1\n", "simulation.max_joint_motion"},
      {"simulation:\n  avoid_obstacles: maybe\n" + circle, "simulation.avoid_obstacles"},
      {"simulation:\n  rules: [{rule: hold}]\n" + circle, "simulation.rules"},
      {"simulation:\n  end_point: {rule: goal}\n" + circle, "simulation.end_point"},
      // A circle on the start's second link.
      {"obstacles:\n  - {circle: {center: [0.55, 0.23], radius: 0.05}}\n", "start"},
      {circle + "planner: {search_radius: -1}\n", "planner.search_radius"},
  };
  for (const auto& [block, field] : cases) {
    const std::string dir = test::temp_dir();
    const test::CliRun r = test::run_varm({"simulate", test::temp_file(scenario_with(block)), "--json", dir + "/r.json"});
    EXPECT_EQ(r.exit_code, 2) << block << " -> " << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << block << " -> " << r.err;
    EXPECT_FALSE(test::file_exists(dir + "/r.json")) << block;
  }
  // With avoid_obstacles: false the rules drive the arm, and the circle is checked.
  const std::string dir = test::temp_dir();
  const test::CliRun r = test::run_varm(
      {"simulate", test::temp_file(scenario_with("simulation:\n  avoid_obstacles: false\n  end_point: {rule: goal}\n" + circle)),
       "--json", dir + "/r.json"});
  EXPECT_NE(r.exit_code, 2) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir + "/r.json"));
  EXPECT_FALSE(j["avoid_obstacles"].get<bool>());
  EXPECT_TRUE(j["min_clearance"].is_number());
}

TEST(SimulationIo, CliWarnsOfGainsThatTheStabilityRuleRejectsAndEndsInaccurate) {
  // The eight-link arm of issue 12 (masses 1.0 ... 0.1 kg, k = 80 ... 2,
  // b = 8 ... 0.2): it used to report "goal reached" after 3192 rad/s.
  const std::string text =
      "name: eight\n"
      "arm:\n"
      "  planar:\n"
      "    links:\n"
      "      - {length: 0.3, mass: 1, com: 0.15, inertia: 0.0075}\n"
      "      - {length: 0.25, mass: 0.8714, com: 0.125, inertia: 0.004539}\n"
      "      - {length: 0.2, mass: 0.7429, com: 0.1, inertia: 0.002476}\n"
      "      - {length: 0.18, mass: 0.6143, com: 0.09, inertia: 0.001659}\n"
      "      - {length: 0.15, mass: 0.4857, com: 0.075, inertia: 0.0009107}\n"
      "      - {length: 0.12, mass: 0.3571, com: 0.06, inertia: 0.0004286}\n"
      "      - {length: 0.1, mass: 0.2286, com: 0.05, inertia: 0.0001905}\n"
      "      - {length: 0.08, mass: 0.1, com: 0.04, inertia: 5.333e-05}\n"
      "points:\n"
      "  - {joint: 2}\n"
      "  - {joint: 3}\n"
      "  - {joint: 4}\n"
      "  - {joint: 5}\n"
      "  - {joint: 6}\n"
      "  - {joint: 7}\n"
      "  - {joint: 8}\n"
      "task: [x, y]\n"
      "start: [0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3]\n"
      "goal: [0.3, 1.0]\n"
      "simulation:\n"
      "  gains: {k: [80, 68.86, 57.71, 46.57, 35.43, 24.29, 13.14, 2], b: [8, 6.886, 5.771, 4.657, 3.543, 2.429, 1.314, 0.2]}\n"
      "  virtual_points: {rule: hold}\n";
  const std::string dir = test::temp_dir();
  const test::CliRun r = test::run_varm({"simulate", test::temp_file(text), "--json", dir + "/r.json"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const auto j = nlohmann::json::parse(test::read_text(dir + "/r.json"));
  EXPECT_EQ(j["status"], "inaccurate");
  EXPECT_FALSE(j["reached"].get<bool>());
  // One of the two checks failed.
  EXPECT_TRUE(j["max_joint_motion"].get<double>() > j["options"]["max_joint_motion"].get<double>() ||
              j["energy_error"].get<double>() > j["options"]["energy_tolerance"].get<double>());
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(r.err.find("warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(j["warnings"][0].get<std::string>()), std::string::npos);
}

TEST(SimulationIo, SingularRunawayIsInaccurateNotANumericalBlowUp) {
  // Fig. 4c with a goal beyond joint 3's reach: links 1 and 2 are driven into
  // the straight, singular pose where the step for joint 3 grows without
  // bound. The run used to go on to 1e9 rad/s and end in a numerical failure.
  io::Field root = io::load_document(kScenarios + "fig4c.yaml");
  root.node["goal"][0] = 0.5;
  root.node["goal"][1] = 1.0;
  const SimulationRun r = run_document(root, "fig4c-far");
  EXPECT_EQ(r.result.status, SimulationStatus::Inaccurate);
  EXPECT_TRUE(r.result.max_joint_motion > r.simulation.options().max_joint_motion ||
              r.result.energy_error > r.simulation.options().energy_tolerance);
  EXPECT_LT(r.result.peak_speed, 1e4);
  EXPECT_TRUE(r.result.final_q.allFinite());
  // simulation.solver.max_step_norm bounds dtheta: the same run stays
  // physical and ends at the time limit (the goal is out of joint 3's reach).
  root.node["simulation"]["solver"]["max_step_norm"] = 0.5;
  root.node["simulation"]["duration"] = 5;
  const SimulationRun bounded = run_document(root, "fig4c-far-bounded");
  EXPECT_EQ(bounded.result.status, SimulationStatus::TimeLimit);
  EXPECT_LE(bounded.result.energy_error, bounded.simulation.options().energy_tolerance);
  EXPECT_LT(bounded.result.peak_speed, 20.0);
}

TEST(SimulationIo, Fig4RunsPassTheChecksWithoutWarnings) {
  for (const char* name : {"fig4a.yaml", "fig4b.yaml", "fig4c.yaml"}) {
    const SimulationRun r = run_file(name);
    EXPECT_TRUE(r.result.reached) << name << ": " << to_string(r.result.status);
    EXPECT_TRUE(r.result.warnings.empty()) << name;
    EXPECT_LE(r.result.energy_error, r.simulation.options().energy_tolerance) << name;
    EXPECT_FALSE(std::isfinite(r.result.min_clearance)) << name;  // no obstacles, nothing checked
  }
}

TEST(SimulationIo, SvgSeparatesTitleAndLegendLabelsTheEndsAndDrawsObstacles) {
  SimulationRun r = run_file("fig6a.yaml");
  r.scenario.name = std::string(120, 'x');  // a long name
  const std::string svg = io::simulation_svg(r.scenario, r.simulation, r.result);
  EXPECT_NE(svg.find("start (t = 0)"), std::string::npos);
  EXPECT_NE(svg.find("end (t = "), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  EXPECT_NE(svg.find("n = 10 points in all"), std::string::npos);
  EXPECT_EQ(svg.find(std::string(60, 'x')), std::string::npos);  // shortened to fit
  // Both obstacles drawn, filled.
  size_t circles = 0;
  for (size_t at = svg.find("fill=\"#9aa0a6\""); at != std::string::npos; at = svg.find("fill=\"#9aa0a6\"", at + 1))
    ++circles;
  EXPECT_EQ(circles, 2u);
  // The caption and the legend sit on different lines.
  const size_t title = svg.find("xxxxx"), legend = svg.find("red: end-point");
  ASSERT_NE(title, std::string::npos);
  ASSERT_NE(legend, std::string::npos);
  auto y_of = [&](size_t at) {
    const size_t tag = svg.rfind("<text", at);
    const size_t y = svg.find(" y=\"", tag);
    return std::stod(svg.substr(y + 4));
  };
  EXPECT_GE(std::abs(y_of(title) - y_of(legend)), 13.0);
}

}  // namespace
}  // namespace varm
