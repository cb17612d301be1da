#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/obstacles_io.hpp"
#include "varm/io/output.hpp"
#include "varm/io/plan_output.hpp"
#include "varm/io/planner_io.hpp"
#include "varm/io/scenario.hpp"

namespace varm::cli {

Command add_plan_command(CLI::App& app) {
  struct Args {
    std::string scenario;
    OutputPaths out;
    bool areas = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Obstacle-avoidance planner with virtual arms (Steps 1-5) from start to goal");
  cmd->add_option("SCENARIO", args->scenario, "Scenario file (YAML or JSON)")->required();
  add_output_options(cmd, args->out, true);
  cmd->add_flag("--areas", args->areas, "Draw the searched areas in the SVG");
  return {cmd, [args] {
            const io::Scenario s = io::load_scenario(args->scenario);
            const Obstacles obstacles = io::read_obstacles(s.obstacles);
            const PlannerOptions options = io::read_planner_options(s.planner);
            const PlanResult r = plan(s.arms, obstacles, s.start, s.goal, options);
            // Everything is rendered before any file is written.
            const std::string json = io::plan_json(s, obstacles, options, r);
            std::vector<std::pair<std::string, std::string>> files;
            if (!args->out.csv.empty()) files.emplace_back(args->out.csv, io::plan_csv(s, obstacles, options, r));
            if (!args->out.svg.empty())
              files.emplace_back(args->out.svg, io::plan_svg(s, obstacles, options, r, args->areas));
            if (!args->out.html.empty()) files.emplace_back(args->out.html, io::plan_html(s, obstacles, options, r));
            if (!args->out.json.empty()) files.emplace_back(args->out.json, json);
            // Whole files or none: on a failure, remove the ones already written.
            std::vector<std::string> written;
            try {
              for (const auto& [path, text] : files) {
                io::write_file_atomically(path, text);
                written.push_back(path);
              }
            } catch (...) {
              for (const auto& path : written) std::remove(path.c_str());
              throw;
            }
            if (args->out.json.empty()) std::cout << json;
            std::cerr << "varm plan: " << s.name << ": " << to_string(r.status) << ", " << r.steps
                      << " steps, end error " << r.end_error * 1000 << " mm, min clearance "
                      << (std::isfinite(r.min_clearance) ? std::to_string(r.min_clearance * 1000) + " mm" : "none")
                      << ", " << r.time_ms << " ms\n";
            return r.reached ? 0 : 1;
          }};
}

}  // namespace varm::cli
