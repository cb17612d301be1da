// Benchmark scenes as scenario files: read back, they are the same scene
// (planar, and 3D with the URDF arm, its collision model and the shapes).

#include "varm/io/write/bench_scenes_io.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <random>
#include <iostream>
#include <limits>
#include <set>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "support/robot_check.hpp"
#include "support/run_cli.hpp"

namespace varm {
namespace {

TEST(BenchScenesIo, RoundTripThroughTheScenarioReader) {
  for (SceneFamily f : all_scene_families()) {
    SCOPED_TRACE(to_string(f));
    const BenchScene s = generate_bench_scene(f, 1, 3);
    const std::string text = io::bench_scene_yaml(s, 3);
    const io::Scenario back = io::read_scenario(io::parse_document(text, "scene.yaml"), "scene.yaml");
    const Obstacles obstacles = back.obstacles;
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.start, s.start);
    EXPECT_EQ(back.goal, s.goal);
    EXPECT_EQ(back.arms.dof(), s.links);
    EXPECT_EQ(back.arms.num_points(), static_cast<int>(s.points.size()) + 1);
    ASSERT_EQ(obstacles.size(), static_cast<int>(s.obstacles.size()));
    for (int i = 0; i < obstacles.size(); ++i) {
      EXPECT_EQ(obstacles[i].kind, s.obstacles[static_cast<size_t>(i)].kind);
      EXPECT_EQ(obstacles[i].radius, s.obstacles[static_cast<size_t>(i)].radius);
      ASSERT_EQ(obstacles[i].points.size(), s.obstacles[static_cast<size_t>(i)].points.size());
      for (size_t k = 0; k < obstacles[i].points.size(); ++k)
        EXPECT_EQ(obstacles[i].points[k], s.obstacles[static_cast<size_t>(i)].points[k]);
    }
    // The same arm: the same positions at the start.
    const VirtualArms arms = s.arms();
    KinematicsData a(arms), b(back.arms);
    compute_positions(arms, s.start, a);
    compute_positions(back.arms, back.start, b);
    EXPECT_LT((a.points - b.points).norm(), 1e-12);
  }
}

std::string robot_file(const std::string& name) { return std::string(VARM_SOURCE_DIR) + "/robots/" + name + ".urdf"; }

TEST(BenchScenesIo, ThreeDimensionalSceneReadsBackAsTheSameScene) {
  // Parsed as if it were scenarios/bench3d/x.yaml, so that ../../robots resolves.
  const std::string source = std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d/x.yaml";
  for (const io::BenchArmSpec& spec : io::bench_arm_specs())
    for (SceneFamily3d f : all_scene_families_3d()) {
      SCOPED_TRACE(spec.name + " " + to_string(f));
      const io::BenchArm arm = io::load_bench_arm(spec, robot_file(spec.name));
      const BenchScene3d s = generate_bench_scene_3d(arm.arms, arm.model, arm.arm, f, 0, 5);
      const std::string text =
          io::bench_scene_3d_yaml(s, spec, arm.arms, "../../robots/" + spec.name + ".urdf", 5, "varm bench-scenes ...");
      const io::Scenario back = io::read_scenario(io::parse_document(text, source), source);
      ASSERT_TRUE(back.spatial());
      EXPECT_EQ(back.name, s.name);
      EXPECT_EQ(back.start, s.start);
      EXPECT_EQ(back.goal_point, s.goal);
      ASSERT_EQ(back.arms.num_points(), arm.arms.num_points());
      const io::SpatialScene scene = io::read_spatial_scene(back);
      EXPECT_EQ(scene.geometry, "link_radius");
      EXPECT_NO_THROW(io::check_spatial_start(back, scene));
      EXPECT_EQ(scene.model.self_pairs(), arm.model.self_pairs());
      // The same shapes: the same signed distance at random points around the goal.
      ASSERT_EQ(scene.shapes.size(), static_cast<int>(s.obstacles.size()));
      std::mt19937 rng(3);
      std::uniform_real_distribution<double> u(-0.4, 0.4);
      for (int i = 0; i < scene.shapes.size(); ++i) {
        EXPECT_EQ(scene.shapes[i].kind(), s.obstacles[static_cast<size_t>(i)].kind());
        for (int k = 0; k < 20; ++k) {
          const Eigen::Vector3d p = s.goal + Eigen::Vector3d(u(rng), u(rng), u(rng));
          EXPECT_NEAR(point_proximity(scene.shapes[i], p).distance,
                      point_proximity(s.obstacles[static_cast<size_t>(i)], p).distance, 1e-12);
        }
      }
      // The same arm: the same points and clearance at the start and at the goal configuration.
      KinematicsData a(arm.arms), b(back.arms);
      ArmCollisionData work(scene.model);
      for (const Eigen::VectorXd& q : {s.start, s.goal_configuration}) {
        compute_positions(arm.arms, q, a);
        compute_positions(back.arms, q, b);
        EXPECT_LT((a.points - b.points).norm(), 1e-12);
      }
      EXPECT_NEAR(arm_clearance_3d(scene.model, scene.shapes, b, work).distance, s.goal_clearance, 1e-12);
      // The goal configuration is in the header comment, in full.
      EXPECT_NE(text.find("# goal configuration"), std::string::npos);
      const size_t at = text.find('[', text.find("# goal configuration"));
      const YAML::Node q = YAML::Load(text.substr(at, text.find('\n', at) - at));
      ASSERT_EQ(q.size(), static_cast<size_t>(s.goal_configuration.size()));
      for (size_t k = 0; k < q.size(); ++k)
        EXPECT_EQ(q[k].as<double>(), s.goal_configuration[static_cast<Eigen::Index>(k)]);
    }
}

TEST(BenchScenesIo, MovingSceneReadsBackWithItsMotionsLimitsAndDuration) {
  const std::string source = std::string(VARM_SOURCE_DIR) + "/scenarios/moving/x.yaml";
  for (const io::BenchArmSpec& spec : io::bench_arm_specs()) {
    SCOPED_TRACE(spec.name);
    const io::BenchArm arm = io::load_bench_arm(spec, robot_file(spec.name));
    const MovingScene3d s = generate_moving_scene_3d(arm.arms, arm.model, arm.arm, 2, 4);
    const std::string text =
        io::moving_scene_3d_yaml(s, spec, arm.arms, "../../robots/" + spec.name + ".urdf", 4, "varm bench-scenes ...");
    const io::Scenario back = io::read_scenario(io::parse_document(text, source), source);
    EXPECT_EQ(back.name, s.name);
    EXPECT_EQ(back.start, s.start);
    EXPECT_EQ(back.goal_point, s.goal);
    EXPECT_EQ(back.simulation.options.duration, s.duration);
    // The shapes at t = 0 and their motions, as generated.
    const io::SpatialScene scene = io::read_spatial_scene(back);
    ASSERT_EQ(scene.shapes.size(), static_cast<int>(s.obstacles.size()));
    ASSERT_EQ(back.motions.size(), static_cast<int>(s.motions.size()));
    for (int i = 0; i < scene.shapes.size(); ++i) {
      const size_t k = static_cast<size_t>(i);
      EXPECT_EQ(scene.shapes[i].kind(), s.obstacles[k].kind());
      EXPECT_EQ(scene.shapes[i].center(), s.obstacles[k].center());
      EXPECT_EQ(back.motions[i].kind, s.motions[k].kind);
      for (double t : {0.0, 0.3, 1.1, 2.5, 9.0})
        EXPECT_LT((back.motions[i].displacement(t) - moving_offset(s.motions[k], t)).norm(), 1e-12)
            << "obstacle " << i << " at t = " << t;
    }
    // The accelerations for the replanning peer's timing, the velocities from the URDF.
    const TimingLimits limits = io::timing_limits(back);
    for (int k = 0; k < back.arms.dof(); ++k) {
      EXPECT_EQ(limits.acceleration[k], spec.acceleration[static_cast<size_t>(k)]);
      EXPECT_EQ(limits.velocity[k], back.arms.chain().link(k).limits->velocity);
    }
  }
}

TEST(BenchScenesIo, ThreeDimensionalArmsHaveAPointOnEveryJointAndLinkButNoTwoAtOnePlace) {
  for (const io::BenchArmSpec& spec : io::bench_arm_specs()) {
    SCOPED_TRACE(spec.name);
    const io::BenchArm arm = io::load_bench_arm(spec, robot_file(spec.name));
    const VirtualArms& v = arm.arms;
    KinematicsData d(v);
    compute_positions(v, arm.arm.ready, d);
    const int n = v.num_points(), m = v.dof();
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) EXPECT_GT((d.points.col(i) - d.points.col(j)).norm(), 1e-6) << i << " " << j;
    auto has_point = [&](const Eigen::Vector3d& p) {
      for (int i = 0; i < n; ++i)
        if ((d.points.col(i) - p).norm() < 1e-12) return true;
      return false;
    };
    const Eigen::Vector3d base = d.joint_positions.col(0);
    for (int k = 1; k <= m; ++k) {  // joint k+1 (the tip for k = m), the middle of link k
      const Eigen::Vector3d from = d.joint_positions.col(k - 1), to = d.joint_positions.col(k);
      if ((to - base).norm() > 1e-9) {
        EXPECT_TRUE(has_point(to)) << "joint " << k + 1;
      }
      if ((to - from).norm() > 1e-9) {
        EXPECT_TRUE(has_point(0.5 * (from + to))) << "link " << k;
      }
    }
    EXPECT_EQ(v.task().size(), 3);
  }
  EXPECT_THROW(io::bench_arm_spec("kuka", "--arm"), InputError);
}

