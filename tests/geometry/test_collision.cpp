// Arm clearance and collision against brute-force sampling along the links.

#include "varm/geometry/collision.hpp"

#include <random>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/sample_arms.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;

VirtualArms paper_arms() { return VirtualArms(test::paper_arm(), test::paper_points(), Task::planar_xy()); }

Obstacles scene() {
  return Obstacles({Obstacle::circle({0.8, 0.6}, 0.15),
                    Obstacle::polygon({{1.2, -0.4}, {1.6, -0.4}, {1.4, 0.0}, {1.6, 0.3}, {1.2, 0.3}}),
                    Obstacle::segment({-0.5, 1.0}, {0.3, 1.4}),
                    Obstacle::polyline({{-1.0, -0.6}, {-0.2, -0.9}, {0.6, -0.7}})});
}

// Clearance by sampling every link densely against the obstacles and the non-adjacent links.
double brute_clearance(const VirtualArms& arms, const Obstacles& obs, const KinematicsData& d, int n) {
  double best = INFINITY;
  for (int k = 0; k < arms.dof(); ++k) {
    const Vector2d a = link_start(d, k), b = link_end(d, k);
    for (int s = 0; s <= n; ++s) {
      const Vector2d p = a + (b - a) * (double(s) / n);
      for (int o = 0; o < obs.size(); ++o) best = std::min(best, std::max(0.0, point_distance(obs[o], p).distance));
      for (int j = 0; j < arms.dof(); ++j)
        if (std::abs(j - k) > 1)
          best = std::min(best, (p - closest_point_on_segment(p, link_start(d, j), link_end(d, j))).norm());
    }
  }
  return best;
}

TEST(Collision, ClearanceMatchesSamplingAlongTheLinks) {
  const VirtualArms arms = paper_arms();
  const Obstacles obs = scene();
  KinematicsData d(arms);
  std::mt19937 rng(5);
  int colliding = 0;
  for (int trial = 0; trial < 120; ++trial) {
    compute_positions(arms, test::random_q(rng, arms.dof(), 1.5), d);
    const Clearance c = arm_clearance(arms, obs, d);
    const int n = 1000;
    const double brute = brute_clearance(arms, obs, d, n);
    const double c0 = std::max(0.0, c.distance);
    EXPECT_LE(c0, brute + 1e-12);
    EXPECT_GE(c0, brute - 0.4 / n);
    EXPECT_EQ(in_collision(arms, obs, d), c.distance <= 0.0);
    EXPECT_NEAR((c.on_link - c.on_other).norm(), c0, 1e-12);
    colliding += c.distance <= 0.0;
  }
  // The random configurations exercise both outcomes.
  EXPECT_GT(colliding, 10);
  EXPECT_LT(colliding, 110);
}

TEST(Collision, SelfCollisionOfNonAdjacentLinks) {
  const VirtualArms arms = paper_arms();
  const Obstacles none;
  KinematicsData d(arms);
  // Links 1 and 3 cross: a tight fold.
  Eigen::VectorXd q(5);
  q << 0.0, 2.6, 2.6, 0.0, 0.0;
  compute_positions(arms, q, d);
  EXPECT_TRUE(in_collision(arms, none, d));
  const Clearance c = arm_clearance(arms, none, d);
  EXPECT_EQ(c.obstacle, -1);
  EXPECT_GE(std::abs(c.link - c.other_link), 2);
  EXPECT_FALSE(in_collision(arms, none, d, {0.0, false}));
  // A straight arm meets nothing; adjacent links share a joint without colliding.
  q.setZero();
  compute_positions(arms, q, d);
  EXPECT_FALSE(in_collision(arms, none, d));
  EXPECT_NEAR(clearance(arms, none, d), 0.4, 1e-12);  // links 1 and 3 are 0.4 apart along the line
}

// Each link's clearance is exactly the least distance to any non-adjacent
// link (the pruning by bounding circles skips only links that cannot be
// nearer), and the pair it names is at that distance.
TEST(Collision, LinkClearanceIsTheExactMinimumOverNonAdjacentLinks) {
  const VirtualArms arms(test::planar_arm(20, 0.1), {}, Task::planar_xy());
  const Obstacles none;
  KinematicsData d(arms);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 60; ++trial) {
    compute_positions(arms, test::random_q(rng, arms.dof(), 1.2), d);
    for (const double radius : {0.0, 0.01}) {
      const CollisionOptions opt{radius, true};
      for (int k = 0; k < arms.dof(); ++k) {
        double exact = INFINITY;
        for (int j = 0; j < arms.dof(); ++j)
          if (std::abs(j - k) > 1)
            exact = std::min(exact, segment_segment(link_start(d, k), link_end(d, k), link_start(d, j),
                                                    link_end(d, j)).distance - 2 * radius);
        const Clearance c = link_clearance(none, d, k, opt);
        EXPECT_EQ(c.distance, exact) << "trial " << trial << " link " << k;
        ASSERT_GE(c.other_link, 0);
        EXPECT_GE(std::abs(c.other_link - k), 2);
        EXPECT_NEAR((c.on_link - c.on_other).norm() - 2 * radius, c.distance, 1e-12);
      }
    }
  }
}

