#include "varm/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "varm/kinematics.hpp"

namespace varm {

double motion_bound(const VirtualArms& arms, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) {
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  // reach: the longest distance from joint k to any point of the links beyond it.
  double reach = 0.0, bound = 0.0;
  for (int k = m - 1; k >= 0; --k) {
    const LinkSpec& link = chain.link(k);
    reach += link.length;
    if (k + 1 < m) reach += chain.link(k + 1).origin.translation().norm();
    const double dq = std::abs(qb[k] - qa[k]);
    if (link.joint == JointType::Revolute) {
      bound += reach * dq;
    } else {
      bound += dq;
      reach += std::max(std::abs(qa[k]), std::abs(qb[k]));
    }
  }
  return bound;
}

double configuration_clearance(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& q,
                               const PathCheckOptions& options, KinematicsData& data) {
  compute_positions(arms, q, data);
  return clearance(arms, obstacles, data, options.collision);
}

PieceCheckResult check_piece(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& a,
                             const Eigen::VectorXd& b, double clearance_a, const PathCheckOptions& options,
                             bool stop_at_failure, KinematicsData& data, Eigen::VectorXd& q) {
  PieceCheckResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.collision_free = true;
  // Conservative advancement: from a configuration of clearance c, the next
  // check is max(resolution, (c - resolution) / 2) of point motion further;
  // both links of a pair may move, hence the half.
  const double res = options.resolution;
  const double bound = motion_bound(arms, a, b);
  double s = 0.0, c = clearance_a;
  while (s < 1.0) {
    const double motion = std::max(res, 0.5 * (c - res));
    s = bound > 0 ? std::min(1.0, s + motion / bound) : 1.0;
    if (s < 1.0) {
      q = a + (b - a) * s;
      c = configuration_clearance(arms, obstacles, q, options, data);
    } else {
      c = configuration_clearance(arms, obstacles, b, options, data);
    }
    ++r.checks;
    r.min_clearance = std::min(r.min_clearance, c);
    if (c > res) {
      if (r.collision_free) r.last_free = s;
    } else {
      r.collision_free = false;
      if (stop_at_failure) break;
    }
  }
  r.end_clearance = c;
  return r;
}

PathCheckResult check_path(const VirtualArms& arms, const Obstacles& obstacles,
                           const std::vector<Eigen::VectorXd>& path,
                           const PathCheckOptions& options) {
  PathCheckResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  if (path.empty()) return r;
  KinematicsData data(arms);
  Eigen::VectorXd q(arms.dof());
  auto check = [&](const Eigen::VectorXd& config) {
    ++r.checks;
    if (!config.allFinite()) {
      r.min_clearance = r.min_clearance_last = -std::numeric_limits<double>::infinity();
      return false;
    }
    const double c = configuration_clearance(arms, obstacles, config, options, data);
    r.min_clearance_last = c;
    r.min_clearance = std::min(r.min_clearance, c);
    return c > options.resolution;
  };
  r.collision_free = check(path[0]);
  if (!r.collision_free) r.first_bad_piece = 0;
  for (size_t w = 0; w + 1 < path.size(); ++w) {
    const Eigen::VectorXd& a = path[w];
    const Eigen::VectorXd& b = path[w + 1];
    if (!a.allFinite() || !b.allFinite()) {
      check(b);
      if (r.collision_free) r.first_bad_piece = static_cast<int>(w);
      r.collision_free = false;
      continue;
    }
    const PieceCheckResult p = check_piece(arms, obstacles, a, b, r.min_clearance_last, options, false, data, q);
    r.checks += p.checks;
    r.min_clearance = std::min(r.min_clearance, p.min_clearance);
    r.min_clearance_last = p.end_clearance;
    if (!p.collision_free && r.collision_free) {
      r.collision_free = false;
      r.first_bad_piece = static_cast<int>(w);
    }
  }
  return r;
}

}  // namespace varm
