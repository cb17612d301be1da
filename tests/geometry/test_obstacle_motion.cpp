// Moving obstacles: the motions' displacement and velocity (continuous, the
// one the derivative of the other, still outside a path), the factories'
// checks, and place(): a moved shape or obstacle answers at p + d what the
// built one answers at p, for every kind (meshes through their offset, planes
// through their offset), with its box and the set's bounds following, and
// without allocating.

#include "varm/geometry/obstacle_motion.hpp"

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/alloc_counter.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

ObstacleMotion motion_test_path() {
  // Starts late (still at its first point until 0.5 s), a sharp turn at 1.5 s, still after 3 s.
  return ObstacleMotion::path({0.5, 1.5, 2.0, 3.0},
                              Points3d{Vector3d(0.2, 0.1, 0.3), Vector3d(0.6, 0.1, 0.3), Vector3d(0.6, -0.4, 0.5),
                                       Vector3d(0.1, -0.4, 0.5)});
}

void motion_test_expect_error(const std::function<void()>& make, const std::string& field) {
  try {
    make();
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(ObstacleMotion, StillAndVelocity) {
  const ObstacleMotion still = ObstacleMotion::still();
  EXPECT_FALSE(still.moves());
  EXPECT_EQ(still.displacement(3.0), Vector3d::Zero());
  EXPECT_EQ(still.max_speed(), 0.0);
  const ObstacleMotion v = ObstacleMotion::constant({0.3, -0.4, 0.0});
  EXPECT_TRUE(v.moves());
  EXPECT_EQ(v.kind, MotionKind::Velocity);
  EXPECT_TRUE(v.displacement(2.0).isApprox(Vector3d(0.6, -0.8, 0.0)));
  EXPECT_EQ(v.displacement(0.0), Vector3d::Zero());
  EXPECT_EQ(v.displacement(-1.0), Vector3d::Zero());  // from t = 0
  EXPECT_EQ(v.velocity_at(1.0), Vector3d(0.3, -0.4, 0.0));
  EXPECT_DOUBLE_EQ(v.max_speed(), 0.5);
  EXPECT_FALSE(ObstacleMotion::constant(Vector3d::Zero()).moves());  // a zero velocity is still
  EXPECT_STREQ(to_string(MotionKind::Path), "path");
}

TEST(ObstacleMotion, PathIsStillOutsideItsTimesAndRelativeToTimeZero) {
  const ObstacleMotion p = motion_test_path();
  EXPECT_EQ(p.displacement(0.0), Vector3d::Zero());
  EXPECT_EQ(p.displacement(0.4), Vector3d::Zero());   // before its first time: at the first point
  EXPECT_EQ(p.velocity_at(0.4), Vector3d::Zero());
  EXPECT_TRUE(p.displacement(1.5).isApprox(Vector3d(0.4, 0.0, 0.0)));
  EXPECT_TRUE(p.displacement(3.0).isApprox(Vector3d(-0.1, -0.5, 0.2)));
  EXPECT_EQ(p.displacement(50.0), p.displacement(3.0));  // after the last: still there
  EXPECT_EQ(p.velocity_at(50.0), Vector3d::Zero());
  EXPECT_EQ(p.velocity_at(3.0), Vector3d::Zero());        // the later piece's at a break: still
  EXPECT_TRUE(p.velocity_at(1.5).isApprox(Vector3d(0.0, -1.0, 0.4)));  // the later piece's
  EXPECT_TRUE(p.velocity_at(0.5).isApprox(Vector3d(0.4, 0.0, 0.0)));
  EXPECT_NEAR(p.max_speed(), std::hypot(1.0, 0.4), 1e-12);
}

TEST(ObstacleMotion, DisplacementIsContinuousAndItsDerivativeIsTheVelocity) {
  const std::vector<ObstacleMotion> motions = {motion_test_path(), ObstacleMotion::constant({-0.2, 0.7, 0.1})};
  for (const ObstacleMotion& m : motions) {
    double largest_jump = 0.0;
    const double h = 1e-7;
    for (int i = 0; i < 400; ++i) {
      const double t = 0.01 * i + 0.003;  // off the break times (checked below)
      // Continuity: across every instant (break times included) the displacement moves by at most speed * h.
      largest_jump = std::max(largest_jump, (m.displacement(t + h) - m.displacement(t - h)).norm() / (2 * h));
      // The derivative from the right (the later piece at a break) is velocity_at.
      const Vector3d right = (m.displacement(t + h) - m.displacement(t)) / h;
      EXPECT_LT((right - m.velocity_at(t)).norm(), 1e-6) << to_string(m.kind) << " t = " << t;
    }
    EXPECT_LE(largest_jump, m.max_speed() * (1 + 1e-6));
    for (double tb : m.times) {  // exactly at the breaks
      EXPECT_LT((m.displacement(tb + h) - m.displacement(tb)).norm(), 2 * h * m.max_speed());
      EXPECT_LT((m.displacement(tb) - m.displacement(tb - h)).norm(), 2 * h * m.max_speed());
    }
  }
}

TEST(ObstacleMotion, FactoriesRefuseBadInputNamingTheField) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  const Points3d two{Vector3d::Zero(), Vector3d::UnitX()};
  motion_test_expect_error([&] { ObstacleMotion::constant({nan, 0, 0}); }, "velocity");
  motion_test_expect_error([&] { ObstacleMotion::constant({0, inf, 0}); }, "velocity");
  motion_test_expect_error([&] { ObstacleMotion::constant({0, 0, 2e6}); }, "velocity");
  motion_test_expect_error([&] { ObstacleMotion::path({0.0}, Points3d{Vector3d::Zero()}); }, "path");
  motion_test_expect_error([&] { ObstacleMotion::path({0.0, 1.0, 2.0}, two); }, "path");
  motion_test_expect_error([&] { ObstacleMotion::path({1.0, 1.0}, two); }, "path[2][1]");  // not increasing
  motion_test_expect_error([&] { ObstacleMotion::path({0.0, 2.0, 1.0}, Points3d{Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()}); },
                           "path[3][1]");  // backwards
  motion_test_expect_error([&] { ObstacleMotion::path({-0.5, 1.0}, two); }, "path[1][1]");
  motion_test_expect_error([&] { ObstacleMotion::path({0.0, nan}, two); }, "path[2][1]");
  motion_test_expect_error([&] { ObstacleMotion::path({0.0, 1.0}, Points3d{Vector3d::Zero(), Vector3d(0, nan, 0)}); },
                           "path[2][3]");
  motion_test_expect_error([&] { ObstacleMotion::path({0.0, 1.0}, Points3d{Vector3d(0, 0, 3e6), Vector3d::Zero()}); },
                           "path[1][4]");
  try {
    ObstacleMotion::path({0.0, 2.0, 1.0}, Points3d{Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()});
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("found 1"), std::string::npos) << e.what();
  }
}

