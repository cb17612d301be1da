// Whole-arm clearance in 3D: the segment-segment distance, the self-collision
// pairs of a Panda-like chain, and the clearance of an arm of capsules among
// shapes, against brute force and against FCL's broadphase + distance.

#include "varm/geometry/arm_collision.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/fcl_arm.hpp"
#include "support/sample_arms.hpp"
#include "support/sanitize.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

constexpr double kArm3dInfinity = std::numeric_limits<double>::infinity();

// The distance of segments [a, b] and [c, d] by sampling both on a grid and
// refining each sample's partner exactly (point-segment): an upper bound
// within (grid step * segment length) of the true distance.
double sampled_segment_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                const Eigen::Vector3d& d, int samples) {
  auto point_segment = [](const Eigen::Vector3d& p, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const Eigen::Vector3d e = v - u;
    const double t = e.squaredNorm() > 0 ? std::clamp((p - u).dot(e) / e.squaredNorm(), 0.0, 1.0) : 0.0;
    return (u + t * e - p).norm();
  };
  double best = kArm3dInfinity;
  for (int i = 0; i <= samples; ++i) {
    const double s = static_cast<double>(i) / samples;
    best = std::min(best, point_segment(a + s * (b - a), c, d));
    best = std::min(best, point_segment(c + s * (d - c), a, b));
  }
  return best;
}

TEST(SegmentSegment3d, NeverAboveAnySampleAndItsPointsRealiseIt) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Vector3d a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    Eigen::Vector3d c(u(rng), u(rng), u(rng)), d(u(rng), u(rng), u(rng));
    switch (trial % 5) {
      case 1: b = a; break;                                      // a point and a segment
      case 2: d = c; break;                                      // a segment and a point
      case 3: d = c + (b - a) * u(rng); break;                   // parallel
      case 4: d = c + (b - a) + 1e-9 * Eigen::Vector3d(u(rng), u(rng), u(rng)); break;  // near-parallel
      default: break;
    }
    const SegmentPair3d r = segment_segment_3d(a, b, c, d);
    ASSERT_GE(r.s, 0.0);
    ASSERT_LE(r.s, 1.0);
    ASSERT_GE(r.t, 0.0);
    ASSERT_LE(r.t, 1.0);
    EXPECT_NEAR((r.on_first - (a + r.s * (b - a))).norm(), 0.0, 1e-12);
    EXPECT_NEAR((r.on_second - (c + r.t * (d - c))).norm(), 0.0, 1e-12);
    EXPECT_NEAR(r.distance, (r.on_second - r.on_first).norm(), 1e-12);
    // The sampled distance is an upper bound, within a step of the true one.
    const double sampled = sampled_segment_distance(a, b, c, d, 400);
    EXPECT_LE(r.distance, sampled + 1e-12) << "trial " << trial;
    EXPECT_GE(r.distance, sampled - 0.02) << "trial " << trial;
    // Symmetric.
    EXPECT_NEAR(segment_segment_3d(c, d, a, b).distance, r.distance, 1e-12);
  }
}

TEST(SegmentSegment3d, NearParallelAndDegenerateCasesAreExact) {
  // Nearly parallel, overlapping along x, 1 mm apart: the minimum is at c.
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.2, 1e-3, 0), d(0.8, 1e-3 + 1e-12, 0);
  EXPECT_NEAR(segment_segment_3d(a, b, c, d).distance, 1e-3, 1e-15);
  // Exactly parallel and overlapping; and collinear, apart by 0.5.
  EXPECT_NEAR(segment_segment_3d(a, b, {0.5, 0, 2}, {1.5, 0, 2}).distance, 2.0, 1e-15);
  EXPECT_NEAR(segment_segment_3d(a, b, {1.5, 0, 0}, {3, 0, 0}).distance, 0.5, 1e-15);
  // Two points, and crossing segments.
  EXPECT_NEAR(segment_segment_3d(a, a, {0, 3, 4}, {0, 3, 4}).distance, 5.0, 1e-15);
  const SegmentPair3d x = segment_segment_3d({-1, 0, 0}, {1, 0, 0}, {0, -1, 0.25}, {0, 1, 0.25});
  EXPECT_NEAR(x.distance, 0.25, 1e-15);
  EXPECT_NEAR(x.s, 0.5, 1e-15);
  EXPECT_NEAR(x.t, 0.5, 1e-15);
}

