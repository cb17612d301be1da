// varm bench-scenes DIR: writes seeded benchmark scenes as scenario files.

#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>
#include <vector>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/planning/bench_scenes.hpp"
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
              outputs.commit();
              written = static_cast<int>(scenes.size());
            } catch (...) {
              for (const fs::path& p : made) fs::remove(p, ec);  // only when empty: made by us, in this order
              throw;
            }
            std::cerr << "varm bench-scenes: " << written << " scenes in " << args->dir << "\n";
            return 0;
          }};
}

}  // namespace varm::cli
