#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/run/simulate_run.hpp"

namespace varm::cli {

Command add_simulate_command(CLI::App& app) {
  auto path = std::make_shared<std::string>();
  auto out = std::make_shared<OutputPaths>();
  CLI::App* cmd = app.add_subcommand(
      "simulate",
      "PD-controlled dynamic simulation through the virtual arms (eq. 17, Fig. 4); exit 0 when the goal is reached");
  cmd->add_option("SCENARIO", *path, "Scenario file (YAML or JSON), or - for standard input")->required();
  add_output_options(cmd, *out, true);
  return {cmd, [path, out] {
            // As plan: paths checked first, the JSON on standard output without --json.
            io::OutputSet outputs({*path});
            const size_t csv = outputs.add("--csv", out->csv);
            const size_t svg = outputs.add("--svg", out->svg);
            const size_t html = outputs.add("--html", out->html);
            const size_t json =
                outputs.add("--json", out->json.empty() && !outputs.any_stdout() ? std::string("-") : out->json);
            const io::Scenario scenario = io::load_scenario(*path);
            io::print_warnings(scenario, std::cerr);
            if (html != io::OutputSet::none && !scenario.spatial())
              throw InputError("--html", "a spatial arm (the 3D viewer; a planar simulation has --svg)",
                               "a planar arm");
            const io::SimulateRun run = io::run_simulate(scenario);
            for (const std::string& w : run.warnings) std::cerr << "varm: warning: " << w << "\n";
            outputs.write(json, [&](std::ostream& o) { io::write_simulate_run_json(o, scenario, run); });
            outputs.write(csv, [&](std::ostream& o) { o << io::simulate_run_csv(run); });
            outputs.write(svg, [&](std::ostream& o) { o << io::simulate_run_svg(scenario, run); });
            if (html != io::OutputSet::none)
              outputs.write(html, [&](std::ostream& o) { o << io::simulate_run_html(scenario, run); });
            outputs.commit();
            std::cerr << "varm simulate: " << scenario.name << ": " << run.summary << "\n";
            return run.reached() ? 0 : 1;
          }};
}

}  // namespace varm::cli
