#include "varm/planning/path_shortening.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "elapsed.hpp"
#include "unit_random.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/planning/motion_checker.hpp"
#include "varm/planning/path_metrics.hpp"

namespace varm {
namespace {

using detail::Clock;

constexpr int kShortSpan = 4;  // a short cut (ShorteningResult::short_cuts) spans at most this many pieces

// Buffers of the shortcut attempts, sized once.
struct Workspace {
  Workspace(const VirtualArms& arms, const World& world, const PathCheckOptions& check, const Deadline& deadline)
      : data(arms), trace(arms), checker(arms, world, check, deadline), q(arms.dof()), qa(arms.dof()),
        qb(arms.dof()), dq(arms.dof()), jt(2, arms.dof()), jt3(3, arms.dof()) {}
  KinematicsData data;
  TraceWorkspace trace;
  /// The piece checks (check_piece through the motion checker, so that a
  /// fast pre-check there serves the shortening too).
  MotionChecker checker;
  Eigen::VectorXd q, qa, qb, dq;
  Eigen::Matrix<double, 2, Eigen::Dynamic> jt;   ///< the end-point's Jacobian (x, y rows), planar
  Eigen::Matrix<double, 3, Eigen::Dynamic> jt3;  ///< the same in space
};

// End-point trace plus the weighted joint length of the piece a -> b; once
// it exceeds `limit` the sampling stops (the value returned is then > limit).
double piece_objective(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const ShorteningOptions& o, Workspace& ws, double* end_length = nullptr,
                       double limit = std::numeric_limits<double>::infinity()) {
  const double joint = o.joint_weight * (b - a).norm();
  const double e = o.trace_tolerance > 0 && !arms.chain().is_planar()
                       ? end_point_piece_length_adaptive(arms, a, b, o.spacing, o.trace_tolerance, ws.trace, limit - joint)
                       : end_point_piece_length(arms, a, b, o.spacing, ws.trace, limit - joint);
  if (end_length) *end_length = e;
  return e + joint;
}

// The end-point (planar: its z is the same for every q, so differences are planar).
Eigen::Vector3d tip(const VirtualArms& arms, const Eigen::VectorXd& q, Workspace& ws) {
  compute_positions(arms, q, ws.data);
  return ws.data.points.col(arms.num_points() - 1);
}

Eigen::Vector3d closest_on_segment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                   bool planar) {
  if (planar) {
    const Eigen::Vector2d c = closest_point_on_segment(p.head<2>(), a.head<2>(), b.head<2>());
    return {c.x(), c.y(), p.z()};
  }
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  return len2 > 0 ? Eigen::Vector3d(a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab) : a;
}

// The pull of an end-point: the joint step that moves the end-point of q by
// dx, the minimum-norm step of eq. (13) for the end-point alone (W = I),
// damped by `damping`^2, plus `toward` (joint values) projected into the end-point's
// null space (I - J+ J), weighted by `beta`. Result in ws.dq.
// ws.data holds the positions of q (compute_positions) when called.
void pull(const VirtualArms& arms, const Eigen::VectorXd& q, const Eigen::Vector3d& dx3,
          const Eigen::VectorXd& toward, double beta, Workspace& ws) {
  constexpr double damping = 1e-3;
  const int m = arms.dof();
  if (!arms.chain().is_planar()) {
    const Eigen::Vector3d e = ws.data.points.col(arms.num_points() - 1);
    for (int k = 0; k < m; ++k) {
      const Eigen::Vector3d axis = ws.data.joint_axes.col(k);
      ws.jt3.col(k) = arms.chain().link(k).joint == JointType::Revolute
                          ? Eigen::Vector3d(axis.cross(e - ws.data.joint_positions.col(k)))
                          : axis;
    }
    const Eigen::Matrix3d jj = ws.jt3 * ws.jt3.transpose() + damping * damping * Eigen::Matrix3d::Identity();
    ws.qb = beta * (toward - q);
    const Eigen::Vector3d jv = ws.jt3 * ws.qb;
    ws.dq = ws.qb + ws.jt3.transpose() * jj.ldlt().solve(dx3 - jv);
    return;
  }
  const Eigen::Vector2d dx = dx3.head<2>();
  const Eigen::Vector2d e = ws.data.points.col(arms.num_points() - 1).head<2>();
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d axis = ws.data.joint_axes.col(k);
    if (arms.chain().link(k).joint == JointType::Revolute) {
      const Eigen::Vector2d r = e - ws.data.joint_positions.col(k).head<2>();
      ws.jt.col(k) << -axis.z() * r.y(), axis.z() * r.x();
    } else {
      ws.jt.col(k) = axis.head<2>();
    }
  }
  const Eigen::Matrix2d jj = ws.jt * ws.jt.transpose() + damping * damping * Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d inv = jj.inverse();
  // Null-space part: (I - J+ J) v = v - J^T (J J^T)^-1 J v.
  ws.qb = beta * (toward - q);
  const Eigen::Vector2d jv = ws.jt * ws.qb;
  ws.dq = ws.qb + ws.jt.transpose() * (inv * (dx - jv));
}

