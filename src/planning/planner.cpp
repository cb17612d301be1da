#include "varm/planning/planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <Eigen/Geometry>

#include "elapsed.hpp"
#include "plan_ending.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"

namespace varm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTiny = 1e-9;  // floor of distances, keeps eq. (20)-(21) finite
constexpr double kFullTurn = 2.0 * 3.14159265358979323846;

// Point i of `d`: in a planar world its (x, y, 0), so that 2D and 3D share the code.
Eigen::Vector3d point_at(const KinematicsData& d, int i, bool spatial) {
  if (spatial) return d.points.col(i);
  return {d.points(0, i), d.points(1, i), 0.0};
}

Eigen::Vector3d lift(const Eigen::Vector2d& v) { return {v.x(), v.y(), 0.0}; }

}  // namespace

PlannerOptions hybrid_local_defaults() {
  PlannerOptions o;
  o.stall_steps = 30;
  o.stall_approach = 0.01;
  o.stall_motion = 0.05;
  o.step_growth = 2.0;
  o.posture_gain = 0.1;
  return o;
}

void validate(const PlannerOptions& o) {
  require_positive(o.search_radius, "planner", "search_radius");
  require_positive(o.k_o, "planner", "k_o");
  require_positive(o.k_g, "planner", "k_g");
  require(o.k_i > 1 && std::isfinite(o.k_i), "planner", "k_i", "a number > 1", o.k_i);
  require_positive(o.weight_unit, "planner", "weight_unit");
  require_positive(o.step, "planner", "step");
  require_positive(o.max_point_step, "planner", "max_point_step");
  require_positive(o.goal_tolerance, "planner", "goal_tolerance");
  require_non_negative(o.margin, "planner", "margin");
  require_in_range(o.max_steps, 1, 1000000, "planner", "max_steps");
  require_in_range(o.max_reweights, 0, 100, "planner", "max_reweights");
  require_in_range(o.max_halvings, 0, 30, "planner", "max_halvings");
  require_in_range(o.deadlock_steps, 1, 1000000, "planner", "deadlock_steps");
  require_non_negative(o.deadlock_progress, "planner", "deadlock_progress");
  require_in_range(o.stall_steps, 0, 1000000, "planner", "stall_steps");
  require(o.stall_approach > 0 && o.stall_approach <= 1, "planner", "stall_approach", "a number in (0, 1]",
          o.stall_approach);
  require(o.stall_motion > 0 && o.stall_motion <= 1, "planner", "stall_motion", "a number in (0, 1]", o.stall_motion);
  require(o.step_growth >= 1 && std::isfinite(o.step_growth), "planner", "step_growth", "a finite number >= 1",
          o.step_growth);
  require_non_negative(o.link_radius, "planner", "link_radius");
  require_positive(o.check_resolution, "planner", "check_resolution");
  require_positive(o.max_joint_step, "planner", "max_joint_step");
  require(o.posture_gain >= 0 && o.posture_gain <= 1, "planner", "posture_gain", "a number in [0, 1]",
          o.posture_gain);
  require_positive(o.posture_step, "planner", "posture_step");
  validate(o.solver, "planner.solver");
}

std::string to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Moved: return "moved";
    case StepStatus::AtGoal: return "at_goal";
    case StepStatus::Blocked: return "blocked";
    case StepStatus::MarginBlocked: return "margin_blocked";
    case StepStatus::Numerical: return "numerical";
    case StepStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

std::string to_string(PlanStatus s) {
  switch (s) {
    case PlanStatus::Reached: return "reached";
    case PlanStatus::Deadlock: return "deadlock";
    case PlanStatus::Stalled: return "stalled";
    case PlanStatus::StepBlocked: return "step_blocked";
    case PlanStatus::MarginBlocked: return "margin_blocked";
    case PlanStatus::StepLimit: return "step_limit";
    case PlanStatus::StartInCollision: return "start_in_collision";
    case PlanStatus::PathInCollision: return "path_in_collision";
    case PlanStatus::Numerical: return "numerical";
    case PlanStatus::TimeLimit: return "time_limit";
  }
  return "unknown";
}

std::string margin_hint(PlanStatus status, const ArmClearance& b, double margin, bool spatial) {
  if (b.link < 0 || (status != PlanStatus::StepBlocked && status != PlanStatus::MarginBlocked)) return "";
  const bool pair = b.obstacle < 0 && b.other_link >= 0;
  const std::string what = pair ? "links " + std::to_string(b.link + 1) + " and " + std::to_string(b.other_link + 1)
                                : "link " + std::to_string(b.link + 1) + " and obstacles[" +
                                      std::to_string(b.obstacle + 1) + "]";
  const std::string apart =
      std::isfinite(b.distance) ? " (" + format_length(b.distance) + " apart)" : std::string();
  if (status == PlanStatus::StepBlocked)
    return what + apart + ": every step Step 5 tried would make them meet; the hybrid planner's global search " +
           "may find a way around";
  std::string fix = "lower planner.margin";
  if (pair && spatial)
    fix += ", or add [" + std::to_string(b.link + 1) + ", " + std::to_string(b.other_link + 1) +
           "] to arm.ignore_self_pairs if the two links may touch";
  const std::string m = "planner.margin (" + format_length(margin) + ")";
  return what + apart +
         (b.distance < margin ? " are within " + m + ", and every step Step 5 tried brought them closer: "
                              : ": every step Step 5 tried would bring them within " + m + ": ") +
         fix + "; the hybrid planner's global search does not use the margin";
}

