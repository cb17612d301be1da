// varm bench-scenes DIR: writes seeded benchmark scenes as scenario files.

#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/bench_scenes.hpp"
#include "varm/io/bench_scenes_io.hpp"
#include "varm/io/output.hpp"

namespace varm::cli {

Command add_bench_scenes_command(CLI::App& app) {
  struct Args {
    std::string dir;
    int per_family = 10;
    unsigned seed = 1;
    std::vector<std::string> families = {"random", "wall", "passage", "channel"};
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench-scenes", "Writes seeded benchmark scenes (scenario files) into a folder");
  cmd->add_option("DIR", args->dir, "Folder to write <family>-<NN>.yaml into (created if missing)")->required();
  cmd->add_option("--per-family", args->per_family, "Scenes per family")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the generator")->capture_default_str();
  cmd->add_option("--families", args->families, "Families: random, wall, passage, channel")
      ->delimiter(',')
      ->capture_default_str();
  return {cmd, [args] {
            std::vector<SceneFamily> families;
            for (const std::string& f : args->families) families.push_back(parse_scene_family(f, "--families"));
            std::error_code ec;
            std::filesystem::create_directories(args->dir, ec);
            int written = 0;
            for (SceneFamily f : families)
              for (int i = 0; i < args->per_family; ++i) {
                const BenchScene s = generate_bench_scene(f, i, args->seed);
                io::write_file_atomically((std::filesystem::path(args->dir) / (s.name + ".yaml")).string(),
                                          io::bench_scene_yaml(s, args->seed));
                ++written;
              }
            std::cerr << "varm bench-scenes: " << written << " scenes in " << args->dir << "\n";
            return 0;
          }};
}

}  // namespace varm::cli
