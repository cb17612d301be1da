#include "varm/trajectory/path_blend.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace varm {

namespace {

// Below this turn (rad) a corner is no corner: the pieces join without a blend or a stop.
constexpr double kBlendStraightTurn = 1e-12;
// Above pi minus this a corner is a reversal: never blended.
constexpr double kBlendReversalMargin = 1e-6;

}  // namespace

BlendedPath::BlendedPath(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<double>& deviation) {
  assert(!waypoints.empty());
  dim_ = static_cast<int>(waypoints.front().size());
  const int n = static_cast<int>(waypoints.size());
  waypoint_s_.assign(n, 0.0);
  deviation_.assign(std::max(0, n - 2), 0.0);
  if (n == 1) return;
  std::vector<Eigen::VectorXd> dir(n - 1);
  std::vector<double> len(n - 1);
  for (int j = 0; j + 1 < n; ++j) {
    const Eigen::VectorXd d = waypoints[j + 1] - waypoints[j];
    len[j] = d.norm();
    assert(len[j] > 0);
    dir[j] = d / len[j];
  }
  // Per corner i (1..n-2): the blend's reach l along each piece (0: none),
  // whether the path stops there, and the arc.
  std::vector<double> reach(n, 0.0);
  std::vector<char> stop(n, 0), blended(n, 0);
  std::vector<PathPiece> arcs(n);
  for (int i = 1; i + 1 < n; ++i) {
    const Eigen::VectorXd& y1 = dir[i - 1];
    const Eigen::VectorXd& y2 = dir[i];
    const double turn = 2.0 * std::atan2((y2 - y1).norm(), (y2 + y1).norm());
    if (turn < kBlendStraightTurn) continue;  // straight on
    const double asked = deviation.empty() ? 0.0 : deviation[i - 1];
    if (!(asked > 0) || turn > EIGEN_PI - kBlendReversalMargin) {
      stop[i] = 1;
      continue;
    }
    // Toward the center (and the blend's nearest point to the corner).
    const Eigen::VectorXd w = (y2 - y1).normalized();
    const double winf = w.cwiseAbs().maxCoeff();
    // d = l tan(alpha / 4) (Euclidean) with d |w|_inf <= asked.
    double l = asked / winf / std::tan(0.25 * turn);
    l = std::min({l, 0.5 * len[i - 1], 0.5 * len[i]});
    const double r = l / std::tan(0.5 * turn);
    if (!(r > 1e-9 * std::max(len[i - 1], len[i]))) {
      stop[i] = 1;
      continue;
    }
    reach[i] = l;
    blended[i] = 1;
    deviation_[i - 1] = std::min(asked, l * std::tan(0.25 * turn) * winf);
    PathPiece& a = arcs[i];
    a.kind = PathPiece::Kind::Arc;
    a.radius = r;
    a.angle = turn;
    a.length = r * turn;
    a.corner = i;
    a.start = waypoints[i] - l * y1;
    a.y = y1;
    a.x = -(y2 - y1.dot(y2) * y1).normalized();
    a.center = a.start - r * a.x;
  }
  double s = 0.0;
  bool next_stops = true;  // the path starts at rest
  for (int j = 0; j + 1 < n; ++j) {
    const double line = len[j] - reach[j] - reach[j + 1];
    if (line > 1e-12 * len[j] || (reach[j] == 0 && reach[j + 1] == 0)) {
      PathPiece p;
      p.kind = PathPiece::Kind::Line;
      p.s0 = s;
      p.length = std::max(line, 0.0);
      p.stop_before = next_stops;
      p.dir = dir[j];
      p.start = reach[j] > 0 ? Eigen::VectorXd(waypoints[j] + reach[j] * dir[j]) : waypoints[j];
      p.end = reach[j + 1] > 0 ? Eigen::VectorXd(waypoints[j + 1] - reach[j + 1] * dir[j]) : waypoints[j + 1];
      if (p.length > 0) {
        pieces_.push_back(p);
        s += p.length;
        next_stops = false;
      }
    }
    if (j + 1 < n - 1) {
      const int i = j + 1;
      if (blended[i]) {
        PathPiece a = arcs[i];
        a.s0 = s;
        a.stop_before = next_stops;
        pieces_.push_back(a);
        waypoint_s_[i] = s + 0.5 * a.length;
        s += a.length;
        next_stops = false;
      } else {
        waypoint_s_[i] = s;
        if (stop[i]) next_stops = true;
      }
    }
  }
  length_ = s;
  waypoint_s_[n - 1] = s;
}

int BlendedPath::piece_at(double s) const {
  // The last piece whose start is below s (the earlier one at a junction).
  int lo = 0, hi = static_cast<int>(pieces_.size()) - 1;
  while (lo < hi) {
    const int mid = (lo + hi + 1) / 2;
    if (pieces_[mid].s0 < s)
      lo = mid;
    else
      hi = mid - 1;
  }
  return lo;
}

void BlendedPath::position(int piece, double s, Eigen::Ref<Eigen::VectorXd> q) const {
  const PathPiece& p = pieces_[piece];
  const double u = std::clamp(s - p.s0, 0.0, p.length);
  if (p.kind == PathPiece::Kind::Line) {
    q = p.start + (u / p.length) * (p.end - p.start);
  } else {
    const double th = u / p.radius, sh = std::sin(0.5 * th);
    // c + r (x cos th + y sin th), from the start: cos th - 1 = -2 sin^2(th / 2).
    q = p.start + p.radius * (-2.0 * sh * sh * p.x + std::sin(th) * p.y);
  }
}

void BlendedPath::evaluate(int piece, double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                           Eigen::Ref<Eigen::VectorXd> ddq) const {
  const PathPiece& p = pieces_[piece];
  position(piece, s, q);
  if (p.kind == PathPiece::Kind::Line) {
    dq = p.dir;
    ddq.setZero();
  } else {
    const double th = std::clamp(s - p.s0, 0.0, p.length) / p.radius;
    const double c = std::cos(th), sn = std::sin(th);
    dq = c * p.y - sn * p.x;
    ddq = (-1.0 / p.radius) * (c * p.x + sn * p.y);
  }
}

}  // namespace varm
