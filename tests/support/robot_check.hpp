#pragma once
// An independent check of a planned path for the whole robot as built: every
// link of the URDF tree at the path's joint values (the chain's joints by
// name, every other joint at a given value or 0 clamped into its limits,
// mimic joints following), the URDF's own collision boxes, spheres and
// cylinders as exact FCL shapes, the scenario's obstacles read from its YAML
// with yaml-cpp, and FCL's distance on a dense interpolation of the path.
// It shares nothing with varm's collision model, its primitives or its path
// check (no capsules, no folding, no conservative advancement).

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/cone.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <urdf_parser/urdf_parser.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <Eigen/StdVector>

namespace varm::test {

class RobotCheck {
 public:
  /// `urdf_xml`: the robot; `tip_link`: the chain's end (its moving joints,
  /// base to tip, take the path's values); `joint_values`: other joints by
  /// name; `obstacles`: the scenario's `obstacles:` list (sphere, box,
  /// capsule, cylinder, cone, plane, ground; meshes are refused).
  RobotCheck(const std::string& urdf_xml, const std::string& tip_link, const YAML::Node& obstacles,
             const std::map<std::string, double>& joint_values = {}) {
    model_ = urdf::parseURDF(urdf_xml);
    if (!model_) throw std::runtime_error("RobotCheck: urdfdom refused the URDF");
    // The chain: moving joints from the root to the tip.
    for (urdf::LinkConstSharedPtr l = model_->getLink(tip_link); l && l->parent_joint; l = l->getParent())
      if (l->parent_joint->type != urdf::Joint::FIXED) chain_.insert(chain_.begin(), l->parent_joint->name);
    if (chain_.empty()) throw std::runtime_error("RobotCheck: no moving joint below " + tip_link);
    for (const auto& kv : model_->joints_) {
      const urdf::Joint& j = *kv.second;
      double v = 0.0;
      if (j.limits && j.type != urdf::Joint::CONTINUOUS) v = std::clamp(0.0, j.limits->lower, j.limits->upper);
      const auto it = joint_values.find(j.name);
      if (it != joint_values.end()) v = it->second;
      fixed_values_[j.name] = v;
    }
    // Every link's collision elements (breadth first from the root, no recursion).
    std::vector<urdf::LinkConstSharedPtr> queue{model_->getRoot()};
    for (size_t i = 0; i < queue.size(); ++i) {
      const urdf::LinkConstSharedPtr link = queue[i];  // a copy: push_back below may move the vector
      order_.push_back(link);
      for (const auto& c : link->child_links) queue.push_back(c);
      if (link == model_->getRoot()) continue;  // the base stands on the ground: not checked
      for (const auto& c : link->collision_array) {
        if (!c || !c->geometry) continue;
        std::shared_ptr<fcl::CollisionGeometryd> g;
        switch (c->geometry->type) {
          case urdf::Geometry::SPHERE:
            g = std::make_shared<fcl::Sphered>(static_cast<const urdf::Sphere&>(*c->geometry).radius);
            break;
          case urdf::Geometry::BOX: {
            const urdf::Vector3& d = static_cast<const urdf::Box&>(*c->geometry).dim;
            g = std::make_shared<fcl::Boxd>(d.x, d.y, d.z);
            break;
          }
          case urdf::Geometry::CYLINDER: {
            const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
            g = std::make_shared<fcl::Cylinderd>(cy.radius, cy.length);
            break;
          }
          default:
            throw std::runtime_error("RobotCheck: link " + link->name + " has a mesh");
        }
        parts_.push_back({link->name, pose(c->origin), std::make_unique<fcl::CollisionObjectd>(g)});
      }
    }
    for (const YAML::Node& item : obstacles) add_obstacle(item);
  }

  const std::vector<std::string>& chain_joints() const { return chain_; }
  /// The URDF links that carry collision geometry (the base excluded), in tree order.
  std::vector<std::string> checked_links() const {
    std::vector<std::string> out;
    for (const Part& p : parts_)
      if (out.empty() || out.back() != p.link) out.push_back(p.link);
    return out;
  }

  /// The origin of URDF link `name` at the chain's joint values `q`, in the root's frame.
  Eigen::Vector3d link_origin(const Eigen::VectorXd& q, const std::string& name) {
    compute_frames(q);
    return frames_.at(name).translation();
  }

  /// The frame of URDF link `name` at the chain's joint values `q`, in the root's frame.
  Eigen::Isometry3d link_frame(const Eigen::VectorXd& q, const std::string& name) {
    compute_frames(q);
    return frames_.at(name);
  }

  /// The smallest distance between a link's geometry and an obstacle at the
  /// chain's joint values `q` (<= 0: in collision); `link` gets its name.
  double distance(const Eigen::VectorXd& q, std::string* link = nullptr) {
    compute_frames(q);
    auto& frame = frames_;
    double best = std::numeric_limits<double>::infinity();
    for (Part& p : parts_) {
      const Eigen::Isometry3d t = frame[p.link] * p.local;
      p.object->setTransform(t.linear(), t.translation());
      p.object->computeAABB();
      for (const auto& o : obstacles_) {
        fcl::DistanceRequestd request;
        request.enable_signed_distance = true;
        fcl::DistanceResultd result;
        fcl::distance(p.object.get(), o.get(), request, result);
        double d = result.min_distance;
        if (d <= 0) {  // FCL's depth is unreliable for some pairs: a collision is what counts
          fcl::CollisionRequestd creq;
          fcl::CollisionResultd cres;
          if (fcl::collide(p.object.get(), o.get(), creq, cres) == 0) d = 0.0;
          d = std::min(d, 0.0);
        }
        if (d < best) {
          best = d;
          if (link) *link = p.link;
        }
      }
    }
    return best;
  }

