#include "varm/planning/bench_scenes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "varm/geometry/collision.hpp"
#include "varm/error.hpp"
#include "varm/planning/goal_configurations.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kReach = 2.0;  // m: total length of every arm

using Rng = std::mt19937;
// One draw per statement: the order in which a call's arguments are evaluated
// is unspecified, and the scenes must not depend on the compiler.
double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uniform_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

Eigen::Vector2d polar(double r, double angle) { return {r * std::cos(angle), r * std::sin(angle)}; }
Eigen::Vector2d rotate(const Eigen::Vector2d& p, double angle) { return Eigen::Rotation2Dd(angle) * p; }

Obstacle rotated(Obstacle o, double angle) {
  for (auto& p : o.points) p = rotate(p, angle);
  return o;
}

Obstacle box(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  return Obstacle::polygon({{lo.x(), lo.y()}, {hi.x(), lo.y()}, {hi.x(), hi.y()}, {lo.x(), hi.y()}});
}

// An arc of a circle as a polyline.
Points2d arc(const Eigen::Vector2d& center, double radius, double from, double to, int pieces) {
  Points2d pts;
  for (int i = 0; i <= pieces; ++i) pts.push_back(center + polar(radius, from + (to - from) * i / pieces));
  return pts;
}

Obstacle random_obstacle(Rng& rng, const Eigen::Vector2d& c, double size) {
  switch (uniform_int(rng, 0, 3)) {
    case 0: return Obstacle::circle(c, size);
    case 1: {  // a star-shaped polygon of 3 to 6 vertices: simple by construction
      const int k = uniform_int(rng, 3, 6);
      Points2d v;
      const double phase = uniform(rng, 0, 2 * EIGEN_PI);
      for (int i = 0; i < k; ++i)
        v.push_back(c + polar(size * uniform(rng, 0.6, 1.2), phase + 2 * EIGEN_PI * i / k));
      return Obstacle::polygon(v);
    }
    case 2: {
      const double angle = uniform(rng, 0, EIGEN_PI);
      const Eigen::Vector2d d = polar(size * uniform(rng, 1.0, 2.0), angle);
      return Obstacle::segment(c - d, c + d);
    }
    default: {
      Points2d v;
      double heading = uniform(rng, 0, 2 * EIGEN_PI);
      Eigen::Vector2d p = c;
      v.push_back(p);
      for (int i = 0; i < uniform_int(rng, 2, 3); ++i) {
        heading += uniform(rng, -1.2, 1.2);
        p += polar(size * uniform(rng, 0.8, 1.6), heading);
        v.push_back(p);
      }
      return Obstacle::polyline(v);
    }
  }
}

BenchScene base_scene(SceneFamily family, int index, int links) {
  BenchScene s;
  char name[64];
  std::snprintf(name, sizeof name, "%s-%02d", to_string(family).c_str(), index);
  s.name = name;
  s.family = family;
  s.links = links;
  s.link_length = kReach / links;
  for (int k = 1; k <= links; ++k) {
    s.points.push_back(PointSpec::on_link(k, 0.5));
    if (k < links) s.points.push_back(PointSpec::on_joint(k + 1));
  }
  s.start = Eigen::VectorXd::Zero(links);
  return s;
}

