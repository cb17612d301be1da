#pragma once
// Each subcommand registers its options on the app and returns the action to
// run when it was chosen. Actions return the exit code (0 success, 1 ran but
// did not succeed); invalid input is thrown as varm::InputError (exit 2).

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace varm::cli {

struct Command {
  CLI::App* app;
  std::function<int()> run;
};

/// Output files shared by plan and simulate; empty means not written.
struct OutputPaths {
  std::string json, csv, svg, html;
};
/// Adds --json, --csv, --svg (and --html when `html`) to `app`.
void add_output_options(CLI::App* app, OutputPaths& paths, bool html);

Command add_solve_command(CLI::App& app);
Command add_plan_command(CLI::App& app);
Command add_simulate_command(CLI::App& app);
Command add_bench_plan_command(CLI::App& app);
Command add_bench_scenes_command(CLI::App& app);

}  // namespace varm::cli
