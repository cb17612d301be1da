#include "varm/trajectory/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "phase_profile.hpp"
#include "timing_steps.hpp"
#include "varm/error.hpp"

namespace varm {

const char* to_string(TimingStatus status) {
  switch (status) {
    case TimingStatus::Ok:
      return "ok";
    case TimingStatus::TooLong:
      return "too_long";
  }
  return "unknown";
}

namespace timing {

namespace {

void check_limit_vector(const Eigen::VectorXd& v, Eigen::Index n, const char* field) {
  if (v.size() != n)
    throw InputError(field, "one value per joint (" + std::to_string(n) + ")", std::to_string(v.size()) + " values");
  for (Eigen::Index i = 0; i < n; ++i)
    if (!(std::isfinite(v[i]) && v[i] > 0))
      throw InputError(field, "finite values > 0", "joint " + std::to_string(i + 1) + ": " + format_number(v[i]));
}

}  // namespace

void validate_timing(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                     const TimingOptions& options) {
  const Eigen::Index n = limits.velocity.size();
  if (n == 0) throw InputError("limits.velocity", "one value per joint", "none");
  check_limit_vector(limits.velocity, n, "limits.velocity");
  check_limit_vector(limits.acceleration, n, "limits.acceleration");
  if (limits.jerk.size() != 0) {
    check_limit_vector(limits.jerk, n, "limits.jerk");
    if (options.method != TimingMethod::Trapezoid)
      throw InputError("limits.jerk",
                       "no jerk limit with trajectory.method time_optimal (only the trapezoid baseline is "
                       "jerk-limited so far)",
                       std::to_string(n) + " values");
  }
  require_positive(options.rate, "trajectory", "rate");
  require_non_negative(options.max_deviation, "trajectory", "max_deviation");
  require(options.velocity_scaling > 0 && options.velocity_scaling <= 1, "trajectory", "velocity_scaling",
          "a number in (0, 1]", options.velocity_scaling);
  require(options.acceleration_scaling > 0 && options.acceleration_scaling <= 1, "trajectory",
          "acceleration_scaling", "a number in (0, 1]", options.acceleration_scaling);
  if (options.method != TimingMethod::TimeOptimal && options.method != TimingMethod::Trapezoid)
    throw InputError("trajectory.method", "time_optimal or trapezoid", "an unknown method");
  if (path.empty()) throw InputError("path", "at least one waypoint", "none");
  for (size_t w = 0; w < path.size(); ++w) {
    if (path[w].size() != n)
      throw InputError("path", "waypoints of " + std::to_string(n) + " joint values (as the limits)",
                       "waypoint " + std::to_string(w) + " with " + std::to_string(path[w].size()));
    if (!path[w].allFinite())
      throw InputError("path", "finite joint values", "waypoint " + std::to_string(w) + " not finite");
  }
}

std::vector<Eigen::VectorXd> drop_repeated(const std::vector<Eigen::VectorXd>& path, std::vector<int>& index) {
  // Closer than 1e-12 (relative to the values, at least 1 rad) in every joint: the same waypoint.
  std::vector<Eigen::VectorXd> kept{path.front()};
  index.assign(path.size(), 0);
  for (size_t w = 1; w < path.size(); ++w) {
    const Eigen::VectorXd& last = kept.back();
    const double scale = std::max(1.0, last.cwiseAbs().maxCoeff());
    if ((path[w] - last).cwiseAbs().maxCoeff() > 1e-12 * scale) {
      kept.push_back(path[w]);
    } else if (w + 1 == path.size()) {
      kept.back() = path[w];  // the path ends exactly where it was asked to
    }
    index[w] = static_cast<int>(kept.size()) - 1;
  }
  return kept;
}

void sample_profile(const BlendedPath& path, const Profile& profile, double rate, const Eigen::VectorXd& first,
                    const Eigen::VectorXd& last, TimedTrajectory& out) {
  const double T = profile.duration;
  const int n = path.dim();
  long count = 1;
  bool last_on_grid = true;
  if (T > 0) {
    const double k = std::floor(T * rate);
    last_on_grid = T - k / rate <= 1e-12 * T;
    count = static_cast<long>(k) + (last_on_grid ? 1 : 2);
  }
  out.t.resize(count);
  out.q.resize(n, count);
  out.qd.resize(n, count);
  out.qdd.resize(n, count);
  Eigen::VectorXd dq(n), ddq(n);
  const std::vector<Phase>& ph = profile.phases;
  size_t p = 0;
  for (long k = 0; k < count; ++k) {
    const double t = k + 1 == count ? T : k / rate;
    out.t[k] = t;
    if (ph.empty()) {
      out.q.col(k) = first;
      out.qd.col(k).setZero();
      out.qdd.col(k).setZero();
      continue;
    }
    while (p + 1 < ph.size() && ph[p + 1].t0 <= t) ++p;
    const Phase& f = ph[p];
    const double t_end = p + 1 < ph.size() ? ph[p + 1].t0 : T;
    const double s_end = p + 1 < ph.size() ? ph[p + 1].s0 : path.length();
    const double tau = std::clamp(t - f.t0, 0.0, t_end - f.t0);
    const double s = std::clamp(f.s0 + tau * (f.v0 + tau * (0.5 * f.a + tau * f.j / 6)), f.s0, s_end);
    const double sd = std::max(f.v0 + tau * (f.a + 0.5 * f.j * tau), 0.0);
    const double sdd = f.a + f.j * tau;
    // qd = q' s', qdd = q' s'' + q'' s'^2.
    double* q = out.q.col(k).data();
    double* qd = out.qd.col(k).data();
    double* qdd = out.qdd.col(k).data();
    const PathPiece& piece = path.pieces()[f.piece];
    if (piece.kind == PathPiece::Kind::Line) {
      // BlendedPath::evaluate of a line, unrolled: the samples are most of a timing's work.
      const double u = std::clamp(s - piece.s0, 0.0, piece.length) / piece.length;
      for (int i = 0; i < n; ++i) {
        q[i] = piece.start[i] + u * (piece.end[i] - piece.start[i]);
        qd[i] = piece.dir[i] * sd;
        qdd[i] = piece.dir[i] * sdd;
      }
    } else {
      path.evaluate(f.piece, s, out.q.col(k), dq, ddq);
      for (int i = 0; i < n; ++i) {
        qd[i] = dq[i] * sd;
        qdd[i] = dq[i] * sdd + ddq[i] * (sd * sd);
      }
    }
  }
  out.q.col(0) = first;
  out.qd.col(0).setZero();
  out.q.col(count - 1) = last;
  out.qd.col(count - 1).setZero();
  out.duration = T;
}

void time_blended(const std::vector<Eigen::VectorXd>& input, const std::vector<Eigen::VectorXd>& kept,
                  const std::vector<int>& index, const BlendedPath& path, const TimingLimits& limits,
                  const TimingOptions& options, TimingResult& r) {
  const Eigen::VectorXd vmax = limits.velocity * options.velocity_scaling;
  const Eigen::VectorXd amax = limits.acceleration * options.acceleration_scaling;
  r.status = TimingStatus::Ok;
  r.max_deviation = 0.0;
  r.blends_shrunk = r.blends_removed = 0;
  r.waypoints = static_cast<int>(kept.size());
  for (double d : path.deviation()) r.max_deviation = std::max(r.max_deviation, d);
  Eigen::VectorXd jmax;
  if (limits.jerk.size() != 0) jmax = limits.jerk;  // not scaled (MoveIt has no jerk factor)
  const Profile profile = options.method == TimingMethod::Trapezoid ? trapezoid_profile(path, vmax, amax, jmax)
                                                                    : time_optimal_profile(path, vmax, amax);
  r.trajectory.duration = profile.duration;
  r.trajectory.waypoint_times.resize(input.size());
  for (size_t w = 0; w < input.size(); ++w)
    r.trajectory.waypoint_times[w] = time_at(profile, path.waypoint_s()[index[w]]);
  r.trajectory.waypoint_times.front() = 0.0;
  r.trajectory.waypoint_times.back() = profile.duration;
  if (profile.duration * options.rate + 2 > static_cast<double>(kMaxTimingSamples)) {
    r.status = TimingStatus::TooLong;
    r.trajectory.t.resize(0);
    r.trajectory.q.resize(path.dim(), 0);
    r.trajectory.qd.resize(path.dim(), 0);
    r.trajectory.qdd.resize(path.dim(), 0);
    return;
  }
  sample_profile(path, profile, options.rate, input.front(), input.back(), r.trajectory);
}

}  // namespace timing

void time_parameterize(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                       const TimingOptions& options, TimingResult& result) {
  timing::validate_timing(path, limits, options);
  std::vector<int> index;
  const std::vector<Eigen::VectorXd> kept = timing::drop_repeated(path, index);
  const double d = options.method == TimingMethod::Trapezoid ? 0.0 : options.max_deviation;
  const BlendedPath blended(kept, std::vector<double>(std::max<size_t>(kept.size(), 2) - 2, d));
  timing::time_blended(path, kept, index, blended, limits, options, result);
}

TimingResult time_parameterize(const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                               const TimingOptions& options) {
  TimingResult r;
  time_parameterize(path, limits, options, r);
  return r;
}

}  // namespace varm
