#include "varm/simulation/simulation.hpp"

#include <cmath>
#include <random>
#include <tuple>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "support/sanitize.hpp"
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
#ifdef VARM_SANITIZE
    const int steps = 5000;  // 2.5 s under ASan + UBSan: the same RK4 step; Release integrates 10 s
#else
    const int steps = 20000;
#endif
    for (int s = 0; s < steps; ++s) {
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
  ASSERT_EQ(control_period(sim, data), PeriodOutcome::Ok);  // warm up
  test::AllocationCounter counter;
  const PeriodOutcome ok = control_period(sim, data);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ok, PeriodOutcome::Ok);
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
  ASSERT_EQ(integrate_period(sim, data), PeriodOutcome::Ok);
  EXPECT_EQ((data.q - q).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ((data.qd - qd).cwiseAbs().maxCoeff(), 0.0);
}

TEST(Simulation, AfterAResetAndAfterEachPeriodTheDynamicsHoldTheMassMatrixAtQ) {
  // What `varm react` re-derives its gains from every period (react_run.cpp).
  const Simulation sim = paper_simulation();
  SimulationData data(sim);
  DynamicsData fresh(sim.chain());
  reset(sim, data, paper_start());
  for (int period = 0; period < 20; ++period) {
    mass_matrix(sim.chain(), fresh, data.q);
    EXPECT_EQ((data.dynamics.mass_matrix - fresh.mass_matrix).cwiseAbs().maxCoeff(), 0.0) << "period " << period;
    ASSERT_EQ(control_period(sim, data), PeriodOutcome::Ok) << "period " << period;
  }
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

// The arm of issue 12: eight unequal links, masses 1.0 ... 0.1 kg, gains
// k = 80 ... 2, b = 8 ... 0.2, the joints' points holding, end-point to (0.3, 1.0).
Simulation eight_link_simulation(const SimulationOptions& options = {}) {
  const double lengths[8] = {0.3, 0.25, 0.2, 0.18, 0.15, 0.12, 0.1, 0.08};
  std::vector<PlanarLink> links;
  Eigen::VectorXd k(8), b(8);
  for (int j = 0; j < 8; ++j) {
    const double mass = 1.0 - 0.9 * j / 7.0, l = lengths[j];
    links.push_back({l, mass, l / 2, mass * l * l / 12});
    k[j] = 80 - 78.0 * j / 7.0;
    b[j] = 8 - 7.8 * j / 7.0;
  }
  std::vector<PointSpec> points;
  for (int j = 2; j <= 8; ++j) points.push_back(PointSpec::on_joint(j));
  std::vector<PointRule> rules(7, PointRule::hold());
  rules.push_back(PointRule::toward_goal(0.05));
  return Simulation(PdController(VirtualArms(make_planar_chain(links), points, Task::planar_xy()), rules,
                                 Eigen::Vector2d(0.3, 1.0), PdGains{k, b}),
                    options);
}

TEST(SimulationAccuracy, RunawayEightLinkArmIsInaccurateNotReached) {
  const Simulation sim = eight_link_simulation();
  const SimulationResult r = simulate(sim, Eigen::VectorXd::Constant(8, 0.3));
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.status, SimulationStatus::Inaccurate);
  EXPECT_EQ(to_string(r.status), "inaccurate");
  // It ends before the motion gets absurd: no step far beyond the limit.
  EXPECT_LT(r.peak_speed * sim.options().step, 4 * sim.options().max_joint_motion);
  EXPECT_TRUE(r.max_joint_motion > sim.options().max_joint_motion ||
              r.energy_error > sim.options().energy_tolerance);
  EXPECT_TRUE(r.final_q.allFinite());
  // The stability rule saw it coming.
  EXPECT_FALSE(r.warnings.empty());
}