PlannerWorkspace::PlannerWorkspace(const VirtualArms& arms, const World& world, const PlannerOptions& options)
    : now(arms),
      trial(arms),
      solver(arms.dof(), std::vector<int>(static_cast<size_t>(arms.rows()), 1), options.solver),
      bounds{Eigen::VectorXd::Constant(arms.dof(), -kInf), Eigen::VectorXd::Constant(arms.dof(), kInf)},
      world(world),
      dx_star(arms.rows()),
      weights(arms.rows()),
      dq(arms.dof()),
      dx(arms.rows()),
      q_trial(arms.dof()),
      posture_u(arms.dof()),
      nearest(arms.num_points()),
      alpha(3, arms.num_points()),
      neighbour_count(static_cast<size_t>(arms.num_points()), 0),
      link_clearance_now(arms.dof()),
      link_clearance_trial(arms.dof()),
      point_colliding(static_cast<size_t>(arms.num_points()), 0),
      frozen(static_cast<size_t>(arms.dof()), 0),
      jacobian(arms.rows(), arms.dof()),
      dx_star_0(arms.rows()),
      step5{false, false, std::vector<char>(static_cast<size_t>(arms.dof()), 0),
            std::vector<int>(static_cast<size_t>(arms.num_points()), 0), 0, 0},
      point_reweights(static_cast<size_t>(arms.num_points()), 0),
      weights_0(arms.rows()),
      rounding(1e-3 * min_check_resolution(arms)),
      capacity_(world.num_obstacles() + arms.dof()) {
  world.require_arm(arms);
  validate(options);
  const int n = arms.num_points(), m = arms.dof();
  neighbours.resize(static_cast<size_t>(n * capacity_));
  // The links each point lies on: its own, and the next one too when it sits on a joint.
  for (int i = 0; i < n; ++i) {
    const PointAttachment& a = arms.point(i);
    // At (or beyond) its segment's end, on the segment's line.
    const Eigen::Vector3d& end = arms.chain().segment_end(a.link0);
    const double len = arms.chain().segment_length(a.link0);
    const Eigen::Vector3d dir = len > 0 ? Eigen::Vector3d(end / len) : Eigen::Vector3d::UnitX();
    const double along = a.offset.dot(dir);
    const bool on_axis = (a.offset - along * dir).cwiseAbs().maxCoeff() < 1e-12;
    first_link.push_back(a.link0);
    last_link.push_back(on_axis && along >= len - 1e-12 && a.link0 + 1 < m ? a.link0 + 1 : a.link0);
    point_radius.push_back(world.spatial() ? std::max(world.model().link_radius(first_link.back()),
                                                      world.model().link_radius(last_link.back()))
                                           : 0.0);
  }
  // Spatial: the links checked against a point's own (self_pairs).
  self_begin.push_back(0);
  for (int i = 0; i < n && world.spatial(); ++i) {
    const auto& pairs = world.model().self_pairs();
    const int first = first_link[static_cast<size_t>(i)], last = last_link[static_cast<size_t>(i)];
    auto checked = [&](int a, int b) {
      return std::find(pairs.begin(), pairs.end(), LinkPair{std::min(a, b), std::max(a, b)}) != pairs.end();
    };
    // Links of non-zero length strictly between link j and the point's links.
    auto between = [&](int j) {
      int count = 0;
      for (int k = std::min(j, first) + 1; k < std::max(j, last); ++k)
        count += (k < first || k > last) && world.model().segment_length(k) > 1e-9;
      return count;
    };
    // Step 1 leaves out the next-but-one links (one link between, zero-length
    // ones not counted): a wrist offset (the Panda's 8.8 cm link 6) keeps them
    // within the searched area in every configuration, and their permanent
    // push would outweigh the goal. Step 5 and the final check still check them.
    for (int j = 0; j < m; ++j)
      if ((j < first || j > last) && (checked(first, j) || checked(last, j)) && between(j) >= 2)
        self_links.push_back(j);
    self_begin.push_back(static_cast<int>(self_links.size()));
  }
  if (!world.spatial()) self_begin.assign(static_cast<size_t>(n) + 1, 0);
  // A link with no point on it: re-weight the point nearest to its middle along the arm.
  double start = 0.0;
  for (int k = 0; k < m; ++k) {
    const double mid = start + 0.5 * arms.chain().segment_length(k);
    int best = n - 1;
    for (int i = 0; i < n; ++i)
      if (std::abs(arms.arc_length(i) - mid) < std::abs(arms.arc_length(best) - mid)) best = i;
    fallback_point.push_back(best);
    start += arms.chain().segment_length(k);
  }
}

void PlannerWorkspace::set_goal(const VirtualArms& arms, const GoalTarget& t) {
  target = t;
  const int n = arms.num_points(), m = arms.dof();
  const bool planar = arms.chain().is_planar();
  point_goals.setZero(3, n);
  if (t.kind == GoalKind::Joints) {
    KinematicsData at_goal(arms);
    compute_positions(arms, t.joints, at_goal);
    point_goals = at_goal.points;
    if (planar) point_goals.row(2).setZero();
  }
  q_check.resize(m);
  rotation_rows = t.kind == GoalKind::Pose ? (planar ? 1 : 3) : 0;
  const Eigen::Index rows = arms.rows() + rotation_rows;
  if (solver.rows() != rows) solver = PrioritySolver(m, std::vector<int>(static_cast<size_t>(rows), 1), solver.options());
  dx_star.resize(rows);
  weights.resize(rows);
  dx.resize(rows);
  dx_star_0.resize(rows);
  weights_0.resize(rows);
  jacobian.resize(rows, m);
  approach_solver.reset();
  if (rotation_rows > 0) {
    // The tip's rows (the end-point's and the rotation's) at level 1, the other points' at 2.
    std::vector<int> levels(static_cast<size_t>(rows), 2);
    const int dim = static_cast<int>(arms.rows() / n);
    for (Eigen::Index r = dim * (n - 1); r < rows; ++r) levels[static_cast<size_t>(r)] = 1;
    approach_solver.emplace(m, levels, solver.options());
    // A first solve sizes the buffers its two levels need (planner_step allocates nothing).
    for (Eigen::Index r = 0; r < rows; ++r)
      for (int c = 0; c < m; ++c) jacobian(r, c) = std::cos(1.0 + r + 0.7 * c * (r + 1));
    weights.setOnes();
    dx_star.setOnes();
    StepBounds free_bounds{Eigen::VectorXd::Constant(m, -1.0), Eigen::VectorXd::Constant(m, 1.0)};
    posture_u.setZero();
    approach_solver->solve(jacobian, weights, dx_star, posture_u, &free_bounds, dq, dx);
    approach_solver->solve(jacobian, weights, dx_star, no_posture, &free_bounds, dq, dx);
  }
}

bool PlannerWorkspace::has_goal(const GoalTarget& t) const {
  if (t.kind != target.kind) return false;
  switch (t.kind) {
    case GoalKind::Point: return t.position == target.position;
    case GoalKind::Pose: return t.position == target.position && t.orientation == target.orientation;
    case GoalKind::Joints:
      return t.joints.size() == target.joints.size() && t.joints == target.joints && point_goals.cols() > 0;
  }
  return false;
}

void tip_rotation_jacobian(const VirtualArms& arms, const KinematicsData& kin, Eigen::Ref<Eigen::MatrixXd> out) {
  const Chain& chain = arms.chain();
  const bool planar = chain.is_planar();
  for (int k = 0; k < chain.dof(); ++k) {
    const bool revolute = chain.link(k).joint == JointType::Revolute;
    if (planar)
      out(0, k) = revolute ? kin.joint_axes(2, k) : 0.0;
    else
      out.col(k) = revolute ? Eigen::Vector3d(kin.joint_axes.col(k)) : Eigen::Vector3d::Zero();
  }
}

