// The simulation: one control period of Fig. 4a (eq. 17 through the virtual
// arms, then two RK4 steps), and the dynamics under it next to KDL's
// ChainDynParam, ChainIdSolver_RNE and ChainFdSolver_RNE on the same arm.

#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>

#include "comparison.hpp"
#include "support/sample_arms.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/simulation_io.hpp"

namespace varm::bench {
namespace {

// The paper's arm in KDL with one segment per link (joint about z, then the
// link); KDL expresses the inertia at the segment's tip.
KDL::Chain kdl_paper_arm() {
  KDL::Chain c;
  for (int k = 0; k < 5; ++k)
    c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame(KDL::Vector(0.4, 0, 0)),
                              KDL::RigidBodyInertia(0.5, KDL::Vector(-0.2, 0, 0),
                                                    KDL::RotationalInertia(0, 0.0067, 0.0067))));
  return c;
}

Eigen::VectorXd bench_q() { return (Eigen::VectorXd(5) << 1.2, -0.6, -0.6, -0.6, -0.6).finished(); }
Eigen::VectorXd bench_qd() { return (Eigen::VectorXd(5) << 0.3, -0.2, 0.5, -0.4, 0.1).finished(); }

KDL::JntArray kdl(const Eigen::VectorXd& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

void control_period_fig4a(benchmark::State& state) {
  const io::Scenario scenario = io::load_scenario(VARM_SOURCE_DIR "/scenarios/fig4a.yaml");
  const Simulation sim = io::read_simulation(scenario);
  SimulationData data(sim);
  reset(sim, data, scenario.start);
  for (int p = 0; p < 200; ++p) control_period(sim, data);  // a state in mid-motion
  const Eigen::VectorXd q = data.q, qd = data.qd;
  for (auto _ : state) {
    data.q = q;
    data.qd = qd;
    benchmark::DoNotOptimize(control_period(sim, data));
    benchmark::ClobberMemory();
  }
  count_allocations(state, [&] { control_period(sim, data); });
  state.SetLabel("20x5 J, " + std::to_string(sim.steps_per_period()) + " RK4 steps");
}

// The same period with KDL's forward dynamics inside the RK4 steps.
void control_period_fig4a_kdl_dynamics(benchmark::State& state) {
  const io::Scenario scenario = io::load_scenario(VARM_SOURCE_DIR "/scenarios/fig4a.yaml");
  const Simulation sim = io::read_simulation(scenario);
  SimulationData data(sim);
  reset(sim, data, scenario.start);
  for (int p = 0; p < 200; ++p) control_period(sim, data);
  const Eigen::VectorXd q0 = data.q, qd0 = data.qd;
  const KDL::Chain chain = kdl_paper_arm();
  KDL::ChainFdSolver_RNE fd(chain, KDL::Vector::Zero());
  KDL::JntArray q(5), qd(5), tau(5), qdd(5), sq(5), sqd(5);
  KDL::Wrenches f_ext(5, KDL::Wrench::Zero());
  Eigen::VectorXd kq[4], kv[4];
  for (int s = 0; s < 4; ++s) {
    kq[s].resize(5);
    kv[s].resize(5);
  }
  const double h = sim.options().control_period / sim.steps_per_period();
  const double c[4] = {0, 0.5 * h, 0.5 * h, h};
  for (auto _ : state) {
    data.q = q0;
    data.qd = qd0;
    update_control(sim, data);
    tau.data = data.tau;
    q.data = data.q;
    qd.data = data.qd;
    for (int step = 0; step < sim.steps_per_period(); ++step) {
      for (int s = 0; s < 4; ++s) {
        if (s == 0) {
          sq.data = q.data;
          sqd.data = qd.data;
        } else {
          sq.data = q.data + c[s] * kq[s - 1];
          sqd.data = qd.data + c[s] * kv[s - 1];
        }
        kq[s] = sqd.data;
        fd.CartToJnt(sq, sqd, tau, f_ext, qdd);
        kv[s] = qdd.data;
      }
      q.data += (h / 6) * (kq[0] + 2 * kq[1] + 2 * kq[2] + kq[3]);
      qd.data += (h / 6) * (kv[0] + 2 * kv[1] + 2 * kv[2] + kv[3]);
    }
    benchmark::DoNotOptimize(q.data.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("varm control, KDL ChainFdSolver_RNE in RK4");
}

const int kRegistered = [] {
  compare("simulation/control_period/fig4a", "ours", control_period_fig4a);
  compare("simulation/control_period/fig4a", "kdl_fd", control_period_fig4a_kdl_dynamics);

  compare("dynamics/mass_matrix/5", "ours", [](benchmark::State& state) {
    const Chain chain = test::paper_arm();
    DynamicsData data(chain);
    const Eigen::VectorXd q = bench_q();
    for (auto _ : state) {
      mass_matrix(chain, data, q);
      benchmark::DoNotOptimize(data.mass_matrix.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { mass_matrix(chain, data, q); });
  });
  compare("dynamics/mass_matrix/5", "kdl", [](benchmark::State& state) {
    const KDL::Chain chain = kdl_paper_arm();
    KDL::ChainDynParam param(chain, KDL::Vector::Zero());
    const KDL::JntArray q = kdl(bench_q());
    KDL::JntSpaceInertiaMatrix M(5);
    for (auto _ : state) {
      param.JntToMass(q, M);
      benchmark::DoNotOptimize(M.data.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { param.JntToMass(q, M); });
  });

  compare("dynamics/coriolis/5", "ours", [](benchmark::State& state) {
    const Chain chain = test::paper_arm();
    DynamicsData data(chain);
    const Eigen::VectorXd q = bench_q(), qd = bench_qd();
    Eigen::VectorXd c(5);
    for (auto _ : state) {
      coriolis_torques(chain, data, q, qd, c);
      benchmark::DoNotOptimize(c.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { coriolis_torques(chain, data, q, qd, c); });
  });
  compare("dynamics/coriolis/5", "kdl", [](benchmark::State& state) {
    const KDL::Chain chain = kdl_paper_arm();
    KDL::ChainDynParam param(chain, KDL::Vector::Zero());
    const KDL::JntArray q = kdl(bench_q()), qd = kdl(bench_qd());
    KDL::JntArray c(5);
    for (auto _ : state) {
      param.JntToCoriolis(q, qd, c);
      benchmark::DoNotOptimize(c.data.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { param.JntToCoriolis(q, qd, c); });
  });

  compare("dynamics/inverse_rnea/5", "ours", [](benchmark::State& state) {
    const Chain chain = test::paper_arm();
    DynamicsData data(chain);
    const Eigen::VectorXd q = bench_q(), qd = bench_qd(), qdd = -bench_qd();
    Eigen::VectorXd tau(5);
    const Eigen::Vector3d g(0, -9.81, 0);
    for (auto _ : state) {
      inverse_dynamics(chain, data, q, qd, qdd, g, tau);
      benchmark::DoNotOptimize(tau.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { inverse_dynamics(chain, data, q, qd, qdd, g, tau); });
  });
  compare("dynamics/inverse_rnea/5", "kdl", [](benchmark::State& state) {
    const KDL::Chain chain = kdl_paper_arm();
    KDL::ChainIdSolver_RNE rne(chain, KDL::Vector(0, -9.81, 0));
    const KDL::JntArray q = kdl(bench_q()), qd = kdl(bench_qd()), qdd = kdl(-bench_qd());
    KDL::JntArray tau(5);
    KDL::Wrenches f_ext(5, KDL::Wrench::Zero());
    for (auto _ : state) {
      rne.CartToJnt(q, qd, qdd, f_ext, tau);
      benchmark::DoNotOptimize(tau.data.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { rne.CartToJnt(q, qd, qdd, f_ext, tau); });
  });

  compare("dynamics/forward/5", "ours", [](benchmark::State& state) {
    const Chain chain = test::paper_arm();
    DynamicsData data(chain);
    const Eigen::VectorXd q = bench_q(), qd = bench_qd(), tau = -bench_qd();
    Eigen::VectorXd qdd(5);
    const Eigen::Vector3d g(0, -9.81, 0);
    for (auto _ : state) {
      benchmark::DoNotOptimize(forward_dynamics(chain, data, q, qd, tau, g, qdd));
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { forward_dynamics(chain, data, q, qd, tau, g, qdd); });
  });
  compare("dynamics/forward/5", "kdl", [](benchmark::State& state) {
    const KDL::Chain chain = kdl_paper_arm();
    KDL::ChainFdSolver_RNE fd(chain, KDL::Vector(0, -9.81, 0));
    const KDL::JntArray q = kdl(bench_q()), qd = kdl(bench_qd()), tau = kdl(-bench_qd());
    KDL::JntArray qdd(5);
    KDL::Wrenches f_ext(5, KDL::Wrench::Zero());
    for (auto _ : state) {
      fd.CartToJnt(q, qd, tau, f_ext, qdd);
      benchmark::DoNotOptimize(qdd.data.data());
      benchmark::ClobberMemory();
    }
    count_allocations(state, [&] { fd.CartToJnt(q, qd, tau, f_ext, qdd); });
  });
  return 0;
}();

}  // namespace
}  // namespace varm::bench
