// The vectorized sphere checker against itself (AVX2 and portable kernels,
// lane for lane) and against the exact double clearance of the same sphere
// model (arm_clearance_3d, check_piece): conservative, and sharp up to the
// documented float bound.

#include "varm/geometry/sphere_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "support/random.hpp"
#include "support/sphere_check_scenes.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {
namespace {

struct Scene {
  Chain chain = test::panda_urdf_chain();
  VirtualArms arms{chain, {}, Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_sphere_model(chain);
  Shapes shapes;
};

// 20 mixed primitives around the arm, and with `extra` a ground plane below the base.
Shapes scene_shapes(std::mt19937& rng, bool extra) {
  std::vector<Shape> all = test::random_shapes(rng, 20).all();
  if (extra) all.push_back(Shape::plane(Eigen::Vector3d(0.1, 0.0, 1.0), -0.05));
  return Shapes(all);
}

// Within the limits, and every fourth beyond them (revolute values up to 10 rad: the reduction to [-pi, pi]).
Eigen::VectorXd random_configuration(std::mt19937& rng, const Chain& chain, int i) {
  return i % 4 == 3 ? test::random_vector(rng, chain.dof(), -10.0, 10.0) : test::random_within_limits(rng, chain);
}

double exact_clearance(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                       const Eigen::VectorXd& q) {
  KinematicsData kin(arms);
  ArmCollisionData work(model);
  compute_positions(arms, q, kin);
  return arm_clearance_3d(model, shapes, kin, work).distance;
}
double exact_clearance(const Scene& s, const Eigen::VectorXd& q) { return exact_clearance(s.arms, s.model, s.shapes, q); }

bool has_avx2() {
#if defined(__x86_64__) || defined(__i386__)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

TEST(SphereCheck, SimdAndScalarKernelsAgreeLaneForLane) {
  if (!has_avx2()) GTEST_SKIP() << "no AVX2 on this CPU: only the portable kernel runs";
  std::mt19937 rng(291);
  int valid = 0, invalid = 0;
  for (int scene = 0; scene < 6; ++scene) {
    Scene s;
    s.shapes = scene_shapes(rng, scene % 2 == 1);
    SphereCheckOptions o;
    o.margin = 0.01 * scene;
    const SphereChecker simd(s.chain, s.model, s.shapes, o);
    o.force_scalar = true;
    const SphereChecker scalar(s.chain, s.model, s.shapes, o);
    ASSERT_EQ(simd.lanes(), 8);
    ASSERT_EQ(scalar.lanes(), 1);
    Eigen::MatrixXd qs(7, 61);  // not a multiple of 8: the last call has idle lanes
    for (int i = 0; i < qs.cols(); ++i) qs.col(i) = random_configuration(rng, s.chain, i);
    const std::uint64_t a = simd.valid_batch(qs), b = scalar.valid_batch(qs);
    EXPECT_EQ(a, b) << "scene " << scene;
    for (int i = 0; i < qs.cols(); ++i) {
      const bool v = simd.valid(qs.col(i));
      EXPECT_EQ(v, ((a >> i) & 1u) != 0) << "scene " << scene << " configuration " << i;
      (v ? valid : invalid) += 1;
    }
    EXPECT_EQ(a >> qs.cols(), 0u);
    for (int i = 0; i + 1 < qs.cols(); ++i)
      for (bool check_start : {false, true})
        EXPECT_EQ(simd.motion_valid(qs.col(i), qs.col(i + 1), check_start),
                  scalar.motion_valid(qs.col(i), qs.col(i + 1), check_start))
            << "scene " << scene << " motion " << i;
  }
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 20);
}

// valid => exact clearance > margin; exact clearance > margin + 4 eps => valid.
TEST(SphereCheck, ConservativeAndSharpAgainstTheExactClearance) {
  std::mt19937 rng(292);
  int valid = 0, invalid = 0;
  for (int scene = 0; scene < 4; ++scene) {
    Scene s;
    s.shapes = scene_shapes(rng, scene % 2 == 0);
    for (double margin : {0.0, 0.004, 0.03}) {
      SphereCheckOptions o;
      o.margin = margin;
      for (bool force_scalar : {false, true}) {
        o.force_scalar = force_scalar;
        const SphereChecker check(s.chain, s.model, s.shapes, o);
        const double tol = 4 * check.float_bound();
        EXPECT_GT(check.float_bound(), 0.0);
        EXPECT_LT(check.float_bound(), 1e-3);
        Eigen::MatrixXd qs(7, 40);
        for (int i = 0; i < qs.cols(); ++i) qs.col(i) = random_configuration(rng, s.chain, i);
        const std::uint64_t batch = check.valid_batch(qs);
        for (int i = 0; i < qs.cols(); ++i) {
          const double exact = exact_clearance(s, qs.col(i));
          const bool v = check.valid(qs.col(i));
          EXPECT_EQ(v, ((batch >> i) & 1u) != 0);
          if (v) {
            EXPECT_GT(exact, margin) << "valid but the exact clearance is " << exact;
          }
          if (exact > margin + tol) {
            EXPECT_TRUE(v) << "exact clearance " << exact << " > " << margin + tol;
          }
          (v ? valid : invalid) += 1;
        }
      }
    }
  }
  EXPECT_GT(valid, 50);
  EXPECT_GT(invalid, 50);
}

// A general chain: tilted joint origins, joint axes off z, a prismatic
// joint, non-zero link lengths and a base transform (the turned frames and
// the general rotation path of the kernels).
TEST(SphereCheck, GeneralChainsAgreeWithTheExactClearance) {
  std::mt19937 rng(298);
  int valid = 0, invalid = 0;
  for (int arm = 0; arm < 4; ++arm) {
    std::vector<LinkSpec> links(6);
    for (size_t k = 0; k < links.size(); ++k) {
      LinkSpec& l = links[k];
      const Eigen::Vector3d dir = test::random_vector(rng, 3).normalized();
      l.origin = Eigen::Translation3d(test::random_vector(rng, 3, -0.15, 0.15)) *
                 Eigen::AngleAxisd(test::random_vector(rng, 1, -3.0, 3.0)[0], dir);
      l.axis = k == 1 ? Eigen::Vector3d::UnitZ() : k == 2 ? Eigen::Vector3d(0, 0, -1) : Eigen::Vector3d(test::random_vector(rng, 3));
      l.length = k % 2 == 0 ? 0.0 : 0.12;
      if (k == 3) {
        l.joint = JointType::Prismatic;
        l.limits = JointLimits{-0.2, 0.3};
      } else {
        l.limits = JointLimits{-3.0, 3.0};
      }
    }
    const Eigen::Isometry3d base = Eigen::Translation3d(0.1, -0.2, 0.3) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized());
    const Chain chain(links, base);
    const VirtualArms arms(chain, {}, Task::spatial_xyz());
    std::vector<std::vector<LinkPrimitive>> prims(links.size());
    for (int k = 0; k < chain.dof(); ++k)
      for (int i = 0; i < 3; ++i)
        prims[static_cast<size_t>(k)].push_back(LinkPrimitive::sphere(
            chain.segment_end(k) * (i / 2.0) + test::random_vector(rng, 3, -0.03, 0.03), 0.02 + 0.02 * i));
    const ArmCollisionModel model = ArmCollisionModel::with_primitives(chain, prims);
    const Shapes shapes = scene_shapes(rng, true);
    for (double margin : {0.0, 0.01}) {
      SphereCheckOptions o;
      o.margin = margin;
      const SphereChecker check(chain, model, shapes, o);
      o.force_scalar = true;
      const SphereChecker scalar(chain, model, shapes, o);
      Eigen::MatrixXd qs(6, 48);
      for (int i = 0; i < qs.cols(); ++i) qs.col(i) = test::random_within_limits(rng, chain);
      EXPECT_EQ(check.valid_batch(qs), scalar.valid_batch(qs));
      for (int i = 0; i < qs.cols(); ++i) {
        const double exact = exact_clearance(arms, model, shapes, qs.col(i));
        const bool v = check.valid(qs.col(i));
        if (v) {
          EXPECT_GT(exact, margin) << "arm " << arm << ": valid but the exact clearance is " << exact;
        }
        if (exact > margin + 4 * check.float_bound()) {
          EXPECT_TRUE(v) << "arm " << arm << ": exact clearance " << exact;
        }
        (v ? valid : invalid) += 1;
      }
    }
  }
  EXPECT_GT(valid, 30);
  EXPECT_GT(invalid, 30);
}

// At a margin just below a configuration's exact clearance it is valid, at
// that clearance it is not: both implications hold to within the float bound.
TEST(SphereCheck, SharpAtTheMarginOfEachConfiguration) {
  std::mt19937 rng(293);
  Scene s;
  s.shapes = scene_shapes(rng, true);
  const SphereChecker probe(s.chain, s.model, s.shapes);
  int tested = 0;
  for (int i = 0; tested < 15 && i < 500; ++i) {
    const Eigen::VectorXd q = test::random_within_limits(rng, s.chain);
    const double exact = exact_clearance(s, q);
    if (!(exact > 0.01 && exact < 1.0)) continue;
    ++tested;
    SphereCheckOptions o;
    o.margin = exact;
    EXPECT_FALSE(SphereChecker(s.chain, s.model, s.shapes, o).valid(q)) << "clearance " << exact;
    o.margin = exact - 5 * probe.float_bound();
    EXPECT_TRUE(SphereChecker(s.chain, s.model, s.shapes, o).valid(q)) << "clearance " << exact;
  }
  EXPECT_EQ(tested, 15);
}

// With margin >= resolution + motion_step, motion_valid(a, b) (a valid) implies
// that the exact check_piece at that resolution passes a -> b.
TEST(SphereCheck, MotionValidImpliesTheExactPieceCheck) {
  std::mt19937 rng(294);
  Scene s;
  s.shapes = scene_shapes(rng, true);
  PathCheckOptions po;
  po.resolution = 0.002;
  SphereCheckOptions o;
  o.motion_step = 0.004;
  o.margin = po.resolution + o.motion_step;
  KinematicsData kin(s.arms);
  ArmCollisionData work(s.model);
  Eigen::VectorXd q(7);
  int passed = 0, refused = 0;
  for (bool force_scalar : {false, true}) {
    o.force_scalar = force_scalar;
    const SphereChecker check(s.chain, s.model, s.shapes, o);
    for (int i = 0; i < 60; ++i) {
      const Eigen::VectorXd a = test::random_within_limits(rng, s.chain);
      if (!check.valid(a)) continue;
      const Eigen::VectorXd b = a + test::random_vector(rng, 7, -0.6, 0.6);
      if (!check.motion_valid(a, b)) {
        ++refused;
        continue;
      }
      ++passed;
      EXPECT_TRUE(check.valid(b));
      const double ca = configuration_nearest(s.arms, s.model, s.shapes, a, kin, work).distance;
      const PieceCheckResult piece = check_piece(s.arms, s.model, s.shapes, a, b, ca, po, true, kin, work, q);
      EXPECT_TRUE(piece.collision_free) << "motion " << i << ": exact min clearance " << piece.min_clearance;
    }
  }
  EXPECT_GT(passed, 10);
  EXPECT_GT(refused, 5);
}

// Between two samples of a motion no link moves more than twice the motion
// step (LinkMotionBounds): every configuration is within one step of a sample.
TEST(SphereCheck, MotionSamplesFollowTheLinksMotionBounds) {
  std::mt19937 rng(295);
  Scene s;
  SphereCheckOptions o;
  o.motion_step = 0.01;
  const SphereChecker check(s.chain, s.model, s.shapes, o);
  const LinkMotionBounds bounds(s.chain, s.model);
  Eigen::VectorXd B(7);
  for (int i = 0; i < 20; ++i) {
    const Eigen::VectorXd a = test::random_within_limits(rng, s.chain);
    const Eigen::VectorXd b = a + test::random_vector(rng, 7, -1.0, 1.0);
    bounds.compute(a, b, B);
    const std::int64_t n = check.motion_samples(a, b);
    EXPECT_EQ(n, std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(B.maxCoeff() / (2 * o.motion_step)))));
    EXPECT_LE(B.maxCoeff() / static_cast<double>(n), 2 * o.motion_step);
    EXPECT_LE(B.maxCoeff(), motion_bound(s.arms, s.model, a, b) * (1 + 1e-12));  // never more samples than that bound asks
  }
  EXPECT_EQ(check.motion_samples(Eigen::VectorXd::Zero(7), Eigen::VectorXd::Zero(7)), 1);
  Eigen::VectorXd far = Eigen::VectorXd::Zero(7);
  far[0] = 1e12;
  EXPECT_EQ(check.motion_samples(Eigen::VectorXd::Zero(7), far), -1);
  EXPECT_FALSE(check.motion_valid(Eigen::VectorXd::Zero(7), far));
}

