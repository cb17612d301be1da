// The time-optimal profile along a blended path (Kunz and Stilman, RSS 2012),
// in the phase plane (s, x = s'^2). With qd = q'(s) s' and
// qdd = q'(s) s'' + q''(s) s'^2 the limits read, per joint i,
//   |q_i'(s)| sqrt(x) <= v_i                           (velocity limit curve)
//   |q_i'(s) s'' + q_i''(s) x| <= a_i                  (acceleration limits)
// whose largest feasible x is the maximum velocity curve. The optimal x(s)
// accelerates as hard as it can until the curve or a deceleration that
// must follow (the backward integration from the end and from the switching
// points: where the curve is discontinuous, as at a line/arc junction, or
// where the profile touches it tangentially) stops it.
//
// Here the integration is exact on lines (q'' = 0: constant bounds, the
// trapezoid of trapezoid.cpp between the junction speeds) and discretized on
// arcs in intervals of kArcStep to kArcCoarsest rad with s'' constant on each
// (x linear in s). The limits are enforced not only at the interval ends but
// over the whole interval: g(s) = q_i'(s) s'' + q_i''(s) x(s) deviates from
// its chord by at most (ds^2 / 8) max|g''|, with g'' = 5 q_i''' s'' + q_i'''' x
// (x' = 2 s''), |q_i'''| <= rho_i / r^2, |q_i''''| <= rho_i / r^3 (rho_i the
// joint's amplitude on the arc). So every sample satisfies every limit, not only
// the grid points. The switching points then need no search: the backward
// pass computes, per node, the largest x from which the end can still be
// reached (the envelope of all the backward integrations from the switching
// points and the end, capped by the maximum velocity curve), and the
// forward pass accelerates as hard as it can below it. Per arc interval both
// are two-variable linear programs in (x_k, x_k+1) with 4 rows per joint
// (8 for the joint of the largest |q'|, whose rows bound |s''|).

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "phase_profile.hpp"

namespace varm::timing {

namespace {

/// rad: the longest arc interval of a blend as long as the path's average
/// piece. The profile's loss on a blend (s'' constant per interval where the
/// optimum follows the maximum velocity curve) is first order in the step
/// and in proportion to the time spent on the blend: a blend k times shorter
/// gets a step up to min(k, kArcCoarsest / kArcStep) times longer.
constexpr double kArcStep = 0.02;
constexpr double kArcCoarsest = 0.1;

/// A row a x + b y <= c in (x, y) = (x at an interval's start, at its end),
/// kept as a bound on y: y <= icpt + slope x (b > 0) or y >= icpt + slope x (b < 0).
struct OptBound {
  double icpt, slope;
};

/// One element of the passes: a line piece, or an interval [th0, th0 + dth] of an arc.
struct OptElement {
  int piece;
  bool line;
  double s0, length;
  double th0, dth;        // arc
  double accel, vmax2;    // line
  double ca, sa, cb, sb;  // arc: cos and sin of the interval's ends' angles
};

class ArcRows {
 public:
  ArcRows(const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) : vmax_(vmax), amax_(amax) {
    upper_.reserve(8 * vmax.size());
    lower_.reserve(8 * vmax.size());
  }