// The MotionBenchMaker-layout suite committed in scenarios/moveit.
const std::string kMoveitDir = std::string(VARM_SOURCE_DIR) + "/scenarios/moveit/";
const std::string kCommittedCommand = "varm bench-scenes --moveit DIR --count 10 --seed 1";

const MoveitBenchRobot& moveit_robot() {
  static const std::unique_ptr<MoveitBenchRobot> r = std::make_unique<MoveitBenchRobot>(io::load_moveit_bench_robot(
      std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf", std::string(VARM_SOURCE_DIR) + "/robots/panda.srdf"));
  return *r;
}

// Every sceneNNNN.yaml / requestNNNN.yaml below scenarios/moveit, relative.
std::set<std::string> committed_problem_files() {
  std::set<std::string> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kMoveitDir)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && (name.rfind("scene", 0) == 0 || name.rfind("request", 0) == 0))
      out.insert(std::filesystem::relative(e.path(), kMoveitDir).generic_string());
  }
  return out;
}

// scenarios/moveit is what `varm bench-scenes --moveit scenarios/moveit --count 10 --seed 1`
// writes (regenerate it after a change of the generator, robots/panda.urdf or panda.srdf).
TEST(BenchScenesIo, CommittedMoveitSuiteIsWhatTheCommandWrites) {
#ifdef VARM_SANITIZE
  // As scenarios/bench3d: accepting or rejecting a draw depends on the last
  // bits of clearances, which depend on the compiler and its optimisation.
  GTEST_SKIP() << "byte-equality of the generated problems holds for the Release build only";
#endif
  const std::vector<io::MoveitSuiteFile> files =
      io::moveit_suite(moveit_robot(), all_moveit_families(), 10, 1, kCommittedCommand);
  EXPECT_EQ(files.size(), 7u * 10u * 2u);
  std::set<std::string> written;
  for (const io::MoveitSuiteFile& f : files) {
    written.insert(f.path);
    EXPECT_EQ(f.text, test::read_text(kMoveitDir + f.path))
        << "scenarios/moveit/" << f.path
        << " is stale: regenerate with varm bench-scenes --moveit scenarios/moveit --count 10 --seed 1";
  }
  EXPECT_EQ(written, committed_problem_files());
}