TEST(SphereCheck, NothingAllocatedPerCall) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocations are not counted in this build";
  std::mt19937 rng(296);
  Scene s;
  s.shapes = scene_shapes(rng, true);
  for (bool force_scalar : {false, true}) {
    SphereCheckOptions o;
    o.force_scalar = force_scalar;
    const SphereChecker check(s.chain, s.model, s.shapes, o);
    Eigen::MatrixXd qs(7, 16);
    for (int i = 0; i < qs.cols(); ++i) qs.col(i) = test::random_within_limits(rng, s.chain);
    const Eigen::VectorXd a = qs.col(0), b = qs.col(1);
    Eigen::VectorXd margins(7);
    test::AllocationCounter counter;
    int sum = 0;
    for (int i = 0; i < qs.cols(); ++i) sum += check.valid(qs.col(i));
    sum += static_cast<int>(check.valid_batch(qs) & 1u);
    sum += check.motion_valid(a, b);
    sum += check.motion_valid(a, b, true);
    sum += static_cast<int>(check.motion_samples(a, b));
    sum += check.motion_margins(a, b, margins);
    EXPECT_EQ(counter.count(), 0u);
    EXPECT_GE(sum, 0);
  }
}

TEST(SphereCheck, NonFiniteConfigurationsAreNotValid) {
  Scene s;
  const SphereChecker check(s.chain, s.model, s.shapes);
  Eigen::VectorXd q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;  // the Panda's ready pose
  ASSERT_TRUE(check.valid(q));
  Eigen::MatrixXd qs(7, 3);
  qs << q, q, q;
  qs(2, 1) = std::nan("");
  EXPECT_EQ(check.valid_batch(qs), 0b101u);
  Eigen::VectorXd bad = q;
  bad[5] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(check.valid(bad));
  EXPECT_FALSE(check.motion_valid(q, bad));
  EXPECT_FALSE(check.motion_valid(bad, q));
}

