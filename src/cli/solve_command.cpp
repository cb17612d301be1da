#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/solve_request.hpp"

namespace varm::cli {

Command add_solve_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "solve", "One step of the virtual-arm inverse kinematics (eq. 11-14); prints JSON");
  cmd->add_option("REQUEST", *path, "Request file (YAML or JSON), or - for standard input")
      ->required();
  return {cmd, [path] {
            const io::SolveRequest request = io::read_solve_request(io::load_document(*path));
            std::cout << io::run_solve(request);
            return 0;
          }};
}

void add_output_options(CLI::App* app, OutputPaths& paths, bool html) {
  app->add_option("--json", paths.json, "Write the JSON result here");
  app->add_option("--csv", paths.csv, "Write the CSV trajectory here");
  app->add_option("--svg", paths.svg, "Write an SVG picture here");
  if (html) app->add_option("--html", paths.html, "Write a self-contained HTML animation here");
}

}  // namespace varm::cli
