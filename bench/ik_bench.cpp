// varm_ik_bench: IK to reachable pose targets, varm's PositionIk against KDL's
// ChainIkSolverPos_NR_JL, on TRAC-IK's protocol (trac_ik_examples/ik_tests):
// targets from q uniform within the limits, seed the middle of the limits,
// tolerance 1e-5, a time limit per target (wall or CPU clock). Prints success rates and times per
// arm and solver; every answer a solver calls solved is checked by a forward
// kinematics the solver did not use (and by the other library's) and against
// the limits. Exit 0 when every such answer passes, 1 otherwise, 2 for usage.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <nlohmann/json.hpp>

#include "ik_targets.hpp"
#include "support/kdl_chain.hpp"
#include "varm/error.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/kinematics/position_ik.hpp"

namespace varm::bench {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// CPU time of this thread (s): the wall time minus what other processes took
/// of the core (the machine is shared). The clock of --clock cpu.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct ArmSpec {
  std::string name, file, base, tip;
};

const std::vector<ArmSpec> kArms = {
    {"ur5", "ur5.urdf", "base_link", "tool0"},
    {"panda", "panda.urdf", "panda_link0", "panda_hand_tcp"},
};

struct Settings {
  int targets = 10000;
  double time_limit = 0.005;
  /// The time limit on this thread's CPU time instead of wall time (a shared
  /// machine: another process's share of the core is not the solver's time).
  bool cpu_clock = false;
  double tolerance = 1e-5;
  unsigned seed = 1;  ///< of the targets
  /// Of the solvers' random restarts: not the targets' seed, or the restarts
  /// would draw the very configurations the targets were made from.
  unsigned restart_seed = 2;
  int kdl_restart_iterations = 15;  // the best of 5..100 on other targets (docs/PERFORMANCE.md)
};

/// One solve: what the solver says, and what the checks find.
struct Run {
  bool solved = false;    ///< the solver's own verdict
  bool verified = false;  ///< solved, within the limits and within the tolerance by the checking FK
  double time_ms = 0.0;      ///< wall (steady_clock)
  double cpu_time_ms = 0.0;  ///< this thread's CPU time
  bool cut_by_wall = false;  ///< CPU clock: stopped by the wall-clock guard before the CPU limit
  int iterations = 0;
  PoseDistance own;    ///< by the checking FK (KDL's for KDL, varm's for varm)
  PoseDistance cross;  ///< by the other library's FK
};

/// What every solver sees: the arm in varm's and in KDL's form.
struct Arm {
  std::string name;
  VirtualArms arms;
  KDL::Chain kdl;
  LimitBox box;
};

KDL::Frame to_kdl_frame(const Eigen::Isometry3d& t) { return test::to_kdl(t); }

Eigen::Isometry3d from_kdl(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()[r] = f.p(r);
  }
  return t;
}

Eigen::VectorXd from_kdl(const KDL::JntArray& q) { return q.data; }

/// KDL's tip frame at q, by a ChainFkSolverPos_recursive of its own.
Eigen::Isometry3d kdl_tip_pose(const KDL::Chain& chain, const Eigen::VectorXd& q) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  KDL::Frame f;
  fk.JntToCart(test::to_kdl_joints(q), f);
  return from_kdl(f);
}

/// KDL's stopping test (Equal(diff(f, p), Twist::Zero(), eps)) bounds each
/// component of the position and rotation-vector errors by eps; their norms
/// are then at most sqrt(3) eps.
constexpr double kKdlNormFactor = 1.7320508075688772;

/// CPU clock: PositionIk's wall-clock limit is this many times the CPU limit.
constexpr double kWallGuard = 20.0;

class Solver {
 public:
  virtual ~Solver() = default;
  virtual Run solve(const PoseTarget& target) = 0;
};

/// varm's PositionIk, with (pose) or without (position) the orientation.
class VarmSolver : public Solver {
 public:
  VarmSolver(const Arm& arm, const Settings& s, bool orientation)
      : arm_(arm), orientation_(orientation), tolerance_(s.tolerance), time_limit_(s.time_limit),
        cpu_clock_(s.cpu_clock), ik_(arm.arms, options(s)), seed_(arm.box.middle()) {
    result_.q.resize(arm.arms.dof());
  }