// Paper numbering (1-based) of the model's self pairs.
std::vector<LinkPair> paper_pairs(const ArmCollisionModel& model) {
  std::vector<LinkPair> out;
  for (const LinkPair& p : model.self_pairs()) out.push_back({p[0] + 1, p[1] + 1});
  return out;
}

TEST(ArmCollisionModel, ThePandaLikeChainHasTheReadmesFrames) {
  // robots/README.md: at q = 0 the TCP is at (0.088, 0, 0.8226) with z pointing down.
  const VirtualArms arms(test::panda_like_chain(), {}, Task::spatial_xyz());
  KinematicsData kin(arms);
  compute_positions(arms, Eigen::VectorXd::Zero(7), kin);
  EXPECT_NEAR((kin.tip.translation() - Eigen::Vector3d(0.088, 0, 0.8226)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((kin.tip.linear().col(2) + Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-12);
  EXPECT_NEAR((kin.points.col(0) - kin.tip.translation()).norm(), 0.0, 1e-12);  // the actual end-point
}

TEST(ArmCollisionModel, PandaSelfPairsExcludeExactlyThoseTouchingAtAJoint) {
  const Chain chain = test::panda_like_chain();
  const ArmCollisionModel model(chain, {0.05});
  // Links 1 and 5 have zero-length segments: spheres at their joints.
  EXPECT_EQ(model.primitive(0).kind, LinkPrimitive::Kind::Sphere);
  EXPECT_EQ(model.primitive(4).kind, LinkPrimitive::Kind::Sphere);
  for (int k : {1, 2, 3, 5, 6}) EXPECT_EQ(model.primitive(k).kind, LinkPrimitive::Kind::Capsule) << k;
  std::vector<LinkPair> expected;
  for (int i = 1; i <= 7; ++i)
    for (int j = i + 2; j <= 7; ++j)
      if (!(i == 4 && j == 6)) expected.push_back({i, j});  // 4 and 6 touch through 5
  EXPECT_EQ(paper_pairs(model), expected);
  EXPECT_TRUE(model.touch(3, 5));
  EXPECT_FALSE(model.touch(0, 2));  // link 1 is zero-length, but link 2 between 1 and 3 is not
  EXPECT_TRUE(model.touch(0, 1));
  // A user list removes more, in either order; without self-collision there are none.
  const ArmCollisionModel fewer(chain, {0.05}, {{4, 2}, {5, 7}, {1, 2}});
  expected.erase(std::remove(expected.begin(), expected.end(), LinkPair{2, 4}), expected.end());
  expected.erase(std::remove(expected.begin(), expected.end(), LinkPair{5, 7}), expected.end());
  EXPECT_EQ(paper_pairs(fewer), expected);
  EXPECT_TRUE(ArmCollisionModel(chain, {0.05}, {}, false).self_pairs().empty());
}

TEST(ArmCollisionModel, BadRadiiAndPairsNameTheirField) {
  const Chain chain = test::panda_like_chain();
  auto field_of = [](auto&& build) {
    try {
      build();
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("no error");
  };
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, std::vector<double>{0.1, 0.1}); }), "arm.link_radius");
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, std::vector<double>{-0.1}); }), "arm.link_radius");
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, {0.1, 0.1, 0.1, NAN, 0.1, 0.1, 0.1}); }), "arm.link_radius[4]");
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, {0.1}, {{1, 3}, {2, 2}}); }), "arm.ignore_self_pairs[2]");
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, {0.1}, {{0, 3}}); }), "arm.ignore_self_pairs[1]");
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel(chain, {0.1}, {{3, 8}}); }), "arm.ignore_self_pairs[1]");
  std::vector<std::vector<LinkPrimitive>> prims(7);
  prims[2].push_back(LinkPrimitive::capsule({0, 0, 0}, {0.1, 0, 0}, -1.0));
  EXPECT_EQ(field_of([&] { (void)ArmCollisionModel::with_primitives(chain, prims); }), "arm.collision[3]");
  try {
    ArmCollisionModel(chain, {0.1}, {{2, 2}});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("two different links in 1..7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[2, 2]"), std::string::npos) << e.what();
  }
}

