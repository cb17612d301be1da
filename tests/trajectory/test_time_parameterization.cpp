// time_parameterize: every sample within the limits, through the waypoints
// (within the blend deviation), from rest to rest, derivatives consistent
// with the positions, the scaling factors, and bad input.

#include "varm/trajectory/time_parameterization.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "support/sanitize.hpp"
#include "trajectory/timing_checks.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

TEST(TimeParameterization, NoSampleExceedsALimitOnRandomPaths) {
  std::mt19937 rng(30);
  double worst = -1;
  for (int trial = 0; trial < 120; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 2 + trial % 11, trial % 3 == 0 ? 0.1 : 1.0);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    TimingOptions o;
    o.max_deviation = std::vector<double>{0.0, 0.01, 0.1, 0.5, 2.0}[trial % 5];
    o.velocity_scaling = trial % 4 == 1 ? 0.3 : 1.0;
    o.acceleration_scaling = trial % 4 == 2 ? 0.2 : 1.0;
    o.method = trial % 7 == 3 ? TimingMethod::Trapezoid : TimingMethod::TimeOptimal;
    const TimingResult r = time_parameterize(path, limits, o);
    ASSERT_EQ(r.status, TimingStatus::Ok);
    ASSERT_TRUE(r.trajectory.q.allFinite() && r.trajectory.qd.allFinite() && r.trajectory.qdd.allFinite());
    const double e = test::worst_limit_excess(r.trajectory, limits, o);
    EXPECT_LE(e, 1e-9) << "trial " << trial;
    worst = std::max(worst, e);
  }
  // The limits are reached: the profile is not merely slow.
  EXPECT_GT(worst, -1e-6);
}

TEST(TimeParameterization, StartsAndEndsAtRestThroughTheWaypointsWithinTheDeviation) {
  std::mt19937 rng(31);
  for (int trial = 0; trial < test::sized(40, 12); ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 3 + trial % 6);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    TimingOptions o;
    o.rate = 4000;
    o.max_deviation = std::vector<double>{0.0, 0.02, 0.2}[trial % 3];
    const TimingResult r = time_parameterize(path, limits, o);
    const TimedTrajectory& tr = r.trajectory;
    const Eigen::Index last = tr.t.size() - 1;
    EXPECT_EQ(tr.t[0], 0.0);
    EXPECT_EQ(tr.t[last], tr.duration);
    EXPECT_EQ(Eigen::VectorXd(tr.q.col(0)), path.front());
    EXPECT_EQ(Eigen::VectorXd(tr.q.col(last)), path.back());
    EXPECT_EQ(tr.qd.col(0).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(tr.qd.col(last).cwiseAbs().maxCoeff(), 0.0);
    for (Eigen::Index k = 1; k <= last; ++k) {
      EXPECT_GT(tr.t[k], tr.t[k - 1]);
      EXPECT_LE(tr.t[k] - tr.t[k - 1], 1 / o.rate + 1e-12 * tr.duration);
    }
    EXPECT_LE(r.max_deviation, o.max_deviation);
    // Each waypoint: some sample within the deviation (plus one sample's motion),
    // near the time the result gives for it.
    const double step = limits.velocity.maxCoeff() / o.rate;
    ASSERT_EQ(tr.waypoint_times.size(), path.size());
    for (size_t w = 0; w < path.size(); ++w) {
      // (the blend's middle is the nearest point in the Euclidean norm)
      double best = 1e9, nearest = 1e9;
      Eigen::Index at = 0;
      for (Eigen::Index k = 0; k <= last; ++k) {
        best = std::min(best, (tr.q.col(k) - path[w]).cwiseAbs().maxCoeff());
        const double d = (tr.q.col(k) - path[w]).norm();
        if (d < nearest) nearest = d, at = k;
      }
      EXPECT_LE(best, o.max_deviation + step) << "waypoint " << w;
      EXPECT_NEAR(tr.t[at], tr.waypoint_times[w], 2 / o.rate + 1e-9) << "waypoint " << w;
      if (w > 0) {
        EXPECT_GT(tr.waypoint_times[w], tr.waypoint_times[w - 1]);
      }
      // Without blends the trajectory stops at every waypoint.
      if (o.max_deviation == 0) {
        EXPECT_LE(tr.qd.col(at).cwiseAbs().maxCoeff(), 2 * limits.acceleration.maxCoeff() / o.rate);
      }
    }
  }
}