// Whether the piece a -> b passes check_path's piece check. First a few
// configurations inside it (1/2, 1/4, 3/4): a piece that passes the check has
// a positive clearance everywhere (PathCheckOptions::resolution), so one that
// collides there cannot pass, and most failing shortcuts fail at once.
bool piece_passes(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Workspace& ws) {
  return ws.checker.inner_clear(a, b, ws.qa) && ws.checker.motion_valid(a, b);  // its ends, then check_piece (stopping at the deadline)
}

}  // namespace

void validate(const ShorteningOptions& o) {
  require(o.max_attempts >= 0, "shortening", "max_attempts", "a non-negative count",
          o.max_attempts);
  require(o.stall_attempts >= 1, "shortening", "stall_attempts", "a positive count",
          o.stall_attempts);
  require_non_negative(o.stall_gain, "shortening", "stall_gain");
  require_non_negative(o.joint_weight, "shortening", "joint_weight");
  require_positive(o.spacing, "shortening", "spacing");
  require_non_negative(o.trace_tolerance, "shortening", "trace_tolerance");
  require(o.min_gain >= 0 && o.min_gain < 1, "shortening", "min_gain", "a number in [0, 1)", o.min_gain);
  require_positive(o.check.resolution, "shortening", "check.resolution");
  require_non_negative(o.end_length_bound, "shortening", "end_length_bound");
  require(o.bound_factor >= 1 && std::isfinite(o.bound_factor), "shortening", "bound_factor", "a number >= 1",
          o.bound_factor);
}

std::string to_string(ShorteningStatus s) {
  switch (s) {
    case ShorteningStatus::Shortened: return "shortened";
    case ShorteningStatus::Unchanged: return "unchanged";
    case ShorteningStatus::InputRejected: return "input_rejected";
    case ShorteningStatus::TimeLimit: return "time_limit";
    case ShorteningStatus::NearBound: return "near_bound";
  }
  return "unknown";
}

double shortening_objective(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                            const ShorteningOptions& options) {
  const Obstacles none;
  const World free(none, {});
  Workspace ws(arms, free, options.check, Deadline::none());
  double j = 0.0;
  for (size_t w = 0; w + 1 < path.size(); ++w) j += piece_objective(arms, path[w], path[w + 1], options, ws);
  return j;
}

