// Path shortening: properties that must hold for any input path that passes
// the final check: the result passes it too, starts and ends where the input
// does, is never worse in the objective, and is the same for the same seed.

#include "varm/planning/path_shortening.hpp"

#include <chrono>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "../../src/planning/unit_random.hpp"
#include "support/alloc_counter.hpp"
#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/rrt_connect.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

// The planners' uniform numbers are the standard library's, drawn for
// drawn (the same seed gives the same shortening as before), in [0, 1).
TEST(PathShortening, UnitRandomIsTheStandardUniformDistribution) {
  std::mt19937 a(7), b(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const double u = detail::unit_random(a);
    EXPECT_EQ(u, unit(b)) << i;
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

// Attempts, not time, end the runs of these tests (so they are repeatable).
ShorteningOptions by_attempts(int attempts, unsigned seed = 1) {
  ShorteningOptions o;
  o.max_attempts = attempts;
  o.stall_gain = 0.0;
  o.seed = seed;
  return o;
}

void expect_valid_shortening(const VirtualArms& arms, const Obstacles& obs, const std::vector<Eigen::VectorXd>& in,
                             const ShorteningResult& r, const ShorteningOptions& o) {
  ASSERT_FALSE(r.path.empty());
  EXPECT_EQ(r.path.front(), in.front());
  EXPECT_EQ(r.path.back(), in.back());
  EXPECT_TRUE(check_path(arms, obs, r.path, o.check).collision_free);
  const double before = shortening_objective(arms, in, o), after = shortening_objective(arms, r.path, o);
  EXPECT_LE(after, before + 1e-9);
  EXPECT_NEAR(r.objective_before, before, 1e-9 * (1 + before));
  EXPECT_NEAR(r.objective_after, after, 1e-9 * (1 + after));
  EXPECT_LE(r.objective_after, r.objective_before);
  // issue 26 item 6: never longer in joint space either.
  const double joint_in = joint_path_length(in);
  EXPECT_LE(joint_path_length(r.path), joint_in * (1 + 1e-12));
  EXPECT_NEAR(r.joint_length_before, joint_in, 1e-12 * (1 + joint_in));
  EXPECT_NEAR(r.joint_length_after, joint_path_length(r.path), 1e-12 * (1 + joint_in));
  ShorteningOptions trace = o;
  trace.joint_weight = 0.0;
  EXPECT_NEAR(r.end_length_after, shortening_objective(arms, r.path, trace), 1e-9 * (1 + after));
  if (r.status == ShorteningStatus::Unchanged) {
    EXPECT_EQ(r.path, in);
  }
}

TEST(PathShortening, TheLocalPlannersPathsGetShorterAndStillPassTheCheck) {
  for (const test::PlanningScene& s : {test::easy_scene(), test::deadlock_scene()}) {
    const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
    ASSERT_GE(local.path.size(), 3u);
    ASSERT_TRUE(local.check.collision_free);  // also true for the deadlock's partial path
    const ShorteningOptions o = by_attempts(400);
    const ShorteningResult r = shorten_path(s.arms, s.obstacles, local.path, o);
    EXPECT_EQ(r.status, ShorteningStatus::Shortened);
    EXPECT_GT(r.accepted, 0);
    EXPECT_EQ(r.attempts, 400);
    EXPECT_LT(r.objective_after, r.objective_before);
    expect_valid_shortening(s.arms, s.obstacles, local.path, r, o);
    // The metric of the benchmark (end-point trace at 2 mm) goes down too.
    EXPECT_LT(end_point_path_length(s.arms, r.path), end_point_path_length(s.arms, local.path));
  }
}

TEST(PathShortening, ASparsePathWithLongPiecesStaysValid) {
  // Few waypoints and long straight pieces, as a global planner returns
  // (OMPL itself is left out: the sanitizer pass cannot run it): every 40th
  // waypoint of the local planner's path, or denser until the check passes.
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached());
  const ShorteningOptions base;
  std::vector<Eigen::VectorXd> sparse;
  for (size_t every = 40; every >= 2; every /= 2) {
    sparse.clear();
    for (size_t w = 0; w < local.path.size(); w += every) sparse.push_back(local.path[w]);
    if (sparse.back() != local.path.back()) sparse.push_back(local.path.back());
    if (check_path(s.arms, s.obstacles, sparse, base.check).collision_free) break;
  }
  ASSERT_TRUE(check_path(s.arms, s.obstacles, sparse, base.check).collision_free);
  ASSERT_GE(sparse.size(), 3u);
  for (unsigned seed : {1u, 2u, 3u}) {
    const ShorteningOptions o = by_attempts(300, seed);
    expect_valid_shortening(s.arms, s.obstacles, sparse, shorten_path(s.arms, s.obstacles, sparse, o), o);
  }
}

TEST(PathShortening, ZigZagsInFreeSpaceAreRemoved) {
  // A straight joint motion with noise added to every waypoint, with an
  // obstacle in the scene: the result is valid and shorter in the objective.
  test::PlanningScene s = test::easy_scene();
  s.obstacles = Obstacles({Obstacle::circle({-0.3, 1.2}, 0.2)});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.02);
  Eigen::VectorXd goal(5);
  goal << 0.6, 0.5, 0.2, 0.1, 0.3;
  int shortened = 0, valid = 0;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Eigen::VectorXd> path;
    for (int w = 0; w <= 30; ++w) {
      Eigen::VectorXd q = s.start + (goal - s.start) * (w / 30.0);
      if (w > 0 && w < 30)
        for (int k = 0; k < 5; ++k) q[k] += noise(rng);
      path.push_back(q);
    }
    const ShorteningOptions o = by_attempts(300, static_cast<unsigned>(trial + 1));
    if (!check_path(s.arms, s.obstacles, path, o.check).collision_free) continue;
    ++valid;
    const ShorteningResult r = shorten_path(s.arms, s.obstacles, path, o);
    expect_valid_shortening(s.arms, s.obstacles, path, r, o);
    if (r.objective_after < 0.95 * r.objective_before) ++shortened;
  }
  EXPECT_GE(valid, 4);
  EXPECT_EQ(shortened, valid);
}