// Every pair measured, no pruning: the reference of the pruned queries.
struct BruteForce {
  double arm = kArm3dInfinity;
  Eigen::VectorXd links;
};
BruteForce brute_force(const ArmCollisionModel& model, const Shapes& shapes, ArmCollisionData& placed) {
  BruteForce r;
  r.links = Eigen::VectorXd::Constant(model.num_links(), kArm3dInfinity);
  for (int p = 0; p < model.num_primitives(); ++p) {
    const int k = model.primitive_link(p);
    for (int o = 0; o < shapes.size(); ++o) {
      const double d = segment_proximity(shapes[o], placed.a.col(p), placed.b.col(p)).distance -
                       model.primitive(p).radius;
      r.links[k] = std::min(r.links[k], d);
    }
  }
  for (const LinkPair& pair : model.self_pairs())
    for (int p = model.link_begin(pair[0]); p < model.link_end(pair[0]); ++p)
      for (int q = model.link_begin(pair[1]); q < model.link_end(pair[1]); ++q) {
        const double d = segment_segment_3d(placed.a.col(p), placed.b.col(p), placed.a.col(q), placed.b.col(q)).distance -
                         model.primitive(p).radius - model.primitive(q).radius;
        r.links[pair[0]] = std::min(r.links[pair[0]], d);
        r.links[pair[1]] = std::min(r.links[pair[1]], d);
      }
  r.arm = r.links.minCoeff();
  return r;
}

// The capsule models, many-sphere models of them (issue 29: spheres at most
// 2 cm apart along each capsule) and a model with both on every link.
std::vector<ArmCollisionModel> capsule_and_sphere_models(const Chain& chain) {
  const ArmCollisionModel capsules(chain, {0.04});
  const ArmCollisionModel hand = test::panda_with_hand(chain);
  const ArmCollisionModel coarse = test::spheres_along_capsules(chain, hand, 0.05);
  std::vector<std::vector<LinkPrimitive>> both(static_cast<size_t>(chain.dof()));
  for (const ArmCollisionModel* m : {&hand, &coarse})
    for (int p = 0; p < m->num_primitives(); ++p)
      both[static_cast<size_t>(m->primitive_link(p))].push_back(m->primitive(p));
  return {capsules, hand, test::spheres_along_capsules(chain, capsules, 0.02),
          test::spheres_along_capsules(chain, hand, 0.02), ArmCollisionModel::with_primitives(chain, both, {{2, 4}})};
}

