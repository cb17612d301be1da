// `varm srdf` (src/cli/srdf_command.cpp): an SRDF of a URDF arm whose
// disable_collisions come from sampling, deterministic for a seed, that a
// scenario's `arm.srdf` reads back; bad input exits 2 with no output written.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"

namespace varm {
namespace {

using test::run_varm;

const std::string kRobotsDir = std::string(VARM_SOURCE_DIR) + "/robots/";

TEST(SrdfCommand, WritesAnSrdfThatAScenarioReads) {
  const std::string dir = test::temp_dir();
  const test::CliRun r = run_varm({"srdf", kRobotsDir + "panda.yaml", "--samples", "2000", "--seed", "5", "-o",
                                   dir + "/panda.srdf"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("varm srdf: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("Never"), std::string::npos) << r.err;
  const std::string text = test::read_text(dir + "/panda.srdf");
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<robot name=\"panda\">"), std::string::npos);
  // The group as MoveIt's Panda configuration names it: <robot>_arm.
  EXPECT_NE(text.find("<group name=\"panda_arm\">"), std::string::npos) << text;
  EXPECT_NE(text.find("<chain base_link=\"panda_link0\" tip_link=\"panda_hand_tcp\" />"), std::string::npos) << text;
  EXPECT_NE(text.find("link1=\"panda_link0\" link2=\"panda_link1\" reason=\"Adjacent\""), std::string::npos);
  EXPECT_NE(text.find("reason=\"Never\""), std::string::npos);
  EXPECT_NE(text.find("--samples 2000 --seed 5"), std::string::npos);
  // The same seed writes the same file; standard output without -o.
  const test::CliRun again = run_varm({"srdf", kRobotsDir + "panda.yaml", "--samples", "2000", "--seed", "5"});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, text);
  // A scenario at the ready pose with it plans from there.
  std::ofstream(dir + "/s.yaml") << "arm: {urdf: " + kRobotsDir + "panda.urdf, tip_link: panda_hand_tcp, srdf: panda.srdf}\n"
                                    "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.45, 0.15, 0.45]\n";
  const test::CliRun plan = run_varm({"plan", dir + "/s.yaml", "--planner", "local", "--json", dir + "/p.json"});
  EXPECT_NE(plan.exit_code, 2) << plan.err;
  EXPECT_EQ(plan.err.find("meeting link"), std::string::npos) << plan.err;
}

// --group names the group; the command line in the comment says so.
TEST(SrdfCommand, GroupNamesTheChain) {
  const test::CliRun r =
      run_varm({"srdf", kRobotsDir + "ur5.yaml", "--samples", "200", "--seed", "2", "--group", "manipulator"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("<group name=\"manipulator\">"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<chain base_link=\"base_link\" tip_link=\"tool0\" />"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--group manipulator"), std::string::npos) << r.out;
  const test::CliRun d = run_varm({"srdf", kRobotsDir + "ur5.yaml", "--samples", "200", "--seed", "2"});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  EXPECT_NE(d.out.find("<group name=\"ur5_arm\">"), std::string::npos) << d.out;
}

TEST(SrdfCommand, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = test::temp_dir();
  const std::string out = dir + "/x.srdf";
  const std::string planar = test::temp_file("arm: {planar: {links: {count: 2, length: 0.4}}}\n");
  const std::string no_arm = test::temp_file("name: nothing\n");
  const std::string typo = test::temp_file("arm: {urdf: " + kRobotsDir + "panda.urdf, tip_lnk: tool0}\n");
  const std::string bad_srdf =
      test::temp_file("arm: {urdf: " + kRobotsDir + "panda.urdf, tip_link: panda_hand_tcp, srdf: " + out + ".missing}\n");
  const std::vector<std::vector<std::string>> runs = {
      {"srdf", planar, "-o", out},
      {"srdf", no_arm, "-o", out},
      {"srdf", typo, "-o", out},
      {"srdf", bad_srdf, "-o", out},
      {"srdf", kRobotsDir + "ur5.yaml", "--samples", "0", "-o", out},
      {"srdf", kRobotsDir + "ur5.yaml", "--samples", "x", "-o", out},
      {"srdf", kRobotsDir + "ur5.yaml", "-o", dir + "/no/such/folder/x.srdf"},
      {"srdf", kRobotsDir + "ur5.yaml", "-o", kRobotsDir + "ur5.yaml"},  // the input itself
      {"srdf"},
  };
  for (const auto& args : runs) {
    const test::CliRun r = run_varm(args);
    const std::string what = args.size() > 1 ? args[1] : "no file";
    EXPECT_EQ(r.exit_code, 2) << what << ": " << r.err;
    EXPECT_FALSE(r.err.empty()) << what;
    EXPECT_FALSE(test::file_exists(out)) << what;
  }
  EXPECT_NE(run_varm({"srdf", planar}).err.find("a URDF arm"), std::string::npos);
  EXPECT_NE(run_varm({"srdf", bad_srdf}).err.find("arm.srdf"), std::string::npos);
}

}  // namespace
}  // namespace varm