  /// The rows of interval e of arc piece p; returns the cap of x and y from the velocity limits.
  double build(const PathPiece& p, const OptElement& e) {
    upper_.clear();
    lower_.clear();
    xcap_ = std::numeric_limits<double>::infinity();
    const double r = p.radius, ds = e.length;
    const double ca = e.ca, sa = e.sa, cb = e.cb, sb = e.sb;
    const double h = 1.0 / (2 * ds), d2 = e.dth * e.dth / 8.0;
    // The joint of the largest |q'| at an end (>= 1/sqrt(n): |q'| = 1): its rows
    // bound |u| <= (a* + |q*''| (x + y)) / |q*'|, which the other joints' bulge
    // terms k1 |u| use instead of a row per sign of u (4 rows a joint, not 8).
    int star = -1;
    double pstar = 0, qstar = 0;
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      const double xi = p.x[i], yi = p.y[i];
      const double pa = std::abs(yi * ca - xi * sa), pb = std::abs(yi * cb - xi * sb);
      if (std::max(pa, pb) > pstar) {
        star = static_cast<int>(i);
        pstar = std::max(pa, pb);
        qstar = pa >= pb ? std::abs(xi * ca + yi * sa) / r : std::abs(xi * cb + yi * sb) / r;
      }
    }
    const double astar = star >= 0 ? amax_[star] : 0.0;
    double cap = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < vmax_.size(); ++i) {
      const double xi = p.x[i], yi = p.y[i], rho = std::sqrt(xi * xi + yi * yi);
      if (rho == 0) continue;
      const double pa = yi * ca - xi * sa, pb = yi * cb - xi * sb;             // q_i'
      const double qa = -(xi * ca + yi * sa) / r, qb = -(xi * cb + yi * sb) / r;  // q_i''
      // |q_i'| over the interval: its chord's ends plus the sinusoid's bulge rho dth^2 / 8.
      const double pmax = std::max(std::abs(pa), std::abs(pb)) + rho * d2;
      cap = std::min(cap, vmax_[i] * vmax_[i] / (pmax * pmax));
      // The bulge of g over the interval: (ds^2 / 8) (5 rho / r^2 |u| + rho / r^3 (x + y)).
      const double k1 = 5.0 * rho * d2, k2 = rho * d2 / r;
      const double ai = amax_[i];
      const double rest = ai - k1 * astar / pstar;
      if (i != star && rest > 0.5 * ai) {
        // sigma (p_e u + q_e z_e) + (k1 q* / p* + k2) (x + y) <= a - k1 a* / p*.
        const double k = k1 * qstar / pstar + k2;
        for (int sigma = -1; sigma <= 1; sigma += 2) {
          const double ua = sigma * pa * h, ub = sigma * pb * h;
          add(-ua + sigma * qa + k, ua + k, rest);
          add(-ub + k, ub + sigma * qb + k, rest);
        }
        continue;
      }
      for (int sigma = -1; sigma <= 1; sigma += 2)
        for (int tau = -1; tau <= 1; tau += 2) {
          // sigma (p_e u + q_e z_e) + tau k1 u + k2 (x + y) <= a, u = (y - x) h.
          const double ua = (sigma * pa + tau * k1) * h, ub = (sigma * pb + tau * k1) * h;
          add(-ua + sigma * qa + k2, ua + k2, ai);
          add(-ub + k2, ub + sigma * qb + k2, ai);
        }
    }
    return cap;
  }

  /// The feasible y for x: [lo, hi] within [0, ycap] (lo > hi: none).
  void y_range(double x, double ycap, double& lo, double& hi) const {
    hi = ycap;
    lo = 0.0;
    for (const OptBound& w : upper_) hi = std::min(hi, w.icpt + w.slope * x);
    for (const OptBound& w : lower_) lo = std::max(lo, w.icpt + w.slope * x);
  }

  /// The largest x in [0, xcap] from which some y in [0, ycap] is feasible.
  /// x = 0 always is (u = 0, y = 0). The gap hi(x) - lo(x) is concave:
  /// Newton steps on its active lines from xcap down, then bisection if needed.
  double max_entry(double xcap, double ycap) const {
    double x = std::min(xcap, xcap_);
    for (int it = 0; it < 64; ++it) {
      double hi = ycap, lo = 0.0, hs = 0, hc = ycap, ls = 0, lc = 0;
      for (const OptBound& w : upper_) {
        const double v = w.icpt + w.slope * x;
        if (v < hi) hi = v, hs = w.slope, hc = w.icpt;
      }
      for (const OptBound& w : lower_) {
        const double v = w.icpt + w.slope * x;
        if (v > lo) lo = v, ls = w.slope, lc = w.icpt;
      }
      if (hi >= lo - 1e-13 * std::abs(hi)) return x;
      const double den = ls - hs;
      const double next = den > 0 ? (hc - lc) / den : -1.0;
      if (!(next < x) || !(next >= 0)) break;
      x = next;
    }
    double a = 0.0, b = x;  // feasible at a, not at b
    for (int it = 0; it < 200 && b - a > 1e-15 * b; ++it) {
      const double m = 0.5 * (a + b);
      double lo, hi;
      y_range(m, ycap, lo, hi);
      (hi >= lo ? a : b) = m;
    }
    return a;
  }