Eigen::Vector3d vec3(const YAML::Node& n) { return {n["x"].as<double>(), n["y"].as<double>(), n["z"].as<double>()}; }

// geometry_msgs/Pose, composed here by itself (not with the generator's code).
Eigen::Isometry3d pose_of(const YAML::Node& n) {
  const YAML::Node q = n["orientation"];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(q["w"].as<double>(), q["x"].as<double>(), q["y"].as<double>(), q["z"].as<double>())
                   .normalized()
                   .toRotationMatrix();
  t.translation() = vec3(n["position"]);
  return t;
}

YAML::Node seq3(const Eigen::Vector3d& v) {
  YAML::Node n;
  for (int k = 0; k < 3; ++k) n.push_back(v[k]);
  return n;
}

// A scene's collision objects as obstacles in varm's format, for RobotCheck.
YAML::Node obstacles_of_scene(const YAML::Node& scene, int* primitives_posed) {
  YAML::Node out(YAML::NodeType::Sequence);
  for (const YAML::Node& o : scene["world"]["collision_objects"]) {
    EXPECT_EQ(o["header"]["frame_id"].as<std::string>(), "panda_link0");
    EXPECT_EQ(o["operation"].as<int>(), 0);
    const Eigen::Isometry3d object = pose_of(o["pose"]);
    EXPECT_EQ(o["primitives"].size(), o["primitive_poses"].size());
    for (size_t i = 0; i < o["primitives"].size(); ++i) {
      const YAML::Node p = o["primitives"][i];
      const Eigen::Isometry3d local = pose_of(o["primitive_poses"][i]);
      if (!local.isApprox(Eigen::Isometry3d::Identity())) ++*primitives_posed;
      const Eigen::Isometry3d t = object * local;
      const std::vector<double> d = p["dimensions"].as<std::vector<double>>();
      YAML::Node item, body;
      body["center"] = seq3(t.translation());
      switch (p["type"].as<int>()) {
        case 1: {  // BOX [x, y, z]
          const Eigen::Matrix3d r = t.linear();
          body["size"] = seq3(Eigen::Vector3d(d.at(0), d.at(1), d.at(2)));
          body["rpy"] = seq3(Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
                                             std::atan2(r(1, 0), r(0, 0))));
          item["box"] = body;
          break;
        }
        case 2:  // SPHERE [r]
          body["radius"] = d.at(0);
          item["sphere"] = body;
          break;
        case 3:  // CYLINDER [height, radius] along its z
          body["axis"] = seq3(t.linear().col(2));
          body["radius"] = d.at(1);
          body["length"] = d.at(0);
          item["cylinder"] = body;
          break;
        default: ADD_FAILURE() << "primitive type " << p["type"].as<int>();
      }
      out.push_back(item);
    }
  }
  return out;
}

