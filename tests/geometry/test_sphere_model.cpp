// Sphere models: every fitted set of spheres covers its solid (samples of its
// surface and inside), reaches at most max_excess beyond it, keeps plain
// spheres, and a sphere model of an arm answers conservatively with the same
// self pairs; fits that cannot meet their options are InputErrors.

#include "varm/geometry/sphere_model.hpp"

#include <cmath>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

Eigen::Isometry3d random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
  pose.translation() = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

// Random capsules (some bare segments), boxes (some flat) and cylinders (some discs).
SolidPrimitive random_solid(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> size(0.0, 0.2);
  const Eigen::Isometry3d pose = random_pose(rng);
  switch (i % 3) {
    case 0:
      return SolidPrimitive::capsule(pose.translation(), pose * Eigen::Vector3d(size(rng), 0, 0),
                                     i % 7 == 0 ? 0.0 : 0.5 * size(rng));
    case 1:
      return SolidPrimitive::box(pose, Eigen::Vector3d(size(rng), size(rng), i % 5 == 0 ? 0.0 : size(rng)));
    default:
      return SolidPrimitive::cylinder(pose, 0.5 * size(rng), i % 5 == 0 ? 0.0 : size(rng));
  }
}

TEST(SphereModel, FitsCoverEveryPointAndReachAtMostMaxExcess) {
  std::mt19937 rng(29);
  for (double excess : {0.01, 0.03, 0.06}) {
    const SphereFitOptions o{excess, 4096};
    for (int i = 0; i < 60; ++i) {
      const SolidPrimitive s = random_solid(rng, i);
      const std::vector<LinkPrimitive> spheres = fit_link_spheres({s}, o, "arm.spheres");
      ASSERT_FALSE(spheres.empty());
      EXPECT_LE(static_cast<int>(spheres.size()), o.max_spheres_per_primitive);
      for (const LinkPrimitive& b : spheres) EXPECT_EQ(b.kind, LinkPrimitive::Kind::Sphere);
      // Dense samples of the surface and inside: each inside some sphere.
      EXPECT_LE(uncovered_distance(s, spheres, 48), 1e-9) << "solid " << i << " excess " << excess;
      EXPECT_LE(sphere_excess({s}, spheres, 3000), excess + 1e-8) << "solid " << i << " excess " << excess;
    }
  }
}

TEST(SphereModel, CoverageCheckSeesAHole) {
  // The check itself: drop one sphere of a fit and part of the solid is uncovered.
  const SolidPrimitive s = SolidPrimitive::capsule({0, 0, 0}, {0.4, 0, 0}, 0.05);
  std::vector<LinkPrimitive> spheres = fit_link_spheres({s}, {0.01, 256}, "arm.spheres");
  ASSERT_GE(spheres.size(), 3u);
  spheres.erase(spheres.begin() + static_cast<long>(spheres.size() / 2));
  EXPECT_GT(uncovered_distance(s, spheres), 1e-3);
}

TEST(SphereModel, ASphereStaysItselfAndABareSegmentGetsSmallSpheres) {
  const SolidPrimitive ball = SolidPrimitive::sphere({0.1, 0.2, 0.3}, 0.07);
  const std::vector<LinkPrimitive> one = fit_link_spheres({ball}, {}, "arm.spheres");
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].a, ball.a);
  EXPECT_EQ(one[0].radius, 0.07);

  const SolidPrimitive segment = SolidPrimitive::capsule({0, 0, 0}, {0, 0.3, 0}, 0.0);
  const SphereFitOptions o{0.01, 256};
  const std::vector<LinkPrimitive> small = fit_link_spheres({segment}, o, "arm.spheres");
  for (const LinkPrimitive& b : small) EXPECT_LE(b.radius, o.max_excess + 1e-8);
  // Spacing d, radius d / 2 <= max_excess: at least length / (2 max_excess) spheres.
  EXPECT_GE(static_cast<double>(small.size()), 0.3 / (2 * o.max_excess));
  EXPECT_LE(uncovered_distance(segment, small, 200), 1e-9);
}

TEST(SphereModel, ALargerExcessNeverNeedsMoreSpheres) {
  std::mt19937 rng(7);
  for (int i = 0; i < 30; ++i) {
    const SolidPrimitive s = random_solid(rng, i);
    size_t previous = std::numeric_limits<size_t>::max();
    for (double excess : {0.004, 0.008, 0.016, 0.032, 0.064}) {
      const size_t n = fit_link_spheres({s}, {excess, 4096}, "arm.spheres").size();
      if (s.kind != SolidPrimitive::Kind::Cylinder) {  // cylinder cells: not monotone
        EXPECT_LE(n, previous) << i;
      }
      previous = n;
    }
  }
}

