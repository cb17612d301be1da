// varm bench-plan DIR: every scenario of a folder with every planner; a table
// per planner and scene family, JSON lines, and a plot of success against time.

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "bench_batch.hpp"
#include "commands.hpp"
#include "varm/error.hpp"
#include "varm/planning/end_point_bound.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/io/write/bench_report.hpp"
#include "varm/io/read/moveit.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"

namespace varm::cli {
namespace {

// `options`: the scene's `planner:` over PlannerOptions{} (the paper's planner);
// `hybrid_local`: the same over hybrid_local_defaults() (stall rule, grown step).
io::BenchRecord run_one(const std::string& planner, const io::Scenario& s, const World& world,
                        const PlannerOptions& options, const PlannerOptions& hybrid_local, double time_limit,
                        unsigned seed) {
  io::BenchRecord rec;
  rec.planner = planner;
  rec.links = s.arms.dof();
  rec.obstacles = world.num_obstacles();
  const PlannerEntry& entry = find_planner(planner, "--planners");
  PlanSettings settings;
  settings.local = entry.hybrid_defaults ? hybrid_local : options;  // every run ends within --time-limit
  settings.time_limit = time_limit;
  settings.seed = seed;
  settings.hybrid = s.hybrid;
  const PlannerOutcome outcome = entry.run({s.arms, world, s.start, s.plan_goal}, settings);
  const PlanResult& r = outcome.plan;
  rec.status = outcome.status;
  if (outcome.hybrid)
    for (const PhaseInfo& p : outcome.hybrid->phases)
      if (p.name == "goal_configurations") rec.goal_ms = p.time_ms;
  rec.success = static_cast<bool>(outcome);
  rec.time_ms = r.time_ms;
  // The judge: path_check.hpp's own check, not the planners' World.
  PathCheckOptions check;
  check.resolution = options.check_resolution;
  check.collision = {options.link_radius, options.self_collision};
  rec.check_passed = world.spatial() ? check_path(s.arms, world.model(), world.shapes(), r.path, check).collision_free
                                     : check_path(s.arms, world.obstacles(), r.path, check).collision_free;
  // Limits hold on every waypoint (and so between them: the pieces are straight).
  for (const Eigen::VectorXd& q : r.path)
    for (int k = 0; k < s.arms.dof(); ++k)
      if (const auto& lim = s.arms.chain().link(k).limits)
        rec.check_passed = rec.check_passed && q[k] >= lim->lower && q[k] <= lim->upper;
  // The goal met at the last waypoint, by goal.hpp's own forward kinematics.
  if (rec.success)
    rec.check_passed = rec.check_passed && !r.path.empty() &&
                       match_goal(s.arms, s.plan_goal, r.path.back(), settings.local.goal_tolerance).met();
  if (rec.success) {
    rec.joint_length = joint_path_length(r.path);
    rec.end_length = end_point_path_length(s.arms, r.path);
    rec.min_clearance = r.min_clearance;
  }
  return rec;
}

// The goal with each joint target replaced by the tip's pose (or position)
// at its configuration, 1 mm and 0.01 rad.
Goal tip_goals(const io::Scenario& s, bool pose) {
  std::vector<GoalTarget> out;
  KinematicsData kin(s.arms);
  for (const GoalTarget& t : s.plan_goal.targets()) {
    if (t.kind != GoalKind::Joints) {
      out.push_back(t);
      continue;
    }
    compute_positions(s.arms, t.joints, kin);
    const Goal g = pose ? Goal::pose(kin.tip.translation(), kin.tip.linear(), 0.001, 0.01)
                        : Goal::point(kin.tip.translation(), 0.001);
    out.push_back(g[0]);
  }
  return Goal(std::move(out));
}

// One MotionBenchMaker-layout problem: DIR/<family>/sceneNNNN.yaml and requestNNNN.yaml.
struct MoveitProblem {
  std::filesystem::path scene, request;
  std::string family, number;
};

// Every sceneNNNN.yaml below `dir` (any depth) with its requestNNNN.yaml, in
// path order; the family is the scene's folder. InputError naming SCENES for
// a folder without problems or a scene without its request.
std::vector<MoveitProblem> moveit_problems(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("SCENES", "a folder of MoveIt problems (with --arm)", "\"" + dir + "\"");
  std::vector<MoveitProblem> out;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    const fs::path& f = it->path();
    const std::string stem = f.stem().string();
    if (!it->is_regular_file(ec) || f.extension() != ".yaml" || stem.rfind("scene", 0) != 0) continue;
    const std::string number = stem.substr(5);
    if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) continue;
    const fs::path request = f.parent_path() / ("request" + number + ".yaml");
    if (!fs::is_regular_file(request, ec))
      throw InputError("SCENES", "a request" + number + ".yaml beside " + f.string(), "none");
    out.push_back({f, request, f.parent_path().filename().string(), number});
  }
  if (ec) throw InputError("SCENES", "a readable folder", "\"" + dir + "\": " + ec.message());
  if (out.empty()) throw InputError("SCENES", "MoveIt problems (sceneNNNN.yaml + requestNNNN.yaml)", "none in " + dir);
  std::sort(out.begin(), out.end(), [](const MoveitProblem& a, const MoveitProblem& b) { return a.scene < b.scene; });
  return out;
}