TEST(ObstacleMotions, StillByDefaultAndBeyondTheirSize) {
  const ObstacleMotions none;
  EXPECT_EQ(none.size(), 0);
  EXPECT_FALSE(none.any_moving());
  EXPECT_FALSE(none[3].moves());
  const ObstacleMotions some({ObstacleMotion::still(), ObstacleMotion::constant({0, 2, 0}), motion_test_path()});
  EXPECT_TRUE(some.any_moving());
  EXPECT_FALSE(some[0].moves());
  EXPECT_FALSE(some[7].moves());
  EXPECT_DOUBLE_EQ(some.max_speed(), 2.0);
}

// One shape of every kind, turned off the axes; a mesh (a tetrahedron) and
// an axis-aligned plane (whose box is bounded along z).
std::vector<Shape> motion_test_shapes() {
  TriangleMesh tet;
  tet.vertices = {Vector3d(0.3, 0.1, 0.0), Vector3d(0.6, 0.1, 0.1), Vector3d(0.4, 0.5, 0.0), Vector3d(0.4, 0.3, 0.4)};
  tet.triangles = {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 1, 3), Eigen::Vector3i(1, 2, 3), Eigen::Vector3i(0, 2, 3)};
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  return {Shape::sphere({0.1, -0.2, 0.3}, 0.25),
          Shape::box({0.2, 0.1, -0.1}, {0.4, 0.2, 0.6}, R),
          Shape::capsule({-0.2, 0.1, 0.0}, {0.3, 0.2, 0.4}, 0.15),
          Shape::cylinder({0.0, 0.2, 0.1}, {1, -1, 2}, 0.2, 0.5),
          Shape::cone({0.1, -0.1, 0.2}, {-1, 2, 1}, 0.25, 0.4),
          Shape::plane({0.2, -0.3, 1.0}, 0.1),
          Shape::plane({0, 0, 1}, -0.2),
          Shape::mesh(tet)};
}