// issue 26 item 6: the shortening shortens the joint-space path too, never
// lengthens it. A straight joint motion is the shortest in joint space, but
// its end-point trace is an arc: pulls that straighten the arc would lengthen
// the joints' path (the old shortening took them); none may. And a wrist
// that turns out and back while the end-point stays (a last link of zero
// length, the planar picture of a roll about the tool axis) is removed.
TEST(PathShortening, TheJointLengthNeverGrowsAndANeedlessWristTurnGoes) {
  const Obstacles none;
  const VirtualArms arms(test::planar_arm(3, 0.5), {}, Task::planar_xy());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd a(3), b(3);
    for (int k = 0; k < 3; ++k) a[k] = u(rng), b[k] = u(rng);
    const std::vector<Eigen::VectorXd> straight = {a, b};
    for (unsigned seed : {1u, 2u}) {
      const ShorteningOptions o = by_attempts(200, seed);
      if (!check_path(arms, none, straight, o.check).collision_free) continue;
      const ShorteningResult r = shorten_path(arms, none, straight, o);
      expect_valid_shortening(arms, none, straight, r, o);
      EXPECT_LE(joint_path_length(r.path), joint_path_length(straight) * (1 + 1e-12)) << trial;
    }
  }
  // The wrist: three links, the last of length 0.
  std::vector<PlanarLink> links(3, {0.5, 0, 0, 0});
  links[2].length = 0.0;
  const VirtualArms wrist(make_planar_chain(links), {}, Task::planar_xy());
  Eigen::VectorXd q0(3), q1(3);
  q0 << 0.2, 0.4, 0.0;
  q1 << 0.5, -0.3, 0.0;
  std::vector<Eigen::VectorXd> path;
  for (int w = 0; w <= 10; ++w) {
    Eigen::VectorXd q = q0 + (q1 - q0) * (w / 10.0);
    q[2] = 3.0 * std::sin(EIGEN_PI * w / 10.0);  // out by 3 rad and back
    path.push_back(q);
  }
  const ShorteningOptions o = by_attempts(200);
  const ShorteningResult r = shorten_path(wrist, none, path, o);
  expect_valid_shortening(wrist, none, path, r, o);
  EXPECT_LT(joint_path_length(r.path), joint_path_length(path) - 5.0);
  EXPECT_LE(joint_path_lengths(r.path)[2], 0.1);  // the wrist stays
  EXPECT_LE(r.end_length_after, r.end_length_before * (1 + 1e-9));
}

