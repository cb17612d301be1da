// SRDF files (src/io/read/srdf.cpp): disable_collisions read as ignored chain-link
// pairs (names through UrdfArm::link_names, conservative for bodies of
// several URDF links), bad files refused naming arm.srdf, the SRDF written
// from sampled pairs read back as the same pairs, and the shipped robots
// starting at their ready (Panda) and home (UR5) poses with their SRDFs.

#include "varm/io/read/srdf.hpp"

#include <algorithm>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/run/srdf_run.hpp"

namespace varm {
namespace {

const std::string kRobotDir = std::string(VARM_SOURCE_DIR) + "/robots/";

const io::UrdfArm& srdf_panda() {
  static const io::UrdfArm arm = io::load_urdf(kRobotDir + "panda.urdf", "panda_link0", "panda_hand_tcp");
  return arm;
}
const std::vector<std::string>& srdf_panda_links() {
  static const std::vector<std::string> names = io::urdf_link_names(test::read_text(kRobotDir + "panda.urdf"));
  return names;
}

std::string srdf_doc(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"panda\">\n" + body + "</robot>\n"; }
std::string srdf_disable(const std::string& a, const std::string& b) {
  return "  <disable_collisions link1=\"" + a + "\" link2=\"" + b + "\" reason=\"Never\"/>\n";
}

// The message of the InputError that `f` throws ("" when none).
template <typename F>
std::string srdf_error_of(F&& f, std::string* field = nullptr) {
  try {
    f();
  } catch (const InputError& e) {
    if (field) *field = e.field();
    return e.what();
  }
  return "";
}

TEST(Srdf, LinkNamesBecomeChainLinkPairs) {
  // panda_link3 is chain link 3; panda_link0 is the base (0).
  const io::SrdfPairs p = io::parse_srdf(
      srdf_doc(srdf_disable("panda_link3", "panda_link5") + srdf_disable("panda_link1", "panda_link0")), srdf_panda(), srdf_panda_links());
  EXPECT_EQ(p.ignore, (std::vector<std::array<int, 2>>{{0, 1}, {3, 5}}));
  EXPECT_TRUE(p.warnings.empty());
  // Pairs within one body (link 7 and the hand on its flange) are no chain pair.
  EXPECT_TRUE(io::parse_srdf(srdf_doc(srdf_disable("panda_link7", "panda_hand")), srdf_panda(), srdf_panda_links()).ignore.empty());
}

TEST(Srdf, AChainPairIsIgnoredOnlyWhenEveryGeometryPairIsDisabled) {
  // Chain link 7 is panda_link7 and the hand, both with geometry.
  const std::vector<std::string> seven = io::srdf_body_links(srdf_panda(), 7);
  ASSERT_NE(std::find(seven.begin(), seven.end(), "panda_hand"), seven.end());
  ASSERT_NE(std::find(seven.begin(), seven.end(), "panda_link7"), seven.end());
  const io::SrdfPairs part = io::parse_srdf(srdf_doc(srdf_disable("panda_link5", "panda_link7")), srdf_panda(), srdf_panda_links());
  EXPECT_TRUE(part.ignore.empty());
  ASSERT_EQ(part.warnings.size(), 1u);
  EXPECT_NE(part.warnings[0].find("[5, 7]"), std::string::npos) << part.warnings[0];
  EXPECT_NE(part.warnings[0].find("in part"), std::string::npos) << part.warnings[0];
  EXPECT_NE(part.warnings[0].find("panda_link5/panda_hand"), std::string::npos) << part.warnings[0];
  std::string all;
  for (const std::string& b : seven) all += srdf_disable("panda_link5", b);
  const io::SrdfPairs whole = io::parse_srdf(srdf_doc(all), srdf_panda(), srdf_panda_links());
  EXPECT_EQ(whole.ignore, (std::vector<std::array<int, 2>>{{5, 7}}));
  EXPECT_TRUE(whole.warnings.empty());
}

TEST(Srdf, AnUnknownLinkIsAnErrorNamingArmSrdfWithDidYouMean) {
  std::string field;
  const std::string m = srdf_error_of(
      [] { io::parse_srdf(srdf_doc(srdf_disable("panda_link3", "panda_lnk5")), srdf_panda(), srdf_panda_links()); }, &field);
  EXPECT_EQ(field.rfind("arm.srdf", 0), 0u) << field;
  EXPECT_NE(m.find("'panda_lnk5'"), std::string::npos) << m;
  EXPECT_NE(m.find("did you mean \"panda_link5\""), std::string::npos) << m;
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
}

TEST(Srdf, MalformedFilesAreErrorsNamingArmSrdf) {
  const std::vector<std::string> bad = {
      "<robot name=\"panda\"><disable_collisions link1=\"panda_link1\" link2=\"panda_link3\"></robot>",
      "not xml at all",
      "",
      "<srdf><disable_collisions link1=\"panda_link1\" link2=\"panda_link3\"/></srdf>",
      srdf_doc("  <disable_collisions link1=\"panda_link1\"/>\n"),
      std::string(100000, '<') + "a>",
      [] {
        std::string deep;
        for (int i = 0; i < 100000; ++i) deep += "<a>";
        return deep;
      }(),
  };
  for (const std::string& text : bad) {
    std::string field;
    const std::string m = srdf_error_of([&] { io::parse_srdf(text, srdf_panda(), srdf_panda_links()); }, &field);
    EXPECT_EQ(field.rfind("arm.srdf", 0), 0u) << text.substr(0, 80) << ": " << m;
  }
}

TEST(Srdf, ALinkOfTheUrdfOffTheArmIsSkippedWithAWarning) {
  // A chain from panda_link1: panda_link0 lies above its base, in the file but not on the arm
  // (links below the tip ride on the arm: they are on it).
  const io::UrdfArm short_arm = io::load_urdf(kRobotDir + "panda.urdf", "panda_link1", "panda_link5");
  const io::SrdfPairs p = io::parse_srdf(srdf_doc(srdf_disable("panda_link0", "panda_link3") + srdf_disable("panda_link2", "panda_link4")),
                                         short_arm, srdf_panda_links());
  EXPECT_EQ(p.ignore, (std::vector<std::array<int, 2>>{{1, 3}}));
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("panda_link0"), std::string::npos);
}

TEST(Srdf, TheArmKeyReadsAFileRelativeToTheScenario) {
  const std::string dir = test::temp_dir();
  std::ofstream(dir + "/arm.srdf") << srdf_doc(srdf_disable("panda_link3", "panda_link5"));
  std::ofstream(dir + "/s.yaml") << "arm: {urdf: " + kRobotDir + "panda.urdf, tip_link: panda_hand_tcp, srdf: arm.srdf, "
                                    "ignore_self_pairs: [[3, 5], [2, 4]]}\n"
                                    "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n";
  const io::Scenario s = io::load_scenario(dir + "/s.yaml");
  EXPECT_EQ(s.arm_info.ignore_self_pairs, (std::vector<std::array<int, 2>>{{3, 5}, {2, 4}}));  // each once
  // A missing file names arm.srdf.
  std::ofstream(dir + "/t.yaml") << "arm: {urdf: " + kRobotDir + "panda.urdf, tip_link: panda_hand_tcp, srdf: none.srdf}\n"
                                    "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n";
  std::string field;
  const std::string m = srdf_error_of([&] { io::load_scenario(dir + "/t.yaml"); }, &field);
  EXPECT_EQ(field, "arm.srdf") << m;
  EXPECT_NE(m.find("no such file"), std::string::npos) << m;
  // Partly disabled pairs are the scenario's warnings.
  std::ofstream(dir + "/part.srdf") << srdf_doc(srdf_disable("panda_link5", "panda_link7"));
  std::ofstream(dir + "/u.yaml") << "arm: {urdf: " + kRobotDir + "panda.urdf, tip_link: panda_hand_tcp, srdf: part.srdf}\n"
                                    "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n";
  const io::Scenario u = io::load_scenario(dir + "/u.yaml");
  ASSERT_EQ(u.warnings.size(), 1u);
  EXPECT_NE(u.warnings[0].find("arm.srdf"), std::string::npos);
}

TEST(Srdf, WrittenPairsReadBackAsTheSamePairs) {
  const io::Field root =
      io::parse_document("arm: {urdf: " + kRobotDir + "panda.urdf, tip_link: panda_hand_tcp}\n", kRobotDir + "x.yaml");
  SelfPairSampling opt;
  opt.samples = 300;
  const io::SrdfRun run = io::generate_srdf(root, kRobotDir + "x.yaml", opt, "test");
  const io::SrdfPairs back = io::parse_srdf(run.text, srdf_panda(), srdf_panda_links());
  std::vector<std::array<int, 2>> written;
  for (const DisabledPair& p : run.pairs.disabled) written.push_back(p.links);
  EXPECT_EQ(back.ignore, written);
  EXPECT_TRUE(back.warnings.empty());
  EXPECT_NE(run.text.find("<chain base_link=\"panda_link0\" tip_link=\"panda_hand_tcp\""), std::string::npos);
  EXPECT_NE(run.text.find("<robot name=\"panda\">"), std::string::npos);
}

// The robots as shipped: the Panda's ready pose and the UR5's home pose pass
// the start check with their SRDFs (and, without them, fail with a message
// that names the way out).
struct ShippedPose {
  const char* urdf;
  const char* srdf;
  const char* tip;
  const char* start;
  const char* goal;
};
const ShippedPose kShipped[] = {
    {"panda.urdf", "panda.srdf", "panda_hand_tcp", "[0, -0.785, 0, -2.356, 0, 1.571, 0.785]", "[0.5, 0.2, 0.4]"},
    {"ur5.urdf", "ur5.srdf", "tool0", "[0, -1.571, 0, -1.571, 0, 0]", "[0.4, 0.2, 0.4]"},
    // The ready pose of the UR5's bench3d scenes (scenarios/bench3d/README.md).
    {"ur5.urdf", "ur5.srdf", "tool0", "[0, -1.571, 1.571, -1.571, -1.571, 0]", "[0.4, 0.2, 0.4]"},
};

io::Scenario shipped_scenario(const ShippedPose& p, bool with_srdf) {
  const std::string text = "arm: {urdf: " + kRobotDir + p.urdf + ", tip_link: " + p.tip +
                           (with_srdf ? ", srdf: " + kRobotDir + p.srdf : std::string()) + "}\nstart: " + p.start +
                           "\ngoal: " + p.goal + "\n";
  return io::read_scenario(io::parse_document(text, "shipped"), "shipped");
}

TEST(Srdf, ShippedArmsStartAtTheirReadyAndHomePoses) {
  for (const ShippedPose& p : kShipped) {
    const io::Scenario s = shipped_scenario(p, true);
    EXPECT_TRUE(s.warnings.empty()) << p.urdf;
    const io::SpatialScene scene = io::read_spatial_scene(s);
    EXPECT_EQ(scene.geometry, "urdf");
    EXPECT_NO_THROW(io::check_spatial_start(s, scene)) << p.urdf;
    EXPECT_NO_THROW(io::check_spatial_plan(s, scene, 1e-4)) << p.urdf;
  }
}

// Without the SRDF, the UR5's home pose and the Panda's default configuration
// (joint 4 in the middle of its limits, the hand folded onto link 5) collide
// with the arm itself; the message names the pair and the way out.
TEST(Srdf, ASelfCollisionAtTheStartNamesTheWayOut) {
  const ShippedPose bare[] = {
      kShipped[1],
      {"panda.urdf", "panda.srdf", "panda_hand_tcp", "[0, 0, 0, -1.5708, 0, 0, 0]", "[0.5, 0.2, 0.4]"},
  };
  const char* pairs[] = {"[[4, 6]]", "[[5, 7]]"};
  for (int k = 0; k < 2; ++k) {
    const io::Scenario s = shipped_scenario(bare[k], false);
    const io::SpatialScene scene = io::read_spatial_scene(s);
    const std::string m = srdf_error_of([&] { io::check_spatial_start(s, scene); });
    ASSERT_FALSE(m.empty()) << bare[k].urdf << ": the start is clear without the SRDF";
    EXPECT_NE(m.find("meeting link"), std::string::npos) << m;
    EXPECT_NE(m.find("arm.srdf"), std::string::npos) << m;
    EXPECT_NE(m.find(std::string("arm.ignore_self_pairs: ") + pairs[k]), std::string::npos) << m;
    EXPECT_NE(m.find("varm srdf"), std::string::npos) << m;
    // With the SRDF it is a valid start.
    const io::Scenario with = shipped_scenario(bare[k], true);
    EXPECT_NO_THROW(io::check_spatial_start(with, io::read_spatial_scene(with))) << bare[k].urdf;
  }
}

// robots/*.srdf are what `varm srdf robots/<arm>.yaml --seed 1` writes today
// (after a change of the URDFs' geometry: bash scripts/go srdf).
TEST(Srdf, ShippedSrdfsAreWhatTheCommandWrites) {
  for (const char* arm : {"panda", "ur5"}) {
    const std::string yaml = "robots/" + std::string(arm) + ".yaml";
    SelfPairSampling opt;  // the defaults: 10000 samples, seed 1
    const io::SrdfRun run =
        io::generate_srdf(io::load_document(std::string(VARM_SOURCE_DIR) + "/" + yaml),
                          std::string(VARM_SOURCE_DIR) + "/" + yaml, opt, "varm srdf " + yaml + " --samples 10000 --seed 1");
    EXPECT_EQ(run.text, test::read_text(kRobotDir + arm + ".srdf"))
        << "robots/" << arm << ".srdf is stale: regenerate it with bash scripts/go srdf";
  }
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// A Panda scenario with `arm_extra` in its arm block (paths absolute).
io::Scenario srdf_arm_scenario(const std::string& arm_extra) {
  const std::string tip = arm_extra.find("group:") == std::string::npos ? "  tip_link: panda_hand_tcp\n" : "";
  const std::string text = "arm:\n  urdf: " + kRobotDir + "panda.urdf\n" + arm_extra + tip +
                           "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.3, 0, 0.5]\n";
  return io::read_scenario(io::parse_document(text, "t"), "t");
}
bool srdf_has_pair(const io::Scenario& s, int i, int j) {
  const auto& p = s.arm_info.ignore_self_pairs;
  return std::find(p.begin(), p.end(), std::array<int, 2>{i, j}) != p.end();
}
const std::string kMoveitSrdf = std::string(VARM_SOURCE_DIR) + "/tests/data/moveit/panda_moveit.srdf";

// arm.group: the SRDF's group (a list of joints here) names base and tip.
TEST(SrdfGroup, ArmGroupNamesTheChain) {
  const io::Scenario s = srdf_arm_scenario("  srdf: " + kMoveitSrdf + "\n  group: panda_arm\n");
  EXPECT_EQ(s.arm_info.urdf->base_link, "panda_link0");
  EXPECT_EQ(s.arm_info.urdf->tip_link, "panda_link8");
  EXPECT_EQ(s.arm_info.group, "panda_arm");
  // A tip fixed beyond the group's tip keeps its moving joints.
  EXPECT_EQ(srdf_arm_scenario("  srdf: " + kMoveitSrdf + "\n  group: panda_arm\n  tip_link: panda_hand_tcp\n")
                .arm_info.urdf->tip_link,
            "panda_hand_tcp");
  EXPECT_NE(srdf_error_of([&] { srdf_arm_scenario("  srdf: " + kMoveitSrdf + "\n  group: panda_arm\n  tip_link: panda_link6\n"); })
                .find("arm.tip_link (line 5): expected group panda_arm's tip link 'panda_link8' or a link fixed to it"),
            std::string::npos);
  EXPECT_NE(srdf_error_of([&] { srdf_arm_scenario("  group: panda_arm\n"); })
                .find("arm.group (line 3): expected a group of the SRDF file arm.srdf (give arm.srdf too)"),
            std::string::npos);
  EXPECT_NE(srdf_error_of([&] { srdf_arm_scenario("  srdf: " + kMoveitSrdf + "\n  group: panda_arn\n"); })
                .find("did you mean \"panda_arm\"?"),
            std::string::npos);
}

// arm.ignore_link_pairs: by URDF link name, by the SRDF's conservative rule.
TEST(SrdfGroup, IgnoreLinkPairsByNameAreConservative) {
  const io::Scenario s = srdf_arm_scenario("  ignore_link_pairs: [[panda_link3, panda_link5], [panda_link5, panda_hand]]\n");
  EXPECT_TRUE(srdf_has_pair(s, 3, 5));
  EXPECT_FALSE(srdf_has_pair(s, 5, 7));  // link 7's body has more links with geometry than the hand
  EXPECT_FALSE(s.warnings.empty());
  EXPECT_NE(srdf_error_of([&] { srdf_arm_scenario("  ignore_link_pairs: [[panda_link3, panda_lnk5]]\n"); })
                .find("arm.ignore_link_pairs[1][2] (line 3): expected a link of the URDF or an attached object's name, "
                      "found 'panda_lnk5'; did you mean \"panda_link5\"?"),
            std::string::npos);
}

// arm.attached: shapes riding on a link, in that link's frame; the object is
// a link of its body in the pair rule (the SRDF's 5-7 pair no longer covers it).
TEST(SrdfGroup, AttachedObjectsRideOnTheirLinkAndCountInThePairRule) {
  const std::string srdf = "  srdf: " + kRobotDir + "panda.srdf\n";
  EXPECT_TRUE(srdf_has_pair(srdf_arm_scenario(srdf), 5, 7));
  const std::string attached = "  attached:\n    - link: panda_hand\n      name: cup\n"
                               "      shapes: [{sphere: {center: [0, 0, 0.1], radius: 0.03}}]\n";
  const io::Scenario s = srdf_arm_scenario(srdf + attached);
  ASSERT_EQ(s.arm_info.attached.size(), 1u);
  const io::AttachedObject& cup = s.arm_info.attached[0];
  EXPECT_EQ(cup.link, 7);
  ASSERT_EQ(cup.primitives.size(), 1u);
  // panda_hand sits on panda_link8, 0.107 m along link 7's z; the cup 0.1 m beyond.
  EXPECT_LT((cup.primitives[0].a - Eigen::Vector3d(0, 0, 0.207)).norm(), 1e-9);
  EXPECT_EQ(cup.primitives[0].radius, 0.03);
  EXPECT_FALSE(srdf_has_pair(s, 5, 7));
  // Its pair with link 5 disabled too: ignored again.
  EXPECT_TRUE(srdf_has_pair(srdf_arm_scenario(srdf + attached + "  ignore_link_pairs: [[cup, panda_link5]]\n"), 5, 7));
  EXPECT_TRUE(srdf_has_pair(srdf_arm_scenario(srdf + attached + "      touch_links: [panda_link5]\n"), 5, 7));
  // The scene's model: one more primitive on link 7.
  const io::SpatialScene with = io::read_spatial_scene(s);
  const io::SpatialScene without = io::read_spatial_scene(srdf_arm_scenario(srdf));
  EXPECT_EQ(with.model.link_end(6) - with.model.link_begin(6), without.model.link_end(6) - without.model.link_begin(6) + 1);
  // A link of the fixed base, or a half-space, is refused.
  EXPECT_NE(srdf_error_of([&] {
              srdf_arm_scenario("  attached: [{link: panda_link0, shapes: [{sphere: {center: [0, 0, 0], radius: 0.1}}]}]\n");
            }).find("arm.attached[1].link (line 3): expected a link that moves with the arm"),
            std::string::npos);
  EXPECT_NE(srdf_error_of([&] { srdf_arm_scenario("  attached: [{link: panda_hand, shapes: [{ground: {}}]}]\n"); })
                .find("arm.attached[1].shapes[1] (line 3): expected a bounded shape"),
            std::string::npos);
}

}  // namespace
}  // namespace varm
