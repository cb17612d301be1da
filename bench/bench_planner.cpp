// The planner of Steps 1-5: one step and the whole plan of fig6a; one step
// next to the end-point-only pseudo-inverse step a KDL user would take (no
// virtual points, no obstacles); Steps 1-3 serial against two threads.

#include <thread>

#include <kdl/chainiksolvervel_pinv.hpp>

#include "comparison.hpp"
#include "support/kdl_chain.hpp"
#include "scenes.hpp"

namespace varm::bench {
namespace {

// A scene and a configuration in mid-plan, near the obstacles.
struct MidScene : Scene {
  Eigen::VectorXd q_mid;
};

MidScene load(const std::string& name) {
  MidScene sc{load_scene(name), {}};
  const PlanResult r = plan(sc.s.arms, sc.obstacles, sc.s.start, sc.s.goal, sc.options);
  sc.q_mid = r.path[r.path.size() / 2];
  return sc;
}

void step_ours(benchmark::State& state, const std::string& name) {
  const MidScene sc = load(name);
  PlannerWorkspace ws(sc.s.arms, planar_world(sc.obstacles, sc.options), sc.options);
  Eigen::VectorXd q = sc.q_mid;
  auto run = [&] {
    q = sc.q_mid;
    benchmark::DoNotOptimize(planner_step(sc.s.arms, sc.obstacles, sc.s.goal, sc.options, ws, q));
  };
  time_and_count(state, run);
  state.SetLabel(std::to_string(sc.s.arms.rows()) + "x" + std::to_string(sc.s.arms.dof()) + " J, " +
                 std::to_string(sc.obstacles.size()) + " obstacles");
}

void step_kdl_tip(benchmark::State& state, const std::string& name) {
  const MidScene sc = load(name);
  const KDL::Chain chain = test::to_kdl(sc.s.arms.chain());
  KDL::ChainIkSolverVel_pinv solver(chain);
  const KDL::JntArray q = test::to_kdl_joints(sc.q_mid);
  KDL::JntArray qdot(static_cast<unsigned>(sc.s.arms.dof()));
  const KDL::Twist t(KDL::Vector(0.01, 0.005, 0), KDL::Vector::Zero());
  auto run = [&] {
    solver.CartToJnt(q, t, qdot);
    benchmark::DoNotOptimize(qdot.data.data());
  };
  time_and_count(state, run);
}

// Steps 1-3 for every point, on this thread or split over two.
void steps_1_3(benchmark::State& state, const std::string& name, int threads) {
  const MidScene sc = load(name);
  PlannerWorkspace ws(sc.s.arms, planar_world(sc.obstacles, sc.options), sc.options);
  compute_kinematics(sc.s.arms, sc.q_mid, ws.now);
  const int n = sc.s.arms.num_points();
  auto range = [&](int a, int b) {
    for (int i = a; i < b; ++i) plan_point_motion(sc.s.arms, sc.obstacles, sc.s.goal, sc.options, ws, i);
  };
  for (auto _ : state) {
    if (threads == 1) {
      range(0, n);
    } else {
      std::thread other(range, n / 2, n);
      range(0, n / 2);
      other.join();
    }
    benchmark::DoNotOptimize(ws.dx_star.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel(std::to_string(n) + " points");
}

const bool planner_registered = [] {
  for (const char* name : {"fig6a", "arm20"}) {
    const std::string s = name;
    compare("planner/step/" + s, "ours", [s](benchmark::State& st) { step_ours(st, s); });
    compare("planner/step/" + s, "kdl_pinv_tip_only", [s](benchmark::State& st) { step_kdl_tip(st, s); });
    compare("planner/steps1-3/" + s, "ours", [s](benchmark::State& st) { steps_1_3(st, s, 1); });
    compare("planner/steps1-3/" + s, "two_threads", [s](benchmark::State& st) { steps_1_3(st, s, 2); });
  }
  compare("planner/plan/fig6a", "ours",
          [](benchmark::State& state) { plan_scene(state, load_scene("fig6a")); });
  return true;
}();

}  // namespace
}  // namespace varm::bench