TEST(PathShortening, TheSameSeedGivesTheSamePath) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  const ShorteningOptions o = by_attempts(300, 7);
  const ShorteningResult a = shorten_path(s.arms, s.obstacles, local.path, o);
  const ShorteningResult b = shorten_path(s.arms, s.obstacles, local.path, o);
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.accepted, b.accepted);
  EXPECT_EQ(a.objective_after, b.objective_after);
}

// issue 18 item 6: attempts, not time, end the shortening by default (the
// time limit is an outer bound, none by default), so the same seed gives the
// same path on a loaded machine; when the limit binds the status says so.
TEST(PathShortening, TheDefaultsEndByAttemptsAndTheTimeLimitSaysWhenItBinds) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached());
  const ShorteningOptions o;
  const ShorteningResult a = shorten_path(s.arms, s.obstacles, local.path, o);  // no deadline
  EXPECT_NE(a.status, ShorteningStatus::TimeLimit);
  const ShorteningResult b = shorten_path(s.arms, s.obstacles, local.path, o, Deadline::in(0.0));
  EXPECT_EQ(b.status, ShorteningStatus::TimeLimit);
  EXPECT_EQ(to_string(b.status), "time_limit");
  EXPECT_EQ(b.path, local.path);
  const ShorteningResult c = shorten_path(s.arms, s.obstacles, local.path, o, Deadline::in(1e12));  // none
  EXPECT_EQ(c.path, a.path);
}

// Issue 17 item 3: with a lower bound of the end-point length the shortening
// stops once the length is within bound_factor of it.
TEST(PathShortening, APathAlreadyNearTheBoundEndsAtOnce) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached());
  ShorteningOptions o = by_attempts(300);
  ShorteningOptions trace = o;
  trace.joint_weight = 0.0;
  const double length = shortening_objective(s.arms, local.path, trace);
  o.end_length_bound = length / o.bound_factor;  // the path is exactly at the factor
  const ShorteningResult r = shorten_path(s.arms, s.obstacles, local.path, o);
  EXPECT_EQ(r.status, ShorteningStatus::NearBound);
  EXPECT_EQ(to_string(r.status), "near_bound");
  EXPECT_EQ(r.attempts, 0);
  EXPECT_EQ(r.path, local.path);
}

TEST(PathShortening, ItStopsOnceWithinTheFactorOfTheBound) {
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  ASSERT_TRUE(local.reached());
  const ShorteningOptions free_run = by_attempts(400);
  const ShorteningResult full = shorten_path(s.arms, s.obstacles, local.path, free_run);
  ASSERT_LT(full.end_length_after, full.end_length_before);
  // A bound the full run passes on its way: the bounded run stops there.
  ShorteningOptions o = free_run;
  o.end_length_bound = (full.end_length_before + full.end_length_after) / 2 / o.bound_factor;
  const ShorteningResult r = shorten_path(s.arms, s.obstacles, local.path, o);
  EXPECT_EQ(r.status, ShorteningStatus::NearBound);
  EXPECT_LE(r.end_length_after, o.bound_factor * o.end_length_bound);
  EXPECT_LE(r.attempts, full.attempts);  // the same moves up to the stop: the same seed
  EXPECT_GT(r.accepted, 0);
  expect_valid_shortening(s.arms, s.obstacles, local.path, r, o);
  // The counts per kind of move add up.
  for (const ShorteningResult* x : {&r, &full}) {
    EXPECT_EQ(x->whole.attempts + x->short_cuts.attempts + x->long_cuts.attempts + x->pulls.attempts, x->attempts);
    EXPECT_EQ(x->whole.accepted + x->short_cuts.accepted + x->long_cuts.accepted + x->pulls.accepted, x->accepted);
    const double gain = x->whole.gain + x->short_cuts.gain + x->long_cuts.gain + x->pulls.gain;
    EXPECT_NEAR(gain, x->objective_before - x->objective_after, 1e-9 * (1 + gain));
  }
}

