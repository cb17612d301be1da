#include "varm/planning/bench_scenes_moving.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {
namespace {
namespace moving3d {  // distinct names in the unity build

constexpr double kSelfMargin = 0.02;  // m: start and goal configuration from the ground and the arm itself
constexpr double kBaseRadius = 0.15;  // m: no obstacle within this of the base's axis ...
constexpr double kBaseAbove = 0.10;   // m: ... up to this above joint 2
constexpr double kPi = 3.14159265358979323846;
constexpr int kAttempts = 4000;       // (start, goal configuration) pairs per scene
constexpr int kObstacleTries = 300;   // draws per moving obstacle
constexpr double kTimeStep = 0.01;    // s: the sweep of an obstacle's motion against the base column

using Rng = std::mt19937;
double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uni_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

Eigen::Vector3d horizontal(Rng& rng) {
  const double a = uni(rng, -kPi, kPi);
  return {std::cos(a), std::sin(a), 0.0};
}
// A direction at most 30 degrees from the horizontal.
Eigen::Vector3d mostly_horizontal(Rng& rng) {
  const double a = uni(rng, -kPi, kPi), e = uni(rng, -kPi / 6, kPi / 6);
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

// A copy of `model` without its self pairs (obstacle-only checks).
ArmCollisionModel obstacles_only(const Chain& chain, const ArmCollisionModel& model) {
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(model.num_links()));
  for (int k = 0; k < model.num_links(); ++k)
    for (int p = model.link_begin(k); p < model.link_end(k); ++p) prims[static_cast<size_t>(k)].push_back(model.primitive(p));
  return ArmCollisionModel::with_primitives(chain, prims, {}, false);
}

}  // namespace moving3d
}  // namespace

void validate(const MovingSceneOptions& o) {
  if (!(o.obstacles >= 1 && o.obstacles <= 20))
    throw InputError("--obstacles", "1 to 20 moving obstacles per scene", std::to_string(o.obstacles));
  if (!(std::isfinite(o.min_speed) && o.min_speed > 0))
    throw InputError("--speeds", "a finite lowest speed > 0 m/s", format_number(o.min_speed));
  if (!(std::isfinite(o.max_speed) && o.max_speed >= o.min_speed && o.max_speed <= 10))
    throw InputError("--speeds", "a highest speed from the lowest (" + format_number(o.min_speed) + ") to 10 m/s",
                     format_number(o.max_speed));
  if (!(o.nominal_fraction > 0 && o.nominal_fraction <= 1))
    throw InputError("nominal_fraction", "a value in (0, 1]", format_number(o.nominal_fraction));
  if (!(std::isfinite(o.margin) && o.margin >= 0))
    throw InputError("margin", "a finite value >= 0 m", format_number(o.margin));
}

Eigen::Vector3d moving_offset(const ObstacleMotion& m, double t) {
  switch (m.kind) {
    case MotionKind::Still: return Eigen::Vector3d::Zero();
    case MotionKind::Velocity: return m.velocity * t;
    case MotionKind::Path: {
      const size_t n = m.times.size();
      Eigen::Vector3d p = m.positions.back();
      if (t <= m.times.front()) {
        p = m.positions.front();
      } else {
        for (size_t i = 1; i < n; ++i)
          if (t <= m.times[i]) {
            const double u = (t - m.times[i - 1]) / (m.times[i] - m.times[i - 1]);
            p = m.positions[i - 1] + u * (m.positions[i] - m.positions[i - 1]);
            break;
          }
      }
      // Relative to where the path puts the point at t = 0 (times are >= 0: still before the first).
      const Eigen::Vector3d p0 = m.positions.front();
      return p - p0;
    }
  }
  return Eigen::Vector3d::Zero();
}

Shape moved_shape(const Shape& s, const Eigen::Vector3d& offset) {
  switch (s.kind()) {
    case ShapeKind::Sphere: return Shape::sphere(s.center() + offset, s.radius());
    case ShapeKind::Box: return Shape::box(s.center() + offset, 2 * s.half_size(), s.rotation());
    default: throw std::logic_error("moved_shape: spheres and boxes only");
  }
}

