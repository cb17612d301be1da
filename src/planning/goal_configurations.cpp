#include "varm/planning/goal_configurations.hpp"

#include <algorithm>
#include <limits>
#include <cmath>
#include <memory>
#include <random>

#include <Eigen/Cholesky>

#include "elapsed.hpp"
#include "unit_random.hpp"
#include "varm/error.hpp"
#include "varm/geometry/sphere_check.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/priority_solver.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/kinematics/position_ik.hpp"
#include "varm/planning/collision_free_ik.hpp"
#include "varm/planning/world.hpp"

namespace varm {
namespace {

// Joints with limits clamped to them, periodic ones wrapped (wrap_angles).
void normalise(const Chain& chain, Eigen::VectorXd& q) {
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& link = chain.link(k);
    if (link.limits) {
      q[k] = std::clamp(q[k], link.limits->lower, link.limits->upper);
    } else if (link.joint == JointType::Revolute) {
      q[k] = std::remainder(q[k], 2 * EIGEN_PI);
    }
  }
}

// rad: the largest pull of one joint toward the start per posture iteration.
constexpr double kPullPerIteration = 0.25;

// The joint-space distance from `a` to `b`, whole turns of joints without
// limits not counted.
double distance_to(const Chain& chain, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double d2 = 0.0;
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& link = chain.link(k);
    const double d = !link.limits && link.joint == JointType::Revolute ? std::remainder(a[k] - b[k], 2 * EIGEN_PI)
                                                                        : a[k] - b[k];
    d2 += d * d;
  }
  return std::sqrt(d2);
}

// The seeds of the inverse kinematics, in order: the extra seeds, the start
// (wrapped), then random ones, alternately near the start (normal, 0.6 rad
// per joint) and uniform within the limits ([-pi, pi] without).
class SeedSequence {
 public:
  SeedSequence(const Chain& chain, const Eigen::VectorXd& start_w, const std::vector<Eigen::VectorXd>& extra,
               unsigned seed)
      : chain_(chain), start_w_(start_w), extra_(extra), rng_(seed) {}
  int extra() const { return static_cast<int>(extra_.size()); }
  /// Seed i (called for i = 0, 1, 2, ... in turn: the random ones are drawn then).
  void get(int i, Eigen::VectorXd& q) {
    if (i < extra()) q = extra_[static_cast<size_t>(i)];
    else if (i == extra()) q = start_w_;
    else random((i - extra()) % 2 == 1, q);
  }

 private:
  void random(bool near_start, Eigen::VectorXd& s) {
    s.resize(chain_.dof());
    for (int k = 0; k < chain_.dof(); ++k) {
      const auto& lim = chain_.link(k).limits;
      const double lo = lim ? lim->lower : -EIGEN_PI, hi = lim ? lim->upper : EIGEN_PI;
      s[k] = near_start ? start_w_[k] + normal_(rng_) : lo + (hi - lo) * detail::unit_random(rng_);
    }
  }
  const Chain& chain_;
  const Eigen::VectorXd& start_w_;
  const std::vector<Eigen::VectorXd>& extra_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 0.6};
};

// Configurations nearest the start first (stable: equal distances keep the
// seeds' order).
void sort_by_distance(const Chain& chain, const Eigen::VectorXd& start_w,
                      std::vector<Eigen::VectorXd>& configurations) {
  std::vector<double> distance;
  for (const Eigen::VectorXd& c : configurations) distance.push_back(distance_to(chain, c, start_w));
  std::vector<size_t> order(configurations.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return distance[a] < distance[b]; });
  std::vector<Eigen::VectorXd> sorted;
  for (const size_t i : order) sorted.push_back(std::move(configurations[i]));
  configurations = std::move(sorted);
}