TEST(ArmClearance3d, PrunedQueriesEqualBruteForceAndAgreeWithEachOther) {
  std::mt19937 rng(11);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  KinematicsData kin(arms);
  for (const ArmCollisionModel& model : capsule_and_sphere_models(chain)) {
    ArmCollisionData work(model);
    Eigen::VectorXd links(model.num_links());
    for (int trial = 0; trial < test::sized(300, 75); ++trial) {
      // Twenty primitives, the ground 5 cm below the base (an unbounded box) and a triangle surface.
      std::vector<Shape> all = test::random_shapes(rng, 20).all();
      all.push_back(Shape::plane(Eigen::Vector3d::UnitZ(), -0.05));
      TriangleMesh tetra;
      const Eigen::Vector3d corner(0.5 * std::cos(trial), 0.5 * std::sin(trial), 0.4);
      tetra.vertices = {corner, corner + Eigen::Vector3d(0.2, 0, 0), corner + Eigen::Vector3d(0, 0.2, 0),
                        corner + Eigen::Vector3d(0, 0, 0.2)};
      tetra.triangles = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
      all.push_back(Shape::mesh(tetra));
      const Shapes shapes(all);
      compute_positions(arms, test::random_within_limits(rng, chain), kin);
      place_primitives(model, kin, work);
      const BruteForce ref = brute_force(model, shapes, work);
      const ArmClearance c = arm_clearance_3d(model, shapes, kin, work);
      ASSERT_EQ(c.distance, ref.arm) << "trial " << trial;
      link_clearances_3d(model, shapes, kin, work, links);
      for (int k = 0; k < model.num_links(); ++k) EXPECT_EQ(links[k], ref.links[k]) << "link " << k;
      for (int k = 0; k < model.num_links(); ++k)
        EXPECT_EQ(link_nearest_3d(model, shapes, kin, work, k).distance, ref.links[k]) << "link " << k;
      EXPECT_EQ(in_collision_3d(model, shapes, kin, work), ref.arm <= 0.0);
      // Below a cutoff the value is exact; above, at least the cutoff.
      for (double cutoff : {0.01, 0.05, 0.2}) {
        const double cut = arm_clearance_3d(model, shapes, kin, work, cutoff).distance;
        if (ref.arm < cutoff) {
          EXPECT_EQ(cut, ref.arm);
        } else {
          EXPECT_GE(cut, cutoff);
        }
        link_clearances_3d(model, shapes, kin, work, links, cutoff);
        for (int k = 0; k < model.num_links(); ++k) {
          if (ref.links[k] < cutoff) {
            EXPECT_EQ(links[k], ref.links[k]);
          } else {
            EXPECT_GE(links[k], cutoff);
          }
        }
        for (int k = 0; k < model.num_links(); ++k) {
          const double d = link_nearest_3d(model, shapes, kin, work, k, cutoff).distance;
          if (ref.links[k] < cutoff) {
            EXPECT_EQ(d, ref.links[k]);
          } else {
            EXPECT_GE(d, cutoff);
          }
        }
      }
    }
  }
}

void expect_same_pair(const ArmClearance& a, const ArmClearance& b, const std::string& what) {
  EXPECT_EQ(a.distance, b.distance) << what;
  EXPECT_EQ(a.link, b.link) << what;
  if (a.link < 0 || b.link < 0) return;  // not below the cutoff: the pair is unspecified
  EXPECT_EQ(a.primitive, b.primitive) << what;
  EXPECT_EQ(a.obstacle, b.obstacle) << what;
  EXPECT_EQ(a.other_link, b.other_link) << what;
  EXPECT_EQ(a.other_primitive, b.other_primitive) << what;
  EXPECT_EQ(a.on_link, b.on_link) << what;
  EXPECT_EQ(a.on_other, b.on_other) << what;
}

// link_clearances_3d leaves each link's nearest pair in the workspace
// (issue 29: the planner's Step 5 needs no second query), as
// link_nearest_3d finds it with the same cutoff, on capsule and sphere models.
TEST(ArmClearance3d, LinkClearancesLeaveEachLinksNearestPairAsLinkNearestFindsIt) {
  std::mt19937 rng(29);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  KinematicsData kin(arms);
  int found = 0, self = 0, none = 0;
  for (const ArmCollisionModel& model : capsule_and_sphere_models(chain)) {
    ArmCollisionData work(model);
    ArmCollisionData other(model);
    Eigen::VectorXd links(model.num_links());
    for (int trial = 0; trial < 100; ++trial) {
      const Shapes shapes = test::random_shapes(rng, 20);
      compute_positions(arms, test::random_within_limits(rng, chain), kin);
      for (double cutoff : {0.01, 0.05, 0.2, kArm3dInfinity}) {
        link_clearances_3d(model, shapes, kin, work, links, cutoff);
        for (int k = 0; k < model.num_links(); ++k) {
          const ArmClearance ref = link_nearest_3d(model, shapes, kin, other, k, cutoff);
          const ArmClearance& kept = work.nearest[static_cast<size_t>(k)];
          EXPECT_EQ(kept.distance, links[k]);
          expect_same_pair(kept, ref, "trial " + std::to_string(trial) + " link " + std::to_string(k));
          found += ref.link >= 0;
          self += ref.link >= 0 && ref.obstacle < 0;
          none += ref.link < 0;
        }
      }
    }
  }
  EXPECT_GT(found, 500);
  EXPECT_GT(self, 50);
  EXPECT_GT(none, 500);
}

