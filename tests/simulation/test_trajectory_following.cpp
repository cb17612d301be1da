// Following a timed trajectory (simulation/trajectory_following.hpp): on
// exactly feasible quintic trajectories the feed-forward of the inverse
// dynamics makes the tracking error vanish with the step (and far below eq. 17
// alone); without feedback it still follows (inverse and forward dynamics
// agree); effort limits and the tracking tolerance decide the status.

#include "varm/simulation/trajectory_following.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// q(t) = q0 + (q1 - q0) s(t / T), s(u) = 10 u^3 - 15 u^4 + 6 u^5: at rest at both ends,
// sampled every `dt` (the last sample at T).
TimedTrajectory quintic(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1, double duration, double dt) {
  const int samples = static_cast<int>(std::ceil(duration / dt - 1e-9)) + 1;
  TimedTrajectory r;
  const Eigen::Index m = q0.size();
  r.t.resize(samples);
  r.q.resize(m, samples);
  r.qd.resize(m, samples);
  r.qdd.resize(m, samples);
  for (int s = 0; s < samples; ++s) {
    const double t = std::min(s * dt, duration), u = t / duration;
    const double p = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    const double v = (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / duration;
    const double a = (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (duration * duration);
    r.t[s] = t;
    r.q.col(s) = q0 + p * (q1 - q0);
    r.qd.col(s) = v * (q1 - q0);
    r.qdd.col(s) = a * (q1 - q0);
  }
  r.duration = duration;
  return r;
}

Eigen::VectorXd start5() { return (Eigen::VectorXd(5) << 1.2, -0.6, -0.6, -0.6, -0.6).finished(); }
Eigen::VectorXd end5() { return (Eigen::VectorXd(5) << 0.4, 0.3, -0.9, 0.5, -0.2).finished(); }

// The paper's arm (Table 1) with gains K, B on every joint.
Simulation paper_simulation(double step, double period, const Eigen::Vector3d& gravity, double k = 5, double b = 0.5) {
  SimulationOptions o;
  o.step = step;
  o.control_period = period;
  o.gravity = gravity;
  std::vector<PointRule> rules(9, PointRule::hold());
  rules.push_back(PointRule::toward_goal(0.05));
  return Simulation(PdController(VirtualArms(test::paper_arm(), test::paper_points(), Task::planar_xy()), rules,
                                 Eigen::Vector2d(0.0, 0.7),
                                 PdGains{Eigen::VectorXd::Constant(5, k), Eigen::VectorXd::Constant(5, b)}),
                    o);
}

FollowResult run(double step, double period, FollowOptions options, double duration = 1.0,
                 const Eigen::Vector3d& gravity = Eigen::Vector3d(0, -9.81, 0)) {
  options.settle_time = 0.1;
  const TrajectoryFollowing f(paper_simulation(step, period, gravity), quintic(start5(), end5(), duration, 0.01),
                              options);
  return follow(f, start5());
}

TEST(TrajectoryFollowing, ReferenceIsTheQuinticBetweenItsSamples) {
  // The quintic Hermite interpolant reproduces a quintic polynomial exactly,
  // however coarse the samples, in q, qd and qdd alike.
  const TimedTrajectory coarse = quintic(start5(), end5(), 1.0, 0.3);  // samples at 0, .3, .6, .9, 1
  const TimedTrajectory exact = quintic(start5(), end5(), 1.0, 1.0 / 7);
  Eigen::VectorXd q(5), qd(5), qdd(5);
  int cursor = 0;
  for (int s = 0; s < exact.t.size(); ++s) {
    sample_reference(coarse, exact.t[s], cursor, q, qd, qdd);
    EXPECT_LT((q - exact.q.col(s)).cwiseAbs().maxCoeff(), 1e-12) << s;
    EXPECT_LT((qd - exact.qd.col(s)).cwiseAbs().maxCoeff(), 1e-11) << s;
    EXPECT_LT((qdd - exact.qdd.col(s)).cwiseAbs().maxCoeff(), 1e-10) << s;
  }
  // Back in time too (the cursor moves back), before the start and after the end.
  sample_reference(coarse, 0.05, cursor, q, qd, qdd);
  const TimedTrajectory at = quintic(start5(), end5(), 1.0, 0.05);
  EXPECT_LT((q - at.q.col(1)).cwiseAbs().maxCoeff(), 1e-12);
  sample_reference(coarse, 2.0, cursor, q, qd, qdd);
  EXPECT_EQ(q, coarse.q.col(coarse.t.size() - 1));
  EXPECT_LT((q - end5()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(qd.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(qdd.cwiseAbs().maxCoeff(), 0.0);
  sample_reference(coarse, -1.0, cursor, q, qd, qdd);
  EXPECT_EQ(q, start5());
}

TEST(TrajectoryFollowing, FeedForwardErrorVanishesAsTheStepShrinks) {
  double previous = kInf;
  double finest = kInf;
  for (double step : {2e-3, 1e-3, 5e-4}) {
    const FollowResult r = run(step / 2, step, {});
    ASSERT_EQ(r.run.status, SimulationStatus::Followed) << step << " " << to_string(r.run.status);
    EXPECT_TRUE(r.run.reached);
    const double e = r.tracking.max_tool_error;
    // At least first order in the step (the hold of the torque), in practice second.
    EXPECT_LT(e, 0.6 * previous) << step;
    EXPECT_LE(r.tracking.max_joint_error, 1e-3);
    previous = finest = e;
  }
  EXPECT_LT(finest, 1e-5);
  // Eq. (17) alone, with the same gains and the finest step, lags far behind.
  FollowOptions pd_only;
  pd_only.feed_forward = false;
  const FollowResult lagging = run(2.5e-4, 5e-4, pd_only);
  EXPECT_GT(lagging.tracking.max_tool_error, 100 * finest);
}

TEST(TrajectoryFollowing, FeedForwardAloneFollowsFromTheStartState) {
  // No feedback at all: the inverse dynamics at the reference, integrated by
  // the forward dynamics, moves the arm along it; the error is the
  // integration's and the hold's, and shrinks with the step. (Gravity along
  // +y: the arch hangs from its base, so the open loop does not amplify them.)
  FollowOptions open_loop;
  open_loop.feedback = false;
  const Eigen::Vector3d hanging(0, 9.81, 0);
  const FollowResult coarse = run(1e-3, 2e-3, open_loop, 1.0, hanging);
  const FollowResult fine = run(2.5e-4, 5e-4, open_loop, 1.0, hanging);
  RecordProperty("open_loop_errors", std::to_string(coarse.tracking.max_tool_error) + " " +
                                         std::to_string(fine.tracking.max_tool_error));
  EXPECT_EQ(fine.run.status, SimulationStatus::Followed);
  EXPECT_LT(fine.tracking.max_tool_error, 1e-4);
  EXPECT_LT(fine.tracking.max_tool_error, 0.3 * coarse.tracking.max_tool_error);
  EXPECT_TRUE(fine.run.warnings.empty());
}

TEST(TrajectoryFollowing, AFastTrajectoryExceedsALowEffortLimit) {
  // Without gravity the torques scale as 1 / duration^2: a limit above the
  // slow run's peak is exceeded by the same path three times as fast.
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  const FollowResult slow = run(5e-4, 1e-3, {}, 3.0, none);
  ASSERT_EQ(slow.run.status, SimulationStatus::Followed);
  const double peak = slow.tracking.peak_torque.maxCoeff();
  ASSERT_GT(peak, 0);
  FollowOptions limited;
  limited.effort = Eigen::VectorXd::Constant(5, 1.5 * peak);
  limited.effort[4] = kInf;  // none on the last joint
  const FollowResult slow_limited = run(5e-4, 1e-3, limited, 3.0, none);
  EXPECT_EQ(slow_limited.run.status, SimulationStatus::Followed);
  EXPECT_TRUE(slow_limited.tracking.effort_exceeded.empty());
  const FollowResult fast = run(5e-4, 1e-3, limited, 1.0, none);
  EXPECT_EQ(fast.run.status, SimulationStatus::EffortExceeded);
  EXPECT_FALSE(fast.run.reached);
  ASSERT_FALSE(fast.tracking.effort_exceeded.empty());
  for (int j : fast.tracking.effort_exceeded) {
    EXPECT_GT(fast.tracking.peak_torque[j], limited.effort[j]);
    EXPECT_LT(j, 4);
  }
  // The torques are not clipped: the motion is still followed.
  EXPECT_LT(fast.tracking.max_tool_error, 0.01);
  // The peak per joint is that of the recorded torques.
  EXPECT_NEAR(fast.tracking.peak_torque.maxCoeff(), fast.run.trajectory.tau.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TrajectoryFollowing, TrackingToleranceDecides) {
  FollowOptions pd_only;
  pd_only.feed_forward = false;
  const FollowResult r = run(5e-4, 1e-3, pd_only);
  EXPECT_EQ(r.run.status, SimulationStatus::TrackingErrorExceeded);
  EXPECT_GT(r.tracking.max_tool_error, pd_only.tracking_tolerance);
  pd_only.tracking_tolerance = 2 * r.tracking.max_tool_error;
  EXPECT_EQ(run(5e-4, 1e-3, pd_only).run.status, SimulationStatus::Followed);
}

TEST(TrajectoryFollowing, RunCoversTheTrajectoryAndTheSettleTime) {
  const FollowResult r = run(5e-4, 1e-3, {});
  const Trajectory& tr = r.run.trajectory;
  EXPECT_EQ(r.run.periods, 1100);
  EXPECT_EQ(tr.samples, 1101);
  EXPECT_NEAR(tr.t[tr.samples - 1], 1.1, 1e-9);
  EXPECT_EQ(r.tracking.q_ref.cols(), tr.samples);
  EXPECT_LT((r.tracking.q_ref.col(tr.samples - 1) - end5()).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((r.run.final_q - end5()).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LE(r.tracking.tool_error.maxCoeff(), r.tracking.max_tool_error);
  EXPECT_EQ(r.tracking.tool_error.maxCoeff(), r.tracking.max_tool_error);
  EXPECT_TRUE(std::isfinite(r.run.energy_error));  // checked every period
}

TEST(TrajectoryFollowing, GainsBelowTheGravityStiffnessAreWarnedOf) {
  // Eq. (17') linearised: M e'' + B e' + (K + dg/dq) e = 0. The paper's arm
  // raised against gravity has a negative dg/dq of some N m/rad: K = 0.2
  // cannot hold it, K = 200 can.
  auto warned = [](double k) {
    FollowOptions o;
    o.settle_time = 0.1;
    o.gravity_at_measured = false;  // gravity's stiffness against the gains alone
    const TrajectoryFollowing f(paper_simulation(5e-4, 1e-3, Eigen::Vector3d(0, -9.81, 0), k, 0.5),
                                quintic(start5(), end5(), 1.0, 0.01), o);
    const FollowResult r = follow(f, start5());
    bool any = false;
    for (const std::string& w : r.run.warnings) any = any || w.find("K_j + dg/dq") != std::string::npos;
    EXPECT_EQ(any, !(r.tracking.gravity_margin > 0)) << k;
    return any;
  };
  EXPECT_TRUE(warned(0.2));
  EXPECT_FALSE(warned(200));
}

// With the feed-forward's gravity taken where the arm is, gravity's stiffness
// no longer acts on the error: gains too low to hold the raised arm against
// it with the reference's gravity (warned of above) follow it closely.
TEST(TrajectoryFollowing, GravityCompensatedAtTheMeasuredConfigurationNeedsNoStiffGains) {
  // Started 0.02 rad off the reference, gains below gravity's stiffness:
  // with the reference's gravity the error grows (K + dg/dq < 0), with the
  // measured configuration's it does not (K > 0 alone acts on it).
  auto run = [](bool measured) {
    FollowOptions o;
    o.settle_time = 0.1;
    o.gravity_at_measured = measured;
    const TrajectoryFollowing f(paper_simulation(5e-4, 1e-3, Eigen::Vector3d(0, -9.81, 0), 0.2, 0.5),
                                quintic(start5(), end5(), 1.0, 0.01), o);
    Eigen::VectorXd off = start5();
    off[1] += 0.02;
    return follow(f, off);
  };
  const FollowResult at_reference = run(false), at_measured = run(true);
  EXPECT_TRUE(at_measured.tracking.gravity_at_measured);
  EXPECT_FALSE(at_reference.tracking.gravity_at_measured);
  for (const std::string& w : at_measured.run.warnings) EXPECT_EQ(w.find("K_j + dg/dq"), std::string::npos) << w;
  EXPECT_FALSE(std::isfinite(at_measured.tracking.gravity_margin));  // not evaluated: nothing to hold against
  // The inertial coupling may move the offset between joints, not grow it much.
  EXPECT_LT(at_measured.tracking.max_joint_error, 1.5 * 0.02);
  EXPECT_GT(at_reference.tracking.max_joint_error, 2 * at_measured.tracking.max_joint_error);
}

TEST(TrajectoryFollowing, TheClearanceIsCheckedAlongTheExecutedMotion) {
  // A circle where the trajectory's last pose puts the tip: a collision, found
  // by the checks of simulate (between integration steps too), the run ends there.
  const VirtualArms arms(test::paper_arm(), test::paper_points(), Task::planar_xy());
  KinematicsData kin(arms);
  compute_positions(arms, end5(), kin);
  const Eigen::Vector2d tip = kin.tip.translation().head<2>();
  auto among = [&](const Eigen::Vector2d& centre) {
    SimulationObstacles scene;
    scene.obstacles = Obstacles({Obstacle::circle(centre, 0.05)});
    scene.avoid = false;
    const Simulation plain = paper_simulation(5e-4, 1e-3, Eigen::Vector3d::Zero());
    FollowOptions o;
    o.settle_time = 0.1;
    return follow(TrajectoryFollowing(Simulation(plain.controller(), plain.options(), scene),
                                      quintic(start5(), end5(), 1.0, 0.01), o),
                  start5());
  };
  const FollowResult hit = among(tip);
  EXPECT_EQ(hit.run.status, SimulationStatus::Collision);
  EXPECT_LE(hit.run.min_clearance, 0.0);
  EXPECT_LT(hit.run.time, 1.0);
  const FollowResult clear = among(tip + Eigen::Vector2d(0, 3));
  EXPECT_EQ(clear.run.status, SimulationStatus::Followed);
  EXPECT_GT(clear.run.min_clearance, 0.0);
}

TEST(TrajectoryFollowing, AllocationsDoNotGrowWithTheRun) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  auto count = [](double duration) {
    const TrajectoryFollowing f(paper_simulation(5e-4, 1e-3, Eigen::Vector3d::Zero()),
                                quintic(start5(), end5(), duration, 0.01), FollowOptions{});
    test::AllocationCounter counter;
    const FollowResult r = follow(f, start5());
    EXPECT_EQ(r.run.status, SimulationStatus::Followed);
    return counter.count();
  };
  EXPECT_EQ(count(0.5), count(1.0));  // a control period allocates nothing
}

TEST(TrajectoryFollowing, InvalidReferencesAndOptionsAreInputErrors) {
  const Simulation sim = paper_simulation(5e-4, 1e-3, Eigen::Vector3d::Zero());
  const TimedTrajectory good = quintic(start5(), end5(), 1.0, 0.1);
  auto refused = [&](TimedTrajectory r, FollowOptions o, const std::string& field) {
    try {
      const TrajectoryFollowing f(sim, std::move(r), o);
      (void)f;
      ADD_FAILURE() << "accepted; expected " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(field + ":", 0), 0u) << e.what();
    }
  };
  TimedTrajectory r = good;
  r.t[3] = r.t[2];
  refused(r, {}, "follow.t");
  r = good;
  r.t.array() += 0.5;
  refused(r, {}, "follow.t");
  r = good;
  r.t[4] = std::nan("");
  refused(r, {}, "follow.t");
  r = good;
  r.q.conservativeResize(4, r.q.cols());
  refused(r, {}, "follow.q");
  r = good;
  r.qdd(2, 5) = kInf;
  refused(r, {}, "follow.qdd");
  r = good;
  r.qd.conservativeResize(5, r.qd.cols() - 1);
  refused(r, {}, "follow.qd");
  refused(TimedTrajectory{}, {}, "follow.t");
  FollowOptions o;
  o.settle_time = -1;
  refused(good, o, "follow.settle_time");
  o = {};
  o.tracking_tolerance = 0;
  refused(good, o, "follow.tracking_tolerance");
  o = {};
  o.effort = Eigen::VectorXd::Ones(4);
  refused(good, o, "follow.effort");
  o.effort = Eigen::VectorXd::Ones(5);
  o.effort[2] = 0;
  refused(good, o, "follow.effort[3]");
  o = {};
  o.settle_time = 1e5;  // 10^8 periods of 1 ms
  refused(good, o, "follow.duration");
  // The start: as simulate's.
  const TrajectoryFollowing f(sim, good);
  EXPECT_THROW(follow(f, Eigen::VectorXd::Zero(4)), InputError);
}

}  // namespace
}  // namespace varm
