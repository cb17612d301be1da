// The varm command line: parses, calls the library, maps outcomes to exit codes
// (0 success, 1 ran but did not succeed, 2 invalid input or usage, 3 an output
// could not be written).

#include <exception>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/write/output.hpp"

int main(int argc, char** argv) {
  CLI::App app{"varm: trajectories for redundant manipulators with virtual arms"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "varm 0.1.0");
  std::vector<varm::cli::Command> commands = {
      varm::cli::add_solve_command(app),
      varm::cli::add_ik_command(app),
      varm::cli::add_plan_command(app),
      varm::cli::add_simulate_command(app),
      varm::cli::add_react_command(app),
      varm::cli::add_bench_plan_command(app),
      varm::cli::add_bench_react_command(app),
      varm::cli::add_bench_scenes_command(app),
      varm::cli::add_srdf_command(app),
  };
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (const auto& c : commands)
      if (c.app->parsed()) {
        const int code = c.run();
        varm::cli::flush_stdout();  // a guard: every command flushes what it wrote
        return code;
      }
  } catch (const varm::InputError& e) {
    std::cerr << "varm: error: " << e.what() << "\n";
    return 2;
  } catch (const varm::io::OutputError& e) {
    std::cerr << "varm: error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "varm: error: " << e.what() << "\n";
    return 1;
  }
  return 2;
}
