// `varm react` (issue 31): the reactive controller in closed loop on the
// Panda's dynamics among moving obstacles. Properties: it reaches the goal of
// scenarios/panda_react_crossing.yaml with no contact by the exact moving check,
// the JSON has the step times and the CSV simulate's columns; bad input exits 2
// naming the field, and nothing is written.

#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

const std::string kMovingSphere = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_react_crossing.yaml";

std::string react_scenario_text() {
  std::ifstream in(kMovingSphere);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The file's arm path is relative to scenarios/.
  const std::string from = "urdf: ../robots/panda.urdf", to = "urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf";
  text.replace(text.find(from), from.size(), to);
  // Without its own controller: block (the tests add theirs).
  const std::string block = "controller:\n  rate: 1000\n  speed: 0.25\n";
  if (text.find(block) != std::string::npos) text.replace(text.find(block), block.size(), "");
  return text;
}

TEST(ReactCommand, ReachesThePandaGoalWithABallCrossingItWithNoContact) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = test::run_varm({"react", kMovingSphere, "--json", dir + "/r.json", "--csv", dir + "/r.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/r.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j["reached"].get<bool>());
  EXPECT_EQ(j["status"], "goal reached");
  EXPECT_FALSE(j["contact"].get<bool>());
  EXPECT_GT(j["min_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(j["moving_check"]["collision_free"].get<bool>());
  EXPECT_LE(j["end_error"].get<double>(), 0.005);
  for (const char* k : {"median", "p99", "max"}) EXPECT_GE(j["step_time_us"][k].get<double>(), 0.0) << k;
  EXPECT_LE(j["step_time_us"]["median"].get<double>(), j["step_time_us"]["p99"].get<double>());
  EXPECT_LE(j["step_time_us"]["p99"].get<double>(), j["step_time_us"]["max"].get<double>());
  std::ifstream csv(dir + "/r.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header.rfind("t,q1,", 0), 0u) << header;
  EXPECT_NE(r.err.find("varm react: panda_react_crossing: goal reached"), std::string::npos) << r.err;
}

TEST(ReactCommand, ABallThroughTheGoalIsAvoidedWithTheDamperAndHitsWithout) {
  // scenarios/panda_react_crossing.yaml: the ball crosses the goal after the
  // arm arrives; with controller.damper off it hits the arm resting there.
  const std::string dir = test::temp_dir();
  const std::string on = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_react_crossing.yaml";
  const std::string off = dir + "/off.yaml";
  {
    std::ifstream in(on);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string from = "urdf: ../robots/panda.urdf";
    text.replace(text.find(from), from.size(), "urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
    const std::string rate = "  rate: 1000\n";
    text.replace(text.find(rate), rate.size(), rate + "  damper: false\n");
    std::ofstream(off) << text;
  }
  const test::CliRun a = test::run_varm({"react", on, "--json", dir + "/on.json"});
  const test::CliRun b = test::run_varm({"react", off, "--json", dir + "/off.json"});
  EXPECT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(b.exit_code, 1) << b.err;
  std::ifstream ia(dir + "/on.json"), ib(dir + "/off.json");
  const nlohmann::json ja = nlohmann::json::parse(ia), jb = nlohmann::json::parse(ib);
  EXPECT_GT(ja["damped_periods"].get<int>(), 0);
  EXPECT_EQ(jb["damped_periods"].get<int>(), 0);
  EXPECT_GT(ja["min_clearance"].get<double>(), 0.0);
  EXPECT_FALSE(ja["contact"].get<bool>());
  EXPECT_LE(jb["min_clearance"].get<double>(), 0.0);
  EXPECT_TRUE(jb["contact"].get<bool>());
  EXPECT_EQ(jb["status"], "collision");
}

TEST(ReactCommand, BadInputExits2NamingTheFieldAndWritesNothing) {
  const std::string dir = test::temp_dir();
  for (const auto& [block, field] : std::vector<std::pair<std::string, std::string>>{
           {"controller: {rate: 0}\n", "controller.rate"},
           {"controller: {influence: 0.01}\n", "controller.influence"},
           {"controller: {zzzz: 1}\n", "controller"},
           {"controller: {rate: 3000}\n", "controller.rate"}}) {
    const std::string path = dir + "/bad.yaml";
    std::ofstream(path) << react_scenario_text() << block;
    const test::CliRun r = test::run_varm({"react", path, "--json", dir + "/bad.json"});
    EXPECT_EQ(r.exit_code, 2) << block << r.err;
    EXPECT_NE(r.err.find(field), std::string::npos) << block << r.err;
    EXPECT_FALSE(std::ifstream(dir + "/bad.json").good()) << block;
  }
}

}  // namespace
}  // namespace varm
