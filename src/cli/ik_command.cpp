#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/run/ik_request.hpp"

namespace varm::cli {

Command add_ik_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "ik", "Inverse kinematics to a target position (and orientation) within the joint limits; prints JSON lines");
  cmd->add_option("REQUEST", *path, "Request file (YAML or JSON), or - for standard input")->required();
  cmd->footer("One JSON line per target, in order. Exit codes: 0 every target solved, 1 some target not solved, "
              "2 invalid input or usage, 3 standard output could not be written.");
  return {cmd, [path] {
            const io::IkRequest request = io::read_ik_request(io::load_document(*path), *path);
            for (const std::string& w : request.warnings) std::cerr << "varm: warning: " << w << "\n";
            bool all_solved = false;
            std::cout << io::run_ik(request, &all_solved);
            flush_stdout();
            return all_solved ? 0 : 1;
          }};
}

}  // namespace varm::cli