MovingScene3d generate_moving_scene_3d(const VirtualArms& arms, const ArmCollisionModel& model,
                                       const BenchArm3d& arm, int index, unsigned seed,
                                       const MovingSceneOptions& options) {
  using namespace moving3d;
  validate(options);
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  if (arm.ready.size() != m || model.num_links() != m)
    throw std::logic_error("generate_moving_scene_3d: the ready pose or the model does not fit the arm");
  Eigen::VectorXd vmax(m);
  for (int k = 0; k < m; ++k) {
    const auto& l = chain.link(k).limits;
    vmax[k] = l && std::isfinite(l->velocity) ? l->velocity : 1.0;
  }
  // Each scene has its own stream: the seed, the index, the arm's name (a key apart from bench_scenes_3d's).
  std::vector<unsigned> key = {seed, 2000u, static_cast<unsigned>(index)};
  for (char ch : arm.name) key.push_back(static_cast<unsigned char>(ch));
  std::seed_seq seq(key.begin(), key.end());
  Rng rng(seq);

  const Shape ground = Shape::plane(Eigen::Vector3d::UnitZ(), 0.0);
  const Shapes ground_only({ground});
  const ArmCollisionModel shapes_only = obstacles_only(chain, model);
  ArmCollisionData work(model), shape_work(shapes_only);
  KinematicsData start_kin(arms), goal_kin(arms), kin(arms);
  // The arm's clearance from one shape at the frames of `k`.
  auto clearance = [&](const Shape& s, const KinematicsData& k) {
    return arm_clearance_3d(shapes_only, Shapes({s}), k, shape_work).distance;
  };
  Eigen::VectorXd start(m), qg(m), q(m);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    // Start: the ready pose jittered; goal configuration: within the limits,
    // a reach of 0.35-0.8 m from the base's axis, 0.1-0.9 m high.
    for (int k = 0; k < m; ++k) {
      const auto& l = chain.link(k).limits;
      start[k] = arm.ready[k] + uni(rng, -0.15, 0.15);
      const double lo = std::max(l ? l->lower : -kPi, arm.ready[k] - kPi);
      const double hi = std::min(l ? l->upper : kPi, arm.ready[k] + kPi);
      if (l) start[k] = std::clamp(start[k], l->lower, l->upper);
      qg[k] = uni(rng, lo, hi);
    }
    compute_positions(arms, start, start_kin);
    compute_positions(arms, qg, goal_kin);
    const Eigen::Vector3d goal = goal_kin.tip.translation();
    if (goal.head<2>().norm() < 0.35 || goal.head<2>().norm() > 0.8 || goal.z() < 0.1 || goal.z() > 0.9) continue;
    if (!(arm_clearance_3d(model, ground_only, start_kin, work).distance > kSelfMargin) ||
        !(arm_clearance_3d(model, ground_only, goal_kin, work).distance > kSelfMargin))
      continue;
    // Only the moving obstacles make the problem: the straight line is free of the still world.
    if (!check_path(arms, model, ground_only, {start, qg}).collision_free) continue;
    // The nominal motion: constant speed along the line, no joint above its share of its limit.
    double duration = 0.0;
    for (int k = 0; k < m; ++k)
      duration = std::max(duration, std::abs(qg[k] - start[k]) / (options.nominal_fraction * vmax[k]));
    duration = std::max(duration, 0.5);
    const double scene_duration = std::max(10.0, 3 * duration);
    auto at = [&](double t) { return start + std::clamp(t / duration, 0.0, 1.0) * (qg - start); };

    MovingScene3d s;
    s.obstacles = {ground};
    s.motions = {ObstacleMotion{}};
    s.on_course = {false};
    s.course_time = {-1.0};
    const double base_z = start_kin.joint_positions(2, std::min(1, m - 1)) + kBaseAbove;
    const int courses = uni_int(rng, 1, std::min(2, options.obstacles));
    bool ok = true;
    for (int o = 0; o < options.obstacles && ok; ++o) {
      const bool course = o < courses;
      bool placed = false;
      for (int tries = 0; tries < kObstacleTries && !placed; ++tries) {
        // The shape, centred at the origin for now.
        const bool sphere = uni_int(rng, 0, 1) == 0;
        // One draw per statement (a call's arguments are evaluated in an
        // unspecified order): the scenes must not depend on the compiler.
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        double yaw = 0.0, radius = 0.0;
        if (sphere) {
          radius = uni(rng, 0.05, 0.12);
        } else {
          yaw = uni(rng, -kPi, kPi);
          for (int k = 2; k >= 0; --k) size[k] = uni(rng, 0.08, 0.25);
        }
        const Shape shape0 =
            sphere ? Shape::sphere(Eigen::Vector3d::Zero(), radius)
                   : Shape::box(Eigen::Vector3d::Zero(), size,
                                Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
        const double reach = sphere ? shape0.radius() : shape0.half_size().norm();  // bounding radius
        // Where and when it meets the line (course) or crosses the workspace.
        double tc = 0.0;
        Eigen::Vector3d meet;
        if (course) {
          tc = uni(rng, 0.25, 0.75) * duration;
          q = at(tc);
          compute_positions(arms, q, kin);
          // A point of the arm away from the base: a virtual point or the tip.
          const int n = static_cast<int>(kin.points.cols());
          const int i = uni_int(rng, 0, n - 1);
          meet = kin.points.col(i);
          if (meet.head<2>().norm() < kBaseRadius + reach + 0.05) continue;
        } else {
          tc = uni(rng, 0.0, 1.2) * duration;
          const double rho = uni(rng, 0.3, 0.8), a = uni(rng, -kPi, kPi);
          meet = Eigen::Vector3d(rho * std::cos(a), rho * std::sin(a), uni(rng, 0.15, 0.9));
        }
        ObstacleMotion motion;
        const double speed = uni(rng, options.min_speed, options.max_speed);
        if (uni_int(rng, 0, 1) == 0) {
          motion.kind = MotionKind::Velocity;
          motion.velocity = speed * horizontal(rng);
        } else {
          // Two or three straight pieces through `meet` at tc, each at its own speed, then still.
          motion.kind = MotionKind::Path;
          const Eigen::Vector3d v1 = speed * mostly_horizontal(rng);
          const Eigen::Vector3d p0 = meet - v1 * tc;
          const double dt = uni(rng, 0.5, 1.5);
          const Eigen::Vector3d heading = mostly_horizontal(rng);
          const Eigen::Vector3d v2 = uni(rng, options.min_speed, options.max_speed) * heading;
          motion.times = {0.0, tc, tc + dt};
          motion.positions = {p0, meet, Eigen::Vector3d(meet + v2 * dt)};
          if (tc <= 0.0) {  // crossing from the start: the first piece is the second
            motion.times = {0.0, dt};
            motion.positions = {meet, Eigen::Vector3d(meet + v2 * dt)};
          }
          bool above = true;
          for (const Eigen::Vector3d& p : motion.positions) above = above && p.z() > reach + 0.02;
          if (!above) continue;
        }
        // Its reference point at t = 0.
        const Eigen::Vector3d c0 = motion.kind == MotionKind::Velocity ? Eigen::Vector3d(meet - motion.velocity * tc)
                                                                       : motion.positions.front();
        if (c0.z() < reach + 0.02) continue;
        const Shape shape = moved_shape(shape0, c0);
        // Clear of the start and the goal configuration at t = 0; a path's end clear of the goal configuration.
        if (!(clearance(shape, start_kin) > options.margin) || !(clearance(shape, goal_kin) > options.margin)) continue;
        if (motion.kind == MotionKind::Path &&
            !(clearance(moved_shape(shape, moving_offset(motion, motion.times.back())), goal_kin) > options.margin))
          continue;
        // Never near the base column during the scene.
        bool near_base = false;
        for (double t = 0.0; t <= scene_duration && !near_base; t += kTimeStep) {
          const Eigen::Vector3d c = c0 + moving_offset(motion, t);
          if ((c.head<2>().norm() > kBaseRadius + reach + 0.01) || c.z() > base_z + reach + 0.01) continue;
          near_base = segment_proximity(moved_shape(shape, moving_offset(motion, t)), Eigen::Vector3d::Zero(),
                                        Eigen::Vector3d(0, 0, base_z), kBaseRadius + 1)
                          .distance <= kBaseRadius;
        }
        if (near_base) continue;
        // On course: the shapes really meet at tc.
        if (course) {
          compute_positions(arms, at(tc), kin);
          if (!(clearance(moved_shape(shape, moving_offset(motion, tc)), kin) < 0)) continue;
        }
        s.obstacles.push_back(shape);
        s.motions.push_back(motion);
        s.on_course.push_back(course);
        s.course_time.push_back(course ? tc : -1.0);
        placed = true;
      }
      ok = placed;
    }
    if (!ok) continue;
    char name[96];
    std::snprintf(name, sizeof name, "%s-moving-%02d", arm.name.c_str(), index);
    s.name = name;
    s.start = start;
    s.goal = goal_kin.tip.translation();
    s.goal_configuration = qg;
    s.nominal_duration = duration;
    s.duration = scene_duration;
    const Shapes all(s.obstacles);
    s.start_clearance = arm_clearance_3d(model, all, start_kin, work).distance;
    s.goal_clearance = arm_clearance_3d(model, all, goal_kin, work).distance;
    return s;
  }
  throw std::logic_error("generate_moving_scene_3d: no scene for " + arm.name);
}

}  // namespace varm