// One attempt; the caller checks it.
BenchScene attempt(SceneFamily family, int index, Rng& rng) {
  switch (family) {
    case SceneFamily::Random: {
      BenchScene s = base_scene(family, index, uniform_int(rng, 3, 20));
      s.start[0] = uniform(rng, -EIGEN_PI, EIGEN_PI);
      for (int k = 1; k < s.links; ++k) s.start[k] = uniform(rng, -0.6, 0.6) * 5.0 / std::max(5, s.links);
      const int count = uniform_int(rng, 2, 8);
      for (int i = 0; i < count; ++i) {
        const double size = uniform(rng, 0.05, 0.15), angle = uniform(rng, -EIGEN_PI, EIGEN_PI);
        s.obstacles.push_back(random_obstacle(rng, polar(uniform(rng, 0.5, 1.9), angle), size));
      }
      const double goal_angle = uniform(rng, -EIGEN_PI, EIGEN_PI);
      s.goal = polar(uniform(rng, 0.6, 1.7), goal_angle);
      return s;
    }
    case SceneFamily::Wall: {
      // Canonical frame: the wall is the line x = d with a gap; the arm starts
      // on the near side, the goal is behind the wall.
      BenchScene s = base_scene(family, index, uniform_int(rng, 5, 10));
      const double d = uniform(rng, 0.9, 1.25), gap = uniform(rng, 0.22, 0.35), mid = uniform(rng, -0.5, 0.5);
      const double turn = uniform(rng, -EIGEN_PI, EIGEN_PI);
      s.obstacles.push_back(rotated(Obstacle::polyline({{d, mid - gap / 2}, {d, -1.9}}), turn));
      s.obstacles.push_back(rotated(Obstacle::polyline({{d, mid + gap / 2}, {d, 1.9}}), turn));
      const double swing = uniform(rng, 0.8, 1.6);
      s.start[0] = turn + swing * (uniform_int(rng, 0, 1) ? 1 : -1);
      for (int k = 1; k < s.links; ++k) s.start[k] = uniform(rng, -0.5, 0.5) * 5.0 / s.links;
      const double goal_y = mid + uniform(rng, -0.3, 0.3);
      s.goal = rotate(Eigen::Vector2d(d + uniform(rng, 0.15, 0.45), goal_y), turn);
      return s;
    }
    case SceneFamily::Passage: {
      // A corridor along the x axis from x0 to x0 + len, half-width w; the goal beyond it.
      BenchScene s = base_scene(family, index, uniform_int(rng, 6, 12));
      const double x0 = uniform(rng, 0.5, 0.8), len = uniform(rng, 0.3, 0.5), w = uniform(rng, 0.08, 0.13);
      const double turn = uniform(rng, -EIGEN_PI, EIGEN_PI);
      s.obstacles.push_back(rotated(box({x0, w}, {x0 + len, w + 0.6}), turn));
      s.obstacles.push_back(rotated(box({x0, -w - 0.6}, {x0 + len, -w}), turn));
      const double swing = uniform(rng, 1.2, 2.2);
      s.start[0] = turn + swing * (uniform_int(rng, 0, 1) ? 1 : -1);
      for (int k = 1; k < s.links; ++k) s.start[k] = uniform(rng, -0.4, 0.4) * 5.0 / s.links;
      const double goal_y = uniform(rng, -0.25, 0.25);
      s.goal = rotate(Eigen::Vector2d(x0 + len + uniform(rng, 0.1, 0.35), goal_y), turn);
      return s;
    }
    case SceneFamily::Channel: {
      // The arm curled on an arc of constant relative angle c; from joint k0 on,
      // two arcs around it make a channel of half-width w that covers the rest
      // of the arm and a little more. The goal lies outside, on the far side.
      BenchScene s = base_scene(family, index, uniform_int(rng, 8, 14));
      const double c = uniform(rng, 0.22, 0.34), len = s.link_length;
      const double turn = uniform(rng, -EIGEN_PI, EIGEN_PI);
      s.start[0] = turn;
      for (int k = 1; k < s.links; ++k) s.start[k] = c;
      const double radius = len / (2 * std::sin(c / 2));  // the joints lie on this circle
      // Link 1 leaves the base at angle turn; the circle's centre is to its left.
      const Eigen::Vector2d center = polar(radius, turn + EIGEN_PI / 2 - c / 2);
      const double sagitta = radius * (1 - std::cos(c / 2));
      const double w = uniform(rng, 0.05, 0.08);
      const int k0 = s.links / 3;
      const double a0 = std::atan2(-center.y(), -center.x());  // the base's angle on the circle
      const double from = a0 + c * k0, to = a0 + c * (s.links + 1.5);
      s.obstacles.push_back(Obstacle::polyline(arc(center, radius + w, from, to, 24)));
      s.obstacles.push_back(Obstacle::polyline(arc(center, radius - sagitta - w, from, to, 24)));
      const double goal_y = -uniform(rng, 0.5, 1.0);
      s.goal = rotate(Eigen::Vector2d(uniform(rng, 0.6, 1.2), goal_y), turn);
      return s;
    }
  }
  return base_scene(family, index, 5);
}

}  // namespace

std::string to_string(SceneFamily f) {
  switch (f) {
    case SceneFamily::Random: return "random";
    case SceneFamily::Wall: return "wall";
    case SceneFamily::Passage: return "passage";
    case SceneFamily::Channel: return "channel";
  }
  return "unknown";
}

const std::vector<SceneFamily>& all_scene_families() {
  static const std::vector<SceneFamily> all = {SceneFamily::Random, SceneFamily::Wall, SceneFamily::Passage,
                                               SceneFamily::Channel};
  return all;
}

SceneFamily parse_scene_family(const std::string& name, const std::string& field) {
  for (SceneFamily f : all_scene_families())
    if (to_string(f) == name) return f;
  throw InputError(field, "one of random, wall, passage, channel", "\"" + name + "\"");
}

VirtualArms BenchScene::arms() const {
  return VirtualArms(make_planar_chain(std::vector<PlanarLink>(static_cast<size_t>(links), {link_length, 0, 0, 0})),
                     points, Task::planar_xy());
}

BenchScene generate_bench_scene(SceneFamily family, int index, unsigned seed) {
  // Each scene has its own stream, so that scenes do not depend on each other.
  std::seed_seq seq{seed, static_cast<unsigned>(family), static_cast<unsigned>(index)};
  Rng rng(seq);
  for (int tries = 0;; ++tries) {
    // Every family's draws give valid scenes often; this bounds a bug.
    if (tries == 10000) throw std::runtime_error("generate_bench_scene: no valid " + to_string(family) + " scene");
    BenchScene s = attempt(family, index, rng);
    const VirtualArms arms = s.arms();
    const Obstacles obstacles(s.obstacles);
    KinematicsData data(arms);
    compute_positions(arms, s.start, data);
    if (!(clearance(arms, obstacles, data) > 0.02)) continue;
    if ((data.points.col(arms.num_points() - 1).head<2>() - s.goal).norm() < 0.3) continue;  // not trivial
    GoalConfigurationOptions g;
    g.count = 1;
    g.max_seeds = 40;
    g.min_clearance = 0.01;
    const Eigen::Vector3d goal(s.goal.x(), s.goal.y(), 0.0);
    if (goal_configurations(arms, World(obstacles, g.collision), s.start, goal, g).configurations.empty()) continue;
    return s;
  }
}

}  // namespace varm
