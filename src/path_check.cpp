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
    compute_positions(arms, config, data);
    const double c = clearance(arms, obstacles, data, options.collision);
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
    // Conservative advancement: from a configuration of clearance c, the next
    // check is max(resolution, (c - resolution) / 2) of point motion further;
    // both links of a pair may move, hence the half.
    const double bound = motion_bound(arms, a, b);
    double s = 0.0, c = r.min_clearance_last;
    while (s < 1.0) {
      const double motion = std::max(options.resolution, 0.5 * (c - options.resolution));
      s = bound > 0 ? std::min(1.0, s + motion / bound) : 1.0;
      q = a + (b - a) * s;
      const bool ok = check(q);
      c = r.min_clearance_last;
      if (!ok && r.collision_free) {
        r.collision_free = false;
        r.first_bad_piece = static_cast<int>(w);
      }
    }
  }
  return r;
}

}  // namespace varm