// A cone is checked as its enclosing cylinder, a mesh as its bounding box:
// still conservative; a mesh makes supported() false.
TEST(SphereCheck, ConesAndMeshesAreEnclosedConservatively) {
  std::mt19937 rng(297);
  Scene s;
  TriangleMesh mesh;
  mesh.vertices = {{0.3, -0.3, 0.2}, {0.6, 0.3, 0.3}, {0.4, 0.2, 0.8}};
  mesh.triangles = {{0, 1, 2}};
  s.shapes = Shapes({Shape::cone({-0.4, 0.2, 0.5}, {0.3, 0.2, 1.0}, 0.15, 0.4), Shape::mesh(mesh)});
  const SphereChecker check(s.chain, s.model, s.shapes);
  EXPECT_FALSE(check.supported());
  EXPECT_TRUE(SphereChecker(s.chain, s.model, Shapes({s.shapes[0]})).supported());
  int invalid = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::VectorXd q = test::random_within_limits(rng, s.chain);
    if (check.valid(q)) {
      EXPECT_GT(exact_clearance(s, q), 0.0);
    } else {
      ++invalid;
    }
  }
  EXPECT_GT(invalid, 0);
}

TEST(SphereCheck, BadInputNamesTheField) {
  Scene s;
  auto field_of = [&](const ArmCollisionModel& model, const SphereCheckOptions& o) -> std::string {
    try {
      SphereChecker check(s.chain, model, s.shapes, o);
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  std::vector<std::vector<LinkPrimitive>> prims(7);
  for (int k = 0; k < 7; ++k) prims[static_cast<size_t>(k)].push_back(LinkPrimitive::sphere({0, 0, 0}, 0.05));
  prims[3].push_back(LinkPrimitive::capsule({0, 0, 0}, {0.1, 0, 0}, 0.05));
  EXPECT_EQ(field_of(ArmCollisionModel::with_primitives(s.chain, prims), {}), "arm.collision[4]");
  const Chain planar = make_planar_chain({{1.0}, {1.0}});
  EXPECT_EQ(field_of(ArmCollisionModel(planar, {0.1}), {}), "arm.collision");
  SphereCheckOptions o;
  for (double bad : {-0.1, std::nan(""), 1e4}) {
    o.margin = bad;
    EXPECT_EQ(field_of(s.model, o), "sphere_check.margin") << bad;
  }
  o.margin = 0.0;
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::infinity()}) {
    o.motion_step = bad;
    EXPECT_EQ(field_of(s.model, o), "sphere_check.motion_step") << bad;
  }
  std::vector<std::vector<LinkPrimitive>> many(7);
  for (int i = 0; i < 600; ++i) many[0].push_back(LinkPrimitive::sphere({0, 0, 0.001 * i}, 0.01));
  EXPECT_EQ(field_of(ArmCollisionModel::with_primitives(s.chain, many), {}), "arm.collision");
}