TEST(TimeParameterization, TimeOptimalIsNoSlowerThanTheTrapezoidBaseline) {
  std::mt19937 rng(32);
  int faster = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 2 + trial % 9);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    TimingOptions o;
    o.max_deviation = std::vector<double>{0.0, 0.01, 0.1}[trial % 3];
    const double best = time_parameterize(path, limits, o).trajectory.duration;
    o.method = TimingMethod::Trapezoid;
    const double base = time_parameterize(path, limits, o).trajectory.duration;
    EXPECT_LE(best, base * (1 + 1e-12)) << "trial " << trial;
    if (best < 0.99 * base) ++faster;
  }
  EXPECT_GT(faster, 20);  // the blended ones (two thirds with a corner) are faster
}

TEST(TimeParameterization, VelocitiesAndAccelerationsAreTheDerivativesOfThePositions) {
  std::mt19937 rng(33);
  for (int trial = 0; trial < 12; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 3 + trial % 3);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    TimingOptions o;
    o.rate = 1e4;
    o.max_deviation = trial % 2 ? 0.3 : 0.02;
    const TimedTrajectory tr = time_parameterize(path, limits, o).trajectory;
    const double h = 1 / o.rate, amax = limits.acceleration.maxCoeff();
    int smooth = 0;
    for (Eigen::Index k = 1; k + 2 < tr.t.size(); ++k) {
      // q from qd: the trapezoid rule errs by at most max|qdd| h^2 / 4.
      const Eigen::VectorXd dq = tr.q.col(k + 1) - tr.q.col(k) - h / 2 * (tr.qd.col(k) + tr.qd.col(k + 1));
      ASSERT_LE(dq.cwiseAbs().maxCoeff(), amax * h * h / 4 * (1 + 1e-6) + 1e-12) << "sample " << k;
      // qdd from qd by central differences, where qdd does not jump.
      const Eigen::VectorXd jump = tr.qdd.col(k + 1) - tr.qdd.col(k - 1);
      if (jump.cwiseAbs().maxCoeff() > 1e-3 * amax) continue;
      ++smooth;
      const Eigen::VectorXd fd = (tr.qd.col(k + 1) - tr.qd.col(k - 1)) / (2 * h) - tr.qdd.col(k);
      ASSERT_LE(fd.cwiseAbs().maxCoeff(), 1e-3 * amax) << "sample " << k;
    }
    EXPECT_GT(smooth, tr.t.size() / 2);
  }
}

TEST(TimeParameterization, ScalingFactorsScaleTheDuration) {
  Eigen::VectorXd a(3), b(3);
  a << 0, 0, 0;
  b << 2, -1, 0.5;
  TimingLimits limits;
  limits.velocity = Eigen::Vector3d(1.0, 2.0, 1.5);
  limits.acceleration = Eigen::Vector3d(1e5, 1e5, 1e5);
  TimingOptions o;
  // Velocity-limited: 1 / velocity_scaling.
  const double t1 = time_parameterize({a, b}, limits, o).trajectory.duration;
  o.velocity_scaling = 0.25;
  EXPECT_NEAR(time_parameterize({a, b}, limits, o).trajectory.duration / t1, 4.0, 1e-3);
  // Acceleration-limited (a triangle): 1 / sqrt(acceleration_scaling).
  limits.velocity.setConstant(1e5);
  limits.acceleration = Eigen::Vector3d(1.0, 2.0, 1.5);
  o = {};
  const double t2 = time_parameterize({a, b}, limits, o).trajectory.duration;
  o.acceleration_scaling = 0.25;
  EXPECT_NEAR(time_parameterize({a, b}, limits, o).trajectory.duration / t2, 2.0, 1e-9);
  // Any blended path: velocity scaled by c and acceleration by c^2 is the same motion, 1 / c slower.
  std::mt19937 rng(34);
  for (int trial = 0; trial < 10; ++trial) {
    const auto path = test::random_timing_path(rng, 4, 6);
    const TimingLimits l = test::random_timing_limits(rng, 4);
    TimingOptions p;
    p.max_deviation = 0.1;
    const double full = time_parameterize(path, l, p).trajectory.duration;
    p.velocity_scaling = 0.5;
    p.acceleration_scaling = 0.25;
    EXPECT_NEAR(time_parameterize(path, l, p).trajectory.duration / full, 2.0, 1e-9);
  }
}