  Run solve(const PoseTarget& target) override {
    IkTarget t;
    t.position = target.pose.translation();
    if (orientation_) t.orientation = target.pose.linear();
    const double c0 = thread_cpu_seconds();
    const Clock::time_point t0 = Clock::now();
    ik_.solve(t, seed_, result_);
    Run run;
    run.time_ms = 1e3 * seconds_since(t0);
    run.cpu_time_ms = 1e3 * (thread_cpu_seconds() - c0);
    run.solved = result_.status == PositionIkStatus::Solved;
    if (cpu_clock_) {
      // PositionIk reads only the wall clock, and only to stop: its iterates do not depend on the
      // limit, so "solved within the CPU limit" is "solved, having used at most that much CPU".
      // run_solver counts a solve past the CPU limit as not solved.
      run.cut_by_wall = !run.solved && run.cpu_time_ms < 1e3 * time_limit_;
    }
    run.iterations = result_.iterations;
    run.own = pose_distance(varm_tip_pose(arm_.arms, result_.q), target.pose);
    run.cross = pose_distance(kdl_tip_pose(arm_.kdl, result_.q), target.pose);
    run.verified = run.solved && arm_.box.contains(result_.q) && run.own.position <= tolerance_ &&
                   (!orientation_ || run.own.orientation <= tolerance_);
    return run;
  }

 private:
  static PositionIkOptions options(const Settings& s) {
    PositionIkOptions o;
    o.tolerance = s.tolerance;
    // CPU clock: a wall-clock guard far beyond the CPU limit (runs it cuts are counted).
    o.time_limit = s.cpu_clock ? kWallGuard * s.time_limit : s.time_limit;
    o.random_seed = s.restart_seed;
    return o;
  }
  const Arm& arm_;
  bool orientation_;
  double tolerance_, time_limit_;
  bool cpu_clock_;
  PositionIk ik_;
  Eigen::VectorXd seed_;
  PositionIkResult result_;
};

/// KDL's NR_JL (pinv velocity solver) as TRAC-IK times it: one iteration per
/// CartToJnt call (maxiter 1), each call from the last result, until a call
/// returns success or the time limit is reached. With restart_iterations > 0
/// ("KDL-RR"), the iterate is replaced by a uniform random q within the limits
/// after that many iterations without success (std::mt19937(restart seed) from each target's start).
class KdlSolver : public Solver {
 public:
  KdlSolver(const Arm& arm, const Settings& s, int restart_iterations, unsigned rng_seed)
      : arm_(arm), chain_(arm.kdl), lower_(test::to_kdl_joints(arm.box.lower)),
        upper_(test::to_kdl_joints(arm.box.upper)), fk_(chain_), vel_(chain_),
        nr_(chain_, lower_, upper_, fk_, vel_, 1, s.tolerance), seed_(test::to_kdl_joints(arm.box.middle())),
        q_(chain_.getNrOfJoints()), result_(chain_.getNrOfJoints()), tolerance_(s.tolerance),
        time_limit_(s.time_limit), cpu_clock_(s.cpu_clock), restart_iterations_(restart_iterations),
        rng_seed_(rng_seed) {}

  Run solve(const PoseTarget& target) override {
    const KDL::Frame goal = to_kdl_frame(target.pose);
    Run run;
    rng_.seed(rng_seed_);  // as PositionIk: the same restarts for every target, whatever the order
    result_ = seed_;
    int rc = -1, since_restart = 0;
    const double c0 = thread_cpu_seconds();
    const Clock::time_point t0 = Clock::now();
    do {
      if (restart_iterations_ > 0 && since_restart == restart_iterations_) {
        result_ = test::to_kdl_joints(arm_.box.sample(rng_));
        since_restart = 0;
      }
      q_ = result_;
      rc = nr_.CartToJnt(q_, goal, result_);
      ++run.iterations;
      ++since_restart;
    } while (rc < 0 && (cpu_clock_ ? thread_cpu_seconds() - c0 : seconds_since(t0)) < time_limit_);
    run.time_ms = 1e3 * seconds_since(t0);
    run.cpu_time_ms = 1e3 * (thread_cpu_seconds() - c0);
    run.solved = rc >= 0;
    const Eigen::VectorXd q = from_kdl(result_);
    run.own = pose_distance(kdl_tip_pose(arm_.kdl, q), target.pose);
    run.cross = pose_distance(varm_tip_pose(arm_.arms, q), target.pose);
    const double bound = kKdlNormFactor * tolerance_;
    run.verified = run.solved && arm_.box.contains(q) && run.own.position <= bound && run.own.orientation <= bound;
    return run;
  }