// The end-point step of eq. (11)-(13) in space (W = I, 3 rows), with the
// null-space term of eq. (12) when u is given: dtheta = u + J^T (J J^T)^-1
// (dX* - J u), the minimum-norm step, which PrioritySolver gives too where J
// has full rank and no bound is reached (its QR's full-rank case, up to
// rounding). Taken only when J J^T is well conditioned (pivots above 1e-6 of
// its trace: far inside the solver's rank tolerances), the step within its
// bounds (unless the limits are off) and within max_step_norm; false
// otherwise, and the caller asks the solver. Allocates nothing.
bool fast_end_point_step(const Eigen::MatrixXd& J, const Eigen::VectorXd& dx_star, const Eigen::VectorXd* u,
                         const StepBounds& bounds, const SolverOptions& solver, Eigen::VectorXd& dq) {
  if (J.rows() != 3 || solver.decomposition != RankDecomposition::ColumnPivotingQR) return false;
  const Eigen::Index m = J.cols();
  Eigen::Matrix3d jj = Eigen::Matrix3d::Zero();
  Eigen::Vector3d r = dx_star.head<3>();
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Vector3d c = J.col(k);
    jj.noalias() += c * c.transpose();
    if (u) r -= c * (*u)[k];
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(jj);
  const double floor = std::max(1e-6 * jj.trace(), 1e-12);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > floor)) return false;
  const Eigen::Vector3d y = ldlt.solve(r);
  for (Eigen::Index k = 0; k < m; ++k) dq[k] = (u ? (*u)[k] : 0.0) + J.col(k).dot(y);
  if (!dq.allFinite()) return false;
  if (solver.limits != LimitMode::Off) {
    for (Eigen::Index k = 0; k < m; ++k) {
      const double lo = bounds.lower[k], hi = bounds.upper[k];
      if (dq[k] < lo - 1e-12 * std::max(1.0, std::abs(lo)) || dq[k] > hi + 1e-12 * std::max(1.0, std::abs(hi)))
        return false;
    }
  }
  return !(dq.norm() > solver.max_step_norm);
}

bool distinct_from(const std::vector<Eigen::VectorXd>& configurations, const Eigen::VectorXd& q, double separation) {
  return std::none_of(configurations.begin(), configurations.end(),
                      [&](const Eigen::VectorXd& c) { return (c - q).cwiseAbs().maxCoeff() <= separation; });
}

// A pose target's configurations (GoalConfigurations for a Goal): the IK
// with orientation from each seed, one attempt each, kept when clear.
void pose_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start_w,
                         const GoalTarget& t, const GoalConfigurationOptions& o, const Deadline& deadline,
                         GoalConfigurations& out, std::vector<Eigen::VectorXd>& found) {
  const Chain& chain = arms.chain();
  const VirtualArms ik_arms(chain, {}, world.dim() == 2 ? Task::planar_xyphi() : Task::spatial_full());
  PositionIkOptions io;
  io.tolerance = std::min({1e-5, 0.1 * t.position_tolerance.value_or(0.001), 0.1 * t.orientation_tolerance});
  io.time_limit = std::numeric_limits<double>::infinity();  // the iterations bound it; the deadline, the seeds
  io.max_iterations = o.max_iterations;
  io.max_restarts = 0;  // the seeds are these
  io.solver = o.solver;
  CollisionFreeIk ik(ik_arms, world, io, o.min_clearance);
  IkTarget target;
  target.position = t.position;
  target.orientation = t.orientation;
  SeedSequence seeds(chain, start_w, o.extra_seeds, o.seed);
  Eigen::VectorXd q;
  CollisionFreeIkResult r;
  const int count = o.max_seeds + seeds.extra();
  for (int i = 0; i < count && static_cast<int>(found.size()) < o.count; ++i) {
    if (deadline.expired()) {
      out.time_limited = true;
      break;
    }
    seeds.get(i, q);
    normalise(chain, q);
    ++out.seeds_tried;
    ik.solve(target, q, r);
    if (r.status == CollisionFreeIkStatus::NotSolved) continue;
    ++out.converged;
    if (r.status != CollisionFreeIkStatus::Clear) continue;
    // Whole turns toward the start: the same pose, the same clearance.
    Eigen::VectorXd c = wrap_angles(chain, nearest_turns(chain, r.ik.q, start_w));
    if (distinct_from(found, c, o.min_separation)) found.push_back(std::move(c));
  }
  sort_by_distance(chain, start_w, found);
}

}  // namespace

Eigen::VectorXd nearest_turns(const Chain& chain, const Eigen::VectorXd& q, const Eigen::VectorXd& to) {
  Eigen::VectorXd out = q;
  constexpr double turn = 2 * EIGEN_PI;
  for (int k = 0; k < chain.dof() && k < q.size() && k < to.size(); ++k) {
    const LinkSpec& link = chain.link(k);
    if (link.joint != JointType::Revolute || !std::isfinite(q[k]) || !std::isfinite(to[k])) continue;
    const double n = std::round((to[k] - q[k]) / turn);
    if (!link.limits) {
      out[k] = q[k] + n * turn;
      continue;
    }
    // Within the limits: the nearest whole-turn shift, or one beside it.
    for (const double j : {n - 1, n, n + 1}) {
      const double c = q[k] + j * turn;
      if (c >= link.limits->lower && c <= link.limits->upper && std::abs(c - to[k]) < std::abs(out[k] - to[k]))
        out[k] = c;
    }
  }
  return out;
}

