#include "varm/planning/world.hpp"

#include <string>
#include <utility>

#include "varm/error.hpp"

namespace varm {
namespace {

std::string task_names(const VirtualArms& arms) {
  std::string s;
  for (const auto& n : arms.task().names(arms.chain().is_planar())) s += (s.empty() ? "" : ", ") + n;
  return "[" + s + "]";
}

}  // namespace

World::World(const Obstacles& obstacles, const CollisionOptions& collision)
    : obstacles_(&obstacles), collision_(collision) {}

World::World(const ArmCollisionModel& model, const Shapes& shapes) : model_(&model), shapes_(&shapes) {}

World::World(const ArmCollisionModel& model, const Shapes& shapes, std::shared_ptr<const ArmCollisionModel> spheres)
    : model_(&model), shapes_(&shapes), spheres_(std::move(spheres)) {
  if (spheres_ && spheres_->num_links() != model.num_links())
    throw InputError("arm.spheres", "a sphere model of " + std::to_string(model.num_links()) + " links",
                     std::to_string(spheres_->num_links()) + " links");
}

int World::num_obstacles() const { return spatial() ? static_cast<int>(shapes_->size()) : obstacles_->size(); }

void World::require_arm(const VirtualArms& arms) const {
  const Task& t = arms.task();
  const bool xy = t.size() >= 2 && t.axis(0) == TaskAxis::X && t.axis(1) == TaskAxis::Y;
  if (!spatial()) {
    if (!(arms.chain().is_planar() && xy && t.size() == 2))
      throw InputError("task", "[x, y] on a planar arm (the planner works on planar positions)",
                       task_names(arms) + (arms.chain().is_planar() ? "" : " on a spatial arm"));
    return;
  }
  if (!(xy && t.size() == 3 && t.axis(2) == TaskAxis::Z))
    throw InputError("task", "[x, y, z] on a spatial arm (the planner works on positions in space)",
                     task_names(arms));
  if (model_->num_links() != arms.dof())
    throw InputError("arm", "a collision model of " + std::to_string(arms.dof()) + " links",
                     std::to_string(model_->num_links()) + " links");
}

WorldData::WorldData(const World& world) {
  if (world.spatial()) arm.emplace(world.model());
}

ArmClearance to_3d(const Clearance& c) {
  ArmClearance r;
  r.distance = c.distance;
  r.link = c.link;
  r.obstacle = c.obstacle;
  r.other_link = c.other_link;
  r.on_link << c.on_link, 0.0;
  r.on_other << c.on_other, 0.0;
  return r;
}

ArmClearance arm_nearest(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data) {
  if (world.spatial()) return arm_clearance_3d(world.model(), world.shapes(), kin, *data.arm);
  return to_3d(arm_clearance(arms, world.obstacles(), kin, world.collision()));
}

double clearance(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                 double cutoff) {
  if (world.spatial()) return arm_clearance_3d(world.model(), world.shapes(), kin, *data.arm, cutoff).distance;
  return clearance(arms, world.obstacles(), kin, world.collision());
}

void link_clearances(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                     Eigen::Ref<Eigen::VectorXd> out, double cutoff) {
  if (world.spatial()) return link_clearances_3d(world.model(), world.shapes(), kin, *data.arm, out, cutoff);
  link_clearances(arms, world.obstacles(), kin, world.collision(), out);
}

ArmClearance link_nearest(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data,
                          int k, double cutoff) {
  (void)arms;
  if (world.spatial()) return link_nearest_3d(world.model(), world.shapes(), kin, *data.arm, k, cutoff);
  ArmClearance c = to_3d(link_clearance(world.obstacles(), kin, k, world.collision()));
  if (c.other_link >= 0 && c.other_link < c.link) {
    std::swap(c.link, c.other_link);
    std::swap(c.on_link, c.on_other);
  }
  return c;
}

bool in_collision(const VirtualArms& arms, const World& world, const KinematicsData& kin, WorldData& data) {
  if (world.spatial()) return in_collision_3d(world.model(), world.shapes(), kin, *data.arm);
  return in_collision(arms, world.obstacles(), kin, world.collision());
}

double configuration_clearance(const VirtualArms& arms, const World& world, const Eigen::VectorXd& q,
                               KinematicsData& kin, WorldData& data) {
  compute_positions(arms, q, kin);
  return clearance(arms, world, kin, data);
}

double motion_bound(const VirtualArms& arms, const World& world, const Eigen::VectorXd& qa,
                    const Eigen::VectorXd& qb) {
  return world.spatial() ? motion_bound(arms, world.model(), qa, qb) : motion_bound(arms, qa, qb);
}

}  // namespace varm