TEST(Collision, LinkRadiusShrinksTheClearance) {
  const VirtualArms arms = paper_arms();
  const Obstacles obs({Obstacle::circle({1.0, 0.3}, 0.1)});
  KinematicsData d(arms);
  compute_positions(arms, Eigen::VectorXd::Zero(5), d);
  EXPECT_NEAR(clearance(arms, obs, d), 0.2, 1e-12);
  EXPECT_NEAR(clearance(arms, obs, d, {0.05, true}), 0.15, 1e-12);
  EXPECT_TRUE(in_collision(arms, obs, d, {0.25, true}));
}

TEST(Collision, CheckAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable";
  const VirtualArms arms = paper_arms();
  const Obstacles obs = scene();
  KinematicsData d(arms);
  compute_positions(arms, Eigen::VectorXd::Constant(5, 0.3), d);
  test::AllocationCounter count;
  const bool hit = in_collision(arms, obs, d);
  const double c = clearance(arms, obs, d);
  EXPECT_EQ(count.count(), 0u);
  EXPECT_EQ(hit, c <= 0);
}

TEST(Collision, ArmClearanceIsTheMinimumOverTheLinksWithTheSamePair) {
  // arm_clearance measures each link pair once and skips what its bounding
  // box rules out; it must equal link_clearance's minimum exactly.
  const Obstacles obs = scene();
  std::mt19937 rng(5);
  for (const int links : {3, 5, 9}) {
    const VirtualArms arms(test::planar_arm(links, 0.4), {}, Task::planar_xy());
    KinematicsData d(arms);
    for (int trial = 0; trial < 200; ++trial) {
      compute_positions(arms, test::random_q(rng, links, 2.5), d);
      for (const bool self : {true, false}) {
        const CollisionOptions o{0.0, self};
        Clearance best;
        best.distance = INFINITY;
        for (int k = 0; k < links; ++k) {
          const Clearance c = link_clearance(obs, d, k, o);
          if (c.distance < best.distance) best = c;
        }
        const Clearance c = arm_clearance(arms, obs, d, o);
        EXPECT_EQ(c.distance, best.distance);
        EXPECT_EQ(c.obstacle, best.obstacle);
        if (best.obstacle >= 0) {
          EXPECT_EQ(c.link, best.link);
        } else {  // a pair may be reported from either of its links
          EXPECT_EQ(std::minmax(c.link, c.other_link), std::minmax(best.link, best.other_link));
        }
      }
    }
  }
}

// Link k's clearance from every obstacle edge, circle and non-adjacent link,
// without skipping anything.
double reference_link_clearance(const Obstacles& obs, const KinematicsData& d, int k, int links) {
  const Vector2d a = link_start(d, k), b = link_end(d, k);
  double best = INFINITY;
  for (int o = 0; o < obs.size(); ++o) {
    const Obstacle& ob = obs[o];
    if (ob.kind == ObstacleKind::Circle) {
      const double n = (closest_point_on_segment(ob.points[0], a, b) - ob.points[0]).norm();
      best = std::min(best, n <= ob.radius ? 0.0 : n - ob.radius);
      continue;
    }
    if (ob.kind == ObstacleKind::Polygon && contains(ob, a)) best = 0.0;
    for (int e = 0; e < ob.num_edges(); ++e)
      best = std::min(best, segment_segment(a, b, ob.edge_start(e), ob.edge_end(e)).distance);
  }
  for (int j = 0; j < links; ++j)
    if (std::abs(j - k) > 1) best = std::min(best, segment_segment(a, b, link_start(d, j), link_end(d, j)).distance);
  return best;
}

TEST(Collision, SkippingByBoundingBoxesChangesNoClearance) {
  const Obstacles obs = scene();
  std::mt19937 rng(6);
  for (const int links : {4, 8}) {
    const VirtualArms arms(test::planar_arm(links, 0.4), {}, Task::planar_xy());
    KinematicsData d(arms);
    for (int trial = 0; trial < 300; ++trial) {
      compute_positions(arms, test::random_q(rng, links, 2.5), d);
      double arm = INFINITY;
      Eigen::VectorXd all(links);
      link_clearances(arms, obs, d, {}, all);
      for (int k = 0; k < links; ++k) {
        const double ref = reference_link_clearance(obs, d, k, links);
        EXPECT_EQ(link_clearance(obs, d, k).distance, ref);
        EXPECT_EQ(all[k], ref);
        arm = std::min(arm, ref);
      }
      EXPECT_EQ(clearance(arms, obs, d), arm);
    }
  }
}

TEST(Collision, SegmentDistanceWithACutoffIsExactBelowIt) {
  const Obstacles obs = scene();
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int trial = 0; trial < 500; ++trial) {
    const Vector2d a(u(rng), u(rng)), b = a + 0.3 * Vector2d(u(rng), u(rng));
    const double cutoff = 0.2 * std::abs(u(rng));
    for (int o = 0; o < obs.size(); ++o) {
      const double exact = segment_distance(obs[o], a, b).distance;
      const double cut = segment_distance(obs[o], a, b, cutoff).distance;
      if (exact < cutoff) {
        EXPECT_EQ(cut, exact);
      } else {
        EXPECT_GE(cut, cutoff);
      }
      EXPECT_LE(segment_box_gap(a, b, obs[o].points.front(), obs[o].points.back()),
                segment_segment(a, b, obs[o].points.front(), obs[o].points.back()).distance + 1e-15);
    }
  }
}

}  // namespace
}  // namespace varm
