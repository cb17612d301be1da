#include "varm/path_shortening.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

#include "varm/error.hpp"
#include "varm/kinematics.hpp"
#include "varm/path_metrics.hpp"

namespace varm {
namespace {

using Clock = std::chrono::steady_clock;

void require(bool ok, const char* name, const std::string& expected, double found) {
  if (!ok) throw InputError(std::string("shortening.") + name, expected, format_number(found));
}

// Buffers of the shortcut attempts, sized once.
struct Workspace {
  explicit Workspace(const VirtualArms& arms) : data(arms), q(arms.dof()), qa(arms.dof()), qb(arms.dof()) {}
  KinematicsData data;
  Eigen::VectorXd q, qa, qb;
};

// End-point trace plus the weighted joint length of the piece a -> b.
double piece_objective(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                       const ShorteningOptions& o, Workspace& ws, double* end_length = nullptr) {
  const double e = end_point_piece_length(arms, a, b, o.spacing, ws.data, ws.q);
  if (end_length) *end_length = e;
  return e + o.joint_weight * (b - a).norm();
}

// Whether the piece a -> b passes check_path's piece check.
bool piece_passes(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& a,
                  const Eigen::VectorXd& b, const ShorteningOptions& o, Workspace& ws) {
  const double ca = configuration_clearance(arms, obstacles, a, o.check, ws.data);
  if (!(ca > o.check.resolution)) return false;
  return check_piece(arms, obstacles, a, b, ca, o.check, true, ws.data, ws.q).collision_free;
}

}  // namespace

void validate(const ShorteningOptions& o) {
  require(o.time_limit > 0 && std::isfinite(o.time_limit), "time_limit", "a positive number of seconds",
          o.time_limit);
  require(o.max_attempts >= 0, "max_attempts", "a non-negative count", o.max_attempts);
  require(o.joint_weight >= 0 && std::isfinite(o.joint_weight), "joint_weight", "a non-negative number",
          o.joint_weight);
  require(o.spacing > 0 && std::isfinite(o.spacing), "spacing", "a positive number", o.spacing);
  require(o.check.resolution > 0 && std::isfinite(o.check.resolution), "check.resolution", "a positive number",
          o.check.resolution);
}

std::string to_string(ShorteningStatus s) {
  switch (s) {
    case ShorteningStatus::Shortened: return "shortened";
    case ShorteningStatus::Unchanged: return "unchanged";
    case ShorteningStatus::InputRejected: return "input_rejected";
  }
  return "unknown";
}

double shortening_objective(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path,
                            const ShorteningOptions& options) {
  Workspace ws(arms);
  double j = 0.0;
  for (size_t w = 0; w + 1 < path.size(); ++w) j += piece_objective(arms, path[w], path[w + 1], options, ws);
  return j;
}

ShorteningResult shorten_path(const VirtualArms& arms, const Obstacles& obstacles,
                              const std::vector<Eigen::VectorXd>& path, const ShorteningOptions& o) {
  const auto t0 = Clock::now();
  validate(o);
  for (size_t w = 0; w < path.size(); ++w)
    if (path[w].size() != arms.dof())
      throw InputError("path[" + std::to_string(w + 1) + "]", std::to_string(arms.dof()) + " joint values",
                       std::to_string(path[w].size()));
  ShorteningResult r;
  r.path = path;
  auto finish = [&](ShorteningStatus s) {
    r.status = s;
    r.time_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    return r;
  };
  if (!check_path(arms, obstacles, path, o.check).collision_free) return finish(ShorteningStatus::InputRejected);

  Workspace ws(arms);
  std::vector<double> cost, end;  // per piece: objective and end-point trace
  for (size_t w = 0; w + 1 < path.size(); ++w) {
    double e = 0.0;
    cost.push_back(piece_objective(arms, path[w], path[w + 1], o, ws, &e));
    end.push_back(e);
  }
  for (size_t w = 0; w < cost.size(); ++w) r.objective_before += cost[w], r.end_length_before += end[w];
  r.objective_after = r.objective_before;
  r.end_length_after = r.end_length_before;
  if (path.size() < 3) return finish(ShorteningStatus::Unchanged);

  std::mt19937 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.time_limit));
  std::vector<Eigen::VectorXd>& p = r.path;
  std::vector<Eigen::VectorXd> fresh;  // the new waypoints of a span, between its ends
  std::vector<double> fresh_cost, fresh_end;
  fresh.reserve(2);
  while (r.attempts < o.max_attempts && Clock::now() < deadline && p.size() >= 3) {
    const int n = static_cast<int>(p.size());
    // The span from waypoint i to waypoint j (j >= i + 2) is replaced. The
    // first attempt is the whole path; then a span length log-uniform in
    // [2, n - 1] (short spans straighten zig-zags, long ones cut corners)
    // at a uniform place; each end moves into its piece with probability 1/2.
    int i = 0, j = n - 1;
    bool inner_a = false, inner_b = false;
    double fa = 0.0, fb = 0.0;
    if (r.attempts > 0) {
      const double span = std::exp(std::log(2.0) + unit(rng) * (std::log(n - 1.0) - std::log(2.0)));
      const int len = std::clamp(static_cast<int>(std::lround(span)), 2, n - 1);
      i = std::min(n - 1 - len, static_cast<int>(unit(rng) * (n - len)));
      j = i + len;
      inner_a = unit(rng) < 0.5;
      inner_b = unit(rng) < 0.5;
      fa = unit(rng);
      fb = unit(rng);
      inner_a = inner_a && fa > 0.0;
      inner_b = inner_b && fb > 0.0;
    }
    ++r.attempts;
    fresh.clear();
    if (inner_a) fresh.push_back(p[static_cast<size_t>(i)] + fa * (p[static_cast<size_t>(i) + 1] - p[static_cast<size_t>(i)]));
    if (inner_b) fresh.push_back(p[static_cast<size_t>(j) - 1] + fb * (p[static_cast<size_t>(j)] - p[static_cast<size_t>(j) - 1]));
    double old_cost = 0.0;
    for (int w = i; w < j; ++w) old_cost += cost[static_cast<size_t>(w)];
    // The new pieces: p[i] -> fresh... -> p[j].
    fresh_cost.clear();
    fresh_end.clear();
    double new_cost = 0.0;
    const Eigen::VectorXd* from = &p[static_cast<size_t>(i)];
    for (size_t k = 0; k <= fresh.size() && new_cost < old_cost; ++k) {
      const Eigen::VectorXd& to = k < fresh.size() ? fresh[k] : p[static_cast<size_t>(j)];
      double e = 0.0;
      fresh_cost.push_back(piece_objective(arms, *from, to, o, ws, &e));
      fresh_end.push_back(e);
      new_cost += fresh_cost.back();
      from = &to;
    }
    // Only a clear gain counts (rounding must not let J creep up).
    if (!(new_cost < old_cost - 1e-12 * (1.0 + old_cost))) continue;
    bool ok = true;
    from = &p[static_cast<size_t>(i)];
    for (size_t k = 0; k <= fresh.size() && ok; ++k) {
      const Eigen::VectorXd& to = k < fresh.size() ? fresh[k] : p[static_cast<size_t>(j)];
      ok = piece_passes(arms, obstacles, *from, to, o, ws);
      from = &to;
    }
    if (!ok) continue;
    // Take it: waypoints i+1 .. j-1 give way to `fresh`.
    const auto first = static_cast<std::ptrdiff_t>(i) + 1, last = static_cast<std::ptrdiff_t>(j);
    p.erase(p.begin() + first, p.begin() + last);
    p.insert(p.begin() + first, fresh.begin(), fresh.end());
    cost.erase(cost.begin() + i, cost.begin() + j);
    cost.insert(cost.begin() + i, fresh_cost.begin(), fresh_cost.end());
    end.erase(end.begin() + i, end.begin() + j);
    end.insert(end.begin() + i, fresh_end.begin(), fresh_end.end());
    ++r.accepted;
  }
  if (r.accepted == 0) return finish(ShorteningStatus::Unchanged);
  r.objective_after = r.end_length_after = 0.0;
  for (size_t w = 0; w < cost.size(); ++w) r.objective_after += cost[w], r.end_length_after += end[w];
  return finish(ShorteningStatus::Shortened);
}

}  // namespace varm
