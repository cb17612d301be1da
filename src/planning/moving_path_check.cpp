#include "varm/planning/moving_path_check.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <vector>

#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kMpcInf = std::numeric_limits<double>::infinity();

// The measure of the motion that bounds how fast the clearance can change:
//   M(t) = k G(t) + F(t),
// G the arm's motion bound accumulated along the samples (motion_bound of
// each straight piece, spread linearly over its time: the bound of a part of
// a piece is at most its fraction of the piece's), F(t) = the integral of
// the largest obstacle speed max_i |v_i| (piecewise constant between the
// paths' break times), k = 2 when link pairs are checked (both links move)
// and 1 otherwise. Between two times a point of the arm moves at most
// G(t1) - G(t0), an obstacle at most F(t1) - F(t0), so a link-obstacle
// distance changes by at most G + F and a link-link one by at most 2 G:
// the clearance c is 1-Lipschitz in M.
struct MpcMeasure {
  const Eigen::Ref<const Eigen::VectorXd>& t;
  std::vector<double> arm_rate;  // per piece j: k B_j / (t_{j+1} - t_j)
  std::vector<double> breaks;    // sorted: 0 and every path time
  std::vector<double> speed;     // speed[b + 1]: the largest obstacle speed on (breaks[b], breaks[b+1]); [0] before breaks[0]

  double obstacle_speed(int b) const { return speed[static_cast<size_t>(b + 1)]; }
};

// Where the advancement is: time tau, the arm's piece j (t_j <= tau <= t_{j+1}),
// the obstacles' piece b (breaks[b] <= tau < breaks[b+1], -1 before breaks[0]).
struct MpcCursor {
  double tau = 0.0;
  int j = 0;
  int b = -1;
};

int mpc_piece_of(const std::vector<double>& breaks, double tau) {
  return static_cast<int>(std::upper_bound(breaks.begin(), breaks.end(), tau) - breaks.begin()) - 1;
}

// Advances `c` by at most `budget` of M (to the motion's end at most); returns the M used.
double mpc_advance(const MpcMeasure& m, MpcCursor& c, double budget) {
  const int last = static_cast<int>(m.t.size()) - 1;
  const double start = c.tau;
  double used = 0.0;
  while (c.j < last) {
    const double piece_end = m.t[c.j + 1];
    const size_t nb = m.breaks.size();
    const double end = c.b + 1 < static_cast<int>(nb) ? std::min(piece_end, m.breaks[static_cast<size_t>(c.b + 1)]) : piece_end;
    const double rate = m.arm_rate[static_cast<size_t>(c.j)] + m.obstacle_speed(c.b);
    const double need = rate * (end - c.tau);
    if (need <= budget - used) {
      used += need;
      c.tau = end;
    } else {
      double next = c.tau + (budget - used) / rate;
      if (!(next > start)) next = std::nextafter(start, kMpcInf);  // below the rounding of tau: one ulp
      next = std::min(next, end);
      used += rate * (next - c.tau);
      c.tau = next;
      if (c.tau < end) return used;
    }
    if (c.tau >= piece_end && c.j < last) ++c.j;
    while (c.b + 1 < static_cast<int>(nb) && c.tau >= m.breaks[static_cast<size_t>(c.b + 1)]) ++c.b;
    if (used >= budget && c.tau > start) return used;
  }
  return used;
}

}  // namespace

