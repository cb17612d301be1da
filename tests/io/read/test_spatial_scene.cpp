// The 3D scene of a spatial scenario (src/io/read/spatial_scene.cpp): where the
// links' geometry comes from, the start check, and `varm simulate` checking a
// spatial arm's motion against its 3D obstacles (a collision ends as status
// "collision", never "goal reached").

#include "varm/io/read/spatial_scene.hpp"

#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/geometry/sphere_model.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

void write_scene_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

const std::string kRobots = std::string(VARM_SOURCE_DIR) + "/robots/";

// The Panda's ready pose to a point ahead and below, as scenarios/panda_reach.yaml.
std::string panda_scenario(const std::string& arm_extra, const std::string& obstacles) {
  return "arm: {urdf: " + kRobots + "panda.urdf, tip_link: panda_hand_tcp" + arm_extra + "}\n" +
         "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\n"
         "goal: [0.5, 0.2, 0.4]\n"
         "simulation: {duration: 10, gains: {k: 40, b: 4}, end_point: {rule: goal, step: 0.05}}\n" +
         (obstacles.empty() ? std::string() : "obstacles: " + obstacles + "\n");
}

io::Scenario load(const std::string& text) {
  const std::string path = test::temp_dir() + "/scene.yaml";
  write_scene_file(path, text);
  return io::load_scenario(path);
}

TEST(SpatialScene, GeometryComesFromLinkRadiusElseTheUrdfElseTheSegments) {
  const io::SpatialScene radius = io::read_spatial_scene(load(panda_scenario(", link_radius: 0.04", "")));
  EXPECT_EQ(radius.geometry, "link_radius");
  for (int k = 0; k < 7; ++k) EXPECT_EQ(radius.model.link_radius(k), 0.04);
  const io::SpatialScene urdf = io::read_spatial_scene(load(panda_scenario("", "")));
  EXPECT_EQ(urdf.geometry, "urdf");
  // robots/panda.urdf gives every link primitives (capsules as a cylinder and two spheres).
  for (int k = 0; k < 7; ++k) EXPECT_GT(urdf.model.link_end(k), urdf.model.link_begin(k)) << "link " << k + 1;
  EXPECT_EQ(urdf.skipped_meshes, 0);
  // A URDF without <collision>: the bare segments.
  const std::string bare = test::temp_dir() + "/bare.urdf";
  write_scene_file(bare, R"(<robot name="bare">
  <link name="a"/><link name="b"/><link name="c"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)");
  const io::SpatialScene segments =
      io::read_spatial_scene(load("arm: {urdf: " + bare + "}\nstart: [0, 0]\ngoal: [0.5, 0, 0]\n"));
  EXPECT_EQ(segments.geometry, "segments");
}

TEST(SpatialScene, AStartInCollisionNamesTheStartAndThePair) {
  // A box around the ready pose's hand.
  const io::Scenario s =
      load(panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]",
                          "[{box: {center: [0.3, 0, 0.5], size: [0.3, 0.3, 0.3]}}]"));
  const io::SpatialScene scene = io::read_spatial_scene(s);
  try {
    io::check_spatial_start(s, scene);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("start", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("obstacles[1]"), std::string::npos) << e.what();
  }
  // Without the box the same start is clear, and links 2 and 4 (ignored) do not count.
  const io::Scenario free = load(panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]", ""));
  EXPECT_NO_THROW(io::check_spatial_start(free, io::read_spatial_scene(free)));
}