Eigen::Vector3d tip_rotation_error(const KinematicsData& kin, const Eigen::Matrix3d& goal, bool planar) {
  const Eigen::Matrix3d r = goal * kin.tip.linear().transpose();
  if (planar) return {0.0, 0.0, std::remainder(std::atan2(r(1, 0), r(0, 0)), kFullTurn)};
  const Eigen::AngleAxisd aa(Eigen::Quaterniond(r).normalized());
  return aa.angle() * aa.axis();
}

double goal_measure(const VirtualArms& arms, const GoalTarget& t, const Eigen::VectorXd& q, double rotation_length) {
  const int n = arms.num_points();
  const bool planar = arms.chain().is_planar();
  KinematicsData kin(arms);
  compute_positions(arms, q, kin);
  const int dim = planar ? 2 : 3;
  if (t.kind == GoalKind::Joints) {
    KinematicsData at_goal(arms);
    compute_positions(arms, t.joints, at_goal);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += (at_goal.points.col(i) - kin.points.col(i)).head(dim).norm();
    return sum / n;
  }
  const double dg = (t.position - kin.points.col(n - 1)).head(dim).norm();
  if (t.kind == GoalKind::Point) return dg;
  return dg + rotation_length * tip_rotation_error(kin, t.orientation, planar).norm();
}

namespace {

// Step 1 in a planar world: obstacles within the searched area, and the
// arm's own links that the point is neither on nor next to.
int planar_neighbours(const VirtualArms& arms, const World& world, const PlannerOptions& o, const PlannerWorkspace& ws,
                      int i, const Eigen::Vector2d& p, Neighbour* list) {
  const Obstacles& obstacles = world.obstacles();
  int count = 0;
  for (int k = 0; k < obstacles.size(); ++k) {
    const PointProximity pp = point_distance(obstacles[k], p);
    const double d = pp.distance - o.link_radius;
    if (d < o.search_radius) list[count++] = {std::max(d, kTiny), lift(pp.closest), lift(pp.away), k, -1};
  }
  if (o.self_collision)
    for (int j = 0; j < arms.dof(); ++j) {
      if (j >= ws.first_link[static_cast<size_t>(i)] - 1 && j <= ws.last_link[static_cast<size_t>(i)] + 1)
        continue;
      const Eigen::Vector2d a = link_start(ws.now, j), b = link_end(ws.now, j);
      // A lower bound on the distance (the link lies within half its length
      // of its middle) skips links beyond the searched area.
      if ((p - 0.5 * (a + b)).norm() - 0.5 * (b - a).norm() - 2 * o.link_radius >= o.search_radius)
        continue;
      const Eigen::Vector2d c = closest_point_on_segment(p, a, b);
      const Eigen::Vector2d v = p - c;
      const double dist = v.norm();
      const double d = dist - 2 * o.link_radius;
      if (d < o.search_radius)
        list[count++] = {std::max(d, kTiny), lift(c),
                         dist > 0 ? lift(v / dist) : Eigen::Vector3d(Eigen::Vector3d::UnitX()), -1, j};
    }
  return count;
}

// Step 1 in a spatial world: the shapes within the searched ball, and the
// links checked against the point's own (ArmCollisionModel::self_pairs), each
// by its nearest primitive. Distances are from the point's surface (the
// largest primitive radius of its links) to the surfaces.
int spatial_neighbours(const World& world, const PlannerOptions& o, const PlannerWorkspace& ws, int i,
                       const Eigen::Vector3d& p, Neighbour* list) {
  const ArmCollisionModel& model = world.model();
  const Shapes& shapes = world.shapes();
  const double r = ws.point_radius[static_cast<size_t>(i)];
  int count = 0;
  for (int k = 0; k < shapes.size(); ++k) {
    // The distance to the shape's bounding box is a lower bound of the distance to it.
    if (shapes.box(k).exteriorDistance(p) - r >= o.search_radius) continue;
    const ShapeProximity sp = point_proximity(shapes[k], p);
    const double d = sp.distance - r;
    if (d < o.search_radius) list[count++] = {std::max(d, kTiny), sp.on_shape, sp.away, k, -1};
  }
  const ArmCollisionData& placed = *ws.world.arm;
  // The squared distance from p to a box (radii included): a lower bound.
  auto box2 = [&p](const auto& lo, const auto& hi) { return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm(); };
  // Whether what lies at squared distance >= d2 from p cannot come nearer
  // than `limit` (finite): with a slack of 1e-12 of the magnitudes, clear of
  // the rounding of the exact distance below.
  auto beyond = [r](double d2, double limit) {
    const double reach = limit + r;
    if (!(reach > 0)) return false;
    const double bound = reach + 1e-12 * (std::abs(limit) + r);
    return d2 > bound * bound;
  };
  for (int s = ws.self_begin[static_cast<size_t>(i)]; s < ws.self_begin[static_cast<size_t>(i) + 1]; ++s) {
    const int j = ws.self_links[static_cast<size_t>(s)];
    // A link whose box lies beyond the searched ball is no neighbour.
    if (beyond(box2(placed.link_lo.col(j), placed.link_hi.col(j)), o.search_radius)) continue;
    Neighbour best{std::numeric_limits<double>::infinity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), -1, j};
    for (int q = model.link_begin(j); q < model.link_end(j); ++q) {
      // A primitive whose box is no nearer than the best so far (or the ball) cannot beat it.
      if (beyond(box2(placed.lo.col(q), placed.hi.col(q)), std::min(best.distance, o.search_radius))) continue;
      const Eigen::Vector3d a = placed.a.col(q), b = placed.b.col(q);
      const Eigen::Vector3d ab = b - a;
      const double len2 = ab.squaredNorm();
      const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const Eigen::Vector3d c = a + t * ab;
      const Eigen::Vector3d v = p - c;
      const double dist = v.norm();
      const double d = dist - model.primitive(q).radius - r;
      if (d < best.distance)
        best = {d, c, dist > 0 ? Eigen::Vector3d(v / dist) : Eigen::Vector3d(Eigen::Vector3d::UnitZ()), -1, j};
    }
    if (best.distance < o.search_radius) {
      best.distance = std::max(best.distance, kTiny);
      list[count++] = best;
    }
  }
  return count;
}

// 1/step: the posture level's gain toward a joint target when
// PlannerOptions::posture_gain is 0 (the joints the points leave free close
// half their distance per step, at most posture_step).
constexpr double kGoalPostureGain = 0.5;

