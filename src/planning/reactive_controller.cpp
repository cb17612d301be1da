#include "varm/planning/reactive_controller.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "varm/error.hpp"
#include "varm/geometry/arm_collision.hpp"
#include "varm/kinematics/priority_solver.hpp"

namespace varm {
namespace {

constexpr double kReactInf = std::numeric_limits<double>::infinity();
// m/s: an approach speed this far above its bound counts as violating it
// (the solver's rounding on a bound held at equality stays far below).
constexpr double kApproachSlack = 1e-9;

// "3 joint values" / "a non-finite value": the InputError of a measured vector.
void require_vector(const Eigen::Ref<const Eigen::VectorXd>& v, int m, const char* name) {
  if (v.size() != m) throw InputError(name, std::to_string(m) + " values (one per joint)", std::to_string(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k]))
      throw InputError(name, "finite values", "a non-finite value at [" + std::to_string(k + 1) + "]");
}

void require_finite3(const Eigen::Vector3d& v, const char* name) {
  if (!v.allFinite()) throw InputError(name, "finite coordinates", "a non-finite value");
  if (v.cwiseAbs().maxCoeff() > 1e6) throw InputError(name, "coordinates within 1e6", "a larger value");
}

}  // namespace

void validate(const ReactiveOptions& o) {
  require(std::isfinite(o.rate) && o.rate > 0 && o.rate <= 1e6, "controller", "rate", "a number in (0, 1e6] (Hz)",
          o.rate);
  require_non_negative(o.stop, "controller", "stop");
  require(std::isfinite(o.influence) && o.influence > o.stop, "controller", "influence",
          "a finite number > controller.stop (m)", o.influence);
  require_positive(o.damper_gain, "controller", "damper_gain");
  require(o.velocity_scaling > 0 && o.velocity_scaling <= 1, "controller", "velocity_scaling", "a number in (0, 1]",
          o.velocity_scaling);
  require_positive(o.speed, "controller", "speed");
}

std::string to_string(ControlStatus s) {
  switch (s) {
    case ControlStatus::Moving: return "moving";
    case ControlStatus::AtGoal: return "at_goal";
    case ControlStatus::Blocked: return "blocked";
    case ControlStatus::Numerical: return "numerical";
  }
  return "unknown";
}

struct ReactiveController::Impl {
  const VirtualArms& arms;
  // The obstacles as built (t = 0) and where they are now; the world refers to `shapes` / `obstacles`.
  Shapes shapes0, shapes;
  Obstacles obstacles0, obstacles;
  std::optional<World> world;
  Eigen::Matrix3Xd reference0;  // each obstacle's reference point as built
  Eigen::Matrix3Xd velocity;    // each obstacle's velocity (m/s)
  Goal goal;
  GoalTarget target;
  PlannerOptions planner;
  PlannerWorkspace ws;
  Eigen::VectorXd q_next, u, vmax;
  // The damper level: one row per active point (n . J_i) or pair (n^T J_p),
  // in damper_j's top rows in the order they became active. It is solved on
  // those rows alone, by compact[r - 1] for r rows (a zero row for none);
  // beyond compact's sizes (or with options.reference_solve) by damper_solver
  // on all n + m K rows, point i's in row i and the pairs' after the n points',
  // the others zero: the same least-squares step (zero rows with zero dX*
  // change neither eq. 11 nor the rank), up to rounding, from a larger QR.
  PrioritySolver damper_solver;
  std::vector<PrioritySolver> compact;
  Eigen::MatrixXd damper_j, full_j;
  Eigen::VectorXd damper_w, damper_dx, damper_out, full_dx;
  std::vector<int> slot;        // per active row: its row in damper_solver's layout
  StepBounds bounds;
  Eigen::Matrix3Xd away;        // per point: unit vector from its nearest obstacle
  Eigen::Matrix3Xd point_obstacle_velocity;
  std::vector<char> active;     // per point: its damper row is in level 1
  // The link rows (spatial): each link's nearest point to each obstacle
  // within influence, pair c of pairs (capacity m K); an active pair's row
  // takes the next of the level's rows after the n points'.
  std::optional<ArmCollisionData> link_data;
  int pairs = 0;
  int obstacle_pairs = 0;  // pairs [0, obstacle_pairs) are link-obstacle ones, the rest the arm's own
  std::vector<int> pair_link;
  Eigen::VectorXd pair_distance, pair_bound, pair_closing;  // pair_closing: n . v_o
  Eigen::MatrixXd pair_row;    // n^T J_p(q) at the link's nearest point (capacity x m)
  std::vector<char> pair_active;
  ControlCommand cmd;

