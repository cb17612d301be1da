// Trajectory files (io/read/trajectory_file.hpp) and `simulation.follow` in a
// scenario (io/read/simulation_io.cpp): the CSV and JSON of `varm plan
// --trajectory` read alike; every bad file is an InputError naming
// simulation.follow with what was expected and found.

#include "varm/io/read/trajectory_file.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/simulation_io.hpp"

namespace varm {
namespace {

const char* const kCsv2 =
    "t,q1,q2,qd1,qd2,qdd1,qdd2\n"
    "0,0.1,0.2,0,0,1,-1\n"
    "0.5,0.225,0.075,0.5,-0.5,1,-1\r\n"
    "1,0.6,-0.3,1,-1,1,-1\n\n";

const char* const kJson2 = R"({"t": [0, 0.5, 1], "rate": 2, "duration": 1,
  "q": [[0.1, 0.2], [0.225, 0.075], [0.6, -0.3]],
  "qd": [[0, 0], [0.5, -0.5], [1, -1]],
  "qdd": [[1, -1], [1, -1], [1, -1]], "waypoint_times": [0, 1]})";

std::string file_in(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir + "/" + name) << text;
  return dir + "/" + name;
}

std::string error_of(const std::string& path, int joints = 2) {
  try {
    io::read_trajectory_file(path, joints, "simulation.follow (line 3)");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryFile, CsvAndJsonReadAlike) {
  const std::string dir = test::temp_dir();
  const TimedTrajectory c = io::read_trajectory_file(file_in(dir, "a.csv", kCsv2), 2, "f");
  const TimedTrajectory j = io::read_trajectory_file(file_in(dir, "a.JSON", kJson2), 2, "f");
  ASSERT_EQ(c.t.size(), 3);
  EXPECT_EQ(c.t, j.t);
  EXPECT_EQ(c.q, j.q);
  EXPECT_EQ(c.qd, j.qd);
  EXPECT_EQ(c.qdd, j.qdd);
  EXPECT_EQ(c.duration, 1.0);
  EXPECT_EQ(c.q(1, 2), -0.3);
  EXPECT_EQ(c.qd(0, 1), 0.5);
  EXPECT_EQ(c.qdd(1, 0), -1.0);
}

TEST(TrajectoryFile, BadFilesNameTheFieldAndWhatWasFound) {
  const std::string dir = test::temp_dir();
  struct Case {
    std::string name, text, expect;
  };
  const std::vector<Case> cases = {
      {"a.txt", kCsv2, "a file named .csv or .json"},
      {"b.csv", "", "an empty file"},
      {"c.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n", "at least one sample"},
      {"d.csv", "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0,0,0,0,0,0,0,0,0,0\n", "the header of 3 joints"},
      {"e.csv", "time,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,0\n", "the header 'time,q1"},
      {"f.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0\n", "6 at line 2"},
      {"g.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,x,0,0,0,0\n", "column q2, found 'x' at line 2"},
      {"h.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,nan\n", "column qdd2"},
      {"i.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,0\n0,0,0,0,0,0,0\n", "strictly increasing times in t"},
      {"j.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0.1,0,0,0,0,0,0\n", "a first sample at t = 0 in t"},
      {"k.csv", "t,q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0,1e999\n", "column qdd2"},
      {"l.json", "{\"t\": [0, 1], \"q\": [[0, 0]], \"qd\": [[0, 0], [0, 0]], \"qdd\": [[0, 0], [0, 0]]}",
       "one list \"q\" entry per sample"},
      {"m.json", "{\"t\": [0, 1], \"q\": [[0, 0], [0]], \"qd\": [[0, 0], [0, 0]], \"qdd\": [[0, 0], [0, 0]]}",
       "2 values per sample (one per joint), found q[2] with 1"},
      {"n.json", "{\"t\": [0, 1], \"q\": [[0, 0], [0, 0]], \"qd\": [[0, 0], [0, 0]]}", "a list \"qdd\", found none"},
      {"o.json", "[1, 2]", "a JSON object"},
      {"p.json", "{\"t\": [0, 1], ", "a syntax error"},
      {"q.json", "{\"t\": [0, \"1\"], \"q\": [[0, 0], [0, 0]], \"qd\": [[0, 0], [0, 0]], \"qdd\": [[0, 0], [0, 0]]}",
       "t[2] not one"},
      {"r.json", "{\"t\": [0, 1, 0.5], \"q\": [[0, 0], [0, 0], [0, 0]], \"qd\": [[0, 0], [0, 0], [0, 0]], "
                 "\"qdd\": [[0, 0], [0, 0], [0, 0]]}",
       "strictly increasing times in t, found 0.5 s at sample 3"},
  };
  for (const Case& c : cases) {
    const std::string message = error_of(file_in(dir, c.name, c.text));
    EXPECT_EQ(message.rfind("simulation.follow (line 3): expected ", 0), 0u) << c.name << ": " << message;
    EXPECT_NE(message.find(c.expect), std::string::npos) << c.name << ": " << message;
    EXPECT_NE(message.find(c.name + "'"), std::string::npos) << c.name << ": " << message;  // the file
  }
  EXPECT_NE(error_of(dir + "/missing.csv").find("no such file"), std::string::npos);
  std::filesystem::create_directory(dir + "/folder.csv");
  EXPECT_NE(error_of(dir + "/folder.csv").find("a directory"), std::string::npos);
}

// A two-link arm whose scenario names a trajectory file next to it.
std::string scenario_text(const std::string& simulation) {
  return "arm: {planar: {links: {count: 2, length: 0.4, mass: 1}}}\nstart: [0.1, 0.2]\ngoal: [0.5, 0.2]\n"
         "simulation:\n" +
         simulation;
}

io::Scenario load_in(const std::string& dir, const std::string& simulation) {
  return io::load_scenario(file_in(dir, "s.yaml", scenario_text(simulation)));
}

std::string load_error(const std::string& dir, const std::string& simulation) {
  try {
    io::read_following(load_in(dir, simulation));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TrajectoryFile, FollowIsReadRelativeToTheScenario) {
  const std::string dir = test::temp_dir();
  std::filesystem::create_directory(dir + "/traj");
  file_in(dir + "/traj", "a.csv", kCsv2);
  const io::Scenario s = load_in(dir, "  follow: traj/a.csv\n  settle_time: 0.25\n  tracking_tolerance: 0.002\n"
                                      "  feed_forward: false\n  gains: {k: 10, b: 1}\n");
  ASSERT_TRUE(s.simulation.follow);
  EXPECT_EQ(s.simulation.follow->t.size(), 3);
  EXPECT_EQ(s.simulation.follow_written, "traj/a.csv");
  const TrajectoryFollowing f = io::read_following(s);
  EXPECT_EQ(f.options().settle_time, 0.25);
  EXPECT_EQ(f.options().tracking_tolerance, 0.002);
  EXPECT_FALSE(f.options().feed_forward);
  EXPECT_EQ(f.simulation().controller().gains().k[1], 10.0);
  EXPECT_TRUE(std::isinf(f.effort()[0]));  // a planar arm: no effort limits
  EXPECT_EQ(f.periods(), 1250);             // (1 s + 0.25 s) / 1 ms
  // Without follow there is nothing to follow.
  EXPECT_THROW(io::read_following(load_in(dir, "  gains: {k: 10}\n")), InputError);
}

TEST(TrajectoryFile, BadFollowKeysNameTheirField) {
  const std::string dir = test::temp_dir();
  file_in(dir, "a.csv", kCsv2);
  file_in(dir, "three.csv", "t,q1,q2,q3,qd1,qd2,qd3,qdd1,qdd2,qdd3\n0,0,0,0,0,0,0,0,0,0\n");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  follow: missing.csv\n", "simulation.follow (line 5): expected a readable trajectory file, found no such file"},
      {"  follow: three.csv\n", "simulation.follow (line 5): expected the header t,q1,q2,qd1,qd2,qdd1,qdd2 (2 joints)"},
      {"  follow: [a.csv]\n", "simulation.follow (line 5): expected the path of a trajectory file"},
      {"  follow: a.csv\n  duration: 3\n", "simulation.duration (line 6): expected no 'duration' with 'follow'"},
      {"  follow: a.csv\n  end_point: {rule: goal}\n", "simulation.end_point (line 6): expected no 'end_point'"},
      {"  follow: a.csv\n  avoid_obstacles: true\n", "simulation.avoid_obstacles (line 6): expected false with 'follow'"},
      {"  follow: a.csv\n  settle_time: -1\n", "simulation.settle_time (line 6): expected a non-negative number"},
      {"  follow: a.csv\n  tracking_tolerance: 0\n", "simulation.tracking_tolerance (line 6): expected a positive"},
      {"  settle_time: 1\n", "simulation.settle_time (line 5): expected 'settle_time' only with 'follow: FILE'"},
      {"  follow: a.csv\n  settle_time: 1e6\n", "simulation.follow (line 5): expected at most 10^7 control periods"},
  };
  for (const auto& [simulation, expect] : cases) {
    const std::string message = load_error(dir, simulation);
    EXPECT_EQ(message.rfind(expect, 0), 0u) << simulation << "\n" << message;
  }
}

}  // namespace
}  // namespace varm
