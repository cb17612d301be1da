// varm bench-scenes: scene files for every family, readable by varm plan; bad
// families exit 2. With --arm: 3D scenes; the committed scenarios/bench3d are
// what the command writes today, and every one loads as a spatial scenario.
// With --moveit: MoveIt's message files in one folder per family, problem i
// the same whatever else is asked for; bad options exit 2 and write nothing.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"

namespace varm {
namespace {

TEST(BenchScenesCommand, WritesReadableScenes) {
  const std::string dir = test::temp_dir() + "/scenes";
  const test::CliRun r = test::run_varm({"bench-scenes", dir, "--per-family", "1", "--seed", "4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"random-00", "wall-00", "passage-00", "channel-00"}) {
    const std::string path = dir + "/" + f + ".yaml";
    ASSERT_TRUE(test::file_exists(path)) << path;
    EXPECT_NE(test::run_varm({"plan", path, "--planner", "local"}).exit_code, 2) << path;
  }
  const test::CliRun again = test::run_varm({"bench-scenes", dir + "2", "--per-family", "1", "--seed", "4"});
  EXPECT_EQ(test::read_text(dir + "/wall-00.yaml"), test::read_text(dir + "2/wall-00.yaml"));
}

TEST(BenchScenesCommand, UnknownFamilyExitsTwo) {
  const test::CliRun r = test::run_varm({"bench-scenes", test::temp_dir(), "--families", "maze"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--families"), std::string::npos) << r.err;
}

std::vector<std::string> yaml_names(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".yaml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const std::string kBench3d = std::string(VARM_SOURCE_DIR) + "/scenarios/bench3d";

TEST(BenchScenesCommand, CommittedThreeDimensionalScenesAreWhatTheCommandWrites) {
  // The commands of the files' headers, run in a folder laid out as the
  // repository (robots/ beside scenarios/), so that every byte can match.
#ifdef VARM_SANITIZE
  // The files are the Release (g++ -O2) build's. The generator keeps or
  // rejects draws by clearances whose last bits depend on the compiler and
  // optimisation (Eigen's reductions), and one flip changes every later draw:
  // the clang -O1 sanitizer build writes another cage scene. The files'
  // properties are checked in every build (test_bench_scenes_3d.cpp and
  // EveryCommittedThreeDimensionalSceneLoads); their bytes in Release only.
  GTEST_SKIP() << "byte-equality of the generated scenes holds for the Release build only";
#endif
  namespace fs = std::filesystem;
  const std::string root = test::temp_dir();
  fs::create_directory_symlink(std::string(VARM_SOURCE_DIR) + "/robots", root + "/robots");
  const fs::path here = fs::current_path();
  fs::current_path(root);
  const test::CliRun panda = test::run_varm({"bench-scenes", "scenarios/bench3d", "--arm", "panda", "--families",
                                             "tabletop,bookshelf,cage,box,window", "--per-family", "5", "--seed", "1"});
  const test::CliRun ur5 = test::run_varm({"bench-scenes", "scenarios/bench3d", "--arm", "ur5", "--per-family", "5"});
  fs::current_path(here);
  ASSERT_EQ(panda.exit_code, 0) << panda.err;
  ASSERT_EQ(ur5.exit_code, 0) << ur5.err;
  const std::string made = root + "/scenarios/bench3d";
  const std::vector<std::string> names = yaml_names(made);
  EXPECT_EQ(names.size(), 50u);
  EXPECT_EQ(names, yaml_names(kBench3d));
  for (const std::string& n : names) {
    const std::string text = test::read_text(made + "/" + n);
    EXPECT_EQ(text, test::read_text(kBench3d + "/" + n)) << n << " differs: regenerate scenarios/bench3d";
    const std::string arm = n.substr(0, n.find('-'));
    EXPECT_NE(text.find("#   varm bench-scenes scenarios/bench3d --arm " + arm +
                        " --families tabletop,bookshelf,cage,box,window --per-family 5 --seed 1\n"),
              std::string::npos)
        << n;
  }
}

TEST(BenchScenesCommand, EveryCommittedThreeDimensionalSceneLoads) {
  const std::vector<std::string> names = yaml_names(kBench3d);
  ASSERT_EQ(names.size(), 50u);
  for (const std::string& n : names) {
    SCOPED_TRACE(n);
    const io::Scenario s = io::load_scenario(kBench3d + "/" + n);
    EXPECT_TRUE(s.spatial());
    EXPECT_EQ(s.arms.task().size(), 3);
    const io::SpatialScene scene = io::read_spatial_scene(s);
    EXPECT_EQ(scene.geometry, "link_radius");
    EXPECT_GE(scene.shapes.size(), 5);
    EXPECT_NO_THROW(io::check_spatial_start(s, scene));
  }
}

TEST(BenchScenesCommand, ThreeDimensionalOptionsAreChecked) {
  const std::string dir = test::temp_dir();
  const test::CliRun no_arm = test::run_varm({"bench-scenes", dir, "--families", "box"});
  EXPECT_EQ(no_arm.exit_code, 2);
  EXPECT_NE(no_arm.err.find("--arm"), std::string::npos) << no_arm.err;
  const test::CliRun bad_arm = test::run_varm({"bench-scenes", dir, "--arm", "kuka"});
  EXPECT_EQ(bad_arm.exit_code, 2);
  EXPECT_NE(bad_arm.err.find("--arm"), std::string::npos) << bad_arm.err;
  const test::CliRun planar = test::run_varm(
      {"bench-scenes", dir, "--arm", "panda", "--urdf", std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf",
       "--families", "wall"});
  EXPECT_EQ(planar.exit_code, 2);
  EXPECT_NE(planar.err.find("--families"), std::string::npos) << planar.err;
  const test::CliRun missing =
      test::run_varm({"bench-scenes", dir + "/new", "--arm", "ur5", "--urdf", dir + "/no.urdf"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("--urdf"), std::string::npos) << missing.err;
  EXPECT_FALSE(test::file_exists(dir + "/new"));
  // --urdf elsewhere: arm.urdf is written relative to DIR.
  const test::CliRun one = test::run_varm({"bench-scenes", dir + "/a/b", "--arm", "ur5", "--urdf",
                                           std::string(VARM_SOURCE_DIR) + "/robots/ur5.urdf", "--families", "box",
                                           "--per-family", "1"});
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const io::Scenario s = io::load_scenario(dir + "/a/b/ur5-box-00.yaml");
  EXPECT_NO_THROW(io::check_spatial_start(s, io::read_spatial_scene(s)));
}

// The text without its '#' comment lines (the command line that wrote it).
std::string without_comments(const std::string& text) {
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    if (text[at] != '#') out += text.substr(at, end - at) + "\n";
    at = end + 1;
  }
  return out;
}

TEST(BenchScenesCommand, MoveitWritesTheFamiliesFolders) {
#ifdef VARM_SANITIZE
  GTEST_SKIP() << "byte-equality of the generated problems holds for the Release build only";
#endif
  const std::string dir = test::temp_dir() + "/mbm";
  const test::CliRun r =
      test::run_varm({"bench-scenes", "--moveit", dir, "--families", "box,cage", "--count", "1", "--seed", "1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("2 MoveIt problems"), std::string::npos) << r.err;
  const std::string committed = std::string(VARM_SOURCE_DIR) + "/scenarios/moveit/";
  for (const char* family : {"box", "cage"})
    for (const char* file : {"/scene0001.yaml", "/request0001.yaml"}) {
      const std::string path = dir + "/" + family + file;
      ASSERT_TRUE(test::file_exists(path)) << path;
      const std::string text = test::read_text(path);
      EXPECT_NE(text.find("varm bench-scenes --moveit DIR --families box,cage --count 1 --seed 1"), std::string::npos);
      // Problem 1 of a family is the same problem in the committed suite.
      EXPECT_EQ(without_comments(text), without_comments(test::read_text(committed + family + file))) << path;
    }
  EXPECT_FALSE(test::file_exists(dir + "/box/scene0002.yaml"));
  EXPECT_FALSE(test::file_exists(dir + "/table_pick"));
}

TEST(BenchScenesCommand, MoveitOptionsAreChecked) {
  const std::string dir = test::temp_dir();
  const test::CliRun family = test::run_varm({"bench-scenes", "--moveit", dir + "/a", "--families", "tabletop"});
  EXPECT_EQ(family.exit_code, 2);
  EXPECT_NE(family.err.find("--families"), std::string::npos) << family.err;
  EXPECT_NE(family.err.find("table_pick"), std::string::npos) << family.err;
  EXPECT_FALSE(test::file_exists(dir + "/a"));
  const test::CliRun count = test::run_varm({"bench-scenes", dir + "/b", "--count", "3"});
  EXPECT_EQ(count.exit_code, 2);
  EXPECT_NE(count.err.find("--count"), std::string::npos) << count.err;
  const test::CliRun arm = test::run_varm({"bench-scenes", "--moveit", dir + "/c", "--arm", "ur5"});
  EXPECT_EQ(arm.exit_code, 2);
  EXPECT_NE(arm.err.find("--arm"), std::string::npos) << arm.err;
  const test::CliRun both = test::run_varm({"bench-scenes", dir + "/d", "--moveit", dir + "/e"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("DIR"), std::string::npos) << both.err;
  const test::CliRun per = test::run_varm({"bench-scenes", "--moveit", dir + "/f", "--per-family", "2"});
  EXPECT_EQ(per.exit_code, 2);
  EXPECT_NE(per.err.find("--per-family"), std::string::npos) << per.err;
  const test::CliRun urdf = test::run_varm({"bench-scenes", "--moveit", dir + "/g", "--urdf", dir + "/no.urdf"});
  EXPECT_EQ(urdf.exit_code, 2);
  EXPECT_NE(urdf.err.find("--urdf"), std::string::npos) << urdf.err;
  // A folder that cannot be made: exit 2, nothing left behind.
  std::ofstream(dir + "/file") << "x";
  const test::CliRun blocked = test::run_varm({"bench-scenes", "--moveit", dir + "/file/suite", "--count", "1",
                                               "--families", "box"});
  EXPECT_EQ(blocked.exit_code, 2) << blocked.err;
  EXPECT_NE(blocked.err.find("--moveit"), std::string::npos) << blocked.err;
  const test::CliRun none = test::run_varm({"bench-scenes"});
  EXPECT_EQ(none.exit_code, 2);
  for (const char* d : {"/b", "/c", "/d", "/e", "/f", "/g"}) EXPECT_FALSE(test::file_exists(dir + d)) << d;
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

TEST(BenchScenesCommand, MovingWritesReproducibleScenesWithMovingObstacles) {
  const std::string dir = test::temp_dir() + "/moving";
  const std::vector<std::string> args = {"bench-scenes", dir, "--moving", "--arm", "ur5", "--count", "2",
                                         "--obstacles", "2", "--seed", "3"};
  const test::CliRun r = test::run_varm(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> again_args = args;
  again_args[1] = dir + "2";
  ASSERT_EQ(test::run_varm(again_args).exit_code, 0);
  for (const char* name : {"ur5-moving-00.yaml", "ur5-moving-01.yaml"}) {
    SCOPED_TRACE(name);
    const std::string path = dir + "/" + name;
    ASSERT_TRUE(test::file_exists(path));
    const std::string text = test::read_text(path);
    EXPECT_EQ(without_comments(text), without_comments(test::read_text(dir + "2/" + name)));  // the header names DIR
    EXPECT_NE(text.find("--moving --arm ur5 --count 2 --obstacles 2 --speeds 0.1,1 --seed 3"), std::string::npos);
    EXPECT_TRUE(text.find("velocity: [") != std::string::npos || text.find("path: [") != std::string::npos);
    const io::Scenario s = io::load_scenario(path);
    EXPECT_TRUE(s.spatial());
    const io::SpatialScene scene = io::read_spatial_scene(s);
    ASSERT_EQ(scene.shapes.size(), 3);  // the ground and two moving ones
    EXPECT_TRUE(s.motions.any_moving());
    EXPECT_FALSE(s.motions[0].moves());
    EXPECT_TRUE(s.motions[1].moves());
    EXPECT_TRUE(s.motions[2].moves());
    EXPECT_LE(s.motions.max_speed(), 1.0 + 1e-12);
    EXPECT_NO_THROW(io::check_spatial_start(s, scene));
  }
}

TEST(BenchScenesCommand, MovingOptionsAreCheckedAndNothingIsWritten) {
  const std::string dir = test::temp_dir() + "/new";
  const std::vector<std::string> base = {"bench-scenes", dir, "--moving", "--arm", "panda"};
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_varm(args);
  };
  const std::pair<std::vector<std::string>, const char*> cases[] = {
      {{"--speeds", "0,1"}, "--speeds"},      {{"--speeds", "1,0.5"}, "--speeds"},
      {{"--speeds", "0.1,20"}, "--speeds"},   {{"--speeds", "nan,1"}, "--speeds"},
      {{"--speeds", "0.5"}, "--speeds"},      {{"--obstacles", "0"}, "--obstacles"},
      {{"--obstacles", "21"}, "--obstacles"}, {{"--count", "0"}, "--count"},
      {{"--families", "box"}, "--families"},  {{"--per-family", "2"}, "--per-family"},
  };
  for (const auto& [extra, option] : cases) {
    const test::CliRun r = run(extra);
    EXPECT_EQ(r.exit_code, 2) << extra[0] << " " << (extra.size() > 1 ? extra[1] : "");
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
  }
  const test::CliRun no_arm = test::run_varm({"bench-scenes", dir, "--moving"});
  EXPECT_EQ(no_arm.exit_code, 2);
  EXPECT_NE(no_arm.err.find("--arm"), std::string::npos) << no_arm.err;
  const test::CliRun not_moving = test::run_varm({"bench-scenes", dir, "--arm", "panda", "--obstacles", "2"});
  EXPECT_EQ(not_moving.exit_code, 2);
  EXPECT_NE(not_moving.err.find("--moving"), std::string::npos) << not_moving.err;
  EXPECT_FALSE(test::file_exists(dir));
}

const std::string kMoving = std::string(VARM_SOURCE_DIR) + "/scenarios/moving";

TEST(BenchScenesCommand, CommittedMovingScenesAreWhatTheCommandWrites) {
#ifdef VARM_SANITIZE
  GTEST_SKIP() << "byte-equality of the generated scenes holds for the Release build only";
#endif
  namespace fs = std::filesystem;
  const std::string root = test::temp_dir();
  fs::create_directory_symlink(std::string(VARM_SOURCE_DIR) + "/robots", root + "/robots");
  const fs::path here = fs::current_path();
  fs::current_path(root);
  const test::CliRun panda = test::run_varm({"bench-scenes", "scenarios/moving", "--moving", "--arm", "panda",
                                             "--count", "10"});
  const test::CliRun ur5 = test::run_varm({"bench-scenes", "scenarios/moving", "--moving", "--arm", "ur5",
                                           "--count", "10"});
  fs::current_path(here);
  ASSERT_EQ(panda.exit_code, 0) << panda.err;
  ASSERT_EQ(ur5.exit_code, 0) << ur5.err;
  const std::string made = root + "/scenarios/moving";
  const std::vector<std::string> names = yaml_names(made);
  EXPECT_EQ(names.size(), 20u);
  EXPECT_EQ(names, yaml_names(kMoving));
  for (const std::string& n : names)
    EXPECT_EQ(test::read_text(made + "/" + n), test::read_text(kMoving + "/" + n))
        << n << " differs: regenerate scenarios/moving (scenarios/moving/README.md)";
}

TEST(BenchScenesCommand, EveryCommittedMovingSceneLoadsWithMovingObstacles) {
  const std::vector<std::string> names = yaml_names(kMoving);
  ASSERT_EQ(names.size(), 20u);
  for (const std::string& n : names) {
    SCOPED_TRACE(n);
    const io::Scenario s = io::load_scenario(kMoving + "/" + n);
    EXPECT_TRUE(s.motions.any_moving());
    EXPECT_GT(s.simulation.options.duration, 0.0);
    const io::SpatialScene scene = io::read_spatial_scene(s);
    EXPECT_NO_THROW(io::check_spatial_start(s, scene));
  }
}

}  // namespace
}  // namespace varm