TEST(SphereCheck, ForceScalarAndDispatch) {
  Scene s;
  SphereCheckOptions o;
  o.force_scalar = true;
  EXPECT_EQ(SphereChecker(s.chain, s.model, s.shapes, o).lanes(), 1);
  const SphereChecker check(s.chain, s.model, s.shapes);
  EXPECT_EQ(check.lanes(), has_avx2() ? 8 : 1);
  EXPECT_EQ(check.num_spheres(), s.model.num_primitives());
  EXPECT_GT(check.num_sphere_pairs(), 0);
  // Movable (an owner can hold it by value); the moved-to checker answers alike.
  Eigen::VectorXd ready(7);
  ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  SphereChecker first(s.chain, s.model, s.shapes);
  const SphereChecker moved(std::move(first));
  EXPECT_EQ(moved.valid(ready), check.valid(ready));
  EXPECT_EQ(moved.lanes(), check.lanes());
}


// The Panda's ready pose, and a table under it: a slab whose top lies
// `gap` below the lowest sphere of link 1 (which turns about the vertical
// axis: the gap holds at every configuration).
Eigen::VectorXd ready_pose() {
  Eigen::VectorXd q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}
Shape table_below_link_1(const Scene& s, double gap) {
  KinematicsData kin(s.arms);
  ArmCollisionData work(s.model);
  compute_positions(s.arms, ready_pose(), kin);
  place_primitives(s.model, kin, work);
  double lowest = std::numeric_limits<double>::infinity();
  for (int p = s.model.link_begin(0); p < s.model.link_end(0); ++p)
    lowest = std::min(lowest, work.a(2, p) - s.model.primitive(p).radius);
  const double top = lowest - gap;
  return Shape::box(Eigen::Vector3d(0.0, 0.0, top - 0.05), Eigen::Vector3d(1.6, 1.6, 0.1));
}