TEST(TimeParameterization, RepeatedWaypointsAndReversalsGiveAnHonestTrajectory) {
  Eigen::VectorXd a(2), b(2), c(2);
  a << 0, 0;
  b << 1, 0.5;
  c << 1, 1.5;
  TimingLimits limits;
  limits.velocity = Eigen::Vector2d(1, 1);
  limits.acceleration = Eigen::Vector2d(2, 2);
  TimingOptions o;
  o.max_deviation = 0.1;
  const TimingResult r = time_parameterize({a, a, b, b, b, c, c}, limits, o);
  EXPECT_EQ(r.waypoints, 3);
  ASSERT_EQ(r.trajectory.waypoint_times.size(), 7u);
  EXPECT_EQ(r.trajectory.waypoint_times[0], r.trajectory.waypoint_times[1]);
  EXPECT_EQ(r.trajectory.waypoint_times[2], r.trajectory.waypoint_times[4]);
  EXPECT_TRUE(r.trajectory.qdd.allFinite());
  EXPECT_LE(test::worst_limit_excess(r.trajectory, limits, o), 1e-9);
  EXPECT_NEAR(r.trajectory.duration, time_parameterize({a, b, c}, limits, o).trajectory.duration, 1e-12);
  // A single (or only repeated) waypoint: one sample at rest.
  const TimingResult one = time_parameterize({b, b}, limits, o);
  EXPECT_EQ(one.trajectory.t.size(), 1);
  EXPECT_EQ(one.trajectory.duration, 0.0);
  EXPECT_EQ(Eigen::VectorXd(one.trajectory.q.col(0)), b);
  // A reversal: not blended, the trajectory comes to rest at the turning waypoint.
  o.rate = 1000;
  const TimingResult rev = time_parameterize({a, b, a}, limits, o);
  EXPECT_TRUE(rev.trajectory.qd.allFinite());
  EXPECT_LE(test::worst_limit_excess(rev.trajectory, limits, o), 1e-9);
  const double tb = rev.trajectory.waypoint_times[1];
  const Eigen::Index k = static_cast<Eigen::Index>(std::lround(tb * o.rate));
  EXPECT_LE((rev.trajectory.q.col(k) - b).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_LE(rev.trajectory.qd.col(k).cwiseAbs().maxCoeff(), 2 * 2 / o.rate);
}

TEST(TimeParameterization, TooManySamplesIsTooLongWithoutSamples) {
  TimingLimits limits;
  limits.velocity = Eigen::Vector2d(1e-6, 1e-6);
  limits.acceleration = Eigen::Vector2d(1, 1);
  const TimingResult r = time_parameterize({Eigen::Vector2d(0, 0), Eigen::Vector2d(100, 0)}, limits, {});
  EXPECT_EQ(r.status, TimingStatus::TooLong);
  EXPECT_STREQ(to_string(r.status), "too_long");
  EXPECT_EQ(r.trajectory.t.size(), 0);
  EXPECT_GT(r.trajectory.duration, 1e7);
}

TEST(TimeParameterization, TheJerkLimitedBaselineStaysWithinEveryLimit) {
  std::mt19937 rng(35);
  for (int trial = 0; trial < 30; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 2 + trial % 6, trial % 2 ? 0.05 : 1.0);
    TimingLimits limits = test::random_timing_limits(rng, n);
    limits.jerk = test::random_vector(rng, n, 5.0, 100.0);
    TimingOptions o;
    o.method = TimingMethod::Trapezoid;
    o.rate = 2000;
    const TimingResult r = time_parameterize(path, limits, o);
    const TimedTrajectory& tr = r.trajectory;
    EXPECT_LE(test::worst_limit_excess(tr, limits, o), 1e-9);
    EXPECT_EQ(Eigen::VectorXd(tr.q.col(tr.t.size() - 1)), path.back());
    // Jerk by differences of qdd (continuous now): |dqdd| <= j dt.
    for (Eigen::Index k = 1; k < tr.t.size(); ++k) {
      const double dt = tr.t[k] - tr.t[k - 1];
      for (int i = 0; i < n; ++i)
        ASSERT_LE(std::abs(tr.qdd(i, k) - tr.qdd(i, k - 1)), limits.jerk[i] * dt * (1 + 1e-9) + 1e-12)
            << "trial " << trial << " sample " << k << " joint " << i;
    }
    // q from qd (the trapezoid rule errs by at most max|qdd| dt^2 / 4).
    for (Eigen::Index k = 1; k < tr.t.size(); ++k) {
      const double dt = tr.t[k] - tr.t[k - 1];
      const Eigen::VectorXd e = tr.q.col(k) - tr.q.col(k - 1) - dt / 2 * (tr.qd.col(k) + tr.qd.col(k - 1));
      ASSERT_LE(e.cwiseAbs().maxCoeff(), limits.acceleration.maxCoeff() * dt * dt / 4 + 1e-12);
    }
    // Never faster than without the jerk limit; the same as the limit grows.
    TimingLimits loose = limits;
    loose.jerk.resize(0);
    const double base = time_parameterize(path, loose, o).trajectory.duration;
    EXPECT_GE(tr.duration, base * (1 - 1e-12));
    loose.jerk = limits.jerk * 1e9;
    EXPECT_NEAR(time_parameterize(path, loose, o).trajectory.duration, base, 1e-6 * base);
  }
  // One piece reaching every limit: the S-curve's L / V + V / A + A / J.
  TimingLimits l;
  l.velocity = Eigen::Vector2d(1, 1);
  l.acceleration = Eigen::Vector2d(2, 2);
  l.jerk = Eigen::Vector2d(10, 10);
  TimingOptions o;
  o.method = TimingMethod::Trapezoid;
  const double d = time_parameterize({Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 0)}, l, o).trajectory.duration;
  EXPECT_NEAR(d, 3.0 / 1 + 1.0 / 2 + 2.0 / 10, 1e-9);
}