TEST(SphereModel, ACylinderCappedBySpheresGetsFewSpheresOnItsAxis) {
  // robots/panda.urdf's links: a cylinder closed by two spheres of its radius.
  const Eigen::Isometry3d pose(Eigen::Translation3d(0, 0, -0.155));
  const std::vector<SolidPrimitive> link{SolidPrimitive::cylinder(pose, 0.06, 0.21),
                                         SolidPrimitive::sphere({0, 0, -0.05}, 0.06),
                                         SolidPrimitive::sphere({0, 0, -0.26}, 0.06)};
  // 5 mm: three spheres reach exactly max_excess out radially (within rounding).
  for (double excess : {0.005, 0.01, 0.02}) {
    const SphereFitOptions o{excess, 256};
    const std::vector<LinkPrimitive> capped = fit_link_spheres(link, o, "arm.spheres");
    // The two spheres, and on the axis slabs of half-thickness up to sqrt(2 r e + e^2) (two more at most).
    EXPECT_LE(static_cast<double>(capped.size()), 2 + std::ceil(0.105 / std::sqrt(2 * 0.06 * excess + excess * excess)) + 2)
        << excess;
    // Alone, its flat ends get thin layers of cells and the middle spheres on the axis: within the
    // default max_spheres_per_primitive from 1 cm up.
    const std::vector<LinkPrimitive> alone =
        fit_link_spheres({link[0]}, {excess, excess >= 0.01 ? SphereFitOptions{}.max_spheres_per_primitive : 4096},
                         "arm.spheres");
    EXPECT_LE(sphere_excess({link[0]}, alone, 3000), excess + 1e-8) << excess;
    EXPECT_LE(uncovered_distance(link[0], alone, 48), 1e-9) << excess;
    EXPECT_LT(capped.size(), alone.size()) << excess;  // the flat ends need cells only when nothing covers them
    EXPECT_LE(sphere_excess(link, capped, 3000), o.max_excess + 1e-8) << excess;
    for (const SolidPrimitive& s : link) EXPECT_LE(uncovered_distance(s, capped, 48), 1e-9) << excess;
  }
}

TEST(SphereModel, AFitThatCannotMeetItsOptionsIsAnInputError) {
  const SolidPrimitive box = SolidPrimitive::box(Eigen::Isometry3d::Identity(), {1.0, 1.0, 1.0});
  try {
    fit_link_spheres({box}, {0.001, 8}, "arm.spheres");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arm.spheres");
    EXPECT_NE(std::string(e.what()).find("max_spheres_per_primitive"), std::string::npos) << e.what();
  }
  EXPECT_THROW(fit_link_spheres({box}, {0.0, 8}, "arm.spheres"), InputError);
  EXPECT_THROW(fit_link_spheres({box}, {std::nan(""), 8}, "arm.spheres"), InputError);
  EXPECT_THROW(fit_link_spheres({box}, {0.01, 0}, "arm.spheres"), InputError);
  EXPECT_THROW(fit_link_spheres({SolidPrimitive::cylinder(Eigen::Isometry3d::Identity(), -1.0, 1.0)}, {},
                                "arm.spheres"),
               InputError);
  try {
    check_sphere_fit_options({-1.0, 8}, "arm.spheres");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arm.spheres.max_excess");
  }
}

TEST(SphereModel, TheModelOfAnArmKeepsItsLinksAndSelfPairsAndIsConservative) {
  std::mt19937 rng(3);
  const Chain chain = test::random_chain(rng, 6, false);
  const ArmCollisionModel capsules(chain, {0.04}, {{1, 4}, {2, 6}});
  const SphereFitOptions o{0.01, 256};
  const ArmCollisionModel spheres = sphere_model(chain, capsules, o);
  ASSERT_EQ(spheres.num_links(), capsules.num_links());
  EXPECT_EQ(spheres.self_pairs(), capsules.self_pairs());
  for (int p = 0; p < spheres.num_primitives(); ++p)
    EXPECT_EQ(spheres.primitive(p).kind, LinkPrimitive::Kind::Sphere);
  for (int k = 0; k < spheres.num_links(); ++k) EXPECT_GT(spheres.link_end(k), spheres.link_begin(k));

  // Against obstacles: the spheres are never farther than the capsules, and at
  // most max_excess nearer.
  const ArmCollisionModel capsules_only(chain, {0.04}, {}, false);
  const ArmCollisionModel spheres_only = sphere_model(chain, capsules_only, o);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Shape> balls;
  for (int i = 0; i < 6; ++i) balls.push_back(Shape::sphere(Eigen::Vector3d(u(rng), u(rng), u(rng)), 0.05));
  const Shapes shapes(balls);
  VirtualArms arms(chain, {}, Task::spatial_xyz());
  KinematicsData kin(arms);
  ArmCollisionData dc(capsules_only), ds(spheres_only);
  for (int trial = 0; trial < 50; ++trial) {
    compute_positions(arms, test::random_q(rng, chain.dof()), kin);
    const double c = arm_clearance_3d(capsules_only, shapes, kin, dc).distance;
    const double s = arm_clearance_3d(spheres_only, shapes, kin, ds).distance;
    EXPECT_LE(s, c + 1e-9);
    EXPECT_GE(s, c - o.max_excess - 1e-9);
  }
}

TEST(SphereModel, ExplicitSelfPairsOutOfRangeAreInputErrors) {
  std::mt19937 rng(5);
  const Chain chain = test::random_chain(rng, 3, false);
  std::vector<std::vector<LinkPrimitive>> prims(3, {LinkPrimitive::sphere({0, 0, 0}, 0.01)});
  EXPECT_EQ(ArmCollisionModel::with_self_pairs(chain, prims, {{2, 0}}).self_pairs(), (std::vector<LinkPair>{{0, 2}}));
  try {
    ArmCollisionModel::with_self_pairs(chain, prims, {{0, 3}});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "arm.self_pairs[1]");
  }
}

}  // namespace
}  // namespace varm