// Each link's margin in a motion: max(0, margin - step + B_k / (2 n)), B_k its
// LinkMotionBounds bound, at most the full margin; a link that does not move
// gets margin - step.
TEST(SphereCheck, MotionMarginsFollowEachLinksOwnMotion) {
  std::mt19937 rng(300);
  Scene s;
  SphereCheckOptions o;
  o.motion_step = 0.016;
  o.margin = 0.018;
  const SphereChecker check(s.chain, s.model, s.shapes, o);
  const LinkMotionBounds bounds(s.chain, s.model);
  Eigen::VectorXd margins(7), B(7);
  for (int i = 0; i < 30; ++i) {
    const Eigen::VectorXd a = test::random_within_limits(rng, s.chain);
    Eigen::VectorXd b = a + test::random_vector(rng, 7, -0.8, 0.8);
    if (i % 3 == 0) b.head(4 - i % 4) = a.head(4 - i % 4);  // the first joints at rest
    ASSERT_TRUE(check.motion_margins(a, b, margins));
    bounds.compute(a, b, B);
    const double n = static_cast<double>(check.motion_samples(a, b));
    for (int k = 0; k < 7; ++k) {
      EXPECT_LE(B[k] / n, 2 * o.motion_step * (1 + 1e-12)) << "motion " << i << " link " << k;
      EXPECT_LE(margins[k], o.margin);
      EXPECT_NEAR(margins[k], std::max(0.0, o.margin - o.motion_step + B[k] / (2 * n)), 1e-15)
          << "motion " << i << " link " << k;
    }
    if (i % 3 == 0) {
      EXPECT_EQ(margins[0], o.margin - o.motion_step);
    }
  }
  Eigen::VectorXd far = Eigen::VectorXd::Zero(7);
  far[0] = 1e12;
  EXPECT_FALSE(check.motion_margins(Eigen::VectorXd::Zero(7), far, margins));
}

