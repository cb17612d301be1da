#pragma once
// The Panda of robots/panda.urdf (tip panda_hand_tcp, its own collision
// geometry, robots/panda.srdf, the fingers open 4 cm) from the ready pose
// among obstacles given as a scenario's `obstacles:` YAML: varm's world
// (io/read/spatial_scene.hpp) and the independent check (robot_check.hpp) of the
// same robot and obstacles.

#include <fstream>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "support/robot_check.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/planning/world.hpp"

namespace varm::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The table of scenarios/panda_table_box.yaml (top at z = 0.2) with the box on it.
inline const char* kTableAndBox =
    "  - {ground: {z: 0}}\n"
    "  - {box: {center: [0.5, 0.0, 0.1], size: [0.6, 0.8, 0.2]}}\n"
    "  - {box: {center: [0.5, 0.0, 0.25], size: [0.08, 0.08, 0.1]}}\n";

/// A table (top at z = 0.2) with a shelf board 21 cm above it (z 0.42 to 0.44).
inline const char* kTableAndShelf =
    "  - {ground: {z: 0}}\n"
    "  - {box: {center: [0.6, 0.0, 0.1], size: [0.6, 0.8, 0.2]}}\n"
    "  - {box: {center: [0.6, 0.0, 0.43], size: [0.6, 0.8, 0.02]}}\n";

/// The arm: section of a scenario or `varm ik` request (absolute paths).
inline std::string panda_arm_yaml() {
  const std::string dir = VARM_SOURCE_DIR;
  return "arm:\n  urdf: " + dir + "/robots/panda.urdf\n  tip_link: panda_hand_tcp\n  srdf: " + dir +
         "/robots/panda.srdf\n  joint_values: {panda_finger_joint1: 0.04}\n";
}

struct PandaAmong {
  explicit PandaAmong(const std::string& obstacles_yaml)
      : text(panda_arm_yaml() +
             "task: [x, y, z]\nstart: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.12, 0.35]\n"
             "obstacles:\n" +
             obstacles_yaml),
        scenario(io::read_scenario(io::parse_document(text, "panda_among.yaml"), "panda_among.yaml")),
        scene(io::read_spatial_scene(scenario)),
        world(scene.model, scene.shapes),
        check(read_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf"), "panda_hand_tcp",
              YAML::Load(text)["obstacles"], {{"panda_finger_joint1", 0.04}}) {}

  std::string text;
  io::Scenario scenario;  ///< arms: [x, y, z] with no virtual points; start: the ready pose
  io::SpatialScene scene;
  World world;
  RobotCheck check;
};

}  // namespace varm::test
