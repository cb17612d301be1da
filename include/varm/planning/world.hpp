#pragma once
// What the planners plan among: a planar arm's obstacles with its link
// radius and self-collision switch (geometry/collision.hpp), or a spatial
// arm's collision model among 3D shapes (geometry/arm_collision.hpp). The
// planners (Steps 1-5, the null-space baseline, the goal configurations,
// OMPL's validity checks, the shortening) ask the world the same questions
// in both cases: the clearance of the arm and of each link, collision, and
// the final path check. Results are in 3D (z = 0 for a planar arm).

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/collision.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {

/// Holds references: the obstacles, shapes and model must outlive it.
class World {
 public:
  /// A planar arm among planar obstacles.
  World(const Obstacles& obstacles, const CollisionOptions& collision);
  /// A spatial arm (the model built on its chain) among 3D shapes.
  World(const ArmCollisionModel& model, const Shapes& shapes);
  /// The same, with a sphere model that covers `model` (sphere_model.hpp:
  /// every point of its primitives inside some sphere, the same self pairs;
  /// or `model` itself when it is all spheres): the sampling planners'
  /// float pre-checks (MotionChecker, sphere_check.hpp) use it, the exact
  /// checks and the final certificate always `model`. nullptr: none.
  World(const ArmCollisionModel& model, const Shapes& shapes, std::shared_ptr<const ArmCollisionModel> spheres);

  bool spatial() const { return model_ != nullptr; }
  int dim() const { return spatial() ? 3 : 2; }  ///< task rows per point
  int num_obstacles() const;
  const Obstacles& obstacles() const { return *obstacles_; }  ///< planar only
  const CollisionOptions& collision() const { return collision_; }  ///< planar only
  const ArmCollisionModel& model() const { return *model_; }  ///< spatial only
  const Shapes& shapes() const { return *shapes_; }           ///< spatial only
  /// The covering sphere model (spatial only), or nullptr.
  const ArmCollisionModel* sphere_model() const { return spheres_.get(); }

  /// InputError naming "task" unless the arm fits the world: planar [x, y]
  /// for a planar world; a spatial [x, y, z] arm for a spatial one, and
  /// "arm" when its chain has not as many links as the model.
  void require_arm(const VirtualArms& arms) const;

 private:
  const Obstacles* obstacles_ = nullptr;
  CollisionOptions collision_;
  const ArmCollisionModel* model_ = nullptr;
  const Shapes* shapes_ = nullptr;
  std::shared_ptr<const ArmCollisionModel> spheres_;
};

/// The buffers of a world's queries, sized once (empty for a planar world).
struct WorldData {
  explicit WorldData(const World& world);
  std::optional<ArmCollisionData> arm;
};

/// A planar Clearance in the 3D form (z = 0, no primitives).
ArmClearance to_3d(const Clearance& c);

/// The nearest pair at the positions of `kin` (compute_positions). Allocates nothing.
ArmClearance arm_nearest(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data);
/// Its distance: exact below `cutoff`, otherwise some value >= cutoff.
double clearance(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                 double cutoff = std::numeric_limits<double>::infinity());
/// The clearance of every link into out (m values); in a spatial world exact
/// below `cutoff`, otherwise some value >= cutoff (a planar world's are
/// always exact). Allocates nothing.
void link_clearances(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                     Eigen::Ref<Eigen::VectorXd> out, double cutoff = std::numeric_limits<double>::infinity());
/// The nearest pair of link k alone (0-based): in a spatial world exact
/// below `cutoff` (otherwise link -1 and some distance >= cutoff), in a planar
/// one always exact. A link pair comes with link < other_link. Allocates nothing.
ArmClearance link_nearest(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                          int k, double cutoff = std::numeric_limits<double>::infinity());
/// Whether the arm touches or penetrates something. Allocates nothing.
bool in_collision(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data);

/// compute_positions at q, then clearance.
double configuration_clearance(const VirtualArms& arms, const World& world, const Eigen::VectorXd& q,
                               KinematicsData& kin, WorldData& data);

/// The bound of the largest point motion from qa to qb used by the checks.
double motion_bound(const VirtualArms& arms, const World& world, const Eigen::VectorXd& qa,
                    const Eigen::VectorXd& qb);

/// The samples check_path takes on the straight piece a -> b in this world
/// (path_check.hpp; options.collision is not used: the world has its own).
/// `kin`, `data` and `q` (m values) are workspaces: allocates nothing.
PieceCheckResult check_piece(const VirtualArms& arms, const World& world, const Eigen::VectorXd& a,
                             const Eigen::VectorXd& b, double clearance_a, const PathCheckOptions& options,
                             bool stop_at_failure, KinematicsData& kin, WorldData& data, Eigen::VectorXd& q,
                             const Deadline& deadline = {},
                             const PieceHandoff* handoff = nullptr);

/// Checks `path` (waypoints of m joint values each; at least one) in this
/// world (path_check.hpp; options.collision is not used: the world has its own).
PathCheckResult check_path(const VirtualArms& arms, const World& world, const std::vector<Eigen::VectorXd>& path,
                           const PathCheckOptions& options = {}, const Deadline& deadline = {});

}  // namespace varm
