// varm's RRTConnect and its shortcutting: every path passes the final path
// check, from the start exactly to a goal configuration exactly; a seed
// gives one path; the counts end a search; failures are statuses; a warm
// search allocates nothing; a shortcut never lengthens the path.

#include "varm/planning/rrt_connect.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/planning_scenes.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/planning/path_metrics.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

const Eigen::VectorXd& rrt_bound(double v) {
  static const Eigen::VectorXd lo = Eigen::VectorXd::Constant(5, -EIGEN_PI), hi = Eigen::VectorXd::Constant(5, EIGEN_PI);
  return v < 0 ? lo : hi;
}

struct RrtPlanar {
  test::PlanningScene s = test::deadlock_scene();
  World world{s.obstacles, CollisionOptions{}};
  std::vector<Eigen::VectorXd> goals = goal_configurations(s.arms, s.obstacles, s.start, s.goal).configurations;
};

RrtConnectOptions rrt_counted() {
  RrtConnectOptions o;
  o.max_iterations = 20000;  // a bound by count: solvable scenes are solved long before
  return o;
}

void expect_rrt_sound(const MotionChecker& c, const RrtWorkspace& ws, const Eigen::VectorXd& start,
                  const std::vector<Eigen::VectorXd>& goals, const RrtResult& r) {
  ASSERT_TRUE(r.solved()) << to_string(r.status);
  ASSERT_GE(ws.path_size(), 2);
  const std::vector<Eigen::VectorXd> p = ws.path();
  EXPECT_EQ(p.front(), start);
  ASSERT_GE(r.goal_index, 0);
  EXPECT_EQ(p.back(), goals[static_cast<size_t>(r.goal_index)]);
  EXPECT_TRUE(check_path(c.arms(), c.world(), p, c.check()).collision_free);
}

TEST(RrtConnect, SolvesTheDeadlockSceneWithACheckedPath) {
  RrtPlanar f;
  ASSERT_FALSE(f.goals.empty());
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5, 64);  // small: the trees grow past it
  const RrtResult r = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), 1, ws);
  expect_rrt_sound(c, ws, f.s.start, f.goals, r);
  EXPECT_GT(r.iterations, 0);  // the straight motion is blocked by the wall
  EXPECT_GE(r.nodes, 2);
}

TEST(RrtConnect, TheSameSeedGivesTheSamePathAfterOtherSeeds) {
  RrtPlanar f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5);
  ASSERT_TRUE(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), 5, ws).solved());
  const std::vector<Eigen::VectorXd> first = ws.path();
  std::vector<std::vector<Eigen::VectorXd>> others;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    const RrtResult r = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), seed, ws);
    expect_rrt_sound(c, ws, f.s.start, f.goals, r);  // every seed solves
    others.push_back(ws.path());
  }
  RrtWorkspace fresh(5, 16);
  MotionChecker c2(f.s.arms, f.world, PathCheckOptions{});
  ASSERT_TRUE(rrt_connect(c2, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), 5, fresh).solved());
  EXPECT_EQ(fresh.path(), first);
  int differ = 0;
  for (const auto& p : others) differ += p != first;
  EXPECT_GE(differ, 3);  // other seeds, other paths
}

TEST(RrtConnect, FailuresAreStatuses) {
  RrtPlanar f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5);
  EXPECT_EQ(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, {}, rrt_counted(), 1, ws).status, RrtStatus::NoValidGoal);
  // A goal in the wall: left out, none left.
  Eigen::VectorXd in_wall = Eigen::VectorXd::Zero(5);  // straight, through the wall at x = 1.45 (y = 0.79 there)
  in_wall[0] = 0.5;
  ASSERT_FALSE(c.valid(in_wall));
  EXPECT_EQ(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, {in_wall}, rrt_counted(), 1, ws).status,
            RrtStatus::NoValidGoal);
  // A start in the wall.
  EXPECT_EQ(rrt_connect(c, rrt_bound(-1), rrt_bound(1), in_wall, f.goals, rrt_counted(), 1, ws).status, RrtStatus::StartInvalid);
  EXPECT_EQ(ws.path_size(), 0);
  // Bad sizes and options.
  EXPECT_THROW(rrt_connect(c, rrt_bound(-1), rrt_bound(1), Eigen::VectorXd::Zero(4), f.goals, rrt_counted(), 1, ws), InputError);
  RrtConnectOptions bad = rrt_counted();
  bad.range = 0;
  EXPECT_THROW(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, bad, 1, ws), InputError);
  RrtWorkspace other(4);
  EXPECT_THROW(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), 1, other), InputError);
}

// Link 1 (0.4 m) cannot pass the two small circles on the x axis at 0.3 m:
// pointing up and pointing down are in two components of the free space.
struct RrtSplit {
  test::PlanningScene s = test::deadlock_scene();
  Obstacles obstacles{{Obstacle::circle({0.3, 0.0}, 0.05), Obstacle::circle({-0.3, 0.0}, 0.05)}};
  World world{obstacles, CollisionOptions{}};
  Eigen::VectorXd up = (Eigen::VectorXd(5) << EIGEN_PI / 2, 0, 0, 0, 0).finished();
  Eigen::VectorXd down = (Eigen::VectorXd(5) << -EIGEN_PI / 2, 0, 0, 0, 0).finished();
};