  Impl(const VirtualArms& a, const World& w, const Goal& g, const PlannerOptions& p)
      : arms(a),
        shapes0(w.spatial() ? w.shapes() : Shapes()),
        shapes(shapes0),
        obstacles0(w.spatial() ? Obstacles() : w.obstacles()),
        obstacles(obstacles0),
        goal(g),
        planner(p),
        ws(a, w, p),
        damper_solver(a.dof(), std::vector<int>(static_cast<size_t>(a.num_points() + link_rows(a, w)), 1)) {
    if (w.spatial())
      world.emplace(w.model(), shapes);  // the exact model: the planner's step uses no sphere pre-check
    else
      world.emplace(obstacles, w.collision());
  }
  // Rows for the link-obstacle pairs, m per obstacle, and the arm's own
  // checked link pairs (spatial); none planar.
  static int link_rows(const VirtualArms& a, const World& w) {
    return w.spatial() ? a.dof() * w.num_obstacles() + static_cast<int>(w.model().self_pairs().size()) : 0;
  }

  // The arm's own checked link pairs (a, b), a < b, as damper rows after the
  // link-obstacle pairs: the nearest points p_a, p_b of their primitives (on
  // the axes; d the distance less the radii) within `cutoff`, n = (p_b - p_a)
  // / |p_b - p_a|, and the pair's distance rate n^T (J_pb - J_pa) dq / dt:
  // the joints up to a move both links rigidly (their columns cancel), so
  // the row holds only the joints between the two. Its approach is minus that
  // rate (nothing moves on its own: n . v_o = 0), bounded as an obstacle's
  // but with planner.margin as its stop (at most `stop`): the distance Step 5
  // keeps the pair at; an obstacle's `stop` is for motion only measured.
  // Reported on link b. Needs link_data placed at ws.now. Allocates nothing.
  void self_pair_rows(const ReactiveOptions& o, double cutoff) {
    const double stop = std::min(planner.margin, o.stop), span = o.influence - stop;
    const ArmCollisionModel& model = world->model();
    const Chain& chain = arms.chain();
    const int m = arms.dof();
    for (const LinkPair& pair : model.self_pairs()) {
      const int a = pair[0], b = pair[1];
      const ArmClearance near = link_pair_nearest_3d(model, *link_data, a, b, cutoff);
      if (near.link < 0) continue;
      const double best = near.distance;
      const Eigen::Vector3d &pa = near.on_link, &pb = near.on_other;
      Eigen::Vector3d n = pb - pa;
      const double norm = n.norm();
      if (!(norm > 1e-12)) continue;  // the axes meet: no direction
      n /= norm;
      const int e = pairs++;
      pair_link[static_cast<size_t>(e)] = b;
      pair_distance[e] = best;
      // Below the stop the pair may not close (Step 5's rule below the
      // margin), not "must part": some pairs are nearer than the margin at
      // rest (the Panda's links 4 and 7 with 4 cm capsules: 7-8 mm).
      pair_bound[e] = o.damper ? o.damper_gain * std::max(best - stop, 0.0) / span : kReactInf;
      pair_closing[e] = 0.0;
      for (int j = 0; j < m; ++j) {
        const Eigen::Vector3d axis = ws.now.joint_axes.col(j);
        const bool prismatic = chain.link(j).joint == JointType::Prismatic;
        double v = 0.0;
        if (j <= b) v += prismatic ? n.dot(axis) : n.dot(axis.cross(pb - ws.now.joint_positions.col(j)));
        if (j <= a) v -= prismatic ? n.dot(axis) : n.dot(axis.cross(pa - ws.now.joint_positions.col(j)));
        pair_row(e, j) = v;
      }
    }
  }
};

