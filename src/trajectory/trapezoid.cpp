#include <algorithm>
#include <cmath>

#include "phase_profile.hpp"

namespace varm::timing {

void line_bounds(const Eigen::VectorXd& dir, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax, double& speed,
                 double& accel) {
  // |q_i'| = |dir_i|: |qd_i| = |dir_i| s' <= v_i, |qdd_i| = |dir_i| |s''| <= a_i.
  speed = accel = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < dir.size(); ++i) {
    const double d = std::abs(dir[i]);
    if (d == 0) continue;
    speed = std::min(speed, vmax[i] / d);
    accel = std::min(accel, amax[i] / d);
  }
}

double append_line_phases(Profile& profile, int piece, double s0, double length, double xa, double xb,
                          double amax, double vmax2) {
  // In the phase plane (s, x = s'^2): x rises as xa + 2 amax (s - s0), stays at
  // vmax2, falls as xb + 2 amax (s1 - s); the lowest of the three.
  xa = std::min(xa, vmax2);
  xb = std::min(xb, vmax2);
  double up = (vmax2 - xa) / (2 * amax), down = (vmax2 - xb) / (2 * amax), peak = vmax2;
  if (up + down > length) {
    // A triangle: the rise and the fall meet below the cruise.
    up = std::clamp((xb - xa + 2 * amax * length) / (4 * amax), 0.0, length);
    down = length - up;
    peak = std::min(vmax2, std::max(xa + 2 * amax * up, 0.0));
  }
  const double va = std::sqrt(xa), vp = std::sqrt(peak), vb = std::sqrt(xb);
  double t = profile.duration, s = s0;
  auto add = [&](double ds, double v0, double v1, double a) {
    if (!(ds > 0)) return;
    // Constant acceleration from v0 to v1 over ds: the time 2 ds / (v0 + v1).
    const double dt = v0 + v1 > 0 ? 2 * ds / (v0 + v1) : 0.0;
    if (!(dt > 0)) return;
    profile.phases.push_back({t, s, v0, a, piece});
    t += dt;
    s += ds;
  };
  add(up, va, vp, amax);
  add(length - up - down, vp, vp, 0.0);
  add(down, vp, vb, -amax);
  const double dt = t - profile.duration;
  profile.duration = t;
  return dt;
}

void append_scurve_phases(Profile& profile, int piece, double s0, double length, double vmax, double amax,
                          double jmax) {
  // Accelerating from rest to speed v: jerk jmax for tj, acceleration
  // jmax tj for ta, jerk -jmax for tj; it covers v (2 tj + ta) / 2.
  auto shape = [&](double v, double& tj, double& ta) {
    if (v * jmax >= amax * amax) {
      tj = amax / jmax;
      ta = v / amax - tj;
    } else {
      tj = std::sqrt(v / jmax);
      ta = 0.0;
    }
    return 0.5 * v * (2 * tj + ta);
  };
  double tj, ta, v = vmax;
  double half = shape(v, tj, ta);
  if (2 * half > length) {
    // The peak speed below vmax: the distance grows with it, bisection.
    double lo = 0.0, hi = vmax;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
      const double m = 0.5 * (lo + hi);
      (2 * shape(m, tj, ta) <= length ? lo : hi) = m;
    }
    v = lo;
    half = shape(v, tj, ta);
  }
  const double cruise = v > 0 ? std::max(length - 2 * half, 0.0) / v : 0.0;
  const double a = jmax * tj;
  const double steps[7][2] = {{tj, jmax}, {ta, 0}, {tj, -jmax}, {cruise, 0}, {tj, -jmax}, {ta, 0}, {tj, jmax}};
  double t = profile.duration, s = s0, sd = 0.0, sdd = 0.0;
  for (int k = 0; k < 7; ++k) {
    const double dt = steps[k][0], j = steps[k][1];
    // The acceleration at each phase start exactly (0, a, a, 0, 0, -a, -a).
    const double starts[7] = {0.0, a, a, 0.0, 0.0, -a, -a};
    sdd = starts[k];
    if (!(dt > 0)) continue;
    profile.phases.push_back({t, s, sd, sdd, piece, j});
    s += dt * (sd + dt * (0.5 * sdd + dt * j / 6));
    sd = std::max(sd + dt * (sdd + 0.5 * j * dt), 0.0);
    t += dt;
  }
  profile.duration = t;
}

Profile trapezoid_profile(const BlendedPath& path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                          const Eigen::VectorXd& jmax) {
  Profile profile;
  const std::vector<PathPiece>& pieces = path.pieces();
  for (int k = 0; k < static_cast<int>(pieces.size()); ++k) {
    double speed, accel;
    line_bounds(pieces[k].dir, vmax, amax, speed, accel);
    if (jmax.size() == 0) {
      append_line_phases(profile, k, pieces[k].s0, pieces[k].length, 0.0, 0.0, accel, speed * speed);
    } else {
      double jerk, unused;
      line_bounds(pieces[k].dir, jmax, jmax, jerk, unused);  // min_i j_i / |dir_i|
      append_scurve_phases(profile, k, pieces[k].s0, pieces[k].length, speed, accel, jerk);
    }
  }
  return profile;
}

double time_at(const Profile& profile, double s) {
  const std::vector<Phase>& ph = profile.phases;
  if (ph.empty()) return 0.0;
  auto it = std::upper_bound(ph.begin(), ph.end(), s, [](double v, const Phase& p) { return v < p.s0; });
  if (it == ph.begin()) return 0.0;
  const Phase& p = *(it - 1);
  const double ds = s - p.s0;
  const double end = it == ph.end() ? profile.duration : it->t0;
  if (p.j != 0) {
    // s(tau) increases on the phase: bisection.
    double lo = 0.0, hi = end - p.t0;
    for (int k = 0; k < 100; ++k) {
      const double m = 0.5 * (lo + hi);
      (m * (p.v0 + m * (0.5 * p.a + m * p.j / 6)) < ds ? lo : hi) = m;
    }
    return p.t0 + 0.5 * (lo + hi);
  }
  // s0 + v0 tau + a tau^2 / 2 = s, the stable root.
  const double disc = std::max(p.v0 * p.v0 + 2 * p.a * ds, 0.0);
  const double den = p.v0 + std::sqrt(disc);
  double tau = den > 0 ? 2 * ds / den : 0.0;
  return std::min(p.t0 + tau, end);
}

}  // namespace varm::timing