  /// The smallest distance along the straight joint-space pieces between the
  /// waypoints, sampled so that no joint moves more than `max_joint_step`.
  double path_distance(const std::vector<Eigen::VectorXd>& path, double max_joint_step = 1e-3,
                       int* worst_piece = nullptr, std::string* link = nullptr) {
    double best = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < path.size(); ++i) {
      const Eigen::VectorXd& a = path[i];
      const Eigen::VectorXd& b = i + 1 < path.size() ? path[i + 1] : path[i];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / max_joint_step)));
      for (int s = 0; s <= n; ++s) {
        std::string which;
        const double d = distance(a + (b - a) * (static_cast<double>(s) / n), &which);
        if (d < best) {
          best = d;
          if (worst_piece) *worst_piece = static_cast<int>(i);
          if (link) *link = which;
        }
      }
    }
    return best;
  }

 private:
  struct Part {
    std::string link;
    Eigen::Isometry3d local;
    std::unique_ptr<fcl::CollisionObjectd> object;
  };

  void compute_frames(const Eigen::VectorXd& q) {
    if (q.size() != static_cast<Eigen::Index>(chain_.size())) throw std::runtime_error("RobotCheck: wrong q size");
    std::map<std::string, double> values = fixed_values_;
    for (size_t k = 0; k < chain_.size(); ++k) values[chain_[k]] = q[static_cast<Eigen::Index>(k)];
    for (const urdf::LinkConstSharedPtr& l : order_) {
      if (!l->parent_joint) {
        frames_[l->name] = Eigen::Isometry3d::Identity();
        continue;
      }
      const urdf::Joint& j = *l->parent_joint;
      double v = values[j.name];
      if (j.mimic) v = j.mimic->multiplier * values[j.mimic->joint_name] + j.mimic->offset;
      const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
      Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
      if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
        motion.linear() = Eigen::AngleAxisd(v, axis.normalized()).toRotationMatrix();
      else if (j.type == urdf::Joint::PRISMATIC)
        motion.translation() = v * axis.normalized();
      frames_[l->name] = frames_.at(l->getParent()->name) * pose(j.parent_to_joint_origin_transform) * motion;
    }
  }

  static Eigen::Isometry3d pose(const urdf::Pose& p) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
    t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    return t;
  }
  static Eigen::Vector3d vec(const YAML::Node& n) {
    return Eigen::Vector3d(n[0].as<double>(), n[1].as<double>(), n[2].as<double>());
  }
  static Eigen::Matrix3d z_to(const Eigen::Vector3d& v) {
    return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), v).toRotationMatrix();
  }

  void add(std::shared_ptr<fcl::CollisionGeometryd> g, const Eigen::Matrix3d& r, const Eigen::Vector3d& t) {
    obstacles_.push_back(std::make_unique<fcl::CollisionObjectd>(g, r, t));
    obstacles_.back()->computeAABB();
  }

  // The solid n.x <= d as a box 100 m deep and 200 m wide (FCL's distance has no half-space).
  void add_half_space(const Eigen::Vector3d& n, double d) {
    add(std::make_shared<fcl::Boxd>(200.0, 200.0, 100.0), z_to(n), n * (d - 50.0));
  }

  void add_obstacle(const YAML::Node& item) {
    const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
    if (item["sphere"]) {
      const YAML::Node s = item["sphere"];
      add(std::make_shared<fcl::Sphered>(s["radius"].as<double>()), I, vec(s["center"]));
    } else if (item["box"]) {
      const YAML::Node s = item["box"];
      Eigen::Matrix3d r = I;
      if (s["rpy"]) {  // fixed axes, R = Rz(y) Ry(p) Rx(r)
        const Eigen::Vector3d a = vec(s["rpy"]);
        r = (Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
             Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()))
                .toRotationMatrix();
      }
      add(std::make_shared<fcl::Boxd>(vec(s["size"])), r, vec(s["center"]));
    } else if (item["capsule"]) {
      const YAML::Node s = item["capsule"];
      const Eigen::Vector3d a = vec(s["a"]), b = vec(s["b"]);
      add(std::make_shared<fcl::Capsuled>(s["radius"].as<double>(), (b - a).norm()), z_to(b - a), 0.5 * (a + b));
    } else if (item["cylinder"]) {
      const YAML::Node s = item["cylinder"];
      add(std::make_shared<fcl::Cylinderd>(s["radius"].as<double>(), s["length"].as<double>()), z_to(vec(s["axis"])),
          vec(s["center"]));
    } else if (item["cone"]) {
      const YAML::Node s = item["cone"];
      add(std::make_shared<fcl::Coned>(s["radius"].as<double>(), s["length"].as<double>()), z_to(vec(s["axis"])),
          vec(s["center"]));
    } else if (item["plane"]) {
      const YAML::Node s = item["plane"];
      const Eigen::Vector3d n = vec(s["normal"]);
      add_half_space(n.normalized(), (s["offset"] ? s["offset"].as<double>() : 0.0) / n.norm());
    } else if (item["ground"]) {
      const YAML::Node s = item["ground"];
      add_half_space(Eigen::Vector3d::UnitZ(), s && s.IsMap() && s["z"] ? s["z"].as<double>() : 0.0);
    } else {
      throw std::runtime_error("RobotCheck: an obstacle it does not mirror");
    }
  }

  urdf::ModelInterfaceSharedPtr model_;
  std::vector<std::string> chain_;
  std::map<std::string, double> fixed_values_;
  std::vector<urdf::LinkConstSharedPtr> order_;
  std::vector<Part> parts_;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> obstacles_;
  std::map<std::string, Eigen::Isometry3d, std::less<>,
           Eigen::aligned_allocator<std::pair<const std::string, Eigen::Isometry3d>>>
      frames_;
};

}  // namespace varm::test