TEST(SpatialScene, SimulateEndsInCollisionWhenTheMotionMeetsABox) {
  const std::string clear = test::temp_dir() + "/clear.yaml", blocked = test::temp_dir() + "/blocked.yaml";
  write_scene_file(clear, panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]",
                                         "[{ground: {z: 0}}]"));
  // A box on the straight way of the TCP to the goal (0.5, 0.2, 0.4), clear of the start.
  write_scene_file(blocked, panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]",
                                           "[{ground: {z: 0}}, {sphere: {center: [0.45, 0.14, 0.5], radius: 0.05}}]"));
  const test::CliRun ok = test::run_varm({"simulate", clear, "--json", "-"});
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const nlohmann::json j = nlohmann::json::parse(ok.out);
  EXPECT_EQ(j["status"], "goal reached");
  EXPECT_GT(j["min_clearance"].get<double>(), 0.0);
  EXPECT_EQ(j["collision_geometry"], "link_radius");
  const test::CliRun hit = test::run_varm({"simulate", blocked, "--json", "-"});
  EXPECT_EQ(hit.exit_code, 1) << hit.err;
  const nlohmann::json h = nlohmann::json::parse(hit.out);
  EXPECT_EQ(h["status"], "collision");
  EXPECT_FALSE(h["reached"].get<bool>());
  EXPECT_LE(h["min_clearance"].get<double>(), 0.0);
  EXPECT_EQ(h["min_clearance_between"]["obstacle"], 2);
  EXPECT_NE(hit.err.find("obstacles[2]"), std::string::npos) << hit.err;
}

TEST(SpatialScene, AvoidingObstaclesOnASpatialArmIsRefusedByName) {
  const std::string path = test::temp_dir() + "/avoid.yaml";
  std::string text = panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]", "[{ground: {z: 0}}]");
  text.replace(text.find("simulation: {"), 13, "simulation: {avoid_obstacles: true, ");
  write_scene_file(path, text);
  const test::CliRun r = test::run_varm({"simulate", path, "--json", "-"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("simulation.avoid_obstacles"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty());
}

// `varm plan` on a spatial arm: Steps 1-5 in 3D, judged here by the
// library's own 3D path check of the JSON's path and by forward kinematics.
TEST(SpatialScene, PlanOnASpatialArmGivesAPathTheCheckAccepts) {
  const std::string path = test::temp_dir() + "/plan.yaml";
  const std::string arm = ", link_radius: [0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03], ignore_self_pairs: [[2, 4]]";
  write_scene_file(path, panda_scenario(arm, "[{ground: {z: 0}}, {box: {center: [0.5, -0.3, 0.1], size: [0.2, 0.2, 0.2]}}]"));
  for (const char* planner : {"local", "hybrid"}) {
    const test::CliRun r = test::run_varm({"plan", path, "--planner", planner, "--json", "-"});
    ASSERT_EQ(r.exit_code, 0) << planner << ": " << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["reached"], true);
    ASSERT_EQ(j["goal"].size(), 3u);
    const io::Scenario s = io::load_scenario(path);
    const io::SpatialScene scene = io::read_spatial_scene(s);
    std::vector<Eigen::VectorXd> waypoints;
    for (const auto& w : j["path"]) {
      ASSERT_EQ(w.size(), 7u);
      Eigen::VectorXd q(7);
      for (int k = 0; k < 7; ++k) {
        q[k] = w[static_cast<size_t>(k)].get<double>();
        const JointLimits& l = *s.arms.chain().link(k).limits;
        EXPECT_TRUE(q[k] >= l.lower && q[k] <= l.upper) << planner << ": joint " << k + 1;
      }
      waypoints.push_back(q);
    }
    ASSERT_EQ(j["end_point"].size(), waypoints.size());
    EXPECT_TRUE(check_path(s.arms, scene.model, scene.shapes, waypoints).collision_free) << planner;
    KinematicsData d(s.arms);
    compute_positions(s.arms, waypoints.back(), d);
    const Eigen::Vector3d end = d.points.col(s.arms.num_points() - 1);
    EXPECT_LE((end - s.goal_point).norm(), 0.005 + 1e-12) << planner;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(j["end_point"].back()[static_cast<size_t>(c)].get<double>(), end[c], 1e-12);
  }
  // --html: the 3D viewer page (io/write/viewer3d.hpp; tests/io/write/test_viewer3d.cpp checks its content).
  const std::string html = test::temp_dir() + "/plan.html";
  const test::CliRun r = test::run_varm({"plan", path, "--html", html});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(html);
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("id=\"varm-data\""), std::string::npos);
  EXPECT_NE(page.find("three.js authors"), std::string::npos);
}

