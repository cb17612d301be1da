#pragma once
// Each subcommand registers its options on the app and returns the action to
// run when it was chosen. Actions return the exit code (0 success, 1 ran but
// did not succeed); invalid input is thrown as varm::InputError (exit 2), an
// output that could not be written as varm::io::OutputError (exit 3).

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace varm::cli {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

/// Flushes std::cout (and C's stdout); throws io::OutputError (exit 3) when
/// standard output could not be written (a full disk, /dev/full, a closed pipe).
/// Every command's output to standard output ends here (main.cpp calls it again
/// after every command, as a guard).
void flush_stdout();

/// The check of a time limit in seconds: a finite number > 0 ("expected a
/// positive finite number of seconds, found 0"; CLI::PositiveNumber's message
/// printed the largest double in 309 digits).
CLI::Validator positive_seconds();

/// Output files shared by plan and simulate; empty means not written, "-"
/// standard output.
struct OutputPaths {
  std::string json, csv, svg, html;
};
/// Adds --json, --csv, --svg (and --html when `html`) to `app`.
void add_output_options(CLI::App* app, OutputPaths& paths, bool html);

/// The scenario files of a bench command's SCENES: files as given, folders
/// expanded to their *.yaml, *.yml and *.json in name order. Throws
/// InputError naming SCENES (a folder without any, a path that is neither).
std::vector<std::filesystem::path> scenario_files(const std::vector<std::string>& args);
/// A bench scene's family: the file name without its trailing "-NN"
/// ("wall-03.yaml" -> "wall", "panda-bookshelf-02.yaml" -> "panda-bookshelf").
std::string scene_family(const std::filesystem::path& file);

Command add_solve_command(CLI::App& app);
Command add_ik_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_react_command(CLI::App& app);
Command add_bench_plan_command(CLI::App& app);
Command add_bench_react_command(CLI::App& app);
Command add_bench_scenes_command(CLI::App& app);
Command add_srdf_command(CLI::App& app);

}  // namespace varm::cli