// The posture level's u (eq. 12) at q into ws.posture_u: `gain` times
// the target minus q, per joint at most `cap`. False when it is off.
bool posture_vector(const Chain& chain, double gain, double cap, const Eigen::VectorXd& target, PlannerWorkspace& ws,
                    const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (!(gain > 0) || target.size() != q.size()) return false;
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& link = chain.link(k);
    const double d = target[k] - q[k];
    const double to = !link.limits && link.joint == JointType::Revolute ? std::remainder(d, 2 * EIGEN_PI) : d;
    ws.posture_u[k] = std::clamp(gain * to, -cap, cap);
  }
  return true;
}

// Steps 1 and 2-1 for point i at p: its neighbours into ws (their count is
// returned), d*_oi into ws.nearest[i] (infinity when none) and, in `avoid`,
// the sum of the directions away from them weighted by 1/d_oi(k) (zero when
// none), made a unit vector (the paper's) or, with o.mean_avoidance, divided
// by the sum of the weights: the same direction, 1 long when the pushes
// agree and shorter as they cancel.
int point_avoidance(const VirtualArms& arms, const World& world, const PlannerOptions& o, PlannerWorkspace& ws,
                    int i, const Eigen::Vector3d& p, Eigen::Vector3d& avoid) {
  Neighbour* list = &ws.neighbours[static_cast<size_t>(i * ws.capacity())];
  const int count = world.spatial() ? spatial_neighbours(world, o, ws, i, p, list)
                                    : planar_neighbours(arms, world, o, ws, i, p.head<2>(), list);
  ws.neighbour_count[static_cast<size_t>(i)] = count;
  avoid.setZero();
  double nearest = kInf, total = 0.0;
  for (int k = 0; k < count; ++k) {
    avoid += list[k].away / list[k].distance;
    total += 1.0 / list[k].distance;
    nearest = std::min(nearest, list[k].distance);
  }
  if (o.mean_avoidance) {
    if (total > 0) avoid /= total;
  } else {
    const double an = avoid.norm();
    if (an > 0) avoid /= an;
  }
  ws.nearest[i] = nearest;
  return count;
}

}  // namespace

void plan_point_motion(const VirtualArms& arms, const World& world, const Eigen::Vector3d& goal,
                       const PlannerOptions& o, PlannerWorkspace& ws, int i) {
  const int n = arms.num_points(), dim = world.dim();
  const Eigen::Vector3d p = point_at(ws.now, i, world.spatial());
  Eigen::Vector3d avoid;
  const int count = point_avoidance(arms, world, o, ws, i, p, avoid);
  const double nearest = ws.nearest[i];
  Eigen::Vector3d alpha = avoid;
  const double f = o.step * ws.step_scale * arms.arc_length(i) / arms.arc_length(n - 1);  // f(i), increasing in s_i
  double delta = std::min(f, nearest);                                     // eq. (19)
  const double du = nearest / o.weight_unit;
  double w = count > 0 ? o.k_o / (du * du) : 1.0;  // eq. (20)
  if (i == n - 1) {
    // The actual end-point: plus the unit direction to the goal, normalised.
    const Eigen::Vector3d g = (world.spatial() ? goal : lift(goal.head<2>())) - p;
    const double dg = g.norm();
    if (dg > 0) alpha += g / dg;
    const double norm = alpha.norm();
    alpha = norm > 1e-12 ? Eigen::Vector3d(alpha / norm) : Eigen::Vector3d(Eigen::Vector3d::Zero());
    delta = std::min(delta, dg);  // do not overshoot the goal
    const double kg = o.k_g / (std::max(dg, 0.5 * o.goal_tolerance) / o.weight_unit);
    w = count > 0 ? w + kg : kg;  // eq. (21)
  }
  ws.alpha.col(i) = alpha;
  ws.dx_star.segment(dim * i, dim) = delta * alpha.head(dim);  // eq. (18)
  ws.weights.segment(dim * i, dim).setConstant(w);
}