TEST(PathShortening, APathTheCheckRejectsIsReturnedAsItWas) {
  const test::PlanningScene s = test::deadlock_scene();
  // Straight through the wall.
  Eigen::VectorXd through = s.start;
  through[0] = 0.3;
  const std::vector<Eigen::VectorXd> bad = {s.start, through, s.start};
  ShorteningOptions o;
  ASSERT_FALSE(check_path(s.arms, s.obstacles, bad, o.check).collision_free);
  const ShorteningResult r = shorten_path(s.arms, s.obstacles, bad, o);
  EXPECT_EQ(r.status, ShorteningStatus::InputRejected);
  EXPECT_EQ(r.path, bad);
  EXPECT_EQ(to_string(r.status), "input_rejected");
}

TEST(PathShortening, ShortPathsAndNoAttemptsLeaveThePathAlone) {
  const test::PlanningScene s = test::easy_scene();
  EXPECT_EQ(shorten_path(s.arms, s.obstacles, {s.start}).status, ShorteningStatus::Unchanged);
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  const ShorteningResult r = shorten_path(s.arms, s.obstacles, local.path, by_attempts(0));
  EXPECT_EQ(r.status, ShorteningStatus::Unchanged);
  EXPECT_EQ(r.path, local.path);
  EXPECT_EQ(r.attempts, 0);
}