MovingCheckResult check_moving_motion(const VirtualArms& arms, const World& world, const ObstacleMotions& motions,
                                      const Eigen::Ref<const Eigen::VectorXd>& t,
                                      const Eigen::Ref<const Eigen::MatrixXd>& q, const PathCheckOptions& options,
                                      const Deadline& deadline) {
  const int m = arms.dof();
  const int S = static_cast<int>(t.size());
  assert(S >= 1 && q.rows() == m && q.cols() == S);
  (void)m;
  MovingCheckResult r;
  r.min_clearance = r.clearance_at_time = kMpcInf;
  r.time = S > 0 ? t[0] : 0.0;
  if (S < 1) return r;
  // Times that do not increase or are not finite, configurations not finite: no motion to certify.
  bool valid = t.allFinite() && q.allFinite();
  for (int s = 1; s < S && valid; ++s) valid = t[s] > t[s - 1];
  if (!valid) {
    r.min_clearance = r.clearance_at_time = -kMpcInf;
    return r;
  }

  // Own copies of the obstacles, placed at each checked time.
  const bool spatial = world.spatial();
  Shapes shapes = spatial ? world.shapes() : Shapes();
  Obstacles obstacles = spatial ? Obstacles() : world.obstacles();
  const World here = spatial ? World(world.model(), shapes) : World(obstacles, world.collision());
  WorldData data(here);
  KinematicsData kin(arms);
  const bool self_pairs = spatial ? !world.model().self_pairs().empty() : world.collision().self_collision;
  const double k = self_pairs ? 2.0 : 1.0;

  MpcMeasure measure{t, {}, {}, {}};
  measure.arm_rate.resize(static_cast<size_t>(std::max(S - 1, 0)));
  for (int s = 0; s + 1 < S; ++s) {
    const Eigen::VectorXd qa = q.col(s), qb = q.col(s + 1);
    measure.arm_rate[static_cast<size_t>(s)] = k * motion_bound(arms, world, qa, qb) / (t[s + 1] - t[s]);
  }
  measure.breaks.push_back(0.0);
  for (int i = 0; i < motions.size(); ++i)
    if (motions[i].kind == MotionKind::Path)
      measure.breaks.insert(measure.breaks.end(), motions[i].times.begin(), motions[i].times.end());
  std::sort(measure.breaks.begin(), measure.breaks.end());
  measure.breaks.erase(std::unique(measure.breaks.begin(), measure.breaks.end()), measure.breaks.end());
  const size_t nb = measure.breaks.size();
  measure.speed.assign(nb + 1, 0.0);
  for (size_t b = 0; b <= nb; ++b) {
    // A time inside the piece: velocity_at is constant there.
    const double tau = b == 0 ? measure.breaks[0] - 1.0
                              : (b == nb ? measure.breaks[nb - 1] + 1.0 : 0.5 * (measure.breaks[b - 1] + measure.breaks[b]));
    double v = 0.0;
    for (int i = 0; i < motions.size(); ++i) v = std::max(v, motions[i].velocity_at(tau).norm());
    measure.speed[b] = v;
  }

  const double res = std::max(options.resolution, min_check_resolution(arms));
  Eigen::VectorXd config(arms.dof());
  auto clearance_at = [&](const MpcCursor& c) {
    const int j = c.j;
    if (c.tau <= t[j] || j + 1 >= S) {
      config = q.col(j);
    } else if (c.tau >= t[j + 1]) {
      config = q.col(j + 1);
    } else {
      const double f = (c.tau - t[j]) / (t[j + 1] - t[j]);
      config = q.col(j) + f * (q.col(j + 1) - q.col(j));
    }
    if (spatial)
      motions.place(c.tau, world.shapes(), shapes);
    else
      motions.place(c.tau, world.obstacles(), obstacles);
    compute_positions(arms, config, kin);
    ++r.checks;
    return arm_nearest(arms, here, kin, data);
  };

  MpcCursor cursor;
  cursor.tau = t[0];
  cursor.b = mpc_piece_of(measure.breaks, cursor.tau);
  ArmClearance near = clearance_at(cursor);
  double c = near.distance;
  r.min_clearance = r.clearance_at_time = c;
  r.nearest = near;
  r.time = cursor.tau;
  // Nothing to collide with (no obstacle, no link pair): so at every time.
  if (!std::isfinite(c)) {
    r.collision_free = c > 0;
    return r;
  }
  const double end = t[S - 1];
  while (cursor.tau < end) {
    if (r.checks % kClockEvery == 0 && deadline.expired()) {
      r.timed_out = true;
      r.collision_free = false;
      return r;
    }
    // Conservative advancement: from clearance c, at most c - U + res of M
    // further (U the smallest clearance so far, c >= U): no time in between
    // has a clearance below U - res.
    const double budget = c - r.clearance_at_time + res;
    const double used = mpc_advance(measure, cursor, budget);
    near = clearance_at(cursor);
    const double c_next = near.distance;
    // The least clearance between the two samples: the clearance falls at
    // most at rate 1 in M from either end (a tent), never below
    // (c + c_next - used) / 2, and the samples' own values are bounds too.
    const double low = std::min({c, c_next, 0.5 * (c + c_next - used)});
    if (c_next < r.clearance_at_time) {
      r.clearance_at_time = c_next;
      r.nearest = near;
      r.time = cursor.tau;
    }
    r.min_clearance = std::min(r.min_clearance, low);
    c = c_next;
  }
  r.collision_free = r.min_clearance > 0;
  return r;
}

}  // namespace varm