PlannerOptions reactive_planner_defaults() {
  PlannerOptions o = hybrid_local_defaults();
  o.mean_avoidance = true;
  return o;
}

ReactiveController::ReactiveController(const VirtualArms& arms, const World& world, const Goal& goal,
                                       const Eigen::VectorXd& velocity_limits, const ReactiveOptions& options,
                                       const PlannerOptions& planner)
    : options_(options) {
  validate(options_);
  validate(planner);
  world.require_arm(arms);
  validate(goal, arms, "goal");
  const int m = arms.dof(), n = arms.num_points();
  if (velocity_limits.size() != m)
    throw InputError("velocity_limits", std::to_string(m) + " values (one per joint)",
                     std::to_string(velocity_limits.size()));
  for (int k = 0; k < m; ++k)
    if (!(velocity_limits[k] > 0) || !std::isfinite(velocity_limits[k]))
      throw InputError("velocity_limits", "finite values > 0 (rad/s or m/s)",
                       format_number(velocity_limits[k]) + " at [" + std::to_string(k + 1) + "]");
  // The planner's step per period: f(n) = speed / rate (eq. 19); the point
  // step bound keeps its ratio to the step.
  PlannerOptions p = planner;
  const double step = options_.speed / options_.rate;
  p.max_point_step = planner.max_point_step / planner.step * step;
  p.step = step;
  validate(p);
  impl_ = std::make_unique<Impl>(arms, world, goal, p);
  Impl& s = *impl_;
  s.vmax = options_.velocity_scaling * velocity_limits;
  const int k = world.num_obstacles();
  s.reference0.resize(3, k);
  s.velocity.setZero(3, k);
  for (int i = 0; i < k; ++i)
    s.reference0.col(i) = world.spatial() ? reference_point(s.shapes0[i]) : reference_point(s.obstacles0[i]);
  s.q_next.resize(m);
  s.u.resize(m);
  const int capacity = Impl::link_rows(arms, world);
  s.damper_j.setZero(n + capacity, m);
  s.full_j.setZero(n + capacity, m);
  s.damper_w.setOnes(n + capacity);
  s.damper_dx.setZero(n + capacity);
  s.full_dx.setZero(n + capacity);
  s.damper_out.resize(n + capacity);
  s.slot.assign(static_cast<size_t>(n + capacity), 0);
  // Compact solvers for up to 4 m active rows (more is rare: m rows already
  // fix the step), each with the buffers of its first solves sized below.
  const int compact_rows = std::min(n + capacity, 4 * m);
  s.compact.reserve(static_cast<size_t>(compact_rows));
  for (int r = 1; r <= compact_rows; ++r) s.compact.emplace_back(m, std::vector<int>(static_cast<size_t>(r), 1));
  if (world.spatial()) s.link_data.emplace(world.model());
  s.pair_link.assign(static_cast<size_t>(capacity), -1);
  s.pair_distance.setZero(capacity);
  s.pair_bound.setZero(capacity);
  s.pair_closing.setZero(capacity);
  s.pair_row.setZero(capacity, m);
  s.pair_active.assign(static_cast<size_t>(capacity), 0);
  s.bounds = {Eigen::VectorXd::Constant(m, -kReactInf), Eigen::VectorXd::Constant(m, kReactInf)};
  // The arm's own links: no push in Step 1 (a push in the world's frame that
  // the joints before both links, which cannot change their distance, would
  // partly serve; near a folded goal it cancels the goal's pull), but a
  // damper row on the pair's relative motion (below) and Step 5's margin.
  std::fill(s.ws.self_begin.begin(), s.ws.self_begin.end(), 0);
  s.ws.self_links.clear();
  s.away.setZero(3, n);
  s.point_obstacle_velocity.setZero(3, n);
  s.active.assign(static_cast<size_t>(n), 0);
  ControlCommand& c = s.cmd;
  c.qd.setZero(m);
  c.dq.setZero(m);
  c.distance.setConstant(n, kReactInf);
  c.approach.setZero(n);
  c.bound.setConstant(n, kReactInf);
  c.link_distance.setConstant(m, kReactInf);
  c.link_approach.setZero(m);
  c.link_bound.setConstant(m, kReactInf);
  set_goal(goal);
  // The solvers size their buffers when built (PrioritySolver); a first
  // planner step from mid-range sizes what its workspace sizes on use.
  Eigen::VectorXd q0(m);
  for (int j = 0; j < m; ++j) {
    const auto& lim = arms.chain().link(j).limits;
    q0[j] = lim ? 0.5 * (lim->lower + lim->upper) : 0.0;
  }
  s.damper_j.setZero();
  s.damper_dx.setZero();
  step_bounds(arms.chain(), q0, kReactInf, s.bounds);
  s.q_next = q0;
  planner_step(arms, *s.world, s.target, s.planner, s.ws, s.q_next);
  c.dq.setZero();
  s.ws.step5.remember = options_.remember_step5;
  s.ws.step5.valid = false;
}