TEST(SpatialScene, PlanRefusesWhatASpatialArmCannotHaveByName) {
  const std::string path = test::temp_dir() + "/plan.yaml";
  const std::string arm = ", link_radius: 0.04, ignore_self_pairs: [[2, 4]]";
  write_scene_file(path, panda_scenario(arm, ""));
  test::CliRun r = test::run_varm({"plan", path, "--svg", test::temp_dir() + "/plan.svg"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--svg"), std::string::npos) << r.err;
  write_scene_file(path, panda_scenario(arm, "") + "planner: {link_radius: 0.1}\n");
  r = test::run_varm({"plan", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("planner.link_radius"), std::string::npos) << r.err;
  // The goal inside a box.
  write_scene_file(path, panda_scenario(arm, "[{box: {center: [0.5, 0.2, 0.4], size: [0.1, 0.1, 0.1]}}]"));
  r = test::run_varm({"plan", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("goal"), std::string::npos) << r.err;
}

// The scene's model without self-collision: the obstacles alone.
ArmCollisionModel obstacles_only(const Chain& chain, const ArmCollisionModel& model) {
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(model.num_links()));
  for (int k = 0; k < model.num_links(); ++k)
    for (int p = model.link_begin(k); p < model.link_end(k); ++p) prims[static_cast<size_t>(k)].push_back(model.primitive(p));
  return ArmCollisionModel::with_primitives(chain, prims, {}, false);
}

TEST(SpatialScene, TheFingersAreInTheModelAndMeetWhatTheHandAloneMissed) {
  // The open fingers (0.04 m) at the ready pose; a ball of 4 mm in the left
  // finger's box, about 1 cm from the hand's capsule: the hand alone (the
  // model before the fingers) is clear of it, the fingers are not.
  const io::Scenario free = load(panda_scenario(", joint_values: {panda_finger_joint1: 0.04}", ""));
  const io::UrdfArm& urdf = *free.arm_info.urdf;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  // 1 cm from the left finger box's centre toward its tip: inside the open finger, clear
  // of the hand's capsule.
  for (const io::UrdfCollision& c : urdf.collisions[6])
    if (c.link == "panda_leftfinger") centre = c.pose.translation() + 0.01 * c.pose.linear().col(2);
  ASSERT_GT(centre.norm(), 0.0);
  KinematicsData kin(free.arms);
  compute_positions(free.arms, free.start, kin);
  const Eigen::Vector3d at = kin.frames[6] * centre;
  const io::Scenario s = load(panda_scenario(", joint_values: {panda_finger_joint1: 0.04}",
                                             "[{sphere: {center: [" + std::to_string(at.x()) + ", " +
                                                 std::to_string(at.y()) + ", " + std::to_string(at.z()) +
                                                 "], radius: 0.004}}]"));
  const io::SpatialScene scene = io::read_spatial_scene(s);
  EXPECT_EQ(scene.geometry, "urdf");
  // Link 7: its own 6 primitives (two capsules), the hand's 3 (one capsule), one box per finger.
  EXPECT_EQ(scene.model.link_end(6) - scene.model.link_begin(6), 11);
  const ArmCollisionModel model = obstacles_only(s.arms.chain(), scene.model);
  ArmCollisionData work(model);
  const ArmClearance c = arm_clearance_3d(model, scene.shapes, kin, work);
  EXPECT_LT(c.distance, 0.0);
  EXPECT_EQ(c.link, 6);
  EXPECT_GE(c.primitive, scene.model.link_end(6) - 2);  // a finger's
  // The fingers closed (the default: 0 within [0, 0.04]) leave that ball clear.
  const io::Scenario closed = load(panda_scenario("", "[{sphere: {center: [" + std::to_string(at.x()) + ", " +
                                                          std::to_string(at.y()) + ", " + std::to_string(at.z()) +
                                                          "], radius: 0.004}}]"));
  const io::SpatialScene closed_scene = io::read_spatial_scene(closed);
  const ArmCollisionModel closed_model = obstacles_only(closed.arms.chain(), closed_scene.model);
  ArmCollisionData closed_work(closed_model);
  EXPECT_GT(arm_clearance_3d(closed_model, closed_scene.shapes, kin, closed_work).distance, 0.0);
  // `varm plan` refuses a start with a closed finger in a ball (the hand alone is 7.5 mm clear of it).
  Eigen::Vector3d closed_centre = Eigen::Vector3d::Zero();
  for (const io::UrdfCollision& c : closed.arm_info.urdf->collisions[6])
    if (c.link == "panda_leftfinger") closed_centre = kin.frames[6] * c.pose.translation();
  const std::string path = test::temp_dir() + "/fingers.yaml";
  write_scene_file(path, "arm: {urdf: " + kRobots + "panda.urdf, tip_link: panda_hand_tcp, "
                         "ignore_self_pairs: [[1, 3], [2, 4], [3, 5], [4, 7], [5, 7]]}\n"
                         "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n"
                         "obstacles: [{sphere: {center: [" + std::to_string(closed_centre.x()) + ", " +
                             std::to_string(closed_centre.y()) + ", " + std::to_string(closed_centre.z()) +
                             "], radius: 0.004}}]\n");
  const test::CliRun start = test::run_varm({"plan", path, "--planner", "local"});
  EXPECT_EQ(start.exit_code, 2) << start.err;
  EXPECT_NE(start.err.find("start (line 2): expected a start clear of the obstacles and of the arm itself (geometry: urdf), "
                           "found link 7 meeting obstacles[1]"),
            std::string::npos)
      << start.err;
  // A bad joint value is exit 2 naming the key and its line.
  write_scene_file(path, panda_scenario(", joint_values: {panda_finger_joint1: 0.05}", ""));
  const test::CliRun r = test::run_varm({"simulate", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("arm.joint_values.panda_finger_joint1 (line 1): expected a value within"), std::string::npos) << r.err;
  write_scene_file(path, panda_scenario(", joint_values: [0.04]", ""));
  EXPECT_NE(test::run_varm({"simulate", path}).err.find("arm.joint_values (line 1): expected a mapping"), std::string::npos);
}

TEST(SpatialScene, ALinkWithoutCollisionElementsIsItsBareSegmentWithAWarning) {
  const std::string urdf = test::temp_dir() + "/half.urdf";
  write_scene_file(urdf, R"(<robot name="half">
  <link name="a"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="b"><collision><geometry><sphere radius="0.05"/></geometry></collision></link>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <link name="c"/>
  <joint name="tool" type="fixed"><parent link="c"/><child link="t"/><origin xyz="0.4 0 0"/></joint>
  <link name="t"/>
</robot>)");
  // A ball on link 2's segment, from (0.5, 0, 0) to (0.9, 0, 0).
  const io::Scenario s = load("arm: {urdf: " + urdf + "}\nstart: [0, 0]\ngoal: [0.5, 0.3, 0]\n"
                              "obstacles: [{sphere: {center: [0.7, 0, 0.005], radius: 0.01}}]\n");
  const io::SpatialScene scene = io::read_spatial_scene(s);
  EXPECT_EQ(scene.geometry, "urdf");
  EXPECT_EQ(scene.bare_segments, (std::vector<int>{2}));
  ASSERT_EQ(scene.warnings.size(), 1u);
  EXPECT_NE(scene.warnings[0].find("link 2 ('c') without a <collision> element that is read: checked as the bare segment"),
            std::string::npos)
      << scene.warnings[0];
  KinematicsData kin(s.arms);
  compute_positions(s.arms, s.start, kin);
  ArmCollisionData work(scene.model);
  const ArmClearance c = arm_clearance_3d(scene.model, scene.shapes, kin, work);
  EXPECT_NEAR(c.distance, -0.005, 1e-12);
  EXPECT_EQ(c.link, 1);
  // The CLI: the start is refused (exit 2).
  const std::string path = test::temp_dir() + "/half.yaml";
  write_scene_file(path, "arm: {urdf: " + urdf + "}\nstart: [0, 0]\ngoal: [0.5, 0.3, 0]\n"
                         "obstacles: [{sphere: {center: [0.7, 0, 0.005], radius: 0.01}}]\n");
  const test::CliRun r = test::run_varm({"plan", path});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("link 2 meeting obstacles[1]"), std::string::npos) << r.err;
}

TEST(SpatialScene, EveryLinkLeftOutIsNamedInAWarningAndInTheJson) {
  // URDF geometry: the Panda's base (panda_link0) is fixed and left out.
  const io::SpatialScene urdf = io::read_spatial_scene(load(panda_scenario("", "")));
  ASSERT_EQ(urdf.left_out.size(), 1u);
  EXPECT_EQ(urdf.left_out[0].link, "panda_link0");
  ASSERT_EQ(urdf.warnings.size(), 1u);
  EXPECT_NE(urdf.warnings[0].find("collision geometry left out of the collision model: 'panda_link0' (the fixed base"),
            std::string::npos)
      << urdf.warnings[0];
  // Capsules of link_radius: a URDF link whose own geometry pokes out of its
  // link's capsule is named, with how far; one the capsule holds is not.
  const std::string path = test::temp_dir() + "/left_out.yaml";
  write_scene_file(path, panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]", "[{ground: {z: 0}}]"));
  const io::SpatialScene radius = io::read_spatial_scene(io::load_scenario(path));
  auto reason_of = [](const io::SpatialScene& scene, const std::string& link) {
    for (const io::UrdfLeftOut& l : scene.left_out)
      if (l.link == link) return l.reason;
    return std::string();
  };
  // Link 1 has zero length: its capsule is a 40 mm ball at joint 1, while the URDF's
  // capsule of link 1 (radius 60 mm) reaches down 260 mm from there: 260 + 60 - 40 mm.
  EXPECT_NE(reason_of(radius, "panda_link1").find("280 mm outside link 1's arm.link_radius capsule"), std::string::npos)
      << reason_of(radius, "panda_link1");
  // The hand (100 mm across) is wider than link 7's capsule; the base is left out as ever.
  EXPECT_NE(reason_of(radius, "panda_hand").find("outside link 7's"), std::string::npos);
  EXPECT_FALSE(reason_of(radius, "panda_link0").empty());
  // Capsules of 0.5 m hold every link's geometry: only the base is left out.
  write_scene_file(path + ".wide.yaml", panda_scenario(", link_radius: 0.5, ignore_self_pairs: [[2, 4]]", "[{ground: {z: 0}}]"));
  const io::SpatialScene wide = io::read_spatial_scene(io::load_scenario(path + ".wide.yaml"));
  ASSERT_EQ(wide.left_out.size(), 1u);
  EXPECT_EQ(wide.left_out[0].link, "panda_link0");
  for (const std::vector<std::string>& command : {std::vector<std::string>{"simulate", path, "--json", "-"},
                                                  std::vector<std::string>{"plan", path, "--json", "-"}}) {
    const test::CliRun r = test::run_varm(command);
    ASSERT_LE(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find("varm: warning: arm.urdf ("), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'panda_hand' (its <collision> geometry lies up to"), std::string::npos) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    const nlohmann::json& m = j.at("collision_model");
    EXPECT_EQ(m.at("geometry"), "link_radius");
    ASSERT_EQ(m.at("left_out").size(), radius.left_out.size());
    for (size_t i = 0; i < radius.left_out.size(); ++i) {
      EXPECT_EQ(m.at("left_out")[i].at("link"), radius.left_out[i].link);
      EXPECT_EQ(m.at("left_out")[i].at("reason"), radius.left_out[i].reason);
    }
    EXPECT_EQ(m.at("joint_values").at("panda_finger_joint2"), 0.0);
  }
}

// Issue 26, item 4: a goal 1 cm above a table, or on its top, is planned
// (reached, or an honest status), not refused; one inside the table, where
// the tip link's own capsule would have to be, is refused (never "-0 mm").
TEST(SpatialScene, AGoalNearOrOnATableIsPlannedOneInsideItIsRefused) {
  const std::string path = test::temp_dir() + "/table.yaml";
  const std::string arm = ", link_radius: [0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03], ignore_self_pairs: [[2, 4]]";
  // The goal is (0.5, 0.2, 0.4); a table top 1 cm below it, at it, and 1 cm above it.
  for (const double top : {0.39, 0.4, 0.41}) {
    const std::string table = "[{box: {center: [0.5, 0.2, " + std::to_string(top / 2) + "], size: [0.3, 0.3, " +
                              std::to_string(top) + "]}}]";
    write_scene_file(path, panda_scenario(arm, table));
    for (const char* planner : {"local", "hybrid"}) {
      const test::CliRun r = test::run_varm({"plan", path, "--planner", planner, "--time-limit", "20"});
      if (top <= 0.4) {
        EXPECT_NE(r.exit_code, 2) << top << " " << planner << ": " << r.err;
        const nlohmann::json j = nlohmann::json::parse(r.out);
        EXPECT_EQ(j["reached"].get<bool>(), r.exit_code == 0);
        EXPECT_GT(j["min_clearance"].get<double>(), 0.0) << top << " " << planner;
      } else {
        EXPECT_EQ(r.exit_code, 2) << top << " " << planner << ": " << r.err;
        EXPECT_NE(r.err.find("goal"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("10 mm inside obstacles[1]"), std::string::npos) << r.err;
        EXPECT_EQ(r.err.find("-0"), std::string::npos) << r.err;
      }
    }
  }
}

// A tool point between open fingers may lie inside what they grasp: the
// goal is refused only when the tool point lies within the tip link's own
// primitives.
TEST(SpatialScene, AGoalInsideAnObjectIsRefusedOnlyWhereTheTipLinksGeometryIs) {
  const io::Scenario s = load(panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]]", ""));
  const Chain& chain = s.arms.chain();
  const PointAttachment& tool = s.arms.point(s.arms.num_points() - 1);
  ASSERT_EQ(tool.link0, 6);
  const Eigen::Vector3d t = tool.offset;  // the tool point in F_7
  const Shapes object({Shape::box(s.goal_point, {0.03, 0.03, 0.03})});
  auto with_hand = [&](std::vector<LinkPrimitive> hand) {
    std::vector<std::vector<LinkPrimitive>> primitives(7);
    for (int k = 0; k < 6; ++k) primitives[static_cast<size_t>(k)] = {LinkPrimitive::sphere(Eigen::Vector3d::Zero(), 0.03)};
    primitives[6] = std::move(hand);
    return io::SpatialScene{ArmCollisionModel::with_primitives(chain, primitives), "urdf", 0, object, {}, {}, {}};
  };
  // Two fingers 4 cm either side of the tool point, and a palm 6 cm behind it.
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY() * 0.04, z = t.normalized() * 0.06;
  const io::SpatialScene open = with_hand({LinkPrimitive::capsule(t + y - z / 2, t + y, 0.01),
                                           LinkPrimitive::capsule(t - y - z / 2, t - y, 0.01),
                                           LinkPrimitive::sphere(t - z, 0.02)});
  EXPECT_NO_THROW(io::check_spatial_goal_point(s, open));
  // A capsule through the tool point: its own geometry would be inside the object.
  const io::SpatialScene solid = with_hand({LinkPrimitive::capsule(t - z, t, 0.02)});
  try {
    io::check_spatial_goal_point(s, solid);
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("goal"), std::string::npos) << m;
    EXPECT_NE(m.find("15 mm inside obstacles[1]"), std::string::npos) << m;
  }
  // Beside the object (its surface 1 cm from the tool point): for the planner.
  const io::SpatialScene beside{ArmCollisionModel::with_primitives(chain, {{}, {}, {}, {}, {}, {}, {LinkPrimitive::capsule(t - z, t, 0.02)}}),
                                "urdf", 0, Shapes({Shape::box(s.goal_point + Eigen::Vector3d(0, 0, 0.025), {0.03, 0.03, 0.03})}), {}, {}, {}};
  EXPECT_NO_THROW(io::check_spatial_goal_point(s, beside));
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// `arm.spheres: auto`: the same links and self pairs, spheres only, covering
// every URDF primitive as it is (a box or cylinder, not its capsule).
TEST(SpatialScene, SpheresAutoCoversEveryUrdfPrimitiveWithTheSameSelfPairs) {
  const io::Scenario s = load(panda_scenario(", spheres: auto, joint_values: {panda_finger_joint1: 0.04}", ""));
  const io::SpatialScene spheres = io::read_spatial_scene(s);
  const io::SpatialScene urdf =
      io::read_spatial_scene(load(panda_scenario(", joint_values: {panda_finger_joint1: 0.04}", "")));
  EXPECT_EQ(spheres.geometry, "spheres");
  EXPECT_EQ(spheres.fitted_from, "urdf");
  ASSERT_EQ(spheres.model.num_links(), urdf.model.num_links());
  EXPECT_EQ(spheres.model.self_pairs(), urdf.model.self_pairs());
  EXPECT_EQ(spheres.left_out.size(), urdf.left_out.size());
  const SphereFitOptions defaults;
  for (int k = 0; k < spheres.model.num_links(); ++k) {
    std::vector<LinkPrimitive> link;
    for (int p = spheres.model.link_begin(k); p < spheres.model.link_end(k); ++p) {
      EXPECT_EQ(spheres.model.primitive(p).kind, LinkPrimitive::Kind::Sphere);
      link.push_back(spheres.model.primitive(p));
    }
    std::vector<SolidPrimitive> solids;
    for (const io::UrdfCollision& c : s.arm_info.urdf->collisions[static_cast<size_t>(k)]) {
      if (c.kind == io::UrdfCollision::Kind::Sphere) solids.push_back(SolidPrimitive::sphere(c.pose.translation(), c.radius));
      if (c.kind == io::UrdfCollision::Kind::Box) solids.push_back(SolidPrimitive::box(c.pose, c.size));
      if (c.kind == io::UrdfCollision::Kind::Cylinder) solids.push_back(SolidPrimitive::cylinder(c.pose, c.radius, c.length));
    }
    ASSERT_FALSE(solids.empty()) << "link " << k + 1;
    for (const SolidPrimitive& solid : solids) EXPECT_LE(uncovered_distance(solid, link, 40), 1e-9) << "link " << k + 1;
    EXPECT_LE(sphere_excess(solids, link, 2000), defaults.max_excess + 1e-6) << "link " << k + 1;
  }
  // link_radius capsules too; the start stays clear.
  const io::Scenario r = load(panda_scenario(", link_radius: 0.04, ignore_self_pairs: [[2, 4]], spheres: {max_excess: 0.005}", ""));
  const io::SpatialScene capsules = io::read_spatial_scene(r);
  EXPECT_EQ(capsules.fitted_from, "link_radius");
  for (int p = 0; p < capsules.model.num_primitives(); ++p)
    EXPECT_LE(capsules.model.primitive(p).radius, 0.04 + 0.005 + 1e-8);
  EXPECT_NO_THROW(io::check_spatial_start(r, capsules));
  // none: today's model.
  EXPECT_EQ(io::read_spatial_scene(load(panda_scenario(", spheres: none", ""))).geometry, "urdf");
}

TEST(SpatialScene, SpheresThatCannotCoverALinkOrABadSpheresKeyAreInputErrors) {
  try {
    io::read_spatial_scene(load(panda_scenario(", spheres: {max_excess: 0.0001, max_spheres_per_primitive: 2}", "")));
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("arm.spheres", 0), 0u) << e.what();
  }
  for (const char* bad : {", spheres: maybe", ", spheres: {max_excess: 0}", ", spheres: {max_spheres_per_primitive: 0}",
                          ", spheres: {fit: auto, radius: 1}"}) {
    try {
      load(panda_scenario(bad, ""));
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(e.field().find("arm.spheres"), std::string::npos) << bad << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace varm