// Every committed problem's start and goal: within the URDF's limits and clear
// of the scene for the whole robot (the fingers at the scene's values) by the
// independent check (urdfdom + FCL, the URDF's own boxes, spheres, cylinders).
TEST(BenchScenesIo, CommittedMoveitProblemsAreClearForTheWholeRobot) {
  const std::string urdf = test::read_text(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf);
  ASSERT_TRUE(model);
  int problems = 0, posed = 0, nontrivial = 0;
  double worst = std::numeric_limits<double>::infinity();
  for (const std::string& path : committed_problem_files()) {
    if (path.find("/scene") == std::string::npos) continue;
    SCOPED_TRACE(path);
    std::string request_path = path;
    request_path.replace(request_path.find("/scene"), 6, "/request");
    const YAML::Node scene = YAML::LoadFile(kMoveitDir + path);
    const YAML::Node request = YAML::LoadFile(kMoveitDir + request_path);
    std::map<std::string, double> values;  // the scene's joint state by name
    const YAML::Node js = scene["robot_state"]["joint_state"];
    for (size_t k = 0; k < js["name"].size(); ++k) values[js["name"][k].as<std::string>()] = js["position"][k].as<double>();
    ASSERT_EQ(values.count("panda_finger_joint1"), 1u);
    test::RobotCheck check(urdf, "panda_hand_tcp", obstacles_of_scene(scene, &posed),
                           {{"panda_finger_joint1", values["panda_finger_joint1"]},
                            {"panda_finger_joint2", values["panda_finger_joint2"]}});
    std::map<std::string, double> start, goal;
    const YAML::Node sj = request["start_state"]["joint_state"];
    for (size_t k = 0; k < sj["name"].size(); ++k) start[sj["name"][k].as<std::string>()] = sj["position"][k].as<double>();
    for (const YAML::Node& c : request["goal_constraints"][0]["joint_constraints"])
      goal[c["joint_name"].as<std::string>()] = c["position"].as<double>();
    EXPECT_EQ(request["group_name"].as<std::string>(), "panda_arm");
    const std::vector<std::string>& joints = check.chain_joints();
    ASSERT_EQ(joints.size(), 7u);
    Eigen::VectorXd qs(7), qg(7);
    for (size_t k = 0; k < 7; ++k) {
      ASSERT_EQ(start.count(joints[k]), 1u) << joints[k];
      ASSERT_EQ(goal.count(joints[k]), 1u) << joints[k];
      EXPECT_EQ(start[joints[k]], values[joints[k]]) << "the scene's and the request's start differ";
      qs[static_cast<Eigen::Index>(k)] = start[joints[k]];
      qg[static_cast<Eigen::Index>(k)] = goal[joints[k]];
      const urdf::JointConstSharedPtr j = model->getJoint(joints[k]);
      EXPECT_GE(qs[static_cast<Eigen::Index>(k)], j->limits->lower);
      EXPECT_LE(qs[static_cast<Eigen::Index>(k)], j->limits->upper);
      EXPECT_GE(qg[static_cast<Eigen::Index>(k)], j->limits->lower);
      EXPECT_LE(qg[static_cast<Eigen::Index>(k)], j->limits->upper);
    }
    std::string link;
    const double ds = check.distance(qs, &link);
    EXPECT_GT(ds, 0.0) << "start: " << link;
    const double dg = check.distance(qg, &link);
    EXPECT_GT(dg, 0.0) << "goal: " << link;
    worst = std::min({worst, ds, dg});
    // Not trivial, mostly: the straight line meets the scene (by this check, obstacles only, in 0.02 rad steps).
    if (check.path_distance({qs, qg}, 0.02) <= 0) ++nontrivial;
    ++problems;
  }
  EXPECT_EQ(problems, 70);
  EXPECT_GT(posed, problems);            // primitives at poses of their own, which a reader must compose
  EXPECT_GT(2 * nontrivial, problems);   // most straight lines collide
  std::cout << "[ moveit suite ] " << problems << " problems, nearest start/goal " << worst << " m, "
            << nontrivial << " straight lines in collision\n";
}

}  // namespace
}  // namespace varm
