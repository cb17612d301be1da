#pragma once
// What the timing tests check of a TimedTrajectory, and their random inputs.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "support/random.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm::test {

/// The largest relative excess over the limits of any sample: max over
/// samples and joints of |qd| / v - 1 and |qdd| / a - 1 (scaled limits).
inline double worst_limit_excess(const TimedTrajectory& tr, const TimingLimits& limits, const TimingOptions& o) {
  double worst = -1.0;
  for (Eigen::Index k = 0; k < tr.t.size(); ++k)
    for (Eigen::Index i = 0; i < tr.q.rows(); ++i) {
      worst = std::max(worst, std::abs(tr.qd(i, k)) / (limits.velocity[i] * o.velocity_scaling) - 1.0);
      worst = std::max(worst, std::abs(tr.qdd(i, k)) / (limits.acceleration[i] * o.acceleration_scaling) - 1.0);
    }
  return worst;
}

/// A random walk of `count` waypoints in n joints, steps of up to `step` rad per joint.
inline std::vector<Eigen::VectorXd> random_timing_path(std::mt19937& rng, int n, int count, double step = 1.0) {
  std::vector<Eigen::VectorXd> path{random_vector(rng, n, -1.0, 1.0)};
  while (static_cast<int>(path.size()) < count) path.push_back(path.back() + random_vector(rng, n, -step, step));
  return path;
}

inline TimingLimits random_timing_limits(std::mt19937& rng, int n) {
  TimingLimits l;
  l.velocity = random_vector(rng, n, 0.5, 3.0);
  l.acceleration = random_vector(rng, n, 1.0, 15.0);
  return l;
}

}  // namespace varm::test
