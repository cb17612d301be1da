// varm bench-scenes DIR: writes seeded benchmark scenes as scenario files:
// planar ones, or with --arm panda|ur5 3D ones for that URDF arm; with
// --moveit DIR Panda problems as MoveIt's message files, one folder per
// MotionBenchMaker family.

#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/planning/bench_scenes.hpp"
#include "varm/planning/bench_scenes_3d.hpp"
#include "varm/planning/bench_scenes_moveit.hpp"
#include "varm/planning/bench_scenes_moving.hpp"
#include "varm/io/write/bench_scenes_io.hpp"
#include "varm/io/write/output.hpp"

namespace varm::cli {
namespace {

// robots/<arm>.urdf: in the current folder (the repository root), else beside
// the executable or above it (build/varm, bin/ with share/varm/robots), else
// the source tree this varm was built from; the first that exists, or the
// current folder's path (whose error names it) when none does.
std::string default_robot_urdf(const std::string& arm) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path("robots") / (arm + ".urdf");
  std::error_code ec;
  std::vector<fs::path> candidates = {file};
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path dir = exe.parent_path(); !dir.empty(); dir = dir.parent_path()) {
      candidates.push_back(dir / file);
      candidates.push_back(dir / "share" / "varm" / file);
      if (dir == dir.root_path()) break;
    }
#ifdef VARM_ROBOTS_DIR
  candidates.push_back(fs::path(VARM_ROBOTS_DIR) / (arm + ".urdf"));
#endif
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.string();
  return file.string();
}

// Folders that do not exist yet, deepest first (removed again on failure).
std::vector<std::filesystem::path> missing_folders(const std::string& dir) {
  namespace fs = std::filesystem;
  std::vector<fs::path> made;
  std::error_code ec;
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec); p = p.parent_path())
    made.push_back(p);
  return made;
}

void make_folder(const std::string& dir, const std::string& field) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!ec) return;
  if (ec == std::errc::no_space_on_device || ec == std::errc::read_only_file_system ||
      ec == std::errc::permission_denied)
    throw io::OutputError(dir + ": could not be made: " + ec.message());
  throw InputError(field, "a folder to write into", "\"" + dir + "\": " + ec.message());
}

// --moveit DIR: the MotionBenchMaker-layout suite of the Panda.
int write_moveit_suite(const std::string& dir, const std::vector<std::string>& family_names, int count, unsigned seed,
                       const std::string& urdf_option) {
  namespace fs = std::filesystem;
  std::vector<MoveitFamily> families;
  std::string family_list;
  for (const std::string& f : family_names) {
    families.push_back(parse_moveit_family(f, "--families"));
    family_list += (family_list.empty() ? "" : ",") + f;
  }
  if (families.empty()) families = all_moveit_families();
  const std::string urdf = urdf_option.empty() ? default_robot_urdf("panda") : urdf_option;
  std::error_code ec;
  const fs::path srdf = fs::path(urdf).parent_path() / "panda.srdf";
  const MoveitBenchRobot robot =
      io::load_moveit_bench_robot(urdf, fs::is_regular_file(srdf, ec) ? srdf.string() : std::string(), "--urdf");
  const std::string command = "varm bench-scenes --moveit DIR" +
                              (family_list.empty() ? std::string() : " --families " + family_list) + " --count " +
                              std::to_string(count) + " --seed " + std::to_string(seed);
  std::vector<io::MoveitSuiteStats> per_family;
  const std::vector<io::MoveitSuiteFile> files = io::moveit_suite(robot, families, count, seed, command, &per_family);
  std::vector<fs::path> made = missing_folders(dir);
  try {
    make_folder(dir, "--moveit");
    for (MoveitFamily f : families) {
      const std::string sub = (fs::path(dir) / to_string(f)).string();
      if (!fs::exists(sub, ec)) made.insert(made.begin(), fs::absolute(sub, ec).lexically_normal());
      make_folder(sub, "--moveit");
    }
    io::OutputSet outputs;
    for (const io::MoveitSuiteFile& file : files)
      outputs.write(outputs.add("--moveit", (fs::path(dir) / file.path).string()), file.text);
    outputs.commit();
  } catch (...) {
    for (const fs::path& p : made) fs::remove(p, ec);  // only when empty: made by us, deepest first
    throw;
  }
  // Per family and in all: problems, straight lines in collision, starts at a grasp, rejected candidates.
  auto line = [](const std::string& what, const io::MoveitSuiteStats& s) {
    const MoveitRejections& r = s.rejected;
    std::cerr << "  " << what << ": " << s.problems << " problems, straight line collides in " << s.nontrivial
              << ", start at a grasp in " << s.start_grasps << "; rejected " << r.total() << " candidates (scene "
              << r.scene << ", goal IK " << r.goal_ik << ", goal clearance " << r.goal_clear << ", start IK "
              << r.start_ik << ", start clearance " << r.start_clear << ", trivial " << r.trivial << ")\n";
  };
  io::MoveitSuiteStats total;
  for (const io::MoveitSuiteStats& s : per_family) {
    total.problems += s.problems;
    total.nontrivial += s.nontrivial;
    total.start_grasps += s.start_grasps;
    total.rejected.scene += s.rejected.scene;
    total.rejected.goal_ik += s.rejected.goal_ik;
    total.rejected.goal_clear += s.rejected.goal_clear;
    total.rejected.start_ik += s.rejected.start_ik;
    total.rejected.start_clear += s.rejected.start_clear;
    total.rejected.trivial += s.rejected.trivial;
  }
  std::cerr << "varm bench-scenes: " << total.problems << " MoveIt problems in " << dir << " (" << families.size()
            << " families x " << count << ")\n";
  for (const io::MoveitSuiteStats& s : per_family) line(to_string(s.family), s);
  line("all", total);
  return 0;
}

