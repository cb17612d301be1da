#pragma once
// The arm's collision primitives and the 3D shapes as FCL objects, queried
// through FCL's broadphase (DynamicAABBTreeCollisionManager) + distance: the
// reference of tests/geometry/test_arm_collision.cpp and the peer of
// bench/bench_arm_collision.cpp. Planes and meshes are not mirrored.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <Eigen/StdVector>

#include "varm/geometry/arm_collision.hpp"

namespace varm::test {

/// The rotation taking z to the direction of `v` (identity for a zero v).
inline Eigen::Matrix3d fcl_z_to(const Eigen::Vector3d& v) {
  if (!(v.norm() > 0)) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), v).toRotationMatrix();
}

class FclArmScene {
 public:
  /// Mirrors the model's primitives (one FCL object each) and the shapes
  /// (spheres, boxes, capsules, cylinders) as FCL objects.
  /// `request`: FCL's query options (default: FCL's defaults).
  FclArmScene(const ArmCollisionModel& model, const Shapes& shapes,
              const fcl::DistanceRequestd& request = fcl::DistanceRequestd())
      : model_(&model), request_(request) {
    const int m = model.num_links();
    checked_.assign(static_cast<size_t>(m * m), 0);
    for (const LinkPair& p : model.self_pairs()) checked_[static_cast<size_t>(p[0] * m + p[1])] = 1;
    for (int p = 0; p < model.num_primitives(); ++p) {
      const LinkPrimitive& prim = model.primitive(p);
      const double len = (prim.b - prim.a).norm();
      std::shared_ptr<fcl::CollisionGeometryd> g;
      if (len > 0)
        g = std::make_shared<fcl::Capsuled>(prim.radius, len);
      else
        g = std::make_shared<fcl::Sphered>(prim.radius);
      arm_.push_back(std::make_unique<fcl::CollisionObjectd>(g));
      // FCL's capsule lies along its z axis, centred: its pose in the link's frame.
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      local.linear() = fcl_z_to(prim.b - prim.a);
      local.translation() = 0.5 * (prim.a + prim.b);
      local_.push_back(local);
      arm_.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(p)));
    }
    for (int o = 0; o < shapes.size(); ++o) {
      const Shape& s = shapes[o];
      std::shared_ptr<fcl::CollisionGeometryd> g;
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      Eigen::Vector3d t = s.center();
      switch (s.kind()) {
        case ShapeKind::Sphere: g = std::make_shared<fcl::Sphered>(s.radius()); break;
        case ShapeKind::Box:
          g = std::make_shared<fcl::Boxd>(2.0 * s.half_size());
          r = s.rotation();
          break;
        case ShapeKind::Capsule:
          g = std::make_shared<fcl::Capsuled>(s.radius(), (s.b() - s.a()).norm());
          r = fcl_z_to(s.b() - s.a());
          t = 0.5 * (s.a() + s.b());
          break;
        case ShapeKind::Cylinder:
          g = std::make_shared<fcl::Cylinderd>(s.radius(), 2.0 * s.half_size().z());
          r = fcl_z_to(s.axis());
          break;
        case ShapeKind::Cone:
          g = std::make_shared<fcl::Coned>(s.radius(), 2.0 * s.half_size().z());
          r = fcl_z_to(s.axis());
          break;
        default: continue;  // planes and meshes: not mirrored
      }
      obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(g, r, t));
      obstacles_.back()->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(-1 - o)));
      obstacles_.back()->computeAABB();
    }
    std::vector<fcl::CollisionObjectd*> objs;
    for (auto& o : obstacles_) objs.push_back(o.get());
    obstacle_manager_.registerObjects(objs);
    obstacle_manager_.setup();
    objs.clear();
    for (auto& o : arm_) objs.push_back(o.get());
    arm_manager_.registerObjects(objs);
    arm_manager_.setup();
  }

  /// Moves the arm's objects to the link frames of `kin` (compute_positions).
  void update(const KinematicsData& kin) {
    for (int p = 0; p < model_->num_primitives(); ++p) {
      const size_t i = static_cast<size_t>(p);
      arm_[i]->setTransform(kin.frames[static_cast<size_t>(model_->primitive_link(p))] * local_[i]);
      arm_[i]->computeAABB();
    }
    arm_manager_.update();
  }

  /// The smallest distance among the arm-shape pairs and the model's self
  /// pairs (FCL: <= 0 in collision, where FCL reports no depth).
  double distance() {
    Query q{this, std::numeric_limits<double>::infinity()};
    arm_manager_.distance(&obstacle_manager_, &q, &Query::callback);
    arm_manager_.distance(&q, &Query::callback);
    return q.min;
  }

 private:
  struct Query {
    FclArmScene* scene;
    double min;
    static bool callback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data, double& dist) {
      Query& q = *static_cast<Query*>(data);
      const auto i1 = static_cast<int>(reinterpret_cast<std::intptr_t>(o1->getUserData()));
      const auto i2 = static_cast<int>(reinterpret_cast<std::intptr_t>(o2->getUserData()));
      if (i1 >= 0 && i2 >= 0) {  // two primitives of the arm: a checked link pair only
        const ArmCollisionModel& model = *q.scene->model_;
        int l1 = model.primitive_link(i1), l2 = model.primitive_link(i2);
        if (l1 > l2) std::swap(l1, l2);
        if (l1 == l2 || !q.scene->checked_[static_cast<size_t>(l1 * model.num_links() + l2)]) {
          dist = q.min;
          return false;
        }
      }
      fcl::DistanceResultd result;
      fcl::distance(o1, o2, q.scene->request_, result);
      if (result.min_distance < q.min) q.min = result.min_distance;
      dist = q.min;
      return q.min <= 0;
    }
  };

  const ArmCollisionModel* model_;
  fcl::DistanceRequestd request_;
  std::vector<char> checked_;
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> local_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> arm_, obstacles_;
  fcl::DynamicAABBTreeCollisionManagerd arm_manager_, obstacle_manager_;
};

}  // namespace varm::test