TEST(ObstacleMotions, PlacedShapesAnswerAtTheMovedPointWhatTheBuiltOnesDid) {
  const Shapes built(motion_test_shapes());
  const int n = built.size();
  std::vector<ObstacleMotion> list;
  for (int i = 0; i < n; ++i)
    list.push_back(i % 2 ? ObstacleMotion::constant(Vector3d(0.3 - 0.1 * i, 0.2, -0.15)) : motion_test_path());
  const ObstacleMotions motions(list);
  Shapes placed = built;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  for (double t : {0.0, 0.7, 1.5, 2.6, 4.0}) {
    motions.place(t, built, placed);
    Eigen::AlignedBox3d bounds;
    for (int i = 0; i < n; ++i) {
      const Vector3d d = motions[i].displacement(t);
      SCOPED_TRACE(std::string(to_string(built[i].kind())) + " t = " + std::to_string(t));
      EXPECT_EQ(placed[i].kind(), built[i].kind());
      for (int trial = 0; trial < 20; ++trial) {
        const Vector3d p(u(rng), u(rng), u(rng)), p2(u(rng), u(rng), u(rng));
        const ShapeProximity a = point_proximity(built[i], p), b = point_proximity(placed[i], p + d);
        EXPECT_NEAR(b.distance, a.distance, 1e-12);
        EXPECT_LT((b.on_shape - (a.on_shape + d)).norm(), 1e-9);
        const ShapeProximity sa = segment_proximity(built[i], p, p2), sb = segment_proximity(placed[i], p + d, p2 + d);
        EXPECT_NEAR(sb.distance, sa.distance, 1e-9);
      }
      const Vector3d moved = reference_point(placed[i]) - reference_point(built[i]);
      if (built[i].kind() == ShapeKind::Plane) {  // its point nearest the origin: along the normal
        EXPECT_NEAR(built[i].axis().dot(moved), built[i].axis().dot(d), 1e-12);
      } else {
        EXPECT_LT((moved - d).norm(), 1e-12);
      }
      // The box follows: the built one moved (a plane's: along its normal only).
      const Eigen::AlignedBox3d box = built.box(i);
      if (built[i].kind() == ShapeKind::Plane) {
        EXPECT_EQ(placed.box(i).isEmpty(), box.isEmpty());
        if (built[i].axis() == Vector3d::UnitZ()) {
          EXPECT_NEAR(placed.box(i).max().z(), box.max().z() + d.z(), 1e-12);
        }
      } else {
        EXPECT_LT((placed.box(i).min() - (box.min() + d)).norm(), 1e-12);
        EXPECT_LT((placed.box(i).max() - (box.max() + d)).norm(), 1e-12);
        EXPECT_EQ(placed.box(i).min(), placed[i].bounds().min());
        bounds.extend(placed.box(i));
      }
    }
    EXPECT_EQ(placed.bounds().min(), bounds.min());
    EXPECT_EQ(placed.bounds().max(), bounds.max());
  }
  // The mesh keeps its built triangles and model, and says how far it moved.
  EXPECT_EQ(placed[n - 1].mesh_model(), built[n - 1].mesh_model());
  EXPECT_TRUE(placed[n - 1].mesh_offset().isApprox(motions[n - 1].displacement(4.0)));
  // Placing at t = 0 gives the built set back.
  motions.place(0.0, built, placed);
  for (int i = 0; i < n; ++i) EXPECT_EQ(placed.box(i).min(), built.box(i).min());
}

TEST(ObstacleMotions, PlaceShapeMovesOneAndTranslatedCopies) {
  const Shapes built(motion_test_shapes());
  Shapes placed = built;
  const Vector3d d(0.5, -0.25, 1.0);
  place_shape(0, d, built, placed);
  EXPECT_TRUE(placed[0].center().isApprox(built[0].center() + d));
  EXPECT_EQ(placed[1].center(), built[1].center());
  EXPECT_TRUE(placed.bounds().max().isApprox(built.bounds().max().cwiseMax(built.box(0).max() + d)));
  for (const Shape& s : built.all()) {
    const Shape moved = translated(s, d);
    const Vector3d p(0.1, 0.3, -0.2);
    EXPECT_NEAR(point_proximity(moved, p + d).distance, point_proximity(s, p).distance, 1e-12) << to_string(s.kind());
  }
}