namespace {

// The tolerance of a pose target's position, m.
double pose_tolerance(const GoalTarget& t) { return t.position_tolerance.value_or(0.001); }

// Steps 1-3 for point i toward a pose or joint target (ws.target), at `now`:
// as plan_point_motion, with point i's own goal g_i where it has one (joints:
// every point, its position at the goal configuration; pose: the end-point,
// the target's position): alpha_i the unit sum of the avoidance and the
// direction to g_i, delta_i = min(f(i), d*_oi, d_gi) (eq. 18-19) and the goal
// weight k_g / d_gi of eq. (21) beside eq. (20)'s. Beyond the paper, the
// avoidance direction fades as the goal comes nearer than the nearest
// obstacle (times d_gi / d*_oi), so that a goal near a surface is not held
// off by it. In the pose's final approach the end-point heads straight for its goal.
void goal_point_motion(const VirtualArms& arms, const World& world, const PlannerOptions& o, PlannerWorkspace& ws,
                       int i, bool approach) {
  const int n = arms.num_points(), dim = world.dim();
  const bool spatial = world.spatial();
  const GoalTarget& t = ws.target;
  const Eigen::Vector3d p = point_at(ws.now, i, spatial);
  Eigen::Vector3d avoid;
  const int count = point_avoidance(arms, world, o, ws, i, p, avoid);
  const double nearest = ws.nearest[i];
  Eigen::Vector3d alpha = avoid;
  const double f = o.step * ws.step_scale * arms.arc_length(i) / arms.arc_length(n - 1);  // f(i)
  double delta = std::min(f, nearest);                                                   // eq. (19)
  const double du = nearest / o.weight_unit;
  double w = count > 0 ? o.k_o / (du * du) : 1.0;  // eq. (20)
  if (t.kind == GoalKind::Joints || i == n - 1) {
    const Eigen::Vector3d target =
        t.kind == GoalKind::Joints ? Eigen::Vector3d(ws.point_goals.col(i))
                                   : (spatial ? t.position : Eigen::Vector3d(t.position.x(), t.position.y(), 0.0));
    const Eigen::Vector3d g = target - p;
    const double dg = g.norm();
    if (approach && i == n - 1) {
      alpha = dg > 0 ? Eigen::Vector3d(g / dg) : Eigen::Vector3d(Eigen::Vector3d::Zero());
      delta = dg;
    } else {
      alpha = count > 0 ? Eigen::Vector3d(std::min(1.0, dg / nearest) * avoid) : Eigen::Vector3d::Zero();
      if (dg > 0) alpha += g / dg;
      const double norm = alpha.norm();
      alpha = norm > 1e-12 ? Eigen::Vector3d(alpha / norm) : Eigen::Vector3d(Eigen::Vector3d::Zero());
      delta = std::min(delta, dg);
    }
    const double tolerance = t.kind == GoalKind::Pose ? pose_tolerance(t) : o.goal_tolerance;
    const double kg = o.k_g / (std::max(dg, 0.5 * tolerance) / o.weight_unit);
    w = count > 0 ? w + kg : kg;  // eq. (21)
  }
  ws.alpha.col(i) = alpha;
  ws.dx_star.segment(dim * i, dim) = delta * alpha.head(dim);  // eq. (18)
  ws.weights.segment(dim * i, dim).setConstant(w);
}

// The errors of the configuration at `kin` (q) against ws.target: the
// measure (StepResult::goal_distance), the tip's distance d_g, the
// orientation and joint errors, and whether the target is met.
struct StepError {
  double measure = 0.0, tip = 0.0;
  double orientation = std::numeric_limits<double>::quiet_NaN();
  double joint = std::numeric_limits<double>::quiet_NaN();
  bool met = false;
  bool points_near = false;  ///< joints: every point within `step` of its goal
};

StepError step_error(const VirtualArms& arms, const World& world, const PlannerOptions& o, const PlannerWorkspace& ws,
                     const KinematicsData& kin, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int n = arms.num_points();
  const bool spatial = world.spatial();
  const GoalTarget& t = ws.target;
  StepError e;
  if (t.kind == GoalKind::Joints) {
    e.points_near = true;
    for (int i = 0; i < n; ++i) {
      const double d = (Eigen::Vector3d(ws.point_goals.col(i)) - point_at(kin, i, spatial)).norm();
      e.measure += d;
      e.points_near = e.points_near && d <= o.step;
      if (i == n - 1) e.tip = d;
    }
    double worst = 0.0;
    for (int k = 0; k < arms.dof(); ++k) {
      const LinkSpec& link = arms.chain().link(k);
      const double d = q[k] - t.joints[k];
      worst = std::max(worst, std::abs(!link.limits && link.joint == JointType::Revolute
                                           ? std::remainder(d, kFullTurn) : d));
    }
    e.joint = worst;
    e.met = worst <= t.joint_tolerance;
    return e;
  }
  const Eigen::Vector3d goal = spatial ? t.position : Eigen::Vector3d(t.position.x(), t.position.y(), 0.0);
  e.tip = (goal - point_at(kin, n - 1, spatial)).norm();
  e.measure = e.tip;
  if (t.kind == GoalKind::Point) {
    e.met = e.tip <= t.position_tolerance.value_or(o.goal_tolerance);
    return e;
  }
  e.orientation = tip_rotation_error(kin, t.orientation, !spatial).norm();
  e.measure += o.search_radius * e.orientation;
  e.met = e.tip <= pose_tolerance(t) && e.orientation <= t.orientation_tolerance;
  return e;
}

void fill_step_error(const StepError& e, StepResult& r) {
  r.goal_distance = e.measure;
  r.orientation_error = e.orientation;
  r.joint_error = e.joint;
  r.met = e.met;
}

// Link k's nearest pair at ws.trial right after link_clearances there with
// `cutoff`: in a spatial world the one that query found (ArmCollisionData::
// nearest), without a second query.
ArmClearance trial_link_nearest(const VirtualArms& arms, const World& world, PlannerWorkspace& ws, int k,
                                double cutoff) {
  if (world.spatial()) return ws.world.arm->nearest[static_cast<size_t>(k)];
  return link_nearest(arms, world, ws.trial, ws.world, k, cutoff);
}

// Steps 1-5 toward `goal` (the Vector3d step: t == nullptr) or toward
// ws.target (t != nullptr: a pose or joint target; a point target goes the
// Vector3d way with its own tolerance).
StepResult step_toward(const VirtualArms& arms, const World& world, const Eigen::Vector3d& goal_in,
                       const GoalTarget* t, const PlannerOptions& o, PlannerWorkspace& ws,
                       Eigen::Ref<Eigen::VectorXd> q, const Deadline& deadline) {
  const int n = arms.num_points(), m = arms.dof(), dim = world.dim();
  const bool spatial = world.spatial();
  const Eigen::Vector3d goal = spatial ? goal_in : lift(goal_in.head<2>());
  const int rot = t ? ws.rotation_rows : 0;  // the tip's rotation rows (pose)
  const Eigen::Index point_rows = arms.rows();
  StepResult r;
  // Step 5's memory (off by default): the last step's, valid again only
  // after this one moves with joints held still.
  PlannerWorkspace::Step5Memory& memory = ws.step5;
  const bool recall = memory.remember && memory.valid;
  memory.valid = false;
  compute_kinematics(arms, q, ws.now);
  StepError e_now;
  if (t) {
    e_now = step_error(arms, world, o, ws, ws.now, q);
    ws.goal_distance = e_now.tip;
  } else {
    ws.goal_distance = (goal - point_at(ws.now, n - 1, spatial)).norm();
  }
  // Step 5 compares clearances below `margin` only (c <= 0, or c < margin and
  // c < the clearance before): in 3D, where exact clearances cost most of a
  // step, what lies farther is not measured exactly. The grown step needs
  // the clearance before the step up to step_growth * search_radius.
  const double cutoff = spatial ? std::max(o.margin, kTiny) : kInf;
  const bool grows = o.step_growth > 1;
  const double cutoff_now = spatial && grows ? std::max(cutoff, o.step_growth * o.search_radius) : cutoff;
  link_clearances(arms, world, ws.now, ws.world, ws.link_clearance_now, cutoff_now);  // places the primitives at `now`
  r.goal_distance = ws.goal_distance;
  if (t) fill_step_error(e_now, r);
  r.clearance = ws.link_clearance_now.minCoeff();
  // f(n) = step * clamp(c / r, 1, step_growth), at most max(step, max_point_step).
  const double ratio = r.clearance / o.search_radius;
  const double most = std::max(1.0, std::min(o.step_growth, o.max_point_step / o.step));
  ws.step_scale = grows && ratio > 1 ? std::min(ratio, most) : 1.0;
  if (t ? e_now.met : ws.goal_distance <= o.goal_tolerance) {
    r.status = StepStatus::AtGoal;
    return r;
  }
  if (t && t->kind == GoalKind::Joints && e_now.points_near) {
    // Every point near its goal: the straight joint-space motion to the goal
    // configuration, when the world's piece check finds it clear.
    PathCheckOptions check;
    check.resolution = o.check_resolution;
    const double c0 = clearance(arms, world, ws.now, ws.world);
    ws.q_trial = q;
    const PieceCheckResult piece =
        check_piece(arms, world, ws.q_trial, t->joints, c0, check, true, ws.trial, ws.world, ws.q_check, deadline);
    if (piece.collision_free) {
      q = t->joints;
      compute_positions(arms, q, ws.trial);
      link_clearances(arms, world, ws.trial, ws.world, ws.link_clearance_trial, cutoff);
      r.status = StepStatus::Moved;
      r.final_step = true;
      fill_step_error(step_error(arms, world, o, ws, ws.trial, q), r);
      r.clearance = ws.link_clearance_trial.minCoeff();
      return r;
    }
    // Otherwise on by Steps 1-5; the primitives back at `now`.
    link_clearances(arms, world, ws.now, ws.world, ws.link_clearance_now, cutoff_now);
  }
  // Pose: the final approach once the tip is within a step of its pose.
  const double rotation_step = o.step * ws.step_scale / o.search_radius;  // rad: f(n) over the searched radius
  const bool approach = rot > 0 && e_now.tip <= o.step * ws.step_scale && e_now.orientation <= rotation_step;
  // Steps 1-3, point by point.
  for (int i = 0; i < n; ++i) {
    if (t)
      goal_point_motion(arms, world, o, ws, i, approach);
    else
      plan_point_motion(arms, world, goal, o, ws, i);
  }
  if (rot > 0) {
    // Pose: the tip's rotation rows, toward the goal orientation by at most
    // rotation_step, weighted as the end-point's rows (eq. 21): more would
    // pin the tip's orientation against its way to the position.
    const Eigen::Vector3d err = tip_rotation_error(ws.now, t->orientation, !spatial);
    const double angle = err.norm();
    const double step = approach ? angle : std::min(angle, rotation_step);
    const Eigen::Vector3d d = angle > 0 ? Eigen::Vector3d(err * (step / angle)) : Eigen::Vector3d::Zero();
    if (spatial)
      ws.dx_star.tail<3>() = d;
    else
      ws.dx_star[point_rows] = d.z();
    ws.weights.tail(rot).setConstant(ws.weights[dim * (n - 1)]);
    ws.jacobian.topRows(point_rows) = ws.now.jacobian;
    tip_rotation_jacobian(arms, ws.now, ws.jacobian.bottomRows(rot));
  }
  r.commanded = ws.dx_star.segment(dim * (n - 1), dim).norm();
  ws.dx_star_0 = ws.dx_star;
  int reweights_left = o.max_reweights, halvings_left = o.max_halvings, frozen = 0;
  bool solve = true, freezing = false;
  std::fill(ws.frozen.begin(), ws.frozen.end(), 0);
  // The joint limits hold in the step itself (options.solver.limits): the
  // bounds at q, the same for every attempt.
  step_bounds(arms.chain(), q, kInf, ws.bounds);
  // Below the points' level: the posture toward the start (posture_gain) or,
  // for a joint target, toward the goal configuration (eq. 12's u).
  const bool joints = t && t->kind == GoalKind::Joints;
  const bool posture =
      joints ? posture_vector(arms.chain(), o.posture_gain > 0 ? o.posture_gain : kGoalPostureGain, o.posture_step,
                              t->joints, ws, q)
             : posture_vector(arms.chain(), o.posture_gain, o.posture_step, ws.posture_target, ws, q);
  PrioritySolver& solver = approach ? *ws.approach_solver : ws.solver;
  // The memory: Unused, Trying (this attempt is the remembered step), Failed.
  enum class Recall { Unused, Trying, Failed } recalled = Recall::Unused;
  int halved = 0, halved_at_solve = 0;  // dX* halvings since the first hold, and at the last solve
  if (memory.remember) {
    std::fill(ws.point_reweights.begin(), ws.point_reweights.end(), 0);
    ws.weights_0 = ws.weights;
  }
  // Whether link k fails Step 5 at the trial (clearance 0, or below the
  // margin and below what it was, beyond the rounding of a pair held rigid).
  auto failing = [&](int k) {
    const double c = ws.link_clearance_trial[k];
    return !(c > 0.0) || (c < o.margin && c < ws.link_clearance_now[k] - ws.rounding);
  };
  // The joints [lo, hi] that move failing link k's pair against each other
  // (a link against an obstacle: every joint up to it); false with no pair.
  auto held_joints = [&](int k, int& lo, int& hi) {
    const ArmClearance pair = trial_link_nearest(arms, world, ws, k, cutoff);
    if (pair.link < 0) return false;
    lo = pair.obstacle >= 0 ? 0 : pair.link + 1;
    hi = std::min(pair.obstacle >= 0 ? pair.link : pair.other_link, m - 1);
    return true;
  };
  // J with the held joints' columns zero.
  auto hold_columns = [&] {
    ws.jacobian.topRows(point_rows) = ws.now.jacobian;
    if (rot > 0) tip_rotation_jacobian(arms, ws.now, ws.jacobian.bottomRows(rot));
    for (int k = 0; k < m; ++k)
      if (ws.frozen[static_cast<size_t>(k)]) ws.jacobian.col(k).setZero();
  };
  for (int attempt = 0;; ++attempt) {
    // Step 4: eq. (11), (13), (14). After a halving of dX* alone W and J are
    // unchanged, and the step, linear in dX*, is halved without a new solve.
    if (solve) {
      // A re-weighted solve costs as much as the first: not past the deadline.
      if (attempt > 0 && deadline.expired()) {
        r.status = StepStatus::TimeLimit;
        return r;
      }
      const PriorityResult ik = solver.solve(frozen > 0 || rot > 0 ? ws.jacobian : ws.now.jacobian, ws.weights,
                                             ws.dx_star, posture ? ws.posture_u : ws.no_posture, &ws.bounds, ws.dq,
                                             ws.dx);
      r.rank = ik.rank;
      for (int k = 0; k < m && frozen > 0; ++k)
        if (ws.frozen[static_cast<size_t>(k)]) ws.dq[k] = 0.0;  // exactly: their column of J is zero
      if (!ws.dq.allFinite() || !ws.dx.allFinite()) {
        r.status = StepStatus::Numerical;
        return r;
      }
      halved_at_solve = halved;
      if (recalled == Recall::Trying)  // the remembered step's halvings after its solve
        for (int h = 0; h < memory.halvings_after_solve; ++h) {
          ws.dx_star *= 0.5;
          ws.dq *= 0.5;
          ws.dx *= 0.5;
        }
    }
    // The step is first order: keep the largest predicted point motion bounded,
    // and the joint step itself (near a singularity a small J dq can need a huge dq).
    double largest = 0.0;
    for (int i = 0; i < n; ++i) largest = std::max(largest, ws.dx.segment(dim * i, dim).norm());
    const double joint = ws.dq.cwiseAbs().maxCoeff();
    const double scale = std::min(largest > o.max_point_step ? o.max_point_step / largest : 1.0,
                                  joint > o.max_joint_step ? o.max_joint_step / joint : 1.0);
    ws.q_trial = q + scale * ws.dq;
    for (int k = 0; k < m; ++k) {
      const auto& lim = arms.chain().link(k).limits;
      if (lim) ws.q_trial[k] = std::clamp(ws.q_trial[k], lim->lower, lim->upper);
    }
    // Step 5: the points' new positions and the links between them. A link
    // fails when its clearance would fall to 0, or below the margin and below
    // what it was (beyond the rounding of a pair held rigid).
    compute_positions(arms, ws.q_trial, ws.trial);
    link_clearances(arms, world, ws.trial, ws.world, ws.link_clearance_trial, cutoff);
    std::fill(ws.point_colliding.begin(), ws.point_colliding.end(), 0);
    bool colliding = false, collides = false;
    int worst = -1;
    for (int k = 0; k < m; ++k) {
      const double c = ws.link_clearance_trial[k];
      if (failing(k)) {
        colliding = true;
        collides = collides || !(c > 0.0);
        if (worst < 0 || c < ws.link_clearance_trial[worst]) worst = k;
        bool marked = false;
        for (int i = 0; i < n; ++i)
          if (ws.first_link[static_cast<size_t>(i)] <= k && k <= ws.last_link[static_cast<size_t>(i)]) {
            ws.point_colliding[static_cast<size_t>(i)] = 1;
            marked = true;
          }
        if (!marked) ws.point_colliding[static_cast<size_t>(ws.fallback_point[static_cast<size_t>(k)])] = 1;
      }
    }
    if (!colliding) {
      q = ws.q_trial;
      r.status = StepStatus::Moved;
      if (t)
        fill_step_error(step_error(arms, world, o, ws, ws.trial, q), r);
      else
        r.goal_distance = (goal - point_at(ws.trial, n - 1, spatial)).norm();
      r.clearance = ws.link_clearance_trial.minCoeff();
      r.frozen = frozen;
      r.remembered = recalled == Recall::Trying;
      if (memory.remember && frozen > 0) {
        if (!r.remembered) {  // what this step's Step 5 ended with
          memory.frozen = ws.frozen;
          memory.reweights = ws.point_reweights;
          memory.halvings_before_solve = halved_at_solve;
          memory.halvings_after_solve = halved - halved_at_solve;
        }
        memory.valid = true;
      }
      return r;
    }
    if (recall && recalled == Recall::Unused && attempt == 0) {
      // The memory applies when its held joints hold every failing link's pair.
      bool held = true;
      for (int k = 0; k < m && held; ++k) {
        int lo = 0, hi = -1;
        if (!failing(k)) continue;
        if (!held_joints(k, lo, hi)) held = false;
        for (int j = lo; j <= hi && held; ++j) held = memory.frozen[static_cast<size_t>(j)] != 0;
      }
      if (held) {
        // The remembered step: its re-weightings, its held joints, dX* halved as it was.
        recalled = Recall::Trying;
        r.blocking = trial_link_nearest(arms, world, ws, worst, cutoff);
        if (ws.link_clearance_now[worst] < cutoff_now) r.blocking.distance = ws.link_clearance_now[worst];
        r.blocking.on_link = r.blocking.on_other = Eigen::Vector3d::Zero();
        for (int i = 0; i < n; ++i)
          for (int c = 0; c < memory.reweights[static_cast<size_t>(i)]; ++c) ws.weights.segment(dim * i, dim) *= o.k_i;
        frozen = 0;
        for (int k = 0; k < m; ++k) frozen += (ws.frozen[static_cast<size_t>(k)] = memory.frozen[static_cast<size_t>(k)]);
        ws.dx_star = ws.dx_star_0;
        for (int h = 0; h < memory.halvings_before_solve; ++h) ws.dx_star *= 0.5;
        hold_columns();
        solve = true;
        continue;
      }
    }
    if (recalled == Recall::Trying) {
      // The remembered step fails: Step 5 from its first attempt, as without the memory.
      recalled = Recall::Failed;
      ws.weights = ws.weights_0;
      ws.dx_star = ws.dx_star_0;
      std::fill(ws.frozen.begin(), ws.frozen.end(), 0);
      frozen = 0;
      r.blocking = {};
      hold_columns();
      solve = true;
      continue;
    }
    if (reweights_left > 0) {
      for (int i = 0; i < n; ++i)
        if (ws.point_colliding[static_cast<size_t>(i)]) {
          ws.weights.segment(dim * i, dim) *= o.k_i;
          if (memory.remember) ++ws.point_reweights[static_cast<size_t>(i)];
        }
      --reweights_left;
      ++r.reweights;
      solve = true;
      continue;
    }
    if (halvings_left > 0) {
      ws.dx_star *= 0.5;
      ws.dq *= 0.5;
      ws.dx *= 0.5;
      --halvings_left;
      ++r.halvings;
      if (freezing) ++halved;
      solve = false;
      continue;
    }
    // Neither did: hold still the joints that move each failing link's pair
    // against each other (a link against an obstacle: every joint up to it),
    // so that the pair keeps its distance and the rest of the arm moves, from
    // the whole dX* again; at most one such solve per joint.
    bool more = false;
    for (int k = 0; k < m; ++k) {
      int lo = 0, hi = -1;
      if (!failing(k) || !held_joints(k, lo, hi)) continue;
      for (int j = lo; j <= hi; ++j)
        if (!ws.frozen[static_cast<size_t>(j)]) {
          ws.frozen[static_cast<size_t>(j)] = 1;
          ++frozen;
          more = true;
        }
    }
    // The pair of the nearest failing link, with its clearance before the
    // step (exact below the cutoff): what holds the arm, or what stops it.
    r.blocking = trial_link_nearest(arms, world, ws, worst, cutoff);
    if (ws.link_clearance_now[worst] < cutoff_now) r.blocking.distance = ws.link_clearance_now[worst];
    r.blocking.on_link = r.blocking.on_other = Eigen::Vector3d::Zero();
    if (!more || frozen == m) {
      // Stopped: by a collision when a tried step collides, else by the margin.
      r.status = collides ? StepStatus::Blocked : StepStatus::MarginBlocked;
      r.frozen = frozen;
      return r;
    }
    if (!freezing) {
      freezing = true;
      ws.dx_star = ws.dx_star_0;
      halvings_left = o.max_halvings;
    }
    hold_columns();
    solve = true;
  }
}

}  // namespace

