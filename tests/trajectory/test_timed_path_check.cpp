// time_parameterize_checked: a blend that would cut into an obstacle is
// shrunk until its arc passes the path check; the blended path then passes
// check_path and every sample of the trajectory is collision-free.

#include "varm/trajectory/timed_path_check.hpp"

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "trajectory/timing_checks.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

double smallest_sample_clearance(const VirtualArms& arms, const World& world, const TimedTrajectory& tr) {
  KinematicsData kin(arms);
  WorldData data(world);
  double c = INFINITY;
  for (Eigen::Index k = 0; k < tr.t.size(); ++k)
    c = std::min(c, configuration_clearance(arms, world, tr.q.col(k), kin, data));
  return c;
}

TEST(TimedPathCheck, ABlendIntoAnObstacleIsShrunkUntilThePathCheckPasses) {
  const VirtualArms arms(test::planar_arm(2, 0.5), {}, Task::planar_xy());
  // The elbow bends, then the bent arm turns: cutting the corner swings the
  // tip out beyond both motions' sweeps.
  const std::vector<Eigen::VectorXd> path{Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1), Eigen::Vector2d(1, 1)};
  TimingLimits limits;
  limits.velocity = Eigen::Vector2d(1, 1);
  limits.acceleration = Eigen::Vector2d(3, 3);
  TimingOptions o;
  o.max_deviation = 0.3;
  // The blend's middle configuration, and a small disc on its second link
  // that the straight pieces miss.
  const BlendedPath wide(path, {o.max_deviation});
  Eigen::VectorXd mid(2);
  wide.position(1, wide.waypoint_s()[1], mid);
  KinematicsData kin(arms);
  compute_positions(arms, mid, kin);
  const Eigen::Vector3d elbow = kin.joint_positions.col(1), tip = kin.joint_positions.col(2);
  bool found = false;
  Obstacles obs;
  for (double f = 1.0; f > 0.2 && !found; f -= 0.05) {
    const Eigen::Vector3d c = elbow + f * (tip - elbow);
    obs = Obstacles({Obstacle::circle({c.x(), c.y()}, 0.01)});
    found = check_path(arms, World(obs, {}), path).collision_free;
  }
  ASSERT_TRUE(found) << "no disc on the blend that the straight path misses";
  const World world(obs, {});
  // Unchecked, the blend cuts into it.
  const TimingResult loose = time_parameterize(path, limits, o);
  EXPECT_LE(smallest_sample_clearance(arms, world, loose.trajectory), 0.0);
  // Checked: shrunk, and passes.
  PathCheckResult check;
  const TimingResult r = time_parameterize_checked(arms, world, path, limits, o, {}, &check);
  EXPECT_GE(r.blends_shrunk, 1);
  EXPECT_TRUE(check.collision_free);
  EXPECT_LT(r.max_deviation, loose.max_deviation);
  EXPECT_GT(smallest_sample_clearance(arms, world, r.trajectory), 0.0);
  EXPECT_LE(test::worst_limit_excess(r.trajectory, limits, o), 1e-9);
  // Without the obstacle nothing is shrunk and the timing is time_parameterize's.
  const Obstacles none;
  const TimingResult free = time_parameterize_checked(arms, World(none, {}), path, limits, o, {}, &check);
  EXPECT_EQ(free.blends_shrunk, 0);
  EXPECT_TRUE(check.collision_free);
  EXPECT_EQ(free.trajectory.duration, loose.trajectory.duration);
}

// A spatial arm among random shapes: whenever the straight path passes, the
// checked timing's blended path passes, and no sample collides; a small
// sphere at the hand of the blend's middle configuration makes it shrink.
TEST(TimedPathCheck, SpatialBlendsOfPassingPathsPassAndNoSampleCollides) {
  std::mt19937 rng(36);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  TimingLimits limits;
  limits.velocity = Eigen::VectorXd::Constant(7, 2.0);
  limits.acceleration = Eigen::VectorXd::Constant(7, 10.0);
  TimingOptions o;
  o.max_deviation = 0.4;
  o.rate = 200;
  KinematicsData kin(arms);
  int timed = 0, shrunk = 0;
  for (int trial = 0; trial < 80; ++trial) {
    std::vector<Shape> shapes = test::random_shapes(rng, 4 + trial % 16).all();
    const Eigen::VectorXd a = test::random_within_limits(rng, chain);
    const Eigen::VectorXd b = a + 0.6 * test::random_q(rng, 7, 1.0);
    const std::vector<Eigen::VectorXd> path{a, b, b + 0.6 * test::random_q(rng, 7, 1.0)};
    const BlendedPath wide(path, {o.max_deviation});
    if (wide.pieces().size() != 3) continue;
    Eigen::VectorXd mid(7);
    wide.position(1, wide.waypoint_s()[1], mid);
    compute_positions(arms, mid, kin);
    if (trial % 2) shapes.push_back(Shape::sphere(kin.tip.translation(), 0.01));
    const Shapes scene(shapes);
    const World world(model, scene);
    if (!check_path(arms, world, path).collision_free) continue;
    ++timed;
    PathCheckResult check;
    const TimingResult r = time_parameterize_checked(arms, world, path, limits, o, {}, &check);
    EXPECT_TRUE(check.collision_free) << "trial " << trial;
    EXPECT_GT(smallest_sample_clearance(arms, world, r.trajectory), 0.0) << "trial " << trial;
    shrunk += r.blends_shrunk;
  }
  EXPECT_GT(timed, 5);
  EXPECT_GT(shrunk, 0) << timed << " timed";  // some blends had to give way
}

TEST(TimedPathCheck, ArcPointsAreCloserThanHalfTheResolutionInMotion) {
  const VirtualArms arms(test::planar_arm(3, 0.4), {}, Task::planar_xy());
  const Obstacles none;
  const World world(none, {});
  const std::vector<Eigen::VectorXd> path{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0.5, 0),
                                          Eigen::Vector3d(1, 1.5, -1)};
  const BlendedPath blended(path, {0.2});
  ASSERT_EQ(blended.pieces()[1].kind, PathPiece::Kind::Arc);
  const double res = 0.002;
  const auto pts = arc_check_points(arms, world, blended, 1, res);
  ASSERT_GE(pts.size(), 3u);
  // Consecutive points' straight motion bound is below the arc's, which is below res / 2.
  for (size_t j = 1; j < pts.size(); ++j) EXPECT_LE(motion_bound(arms, world, pts[j - 1], pts[j]), 0.5 * res);
  // The polyline starts and ends where the path does.
  const auto poly = blended_check_polyline(arms, world, blended, res);
  EXPECT_EQ(poly.front(), path.front());
  EXPECT_EQ(poly.back(), path.back());
}

}  // namespace
}  // namespace varm