 private:
  const Arm& arm_;
  KDL::Chain chain_;  // NR_JL and the FK/velocity solvers keep references to it
  KDL::JntArray lower_, upper_;
  KDL::ChainFkSolverPos_recursive fk_;
  KDL::ChainIkSolverVel_pinv vel_;
  KDL::ChainIkSolverPos_NR_JL nr_;
  KDL::JntArray seed_, q_, result_;
  double tolerance_, time_limit_;
  bool cpu_clock_;
  int restart_iterations_;
  unsigned rng_seed_;
  std::mt19937 rng_;
};

struct Stats {
  double median = NAN, mean = NAN, p90 = NAN;
};

Stats stats_of(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  double sum = 0.0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(n);
  // Nearest rank: the smallest value with at least 90% of the values at or below it.
  s.p90 = v[static_cast<size_t>(std::ceil(0.9 * static_cast<double>(n))) - 1];
  return s;
}

struct Row {
  std::string arm, solver;
  int targets = 0, solved = 0, verified = 0;
  int strict = 0;  ///< solved answers with both error norms <= tolerance by the checking FK
  Stats all, successes;
  Stats other_all;     ///< all runs on the other clock (CPU time for a wall limit, wall for a CPU limit)
  int cut_by_wall = 0;  ///< CPU clock: runs stopped by the wall-clock guard first
  double mean_iterations = 0.0, mean_iterations_failed = NAN;
  double max_position = 0.0, max_orientation = 0.0;              ///< over solved answers, checking FK
  double max_cross_position = 0.0, max_cross_orientation = 0.0;  ///< over solved answers, the other FK
  double max_disagreement = 0.0;  ///< over solved answers: |checking FK's error - the other FK's|
  bool orientation = true;
};

Row run_solver(const std::string& arm, const std::string& name, Solver& solver, const PoseTargets& targets,
               const Settings& s, bool orientation) {
  Row row;
  row.arm = arm;
  row.solver = name;
  row.orientation = orientation;
  row.targets = static_cast<int>(targets.size());
  std::vector<double> all, ok, other;
  double iterations = 0.0, failed_iterations = 0.0;
  for (const PoseTarget& target : targets) {
    Run r = solver.solve(target);
    // The times on the limit's clock (a run past the CPU limit stopped there); the other clock beside.
    const double limit_ms = 1e3 * s.time_limit;
    if (s.cpu_clock && r.cpu_time_ms > limit_ms) r.solved = r.verified = false;
    const double t = s.cpu_clock ? std::min(r.cpu_time_ms, limit_ms) : r.time_ms;
    all.push_back(t);
    other.push_back(s.cpu_clock ? r.time_ms : r.cpu_time_ms);
    row.cut_by_wall += r.cut_by_wall;
    iterations += r.iterations;
    if (!r.solved) {
      failed_iterations += r.iterations;
      continue;
    }
    ok.push_back(t);
    ++row.solved;
    row.verified += r.verified;
    row.strict += r.own.position <= s.tolerance && (!orientation || r.own.orientation <= s.tolerance);
    row.max_position = std::max(row.max_position, r.own.position);
    row.max_cross_position = std::max(row.max_cross_position, r.cross.position);
    row.max_disagreement = std::max(row.max_disagreement, std::abs(r.own.position - r.cross.position));
    if (orientation) {
      row.max_orientation = std::max(row.max_orientation, r.own.orientation);
      row.max_cross_orientation = std::max(row.max_cross_orientation, r.cross.orientation);
      row.max_disagreement = std::max(row.max_disagreement, std::abs(r.own.orientation - r.cross.orientation));
    }
  }
  const int failed = row.targets - row.solved;
  row.mean_iterations = row.targets ? iterations / row.targets : 0.0;
  if (failed) row.mean_iterations_failed = failed_iterations / failed;
  row.all = stats_of(all);
  row.successes = stats_of(ok);
  row.other_all = stats_of(other);
  return row;
}