// --moving: the dynamic suite of one arm, <arm>-moving-NN.yaml.
int write_moving_suite(const std::string& dir, const std::string& arm_name, const std::string& urdf_option,
                       int count, unsigned seed, const MovingSceneOptions& options, const std::string& speeds) {
  namespace fs = std::filesystem;
  validate(options);
  const io::BenchArmSpec& spec = io::bench_arm_spec(arm_name, "--arm");
  const std::string urdf = urdf_option.empty() ? default_robot_urdf(spec.name) : urdf_option;
  const io::BenchArm arm = io::load_bench_arm(spec, urdf, "--urdf");
  std::error_code ec;
  const std::string ref = fs::absolute(urdf, ec)
                              .lexically_normal()
                              .lexically_relative(fs::absolute(dir, ec).lexically_normal())
                              .generic_string();
  const std::string command = "varm bench-scenes " + dir + " --moving --arm " + spec.name +
                              (urdf_option.empty() ? "" : " --urdf " + urdf_option) + " --count " +
                              std::to_string(count) + " --obstacles " + std::to_string(options.obstacles) +
                              " --speeds " + speeds + " --seed " + std::to_string(seed);
  std::vector<fs::path> made = missing_folders(dir);
  int on_course = 0, moving = 0;
  try {
    make_folder(dir, "DIR");
    io::OutputSet outputs;
    for (int i = 0; i < count; ++i) {
      const MovingScene3d s = generate_moving_scene_3d(arm.arms, arm.model, arm.arm, i, seed, options);
      for (size_t k = 0; k < s.obstacles.size(); ++k) {
        moving += s.motions[k].moves();
        on_course += s.on_course[k];
      }
      const size_t at = outputs.add("DIR", (fs::path(dir) / (s.name + ".yaml")).string());
      outputs.write(at, io::moving_scene_3d_yaml(s, spec, arm.arms, ref, seed, command));
    }
    outputs.commit();
  } catch (...) {
    for (const fs::path& p : made) fs::remove(p, ec);  // only when empty: made by us, deepest first
    throw;
  }
  std::cerr << "varm bench-scenes: " << count << " moving scenes in " << dir << " (" << moving
            << " moving obstacles, " << on_course << " on a collision course with the straight line)\n";
  return 0;
}

}  // namespace

