#include "varm/planning/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

using CheckClock = std::chrono::steady_clock;

bool has_deadline(const PathCheckOptions& o) { return o.deadline != CheckClock::time_point::max(); }

}  // namespace

double min_check_resolution(const VirtualArms& arms) {
  const Chain& chain = arms.chain();
  double size = 0.0;
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& link = chain.link(k);
    size += link.length + link.origin.translation().norm();
    if (k + 1 == chain.dof()) size += chain.tip().translation().norm();
    if (link.joint == JointType::Prismatic && link.limits)
      size += std::max(std::abs(link.limits->lower), std::abs(link.limits->upper));
  }
  return 1e-9 * std::max(size, 1.0);
}

std::string describe_nearest(const PathCheckResult& r) {
  const Clearance& n = r.nearest;
  if (n.link < 0) return "";
  if (n.obstacle >= 0) return "link " + std::to_string(n.link + 1) + " to obstacles[" + std::to_string(n.obstacle + 1) + "]";
  if (n.other_link >= 0)
    return "links " + std::to_string(std::min(n.link, n.other_link) + 1) + " and " +
           std::to_string(std::max(n.link, n.other_link) + 1);
  return "";
}

double motion_bound(const VirtualArms& arms, const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) {
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  // reach: the longest distance from joint k to any point of the links beyond it.
  double reach = 0.0, bound = 0.0;
  for (int k = m - 1; k >= 0; --k) {
    const LinkSpec& link = chain.link(k);
    reach += link.length;
    reach += (k + 1 < m ? chain.link(k + 1).origin : chain.tip()).translation().norm();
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

Clearance configuration_nearest(const VirtualArms& arms, const Obstacles& obstacles, const Eigen::VectorXd& q,
                                const PathCheckOptions& options, KinematicsData& data) {
  compute_positions(arms, q, data);
  return arm_clearance(arms, obstacles, data, options.collision);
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
  // A resolution below what the arm's size allows is raised to it (stricter, never looser).
  const double res = std::max(options.resolution, min_check_resolution(arms));
  const double bound = motion_bound(arms, a, b);
  const bool timed = has_deadline(options);
  double s = 0.0, c = clearance_a;
  while (s < 1.0) {
    const double motion = std::max(res, 0.5 * (c - res));
    double next = bound > 0 ? std::min(1.0, s + motion / bound) : 1.0;
    if (!(next > s)) next = std::nextafter(s, 2.0);  // the step fell below the rounding of s
    s = next;
    if (s < 1.0) q = a + (b - a) * s;
    const Clearance near = configuration_nearest(arms, obstacles, s < 1.0 ? q : b, options, data);
    c = near.distance;
    ++r.checks;
    if (c < r.min_clearance) {
      r.min_clearance = c;
      r.nearest = near;
      r.nearest_s = s;
    }
    if (c > res) {
      if (r.collision_free) r.last_free = s;
    } else {
      r.collision_free = false;
      if (stop_at_failure) break;
    }
    if (timed && s < 1.0 && r.checks % kClockEvery == 0 && CheckClock::now() >= options.deadline) {
      r.timed_out = true;
      r.collision_free = false;
      break;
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
  const double res = std::max(options.resolution, min_check_resolution(arms));  // as check_piece's
  auto check = [&](const Eigen::VectorXd& config, double at) {
    ++r.checks;
    if (!config.allFinite()) {
      r.min_clearance = r.min_clearance_last = -std::numeric_limits<double>::infinity();
      r.nearest = Clearance();
      r.nearest_at = at;
      return false;
    }
    const Clearance near = configuration_nearest(arms, obstacles, config, options, data);
    r.min_clearance_last = near.distance;
    if (near.distance < r.min_clearance || r.nearest_at < 0) {
      r.min_clearance = std::min(r.min_clearance, near.distance);
      r.nearest = near;
      r.nearest_at = at;
    }
    return near.distance > res;
  };
  r.collision_free = check(path[0], 0.0);
  if (!r.collision_free) r.first_bad_piece = 0;
  const bool timed = has_deadline(options);
  int unclocked = 1;  // samples since the clock was last read
  for (size_t w = 0; w + 1 < path.size(); ++w) {
    if (timed && unclocked >= kClockEvery) {
      unclocked = 0;
      if (CheckClock::now() >= options.deadline) {
        r.timed_out = true;
        r.collision_free = false;
        break;
      }
    }
    const Eigen::VectorXd& a = path[w];
    const Eigen::VectorXd& b = path[w + 1];
    if (!a.allFinite() || !b.allFinite()) {
      check(b, static_cast<double>(w + 1));
      ++unclocked;
      if (r.first_bad_piece < 0) r.first_bad_piece = static_cast<int>(w);
      r.collision_free = false;
      continue;
    }
    const PieceCheckResult p = check_piece(arms, obstacles, a, b, r.min_clearance_last, options, false, data, q);
    r.checks += p.checks;
    unclocked += p.checks;
    if (p.min_clearance < r.min_clearance) {
      r.min_clearance = p.min_clearance;
      r.nearest = p.nearest;
      r.nearest_at = static_cast<double>(w) + p.nearest_s;
    }
    r.min_clearance_last = p.end_clearance;
    const bool failed = !(p.min_clearance > res);  // a sample that collides, not the deadline
    if (failed && r.first_bad_piece < 0) r.first_bad_piece = static_cast<int>(w);
    if (!p.collision_free) r.collision_free = false;
    if (p.timed_out) {
      r.timed_out = true;
      break;
    }
  }
  return r;
}

}  // namespace varm
