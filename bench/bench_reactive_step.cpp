// One reactive controller step (issue 31's target: median <= 20 us, p99 <=
// 50 us) on the Panda with 15 points (test::panda_points and the tip) and 20
// primitives: the ground, a table, 8 still boxes and 10 spheres, two of them
// crossing the arm at 0.5 m/s so that the dampers act. The loop runs with
// perfect tracking (q += dq) for a fixed number of control steps (20000 and
// 200000: Iterations), from the same start, so that the percentiles are over
// one fixed closed-loop trajectory, not over however many steps Google
// Benchmark chooses. Counters, from each step's own step_time_us: the
// median, p99 and max; `ran_out` the steps whose Step 5 ran out (joints held
// still, or no step found; with the memory of ReactiveOptions::
// remember_step5 these are cheap), `remembered` those that moved by the
// previous step's Step 5 outcome, `ran_out_us` the ran-out steps' mean time.

#include <algorithm>
#include <vector>

#include "comparison.hpp"
#include "support/sample_arms.hpp"
#include "varm/planning/reactive_controller.hpp"

namespace varm::bench {
namespace {

void reactive_step(benchmark::State& state, bool damper) {
  const VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  const ArmCollisionModel model{arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}}};
  std::vector<Shape> s = {Shape::plane({0, 0, 1}, 0.0), Shape::box({0.6, 0.0, 0.1}, {0.4, 0.8, 0.2})};
  for (int i = 0; i < 8; ++i) s.push_back(Shape::box({0.8 + 0.1 * (i % 2), -0.35 + 0.1 * i, 0.25}, {0.05, 0.05, 0.1}));
  for (int i = 0; i < 10; ++i) s.push_back(Shape::sphere({-0.5 + 0.1 * i, 0.6, 0.9}, 0.04));
  const Shapes shapes(s);
  const World world(model, shapes);
  const Eigen::VectorXd ready = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  const Eigen::VectorXd vmax = (Eigen::VectorXd(7) << 2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61).finished();
  ReactiveOptions o;
  o.damper = damper;
  const std::vector<Eigen::Vector3d> goals = {{0.5, 0.2, 0.45}, {0.45, -0.25, 0.5}};
  ReactiveController c(arms, world, Goal::point(goals[0]), vmax, o);
  // Two spheres (obstacles 2 and 3) crossing at 0.5 m/s, back and forth.
  const Eigen::Vector3d a(0.45, -0.6, 0.5), b(0.3, 0.6, 0.6), v(0.0, 0.5, 0.0);
  Eigen::VectorXd q = ready, qd = Eigen::VectorXd::Zero(7);
  std::vector<double> times;
  times.reserve(static_cast<size_t>(state.max_iterations) + 1);  // and the allocation count's run
  long k = 0, ran_out = 0, remembered = 0;
  double damped = 0, ran_out_time = 0;
  int goal = 0;
  auto run = [&] {
    const double t = static_cast<double>(k % 4000) / o.rate;  // the crossing repeats every 4 s
    c.set_obstacle_pose(12, a + v * t, v);
    c.set_obstacle_pose(13, b - v * t, -v);
    const ControlCommand& cmd = c.step(q, qd, t);
    if (times.size() < times.capacity()) times.push_back(cmd.step_time_us);
    damped += cmd.damped;
    if (cmd.frozen > 0 || cmd.planner == StepStatus::Blocked || cmd.planner == StepStatus::MarginBlocked) {
      ++ran_out;
      ran_out_time += cmd.step_time_us;
    }
    remembered += cmd.remembered;
    q += cmd.dq;
    qd = cmd.qd;
    if (cmd.status == ControlStatus::AtGoal) c.set_goal(Goal::point(goals[static_cast<size_t>(goal = 1 - goal)]));
    ++k;
  };
  time_and_count(state, run);
  std::sort(times.begin(), times.end());
  if (!times.empty()) {
    state.counters["median_us"] = times[times.size() / 2];
    state.counters["p99_us"] = times[std::min(times.size() - 1, times.size() * 99 / 100)];
    state.counters["max_us"] = times.back();
  }
  state.counters["steps"] = static_cast<double>(k);
  state.counters["ran_out"] = static_cast<double>(ran_out);
  state.counters["ran_out_us"] = ran_out > 0 ? ran_out_time / static_cast<double>(ran_out) : 0.0;
  state.counters["remembered"] = static_cast<double>(remembered);
  state.counters["damped"] = damped / static_cast<double>(std::max<long>(k, 1));
  state.counters["primitives"] = shapes.size();
  state.counters["points"] = arms.num_points();
}

const bool reactive_step_registered = [] {
  for (const int steps : {20000, 200000}) {
    const std::string name = "reactive_step/panda-15-points-20-primitives-" + std::to_string(steps) + "-steps";
    compare(name, "ours", [](benchmark::State& st) { reactive_step(st, true); })->Iterations(steps);
    compare(name, "no-damper", [](benchmark::State& st) { reactive_step(st, false); })->Iterations(steps);
  }
  return true;
}();

}  // namespace
}  // namespace varm::bench
