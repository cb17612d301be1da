#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/run/react_run.hpp"
#include "varm/io/write/output.hpp"

namespace varm::cli {

Command add_react_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto json_path = std::make_shared<std::string>();
  auto csv_path = std::make_shared<std::string>();
  auto html_path = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "react",
      "The reactive controller (Steps 1-5 with velocity dampers, docs/REACTIVE.md) in closed loop on the arm's "
      "dynamics among moving obstacles; exit 0 when the goal is reached with no contact");
  cmd->add_option("SCENARIO", *path, "Scenario file (YAML or JSON), or - for standard input")->required();
  cmd->add_option("--json", *json_path,
                  "Write the JSON result here (- for standard output, where it goes without --json unless another "
                  "output is -)");
  cmd->add_option("--csv", *csv_path, "Write the CSV trajectory here (- for standard output)");
  cmd->add_option("--html", *html_path, "Write the 3D viewer here (spatial arms; - for standard output)");
  cmd->footer("Outputs are written all or none, and never over the input file; at most one is - (standard output). "
              "Exit codes: 0 goal reached with no contact, 1 not reached, 2 invalid input or usage, 3 an output "
              "could not be written.");
  return {cmd, [path, json_path, csv_path, html_path] {
            io::OutputSet outputs({*path});
            const size_t csv = outputs.add("--csv", *csv_path);
            const size_t html = outputs.add("--html", *html_path);
            const size_t json =
                outputs.add("--json", json_path->empty() && !outputs.any_stdout() ? std::string("-") : *json_path);
            const io::Scenario scenario = io::load_scenario(*path);
            io::print_warnings(scenario, std::cerr);
            if (html != io::OutputSet::none && !scenario.spatial())
              throw InputError("--html", "a spatial arm (the 3D viewer)", "a planar arm");
            const io::ReactRun run = io::run_react(scenario);
            for (const std::string& w : run.warnings) std::cerr << "varm: warning: " << w << "\n";
            outputs.write(json, [&](std::ostream& o) { o << io::react_run_json(scenario, run); });
            outputs.write(csv, [&](std::ostream& o) { o << io::react_run_csv(run); });
            if (html != io::OutputSet::none)
              outputs.write(html, [&](std::ostream& o) { o << io::react_run_html(scenario, run); });
            outputs.commit();
            std::cerr << "varm react: " << scenario.name << ": " << run.summary << "\n";
            return run.reached() ? 0 : 1;
          }};
}

}  // namespace varm::cli
