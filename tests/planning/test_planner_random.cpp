// The planner on hundreds of seeded random scenes with the arms of scenarios/
// (issue 6): every run ends with a status within its bounds, and no run
// reports `reached` with a path that the independent whole-path check rejects.

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "varm/geometry/collision.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

io::Scenario load_scene(const std::string& name) {
  return io::load_scenario(std::string(VARM_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

double reach(const VirtualArms& arms) {
  double r = 0;
  for (const LinkSpec& l : arms.chain().links()) r += l.length;
  return r;
}

// A random obstacle of any kind near the arm, `scale` metres across at most.
Obstacle random_obstacle(std::mt19937& rng, double r, double scale) {
  std::uniform_real_distribution<double> pos(-r, r), size(0.2 * scale, scale),
      angle(0, 2 * EIGEN_PI);
  const Eigen::Vector2d c(pos(rng), pos(rng));
  auto polar = [&](double a, double rad) { return Eigen::Vector2d(c + rad * Eigen::Vector2d(std::cos(a), std::sin(a))); };
  switch (std::uniform_int_distribution<int>(0, 3)(rng)) {
    case 0: return Obstacle::circle(c, 0.5 * size(rng));
    case 1: {  // a convex polygon: 3 to 6 vertices at increasing angles
      const int n = std::uniform_int_distribution<int>(3, 6)(rng);
      const double a0 = angle(rng), rad = 0.5 * size(rng);
      Points2d v;
      for (int k = 0; k < n; ++k) v.push_back(polar(a0 + 2 * EIGEN_PI * k / n, rad));
      return Obstacle::polygon(v);
    }
    case 2: {
      const double a = angle(rng), len = size(rng);
      return Obstacle::segment(polar(a, 0.5 * len), polar(a + EIGEN_PI, 0.5 * len));
    }
    default: {  // a zig-zag polyline of 2 to 4 pieces
      const int n = std::uniform_int_distribution<int>(2, 4)(rng);
      const double a = angle(rng), len = size(rng) / n;
      Points2d v{c};
      for (int k = 0; k < n; ++k) v.push_back(v.back() + len * Eigen::Vector2d(std::cos(a + (k % 2 ? 0.8 : -0.8)), std::sin(a + (k % 2 ? 0.8 : -0.8))));
      return Obstacle::polyline(v);
    }
  }
}

struct Scene {
  Obstacles obstacles;
  Eigen::Vector2d goal;
};

// Obstacles that leave the start free (most scenes) or not (about one in
// eight, to exercise StartInCollision), and a goal within reach, outside
// every solid obstacle.
Scene random_scene(std::mt19937& rng, const io::Scenario& s, const PlannerOptions& o) {
  const VirtualArms& arms = s.arms;
  const double r = reach(arms);
  const CollisionOptions copt{o.link_radius, o.self_collision};
  KinematicsData d(arms);
  compute_positions(arms, s.start, d);
  const bool allow_start_collision = std::uniform_int_distribution<int>(0, 7)(rng) == 0;
  const int count = std::uniform_int_distribution<int>(1, 5)(rng);
  std::vector<Obstacle> list;
  for (int tries = 0; static_cast<int>(list.size()) < count && tries < 200; ++tries) {
    Obstacle ob = random_obstacle(rng, r, 0.3 * r);
    std::vector<Obstacle> trial = list;
    trial.push_back(ob);
    if (allow_start_collision || !in_collision(arms, Obstacles(trial), d, copt)) list = trial;
  }
  Obstacles obstacles(list);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Vector2d goal = arms.chain().base().translation().head<2>();
  for (int tries = 0; tries < 200; ++tries) {
    const Eigen::Vector2d g = goal + 0.9 * r * Eigen::Vector2d(u(rng), u(rng));
    if ((g - goal).norm() > 0.9 * r) continue;
    bool inside = false;
    for (const Obstacle& ob : obstacles.all()) inside = inside || point_distance(ob, g).distance <= 0.01;
    if (!inside) {
      goal = g;
      break;
    }
  }
  return {std::move(obstacles), goal};
}

TEST(PlannerRandom, EveryRunEndsWithinItsBoundsAndReachedMeansTheWholePathIsFree) {
  // The arm types of scenarios/ and their planner options, with fewer steps
  // allowed so that hundreds of scenes stay quick.
  const char* kArms[] = {"fig6a", "self_collision", "wall_gap", "concave", "arm10"};
#ifdef VARM_SANITIZE
  // Under ASan + UBSan the first 20 scenes of each arm (same seeds): the
  // planner's memory paths are the same per scene; Release runs all 60.
  const int kScenesPerArm = 20;
#else
  const int kScenesPerArm = 60;
#endif
  std::map<PlanStatus, int> seen;
  int runs = 0;
  for (const char* name : kArms) {
    const io::Scenario s = load_scene(name);
    PlannerOptions o = s.planner.local;
    o.max_steps = 250;
    std::mt19937 rng(1234);
    for (int k = 0; k < kScenesPerArm; ++k) {
      const Scene scene = random_scene(rng, s, o);
      SCOPED_TRACE(::testing::Message() << name << " scene " << k << ", goal " << scene.goal.transpose());
      const PlanResult r = plan(s.arms, scene.obstacles, s.start, scene.goal, o);
      ++runs;
      ++seen[r.status];
      // Within its bounds.
      EXPECT_GE(r.steps, 0);
      EXPECT_LE(r.steps, o.max_steps);
      ASSERT_EQ(r.path.size(), static_cast<size_t>(r.steps) + 1) << to_string(r.status);
      EXPECT_TRUE(r.path.front().isApprox(s.start));
      for (const Eigen::VectorXd& q : r.path) ASSERT_TRUE(q.allFinite()) << to_string(r.status);
      EXPECT_TRUE(std::isfinite(r.end_error));
      EXPECT_GE(r.end_error, 0.0);
      EXPECT_EQ(r.reached(), r.status == PlanStatus::Reached);
      if (r.status == PlanStatus::StepLimit) {
        EXPECT_EQ(r.steps, o.max_steps);
      }
      if (r.status == PlanStatus::StartInCollision) {
        EXPECT_EQ(r.steps, 0);
      }
      // Reached means: at the goal, and the independent whole-path check agrees.
      if (r.reached()) {
        EXPECT_LE(r.end_error, o.goal_tolerance);
        PathCheckOptions c;
        c.resolution = o.check_resolution;
        c.collision = {o.link_radius, o.self_collision};
        const PathCheckResult check = check_path(s.arms, scene.obstacles, r.path, c);
        EXPECT_TRUE(check.collision_free) << "piece " << check.first_bad_piece;
        EXPECT_GT(check.min_clearance, 0.0);
      }
    }
  }
  EXPECT_EQ(runs, 5 * kScenesPerArm);
  // The scenes are not all trivial nor all impossible.
  EXPECT_GT(seen[PlanStatus::Reached], runs / 10);
  EXPECT_LT(seen[PlanStatus::Reached], runs);
}

TEST(PlannerRandom, NearSingularStartsEndWithinTheTimeLimitAndReachedMeansTheCheckAgrees) {
  // Issue 12 item 1: the three-link arm (0.4 m links, no virtual points)
  // bent by 10^-k rad at a random joint, k random in 2..12, with random small
  // goals and discs: a configuration near a singularity is normal input.
  const VirtualArms arms(test::planar_arm(3, 0.4), {}, Task::planar_xy());
  std::mt19937 rng(20261215);
  std::uniform_int_distribution<int> exponent(2, 12), joint(0, 2), sign(0, 1), discs(1, 3);
  std::uniform_real_distribution<double> u(-1, 1), radius(0.02, 0.1);
  const double kLimit = 1.0;  // s
  std::map<PlanStatus, int> seen;
  int steps_checked = 0;
  for (int run = 0; run < 40; ++run) {
    Eigen::VectorXd start = Eigen::VectorXd::Zero(3);
    start[joint(rng)] = (sign(rng) ? 1 : -1) * std::pow(10.0, -exponent(rng));
    KinematicsData d(arms);
    compute_positions(arms, start, d);
    const Eigen::Vector2d goal = Eigen::Vector2d(1.1, 0.0) + 0.1 * Eigen::Vector2d(u(rng), u(rng));
    std::vector<Obstacle> list;
    const int count = discs(rng);
    for (int tries = 0; static_cast<int>(list.size()) < count && tries < 100; ++tries) {
      const Obstacle c = Obstacle::circle(Eigen::Vector2d(0.6 + 0.5 * u(rng), 0.6 * u(rng)), radius(rng));
      std::vector<Obstacle> trial = list;
      trial.push_back(c);
      if (point_distance(c, goal).distance > 0.02 && clearance(arms, Obstacles(trial), d) > 0.01) list = trial;
    }
    const Obstacles obstacles(list);
    PlannerOptions o;
    for (const bool null_space : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "run " << run << (null_space ? " null_space" : " local") << ", start "
                                        << start.transpose() << ", goal " << goal.transpose());
      const PlanResult r =
          null_space ? plan_null_space(arms, obstacles, start, goal, null_space_options(o), Deadline::in(kLimit))
                     : plan(arms, obstacles, start, goal, o, Deadline::in(kLimit));
      ++seen[r.status];
      EXPECT_LE(r.steps, o.max_steps) << to_string(r.status);
      EXPECT_EQ(r.reached(), r.status == PlanStatus::Reached);
      for (size_t w = 0; w + 1 < r.path.size(); ++w, ++steps_checked)
        ASSERT_LE((r.path[w + 1] - r.path[w]).cwiseAbs().maxCoeff(), o.max_joint_step * (1 + 1e-12));
      if (r.reached()) {
        PathCheckOptions c;
        c.resolution = o.check_resolution;
        EXPECT_TRUE(check_path(arms, obstacles, r.path, c).collision_free);
        EXPECT_LE(r.end_error, o.goal_tolerance);
      }
    }
  }
  EXPECT_GT(seen[PlanStatus::Reached], 0);  // not all impossible
  EXPECT_GT(steps_checked, 0);
}

}  // namespace
}  // namespace varm
