#pragma once
// Seeded benchmark scenes for comparing planners: planar arms of identical
// links (total reach 2 m), with a virtual point on the middle of every link
// and on every joint but the first (as the paper's Fig. 6), in four families:
//   random   3-20 links, 2-8 obstacles of every kind (circle, polygon, segment, polyline)
//   wall     a wall across the way with one gap; the goal behind it
//   passage  a narrow straight corridor between two blocks; the goal beyond it
//   channel  the chain curled inside a curved narrow channel that it must leave
// Every scene's start is collision-free (clearance > 2 cm) and its goal has a
// collision-free goal configuration (goal_configurations), so it may be
// solvable; whether a path exists is what the planners find out.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/model/chain.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm {

enum class SceneFamily { Random, Wall, Passage, Channel };
/// "random", "wall", "passage", "channel".
std::string to_string(SceneFamily f);
/// The reverse of to_string; throws InputError naming `field`.
SceneFamily parse_scene_family(const std::string& name, const std::string& field);
const std::vector<SceneFamily>& all_scene_families();

struct BenchScene {
  std::string name;  ///< "<family>-<index>", e.g. "wall-03"
  SceneFamily family = SceneFamily::Random;
  int links = 5;
  double link_length = 0.4;
  std::vector<PointSpec> points;  ///< the virtual points (the end-point is added by VirtualArms)
  Eigen::VectorXd start;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  std::vector<Obstacle> obstacles;

  VirtualArms arms() const;  ///< the arm, its points and the [x, y] task
};

/// Scene `index` (>= 0) of `family`; the same (family, index, seed) gives the same scene.
BenchScene generate_bench_scene(SceneFamily family, int index, unsigned seed);

}  // namespace varm
