#include "varm/planning/path_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "varm/error.hpp"
#include "varm/interrupt.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/world.hpp"

namespace varm {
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

namespace {

std::string describe_nearest_of(const ArmClearance& n) {
  if (n.link < 0) return "";
  if (n.obstacle >= 0) return "link " + std::to_string(n.link + 1) + " to obstacles[" + std::to_string(n.obstacle + 1) + "]";
  if (n.other_link >= 0)
    return "links " + std::to_string(std::min(n.link, n.other_link) + 1) + " and " +
           std::to_string(std::max(n.link, n.other_link) + 1);
  return "";
}

}  // namespace

std::string describe_nearest(const PathCheckResult& r) { return describe_nearest_of(r.nearest); }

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

JointRounding joint_rounding(const VirtualArms& arms, const Eigen::VectorXd& q) {
  // motion_bound's sum_k |dq_k| R_k with dq_k half the spacing at q_k (the
  // reach beyond a prismatic joint grows by its value, as there).
  const Chain& chain = arms.chain();
  JointRounding r;
  double reach = 0.0, most = -1.0;
  for (int k = std::min<int>(chain.dof(), static_cast<int>(q.size())) - 1; k >= 0; --k) {
    const LinkSpec& link = chain.link(k);
    reach += link.length + (k + 1 < chain.dof() ? chain.link(k + 1).origin : chain.tip()).translation().norm();
    const bool revolute = link.joint == JointType::Revolute;
    const double x = std::abs(q[k]) + (revolute && !link.limits ? 2 * EIGEN_PI : 0.0);
    const double spacing = std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
    const double motion = 0.5 * spacing * (revolute ? reach : 1.0);
    if (!revolute) reach += std::abs(q[k]);
    r.motion += motion;
    if (motion > most) {
      most = motion;
      r.joint = k;
      r.spacing = spacing;
      r.value = q[k];
    }
  }
  return r;
}

StartPrecision start_precision(const VirtualArms& arms, const Eigen::VectorXd& start, double tolerance) {
  StartPrecision p;
  if (start.size() != arms.dof() || !start.allFinite()) return p;  // the planners' own checks say so
  const JointRounding r = joint_rounding(arms, start);
  if (r.motion < tolerance) return p;
  p.ok = false;
  const bool angle = arms.chain().link(r.joint).joint == JointType::Revolute;
  const char* unit = angle ? "rad" : "m";
  p.expected = "joint values whose rounding moves the end-point at most the goal tolerance (" +
               format_length(tolerance) + ")";
  p.found = "start[" + std::to_string(r.joint + 1) + "] = " + format_number(r.value) + " " + unit +
            ", where doubles are " + format_number(r.spacing) + " " + unit + " apart: rounding there (in every step" +
            (angle && !arms.chain().link(r.joint).limits ? ", and in wrapping the joint to [-pi, pi] and back" : "") +
            ") may move the end-point " + format_length(r.motion);
  return p;
}

double motion_bound(const VirtualArms& arms, const ArmCollisionModel& model, const Eigen::VectorXd& qa,
                    const Eigen::VectorXd& qb) {
  // Along q(s) = qa + s (qb - qa), a point p fixed to link j moves with
  //   dp/ds = sum_{k <= j} dq_k (z_k x (p - o_k))   (revolute joint k, unit axis z_k through o_k)
  //         + sum_{k <= j} dq_k z_k                 (prismatic joint k),
  // so |p(1) - p(0)| <= sum_k |dq_k| max_s |p - o_k| (revolute) + |dq_k| (prismatic):
  // |z x v| <= |v| (the distance from the axis is at most that from o_k).
  // By the triangle inequality along the chain,
  //   |p - o_k| <= sum_{i=k}^{j-1} |o_{i+1} - o_i| + |p - o_j|,
  // where |o_{i+1} - o_i| <= |segment_end(i)| + |q_{i+1}| (the slide of a
  // prismatic joint i+1; |q| <= max(|qa|, |qb|) on the piece, 0 for a
  // revolute one) and |p - o_j| <= link_reach(j) (p is a point of link j's
  // primitives, surface included: within its radius of an end-point's
  // convex hull). Hence R_k = max(link_reach(k), |segment_end(k)| + slide_{k+1} + R_{k+1}).
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  double reach = 0.0, bound = 0.0;
  for (int k = m - 1; k >= 0; --k) {
    if (k + 1 < m) {
      double beyond = model.segment_length(k) + reach;
      if (chain.link(k + 1).joint == JointType::Prismatic)
        beyond += std::max(std::abs(qa[k + 1]), std::abs(qb[k + 1]));
      reach = std::max(model.link_reach(k), beyond);
    } else {
      reach = model.link_reach(k);
    }
    const double dq = std::abs(qb[k] - qa[k]);
    bound += chain.link(k).joint == JointType::Revolute ? reach * dq : dq;
  }
  return bound;
}

namespace {

// What a check measures, planar or spatial: the nearest pair of a
// configuration and the motion bound of a piece.
struct PlanarCheckScene {
  const VirtualArms& arms;
  const Obstacles& obstacles;
  const CollisionOptions& collision;
  KinematicsData& data;
  ArmClearance nearest(const Eigen::VectorXd& q, double = std::numeric_limits<double>::infinity()) const {
    compute_positions(arms, q, data);
    return to_3d(arm_clearance(arms, obstacles, data, collision));
  }
  double cutoff(double, double, double) const { return std::numeric_limits<double>::infinity(); }
  double bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const { return motion_bound(arms, a, b); }
  // Arm-wide: max(res, (c - res) / 2) of motion of the arm's points.
  double step(double res, double c, double bound) const { return advance(res, c, bound); }
  double first_step(double res, double c, double bound) const { return advance(res, c, bound); }
  static double advance(double res, double c, double bound) {
    return bound > 0 ? std::max(res, 0.5 * (c - res)) / bound : std::numeric_limits<double>::infinity();
  }
};

struct SpatialCheckScene {
  const VirtualArms& arms;
  const ArmCollisionModel& model;
  const Shapes& shapes;
  KinematicsData& data;
  ArmCollisionData& work;
  // The nearest pair as configuration_nearest finds it (the same distance:
  // the least of the links'), leaving every link's clearance c_k in
  // work.link_clearance for step().
  // Below `cutoff` a link's clearance is exact; at or above it, cutoff
  // itself stands for it (a lower bound: a shorter step, never a longer one).
  ArmClearance nearest(const Eigen::VectorXd& q, double cutoff = std::numeric_limits<double>::infinity()) const {
    compute_positions(arms, q, data);
    link_clearances_3d(model, shapes, data, work, work.link_clearance, cutoff);
    int k_min = -1;
    double c_min = cutoff;
    for (int k = 0; k < model.num_links(); ++k) {
      if (!(work.link_clearance[k] < cutoff)) work.link_clearance[k] = cutoff;
      if (work.link_clearance[k] < c_min) {
        c_min = work.link_clearance[k];
        k_min = k;
      }
    }
    if (k_min >= 0) return work.nearest[static_cast<size_t>(k_min)];
    ArmClearance none;
    none.distance = cutoff;
    return none;
  }
  // The cutoff of a sample after a step of ds: a link (or pair) whose
  // clearances are >= res + 4 max_j B_j ds allows more than twice that step
  // (step(): (c + res) / L with L <= 2 max_j B_j), so it needs no exact value;
  // nor one above the piece's least clearance so far (which stays exact).
  double cutoff(double res, double ds, double least) const {
    const double most = work.link_bound.size() > 0 ? work.link_bound.maxCoeff() : 0.0;
    return std::max(least, res + 4.0 * most * ds);
  }
  // The arm-wide bound (for the first step, from the scalar clearance of a),
  // and each link's B_k into work.link_bound.
  double bound(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
    model.motion_bounds().compute(a, b, work.link_bound);
    return motion_bound(arms, model, a, b);
  }
  // The first step, from a's clearance c alone: every distance changes by at
  // most L = 2 bound per unit of s (a link pair: both links move), so
  // (c + res) / L (first_step_rule in check_piece_in).
  double first_step(double res, double c, double bound) const {
    return bound > 0 ? std::max(res, c + res) / (2.0 * bound) : std::numeric_limits<double>::infinity();
  }
  // Per-pair conservative advancement, after the first sample. Each distance
  // d(s) the check measures is Lipschitz in s with constant L on the piece:
  //   link k to the shapes: d moves with link k's points only, L = B_k;
  //   self pair i < j:      both links' points move, L = B_i + B_j.
  // Two consecutive samples s0 < s1 = s0 + ds, each checked above res
  // (d(s0) >= c0, d(s1) > res), bound d on [s0, s1] from both ends:
  //   d(s) >= max(c0 - L (s - s0), d(s1) - L (s1 - s)) >= (c0 + d(s1) - L ds) / 2,
  // the two lines meeting between them; that is > 0 when L ds <= c0 + res.
  // So each distance allows ds = (c0 + res) / L, the step is the least over
  // the link-shape and the pair distances (c0 the lower bounds
  // link_clearances_3d leaves: exact, or its cutoff), and a distance with
  // L = 0 allows any. max(res, .) only keeps the steps of a failing piece
  // (c0 <= res: rejected whatever follows) positive. This replaces
  // max(res, (c_k - res) / 2) / B_k per link (up to 2x longer steps away
  // from contact and 3x at c_k = 2 res; never a shorter one: c_ij >=
  // max(c_i, c_j) and B_i + B_j <= 2 max(B_i, B_j)).
  double step(double res, double, double) const {
    double ds = std::numeric_limits<double>::infinity();
    for (int k = 0; k < model.num_links(); ++k)
      if (work.link_bound[k] > 0)
        ds = std::min(ds, std::max(res, work.shape_clearance[k] + res) / work.link_bound[k]);
    Eigen::Index e = 0;
    for (const LinkPair& pair : model.self_pairs()) {
      const double l = work.link_bound[pair[0]] + work.link_bound[pair[1]];
      if (l > 0) ds = std::min(ds, std::max(res, work.pair_clearance[e] + res) / l);
      ++e;
    }
    return ds;
  }
};

template <typename Scene>
PieceCheckResult check_piece_in(const Scene& scene, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                double clearance_a, const PathCheckOptions& options, bool stop_at_failure,
                                Eigen::VectorXd& q, const Deadline& deadline, const PieceHandoff* handoff = nullptr) {
  PieceCheckResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  r.collision_free = true;
  // Conservative advancement. Planar: from a configuration of clearance c,
  // the next check is max(resolution, (c - resolution) / 2) of the arm's
  // point motion further (both links of a pair may move, hence the half).
  // Spatial: the first step from clearance_a with the arm-wide bound
  // (Scene::first_step), then each link-shape and link-pair distance with
  // its own motion bound (Scene::step, which gives the argument).
  // A resolution below what the arm's size allows is raised to it (stricter, never looser).
  const double res = std::max(options.resolution, min_check_resolution(scene.arms));
  const double bound = scene.bound(a, b);
  double s = 0.0, c = clearance_a;
  double ds = scene.first_step(res, c, bound);
  while (s < 1.0) {
    double next = std::min(1.0, s + ds);
    if (!(next > s)) next = std::nextafter(s, 2.0);  // the step fell below the rounding of s
    const double taken = next - s;
    s = next;
    if (s < 1.0) q = a + (b - a) * s;
    // b exact (its clearance starts the next piece), the others exact below the cutoff.
    const ArmClearance near = s < 1.0 ? scene.nearest(q, scene.cutoff(res, taken, r.min_clearance)) : scene.nearest(b);
    c = near.distance;
    ds = scene.step(res, c, bound);
    ++r.checks;
    if (c < r.min_clearance) {
      r.min_clearance = c;
      r.nearest = near;
      r.nearest_s = s;
    }
    if (c > res) {
      if (r.collision_free) r.last_free = s;
      if (handoff && s < 1.0 && r.collision_free && c > handoff->above && handoff->accept(handoff->context, q)) {
        r.handed_off = s;
        break;
      }
    } else {
      r.collision_free = false;
      if (stop_at_failure) break;
    }
    if (s < 1.0 && r.checks % kClockEvery == 0 && deadline.expired()) {
      r.timed_out = true;
      r.collision_free = false;
      break;
    }
  }
  r.end_clearance = c;
  return r;
}

template <typename Scene>
PathCheckResult check_path_in(const Scene& scene, const std::vector<Eigen::VectorXd>& path,
                              const PathCheckOptions& options, const Deadline& deadline) {
  using Nearest = ArmClearance;
  PathCheckResult r;
  r.min_clearance = std::numeric_limits<double>::infinity();
  if (path.empty()) return r;
  Eigen::VectorXd q(scene.arms.dof());
  const double res = std::max(options.resolution, min_check_resolution(scene.arms));  // as check_piece's
  auto check = [&](const Eigen::VectorXd& config, double at) {
    ++r.checks;
    if (!config.allFinite()) {
      r.min_clearance = r.min_clearance_last = -std::numeric_limits<double>::infinity();
      r.nearest = Nearest();
      r.nearest_at = at;
      return false;
    }
    const Nearest near = scene.nearest(config);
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
  int unclocked = 1;  // samples since the clock was last read
  for (size_t w = 0; w + 1 < path.size(); ++w) {
    if (unclocked >= kClockEvery) {
      unclocked = 0;
      if (deadline.expired()) {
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
    const PieceCheckResult p = check_piece_in(scene, a, b, r.min_clearance_last, options, false, q, deadline);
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

}  // namespace

ArmClearance configuration_nearest(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                                   const Eigen::VectorXd& q, KinematicsData& data, ArmCollisionData& work) {
  compute_positions(arms, q, data);
  return arm_clearance_3d(model, shapes, data, work);
}

PieceCheckResult check_piece(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                             const Eigen::VectorXd& a, const Eigen::VectorXd& b, double clearance_a,
                             const PathCheckOptions& options, bool stop_at_failure, KinematicsData& data,
                             ArmCollisionData& work, Eigen::VectorXd& q, const Deadline& deadline,
                             const PieceHandoff* handoff) {
  return check_piece_in(SpatialCheckScene{arms, model, shapes, data, work}, a, b, clearance_a, options,
                        stop_at_failure, q, deadline, handoff);
}

PathCheckResult check_path(const VirtualArms& arms, const ArmCollisionModel& model, const Shapes& shapes,
                           const std::vector<Eigen::VectorXd>& path, const PathCheckOptions& options,
                           const Deadline& deadline) {
  KinematicsData data(arms);
  ArmCollisionData work(model);
  return check_path_in(SpatialCheckScene{arms, model, shapes, data, work}, path, options, deadline);
}

PieceCheckResult check_piece(const VirtualArms& arms, const World& world, const Eigen::VectorXd& a,
                             const Eigen::VectorXd& b, double clearance_a, const PathCheckOptions& options,
                             bool stop_at_failure, KinematicsData& kin, WorldData& data, Eigen::VectorXd& q,
                             const Deadline& deadline, const PieceHandoff* handoff) {
  if (world.spatial())
    return check_piece(arms, world.model(), world.shapes(), a, b, clearance_a, options, stop_at_failure, kin,
                       *data.arm, q, deadline, handoff);
  return check_piece_in(PlanarCheckScene{arms, world.obstacles(), world.collision(), kin}, a, b, clearance_a,
                        options, stop_at_failure, q, deadline, handoff);
}

PathCheckResult check_path(const VirtualArms& arms, const World& world, const std::vector<Eigen::VectorXd>& path,
                           const PathCheckOptions& options, const Deadline& deadline) {
  if (world.spatial()) return check_path(arms, world.model(), world.shapes(), path, options, deadline);
  KinematicsData data(arms);
  return check_path_in(PlanarCheckScene{arms, world.obstacles(), world.collision(), data}, path, options, deadline);
}

}  // namespace varm