Arm load_arm(const ArmSpec& spec, const std::string& dir) {
  const io::UrdfArm urdf = io::load_urdf(dir + "/" + spec.file, spec.base, spec.tip, "--urdf-dir");
  Chain chain = urdf.chain();
  KDL::Chain kdl = test::to_kdl(chain);
  LimitBox box = limit_box(chain);
  return {spec.name, VirtualArms(std::move(chain), {}, Task::spatial_full()), std::move(kdl), std::move(box)};
}

nlohmann::json to_json(const Stats& s) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"median_ms", num(s.median)}, {"mean_ms", num(s.mean)}, {"p90_ms", num(s.p90)}};
}

nlohmann::json to_json(const Row& r, const Settings& s) {
  auto num = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
  return {{"arm", r.arm},
          {"solver", r.solver},
          {"orientation", r.orientation},
          {"targets", r.targets},
          {"solved", r.solved},
          {"verified", r.verified},
          {"strict", r.strict},
          {"success_percent", r.targets ? 100.0 * r.solved / r.targets : 0.0},
          {"time_all", to_json(r.all)},
          {"time_solved", to_json(r.successes)},
          {s.cpu_clock ? "wall_time_all" : "cpu_time_all", to_json(r.other_all)},
          {"clock", s.cpu_clock ? "cpu" : "wall"},
          {"cut_by_wall_guard", r.cut_by_wall},
          {"mean_iterations", r.mean_iterations},
          {"mean_iterations_failed", num(r.mean_iterations_failed)},
          {"max_position_error", r.max_position},
          {"max_orientation_error", r.orientation ? num(r.max_orientation) : nlohmann::json(nullptr)},
          {"max_cross_position_error", r.max_cross_position},
          {"max_cross_orientation_error", r.orientation ? num(r.max_cross_orientation) : nlohmann::json(nullptr)},
          {"max_fk_disagreement", r.max_disagreement},
          {"tolerance", s.tolerance},
          {"time_limit_s", s.time_limit},
          {"seed", s.seed},
          {"restart_seed", s.restart_seed},
          {"kdl_restart_iterations", r.solver == "kdl-rr" ? nlohmann::json(s.kdl_restart_iterations) : nlohmann::json(nullptr)}};
}

void print_table(const std::vector<Row>& rows, bool cpu_clock) {
  std::printf("%-6s %-13s %7s %8s %6s | %6s %6s %6s | %6s %6s %6s | %6s %6s | %6s %8s %8s %8s\n", "arm", "solver",
              "success", "verified", "strict", "med", "mean", "p90", "med", "mean", "p90", "med", "mean", "iters",
              "max pos", "max ori", "x-check");
  std::printf("%-6s %-13s %7s %8s %6s | %20s | %20s | %13s |\n", "", "", "%", "", "",
              cpu_clock ? "all runs, CPU (ms)" : "all runs, wall (ms)", cpu_clock ? "solved, CPU (ms)" : "solved, wall (ms)",
              cpu_clock ? "all, wall (ms)" : "all, CPU (ms)");
  for (const Row& r : rows) {
    const double cross = std::max(r.max_cross_position, r.orientation ? r.max_cross_orientation : 0.0);
    std::printf("%-6s %-13s %7.2f %8d %6d | %6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f | %6.3f %6.3f | %6.1f %8.2e %8.2e "
                "%8.2e\n",
                r.arm.c_str(), r.solver.c_str(), r.targets ? 100.0 * r.solved / r.targets : 0.0, r.verified,
                r.strict, r.all.median, r.all.mean, r.all.p90, r.successes.median, r.successes.mean, r.successes.p90,
                r.other_all.median, r.other_all.mean, r.mean_iterations, r.max_position,
                r.orientation ? r.max_orientation : NAN, cross);
  }
}