// The coarse check of the planners (margin resolution + 16 mm, samples every
// 16 mm) with the base links 14 mm above a table: the full margin refuses
// every configuration, the margins per link accept a motion of the wrist
// (the base links rest), and the exact check of the same spheres agrees.
TEST(SphereCheck, AMotionOfTheWristPassesWithTheBaseLinksNearATable) {
  Scene s;
  s.shapes = Shapes({table_below_link_1(s, 0.014)});
  PathCheckOptions po;  // resolution 2 mm
  SphereCheckOptions o;
  o.motion_step = 0.016;
  o.margin = po.resolution + o.motion_step;
  const Eigen::VectorXd a = ready_pose();
  Eigen::VectorXd b = a;
  b.tail(3) += Eigen::Vector3d(0.7, -0.6, 1.2);
  ASSERT_NEAR(exact_clearance(s, a), 0.014, 1e-9);
  for (bool force_scalar : {false, true}) {
    o.force_scalar = force_scalar;
    const SphereChecker coarse(s.chain, s.model, s.shapes, o);
    EXPECT_FALSE(coarse.valid(a));  // link 1 within the full margin
    EXPECT_FALSE(coarse.valid(b));
    EXPECT_TRUE(coarse.motion_valid(a, b));
    EXPECT_TRUE(coarse.motion_valid(b, a));
    KinematicsData kin(s.arms);
    ArmCollisionData work(s.model);
    Eigen::VectorXd q(7);
    const PieceCheckResult piece = check_piece(s.arms, s.model, s.shapes, a, b, exact_clearance(s, a), po, true, kin, work, q);
    EXPECT_TRUE(piece.collision_free);
    Eigen::VectorXd margins(7);
    ASSERT_TRUE(coarse.motion_margins(a, b, margins));
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(margins[k], po.resolution, 1e-15) << "link " << k + 1 << " rests";
    EXPECT_GT(margins[6], margins[4]);
  }
  // Never below the resolution: the table 1 mm below link 1 refuses the motion.
  s.shapes = Shapes({table_below_link_1(s, 0.001)});
  EXPECT_FALSE(SphereChecker(s.chain, s.model, s.shapes, o).motion_valid(a, b));
}

// With margin = resolution + motion_step, what motion_valid accepts (a
// valid, or a checked with check_start) the exact checks of the same spheres
// accept: check_piece at the resolution, and the clearance of every
// configuration of a dense sampling of the motion is above it. Motions in
// which the links move very unequally (the first joints slowly) near a
// table and a tilted plane beside the base, obstacles around the arm.
TEST(SphereCheck, MotionValidWithMarginsPerLinkImpliesTheExactChecks) {
  std::mt19937 rng(301);
  PathCheckOptions po;
  po.resolution = 0.002;
  int passed = 0, refused = 0, started = 0;
  for (int scene = 0; scene < 3; ++scene) {
    Scene s;
    std::vector<Shape> all = test::random_shapes(rng, 8).all();
    all.push_back(table_below_link_1(s, 0.004 + 0.005 * scene));
    all.push_back(Shape::plane(Eigen::Vector3d(1.0, 0.2, 0.0).normalized(), -0.13 - 0.02 * scene));  // a wall behind
    s.shapes = Shapes(all);
    KinematicsData kin(s.arms);
    ArmCollisionData work(s.model);
    Eigen::VectorXd q(7);
    for (double step : {0.004, 0.016}) {
      SphereCheckOptions o;
      o.motion_step = step;
      o.margin = po.resolution + step;
      for (bool force_scalar : {false, true}) {
        o.force_scalar = force_scalar;
        const SphereChecker check(s.chain, s.model, s.shapes, o);
        SphereCheckOptions at_resolution = o;
        at_resolution.margin = po.resolution;
        const SphereChecker start_check(s.chain, s.model, s.shapes, at_resolution);
        for (int i = 0; i < 150; ++i) {
          const Eigen::VectorXd a = test::random_within_limits(rng, s.chain);
          if (!start_check.valid(a)) continue;
          Eigen::VectorXd dq = test::random_vector(rng, 7, -0.9, 0.9);
          dq.head(2) *= 0.05 * (i % 4);  // the first two joints 0 to 15% as fast
          const Eigen::VectorXd b = a + dq;
          const bool checked_start = !check.valid(a);
          if (!check.motion_valid(a, b, checked_start)) {
            ++refused;
            continue;
          }
          ++passed;
          started += checked_start;
          const double ca = exact_clearance(s, a);
          EXPECT_GT(ca, po.resolution);
          const PieceCheckResult piece = check_piece(s.arms, s.model, s.shapes, a, b, ca, po, true, kin, work, q);
          EXPECT_TRUE(piece.collision_free) << "motion " << i << ": exact min clearance " << piece.min_clearance;
          double lowest = ca;
          for (int t = 1; t <= 400; ++t) lowest = std::min(lowest, exact_clearance(s, a + (t / 400.0) * dq));
          EXPECT_GT(lowest, po.resolution) << "scene " << scene << " step " << step << " motion " << i;
        }
      }
    }
  }
  EXPECT_GT(passed, 40);
  EXPECT_GT(refused, 20);
  EXPECT_GT(started, 5);
}