StepResult planner_step(const VirtualArms& arms, const World& world, const Eigen::Vector3d& goal_in,
                        const PlannerOptions& o, PlannerWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        const Deadline& deadline) {
  return step_toward(arms, world, goal_in, nullptr, o, ws, q, deadline);
}

StepResult planner_step(const VirtualArms& arms, const World& world, const GoalTarget& target,
                        const PlannerOptions& options, PlannerWorkspace& ws, Eigen::Ref<Eigen::VectorXd> q,
                        const Deadline& deadline) {
  if (target.kind == GoalKind::Point) {
    if (!target.position_tolerance)
      return step_toward(arms, world, target.position, nullptr, options, ws, q, deadline);
    PlannerOptions o = options;  // no allocation: SolverOptions holds no heap buffers
    o.goal_tolerance = *target.position_tolerance;
    return step_toward(arms, world, target.position, nullptr, o, ws, q, deadline);
  }
  if (!ws.has_goal(target)) ws.set_goal(arms, target);
  return step_toward(arms, world, target.position, &ws.target, options, ws, q, deadline);
}

namespace {

// Steps 1-5 from `start` toward `goal` (t == nullptr: the paper's point
// goal) or toward the pose or joint target *t, then the final path check.
PlanResult plan_toward(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                       const Eigen::Vector3d& goal_in, const GoalTarget* t, const PlannerOptions& options,
                       const Deadline& deadline, const detail::StepProbe* probe = nullptr,
                       bool check_unreached = true) {
  const auto t0 = detail::Clock::now();
  if (start.size() != arms.dof())
    throw InputError("start", std::to_string(arms.dof()) + " joint values",
                     std::to_string(start.size()));
  if (!start.allFinite()) throw InputError("start", "finite joint values", "a non-finite value");
  if (!goal_in.head(world.dim()).allFinite()) throw InputError("goal", "finite coordinates", "a non-finite value");
  const bool spatial = world.spatial();
  const Eigen::Vector3d goal = spatial ? goal_in : lift(goal_in.head<2>());
  PlannerWorkspace ws(arms, world, options);
  ws.posture_target = start;  // the posture level's, when on
  if (t) ws.set_goal(arms, *t);
  detail::require_check_resolution(arms, options.check_resolution);
  detail::require_start_precision(arms, start,
                                  t && t->kind == GoalKind::Pose ? std::min(options.goal_tolerance, pose_tolerance(*t))
                                                                 : options.goal_tolerance);
  PlanResult result;
  result.path.reserve(static_cast<size_t>(std::min(options.max_steps, 100000)) + 1);
  Eigen::VectorXd q = start;
  result.path.push_back(q);
  compute_positions(arms, q, ws.now);
  result.end_error = (goal - point_at(ws.now, arms.num_points() - 1, spatial)).norm();
  // Pose and joint targets: the deadlock rule on the target's error measure
  // (StepResult::goal_distance); the target met ends the plan, never a distance.
  const double start_measure = t ? step_error(arms, world, options, ws, ws.now, q).measure : result.end_error;
  detail::PlanEnding ending(start_measure, t ? -kInf : options.goal_tolerance, options.deadlock_progress,
                            options.deadlock_steps, options.max_steps,
                            {options.stall_steps, options.stall_approach, options.stall_motion,
                             point_at(ws.now, arms.num_points() - 1, spatial)});
  if (in_collision(arms, world, ws.now, ws.world)) {
    result.status = PlanStatus::StartInCollision;
  } else {
    for (;;) {
      if (deadline.expired()) {  // once per step: a clock reading costs far less
        result.status = PlanStatus::TimeLimit;
        break;
      }
      const StepResult s = t ? step_toward(arms, world, goal, &ws.target, options, ws, q, deadline)
                             : planner_step(arms, world, goal, options, ws, q, deadline);
      result.end_error = s.goal_distance;
      result.reweights += s.reweights;
      result.halvings += s.halvings;
      if (s.status == StepStatus::AtGoal) {
        result.status = PlanStatus::Reached;
        break;
      }
      if (s.status == StepStatus::Blocked || s.status == StepStatus::MarginBlocked) {
        result.status = s.status == StepStatus::Blocked ? PlanStatus::StepBlocked : PlanStatus::MarginBlocked;
        result.blocking = s.blocking;
        result.hint = margin_hint(result.status, s.blocking, options.margin, spatial);
        break;
      }
      if (s.status == StepStatus::Numerical) {
        result.status = PlanStatus::Numerical;
        break;
      }
      if (s.status == StepStatus::TimeLimit) {
        result.status = PlanStatus::TimeLimit;
        break;
      }
      ++result.steps;
      result.path.push_back(q);
      if (t && s.met) {
        result.status = PlanStatus::Reached;
        break;
      }
      if (ending.ends(result.steps, s.goal_distance, result.status, s.commanded,
                      point_at(ws.trial, arms.num_points() - 1, spatial))) {  // the positions at the new q
        // No progress while the margin held joints still: that is what stopped it.
        if ((result.status == PlanStatus::Deadlock || result.status == PlanStatus::Stalled) && s.frozen > 0) {
          result.status = PlanStatus::MarginBlocked;
          result.blocking = s.blocking;
          result.hint = margin_hint(result.status, s.blocking, options.margin, spatial);
        }
        break;
      }
      // The caller's probe (the hybrid's early global attempt) ends the plan
      // here when it says so; it never changes q or the ending rules.
      if (probe && (*probe)(result.steps, q)) {
        result.status = PlanStatus::StepLimit;
        break;
      }
    }
  }
  detail::check_plan(arms, world, options.check_resolution, deadline, goal, t, options.goal_tolerance, result,
                     check_unreached);
  result.time_ms = detail::ms_since(t0);
  return result;
}

}  // namespace

PlanResult plan(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start, const Goal& goal,
                const PlannerOptions& options, const Deadline& deadline) {
  return detail::plan_goal(arms, world, start, goal, options, options.search_radius, deadline,
                           [&](const Eigen::Vector3d& p, const GoalTarget* t, const PlannerOptions& o) {
                             return plan_toward(arms, world, start, p, t, o, deadline);
                           });
}

PlanResult plan(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                const Eigen::Vector3d& goal_in, const PlannerOptions& options, const Deadline& deadline) {
  return plan_toward(arms, world, start, goal_in, nullptr, options, deadline);
}

namespace detail {

PlanResult plan_probed(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                       const Eigen::Vector3d& goal, const PlannerOptions& options, const Deadline& deadline,
                       const StepProbe& probe, bool check_unreached) {
  return plan_toward(arms, world, start, goal, nullptr, options, deadline, probe ? &probe : nullptr, check_unreached);
}

}  // namespace detail

}  // namespace varm