int run(int argc, char** argv) {
  CLI::App app{"varm_ik_bench: IK to random reachable pose targets, varm's PositionIk against KDL's NR_JL"};
  Settings s;
  std::vector<std::string> arm_names{"ur5", "panda"};
  std::vector<std::string> solver_names{"varm", "varm-position", "kdl", "kdl-rr"};
  std::string clock = "wall";
  std::string json_path, urdf_dir = std::string(VARM_SOURCE_DIR) + "/robots";
  app.add_option("--arm", arm_names, "arms: ur5, panda")->check(CLI::IsMember({"ur5", "panda"}));
  app.add_option("--targets", s.targets, "targets per arm")->check(CLI::PositiveNumber);
  app.add_option("--time-limit", s.time_limit, "time limit per target (s)")->check(CLI::PositiveNumber);
  app.add_option("--clock", clock, "the clock of the time limit: wall (steady_clock) or cpu (this thread's)")
      ->check(CLI::IsMember({"wall", "cpu"}));
  app.add_option("--tolerance", s.tolerance, "position (m) and orientation (rad) tolerance")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", s.seed, "seed of the targets (std::mt19937)");
  app.add_option("--restart-seed", s.restart_seed, "seed of the solvers' random restarts (default: --seed + 1)");
  app.add_option("--solvers", solver_names, "solvers: varm, varm-position, kdl, kdl-rr")
      ->check(CLI::IsMember({"varm", "varm-position", "kdl", "kdl-rr"}));
  app.add_option("--kdl-restart-iterations", s.kdl_restart_iterations,
                 "kdl-rr: NR_JL iterations before a random restart")
      ->check(CLI::PositiveNumber);
  app.add_option("--json", json_path, "write the rows as a JSON array to this file (- for stdout)");
  app.add_option("--urdf-dir", urdf_dir, "directory of ur5.urdf and panda.urdf");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (app.count("--restart-seed") == 0) s.restart_seed = s.seed + 1;
  s.cpu_clock = clock == "cpu";
  if (s.restart_seed == s.seed) {
    std::fprintf(stderr, "varm_ik_bench: --restart-seed must differ from --seed (restarts would hit the targets' q)\n");
    return 2;
  }

  std::vector<Row> rows;
  for (const ArmSpec& spec : kArms) {
    if (std::find(arm_names.begin(), arm_names.end(), spec.name) == arm_names.end()) continue;
    const Arm arm = load_arm(spec, urdf_dir);
    const PoseTargets targets = make_targets(arm.arms, s.targets, s.seed);
    for (const std::string& name : solver_names) {
      std::unique_ptr<Solver> solver;
      bool orientation = true;
      if (name == "varm") {
        solver = std::make_unique<VarmSolver>(arm, s, true);
      } else if (name == "varm-position") {
        solver = std::make_unique<VarmSolver>(arm, s, false);
        orientation = false;
      } else {
        solver = std::make_unique<KdlSolver>(arm, s, name == "kdl-rr" ? s.kdl_restart_iterations : 0,
                                             s.restart_seed);
      }
      rows.push_back(run_solver(spec.name, name, *solver, targets, s, orientation));
      std::fprintf(stderr, "%s %s done\n", spec.name.c_str(), name.c_str());
    }
  }
  std::printf("%d targets per arm (seed %u), tolerance %g, time limit %g ms (%s clock), start q = middle of the "
              "limits, restart seed %u, kdl-rr restarts every %d iterations\n",
              s.targets, s.seed, s.tolerance, 1e3 * s.time_limit, clock.c_str(), s.restart_seed,
              s.kdl_restart_iterations);
  print_table(rows, s.cpu_clock);
  for (const Row& r : rows)
    if (r.cut_by_wall)
      std::printf("%s %s: %d runs stopped by the wall-clock guard (%g x the limit) before the CPU limit\n",
                  r.arm.c_str(), r.solver.c_str(), r.cut_by_wall, kWallGuard);

  nlohmann::json out = nlohmann::json::array();
  for (const Row& r : rows) out.push_back(to_json(r, s));
  if (json_path == "-") {
    std::cout << out.dump(1) << "\n";
  } else if (!json_path.empty()) {
    std::ofstream f(json_path);
    f << out.dump(1) << "\n";
    if (!f) {
      std::fprintf(stderr, "varm_ik_bench: cannot write %s\n", json_path.c_str());
      return 3;
    }
  }
  int bad = 0;
  for (const Row& r : rows) {
    if (r.verified == r.solved) continue;
    std::fprintf(stderr, "varm_ik_bench: %s %s: %d of %d solved answers fail the check\n", r.arm.c_str(),
                 r.solver.c_str(), r.solved - r.verified, r.solved);
    ++bad;
  }
  return bad ? 1 : 0;
}

}  // namespace
}  // namespace varm::bench

int main(int argc, char** argv) {
  try {
    return varm::bench::run(argc, argv);
  } catch (const varm::InputError& e) {
    std::fprintf(stderr, "varm_ik_bench: error: %s\n", e.what());
    return 2;
  }
}
