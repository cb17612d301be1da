#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/run/plan_run.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/write/trajectory_output.hpp"

namespace varm::cli {

Command add_plan_command(CLI::App& app) {
  struct Args {
    std::string scenario;
    OutputPaths out;
    std::string trajectory;
    bool areas = false;
    io::PlanRunOptions run;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Obstacle-avoidance planner with virtual arms (Steps 1-5) from start to goal");
  cmd->add_option("SCENARIO", args->scenario, "Scenario file (YAML or JSON), or - for standard input")->required();
  add_output_options(cmd, args->out, true);
  cmd->add_option("--trajectory", args->trajectory,
                  "Time the path within the joint limits (limits:, trajectory:) when it reaches its goal: "
                  "OUT.csv or OUT.json, samples t, q, qd, qdd at trajectory.rate Hz");
  cmd->add_flag("--areas", args->areas, "Draw the searched areas in the SVG");
  cmd->add_option("--planner", args->run.planner,
                  "local: the virtual-arm planner; global: the global planner alone toward IK goal configurations; "
                  "hybrid: local, then global on a deadlock; null_space: the Maciejewski-Klein baseline")
      ->capture_default_str();
  cmd->add_option("--global-planner", args->run.global_planner, "Global planner: varm_rrt_connect (varm's), or OMPL's rrt_connect, prm, kpiece1, bitrrt, rrt")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->run.time_limit,
                  "Time limit of the whole run (every planner, final check included), s; beyond 1e9: none")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--seed", args->run.seed, "Seed of the goal configurations and OMPL")->capture_default_str();
  return {cmd, [args] {
            // The options first, then the output paths, before the scenario is read
            // (run_plan checks the options again, for callers other than the CLI).
            args->run.trajectory = !args->trajectory.empty();
            const std::string format = io::trajectory_format(args->trajectory);
            if (args->run.trajectory && format.empty())
              throw InputError("--trajectory", "a file name ending in .csv or .json", "\"" + args->trajectory + "\"");
            io::check_plan_run_options(args->run);
            // Plan's JSON goes to standard output unless --json names a file or another output takes it.
            io::OutputSet outputs({args->scenario});
            const size_t csv = outputs.add("--csv", args->out.csv);
            const size_t svg = outputs.add("--svg", args->out.svg);
            const size_t html = outputs.add("--html", args->out.html);
            const size_t trajectory = outputs.add("--trajectory", args->trajectory);
            const size_t json = outputs.add(
                "--json", args->out.json.empty() && !outputs.any_stdout() ? std::string("-") : args->out.json);
            const io::Scenario s = io::load_scenario(args->scenario);
            io::print_warnings(s, std::cerr);
            if (s.spatial() && !args->out.svg.empty()) {
              io::read_plan_run_planner(s, args->run);  // its errors come first, as in run_plan
              throw InputError("--svg", "a planar arm (a spatial plan is drawn with --html)", "a spatial arm");
            }
            const io::PlanRun run = io::run_plan(s, args->run);
            for (const std::string& w : run.warnings) std::cerr << "varm: warning: " << w << "\n";
            // Streamed into temporaries, then all renamed at once (or none).
            outputs.write(json, [&](std::ostream& o) { io::write_plan_run_json(o, s, run); });
            outputs.write(csv, [&](std::ostream& o) { io::write_plan_run_csv(o, s, run); });
            outputs.write(svg, [&](std::ostream& o) { o << io::plan_run_svg(s, run, args->areas); });
            outputs.write(html, [&](std::ostream& o) { o << io::plan_run_html(s, run); });
            // A plan that did not reach its goal (or a timing too long) has no trajectory file.
            if (run.timed())
              outputs.write(trajectory, [&](std::ostream& o) { io::write_plan_run_trajectory(o, run, format); });
            else
              outputs.skip(trajectory);
            outputs.commit();
            std::cerr << "varm plan: " << s.name << ": " << run.summary << "\n";
            return run.reached() && (!args->run.trajectory || run.timed()) ? 0 : 1;
          }};
}

}  // namespace varm::cli
