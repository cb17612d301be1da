// The time-optimal profile against references computed here independently:
// without blends, per straight piece the bang-bang motion with a velocity
// cap; with blends, a dense forward-backward integration in the phase plane
// (s, x = s'^2) on a fine grid of the same blended path.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "support/random.hpp"
#include "trajectory/timing_checks.hpp"
#include "varm/trajectory/path_blend.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm {
namespace {

// The fastest straight motion from rest to rest over d: path speed V, acceleration A.
double rest_to_rest(const Eigen::VectorXd& d, const TimingLimits& l) {
  double V = INFINITY, A = INFINITY;
  const double L = d.norm();
  for (Eigen::Index i = 0; i < d.size(); ++i) {
    if (d[i] == 0) continue;
    V = std::min(V, l.velocity[i] * L / std::abs(d[i]));
    A = std::min(A, l.acceleration[i] * L / std::abs(d[i]));
  }
  return L >= V * V / A ? L / V + V / A : 2 * std::sqrt(L / A);
}

TEST(TimeOptimal, WithoutBlendsIsTheBangBangOfEachPiece) {
  std::mt19937 rng(40);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 2 + trial % 8, trial % 2 ? 0.05 : 1.0);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    double expected = 0;
    for (size_t w = 1; w < path.size(); ++w) expected += rest_to_rest(path[w] - path[w - 1], limits);
    TimingOptions o;
    o.max_deviation = 0;
    EXPECT_NEAR(time_parameterize(path, limits, o).trajectory.duration, expected, 1e-9 * expected);
    o.method = TimingMethod::Trapezoid;
    EXPECT_NEAR(time_parameterize(path, limits, o).trajectory.duration, expected, 1e-9 * expected);
  }
}

// Per joint: the path accelerations allowed at (s, x): [lo, hi] (lo > hi: x above the curve).
void reference_accel(const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq, double x, const TimingLimits& l,
                     double& lo, double& hi) {
  lo = -INFINITY;
  hi = INFINITY;
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    const double a = l.acceleration[i], c = ddq[i] * x;
    if (std::abs(dq[i]) < 1e-12) {
      if (std::abs(c) > a) lo = INFINITY, hi = -INFINITY;
      continue;
    }
    double u1 = (-a - c) / dq[i], u2 = (a - c) / dq[i];
    if (u1 > u2) std::swap(u1, u2);
    lo = std::max(lo, u1);
    hi = std::min(hi, u2);
  }
}

// The dense reference: nodes every 1/steps of each piece; at a node the limits of both pieces there.
double reference_duration(const BlendedPath& path, const TimingLimits& l, int line_steps, int arc_steps) {
  struct Node {
    double s;
    int piece;
    bool rest;
  };
  std::vector<Node> nodes;
  for (int k = 0; k < static_cast<int>(path.pieces().size()); ++k) {
    const PathPiece& p = path.pieces()[k];
    const int steps = p.kind == PathPiece::Kind::Line ? line_steps : arc_steps;
    for (int j = 0; j < steps; ++j) nodes.push_back({p.s0 + p.length * j / steps, k, j == 0 && p.stop_before});
  }
  nodes.push_back({path.length(), static_cast<int>(path.pieces().size()) - 1, true});
  const int N = static_cast<int>(nodes.size());
  const int n = path.dim();
  Eigen::VectorXd q(n), dq(n), ddq(n);
  // The maximum velocity curve at each node, by bisection (feasible x form [0, x*]).
  auto feasible = [&](int piece, double s, double x) {
    path.evaluate(piece, s, q, dq, ddq);
    for (int i = 0; i < n; ++i)
      if (dq[i] * dq[i] * x > l.velocity[i] * l.velocity[i]) return false;
    double lo, hi;
    reference_accel(dq, ddq, x, l, lo, hi);
    return lo <= hi;
  };
  std::vector<double> mvc(N);
  for (int k = 0; k < N; ++k) {
    double a = 0, b = 1e6;
    for (int it = 0; it < 100; ++it) {
      const double m = 0.5 * (a + b);
      bool ok = feasible(nodes[k].piece, nodes[k].s, m);
      if (k > 0) ok = ok && feasible(nodes[k - 1].piece, nodes[k].s, m);
      (ok ? a : b) = m;
    }
    mvc[k] = nodes[k].rest ? 0.0 : a;
  }
  // Backward with the least acceleration, forward with the most (explicit Euler in x, s'' at the known node;
  // on a blend the least may be positive: the speed cannot be held there).
  std::vector<double> X(N), x(N);
  X[N - 1] = 0;
  for (int k = N - 2; k >= 0; --k) {
    const double ds = nodes[k + 1].s - nodes[k].s;
    path.evaluate(nodes[k].piece, nodes[k + 1].s, q, dq, ddq);
    double lo, hi;
    reference_accel(dq, ddq, X[k + 1], l, lo, hi);
    X[k] = std::max(std::min(mvc[k], X[k + 1] - 2 * ds * lo), 0.0);
  }
  x[0] = 0;
  double T = 0;
  for (int k = 0; k + 1 < N; ++k) {
    const double ds = nodes[k + 1].s - nodes[k].s;
    path.evaluate(nodes[k].piece, nodes[k].s, q, dq, ddq);
    double lo, hi;
    reference_accel(dq, ddq, x[k], l, lo, hi);
    x[k + 1] = std::max(std::min(X[k + 1], x[k] + 2 * ds * hi), 0.0);
    T += 2 * ds / (std::sqrt(x[k]) + std::sqrt(x[k + 1]));
  }
  return T;
}

TEST(TimeOptimal, WithinOnePercentOfADensePhasePlaneReference) {
  std::mt19937 rng(41);
  for (int trial = 0; trial < 24; ++trial) {
    const int n = 2 + trial % 6;
    const auto path = test::random_timing_path(rng, n, 3 + trial % 5);
    const TimingLimits limits = test::random_timing_limits(rng, n);
    TimingOptions o;
    o.max_deviation = std::vector<double>{0.02, 0.1, 0.5}[trial % 3];
    const TimingResult r = time_parameterize(path, limits, o);
    const BlendedPath blended(path, std::vector<double>(path.size() - 2, o.max_deviation));
    const double ref = reference_duration(blended, limits, 200, 4000);
    EXPECT_NEAR(r.trajectory.duration, ref, 0.01 * ref) << "trial " << trial;
    // The reference is faster by its looser discretization only.
    EXPECT_GE(r.trajectory.duration, ref * (1 - 2e-3)) << "trial " << trial;
  }
}

}  // namespace
}  // namespace varm