ReactiveController::~ReactiveController() = default;
ReactiveController::ReactiveController(ReactiveController&&) noexcept = default;
ReactiveController& ReactiveController::operator=(ReactiveController&&) noexcept = default;

const World& ReactiveController::world() const { return *impl_->world; }
const Goal& ReactiveController::goal() const { return impl_->goal; }
const ControlCommand& ReactiveController::command() const { return impl_->cmd; }
int ReactiveController::num_obstacles() const { return static_cast<int>(impl_->velocity.cols()); }
Eigen::Vector3d ReactiveController::obstacle_velocity(int i) const { return impl_->velocity.col(i); }
const PlannerOptions& ReactiveController::planner_options() const { return impl_->planner; }

void ReactiveController::set_goal(const Goal& goal) {
  Impl& s = *impl_;
  validate(goal, s.arms, "goal");
  s.goal = goal;
  // The first target (docs/REACTIVE.md); the workspace sized for it now, not in step().
  s.target = goal[0];
  if (s.target.kind != GoalKind::Point && !s.ws.has_goal(s.target)) s.ws.set_goal(s.arms, s.target);
}

void ReactiveController::set_obstacle_pose(int i, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
  Impl& s = *impl_;
  if (i < 0 || i >= num_obstacles())
    throw InputError("obstacle", "an index in [0, " + std::to_string(num_obstacles()) + ")", std::to_string(i));
  require_finite3(position, "position");
  require_finite3(velocity, "velocity");
  const Eigen::Vector3d offset = position - s.reference0.col(i);
  if (s.world->spatial())
    place_shape(i, offset, s.shapes0, s.shapes);
  else
    place_obstacle(i, offset, s.obstacles0, s.obstacles);
  s.velocity.col(i) = s.world->spatial() ? velocity : Eigen::Vector3d(velocity.x(), velocity.y(), 0.0);
}

void ReactiveController::place_obstacles(const ObstacleMotions& motions, double t) {
  Impl& s = *impl_;
  if (!std::isfinite(t)) throw InputError("t", "a finite time (s)", "a non-finite value");
  if (s.world->spatial())
    motions.place(t, s.shapes0, s.shapes);
  else
    motions.place(t, s.obstacles0, s.obstacles);
  for (int i = 0; i < num_obstacles(); ++i) {
    const Eigen::Vector3d v = motions[i].velocity_at(t);
    s.velocity.col(i) = s.world->spatial() ? v : Eigen::Vector3d(v.x(), v.y(), 0.0);
  }
}