TEST(RrtConnect, TheIterationCountEndsASearchThatCannotSucceed) {
  RrtSplit f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  ASSERT_TRUE(c.valid(f.up));
  ASSERT_TRUE(c.valid(f.down));
  RrtWorkspace ws(5);
  RrtConnectOptions o;
  o.max_iterations = 700;
  const RrtResult r = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.up, {f.down}, o, 1, ws);
  EXPECT_EQ(r.status, RrtStatus::IterationLimit);
  EXPECT_EQ(r.iterations, 700);
  EXPECT_GT(r.nodes, 50);
  // And the deadline, when it has passed.
  o.max_iterations = 0;
  const RrtResult t = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.up, {f.down}, o, 1, ws, Deadline::in(0.0));
  EXPECT_EQ(t.status, RrtStatus::TimeLimit);
}

// After a warm-up that sizes the workspace, thousands of samples allocate
// nothing (the whole call: checks, samples, nearest nodes, new nodes).
TEST(RrtConnect, AWarmSearchAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "no allocation counting in this build";
  RrtSplit f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5, 256);
  RrtConnectOptions o;
  o.max_iterations = 3000;
  const std::vector<Eigen::VectorXd> goals{f.down};
  ASSERT_EQ(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.up, goals, o, 1, ws).status, RrtStatus::IterationLimit);
  RrtResult r;
  {
    test::AllocationCounter counter;
    r = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.up, goals, o, 1, ws);  // the same nodes again
    EXPECT_EQ(counter.count(), 0u);
  }
  EXPECT_EQ(r.iterations, 3000);
  EXPECT_GT(r.nodes, 256);  // past the first capacity: the warm-up grew it
  // A solving search allocates nothing either.
  RrtPlanar p;
  MotionChecker cp(p.s.arms, p.world, PathCheckOptions{});
  ASSERT_TRUE(rrt_connect(cp, rrt_bound(-1), rrt_bound(1), p.s.start, p.goals, rrt_counted(), 2, ws).solved());
  test::AllocationCounter counter;
  EXPECT_TRUE(rrt_connect(cp, rrt_bound(-1), rrt_bound(1), p.s.start, p.goals, rrt_counted(), 2, ws).solved());
  EXPECT_EQ(counter.count(), 0u);
}

TEST(RrtConnect, ShortcutsNeverLengthenAndKeepThePathValid) {
  RrtPlanar f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5);
  int shortened = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE(seed);
    const RrtResult r = rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), seed, ws);
    ASSERT_TRUE(r.solved());
    const std::vector<Eigen::VectorXd> before = ws.path();
    const double length = joint_path_length(before);
    ShortcutOptions so;
    const ShortcutResult s = shortcut_path(c, ws, so, seed, Deadline::none());
    const std::vector<Eigen::VectorXd> after = ws.path();
    EXPECT_EQ(after.front(), before.front());
    EXPECT_EQ(after.back(), before.back());
    EXPECT_LE(joint_path_length(after), length);
    EXPECT_NEAR(s.length_before, length, 1e-9);
    EXPECT_NEAR(s.length_after, joint_path_length(after), 1e-9);
    EXPECT_LE(s.attempts, so.max_attempts);
    EXPECT_TRUE(check_path(f.s.arms, f.world, after, PathCheckOptions{}).collision_free);
    shortened += s.accepted > 0 && joint_path_length(after) < length;
    // The same seed, the same result.
    ws.set_path(before);
    shortcut_path(c, ws, so, seed);
    EXPECT_EQ(ws.path(), after);
  }
  EXPECT_GE(shortened, 4);
}

TEST(RrtConnect, ShortcutsAreBoundedByTheirAttempts) {
  RrtPlanar f;
  MotionChecker c(f.s.arms, f.world, PathCheckOptions{});
  RrtWorkspace ws(5);
  ASSERT_TRUE(rrt_connect(c, rrt_bound(-1), rrt_bound(1), f.s.start, f.goals, rrt_counted(), 3, ws).solved());
  const std::vector<Eigen::VectorXd> before = ws.path();
  ShortcutOptions none;
  none.max_attempts = 0;
  EXPECT_EQ(shortcut_path(c, ws, none, 1).attempts, 0);
  EXPECT_EQ(ws.path(), before);
  // Past the deadline nothing is taken.
  const ShortcutResult late = shortcut_path(c, ws, ShortcutOptions{}, 1, Deadline::in(0.0));
  EXPECT_TRUE(late.time_limited || before.size() <= 2);
  EXPECT_EQ(ws.path(), before);
}