Eigen::VectorXd wrap_angles(const Chain& chain, const Eigen::VectorXd& q) {
  Eigen::VectorXd w = q;
  for (int k = 0; k < chain.dof() && k < q.size(); ++k) {
    const LinkSpec& link = chain.link(k);
    if (!link.limits && link.joint == JointType::Revolute) w[k] = std::remainder(q[k], 2 * EIGEN_PI);
  }
  return w;
}

void validate(const GoalConfigurationOptions& o) {
  require_in_range(o.count, 1, 1000, "goals", "count");
  require_in_range(o.max_seeds, 1, 100000, "goals", "max_seeds");
  require_in_range(o.max_iterations, 1, 100000, "goals", "max_iterations");
  require_positive(o.tolerance, "goals", "tolerance");
  require_positive(o.max_step, "goals", "max_step");
  require_positive(o.min_clearance, "goals", "min_clearance");
  require_non_negative(o.min_separation, "goals", "min_separation");
  require_in_range(o.posture_iterations, 0, 100000, "goals", "posture_iterations");
  require_in_range(o.stall_iterations, 0, 100000, "goals", "stall_iterations");
  require_non_negative(o.joint_min_clearance, "goals", "joint_min_clearance");
}

GoalConfigurations goal_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                                       const Eigen::Vector3d& goal3, const GoalConfigurationOptions& o,
                                       const Deadline& deadline) {
  const auto t0 = detail::Clock::now();
  validate(o);
  const int m = arms.dof(), dim = world.dim();
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  const Eigen::VectorXd goal = goal3.head(dim);
  if (!goal.allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  world.require_arm(arms);
  for (const Eigen::VectorXd& s : o.extra_seeds)
    if (s.size() != m || !s.allFinite())
      throw InputError("goals.extra_seeds", std::to_string(m) + " finite joint values", "another vector");

  // Seeds near the start in the start's own period: [-pi, pi].
  const Eigen::VectorXd start_w = wrap_angles(arms.chain(), start);
  // The end-point alone: the minimum-norm step of eq. (13) with W = I.
  const VirtualArms tip(arms.chain(), {}, dim == 2 ? Task::planar_xy() : Task::spatial_xyz());
  KinematicsData tip_data(tip), arm_data(arms);
  WorldData world_data(world);
  PrioritySolver solver(m, std::vector<int>(static_cast<size_t>(dim), 1), o.solver);
  StepBounds bounds{Eigen::VectorXd::Zero(m), Eigen::VectorXd::Zero(m)};
  const Eigen::VectorXd weights = Eigen::VectorXd::Ones(dim);
  Eigen::VectorXd dx_star(dim), dx(dim), dq(m), q(m), u(m), pulled(m), nearer(m);
  SeedSequence seeds(arms.chain(), start_w, o.extra_seeds, o.seed);

  // The float spheres first where they cover the model (World::sphere_model):
  // what they accept at margin min_clearance has an exact clearance above it
  // (sphere_check.hpp), so the answer is the exact test's; the exact
  // clearance decides what they refuse, exact up to twice min_clearance
  // (above the cutoff the value only says it is above).
  std::unique_ptr<const SphereChecker> spheres;
  if (world.spatial() && world.sphere_model() != nullptr && o.screen) {
    SphereCheckOptions so;
    so.margin = o.min_clearance;
    try {
      auto c = std::make_unique<const SphereChecker>(arms.chain(), *world.sphere_model(), world.shapes(), so);
      if (c->supported()) spheres = std::move(c);  // a mesh only as its box: the exact checks alone
    } catch (const InputError&) {
      // More spheres than the kernel takes, a margin out of its range: the exact checks alone.
    }
  }
  const auto clear = [&](const Eigen::VectorXd& c) {
    if (spheres && spheres->valid(c)) return true;
    compute_positions(arms, c, arm_data);
    return clearance(arms, world, arm_data, world_data, 2 * o.min_clearance) > o.min_clearance;
  };
  // The step of eq. (11)-(13): the fast one in space where it applies, else the solver's.
  const bool fast = dim == 3 && o.fast_step;
  const Eigen::VectorXd no_pull;
  const auto step = [&](const Eigen::VectorXd* pull) {
    if (fast && fast_end_point_step(tip_data.jacobian, dx_star, pull, bounds, o.solver, dq)) return;
    solver.solve(tip_data.jacobian, weights, dx_star, pull ? *pull : no_pull, &bounds, dq, dx);
  };
  // A pulled configuration back within tolerance (the pull is first order:
  // 0.25 rad in the null space moves the end-point by millimetres): a few
  // plain IK iterations (eq. 13).
  const auto within_tolerance = [&](Eigen::VectorXd& c) {
    for (int it = 0; it < 5; ++it) {
      compute_kinematics(tip, c, tip_data);
      dx_star = goal - tip_data.points.col(0).head(dim);
      if (dx_star.norm() <= o.tolerance) return true;
      step_bounds(arms.chain(), c, std::numeric_limits<double>::infinity(), bounds);
      step(nullptr);
      if (!dq.allFinite()) return false;
      c += dq;
      normalise(arms.chain(), c);
    }
    compute_positions(tip, c, tip_data);
    return (goal - tip_data.points.col(0).head(dim)).norm() <= o.tolerance;
  };
  // The posture pull from q (clear or not, as `q_clear` says): eq. (12) with
  // u = the start minus p (periodic joints the short way round, each at most
  // kPullPerIteration rad), dX* what holds the end-point at the goal. After
  // iterations 1, 2, 4, 8, ... and the last, p is checked; the last p that is
  // within tolerance, clear and nearer the start than q is the result, and
  // the pull stops at the first one that collides once a clear one is known
  // (near the start often means in the fixture the goal lies in). True when
  // `best` holds such a p.
  auto pull_toward_start = [&](const Eigen::VectorXd& from, bool q_clear, Eigen::VectorXd& best) {
    const double d0 = distance_to(arms.chain(), from, start_w);
    Eigen::VectorXd& p = pulled;
    p = from;
    bool found = false, known_clear = q_clear;
    for (int it = 1; it <= o.posture_iterations && !deadline.expired(); ++it) {
      for (int k = 0; k < m; ++k) {
        const LinkSpec& link = arms.chain().link(k);
        const double d = !link.limits && link.joint == JointType::Revolute
                             ? std::remainder(start_w[k] - p[k], 2 * EIGEN_PI)
                             : start_w[k] - p[k];
        u[k] = std::clamp(d, -kPullPerIteration, kPullPerIteration);
      }
      bool stationary = u.cwiseAbs().maxCoeff() < 1e-9;
      if (!stationary) {
        compute_kinematics(tip, p, tip_data);
        dx_star = goal - tip_data.points.col(0).head(dim);
        step_bounds(arms.chain(), p, std::numeric_limits<double>::infinity(), bounds);
        step(&u);  // eq. (11), (12)
        if (!dq.allFinite()) break;
        p += dq;
        normalise(arms.chain(), p);
        stationary = dq.norm() < 1e-6;  // what is left of u would move the end-point
      }
      if ((it & (it - 1)) == 0 || it == o.posture_iterations || stationary) {  // 1, 2, 4, 8, ...
        if (within_tolerance(p) && distance_to(arms.chain(), p, start_w) < d0 && clear(p)) {
          best = p;
          found = known_clear = true;
        } else if (known_clear) {
          break;
        }
      }
      if (stationary) break;
    }
    return found;
  };

  GoalConfigurations out;
  const int count = o.max_seeds + seeds.extra();
  for (int i = 0; i < count && static_cast<int>(out.configurations.size()) < o.count && !out.time_limited; ++i) {
    seeds.get(i, q);
    normalise(arms.chain(), q);
    ++out.seeds_tried;
    bool converged = false;
    // The seed's least error so far and the iteration that set it (stall_iterations).
    double best_e = std::numeric_limits<double>::infinity();
    int best_it = 0;
    for (int it = 0; it < o.max_iterations; ++it) {
      if (deadline.expired()) {
        out.time_limited = true;
        break;
      }
      compute_kinematics(tip, q, tip_data);
      dx_star = goal - tip_data.points.col(0).head(dim);
      const double e = dx_star.norm();
      if (e <= o.tolerance) {
        converged = true;
        break;
      }
      // A seed whose error has not fallen by 1 % in stall_iterations
      // iterations is stuck (a joint limit, a singularity, out of reach from
      // its branch): given up.
      if (e < 0.99 * best_e) best_e = e, best_it = it;
      else if (o.stall_iterations > 0 && it - best_it >= o.stall_iterations) break;
      if (e > o.max_step) dx_star *= o.max_step / e;
      step_bounds(arms.chain(), q, std::numeric_limits<double>::infinity(), bounds);
      step(nullptr);  // eq. (11), (13)
      if (!dq.allFinite()) break;
      q += dq;
      normalise(arms.chain(), q);
    }
    if (!converged) continue;
    ++out.converged;
    // Near the start: whole turns first (the same configuration), then the
    // joints the end-point leaves free pulled toward the start's.
    q = wrap_angles(arms.chain(), nearest_turns(arms.chain(), q, start_w));
    const bool q_clear = clear(q);
    const bool pulled_near = o.posture_iterations > 0 && pull_toward_start(q, q_clear, nearer);
    if (pulled_near) q = wrap_angles(arms.chain(), nearest_turns(arms.chain(), nearer, start_w));
    else if (!q_clear) continue;
    if (distinct_from(out.configurations, q, o.min_separation)) out.configurations.push_back(q);
  }
  sort_by_distance(arms.chain(), start_w, out.configurations);
  out.target_index.assign(out.configurations.size(), 0);
  out.time_ms = detail::ms_since(t0);
  return out;
}

void require_clear_joint_targets(const VirtualArms& arms, const World& world, const Goal& goal,
                                 double min_clearance) {
  KinematicsData kin(arms);
  WorldData data(world);
  for (int i = 0; i < goal.size(); ++i) {
    const GoalTarget& t = goal[i];
    if (t.kind != GoalKind::Joints) continue;
    compute_positions(arms, t.joints, kin);
    const ArmClearance near = arm_nearest(arms, world, kin, data);
    if (near.distance > min_clearance) continue;
    const std::string field = goal.size() == 1 ? "goal" : "goals[" + std::to_string(i + 1) + "]";  // 1-based
    throw InputError(field, "a collision-free goal configuration (clearance above " + format_length(min_clearance) + ")",
                     near.distance <= 0 ? "one in collision: " + describe_pair(near)
                                        : "one nearer than that: " + describe_pair(near));
  }
}

GoalConfigurations goal_configurations(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                                       const Goal& goal, const GoalConfigurationOptions& o,
                                       const Deadline& deadline) {
  const auto t0 = detail::Clock::now();
  validate(o);
  validate(goal, arms);
  const int m = arms.dof();
  if (start.size() != m) throw InputError("start", std::to_string(m) + " joint values", std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  world.require_arm(arms);
  for (const Eigen::VectorXd& s : o.extra_seeds)
    if (s.size() != m || !s.allFinite())
      throw InputError("goals.extra_seeds", std::to_string(m) + " finite joint values", "another vector");
  // A joint target is itself, when the final path check can certify it.
  require_clear_joint_targets(arms, world, goal, o.joint_min_clearance);
  const Chain& chain = arms.chain();
  const Eigen::VectorXd start_w = wrap_angles(chain, start);
  GoalConfigurations out;
  for (int i = 0; i < goal.size() && !out.time_limited; ++i) {
    const GoalTarget& t = goal[i];
    std::vector<Eigen::VectorXd> found;
    switch (t.kind) {
      case GoalKind::Point: {
        GoalConfigurationOptions p = o;
        if (t.position_tolerance) p.tolerance = std::min(p.tolerance, 0.5 * *t.position_tolerance);
        GoalConfigurations g = goal_configurations(arms, world, start, t.position, p, deadline);
        found = std::move(g.configurations);
        out.seeds_tried += g.seeds_tried;
        out.converged += g.converged;
        out.time_limited = out.time_limited || g.time_limited;
        break;
      }
      case GoalKind::Pose:
        pose_configurations(arms, world, start_w, t, o, deadline, out, found);
        break;
      case GoalKind::Joints:
        found.push_back(t.joints);  // itself (checked above)
        break;
    }
    for (Eigen::VectorXd& c : found) {
      out.configurations.push_back(std::move(c));
      out.target_index.push_back(i);
    }
  }
  out.time_ms = detail::ms_since(t0);
  return out;
}

}  // namespace varm