TEST(SimulationAccuracy, ReachedRunsAreConfirmedByAFinerIntegration) {
  // Property over random arms and gains (stable and not): whenever a run
  // reports "goal reached", its checks held at every step, and the same run
  // integrated with a quarter of the step (same control period, so the same
  // law) follows it closely. Runs that fail the check must exist too.
  std::mt19937 rng(1212);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int reached = 0, refused = 0;
  // Runs that reached and were compared with the finer integration.
  const int kReached = test::sized(5, 2);
#ifdef VARM_SANITIZE
  // Under ASan + UBSan (the slowest test there: minutes, against seconds in
  // Release) the seeded trials stop once the counts checked below are met: a
  // prefix of the same runs, each checked as in Release, two of them compared.
  const auto enough = [&] { return reached >= kReached && refused >= 1; };
#else
  const auto enough = [] { return false; };
#endif
  for (int trial = 0; trial < 30 && !enough(); ++trial) {
    const int m = 3 + trial % 4;
    std::vector<PlanarLink> links;
    double reach = 0;
    for (int j = 0; j < m; ++j) {
      const double l = 0.1 + 0.3 * unit(rng), mass = 0.05 + unit(rng);
      links.push_back({l, mass, l * (0.3 + 0.4 * unit(rng)), mass * l * l * (0.02 + 0.1 * unit(rng))});
      reach += l;
    }
    const Chain chain = make_planar_chain(links);
    const Eigen::VectorXd start = test::random_q(rng, m, 1.0);
    // B proportional to diag(M) at the start, scaled to a damping margin
    // Tc lambda_max(M^-1 B) from 0.05 to 4 (the rule: stable below 2);
    // K_j / B_j from 5 to 30 1/s.
    DynamicsData dyn(chain);
    mass_matrix(chain, dyn, start);
    const Eigen::VectorXd b0 = dyn.mass_matrix.diagonal();
    const Eigen::MatrixXd b0_matrix = b0.asDiagonal();
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(b0_matrix, dyn.mass_matrix, Eigen::EigenvaluesOnly);
    const double margin = std::pow(10.0, -1.3 + 1.9 * unit(rng));
    const Eigen::VectorXd b = margin * b0 / (0.001 * eig.eigenvalues().maxCoeff());
    Eigen::VectorXd k(m);
    for (int j = 0; j < m; ++j) k[j] = b[j] * std::pow(10.0, 0.7 + 0.8 * unit(rng));
    std::vector<PointSpec> points;
    for (int j = 2; j <= m; ++j) points.push_back(PointSpec::on_joint(j));
    std::vector<PointRule> rules(static_cast<size_t>(m - 1), PointRule::hold());
    rules.push_back(PointRule::toward_goal(0.05, 100));
    const double angle = 2 * M_PI * unit(rng), radius = reach * (0.3 + 0.5 * unit(rng));
    const Eigen::Vector2d goal(radius * std::cos(angle), radius * std::sin(angle));
    SimulationOptions coarse, fine;
    coarse.duration = fine.duration = 4.0;
    fine.step = coarse.step / 4;
    const PdController controller(VirtualArms(chain, points, Task::planar_xy()), rules, goal, PdGains{k, b});
    const SimulationResult a = simulate(Simulation(controller, coarse), start);
    if (a.status == SimulationStatus::Inaccurate) ++refused;
    if (!a.reached) continue;
    ++reached;
    EXPECT_LE(a.energy_error, coarse.energy_tolerance) << "trial " << trial;
    EXPECT_LE(a.max_joint_motion, coarse.max_joint_motion) << "trial " << trial;
    const SimulationResult f = simulate(Simulation(controller, fine), start);
    const int common = std::min(a.trajectory.samples, f.trajectory.samples);
    const double gap = (a.trajectory.q.leftCols(common) - f.trajectory.q.leftCols(common)).cwiseAbs().maxCoeff();
    EXPECT_LT(gap, 1e-3) << "trial " << trial << ": reached, but a finer integration differs by " << gap
                         << " rad (peak speed " << a.peak_speed << " rad/s)";
  }
  EXPECT_GE(reached, kReached);
  EXPECT_GE(refused, 1);
}

TEST(SimulationAccuracy, StabilityRulePredictsTheHeldPdLaw) {
  // One link: near its goal the held law is the scalar case of the rule,
  // stable exactly when b Tc / I < 2 and k Tc / b < 2 (I about the joint).
  const PlanarLink link{0.5, 1.0, 0.25, 0.02};
  const double inertia = link.inertia + link.mass * link.com * link.com, tc = 0.001;
  // 25 mm away, within the rule's step: the law is linear from the start.
  const Eigen::Vector2d goal(0.5 * std::cos(0.05), 0.5 * std::sin(0.05));
  auto run = [&](double k, double b) {
    const Simulation sim(PdController(VirtualArms(make_planar_chain({link}), {}, Task::planar_xy()),
                                      {PointRule::toward_goal(0.05)}, goal,
                                      PdGains{Eigen::VectorXd::Constant(1, k), Eigen::VectorXd::Constant(1, b)}),
                         SimulationOptions{});
    const StabilityMargins margins = stability_margins(sim, Eigen::VectorXd::Zero(1));
    EXPECT_NEAR(margins.damping, b * tc / inertia, 1e-9);
    EXPECT_NEAR(margins.stiffness, k * tc / b, 1e-12);
    return std::make_pair(simulate(sim, Eigen::VectorXd::Zero(1)), stability_warnings(sim, Eigen::VectorXd::Zero(1)));
  };
  const double b_edge = 2 * inertia / tc;
  // (k Tc / b, b / b_edge): each rule just kept and just broken.
  for (const auto& [ratio, b_share, stable] : {std::tuple{0.5, 0.9, true}, std::tuple{0.5, 1.1, false},
                                               std::tuple{1.8, 0.3, true}, std::tuple{2.2, 0.3, false}}) {
    const double b = b_share * b_edge, k = ratio * b / tc;
    const auto [r, warnings] = run(k, b);
    EXPECT_EQ(r.reached, stable) << "k " << k << " b " << b << ": " << to_string(r.status);
    bool predicted = false;
    for (const std::string& w : warnings) predicted = predicted || w.find("predicted to be unstable") != std::string::npos;
    EXPECT_EQ(predicted, !stable) << "k " << k << " b " << b;
  }
}