std::string timing_error_field(const std::vector<Eigen::VectorXd>& path, const TimingLimits& l, const TimingOptions& o) {
  try {
    time_parameterize(path, l, o);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(no error)";
}

TEST(TimeParameterization, BadInputNamesTheField) {
  const std::vector<Eigen::VectorXd> path{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)};
  TimingLimits good;
  good.velocity = Eigen::Vector2d(1, 1);
  good.acceleration = Eigen::Vector2d(1, 1);
  const TimingOptions o;
  EXPECT_EQ(timing_error_field(path, good, o), "(no error)");
  for (double bad : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    TimingLimits l = good;
    l.velocity[1] = bad;
    EXPECT_EQ(timing_error_field(path, l, o), "limits.velocity");
    l = good;
    l.acceleration[0] = bad;
    EXPECT_EQ(timing_error_field(path, l, o), "limits.acceleration");
    l = good;
    l.jerk = Eigen::Vector2d(1, bad);
    EXPECT_EQ(timing_error_field(path, l, o), "limits.jerk");
    TimingOptions p;
    p.rate = bad;
    EXPECT_EQ(timing_error_field(path, good, p), "trajectory.rate");
    p = {};
    p.velocity_scaling = bad;
    EXPECT_EQ(timing_error_field(path, good, p), "trajectory.velocity_scaling");
    p = {};
    p.acceleration_scaling = bad;
    EXPECT_EQ(timing_error_field(path, good, p), "trajectory.acceleration_scaling");
  }
  TimingOptions p;
  p.max_deviation = -0.1;
  EXPECT_EQ(timing_error_field(path, good, p), "trajectory.max_deviation");
  p.max_deviation = std::nan("");
  EXPECT_EQ(timing_error_field(path, good, p), "trajectory.max_deviation");
  p = {};
  p.velocity_scaling = 1.5;
  EXPECT_EQ(timing_error_field(path, good, p), "trajectory.velocity_scaling");
  // A jerk limit with the time-optimal method is refused, not ignored (not supported yet).
  TimingLimits l = good;
  l.jerk = Eigen::Vector2d(10, 10);
  EXPECT_EQ(timing_error_field(path, l, o), "limits.jerk");
  p = {};
  p.method = TimingMethod::Trapezoid;
  EXPECT_EQ(timing_error_field(path, l, p), "(no error)");
  l.jerk = Eigen::Vector3d(10, 10, 10);
  EXPECT_EQ(timing_error_field(path, l, p), "limits.jerk");
  // Sizes.
  l = good;
  l.acceleration = Eigen::Vector3d(1, 1, 1);
  EXPECT_EQ(timing_error_field(path, l, o), "limits.acceleration");
  l = good;
  l.velocity.resize(0);
  EXPECT_EQ(timing_error_field(path, l, o), "limits.velocity");
  EXPECT_EQ(timing_error_field({}, good, o), "path");
  EXPECT_EQ(timing_error_field({Eigen::Vector2d(0, 0), Eigen::Vector3d(1, 1, 1)}, good, o), "path");
  EXPECT_EQ(timing_error_field({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, std::nan(""))}, good, o), "path");
  try {
    l = good;
    l.velocity[1] = -2;
    time_parameterize(path, l, o);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 2: -2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace varm
