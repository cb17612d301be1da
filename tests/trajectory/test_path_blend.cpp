// The blended path: tangent-continuous, unit speed in s, within the
// deviation of each waypoint, its derivatives those of its positions.

#include "varm/trajectory/path_blend.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "trajectory/timing_checks.hpp"

namespace varm {
namespace {

TEST(PathBlend, ContinuousUnitSpeedAndItsDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 2 + trial % 6;
    const auto wp = test::random_timing_path(rng, n, 3 + trial % 7);
    const double dev = 0.02 + 0.1 * (trial % 4);
    const BlendedPath path(wp, std::vector<double>(wp.size() - 2, dev));
    Eigen::VectorXd q(n), dq(n), ddq(n), qa(n), qb(n), dqa(n), dqb(n), tmp(n);
    const auto& pieces = path.pieces();
    double s_expected = 0;
    for (size_t k = 0; k < pieces.size(); ++k) {
      const PathPiece& p = pieces[k];
      EXPECT_NEAR(p.s0, s_expected, 1e-12);
      s_expected += p.length;
      // Within a piece: |q'| = 1 and central differences.
      for (double f : {0.1, 0.5, 0.9}) {
        const double s = p.s0 + f * p.length, h = 1e-5 * p.length;
        path.evaluate(static_cast<int>(k), s, q, dq, ddq);
        EXPECT_NEAR(dq.norm(), 1.0, 1e-12);
        path.evaluate(static_cast<int>(k), s - h, qa, dqa, tmp);
        path.evaluate(static_cast<int>(k), s + h, qb, dqb, tmp);
        EXPECT_LE(((qb - qa) / (2 * h) - dq).cwiseAbs().maxCoeff(), 1e-6);
        EXPECT_LE(((dqb - dqa) / (2 * h) - ddq).cwiseAbs().maxCoeff(), 1e-5 * (1 + ddq.norm()));
      }
      // Across a junction: position always continuous, tangent continuous unless the path stops there.
      if (k > 0) {
        path.evaluate(static_cast<int>(k - 1), p.s0, qa, dqa, tmp);
        path.evaluate(static_cast<int>(k), p.s0, qb, dqb, tmp);
        EXPECT_LE((qa - qb).cwiseAbs().maxCoeff(), 1e-12);
        if (!p.stop_before) {
          EXPECT_LE((dqa - dqb).cwiseAbs().maxCoeff(), 1e-9);
        }
      }
    }
    EXPECT_NEAR(path.length(), s_expected, 1e-12);
    // Starts and ends at the waypoints; passes each interior one within its deviation.
    path.position(0, 0.0, q);
    EXPECT_EQ(q, wp.front());
    path.position(static_cast<int>(pieces.size()) - 1, path.length(), q);
    EXPECT_LE((q - wp.back()).cwiseAbs().maxCoeff(), 1e-12);
    for (size_t w = 1; w + 1 < wp.size(); ++w) {
      const double s = path.waypoint_s()[w];
      path.position(path.piece_at(s), s, q);
      const double d = (q - wp[w]).cwiseAbs().maxCoeff();
      EXPECT_LE(d, dev + 1e-12);
      EXPECT_NEAR(d, path.deviation()[w - 1], 1e-9);
    }
  }
}

TEST(PathBlend, NoBlendStopsAtEveryCornerAndAReversalIsNeverBlended) {
  Eigen::VectorXd a(2), b(2), c(2);
  a << 0, 0;
  b << 1, 0;
  c << 1, 1;
  const BlendedPath none({a, b, c}, {0.0});
  ASSERT_EQ(none.pieces().size(), 2u);
  EXPECT_TRUE(none.pieces()[1].stop_before);
  EXPECT_EQ(none.pieces()[1].start, b);
  const BlendedPath back({a, b, a}, {0.5});
  ASSERT_EQ(back.pieces().size(), 2u);
  EXPECT_EQ(back.pieces()[1].kind, PathPiece::Kind::Line);
  EXPECT_TRUE(back.pieces()[1].stop_before);
  const BlendedPath one({a, b, c}, {0.05});
  ASSERT_EQ(one.pieces().size(), 3u);
  EXPECT_EQ(one.pieces()[1].kind, PathPiece::Kind::Arc);
  EXPECT_FALSE(one.pieces()[1].stop_before);
  EXPECT_FALSE(one.pieces()[2].stop_before);
  EXPECT_NEAR(one.deviation()[0], 0.05, 1e-12);  // the deviation asked, in the inf-norm
}

}  // namespace
}  // namespace varm
