#include "varm/simulation.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

double total_energy(const Chain& chain, DynamicsData& data, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& qd, const Eigen::Vector3d& gravity) {
  return kinetic_energy(chain, data, q, qd) + potential_energy(chain, q, gravity);
}

// The paper's arm with the points of Fig. 4a, holding them, end-point to a goal.
Simulation paper_simulation(const SimulationOptions& options = {}) {
  std::vector<PointRule> rules(9, PointRule::hold());
  rules.push_back(PointRule::toward_goal(0.05, 100));
  const Eigen::VectorXd k = (Eigen::VectorXd(5) << 80, 60, 40, 20, 10).finished();
  return Simulation(PdController(VirtualArms(test::paper_arm(), test::paper_points(), Task::planar_xy()),
                                 rules, Eigen::Vector2d(0.0, 0.7), PdGains{k, k / 10}),
                    options);
}

Eigen::VectorXd paper_start() { return (Eigen::VectorXd(5) << 1.2, -0.6, -0.6, -0.6, -0.6).finished(); }

TEST(Simulation, FreeMotionConservesEnergy) {
  // No torque: total energy constant to 1e-6 relative over 10 s, with and without gravity.
  std::mt19937 rng(21);
  const Chain chain = test::paper_arm();
  for (const Eigen::Vector3d& gravity : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, -9.81, 0)}) {
    DynamicsData dyn(chain), energy_data(chain);
    Rk4Data rk4(5);
    Eigen::VectorXd q = test::random_q(rng, 5), qd = test::random_q(rng, 5, 2.0);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(5);
    const double e0 = total_energy(chain, energy_data, q, qd, gravity);
    const double scale = std::abs(e0) + kinetic_energy(chain, energy_data, q, qd);
    double worst = 0;
    const double h = 0.0005;
    for (int s = 0; s < 20000; ++s) {
      ASSERT_TRUE(rk4_step(chain, dyn, rk4, tau, gravity, h, q, qd));
      if (s % 100 == 99)
        worst = std::max(worst, std::abs(total_energy(chain, energy_data, q, qd, gravity) - e0));
    }
    EXPECT_LT(worst / scale, 1e-6) << "gravity " << gravity.transpose();
    EXPECT_GT(qd.norm(), 0.1);  // it really moved
  }
}

TEST(Simulation, DampingNeverIncreasesEnergy) {
  std::mt19937 rng(22);
  const Chain chain = test::paper_arm();
  DynamicsData dyn(chain), energy_data(chain);
  Rk4Data rk4(5);
  Eigen::VectorXd q = test::random_q(rng, 5), qd = test::random_q(rng, 5, 3.0), tau(5);
  const Eigen::VectorXd b = (Eigen::VectorXd(5) << 0.8, 0.6, 0.4, 0.2, 0.1).finished();
  const Eigen::Vector3d g = Eigen::Vector3d::Zero();
  double e = total_energy(chain, energy_data, q, qd, g);
  const double e0 = e;
  for (int s = 0; s < 10000; ++s) {
    tau = -b.cwiseProduct(qd);
    ASSERT_TRUE(rk4_step(chain, dyn, rk4, tau, g, 0.0005, q, qd));
    const double next = total_energy(chain, energy_data, q, qd, g);
    ASSERT_LE(next, e + 1e-14 * e0) << "step " << s;
    e = next;
  }
  EXPECT_LT(e, 0.5 * e0);  // and it did dissipate
}

TEST(Simulation, Rk4IsFourthOrder) {
  // Halving h divides the error at t = 0.5 s by about 2^4 = 16.
  const Chain chain = test::paper_arm();
  DynamicsData dyn(chain);
  Rk4Data rk4(5);
  const Eigen::VectorXd tau = (Eigen::VectorXd(5) << 0.5, -0.2, 0.1, 0.05, -0.02).finished();
  const Eigen::Vector3d g(0, -9.81, 0);
  auto run = [&](int steps) {
    Eigen::VectorXd q = paper_start(), qd = Eigen::VectorXd::Zero(5);
    for (int s = 0; s < steps; ++s) rk4_step(chain, dyn, rk4, tau, g, 0.5 / steps, q, qd);
    return q;
  };
  const Eigen::VectorXd reference = run(4096);
  const double e1 = (run(64) - reference).norm(), e2 = (run(128) - reference).norm();
  EXPECT_GT(e1 / e2, 12.0);
  EXPECT_LT(e1 / e2, 20.0);
}

TEST(Simulation, OneControlPeriodAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const Simulation sim = paper_simulation();
  SimulationData data(sim);
  reset(sim, data, paper_start());
  ASSERT_TRUE(control_period(sim, data));  // warm up
  test::AllocationCounter counter;
  const bool ok = control_period(sim, data);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_NEAR(data.t, 2 * sim.options().control_period, 1e-15);
}

