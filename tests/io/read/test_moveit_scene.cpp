// MoveIt planning scenes (src/io/read/moveit_scene.cpp): collision objects with
// each primitive and a mesh become varm shapes, the object's pose composed
// before each primitive's (checked on points known inside and outside in
// world coordinates), the allowed-collision matrix gives ignored link pairs,
// attached objects ride on their link, and bad scenes are refused naming the
// message's field and line, prefixed "moveit.scene: ".

#include "varm/io/read/moveit.hpp"

#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/io/read/shapes_io.hpp"
#include "varm/io/read/spatial_scene.hpp"

namespace varm {
namespace {

const std::string kSceneTestDir = std::string(VARM_SOURCE_DIR) + "/tests/data/moveit/";

const io::MoveitArm& scene_test_arm() {
  static const io::MoveitArm arm = [] {
    const io::Field root = io::load_document(kSceneTestDir + "arm.yaml");
    return io::moveit_arm(root.optional("arm"), kSceneTestDir + "arm.yaml");
  }();
  return arm;
}

io::MoveitScene scene_test_read(const std::string& text) {
  return io::read_moveit_scene(io::parse_document(text, "scene"), scene_test_arm());
}

template <typename F>
std::string scene_test_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A scene of one collision object with `object` (YAML lines, indented 6).
std::string scene_test_object(const std::string& object) {
  return "world:\n  collision_objects:\n    - header: {frame_id: panda_link0}\n      id: o\n" + object;
}

TEST(MoveitScene, EachPrimitiveAndAMeshBecomeShapes) {
  const io::MoveitScene s = io::read_moveit_scene(io::load_document(kSceneTestDir + "scene_all.yaml"), scene_test_arm());
  const Shapes shapes = io::read_shapes(io::Field{s.obstacles, "obstacles"});
  ASSERT_EQ(shapes.size(), 5);
  EXPECT_EQ(shapes[0].kind(), ShapeKind::Box);
  EXPECT_EQ(shapes[1].kind(), ShapeKind::Sphere);
  EXPECT_EQ(shapes[2].kind(), ShapeKind::Cylinder);
  EXPECT_EQ(shapes[3].kind(), ShapeKind::Cone);
  EXPECT_EQ(shapes[4].kind(), ShapeKind::Mesh);
  EXPECT_EQ(shapes[4].triangles().triangles.size(), 4u);
}

TEST(MoveitScene, ObjectPoseIsComposedBeforeThePrimitivePose) {
  const io::MoveitScene s = io::read_moveit_scene(io::load_document(kSceneTestDir + "scene_all.yaml"), scene_test_arm());
  const Shapes shapes = io::read_shapes(io::Field{s.obstacles, "obstacles"});
  // The bar: object at (0.6, 0.4, 0.3) turned 90 deg about z, the box 0.1 m
  // along the object's x (the world's y), 0.2 m long along it: in the world
  // it spans y in [0.4, 0.6] at x = 0.6.
  const Shape& bar = shapes[0];
  EXPECT_LT(point_proximity(bar, {0.6, 0.58, 0.3}).distance, 0.0);
  EXPECT_LT(point_proximity(bar, {0.6, 0.42, 0.3}).distance, 0.0);
  // Not composed (the box at the object's origin, or not turned), these would be inside.
  EXPECT_GT(point_proximity(bar, {0.68, 0.4, 0.3}).distance, 0.0);
  EXPECT_GT(point_proximity(bar, {0.6, 0.35, 0.3}).distance, 0.0);
  EXPECT_GT(point_proximity(bar, {0.7, 0.5, 0.3}).distance, 0.0);
  EXPECT_NEAR(point_proximity(bar, {0.6, 0.5, 0.3}).distance, -0.025, 1e-12);
  // The post's cylinder (height 0.4, radius 0.03) and cone (height 0.2, base
  // radius 0.08, apex up) at (-0.5, 0.5) with z 0.2 and 0.5.
  EXPECT_LT(point_proximity(shapes[2], {-0.5, 0.5, 0.39}).distance, 0.0);
  EXPECT_GT(point_proximity(shapes[2], {-0.5, 0.5, 0.41}).distance, 0.0);
  EXPECT_LT(point_proximity(shapes[3], {-0.5, 0.5, 0.59}).distance, 0.0);  // below the apex
  EXPECT_GT(point_proximity(shapes[3], {-0.5, 0.5, 0.61}).distance, 0.0);
  EXPECT_LT(point_proximity(shapes[3], {-0.43, 0.5, 0.405}).distance, 0.0);  // near the base's rim
  EXPECT_GT(point_proximity(shapes[3], {-0.43, 0.5, 0.55}).distance, 0.0);   // beside the tip
  // The mesh's vertices moved by its pose.
  EXPECT_LT((shapes[4].bounds().min() - Eigen::Vector3d(-0.5, -0.5, 0.2)).norm(), 1e-12);
  EXPECT_LT((shapes[4].bounds().max() - Eigen::Vector3d(-0.4, -0.4, 0.3)).norm(), 1e-12);
}

TEST(MoveitScene, AllowedPairsAttachedObjectsAndTheRobotState) {
  const io::MoveitScene s = io::read_moveit_scene(io::load_document(kSceneTestDir + "scene_all.yaml"), scene_test_arm());
  ASSERT_EQ(s.ignore_link_pairs.size(), 1u);
  EXPECT_EQ(s.ignore_link_pairs[0][0].as<std::string>(), "panda_link5");
  EXPECT_EQ(s.ignore_link_pairs[0][1].as<std::string>(), "panda_link7");
  ASSERT_EQ(s.attached.size(), 1u);
  EXPECT_EQ(s.attached[0]["link"].as<std::string>(), "panda_hand");
  EXPECT_EQ(s.attached[0]["name"].as<std::string>(), "held_box");
  EXPECT_EQ(s.attached[0]["touch_links"].size(), 3u);
  // The box at z = 0.1 in the hand's frame (object pose composed too).
  const Shapes held = io::read_shapes(io::Field{s.attached[0]["shapes"], "shapes"});
  ASSERT_EQ(held.size(), 1);
  EXPECT_LT((held[0].center() - Eigen::Vector3d(0, 0, 0.1)).norm(), 1e-12);
  ASSERT_EQ(s.joint_state.size(), 9u);
  EXPECT_EQ(s.joint_state[7].first.as_string(), "panda_finger_joint1");
}

TEST(MoveitScene, BadScenesNameTheMessageField) {
  const std::string box = "      primitives:\n        - type: 1\n          dimensions: [0.1, 0.1, 0.1]\n";
  const std::string pose0 = "      primitive_poses:\n        - position: {x: 0.5, y: 0, z: 0.5}\n";
  EXPECT_EQ(scene_test_error([&] {
              scene_test_read(scene_test_object(box + "        - type: 7\n          dimensions: [0.1]\n" +
                                                "      primitive_poses:\n        - position: {x: 0.5}\n        - position: {x: 0.6}\n"));
            }),
            "world.collision_objects[1].primitives[2].type (line 8): expected 1 (box), 2 (sphere), 3 (cylinder) or 4 "
            "(cone), found 7");
  EXPECT_NE(scene_test_error([&] {
              scene_test_read(scene_test_object(box + "      primitive_poses:\n        - orientation: {x: 0, y: 0, z: 0, w: 0}\n"));
            }).find("world.collision_objects[1].primitive_poses[1].orientation (line 9): expected a unit quaternion"),
            std::string::npos);
  EXPECT_NE(scene_test_error([&] {
              scene_test_read(scene_test_object(
                  "      meshes:\n        - vertices: []\n          triangles: []\n      mesh_poses:\n        - {}\n"));
            }).find("world.collision_objects[1].meshes[1].vertices (line 6): expected a mesh with at least one vertex"),
            std::string::npos);
  EXPECT_NE(scene_test_error([&] { scene_test_read(scene_test_object(box + pose0 + "      operation: \"\\x01\"\n")); })
                .find("world.collision_objects[1].operation (line 10): expected ADD"),
            std::string::npos);
  EXPECT_NE(scene_test_error([&] {
              scene_test_read("world:\n  collision_objects:\n    - header: {frame_id: table_frame}\n" + box + pose0);
            }).find("world.collision_objects[1].header.frame_id (line 3): expected the planning frame ('panda_link0', 'world', '/world')"),
            std::string::npos);
  EXPECT_NE(scene_test_error([&] { scene_test_read(scene_test_object(box)); })
                .find("expected primitive_poses: one pose per entry of primitives (1)"),
            std::string::npos);
  // The matrix allowing a world object against a link.
  EXPECT_NE(scene_test_error([&] {
              scene_test_read(scene_test_object(box + pose0) +
                              "allowed_collision_matrix:\n  entry_names: [panda_link5, o]\n  entry_values:\n"
                              "    - enabled: [false, true]\n    - enabled: [true, false]\n");
            }).find("allowed_collision_matrix.entry_values[1].enabled[2] (line 13): expected false for a world object and a robot link"),
            std::string::npos);
  EXPECT_NE(scene_test_error([&] {
              scene_test_read("robot_state:\n  attached_collision_objects:\n    - link_name: panda_hnd\n      object: {}\n");
            }).find("robot_state.attached_collision_objects[1].link_name (line 3): expected a link of the URDF, found 'panda_hnd'; did you mean \"panda_hand\"?"),
            std::string::npos);
}

TEST(MoveitScene, TheSceneEndToEndThroughTheSpatialScene) {
  // The translated document with a point goal (the goal forms are read by io/read/scenario.cpp).
  YAML::Node doc = io::moveit_document(io::load_document(kSceneTestDir + "arm.yaml").optional("arm"), kSceneTestDir + "arm.yaml",
                                       kSceneTestDir + "scene_all.yaml", kSceneTestDir + "request_joints.yaml",
                                       kSceneTestDir + "problem.yaml");
  ASSERT_TRUE(doc["goal"].IsMap());
  doc["goal"] = YAML::Load("[0.3, 0.0, 0.5]");
  const io::Scenario sc = io::read_scenario(io::Field{doc, ""}, kSceneTestDir + "problem.yaml");
  // The request's start wins over the scene's robot state (joint 1: 0, not 0.1); the finger at the request's 0.03.
  EXPECT_EQ(sc.start[0], 0.0);
  ASSERT_TRUE(sc.arm_info.urdf);
  bool finger = false;
  for (const io::UrdfJointValue& v : sc.arm_info.urdf->joint_values)
    if (v.name == "panda_finger_joint1") finger = v.value == 0.03;
  EXPECT_TRUE(finger);
  ASSERT_EQ(sc.arm_info.attached.size(), 1u);
  EXPECT_EQ(sc.arm_info.attached[0].link, 7);
  const io::SpatialScene scene = io::read_spatial_scene(sc);
  EXPECT_EQ(scene.shapes.size(), 5);
  io::check_spatial_start(sc, scene);  // clear at the start
  // The attached box rides on link 7: one more primitive there than without it.
  YAML::Node bare = YAML::Clone(doc);
  bare["arm"].remove("attached");
  const io::Scenario without = io::read_scenario(io::Field{bare, ""}, kSceneTestDir + "problem.yaml");
  const io::SpatialScene plain = io::read_spatial_scene(without);
  EXPECT_EQ(scene.model.link_end(6) - scene.model.link_begin(6), plain.model.link_end(6) - plain.model.link_begin(6) + 1);
}

}  // namespace
}  // namespace varm