TEST(ArmClearance3d, NearestPointsRealiseTheDistance) {
  std::mt19937 rng(12);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  int obstacle_pairs = 0, link_pairs = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Shapes shapes = test::random_shapes(rng, 20);
    compute_positions(arms, test::random_within_limits(rng, chain), kin);
    const ArmClearance c = arm_clearance_3d(model, shapes, kin, work);
    ASSERT_GE(c.link, 0);
    ASSERT_EQ(model.primitive_link(c.primitive), c.link);
    // on_link lies on the primitive's axis.
    const Eigen::Vector3d a = work.a.col(c.primitive), b = work.b.col(c.primitive);
    EXPECT_NEAR(segment_segment_3d(a, b, c.on_link, c.on_link).distance, 0.0, 1e-12);
    double radii = model.primitive(c.primitive).radius;
    if (c.obstacle >= 0) {
      ++obstacle_pairs;
      // Apart, on_other lies on the shape's surface.
      if (c.distance > 0) {
        EXPECT_NEAR(point_proximity(shapes[c.obstacle], c.on_other).distance, 0.0, 1e-9)
            << to_string(shapes[c.obstacle].kind());
      }
    } else {
      ++link_pairs;
      ASSERT_GT(c.other_link, c.link);
      ASSERT_EQ(model.primitive_link(c.other_primitive), c.other_link);
      radii += model.primitive(c.other_primitive).radius;
      EXPECT_NEAR(segment_segment_3d(work.a.col(c.other_primitive), work.b.col(c.other_primitive), c.on_other,
                                     c.on_other).distance, 0.0, 1e-12);
    }
    if (c.distance > 0) {
      EXPECT_NEAR((c.on_other - c.on_link).norm() - radii, c.distance, 1e-9);
    }
  }
  EXPECT_GT(obstacle_pairs, 0);
  EXPECT_GT(link_pairs, 0);
}

// link_pair_nearest_3d is the least distance over the two links' primitive
// pairs (brute force, less the radii), realised by its points, and says
// "nothing below the cutoff" (link -1) exactly when that least is not below it.
TEST(ArmClearance3d, LinkPairNearestIsTheLeastOverThePrimitivePairs) {
  std::mt19937 rng(13);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const ArmCollisionModel model = test::panda_with_hand(chain);
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  int below = 0, beyond = 0;
  for (int trial = 0; trial < 200; ++trial) {
    compute_positions(arms, test::random_within_limits(rng, chain), kin);
    place_primitives(model, kin, work);
    for (const LinkPair& pair : model.self_pairs()) {
      const int i = pair[0], j = pair[1];
      double brute = INFINITY;
      for (int p = model.link_begin(i); p < model.link_end(i); ++p)
        for (int q = model.link_begin(j); q < model.link_end(j); ++q)
          brute = std::min(brute, segment_segment_3d(work.a.col(p), work.b.col(p), work.a.col(q), work.b.col(q)).distance -
                                      model.primitive(p).radius - model.primitive(q).radius);
      const double cutoff = 0.1;
      const ArmClearance c = link_pair_nearest_3d(model, work, i, j, cutoff);
      if (!(brute < cutoff)) {
        ++beyond;
        EXPECT_LT(c.link, 0);
        continue;
      }
      ++below;
      ASSERT_EQ(c.link, i);
      ASSERT_EQ(c.other_link, j);
      EXPECT_NEAR(c.distance, brute, 1e-12);
      EXPECT_NEAR((c.on_other - c.on_link).norm() - model.primitive(c.primitive).radius -
                      model.primitive(c.other_primitive).radius,
                  c.distance, 1e-9);
    }
  }
  EXPECT_GT(below, 50);
  EXPECT_GT(beyond, 50);
}

