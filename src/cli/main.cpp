// The varm command line: parses, calls the library, maps outcomes to exit codes
// (0 success, 1 ran but did not succeed, 2 invalid input or usage).

#include <exception>
#include <iostream>
#include <string>

#include <CLI/CLI.hpp>

#include "varm/error.hpp"
#include "varm/io/solve_request.hpp"
#include "varm/io/yaml_fields.hpp"

namespace {

constexpr int kExitInvalid = 2;

int run_solve_command(const std::string& request_path) {
  const varm::io::SolveRequest request =
      varm::io::read_solve_request(varm::io::load_document(request_path));
  std::cout << varm::io::run_solve(request);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"varm: trajectories for redundant manipulators with virtual arms"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "varm 0.1.0");

  std::string request_path;
  CLI::App* solve = app.add_subcommand("solve", "One step of the virtual-arm inverse kinematics");
  solve->add_option("REQUEST", request_path, "Request file (YAML or JSON), or - for stdin")
      ->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitInvalid;
  }

  try {
    if (solve->parsed()) return run_solve_command(request_path);
  } catch (const varm::InputError& e) {
    std::cerr << "varm: error: " << e.what() << "\n";
    return kExitInvalid;
  } catch (const std::exception& e) {
    std::cerr << "varm: error: " << e.what() << "\n";
    return 1;
  }
  return kExitInvalid;
}
