#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/obstacles_io.hpp"
#include "varm/io/scenario_checks.hpp"
#include "varm/io/output.hpp"
#include "varm/io/simulation_io.hpp"
#include "varm/io/spatial_scene.hpp"
#include "varm/io/viewer3d.hpp"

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
            const Simulation simulation = io::read_simulation(scenario);
            // Spatial arms: the 3D obstacles and the arm itself, checked at the
            // start and along the whole motion (not avoided).
            std::optional<io::SpatialScene> scene;
            if (scenario.spatial()) {
              scene = io::read_spatial_scene(scenario);
              io::check_spatial_start(scenario, *scene);
              if (!scene->shapes.empty())
                std::cerr << "varm: warning: obstacles: a spatial arm's obstacles are checked along the motion, "
                             "not avoided\n";
            }
            // The goal must be reachable and outside the obstacles (the start is
            // checked by read_simulation with the planner's collision options).
            // (Spatial arms: read_simulation checked the goal's reach in 3D.)
            if (!scenario.spatial())
              io::check_start_and_goal(scenario, io::read_obstacles(scenario.obstacles), {});
            SimulationResult result = simulate(simulation, scenario.start);
            std::string nearest;
            nlohmann::json between = nullptr;  // spatial arms: the pair that set min_clearance
            if (scene) {
              const PathCheckResult3d check =
                  io::check_spatial_motion(scenario, *scene, result.trajectory.q, result.trajectory.samples);
              result.min_clearance = check.min_clearance;
              nearest = describe_nearest(check);
              const ArmClearance& c = check.nearest;
              if (c.link >= 0 && std::isfinite(check.min_clearance)) {
                between = {{"link", c.link + 1}};
                if (c.obstacle >= 0) between["obstacle"] = c.obstacle + 1;
                if (c.other_link >= 0) between["other_link"] = c.other_link + 1;
              }
              if (!check.collision_free) {
                result.status = SimulationStatus::Collision;
                result.reached = false;
              }
            }
            for (const std::string& w : result.warnings) std::cerr << "varm: warning: " << w << "\n";
            outputs.write(json, [&](std::ostream& o) {
              if (!scene) {
                o << io::simulation_json(scenario, simulation, result);
                return;
              }
              // Spatial arms: which geometry was checked, and the pair of the certified clearance.
              nlohmann::json j = nlohmann::json::parse(io::simulation_json(scenario, simulation, result));
              j["collision_geometry"] = scene->geometry;
              j["min_clearance_between"] = between;
              o << j.dump(2) << "\n";
            });
            outputs.write(csv, [&](std::ostream& o) { o << io::simulation_csv(simulation, result); });
            outputs.write(svg, [&](std::ostream& o) { o << io::simulation_svg(scenario, simulation, result); });
            if (scene && html != io::OutputSet::none) {
              // The 3D viewer: the motion in real time, the arm's collision primitives and the obstacles.
              io::Viewer3dInput view;
              view.title = "varm simulate: " + scenario.name;
              view.arms = &scenario.arms;
              view.model = &scene->model;
              view.shapes = &scene->shapes;
              const Trajectory& tr = result.trajectory;
              for (int k = 0; k < tr.samples; ++k) {
                view.path.push_back(tr.q.col(k));
                view.times.push_back(tr.t[k]);
              }
              view.goal = scenario.goal_point;
              view.status = std::string(to_string(result.status)) + ", end-point error " +
                            format_length(result.end_error) +
                            (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance)
                                                                 : std::string());
              outputs.write(html, [&](std::ostream& o) { o << io::viewer3d_html(view); });
            }
            outputs.commit();
            std::cerr << "varm simulate: " << scenario.name << ": " << to_string(result.status) << " at t = "
                      << format_quantity(result.time, "s") << ", end-point error " << format_length(result.end_error)
                      << (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance) : "")
                      << (nearest.empty() ? "" : " (" + nearest + ")")
                      << "\n";
            return result.reached ? 0 : 1;
          }};
}

}  // namespace varm::cli