TEST(ArmClearance3d, AgreesWithFclBroadphaseDistance) {
  std::mt19937 rng(13);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  KinematicsData kin(arms);
  int apart = 0, touching = 0;
  double worst = 0.0;
  for (const ArmCollisionModel& model : {ArmCollisionModel(chain, {0.04}, {{2, 4}}), test::panda_with_hand(chain)}) {
    ArmCollisionData work(model);
    for (int scene = 0; scene < 20; ++scene) {
      const Shapes shapes = test::random_shapes(rng, 20);
      // FCL's own GJK, run to a tolerance of 1e-9 (its default libccd one
      // stops at 1e-6 and is 5e-5 m off on some cylinders).
      fcl::DistanceRequestd request;
      request.gjk_solver_type = fcl::GST_INDEP;
      request.distance_tolerance = 1e-9;
      test::FclArmScene fcl_scene(model, shapes, request);
      for (int trial = 0; trial < 25; ++trial) {
        compute_positions(arms, test::random_within_limits(rng, chain), kin);
        const ArmClearance ours = arm_clearance_3d(model, shapes, kin, work);
        fcl_scene.update(kin);
        const double theirs = fcl_scene.distance();
        if (theirs > 1e-6) {
          ++apart;
          // FCL's distance is that of two points of the shapes (GJK for boxes
          // and cylinders stops when its steps fall below its tolerance): an
          // upper bound, near the true distance (measured: within 1e-8 m).
          EXPECT_LE(ours.distance, theirs + 1e-12) << "scene " << scene << " trial " << trial;
          EXPECT_GE(ours.distance, theirs - 1e-7) << "scene " << scene << " trial " << trial;
          worst = std::max(worst, theirs - ours.distance);
        } else {
          ++touching;
          EXPECT_LE(ours.distance, 2e-6) << "scene " << scene << " trial " << trial;
        }
      }
    }
  }
  EXPECT_GT(apart, 100);
  EXPECT_GT(touching, 20);
  RecordProperty("largest_fcl_minus_varm_m", std::to_string(worst));
}

TEST(ArmClearance3d, QueriesAllocateNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable here";
  std::mt19937 rng(14);
  const Chain chain = test::panda_like_chain();
  const VirtualArms arms(chain, {}, Task::spatial_xyz());
  const Shapes shapes = test::random_shapes(rng, 20);
  KinematicsData kin(arms);
  // Capsules and many spheres (the link pairs' culling lists are sized once).
  for (const ArmCollisionModel& model : capsule_and_sphere_models(chain)) {
    ArmCollisionData work(model);
    Eigen::VectorXd links(model.num_links());
    const Eigen::VectorXd q = test::random_within_limits(rng, chain);
    test::AllocationCounter counter;
    compute_positions(arms, q, kin);
    const double c = arm_clearance_3d(model, shapes, kin, work).distance;
    link_clearances_3d(model, shapes, kin, work, links, 0.1);
    link_clearances_3d(model, shapes, kin, work, links);
    double nearest = kArm3dInfinity;
    for (int k = 0; k < model.num_links(); ++k)
      nearest = std::min(nearest, link_nearest_3d(model, shapes, kin, work, k, 0.1).distance);
    const bool hit = in_collision_3d(model, shapes, kin, work);
    EXPECT_EQ(counter.count(), 0u);
    EXPECT_EQ(nearest, std::min(c, nearest));
    EXPECT_EQ(hit, c <= 0);
  }
}

}  // namespace
}  // namespace varm
