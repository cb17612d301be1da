#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/plan_run.hpp"
#include "varm/io/solve_request.hpp"

namespace varm::cli {

Command add_solve_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "One step of the virtual-arm inverse kinematics (eq. 11-14); prints JSON");
  cmd->add_option("REQUEST", *path, "Request file (YAML or JSON), or - for standard input")
      ->required();
  return {cmd, [path] {
            const io::SolveRequest request = io::read_solve_request(io::load_document(*path), *path);
            std::cout << io::run_solve(request);
            return 0;
          }};
}

void add_output_options(CLI::App* app, OutputPaths& paths, bool html) {
  app->add_option("--json", paths.json,
                  "Write the JSON result here (- for standard output, where it goes without --json unless "
                  "another output is -)");
  app->add_option("--csv", paths.csv, "Write the CSV trajectory here (- for standard output)");
  app->add_option("--svg", paths.svg, "Write an SVG picture here (- for standard output)");
  if (html) app->add_option("--html", paths.html, "Write a self-contained HTML animation here (- for standard output)");
  app->footer("Outputs are written all or none, and never over the input file; at most one is - (standard output). "
              "Exit codes: 0 success, 1 ran without success, 2 invalid input or usage, 3 an output could not be "
              "written.");
}

void check_choice(const std::string& option, const std::string& found, const std::vector<std::string>& valid) {
  io::check_choice(option, found, valid);
}

}  // namespace varm::cli