TEST(RrtConnect, SolvesInSpaceWithACheckedPath) {
  const VirtualArms arms(test::panda_chain(), test::panda_points(), Task::spatial_xyz());
  const ArmCollisionModel model(arms.chain(), {0.04, 0.04, 0.04, 0.04, 0.04, 0.04, 0.03}, {{2, 4}});
  // A wall between the ready pose and a goal low behind it.
  const Shapes shapes({Shape::plane({0, 0, 1}, 0.0), Shape::box({0.4, 0.0, 0.15}, {0.04, 0.6, 0.3})});
  const World world(model, shapes);
  const Eigen::VectorXd ready = (Eigen::VectorXd(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  const GoalConfigurations g = goal_configurations(arms, world, ready, Eigen::Vector3d(0.6, 0.0, 0.1));
  ASSERT_FALSE(g.configurations.empty());
  Eigen::VectorXd lo(7), hi(7);
  for (int k = 0; k < 7; ++k) lo[k] = arms.chain().link(k).limits->lower, hi[k] = arms.chain().link(k).limits->upper;
  MotionChecker c(arms, world, PathCheckOptions{});
  RrtWorkspace ws(7);
  for (std::uint64_t seed : {1, 2, 3}) {
    SCOPED_TRACE(seed);
    const RrtResult r = rrt_connect(c, lo, hi, ready, g.configurations, rrt_counted(), seed, ws);
    expect_rrt_sound(c, ws, ready, g.configurations, r);
    const double length = ws.path_length();
    shortcut_path(c, ws, ShortcutOptions{}, seed);
    EXPECT_LE(ws.path_length(), length);
    EXPECT_TRUE(check_path(arms, model, shapes, ws.path(), PathCheckOptions{}).collision_free);
  }
}

// The float scan of the nearest neighbour (detail::nearest_node) picks the
// same node, at the same double distance, as the plain double scan: random
// trees of up to a few thousand nodes (the float scan from 48), with nodes
// repeated (ties: the first wins), nodes a rounding apart (float cannot tell
// them), queries on a node and far outside the joint range.
TEST(RrtConnect, TheFloatNearestScanGivesTheDoubleScansNode) {
  std::mt19937 rng(2931);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int B = detail::kNearestBlock;
  int checked = 0, near_ties = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int m = 2 + trial % 7;
    const int n = trial < 10 ? 1 + trial * 7 : 40 + (trial * 97) % 3000;
    const double scale = trial % 3 == 0 ? 12.0 : 3.2;
    Eigen::MatrixXd nodes(m, n);
    for (int i = 0; i < n; ++i) {
      if (i > 0 && i % 11 == 0) {
        nodes.col(i) = nodes.col(i / 2);  // a repeated node
      } else if (i > 0 && i % 13 == 0) {
        nodes.col(i) = nodes.col(i - 1);
        nodes(i % m, i) = std::nextafter(nodes(i % m, i), 100.0);  // one ulp apart
      } else {
        for (int k = 0; k < m; ++k) nodes(k, i) = scale * u(rng);
      }
    }
    std::vector<float> blocked(static_cast<size_t>((n + B - 1) / B * B * m), 0.0f);
    double max_abs = 0.0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < m; ++k) {
        blocked[static_cast<size_t>((i / B) * m * B + k * B + i % B)] = static_cast<float>(nodes(k, i));
        max_abs = std::max(max_abs, std::abs(nodes(k, i)));
      }
    std::vector<float> scratch(static_cast<size_t>(n));
    for (int query = 0; query < 40; ++query) {
      Eigen::VectorXd x(m);
      if (query % 5 == 0) {
        x = nodes.col((query * 31) % n);  // on a node (maybe a repeated one)
      } else if (query % 5 == 1) {
        x = nodes.col((query * 17) % n);
        x[0] = std::nextafter(x[0], -100.0);
      } else {
        for (int k = 0; k < m; ++k) x[k] = (query % 5 == 2 ? 30.0 : scale) * u(rng);
      }
      double d_exact = 0.0, d_float = 0.0;
      const int a = detail::nearest_node(nodes.data(), nullptr, n, m, max_abs, x.data(), scratch.data(), d_exact);
      const int b = detail::nearest_node(nodes.data(), blocked.data(), n, m, max_abs, x.data(), scratch.data(), d_float);
      ASSERT_EQ(a, b) << "trial " << trial << " query " << query;
      ASSERT_EQ(d_exact, d_float);
      // The first of the nodes at that distance (summed in the joints' order).
      int ties = 0;
      for (int i = 0; i < n; ++i) {
        double d = 0.0;
        for (int k = 0; k < m; ++k) d += (nodes(k, i) - x[k]) * (nodes(k, i) - x[k]);
        if (i < a) EXPECT_GT(d, d_exact) << "an earlier node as near";
        if (d == d_exact) ++ties;
      }
      near_ties += ties > 1;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 60 * 40);
  EXPECT_GT(near_ties, 10);
  double d2 = 0.0;
  EXPECT_EQ(detail::nearest_node(nullptr, nullptr, 0, 3, 0.0, nullptr, nullptr, d2), -1);
}

}  // namespace
}  // namespace varm