ShorteningResult shorten_path(const VirtualArms& arms, const World& world, const std::vector<Eigen::VectorXd>& path,
                              const ShorteningOptions& o, const Deadline& deadline) {
  const auto t0 = Clock::now();
  validate(o);
  world.require_arm(arms);
  const bool planar = !world.spatial();
  for (size_t w = 0; w < path.size(); ++w)
    if (path[w].size() != arms.dof())
      throw InputError("path[" + std::to_string(w + 1) + "]", std::to_string(arms.dof()) + " joint values",
                       std::to_string(path[w].size()));
  ShorteningResult r;
  r.path = path;
  r.joint_length_before = r.joint_length_after = joint_path_length(path);
  auto finish = [&](ShorteningStatus s) {
    r.status = s;
    r.time_ms = detail::ms_since(t0);
    return r;
  };
  if (o.check_input) {
    const PathCheckResult c = check_path(arms, world, path, o.check, deadline);
    if (c.timed_out) return finish(ShorteningStatus::TimeLimit);
    if (!c.collision_free) return finish(ShorteningStatus::InputRejected);
  }

  Workspace ws(arms, world, o.check, deadline);
  std::vector<double> cost, end;  // per piece: objective and end-point trace
  for (size_t w = 0; w + 1 < path.size(); ++w) {
    double e = 0.0;
    cost.push_back(piece_objective(arms, path[w], path[w + 1], o, ws, &e));
    end.push_back(e);
  }
  for (size_t w = 0; w < cost.size(); ++w) r.objective_before += cost[w], r.end_length_before += end[w];
  r.objective_after = r.objective_before;
  r.end_length_after = r.end_length_before;
  if (path.size() < 2) return finish(ShorteningStatus::Unchanged);
  double end_now = r.end_length_before;
  double joint_now = r.joint_length_before;
  const auto near_bound = [&] { return o.end_length_bound > 0 && end_now <= o.bound_factor * o.end_length_bound; };
  if (near_bound()) return finish(ShorteningStatus::NearBound);

  std::mt19937 rng(o.seed);
  const auto unit = [](std::mt19937& g) { return detail::unit_random(g); };
  std::vector<Eigen::VectorXd>& p = r.path;
  // The end-point of every waypoint, parallel to p (forward kinematics once per waypoint).
  std::vector<Eigen::Vector3d> tips;
  tips.reserve(p.size());
  for (const Eigen::VectorXd& q : p) tips.push_back(tip(arms, q, ws));
  std::vector<Eigen::Vector3d> fresh_tips;
  fresh_tips.reserve(2);
  std::vector<Eigen::VectorXd> fresh;  // the new waypoints of a span, between its ends
  std::vector<double> fresh_cost, fresh_end;
  fresh.reserve(2);
  const Chain& chain = arms.chain();
  const auto at = [&p](int w) -> const Eigen::VectorXd& { return p[static_cast<size_t>(w)]; };
  // Replaces the span from waypoint i to waypoint j (i < j) by the pieces
  // p[i] -> fresh... -> p[j] when that lowers J and every new piece passes.
  double gain = 0.0;  // of the last span taken
  double objective = r.objective_before;
  // A shortcut's first (last) new piece is part of an old one: checked last.
  bool inner_first = false, inner_last = false;
  const auto try_span = [&](int i, int j) {
    const auto piece_end = [&](size_t k) -> const Eigen::VectorXd& { return k < fresh.size() ? fresh[k] : at(j); };
    const auto piece_start = [&](size_t k) -> const Eigen::VectorXd& { return k == 0 ? at(i) : fresh[k - 1]; };
    double old_cost = 0.0, old_end = 0.0;
    for (int w = i; w < j; ++w) old_cost += cost[static_cast<size_t>(w)], old_end += end[static_cast<size_t>(w)];
    // Only a gain of 1 um and min_gain J or more counts: rounding must not
    // let J creep up, and crumbs of gain are not worth a motion check.
    const double target = old_cost - std::max(1e-6, o.min_gain * objective);
    // The joint length stays within the input's (a pull may lengthen a piece
    // in joint space to straighten the end-point's trace, not the whole).
    double old_joint = 0.0, new_joint = 0.0;
    for (int w = i; w < j; ++w) old_joint += (at(w + 1) - at(w)).norm();
    for (size_t k = 0; k <= fresh.size(); ++k) new_joint += (piece_end(k) - piece_start(k)).norm();
    if (joint_now - old_joint + new_joint > r.joint_length_before) return false;
    // A lower bound first: the end-point's chords and the joint lengths.
    double bound = 0.0;
    fresh_tips.resize(fresh.size());
    for (size_t k = 0; k < fresh.size(); ++k) fresh_tips[k] = tip(arms, fresh[k], ws);
    Eigen::Vector3d from_tip = tips[static_cast<size_t>(i)];
    for (size_t k = 0; k <= fresh.size(); ++k) {
      const Eigen::Vector3d to_tip = k < fresh.size() ? fresh_tips[k] : tips[static_cast<size_t>(j)];
      bound += (to_tip - from_tip).norm() + o.joint_weight * (piece_end(k) - piece_start(k)).norm();
      from_tip = to_tip;
    }
    if (!(bound < target)) return false;
    // The new pieces' objective, each sampled only while the sum can still gain.
    fresh_cost.clear();
    fresh_end.clear();
    double new_cost = 0.0;
    for (size_t k = 0; k <= fresh.size() && new_cost < target; ++k) {
      double e = 0.0;
      fresh_cost.push_back(piece_objective(arms, piece_start(k), piece_end(k), o, ws, &e, target - new_cost));
      fresh_end.push_back(e);
      new_cost += fresh_cost.back();
    }
    if (!(new_cost < target)) return false;
    // The new motions first: a part of an old piece (which passed) rarely fails.
    const size_t pieces = fresh.size() + 1, new_from = inner_first ? 1 : 0, new_to = pieces - (inner_last ? 1 : 0);
    for (size_t k = new_from; k < new_to; ++k)
      if (!piece_passes(piece_start(k), piece_end(k), ws)) return false;
    if (inner_first && !piece_passes(piece_start(0), piece_end(0), ws)) return false;
    if (inner_last && !piece_passes(piece_start(pieces - 1), piece_end(pieces - 1), ws)) return false;
    // Take it: waypoints i+1 .. j-1 give way to `fresh`.
    const auto first = static_cast<std::ptrdiff_t>(i) + 1, last = static_cast<std::ptrdiff_t>(j);
    p.erase(p.begin() + first, p.begin() + last);
    p.insert(p.begin() + first, fresh.begin(), fresh.end());
    tips.erase(tips.begin() + first, tips.begin() + last);
    tips.insert(tips.begin() + first, fresh_tips.begin(), fresh_tips.end());
    cost.erase(cost.begin() + i, cost.begin() + j);
    cost.insert(cost.begin() + i, fresh_cost.begin(), fresh_cost.end());
    end.erase(end.begin() + i, end.begin() + j);
    end.insert(end.begin() + i, fresh_end.begin(), fresh_end.end());
    gain = old_cost - new_cost;
    joint_now += new_joint - old_joint;
    for (const double e : fresh_end) end_now += e;
    end_now -= old_end;
    return true;
  };

  double window_start = objective;
  bool cut = false;
  while (r.attempts < o.max_attempts) {
    if (deadline.expired()) {
      cut = true;
      break;
    }
    if (near_bound()) break;
    if (r.attempts > 0 && r.attempts % o.stall_attempts == 0) {
      if (window_start - objective < o.stall_gain * objective) break;  // converged
      window_start = objective;
    }
    const int n = static_cast<int>(p.size());
    ++r.attempts;
    fresh.clear();
    bool taken = false;
    const auto t_move = Clock::now();
    ShorteningResult::MoveStats* kind = &r.pulls;
    if (r.attempts == 1 && n >= 3) {
      // The whole path as one straight motion.
      kind = &r.whole;
      taken = try_span(0, n - 1);
    } else {
      // Shortcuts and pulls half each; a shortcut's span log-uniform in
      // [2, n - 1] (short spans straighten zig-zags, long ones cut corners).
      int len = 0;
      if (n >= 3 && unit(rng) < 0.5) {
        const double span = std::exp(std::log(2.0) + unit(rng) * (std::log(n - 1.0) - std::log(2.0)));
        len = std::clamp(static_cast<int>(std::lround(span)), 2, n - 1);
      }
      if (len > 0) {
        // A shortcut: the span from waypoint i to j (j >= i + 2) at a uniform
        // place; each end moves into its piece with probability 1/2.
        const int i = std::min(n - 1 - len, static_cast<int>(unit(rng) * (n - len)));
        const int j = i + len;
        kind = len <= kShortSpan ? &r.short_cuts : &r.long_cuts;
        const bool inner_a = unit(rng) < 0.5, inner_b = unit(rng) < 0.5;
        const double fa = unit(rng), fb = unit(rng);
        if (inner_a && fa > 0.0) fresh.push_back(at(i) + fa * (at(i + 1) - at(i)));
        if (inner_b && fb > 0.0) fresh.push_back(at(j - 1) + fb * (at(j) - at(j - 1)));
        inner_first = inner_a && fa > 0.0;
        inner_last = inner_b && fb > 0.0;
        taken = try_span(i, j);
        inner_first = inner_last = false;
      } else {
        // A pull: a waypoint (or a point inside a piece, which is then split)
        // moves so that its end-point goes toward the chord of its neighbours'
        // end-points (what straightens a zig-zag or a bulge of the end-point's
        // trace), and its joints toward their midpoint in the null space.
        const int w = std::min(n - 2, static_cast<int>(unit(rng) * (n - 1)));
        const double f = unit(rng);
        const bool split = n < 3 || w + 1 > n - 2 || unit(rng) < 0.5;
        const int i = w, j = split ? w + 1 : w + 2;
        const Eigen::VectorXd q0 = split ? Eigen::VectorXd(at(w) + f * (at(w + 1) - at(w))) : at(w + 1);
        const Eigen::Vector3d pa = tips[static_cast<size_t>(i)], pb = tips[static_cast<size_t>(j)];
        const Eigen::Vector3d pq = tip(arms, q0, ws);  // ws.data: q0's positions, for the pull
        const double alpha = 0.2 + 0.8 * unit(rng), beta = unit(rng) < 0.5 ? 0.0 : unit(rng);
        pull(arms, q0, alpha * (closest_on_segment(pq, pa, pb, planar) - pq), 0.5 * (at(i) + at(j)), beta, ws);
        Eigen::VectorXd q1 = q0 + ws.dq;
        for (int k = 0; k < arms.dof(); ++k)
          if (const auto& lim = chain.link(k).limits) q1[k] = std::clamp(q1[k], lim->lower, lim->upper);
        if (q1.allFinite()) {
          fresh.push_back(std::move(q1));
          taken = try_span(i, j);
        }
      }
    }
    ++kind->attempts;
    kind->time_ms += detail::ms_since(t_move);
    if (taken) {
      ++r.accepted;
      objective -= gain;
      ++kind->accepted;
      kind->gain += gain;
    }
  }
  // A piece check that the deadline stopped rejected its move; the moves
  // taken passed their checks in full.
  cut = cut || deadline.expired();
  if (r.accepted > 0) {
    r.objective_after = r.end_length_after = 0.0;
    for (size_t w = 0; w < cost.size(); ++w) r.objective_after += cost[w], r.end_length_after += end[w];
    r.joint_length_after = joint_path_length(r.path);
  }
  if (cut) return finish(ShorteningStatus::TimeLimit);
  if (near_bound()) return finish(ShorteningStatus::NearBound);
  return finish(r.accepted == 0 ? ShorteningStatus::Unchanged : ShorteningStatus::Shortened);
}

}  // namespace varm
