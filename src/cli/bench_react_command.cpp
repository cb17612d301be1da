// varm bench-react SCENES: the dynamic benchmark. Every moving scenario (as
// `varm bench-scenes --moving` writes them) with each method side by side:
// the reactive controller with and without its velocity damper, and the
// hybrid replanning on the frozen world; a table per method and scene
// family, and JSON lines.

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/io/run/react_bench_run.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/write/react_bench_report.hpp"

namespace varm::cli {
Command add_bench_react_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> scenes;
    std::vector<std::string> methods = {"react", "react_no_damper", "replan"};
    double replan_period = 0.1, plan_time_limit = 1.0;
    unsigned seed = 1;
    std::string table, jsonl;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "bench-react",
      "The dynamic benchmark: moving scenarios with the reactive controller (with and without its damper) and "
      "hybrid replanning side by side; a table per method and scene family");
  cmd->add_option("SCENES", args->scenes,
                  "Scenario files with moving obstacles, or folders of them (varm bench-scenes DIR --moving); "
                  "family = file name up to its last '-'")
      ->required();
  cmd->add_option("--methods", args->methods,
                  "Methods: react (the controller with its velocity damper), react_no_damper, replan (the hybrid "
                  "on the world frozen every --replan-period, timed and executed open loop)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--replan-period", args->replan_period, "replan: s between two looks at the world")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--plan-time-limit", args->plan_time_limit, "replan: time limit of each planner call, s")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "replan: the first planner call's seed")->capture_default_str();
  cmd->add_option("--table", args->table,
                  "Write the Markdown table here (it is printed on standard output anyway, unless an output is -)");
  cmd->add_option("--jsonl", args->jsonl, "Write one JSON record per run here (- for standard output)");
  cmd->footer("Success: the goal reached within the scene's simulation.duration and no contact, by the exact check "
              "of the executed motion against the moving shapes (the same check for every method). Outputs are "
              "written all or none, and never over an input file. Exit codes: 0 the benchmark ran, 2 invalid "
              "input or usage, 3 an output could not be written.");
  return {cmd, [args] {
            std::vector<io::MovingMethod> methods;
            for (const std::string& m : args->methods) methods.push_back(io::parse_moving_method(m, "--methods"));
            if (methods.empty()) throw InputError("--methods", "at least one method", "none");
            const std::vector<std::filesystem::path> files = scenario_files(args->scenes);
            std::vector<std::string> inputs;
            for (const auto& f : files) inputs.push_back(f.string());
            io::OutputSet outputs(inputs);
            const size_t table_out = outputs.add("--table", args->table);
            const size_t jsonl_out = outputs.add("--jsonl", args->jsonl);
            // Read everything first: a bad file stops the run before any is run.
            std::vector<io::Scenario> scenes;
            for (const auto& f : files) {
              scenes.push_back(io::load_scenario(f.string()));
              if (!scenes.back().spatial())
                throw InputError("SCENES", "spatial scenarios (3D arms)", f.string() + ": a planar arm");
            }
            io::ReactBenchOptions options;
            options.replan_period = args->replan_period;
            options.plan_time_limit = args->plan_time_limit;
            options.seed = args->seed;
            const bool tty = isatty(fileno(stderr)) != 0;
            std::vector<io::ReactBenchRecord> records;
            std::string jsonl;
            for (size_t i = 0; i < scenes.size(); ++i)
              for (io::MovingMethod m : methods) {
                if (tty) std::fprintf(stderr, "\r%zu/%zu %-40.40s", records.size(), scenes.size() * methods.size(),
                                      (scenes[i].name + " " + io::to_string(m)).c_str());
                io::ReactBenchRecord rec = io::run_react_bench(scenes[i], m, options);
                rec.scene = scenes[i].name;
                rec.family = scene_family(files[i]);
                jsonl += io::react_bench_record_json(rec);
                records.push_back(std::move(rec));
              }
            if (tty) std::fprintf(stderr, "\r%-60s\r", "");
            const std::string table = io::react_bench_table(records);
            outputs.write(table_out, table);
            outputs.write(jsonl_out, jsonl);
            const bool table_to_stdout = !outputs.any_stdout();
            outputs.commit();
            if (table_to_stdout) {
              std::cout << table;
              flush_stdout();
            }
            for (io::MovingMethod m : methods) {
              int runs = 0, ok = 0, contact = 0;
              for (const io::ReactBenchRecord& r : records)
                if (r.method == io::to_string(m)) {
                  ++runs;
                  ok += r.success();
                  contact += r.contact;
                }
              std::cerr << "varm bench-react: " << io::to_string(m) << ": " << ok << "/" << runs
                        << " successes, " << contact << " with contact\n";
            }
            return 0;
          }};
}

}  // namespace varm::cli