// The samples are only as dense as the links' own bounds need (every
// configuration within one motion step of a sample) and the self pairs are
// checked at their relative motion (the joints between the two links): what
// motion_valid accepts still has, at every configuration of a sampling ten
// times denser than its own, an exact clearance above the resolution,
// against the shapes and between the links. Motions of the distal joints
// folding the hand back toward the upper arm (self pairs near each other),
// near a table and random obstacles; scalar and AVX2 kernels.
TEST(SphereCheck, SparserSamplesNeverMissWhatDenseSamplingFinds) {
  std::mt19937 rng(302);
  PathCheckOptions po;
  po.resolution = 0.002;
  int passed = 0, refused = 0, self_near = 0;
  for (int scene = 0; scene < 3; ++scene) {
    Scene s;
    std::vector<Shape> all = test::random_shapes(rng, 6).all();
    all.push_back(table_below_link_1(s, 0.006 + 0.01 * scene));
    s.shapes = Shapes(all);
    Scene alone;  // no shapes: the self pairs alone
    for (const Scene* sc : {&s, &alone}) {
      for (double step : {0.004, 0.016}) {
        SphereCheckOptions o;
        o.motion_step = step;
        o.margin = po.resolution + step;
        for (bool force_scalar : {false, true}) {
          o.force_scalar = force_scalar;
          const SphereChecker check(sc->chain, sc->model, sc->shapes, o);
          for (int i = 0; i < 60; ++i) {
            Eigen::VectorXd a = test::random_within_limits(rng, sc->chain);
            if (!check.valid(a)) continue;
            Eigen::VectorXd dq = test::random_vector(rng, 7, -0.4, 0.4);
            dq.tail(4) += test::random_vector(rng, 4, -1.6, 1.6);  // the elbow and the wrist fold
            const Eigen::VectorXd b = a + dq;
            if (!check.motion_valid(a, b)) {
              ++refused;
              continue;
            }
            ++passed;
            const std::int64_t n = check.motion_samples(a, b);
            const int dense = static_cast<int>(10 * n);
            double lowest = exact_clearance(*sc, a), lowest_self = std::numeric_limits<double>::infinity();
            for (int t = 1; t <= dense; ++t) {
              const Eigen::VectorXd q = a + (static_cast<double>(t) / dense) * dq;
              lowest = std::min(lowest, exact_clearance(*sc, q));
              lowest_self = std::min(lowest_self, exact_clearance(sc->arms, sc->model, Shapes(), q));
            }
            EXPECT_GT(lowest, po.resolution) << "scene " << scene << " step " << step << " motion " << i;
            self_near += lowest_self < o.margin + 2 * step;
          }
        }
      }
    }
  }
  EXPECT_GT(passed, 40);
  EXPECT_GT(refused, 20);
  EXPECT_GT(self_near, 0);  // some accepted motions bring two links within a few steps of each other
}

}  // namespace
}  // namespace varm
