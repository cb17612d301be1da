#include "varm/io/write/trajectory_output.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace varm {
namespace trajectory_output_test {
namespace {

// A trajectory made by hand: m joints, n samples at `rate`, numbers that
// need all 17 digits (and a last spacing shorter than 1/rate).
TimedTrajectory hand_made(int m, int n, double rate, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-3, 3);
  TimedTrajectory tr;
  tr.t.resize(n);
  tr.q.resize(m, n);
  tr.qd.resize(m, n);
  tr.qdd.resize(m, n);
  for (int s = 0; s < n; ++s) {
    tr.t[s] = s + 1 < n || n == 1 ? s / rate : (n - 1.5) / rate;
    for (int k = 0; k < m; ++k) {
      tr.q(k, s) = u(rng) / 3.0;
      tr.qd(k, s) = u(rng) * 1e-7;
      tr.qdd(k, s) = u(rng) * 1e5;
    }
  }
  tr.duration = tr.t[n - 1];
  tr.waypoint_times = {0.0, tr.duration / 3, tr.duration};
  return tr;
}

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, sep)) out.push_back(cell);
  return out;
}

TEST(TrajectoryOutput, CsvReadsBackAsTheSameNumbers) {
  const TimedTrajectory tr = hand_made(3, 7, 1000);
  std::ostringstream out;
  io::write_trajectory_csv(out, tr);
  std::istringstream in(out.str());
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3");
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    ASSERT_EQ(cells.size(), 10u) << line;
    EXPECT_EQ(std::stod(cells[0]), tr.t[rows]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::stod(cells[1 + k]), tr.q(k, rows));
      EXPECT_EQ(std::stod(cells[4 + k]), tr.qd(k, rows));
      EXPECT_EQ(std::stod(cells[7 + k]), tr.qdd(k, rows));
    }
    ++rows;
  }
  EXPECT_EQ(rows, 7);
}

TEST(TrajectoryOutput, JsonReadsBackAsTheSameNumbers) {
  const TimedTrajectory tr = hand_made(2, 5, 250);
  io::TrajectoryHeader h;
  h.options.rate = 250;
  h.options.method = TimingMethod::Trapezoid;
  h.options.velocity_scaling = 0.5;
  h.limits.velocity = Eigen::Vector2d(1.1, 2.2);
  h.limits.acceleration = Eigen::Vector2d(3.3, 4.4);
  h.joints = {"joint1", "joint2"};
  TimingResult r;
  r.trajectory = tr;
  r.waypoints = 3;
  r.max_deviation = 0.004;
  std::ostringstream out;
  io::write_trajectory_json(out, h, r);
  const nlohmann::json j = nlohmann::json::parse(out.str());
  EXPECT_EQ(j["rate"], 250.0);
  EXPECT_EQ(j["method"], "trapezoid");
  EXPECT_EQ(j["duration"].get<double>(), tr.duration);
  EXPECT_EQ(j["max_velocity_scaling_factor"], 0.5);
  EXPECT_EQ(j["max_acceleration_scaling_factor"], 1.0);
  EXPECT_EQ(j["max_deviation"], 0.01);
  EXPECT_EQ(j["joints"], nlohmann::json({"joint1", "joint2"}));
  EXPECT_EQ(j["limits"]["velocity"], nlohmann::json({1.1, 2.2}));
  EXPECT_EQ(j["limits"]["acceleration"], nlohmann::json({3.3, 4.4}));
  EXPECT_TRUE(j["limits"]["jerk"].is_null());
  EXPECT_EQ(j["samples"], 5);
  EXPECT_EQ(j["waypoints"], 3);
  EXPECT_EQ(j["deviation"], 0.004);
  ASSERT_EQ(j["waypoint_times"].size(), 3u);
  for (size_t w = 0; w < 3; ++w) EXPECT_EQ(j["waypoint_times"][w].get<double>(), tr.waypoint_times[w]);
  ASSERT_EQ(j["t"].size(), 5u);
  for (const char* key : {"q", "qd", "qdd"}) ASSERT_EQ(j[key].size(), 5u) << key;
  for (int s = 0; s < 5; ++s) {
    EXPECT_EQ(j["t"][s].get<double>(), tr.t[s]);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(j["q"][s][k].get<double>(), tr.q(k, s));
      EXPECT_EQ(j["qd"][s][k].get<double>(), tr.qd(k, s));
      EXPECT_EQ(j["qdd"][s][k].get<double>(), tr.qdd(k, s));
    }
  }
  // With jerk limits.
  h.limits.jerk = Eigen::Vector2d(50, 60);
  std::ostringstream with_jerk;
  io::write_trajectory_json(with_jerk, h, r);
  EXPECT_EQ(nlohmann::json::parse(with_jerk.str())["limits"]["jerk"], nlohmann::json({50.0, 60.0}));
}

TEST(TrajectoryOutput, OneSampleIsStillAFile) {
  const TimedTrajectory tr = hand_made(4, 1, 1000);
  std::ostringstream csv, json;
  io::write_trajectory_csv(csv, tr);
  const std::string text = csv.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
  io::TrajectoryHeader h;
  h.joints = {"a", "b", "c", "d"};
  TimingResult r;
  r.trajectory = tr;
  io::write_trajectory_json(json, h, r);
  const nlohmann::json j = nlohmann::json::parse(json.str());
  EXPECT_EQ(j["q"].size(), 1u);
  EXPECT_EQ(j["q"][0].size(), 4u);
}

TEST(TrajectoryOutput, FormatByExtension) {
  EXPECT_EQ(io::trajectory_format("out/a.csv"), "csv");
  EXPECT_EQ(io::trajectory_format("A.JSON"), "json");
  EXPECT_EQ(io::trajectory_format("a.yaml"), "");
  EXPECT_EQ(io::trajectory_format("dir.csv/a"), "");
  EXPECT_EQ(io::trajectory_format("-"), "");
}

TEST(TrajectoryOutput, SummaryHoldsTheTimingsNumbers) {
  TimingResult r;
  r.trajectory = hand_made(2, 9, 100);
  r.waypoints = 4;
  r.max_deviation = 0.003;
  io::TrajectoryHeader h;
  h.options.rate = 100;
  const nlohmann::json j = io::trajectory_summary_json(h, r);
  EXPECT_EQ(j["samples"], 9);
  EXPECT_EQ(j["duration"].get<double>(), r.trajectory.duration);
  EXPECT_EQ(j["waypoints"], 4);
  EXPECT_EQ(j["deviation"], 0.003);
  EXPECT_EQ(j["max_deviation"], 0.01);
  EXPECT_EQ(j["method"], "time_optimal");
}

}  // namespace
}  // namespace trajectory_output_test
}  // namespace varm