Command add_bench_scenes_command(CLI::App& app) {
  struct Args {
    std::string dir;
    int per_family = 10;
    unsigned seed = 1;
    std::vector<std::string> families = {"random", "wall", "passage", "channel"};
    std::string arm, urdf;
    std::string moveit;
    int count = 10;
    bool moving = false;
    int obstacles = 3;
    std::vector<double> speeds = {0.1, 1.0};
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench-scenes", "Writes seeded benchmark scenes (scenario files) into a folder");
  cmd->add_option("DIR", args->dir,
                  "Folder to write <family>-<NN>.yaml (with --arm: <arm>-<family>-<NN>.yaml) into (created if "
                  "missing)");
  cmd->add_option("--per-family", args->per_family, "Scenes per family")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the generator")->capture_default_str();
  CLI::Option* families_option =
      cmd->add_option("--families", args->families,
                      "Families: random, wall, passage, channel; with --arm: tabletop, bookshelf, cage, box, "
                      "window (the default then: all five)")
          ->delimiter(',')
          ->capture_default_str();
  cmd->add_option("--arm", args->arm, "3D scenes for this arm of robots/: panda or ur5");
  cmd->add_option("--urdf", args->urdf, "The arm's URDF file (default robots/<arm>.urdf of the current folder, else of varm's own "
                  "repository or installation)");
  cmd->add_option("--moveit", args->moveit,
                  "Panda problems as MoveIt files instead: DIR/<family>/sceneNNNN.yaml (moveit_msgs/PlanningScene) "
                  "and requestNNNN.yaml (moveit_msgs/MotionPlanRequest), families table_pick, table_under_pick, box, "
                  "bookshelf_small, bookshelf_tall, bookshelf_thin, cage");
  CLI::Option* count_option =
      cmd->add_option("--count", args->count, "With --moveit: problems per family; with --moving: scenes")
          ->check(CLI::Range(1, 1000))
          ->capture_default_str();
  cmd->add_flag("--moving", args->moving,
                "Dynamic scenes for --arm: <arm>-moving-NN.yaml, spheres and boxes crossing the workspace, some on "
                "a collision course with the straight joint-space motion (varm bench-react runs them)");
  CLI::Option* obstacles_option =
      cmd->add_option("--obstacles", args->obstacles, "With --moving: moving obstacles per scene (1-20)")
          ->capture_default_str();
  CLI::Option* speeds_option =
      cmd->add_option("--speeds", args->speeds, "With --moving: the obstacles' lowest and highest speed, m/s")
          ->delimiter(',')
          ->expected(2)
          ->capture_default_str();
  CLI::Option* per_family_option = cmd->get_option("--per-family");
  return {cmd, [args, families_option, count_option, per_family_option, obstacles_option, speeds_option] {
            if (!args->moving && (obstacles_option->count() > 0 || speeds_option->count() > 0))
              throw InputError(obstacles_option->count() > 0 ? "--obstacles" : "--speeds", "--moving with it",
                               "no --moving");
            if (args->moving) {
              if (!args->moveit.empty()) throw InputError("--moving", "no --moveit with --moving", "--moveit");
              if (args->dir.empty()) throw InputError("DIR", "a folder to write into", "nothing");
              if (args->arm.empty()) throw InputError("--arm", "an arm (panda or ur5) with --moving", "no --arm");
              if (families_option->count() > 0 || per_family_option->count() > 0)
                throw InputError(families_option->count() > 0 ? "--families" : "--per-family",
                                 "--count with --moving (one family)", "it");
              MovingSceneOptions options;
              options.obstacles = args->obstacles;
              options.min_speed = args->speeds[0];
              options.max_speed = args->speeds[1];
              const std::string speeds = format_number(args->speeds[0]) + "," + format_number(args->speeds[1]);
              return write_moving_suite(args->dir, args->arm, args->urdf, args->count, args->seed, options, speeds);
            }
            if (!args->moveit.empty()) {
              if (!args->dir.empty()) throw InputError("DIR", "no DIR with --moveit DIR", "\"" + args->dir + "\"");
              if (!args->arm.empty()) throw InputError("--arm", "no --arm with --moveit (the Panda)", args->arm);
              if (per_family_option->count() > 0)
                throw InputError("--per-family", "--count with --moveit", "--per-family");
              std::vector<std::string> families;
              if (families_option->count() > 0) families = args->families;
              return write_moveit_suite(args->moveit, families, args->count, args->seed, args->urdf);
            }
            if (count_option->count() > 0) throw InputError("--count", "--moveit or --moving with it", "neither");
            if (args->dir.empty()) throw InputError("DIR", "a folder to write into (or --moveit DIR)", "nothing");
            const bool spatial = !args->arm.empty();
            if (!spatial && !args->urdf.empty()) throw InputError("--urdf", "--arm with it", "no --arm");
            std::vector<SceneFamily> families;
            std::vector<SceneFamily3d> families_3d;
            std::string family_list;
            if (spatial && families_option->count() == 0) {
              args->families.clear();
              for (SceneFamily3d f : all_scene_families_3d()) args->families.push_back(to_string(f));
            }
            for (const std::string& f : args->families) {
              family_list += (family_list.empty() ? "" : ",") + f;
              if (spatial) {
                families_3d.push_back(parse_scene_family_3d(f, "--families"));
              } else {
                if (is_scene_family_3d(f))
                  throw InputError("--arm", "an arm (panda or ur5) for the 3D family \"" + f + "\"", "no --arm");
                families.push_back(parse_scene_family(f, "--families"));
              }
            }
            // The arm is read before anything is made.
            const io::BenchArmSpec* spec_3d = spatial ? &io::bench_arm_spec(args->arm, "--arm") : nullptr;
            const std::string urdf =
                !spatial ? "" : args->urdf.empty() ? default_robot_urdf(spec_3d->name) : args->urdf;
            std::unique_ptr<io::BenchArm> arm_3d;
            if (spatial) arm_3d = std::make_unique<io::BenchArm>(io::load_bench_arm(*spec_3d, urdf, "--urdf"));
            // Folders that do not exist yet are made, and removed again when the
            // scenes cannot all be written: a failure leaves nothing behind.
            namespace fs = std::filesystem;
            std::vector<fs::path> made;
            std::error_code ec;
            for (fs::path p = fs::absolute(args->dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec);
                 p = p.parent_path())
              made.push_back(p);
            fs::create_directories(args->dir, ec);
            if (ec) {
              if (ec == std::errc::no_space_on_device || ec == std::errc::read_only_file_system ||
                  ec == std::errc::permission_denied)
                throw io::OutputError(args->dir + ": could not be made: " + ec.message());
              throw InputError("DIR", "a folder to write into", "\"" + args->dir + "\": " + ec.message());
            }
            int written = 0;
            try {
              io::OutputSet outputs;
              std::vector<std::pair<size_t, BenchScene>> scenes;
              for (SceneFamily f : families)
                for (int i = 0; i < args->per_family; ++i) {
                  BenchScene s = generate_bench_scene(f, i, args->seed);
                  const size_t at = outputs.add("DIR", (fs::path(args->dir) / (s.name + ".yaml")).string());
                  scenes.emplace_back(at, std::move(s));
                }
              for (const auto& [at, s] : scenes) outputs.write(at, io::bench_scene_yaml(s, args->seed));
              if (spatial) {
                const io::BenchArmSpec& spec = *spec_3d;
                const io::BenchArm& arm = *arm_3d;
                // arm.urdf as written: the URDF relative to DIR.
                const std::string ref = fs::absolute(urdf, ec)
                                            .lexically_normal()
                                            .lexically_relative(fs::absolute(args->dir, ec).lexically_normal())
                                            .generic_string();
                const std::string command = "varm bench-scenes " + args->dir + " --arm " + spec.name +
                                            (args->urdf.empty() ? "" : " --urdf " + args->urdf) + " --families " +
                                            family_list + " --per-family " + std::to_string(args->per_family) +
                                            " --seed " + std::to_string(args->seed);
                for (SceneFamily3d f : families_3d)
                  for (int i = 0; i < args->per_family; ++i) {
                    const BenchScene3d s =
                        generate_bench_scene_3d(arm.arms, arm.model, arm.arm, f, i, args->seed);
                    const size_t at = outputs.add("DIR", (fs::path(args->dir) / (s.name + ".yaml")).string());
                    outputs.write(at, io::bench_scene_3d_yaml(s, spec, arm.arms, ref, args->seed, command));
                    ++written;
                  }
              }
              outputs.commit();
              written += static_cast<int>(scenes.size());
            } catch (...) {
              for (const fs::path& p : made) fs::remove(p, ec);  // only when empty: made by us, in this order
              throw;
            }
            std::cerr << "varm bench-scenes: " << written << " scenes in " << args->dir << "\n";
            return 0;
          }};
}

}  // namespace varm::cli