TEST(Simulation, TorqueIsHeldOverTheControlPeriod) {
  // Integrating one period in one call equals integrating its steps with the same tau.
  SimulationOptions o;
  o.step = 0.001;
  o.control_period = 0.004;
  const Simulation sim = paper_simulation(o);
  ASSERT_EQ(sim.steps_per_period(), 4);
  SimulationData data(sim);
  reset(sim, data, paper_start());
  update_control(sim, data);
  const Eigen::VectorXd tau = data.tau;
  EXPECT_GT(tau.norm(), 0.0);
  Eigen::VectorXd q = data.q, qd = data.qd;
  DynamicsData dyn(sim.chain());
  Rk4Data rk4(5);
  for (int s = 0; s < 4; ++s) rk4_step(sim.chain(), dyn, rk4, tau, o.gravity, o.step, q, qd);
  ASSERT_TRUE(integrate_period(sim, data));
  EXPECT_EQ((data.q - q).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((data.qd - qd).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Simulation, HalvingTheIntegrationStepBarelyChangesTheRun) {
  // Same control period, held torques: only the RK4 error differs, O(h^4).
  SimulationOptions fine, coarse;
  fine.duration = coarse.duration = 1.0;
  fine.step = 0.00025;
  const SimulationResult a = simulate(paper_simulation(coarse), paper_start());
  const SimulationResult b = simulate(paper_simulation(fine), paper_start());
  ASSERT_EQ(a.trajectory.samples, b.trajectory.samples);
  const double moved = (a.final_q - paper_start()).norm();
  EXPECT_GT(moved, 0.1);
  EXPECT_LT((a.trajectory.q - b.trajectory.q).cwiseAbs().maxCoeff(), 1e-6 * moved);
}

TEST(Simulation, ReachesTheGoalAndComesToRest) {
  const Simulation sim = paper_simulation();
  const SimulationResult r = simulate(sim, paper_start());
  EXPECT_EQ(r.status, SimulationStatus::GoalReached);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.end_error, sim.options().tolerance);
  EXPECT_LE(r.trajectory.qd.col(r.trajectory.samples - 1).cwiseAbs().maxCoeff(), sim.options().rest_speed);
  EXPECT_GE(r.time, r.time_to_goal);
  EXPECT_GT(r.time_to_goal, 0.0);
  // One sample per control period, the last at the end.
  EXPECT_EQ(r.trajectory.samples, r.periods + 1);
  EXPECT_NEAR(r.trajectory.t[r.trajectory.samples - 1], r.time, 1e-12);
  EXPECT_TRUE(r.trajectory.q.allFinite() && r.trajectory.tau.allFinite());
  EXPECT_NEAR(r.peak_torque, r.trajectory.tau.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Simulation, TimeLimitEndsTheRun) {
  SimulationOptions o;
  o.duration = 0.1;
  const Simulation sim = paper_simulation(o);
  const SimulationResult r = simulate(sim, paper_start());
  EXPECT_EQ(r.status, SimulationStatus::TimeLimit);
  EXPECT_FALSE(r.reached);
  EXPECT_NEAR(r.time, 0.1, 1e-9);
  EXPECT_LT(r.end_error, r.start_error);  // on its way
}

TEST(Simulation, SingularMassMatrixIsANumericalFailure) {
  std::vector<PlanarLink> links(3, {0.4, 0.5, 0.2, 0.0067});
  links.back() = {0.4, 0.0, 0.0, 0.0};
  const Eigen::VectorXd g = Eigen::VectorXd::Ones(3);
  const Simulation sim(PdController(VirtualArms(make_planar_chain(links), {}, Task::planar_xy()),
                                    {PointRule::toward_goal(0.05)}, Eigen::Vector2d(0.5, 0.5),
                                    PdGains{g, g}),
                       SimulationOptions{});
  const SimulationResult r = simulate(sim, Eigen::VectorXd::Constant(3, 0.3));
  EXPECT_EQ(r.status, SimulationStatus::NumericalFailure);
  EXPECT_EQ(to_string(r.status), "numerical failure");
  EXPECT_TRUE(r.final_q.allFinite());
}

TEST(Simulation, InvalidOptionsAreInputErrors) {
  auto message = [](const SimulationOptions& o) {
    try {
      paper_simulation(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SimulationOptions o;
  o.control_period = 0.00125;  // 2.5 steps of 0.5 ms
  EXPECT_NE(message(o).find("simulation.control_period"), std::string::npos);
  o = {};
  o.step = -1;
  EXPECT_NE(message(o).find("simulation.step"), std::string::npos);
  o = {};
  o.duration = std::nan("");
  EXPECT_NE(message(o).find("simulation.duration"), std::string::npos);
  o = {};
  o.gravity.x() = INFINITY;
  EXPECT_NE(message(o).find("simulation.gravity"), std::string::npos);
}

}  // namespace
}  // namespace varm
