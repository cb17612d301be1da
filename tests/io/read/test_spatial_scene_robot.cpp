// The certificate holds for the robot as built: every path that `varm plan`
// reports reached on a URDF arm is clear for the whole robot, hand and
// fingers included, by an independent check (tests/support/robot_check.hpp:
// the URDF's own boxes, spheres and cylinders in FCL, the whole tree at its
// joint values, the path sampled densely), which shares nothing with the
// collision model of io/read/spatial_scene.hpp or the path check.

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "support/robot_check.hpp"
#include "varm/io/run/plan_run.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {
namespace {

std::string robot_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RobotCase {
  std::string goal;
  double finger = 0.0;  ///< panda_finger_joint1 (m); the mimic finger follows
  std::string object;   ///< the box's size on the table, when not the scenario's
};

// The table-and-box scenario with `c`'s goal and finger opening.
std::string robot_scenario(const RobotCase& c) {
  std::string text = robot_text(std::string(VARM_SOURCE_DIR) + "/scenarios/panda_table_box.yaml");
  const size_t at = text.find("\ngoal: ");
  text.replace(at + 1, text.find('\n', at + 1) - at - 1, "goal: " + c.goal);
  if (!c.object.empty()) {
    const size_t at_box = text.find("size: [0.08, 0.08, 0.1]");
    text.replace(at_box, std::string("size: [0.08, 0.08, 0.1]").size(), "size: " + c.object);
  }
  if (c.finger > 0) {
    const size_t arm = text.find("\n  tip_link:");
    text.insert(arm, "\n  joint_values: {panda_finger_joint1: " + std::to_string(c.finger) + "}");
  }
  return text;
}

TEST(SpatialSceneRobot, EveryReachedPathIsClearForTheWholeRobot) {
  const std::string source = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_table_box.yaml";
  const std::string urdf = robot_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  int reached = 0, runs = 0;
  for (const RobotCase& c : std::vector<RobotCase>{{"[0.5, 0.12, 0.35]", 0.0, ""},
                                                  {"[0.5, 0.12, 0.35]", 0.04, ""},
                                                  {"[0.45, -0.15, 0.32]", 0.04, ""},
                                                  {"[0.55, 0.1, 0.3]", 0.02, ""},
                                                  {"[0.45, 0.15, 0.3]", 0.04, ""},
                                                  // a pick: the tool point inside a 3 cm box, between the open fingers
                                                  {"[0.5, 0.0, 0.27]", 0.04, "[0.03, 0.03, 0.1]"}})
    for (const char* planner : {"hybrid", "global"}) {
      SCOPED_TRACE(c.goal + " finger " + std::to_string(c.finger) + " " + planner);
      const std::string text = robot_scenario(c);
      const Scenario s = read_scenario(parse_document(text, source), source);
      PlanRunOptions o;
      o.planner = planner;
      o.time_limit = 1e10;  // none: the planners end by their counts, whatever the machine's load
      const PlanRun run = run_plan(s, o);
      ++runs;
      if (!run.reached()) continue;
      ++reached;
      const YAML::Node doc = YAML::Load(text);
      test::RobotCheck check(urdf, "panda_hand_tcp", doc["obstacles"], {{"panda_finger_joint1", c.finger}});
      int piece = -1;
      std::string link;
      const double d = check.path_distance(run.result.path, 2e-3, &piece, &link);
      EXPECT_GT(d, 0.0) << link << " meets an obstacle on piece " << piece << " of " << run.result.path.size() - 1
                        << " (varm: min clearance " << run.result.min_clearance << " m)";
      // The independent clearance is never below varm's by more than the check's resolution:
      // varm's geometry encloses the URDF's.
      EXPECT_GE(d, run.result.min_clearance - 2e-3);
    }
  // The check is not empty: most of these plans are reached.
  EXPECT_GE(reached, runs / 2);
}

TEST(SpatialSceneRobot, TheCheckSeesTheFingersAndFollowsTheMimic) {
  // A 5 mm sphere at the TCP of the ready pose lies between the fingertips:
  // inside the closed fingers, clear of them when finger 1 opens and the
  // mimic finger 2 follows it.
  const std::string urdf = robot_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  Eigen::VectorXd ready(7);
  ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  test::RobotCheck probe(urdf, "panda_hand_tcp", YAML::Load("[]"));
  ASSERT_EQ(probe.chain_joints().size(), 7u);
  const std::vector<std::string> links = probe.checked_links();
  EXPECT_NE(std::find(links.begin(), links.end(), "panda_leftfinger"), links.end());
  EXPECT_NE(std::find(links.begin(), links.end(), "panda_rightfinger"), links.end());
  const Eigen::Vector3d tcp = probe.link_origin(ready, "panda_hand_tcp");
  std::ostringstream sphere;
  sphere.precision(17);
  sphere << "[{sphere: {center: [" << tcp.x() << ", " << tcp.y() << ", " << tcp.z() << "], radius: 0.005}}]";
  const YAML::Node obstacles = YAML::Load(sphere.str());
  std::string link;
  test::RobotCheck closed(urdf, "panda_hand_tcp", obstacles);
  EXPECT_LE(closed.distance(ready, &link), 0.0);
  EXPECT_NE(link.find("finger"), std::string::npos) << link;
  test::RobotCheck open(urdf, "panda_hand_tcp", obstacles, {{"panda_finger_joint1", 0.04}});
  EXPECT_GT(open.distance(ready, &link), 0.01) << link;
}

}  // namespace
}  // namespace varm::io
