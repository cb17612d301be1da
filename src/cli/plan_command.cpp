#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/scenario_checks.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/io/hybrid_output.hpp"
#include "varm/io/obstacles_io.hpp"
#include "varm/io/output.hpp"
#include "varm/io/plan_output.hpp"
#include "varm/io/planner_io.hpp"
#include "varm/io/scenario.hpp"
#include "varm/io/spatial_scene.hpp"
#include "varm/planning/null_space_planner.hpp"

namespace varm::cli {

Command add_plan_command(CLI::App& app) {
  struct Args {
    std::string scenario;
    OutputPaths out;
    bool areas = false;
    std::string planner = "hybrid";
    std::string global = "rrt_connect";
    double time_limit = 5.0;
    unsigned seed = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "plan", "Obstacle-avoidance planner with virtual arms (Steps 1-5) from start to goal");
  cmd->add_option("SCENARIO", args->scenario, "Scenario file (YAML or JSON), or - for standard input")->required();
  add_output_options(cmd, args->out, true);
  cmd->add_flag("--areas", args->areas, "Draw the searched areas in the SVG");
  cmd->add_option("--planner", args->planner,
                  "local: the virtual-arm planner; global: OMPL alone toward IK goal configurations; "
                  "hybrid: local, then global on a deadlock; null_space: the Maciejewski-Klein baseline")
      ->capture_default_str();
  cmd->add_option("--global-planner", args->global, "OMPL planner: rrt_connect, prm, kpiece1, bitrrt, rrt")
      ->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit,
                  "Time limit of the whole run (every planner, final check included), s; beyond 1e9: none")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "Seed of the goal configurations and OMPL")->capture_default_str();
  return {cmd, [args] {
            check_choice("--planner", args->planner, kPlanners);
            check_choice("--global-planner", args->global, kGlobalAlgorithms);
            // The output paths are checked before the run; plan's JSON goes to
            // standard output unless --json names a file or another output takes it.
            io::OutputSet outputs({args->scenario});
            const size_t csv = outputs.add("--csv", args->out.csv);
            const size_t svg = outputs.add("--svg", args->out.svg);
            const size_t html = outputs.add("--html", args->out.html);
            const size_t json = outputs.add(
                "--json", args->out.json.empty() && !outputs.any_stdout() ? std::string("-") : args->out.json);
            const io::Scenario s = io::load_scenario(args->scenario);
            io::print_warnings(s, std::cerr);
            PlannerOptions options = io::read_planner_options(s.planner);
            options.time_limit = std::min(options.time_limit, args->time_limit);
            // A planar arm among planar obstacles, or a spatial one (URDF) among 3D shapes.
            Obstacles obstacles;
            std::optional<io::SpatialScene> scene;
            if (s.spatial()) {
              for (const char* key : {"link_radius", "self_collision"})
                if (s.planner.node.IsDefined() && s.planner.node.IsMap() && s.planner.has(key))
                  s.planner.optional(key).fail(
                      "no such key on a spatial arm (arm.link_radius and arm.ignore_self_pairs set its geometry)",
                      "'" + std::string(key) + "'");
              if (!args->out.svg.empty())
                throw InputError("--svg", "a planar arm (a spatial plan is drawn with --html)", "a spatial arm");
              scene = io::read_spatial_scene(s);
              io::check_spatial_plan(s, *scene, options.check_resolution);
            } else {
              obstacles = io::read_obstacles(s.obstacles);
              io::check_start_and_goal(s, obstacles, {options.link_radius, options.self_collision},
                                       options.check_resolution, options.goal_tolerance);
            }
            const World world = scene ? World(scene->model, scene->shapes) : planar_world(obstacles, options);
            const Eigen::Vector3d goal = s.spatial() ? s.goal_point : planar_goal(s.goal);
            HybridOptions hybrid;
            hybrid.global.algorithm = parse_global_algorithm(args->global, "--global-planner");
            hybrid.local = options;
            hybrid.time_limit = args->time_limit;
            hybrid.seed = args->seed;
            hybrid.local_first = args->planner == "hybrid";
            PlanResult r;
            HybridResult h;
            std::string summary;
            if (args->planner == "local" || args->planner == "null_space") {
              r = args->planner == "local"
                      ? plan(s.arms, world, s.start, goal, options)
                      : plan_null_space(s.arms, world, s.start, goal, null_space_options(options));
              summary = io::plan_summary(r) + ", " + format_quantity(r.time_ms, "ms");
            } else {
              h = plan_hybrid(s.arms, world, s.start, goal, hybrid);
              r = h.plan;
              summary = args->planner + ": " + io::hybrid_summary(h);
            }
            // Streamed into temporaries, then all renamed at once (or none).
            outputs.write(json, [&](std::ostream& o) {
              if (args->planner == "local" || args->planner == "null_space")
                io::write_plan_json_for(o, args->planner, s, obstacles, options, r);
              else
                io::write_hybrid_plan_json(o, args->planner, args->global, s, obstacles, options, h);
            });
            outputs.write(csv, [&](std::ostream& o) { io::write_plan_csv(o, s, world, r); });
            outputs.write(svg, [&](std::ostream& o) { o << io::plan_svg(s, obstacles, options, r, args->areas); });
            outputs.write(html, [&](std::ostream& o) {
              if (scene) o << io::plan_html_3d(s, *scene, r);
              else o << io::plan_html(s, obstacles, options, r);
            });
            outputs.commit();
            std::cerr << "varm plan: " << s.name << ": " << summary << "\n";
            return r.reached ? 0 : 1;
          }};
}

}  // namespace varm::cli