const ControlCommand& ReactiveController::step(const Eigen::Ref<const Eigen::VectorXd>& q,
                                               const Eigen::Ref<const Eigen::VectorXd>& qd, double t) {
  const auto t0 = std::chrono::steady_clock::now();
  Impl& s = *impl_;
  const VirtualArms& arms = s.arms;
  const World& world = *s.world;
  const int m = arms.dof(), n = arms.num_points(), dim = world.dim();
  require_vector(q, m, "q");
  require_vector(qd, m, "qd");
  if (!std::isfinite(t)) throw InputError("t", "a finite time (s)", "a non-finite value");
  const ReactiveOptions& o = options_;
  const double dt = 1.0 / o.rate;
  ControlCommand& c = s.cmd;
  PlannerWorkspace& ws = s.ws;

  // Steps 1-5 (eq. 18-21, 11-14) from the measured q: the planner's step of
  // one period (f(n) = speed / rate), its dtheta the task of the level below
  // the damper's (eq. 12's u).
  s.q_next = q;
  const StepResult r = planner_step(arms, world, s.target, s.planner, ws, s.q_next);
  c.planner = r.status;
  c.reweights = r.reweights;
  c.halvings = r.halvings;
  c.frozen = r.frozen;
  c.remembered = r.remembered;
  c.goal_distance = r.goal_distance;
  c.clearance = ws.link_clearance_now.minCoeff();  // at the measured q (ws.now)
  if (r.status == StepStatus::Moved)
    s.u = s.q_next - q;
  else
    s.u.setZero();
  c.status = r.status == StepStatus::Moved    ? ControlStatus::Moving
             : r.status == StepStatus::AtGoal ? ControlStatus::AtGoal
             : r.status == StepStatus::Numerical ? ControlStatus::Numerical
                                                  : ControlStatus::Blocked;

  // The joint position limits and the velocity limits as bounds on the
  // period's step, held by the priority solver (saturation, task scaling).
  step_bounds(arms.chain(), q, kReactInf, s.bounds);
  for (int k = 0; k < m; ++k) {
    const double v = s.vmax[k] * dt;
    s.bounds.lower[k] = std::min(std::max(s.bounds.lower[k], -v), 0.0);
    s.bounds.upper[k] = std::max(std::min(s.bounds.upper[k], v), 0.0);
  }

  // Each point's nearest obstacle within `influence` (distances from the
  // point's surface, as Step 1's) and the damper's bound on its approach.
  const double cutoff = o.influence;
  const double span = o.influence - o.stop;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = world.spatial()
                                  ? Eigen::Vector3d(ws.now.points.col(i))
                                  : Eigen::Vector3d(ws.now.points(0, i), ws.now.points(1, i), 0.0);
    const double radius = world.spatial() ? ws.point_radius[static_cast<size_t>(i)] : world.collision().link_radius;
    double best = kReactInf;
    int nearest = -1;
    Eigen::Vector3d away = Eigen::Vector3d::UnitZ();
    if (world.spatial()) {
      for (int k = 0; k < s.shapes.size(); ++k) {
        if (s.shapes.box(k).exteriorDistance(p) - radius >= std::min(best, cutoff)) continue;
        const ShapeProximity sp = point_proximity(s.shapes[k], p);
        const double d = sp.distance - radius;
        if (d < best) {
          best = d;
          nearest = k;
          away = sp.away;
        }
      }
    } else {
      for (int k = 0; k < s.obstacles.size(); ++k) {
        const PointProximity pp = point_distance(s.obstacles[k], p.head<2>());
        const double d = pp.distance - radius;
        if (d < best) {
          best = d;
          nearest = k;
          away = Eigen::Vector3d(pp.away.x(), pp.away.y(), 0.0);
        }
      }
    }
    if (nearest >= 0 && best < cutoff) {
      c.distance[i] = best;
      s.away.col(i) = away;
      s.point_obstacle_velocity.col(i) = s.velocity.col(nearest);
      c.bound[i] = o.damper ? o.damper_gain * (best - o.stop) / span : kReactInf;  // NEO's damper
    } else {
      c.distance[i] = kReactInf;
      c.bound[i] = kReactInf;
    }
  }

  // Each link's nearest point p to each obstacle within `influence` (the
  // pair of link_shape_nearest_3d: on the primitive's axis, the distance
  // from its surface), its row n^T J_p(q) and the damper's bound on it.
  s.pairs = 0;
  if (world.spatial()) {
    const ArmCollisionModel& model = world.model();
    ArmCollisionData& data = *s.link_data;
    place_primitives(model, ws.now, data);
    for (int k = 0; k < m; ++k) {
      for (int ob = 0; ob < s.shapes.size(); ++ob) {
        const ArmClearance pair = link_shape_nearest_3d(model, s.shapes, data, k, ob, cutoff);
        if (pair.link < 0 || !(pair.distance < cutoff)) continue;
        // n from the obstacle to the link: on_link - on_other, reversed when
        // the primitive's axis itself is inside the shape.
        Eigen::Vector3d away = pair.on_link - pair.on_other;
        const double norm = away.norm();
        if (!(norm > 1e-12)) continue;  // the axis on the surface: no direction
        away /= norm;
        if (pair.distance + model.primitive(pair.primitive).radius < 0) away = -away;
        const int e = s.pairs++;
        s.pair_link[static_cast<size_t>(e)] = k;
        s.pair_distance[e] = pair.distance;
        s.pair_bound[e] = o.damper ? o.damper_gain * (pair.distance - o.stop) / span : kReactInf;
        s.pair_closing[e] = away.dot(s.velocity.col(ob));
        // J_p: joint j <= k moves p by axis_j x (p - origin_j) (revolute) or axis_j (prismatic).
        for (int j = 0; j < m; ++j) {
          double v = 0.0;
          if (j <= k) {
            const Eigen::Vector3d axis = ws.now.joint_axes.col(j);
            v = arms.chain().link(j).joint == JointType::Prismatic
                    ? away.dot(axis)
                    : away.dot(axis.cross(pair.on_link - ws.now.joint_positions.col(j)));
          }
          s.pair_row(e, j) = v;
        }
      }
    }
  }
  s.obstacle_pairs = s.pairs;
  if (world.spatial()) s.self_pair_rows(o, cutoff);
  auto pair_approach = [&](int e, const Eigen::VectorXd& dq) {
    return s.pair_closing[e] - s.pair_row.row(e).dot(dq) / dt;
  };

  // The approach speed of point i under the step dq: n . v_o - n . J_i dq / dt.
  auto approach = [&](int i, const Eigen::VectorXd& dq) {
    double own = 0.0;  // n . J_i dq
    for (int r = 0; r < dim; ++r) own += s.away(r, i) * ws.now.jacobian.row(dim * i + r).dot(dq);
    return s.away.col(i).dot(s.point_obstacle_velocity.col(i)) - own / dt;
  };

  // Level 1: the damper rows of the points and the link pairs whose bound
  // the step would break, each held at its bound (an active set, a row added
  // per violation); below it u, the planner's step; the joint bounds over both.
  c.active = 0;
  c.link_active = 0;
  c.self_active = 0;
  std::fill(s.active.begin(), s.active.end(), 0);
  std::fill(s.pair_active.begin(), s.pair_active.end(), 0);
  c.damper_solves = 0;
  int rows = 0;  // active rows, damper_j's top rows
  s.damper_j.row(0).setZero();  // the zero row of a solve with none
  s.damper_dx[0] = 0.0;
  const int compact_rows = static_cast<int>(s.compact.size());
  auto solve_level = [&] {
    ++c.damper_solves;
    const int r = std::max(rows, 1);
    if (!o.reference_solve && r <= compact_rows) {
      s.compact[static_cast<size_t>(r - 1)].solve(s.damper_j.topRows(r), s.damper_w.head(r), s.damper_dx.head(r),
                                                  s.u, &s.bounds, c.dq, s.damper_out.head(r));
      return;
    }
    s.full_j.setZero();
    s.full_dx.setZero();
    for (int a = 0; a < rows; ++a) {
      s.full_j.row(s.slot[static_cast<size_t>(a)]) = s.damper_j.row(a);
      s.full_dx[s.slot[static_cast<size_t>(a)]] = s.damper_dx[a];
    }
    s.damper_solver.solve(s.full_j, s.damper_w, s.full_dx, s.u, &s.bounds, c.dq, s.damper_out);
  };
  for (int pass = 0; pass <= n + s.pairs; ++pass) {
    solve_level();
    if (!c.dq.allFinite() || !o.damper) break;
    bool added = false;
    for (int i = 0; i < n; ++i) {
      if (!(c.bound[i] < kReactInf) || s.active[static_cast<size_t>(i)]) continue;
      if (approach(i, c.dq) > c.bound[i] + kApproachSlack) {
        s.active[static_cast<size_t>(i)] = 1;
        const int row = rows++;
        s.slot[static_cast<size_t>(row)] = i;
        s.damper_j.row(row).setZero();
        for (int r = 0; r < dim; ++r) s.damper_j.row(row) += s.away(r, i) * ws.now.jacobian.row(dim * i + r);
        // n . J_i dq = dt (n . v_o - bound): the approach at its bound.
        s.damper_dx[row] = dt * (s.away.col(i).dot(s.point_obstacle_velocity.col(i)) - c.bound[i]);
        ++c.active;
        added = true;
      }
    }
    for (int e = 0; e < s.pairs; ++e) {
      if (!(s.pair_bound[e] < kReactInf) || s.pair_active[static_cast<size_t>(e)]) continue;
      if (pair_approach(e, c.dq) > s.pair_bound[e] + kApproachSlack) {
        s.pair_active[static_cast<size_t>(e)] = 1;
        const int row = rows++;
        s.slot[static_cast<size_t>(row)] = n + c.link_active + c.self_active;
        ++(e < s.obstacle_pairs ? c.link_active : c.self_active);
        s.damper_j.row(row) = s.pair_row.row(e);
        // n^T J_p dq = dt (n . v_o - bound): the approach at its bound.
        s.damper_dx[row] = dt * (s.pair_closing[e] - s.pair_bound[e]);
        added = true;
      }
    }
    if (!added) break;
  }
  if (!c.dq.allFinite()) {
    c.status = ControlStatus::Numerical;
    c.dq.setZero();
  }
  c.qd = c.dq * o.rate;
  c.link_pairs = s.obstacle_pairs;
  c.damped = c.active + c.link_active + c.self_active > 0;
  c.closing_speed = 0.0;
  c.damper_met = true;
  // Met up to the solver's rounding of a row held at equality.
  auto met = [](double approach_speed, double bound) {
    return !(approach_speed > bound + 1e-6 * (1.0 + std::abs(bound)));
  };
  for (int i = 0; i < n; ++i) {
    c.approach[i] = c.distance[i] < kReactInf ? approach(i, c.dq) : 0.0;
    c.closing_speed = std::max(c.closing_speed, c.approach[i]);
    if (!met(c.approach[i], c.bound[i])) c.damper_met = false;
  }
  // Per link: the pair whose approach is nearest its bound (or farthest beyond).
  c.link_distance.setConstant(kReactInf);
  c.link_approach.setZero();
  c.link_bound.setConstant(kReactInf);
  c.self_distance = kReactInf;
  for (int e = 0; e < s.pairs; ++e) {
    const int k = s.pair_link[static_cast<size_t>(e)];
    const double a = pair_approach(e, c.dq);
    if (!met(a, s.pair_bound[e])) c.damper_met = false;
    if (e >= s.obstacle_pairs) {  // the arm's own pair: not an obstacle's
      c.self_distance = std::min(c.self_distance, s.pair_distance[e]);
      continue;
    }
    c.closing_speed = std::max(c.closing_speed, a);
    const bool first = !(c.link_distance[k] < kReactInf);
    if (first || s.pair_bound[e] - a < c.link_bound[k] - c.link_approach[k] ||
        (!(s.pair_bound[e] < kReactInf) && s.pair_distance[e] < c.link_distance[k])) {
      c.link_distance[k] = s.pair_distance[e];
      c.link_approach[k] = a;
      c.link_bound[k] = s.pair_bound[e];
    }
  }
  (void)qd;
  (void)t;
  c.step_time_us = 1e-3 * static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                                  std::chrono::steady_clock::now() - t0)
                                                  .count());
  return c;
}

}  // namespace varm