// FNV-1a (64 bits) of the files' bytes: the batch's inputs as --resume compares them.
std::string inputs_hash(const std::vector<std::filesystem::path>& files) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](unsigned char c) { h = (h ^ c) * 1099511628211ull; };
  for (const std::filesystem::path& f : files) {
    for (char c : f.filename().string()) add(static_cast<unsigned char>(c));
    add(0);
    std::ifstream in(f, std::ios::binary);
    for (std::istreambuf_iterator<char> it(in), end; it != end; ++it) add(static_cast<unsigned char>(*it));
    add(0);
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

void progress(size_t done, size_t total, const std::string& what) {
  const int width = 30;
  const int filled = total ? static_cast<int>(width * done / total) : width;
  std::fprintf(stderr, "\r[%s%s] %zu/%zu %-40.40s", std::string(static_cast<size_t>(filled), '#').c_str(),
               std::string(static_cast<size_t>(width - filled), ' ').c_str(), done, total, what.c_str());
  if (done == total) std::fprintf(stderr, "\n");
  std::fflush(stderr);
}

}  // namespace

Command add_bench_plan_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> scenes;
    std::vector<std::string> planners = {"local", "null_space", "varm_rrt_connect", "rrt_connect", "rrt_connect_raw",
                                         "hybrid"};
    double time_limit = 2.0;
    int runs = 1;
    unsigned seed = 1;
    std::string table, jsonl, svg;
    std::string arm;
    std::string goals = "as_given";
    int jobs = 0;
    std::string scheduler;
    bool resume = false, worker = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "bench-plan", "Runs every scenario of a folder with every planner; a table per planner and scene family");
  cmd->add_option("SCENES", args->scenes,
                  "Scenario files, or folders of them (*.yaml, *.yml, *.json); family = file name up to '-'. "
                  "With --arm: folders of MoveIt problems (sceneNNNN.yaml + requestNNNN.yaml; family = subfolder)")
      ->required();
  cmd->add_option("--arm", args->arm,
                  "An arm file (a top-level arm: as robots/panda_moveit.yaml): SCENES are then MotionBenchMaker-"
                  "layout folders of moveit_msgs/PlanningScene and MotionPlanRequest YAML files");
  cmd->add_option("--goals", args->goals,
                  "as_given, or every joint goal replaced by the tip's pose (1 mm, 0.01 rad) or point (1 mm) at "
                  "its configuration: pose, point")
      ->check(CLI::IsMember({"as_given", "pose", "point"}))
      ->capture_default_str();
  cmd->add_option("--planners", args->planners,
                  "Planners: local, null_space, hybrid, and a global planner alone: global (--global-planner's "
                  "default, varm's RRTConnect), varm_rrt_connect (varm's, with its shortcutting), and OMPL's "
                  "rrt_connect, rrt_connect_raw (without OMPL's simplifier), prm, kpiece1, bitrrt, rrt")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--time-limit", args->time_limit, "Time limit of every planner's run, s")
      ->check(positive_seconds())
      ->capture_default_str();
  cmd->add_option("--runs", args->runs, "Runs per planner and scene (seeds seed, seed+1, ...)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "First seed")->capture_default_str();
  cmd->add_option("--table", args->table,
                  "Write the Markdown table here (it is printed on standard output anyway, unless an output is -)");
  cmd->add_option("--jsonl", args->jsonl, "Write one JSON record per run here (- for standard output)");
  cmd->add_option("--svg", args->svg, "Write the plot of success against time here (- for standard output)");
  CLI::Option* jobs = cmd->add_option("--jobs", args->jobs,
                                      "Run in N worker processes (each run one JSON line of --jsonl as it ends; "
                                      "docs/BATCH.md)")
                          ->check(CLI::Range(1, 1024));
  cmd->add_option("--scheduler", args->scheduler,
                  "Run on a Dask cluster: its scheduler's address (tcp://HOST:8786), through python3 -m varm._dask_bench "
                  "(python3-distributed)")
      ->excludes(jobs);
  cmd->add_flag("--resume", args->resume,
                "Keep the runs that --jsonl already holds (of this same batch: refused otherwise) and run the rest");
  cmd->add_flag("--worker", args->worker, "")->group("");  // a batch's worker: task numbers in, JSON lines out
  cmd->footer("With --jobs, --scheduler or --resume, --jsonl is written line by line as runs end, after a header "
              "line naming the batch; the table and the plot at the end. "
              "Other outputs are written all or none, and never over an input file. Exit codes: 0 success, 1 a "
              "planner reported a success that the final check rejects (or a batch's run failed to run), 2 invalid "
              "input or usage, 3 an output could not be written.");
  return {cmd, [args] {
            for (const std::string& p : args->planners) find_planner(p, "--planners");
            namespace fs = std::filesystem;
            std::vector<fs::path> files;
            std::vector<MoveitProblem> problems;
            if (!args->arm.empty()) {
              for (const std::string& arg : args->scenes) {
                const std::vector<MoveitProblem> found = moveit_problems(arg);
                problems.insert(problems.end(), found.begin(), found.end());
              }
              for (const MoveitProblem& p : problems) {
                files.push_back(p.scene);
                files.push_back(p.request);
              }
              files.emplace_back(args->arm);
            }
            if (args->arm.empty()) {
              const std::vector<fs::path> found = scenario_files(args->scenes);
              files.insert(files.end(), found.begin(), found.end());
            }
            std::vector<std::string> inputs;
            for (const fs::path& f : files) inputs.push_back(f.string());
            io::OutputSet outputs(inputs);
            const size_t table_out = outputs.add("--table", args->table);
            const bool batch = args->jobs > 0 || !args->scheduler.empty() || args->resume;
            if (args->resume && (args->jsonl.empty() || args->jsonl == "-"))
              throw InputError("--resume", "a --jsonl file to resume", args->jsonl.empty() ? "none" : "standard output");
            // In a batch --jsonl is written as runs end (bench_batch.cpp), never over an input.
            for (const std::string& in : batch ? inputs : std::vector<std::string>{}) {
              std::error_code ec;
              if (fs::equivalent(in, args->jsonl, ec))
                throw InputError("--jsonl", "a file other than the inputs", "\"" + args->jsonl + "\", an input");
            }
            const size_t jsonl_out = outputs.add("--jsonl", batch ? std::string() : args->jsonl);
            const size_t svg_out = outputs.add("--svg", args->svg);
            // Read everything first: a bad file stops the run before any planning.
            struct Scene {
              io::Scenario s;
              Obstacles obstacles;
              std::optional<io::SpatialScene> spatial;
              PlannerOptions options, hybrid_local;
              std::string family;
              double bound = 0.0;  // end_point_bound.hpp, once per scene
              World world() const {
                return spatial ? World(spatial->model, spatial->shapes, spatial->spheres) : planar_world(obstacles, options);
              }
            };
            std::vector<Scene> scenes;
            std::vector<io::Scenario> loaded;
            std::vector<std::string> families;
            if (!args->arm.empty()) {
              for (const MoveitProblem& p : problems) {
                loaded.push_back(io::load_moveit_problem(args->arm, p.scene.string(), p.request.string()));
                loaded.back().name = p.family + "-" + p.number;
                if (args->goals != "as_given") loaded.back().plan_goal = tip_goals(loaded.back(), args->goals == "pose");
                families.push_back(p.family);
              }
            } else {
              for (const fs::path& f : files) {
                loaded.push_back(io::load_scenario(f.string()));
                families.push_back(scene_family(f));
              }
            }
            for (size_t i = 0; i < loaded.size(); ++i) {
              io::Scenario& s = loaded[i];
              PlannerOptions p = s.planner.local;
              Obstacles o;
              std::optional<io::SpatialScene> spatial;
              if (s.spatial()) {
                spatial = io::read_spatial_scene(s);
                io::check_spatial_plan(s, *spatial, p.check_resolution);
              } else {
                o = s.obstacles;
              }
              const PlannerOptions h = s.planner.hybrid;
              scenes.push_back({std::move(s), std::move(o), std::move(spatial), p, h, families[i]});
              Scene& sc = scenes.back();
              sc.bound = end_point_bound(sc.s.arms, sc.world(), sc.s.start,
                                         sc.s.spatial() ? sc.s.goal_point : planar_goal(sc.s.goal));
            }
            const bool tty = isatty(fileno(stderr)) != 0;
            // Task k, the serial loop's k-th run: scene k / (runs * planners), then run, then planner.
            const size_t planners = args->planners.size(), runs = static_cast<size_t>(args->runs);
            const size_t total = scenes.size() * planners * runs;
            auto seed_of = [&](size_t k) { return args->seed + static_cast<unsigned>((k / planners) % runs); };
            auto describe = [&](size_t k) {
              const Scene& sc = scenes[k / (planners * runs)];
              io::BenchRecord rec;
              rec.planner = args->planners[k % planners];
              rec.scene = sc.s.name;
              rec.family = sc.family;
              rec.bound = sc.bound;
              rec.time_limit_ms = 1000 * args->time_limit;
              return rec;
            };
            auto run_task = [&](size_t k) {
              const Scene& sc = scenes[k / (planners * runs)];
              io::BenchRecord rec = run_one(args->planners[k % planners], sc.s, sc.world(), sc.options,
                                            sc.hybrid_local, args->time_limit, seed_of(k));
              const io::BenchRecord known = describe(k);
              rec.scene = known.scene;
              rec.family = known.family;
              rec.bound = known.bound;
              rec.time_limit_ms = known.time_limit_ms;
              return rec;
            };
            if (args->worker) return run_worker(total, run_task, seed_of);
            std::vector<io::BenchRecord> records;
            std::string jsonl;
            if (batch) {
              BatchSettings b;
              b.jobs = args->jobs > 0 ? args->jobs : 1;
              b.scheduler = args->scheduler;
              b.resume = args->resume;
              b.jsonl = args->jsonl;
              b.tasks = total;
              b.describe = describe;
              b.seed_of = seed_of;
              if (tty) b.progress = [](size_t done, size_t all) { progress(done, all, ""); };
              std::string joined;
              for (const std::string& p : args->planners) joined += (joined.empty() ? "" : ",") + p;
              char limit[32];
              std::snprintf(limit, sizeof limit, "%.17g", args->time_limit);
              // Whole paths: a Dask worker may start in another folder.
              b.worker_args = {"bench-plan"};
              for (const std::string& a : args->scenes) b.worker_args.push_back(fs::absolute(a).string());
              b.worker_args.insert(b.worker_args.end(), {"--planners", joined, "--time-limit", limit, "--runs",
                                                         std::to_string(args->runs), "--seed", std::to_string(args->seed),
                                                         "--goals", args->goals});
              if (!args->arm.empty()) b.worker_args.insert(b.worker_args.end(), {"--arm", fs::absolute(args->arm).string()});
              b.worker_args.push_back("--worker");
              std::vector<std::string> names;
              for (const Scene& sc : scenes) names.push_back(sc.s.name);
              b.header = {{"varm_batch", 1},          {"kind", "bench-plan"},     {"tasks", total},
                          {"planners", args->planners}, {"runs", args->runs},       {"seed", args->seed},
                          {"time_limit", args->time_limit}, {"goals", args->goals}, {"scenes", names},
                          {"inputs_fnv1a64", inputs_hash(files)}};
              records = run_batch(b);
            } else {
              for (size_t k = 0; k < total; ++k) {
                if (tty) progress(k, total, describe(k).scene + " " + describe(k).planner);
                records.push_back(run_task(k));
                jsonl += io::bench_record_json(records.back());
              }
            }
            if (tty && !batch) progress(records.size(), total, "done");
            const std::string table = io::bench_table(records);
            outputs.write(table_out, table);
            if (!batch) outputs.write(jsonl_out, jsonl);
            outputs.write(svg_out, [&](std::ostream& o) { o << io::bench_svg(records, 1000 * args->time_limit); });
            const bool table_to_stdout = !outputs.any_stdout() && !(batch && args->jsonl == "-");
            outputs.commit();
            if (table_to_stdout) {
              std::cout << table;
              flush_stdout();
            }
            int successes = 0;
            std::vector<double> times;
            for (const io::BenchRecord& r : records) {
              successes += r.success;
              times.push_back(r.time_ms);
            }
            std::sort(times.begin(), times.end());
            std::cerr << "varm bench-plan: " << records.size() << " runs over " << scenes.size() << " scenes, "
                      << successes << " successes, median time "
                      << format_quantity(times.empty() ? 0.0 : times[times.size() / 2], "ms") << "\n";
            int rejected = 0, late = 0;
            for (const io::BenchRecord& r : records) {
              rejected += r.success && !r.check_passed;
              late += r.late();
            }
            if (late > 0)
              std::cerr << "varm bench-plan: " << late << " run" << (late == 1 ? "" : "s")
                        << " ended after the time limit\n";
            int errors = 0;  // batch runs that could not run (status error: a worker that died, ...)
            for (const io::BenchRecord& r : records) errors += r.status == "error";
            if (errors > 0)
              std::cerr << "varm bench-plan: " << errors << " run" << (errors == 1 ? "" : "s")
                        << " failed to run (status error in --jsonl)\n";
            // Exit 1 when a planner reported a success that the final check rejects, or a run failed.
            return rejected == 0 && errors == 0 ? 0 : 1;
          }};
}

}  // namespace varm::cli