 private:
  void add(double a, double b, double c) {
    if (b > 0)
      upper_.push_back({c / b, -a / b});
    else if (b < 0)
      lower_.push_back({c / b, -a / b});
    else if (a > 0)
      xcap_ = std::min(xcap_, c / a);
  }

  const Eigen::VectorXd& vmax_;
  const Eigen::VectorXd& amax_;
  std::vector<OptBound> upper_, lower_;
  double xcap_ = std::numeric_limits<double>::infinity();
};

}  // namespace

Profile time_optimal_profile(const BlendedPath& path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  const std::vector<PathPiece>& pieces = path.pieces();
  const double mean_piece = path.length() / std::max<size_t>(pieces.size(), 1);
  std::vector<OptElement> el;
  std::vector<char> rest;  // per node: the path is at rest there
  for (int k = 0; k < static_cast<int>(pieces.size()); ++k) {
    const PathPiece& p = pieces[k];
    if (p.kind == PathPiece::Kind::Line) {
      OptElement e{k, true, p.s0, p.length, 0, 0, 0, 0, 0, 0, 0, 0};
      double speed;
      line_bounds(p.dir, vmax, amax, speed, e.accel);
      e.vmax2 = speed * speed;
      rest.push_back(p.stop_before);
      el.push_back(e);
    } else {
      const double step = std::clamp(kArcStep * mean_piece / p.length, kArcStep, kArcCoarsest);
      const int n = std::max(2, static_cast<int>(std::ceil(p.angle / step)));
      double c0 = 1.0, s0 = 0.0;
      for (int j = 0; j < n; ++j) {
        const double th0 = p.angle * j / n, th1 = p.angle * (j + 1) / n;
        const double c1 = std::cos(th1), s1 = std::sin(th1);
        rest.push_back(j == 0 && p.stop_before);
        el.push_back({k, false, p.s0 + p.radius * th0, p.radius * (th1 - th0), th0, th1 - th0, 0, 0, c0, s0, c1, s1});
        c0 = c1;
        s0 = s1;
      }
    }
  }
  rest.push_back(1);
  const int m = static_cast<int>(el.size());
  // Backward: X[j], the largest x at node j from which the end is reachable.
  std::vector<double> X(m + 1, 0.0), x(m + 1, 0.0);
  ArcRows rows(vmax, amax);
  for (int j = m - 1; j >= 0; --j) {
    const OptElement& e = el[j];
    double v;
    if (e.line) {
      v = std::min(e.vmax2, X[j + 1] + 2 * e.accel * e.length);
    } else {
      const double cap = rows.build(pieces[e.piece], e);
      v = rows.max_entry(cap, std::min(cap, X[j + 1]));
    }
    // At a line/arc junction both sides' velocity caps hold (the line's by the min above).
    if (j > 0 && el[j - 1].line) v = std::min(v, el[j - 1].vmax2);
    X[j] = rest[j] ? 0.0 : v;
  }
  // Forward: as fast as possible below X.
  Profile profile;
  for (int j = 0; j < m; ++j) {
    const OptElement& e = el[j];
    if (e.line) {
      x[j + 1] = std::min({X[j + 1], x[j] + 2 * e.accel * e.length, e.vmax2});
      append_line_phases(profile, e.piece, e.s0, e.length, x[j], x[j + 1], e.accel, e.vmax2);
    } else {
      const double cap = rows.build(pieces[e.piece], e);
      double lo, hi;
      rows.y_range(x[j], std::min(cap, X[j + 1]), lo, hi);
      double y = std::max(hi, 0.0);
      if (y < lo) y = std::min(lo, X[j + 1]);  // rounding only
      x[j + 1] = y;
      const double v0 = std::sqrt(x[j]), v1 = std::sqrt(y);
      const double dt = v0 + v1 > 0 ? 2 * e.length / (v0 + v1) : 0.0;
      if (dt > 0) {
        profile.phases.push_back({profile.duration, e.s0, v0, (y - x[j]) / (2 * e.length), e.piece});
        profile.duration += dt;
      }
    }
  }
  return profile;
}

}  // namespace varm::timing