TEST(PathShortening, BadInputNamesTheField) {
  const test::PlanningScene s = test::easy_scene();
  const std::vector<Eigen::VectorXd> path = {s.start, s.start};
  auto field = [&](ShorteningOptions o, const std::vector<Eigen::VectorXd>& p) {
    try {
      shorten_path(s.arms, s.obstacles, p, o);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  ShorteningOptions o;
  o.joint_weight = -1.0;
  EXPECT_EQ(field(o, path), "shortening.joint_weight");
  o = {};
  o.spacing = NAN;
  EXPECT_EQ(field(o, path), "shortening.spacing");
  o = {};
  o.stall_attempts = 0;
  EXPECT_EQ(field(o, path), "shortening.stall_attempts");
  o = {};
  o.bound_factor = 0.99;
  EXPECT_EQ(field(o, path), "shortening.bound_factor");
  o = {};
  o.end_length_bound = -1.0;
  EXPECT_EQ(field(o, path), "shortening.end_length_bound");
  o = {};
  o.trace_tolerance = -0.001;
  EXPECT_EQ(field(o, path), "shortening.trace_tolerance");
  for (const double bad : {-0.1, 1.0, double(NAN)}) {
    o = {};
    o.min_gain = bad;
    EXPECT_EQ(field(o, path), "shortening.min_gain") << bad;
  }
  EXPECT_EQ(field({}, {s.start, Eigen::VectorXd::Zero(3)}), "path[2]");
}

// In space (the Panda behind a wall, varm's RRTConnect's path): the result
// passes the check and is never worse; a seed gives one path; every move
// taken gained at least min_gain of J at the time, so J fell at least
// geometrically in the moves taken; min_gain 0 takes more moves.
TEST(PathShortening, InSpaceEveryMoveTakenGainsItsShareAndASeedGivesOnePath) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model(arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}});
  const Shapes shapes({Shape::plane({0, 0, 1}, 0.0), Shape::box({0.4, 0.0, 0.15}, {0.04, 0.6, 0.3})});
  const World world(model, shapes);
  const Eigen::VectorXd ready = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  const GoalConfigurations g = goal_configurations(arms, world, ready, Eigen::Vector3d(0.6, 0.0, 0.1));
  ASSERT_FALSE(g.configurations.empty());
  Eigen::VectorXd lo(7), hi(7);
  for (int k = 0; k < 7; ++k) lo[k] = arms.chain().link(k).limits->lower, hi[k] = arms.chain().link(k).limits->upper;
  MotionChecker c(arms, world, PathCheckOptions{});
  RrtWorkspace ws(7);
  RrtConnectOptions ro;
  ro.max_iterations = 20000;  // a bound by count
  ASSERT_TRUE(rrt_connect(c, lo, hi, ready, g.configurations, ro, 2, ws).solved());
  // Its pieces cut in 4, the new waypoints shaken (a wriggling path to shorten).
  std::vector<Eigen::VectorXd> in = {ws.path().front()};
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> shake(-0.1, 0.1);
  for (size_t w = 0; w + 1 < ws.path().size(); ++w) {
    for (int k = 1; k < 4; ++k) {
      Eigen::VectorXd q = ws.path()[w] + (ws.path()[w + 1] - ws.path()[w]) * (k / 4.0);
      for (int i = 0; i < 7; ++i) q[i] += shake(rng);
      in.push_back(q);
    }
    in.push_back(ws.path()[w + 1]);
  }
  ASSERT_TRUE(check_path(arms, world, in, PathCheckOptions{}).collision_free);
  ShorteningOptions o = by_attempts(300, 3);
  o.joint_weight = 0.1;
  o.spacing = 0.03;
  ASSERT_GT(o.trace_tolerance, 0.0);  // the adaptive trace
  const ShorteningResult r = shorten_path(arms, world, in, o);
  ASSERT_EQ(r.status, ShorteningStatus::Shortened);
  EXPECT_EQ(r.path.front(), in.front());
  EXPECT_EQ(r.path.back(), in.back());
  EXPECT_TRUE(check_path(arms, world, r.path, o.check).collision_free);
  EXPECT_LE(r.objective_after, r.objective_before);
  EXPECT_NEAR(r.objective_after, shortening_objective(arms, r.path, o), 1e-9 * (1 + r.objective_after));
  EXPECT_LE(r.joint_length_after, r.joint_length_before * (1 + 1e-12));
  EXPECT_LE(r.objective_after, r.objective_before * std::pow(1 - o.min_gain, r.accepted) * (1 + 1e-12));
  const ShorteningResult again = shorten_path(arms, world, in, o);
  EXPECT_EQ(again.path, r.path);
  EXPECT_EQ(again.attempts, r.attempts);
  EXPECT_EQ(again.accepted, r.accepted);
  ShorteningOptions every = o;
  every.min_gain = 0.0;
  const ShorteningResult all = shorten_path(arms, world, in, every);
  EXPECT_TRUE(check_path(arms, world, all.path, o.check).collision_free);
  EXPECT_GE(all.accepted, r.accepted);
}

TEST(PathShortening, PieceChecksAndTracesAllocateNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const test::PlanningScene s = test::easy_scene();
  const PlanResult local = plan(s.arms, s.obstacles, s.start, s.goal);
  KinematicsData d(s.arms);
  TraceWorkspace trace(s.arms);
  Eigen::VectorXd q(5);
  const PathCheckOptions c;
  size_t allocations = 0;
  double sum = 0.0;
  for (size_t w = 0; w + 1 < local.path.size(); ++w) {
    test::AllocationCounter count;
    const double ca = configuration_clearance(s.arms, s.obstacles, local.path[w], c, d);
    sum += check_piece(s.arms, s.obstacles, local.path[w], local.path[w + 1], ca, c, true, d, q).checks;
    sum += end_point_piece_length(s.arms, local.path[w], local.path[w + 1], 0.002, trace);
    allocations += count.count();
  }
  // The adaptive trace of a spatial arm too.
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  TraceWorkspace trace3(arms);
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(7), b = Eigen::VectorXd::Constant(7, 1.5);
  {
    test::AllocationCounter count;
    sum += end_point_piece_length_adaptive(arms, a, b, 0.03, 0.002, trace3);
    sum += end_point_piece_length_adaptive(arms, a, b, 0.001, 0.0001, trace3, 0.1);
    allocations += count.count();
  }
  EXPECT_GT(sum, 0.0);
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace varm