TEST(ObstacleMotions, ReferencePoints) {
  const std::vector<Shape> s = motion_test_shapes();
  EXPECT_EQ(reference_point(s[0]), s[0].center());
  EXPECT_TRUE(reference_point(s[2]).isApprox(0.5 * (s[2].a() + s[2].b())));
  EXPECT_NEAR(reference_point(s[6]).z(), -0.2, 1e-15);  // the plane's point nearest the origin
  EXPECT_TRUE(reference_point(s[7]).isApprox(Vector3d(1.7, 1.0, 0.5) / 4));  // the vertex centroid
  EXPECT_EQ(reference_point(Obstacle::circle({1, 2}, 0.5)), Vector3d(1, 2, 0));
  EXPECT_TRUE(reference_point(Obstacle::polygon(Points2d{{0, 0}, {2, 0}, {2, 1}, {0, 1}})).isApprox(Vector3d(1, 0.5, 0)));
}

TEST(ObstacleMotions, PlacedPlanarObstaclesAnswerAtTheMovedPoint) {
  const Obstacles built({Obstacle::circle({0.6, 1.05}, 0.12),
                         Obstacle::polygon(Points2d{{0.9, 0.2}, {1.1, 0.2}, {1.1, 0.4}, {0.9, 0.4}}),
                         Obstacle::segment({-0.5, 0.8}, {-0.2, 1.2}),
                         Obstacle::polyline(Points2d{{0.0, -0.4}, {0.4, -0.5}, {0.8, -0.4}})});
  const ObstacleMotions motions({ObstacleMotion::constant({0.3, -0.1, 0}), motion_test_path(),
                                 ObstacleMotion::still(), ObstacleMotion::constant({-1, 0.5, 0})});
  Obstacles placed = built;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.5);
  for (double t : {0.0, 1.0, 2.5}) {
    motions.place(t, built, placed);
    Eigen::AlignedBox2d bounds;
    for (int i = 0; i < built.size(); ++i) {
      const Vector2d d = motions[i].displacement(t).head<2>();
      for (int trial = 0; trial < 20; ++trial) {
        const Vector2d p(u(rng), u(rng)), q(u(rng), u(rng));
        EXPECT_NEAR(point_distance(placed[i], p + d).distance, point_distance(built[i], p).distance, 1e-12);
        EXPECT_NEAR(segment_distance(placed[i], p + d, q + d).distance, segment_distance(built[i], p, q).distance, 1e-12);
      }
      EXPECT_LT((placed.box(i).min() - (built.box(i).min() + d)).norm(), 1e-12);
      EXPECT_LT((placed.box(i).max() - (built.box(i).max() + d)).norm(), 1e-12);
      bounds.extend(placed.box(i));
    }
    EXPECT_EQ(placed.bounds().min(), bounds.min());
    EXPECT_EQ(placed.bounds().max(), bounds.max());
    EXPECT_EQ(placed.smallest_feature(), built.smallest_feature());
  }
  Obstacles one = built;
  place_obstacle(1, Vector3d(0.5, 0.5, 7.0), built, one);
  EXPECT_TRUE(one[1].points[0].isApprox(built[1].points[0] + Vector2d(0.5, 0.5)));
  EXPECT_EQ(one[0].points[0], built[0].points[0]);
}

TEST(ObstacleMotions, PlaceAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocation counting unavailable in this build";
  const Shapes built(motion_test_shapes());
  std::vector<ObstacleMotion> list(static_cast<size_t>(built.size()), motion_test_path());
  list[1] = ObstacleMotion::constant({0.1, 0.2, 0.3});
  const ObstacleMotions motions(list);
  Shapes placed = built;
  const Obstacles built2({Obstacle::circle({0.6, 1.05}, 0.12), Obstacle::polyline(Points2d{{0, 0}, {1, 0}, {1, 1}})});
  Obstacles placed2 = built2;
  double sum = 0.0;
  {
    test::AllocationCounter counter;
    for (double t = 0.0; t < 4.0; t += 0.001) {
      motions.place(t, built, placed);
      motions.place(t, built2, placed2);
      place_shape(2, Vector3d(t, 0, 0), built, placed);
      place_obstacle(1, Vector3d(t, 0, 0), built2, placed2);
      sum += placed.bounds().max().x() + placed2.bounds().max().x();
    }
    EXPECT_EQ(counter.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace varm