TEST(SimulationAccuracy, InvalidCheckOptionsAreInputErrors) {
  SimulationOptions o;
  o.energy_tolerance = 0;
  EXPECT_THROW(paper_simulation(o), InputError);
  o = {};
  o.max_joint_motion = -1;
  EXPECT_THROW(paper_simulation(o), InputError);
}

// --- Obstacles -----------------------------------------------------------

Simulation paper_among(const Obstacles& obstacles, bool avoid, const Eigen::Vector2d& goal,
                       const SimulationOptions& options = {}) {
  std::vector<PointRule> rules(9, PointRule::hold());
  rules.push_back(PointRule::toward_goal(0.05, 100));
  const Eigen::VectorXd k = (Eigen::VectorXd(5) << 80, 60, 40, 20, 10).finished();
  SimulationObstacles scene;
  scene.obstacles = obstacles;
  scene.avoid = avoid;
  return Simulation(PdController(VirtualArms(test::paper_arm(), test::paper_points(), Task::planar_xy()), rules,
                                 goal, PdGains{k, k / 10}),
                    options, scene);
}

Obstacles one_circle(const Eigen::Vector2d& c, double r) { return Obstacles({Obstacle::circle(c, r)}); }

TEST(SimulationObstacles, AvoidsACircleThatTheStraightPdRunHits) {
  // Fig. 6a's start and goal and its lower circle, which the arm's tip runs
  // into when the rules (hold, end-point to the goal) drive it.
  const Obstacles circle = one_circle({0.6, 1.05}, 0.12);
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(5, 0.3);
  const Simulation straight = paper_among(circle, false, {0.3, 1.4});
  const SimulationResult hit = simulate(straight, start);
  EXPECT_EQ(hit.status, SimulationStatus::Collision);
  EXPECT_LE(hit.min_clearance, 0.0);
  EXPECT_EQ(hit.nearest.obstacle, 0);
  const Simulation avoiding = paper_among(circle, true, {0.3, 1.4});
  const SimulationResult r = simulate(avoiding, start);
  EXPECT_EQ(r.status, SimulationStatus::GoalReached) << to_string(r.status);
  EXPECT_GT(r.min_clearance, 0.0);
  // The reported clearance bounds that of every sample from below.
  KinematicsData kin(avoiding.arms());
  for (int s = 0; s < r.trajectory.samples; ++s) {
    compute_positions(avoiding.arms(), r.trajectory.q.col(s), kin);
    ASSERT_GE(clearance(avoiding.arms(), circle, kin, avoiding.collision_options()), r.min_clearance) << s;
  }
}

TEST(SimulationObstacles, NothingSlipsBetweenIntegrationSteps) {
  // A fast link swept across a thin segment: the samples may lie on either
  // side of it, but the bound between them still finds the collision.
  const Obstacles obstacles({Obstacle::segment(Eigen::Vector2d(0.5 * std::cos(0.8), 0.5 * std::sin(0.8)),
                                                Eigen::Vector2d(0.9 * std::cos(0.8), 0.9 * std::sin(0.8)))});
  const PlanarLink link{1.0, 1.0, 0.5, 0.08};
  SimulationObstacles scene;
  scene.obstacles = obstacles;
  scene.avoid = false;
  const Simulation sim(PdController(VirtualArms(make_planar_chain({link}), {}, Task::planar_xy()),
                                    {PointRule::toward_goal(0.5)}, Eigen::Vector2d(0, 1),
                                    PdGains{Eigen::VectorXd::Constant(1, 40), Eigen::VectorXd::Constant(1, 2)}),
                       SimulationOptions{}, scene);
  const SimulationResult r = simulate(sim, Eigen::VectorXd::Zero(1));
  EXPECT_EQ(r.status, SimulationStatus::Collision);
  EXPECT_FALSE(r.reached);
  EXPECT_LT(r.trajectory.q(0, r.trajectory.samples - 1), 0.8 + 0.05);
}

TEST(SimulationObstacles, StartInCollisionIsRefused) {
  const Simulation sim = paper_among(one_circle({0.4, 0.4}, 0.2), true, {0.0, 0.7});
  EXPECT_THROW(simulate(sim, paper_start()), InputError);
}

TEST(SimulationObstacles, AControlPeriodAmongObstaclesAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const Simulation sim = paper_among(one_circle({0.6, 1.05}, 0.12), true, {0.3, 1.4});
  SimulationData data(sim);
  reset(sim, data, Eigen::VectorXd::Constant(5, 0.3));
  ASSERT_EQ(control_period(sim, data), PeriodOutcome::Ok);  // warm up
  test::AllocationCounter counter;
  const PeriodOutcome ok = control_period(sim, data);
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(ok, PeriodOutcome::Ok);
}

}  // namespace
}  // namespace varm
