#pragma once
// Virtual arms: end-points on joints or links of the actual arm (paper, Fig. 2).
// The actual end-point (tip of the last link) is always the last point, the
// paper's n-th arm; virtual points come first, in the order given.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/model/chain.hpp"

namespace varm {

/// Where a virtual end-point sits, in the paper's numbering (links and joints
/// from 1 at the base).
struct PointSpec {
  enum class Kind { Joint, LinkFraction, LinkOffset };
  Kind kind = Kind::Joint;
  int index = 2;                                   ///< joint k (2..m) or link k (1..m)
  double at = 1.0;                                 ///< LinkFraction: 0 < at <= 1
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< LinkOffset: in link k's frame F_k

  static PointSpec on_joint(int k) { return {Kind::Joint, k, 1.0, Eigen::Vector3d::Zero()}; }
  static PointSpec on_link(int k, double at) {
    return {Kind::LinkFraction, k, at, Eigen::Vector3d::Zero()};
  }
  static PointSpec at_offset(int k, const Eigen::Vector3d& offset) {
    return {Kind::LinkOffset, k, 1.0, offset};
  }
};

/// A task coordinate of every point: rows of the point's 6D twist Jacobian.
/// Planar tasks use x, y (and phi = rz); spatial ones x, y, z (and rx, ry, rz).
enum class TaskAxis { X = 0, Y = 1, Z = 2, RX = 3, RY = 4, RZ = 5 };

/// The task coordinates, the same for every point (the paper's l).
class Task {
 public:
  /// Throws InputError naming "task" on an empty list, "task[i]" (from 1) on a repeated axis.
  explicit Task(std::vector<TaskAxis> axes);
  static Task planar_xy() { return Task({TaskAxis::X, TaskAxis::Y}); }
  static Task planar_xyphi() { return Task({TaskAxis::X, TaskAxis::Y, TaskAxis::RZ}); }
  static Task spatial_xyz() { return Task({TaskAxis::X, TaskAxis::Y, TaskAxis::Z}); }
  static Task spatial_full() {
    return Task({TaskAxis::X, TaskAxis::Y, TaskAxis::Z, TaskAxis::RX, TaskAxis::RY, TaskAxis::RZ});
  }

  int size() const { return static_cast<int>(axes_.size()); }
  TaskAxis axis(int i) const { return axes_[static_cast<size_t>(i)]; }
  const std::vector<TaskAxis>& axes() const { return axes_; }
  bool has_rotation() const;
  /// Names as in the scenario file: "x", "y", "phi" (planar rz) ...
  std::vector<std::string> names(bool planar) const;

 private:
  std::vector<TaskAxis> axes_;
};

/// A point rigidly attached to a link: link index (0-based) and its position in
/// that link's frame F_k.
struct PointAttachment {
  int link0;
  Eigen::Vector3d offset;
};

/// Immutable description: the chain, its points (virtual ones, then the actual
/// end-point) and the task coordinates.
class VirtualArms {
 public:
  /// Throws InputError naming "points[i].joint", ".link", ".at" or ".offset"
  /// (i counted from 1, as links and joints) when a point is on joint 1 (the
  /// fixed base: its Jacobian is zero), on a joint or link that does not
  /// exist, at a fraction outside (0, 1], at an offset that is not finite,
  /// beyond ±1e6 m or (planar chain) off z = 0; "task[i]" when the task's
  /// axes do not suit the chain (z or rx, ry on a planar chain).
  VirtualArms(Chain chain, const std::vector<PointSpec>& virtual_points, Task task);

  const Chain& chain() const { return chain_; }
  const Task& task() const { return task_; }
  int dof() const { return chain_.dof(); }           ///< m
  int num_points() const { return static_cast<int>(points_.size()); }  ///< n
  int task_dim() const { return task_.size(); }      ///< l
  int rows() const { return task_dim() * num_points(); }  ///< l * n
  /// 0 <= i < num_points() (not checked), the end-point last.
  const PointAttachment& point(int i) const { return points_[static_cast<size_t>(i)]; }
  const std::vector<PointAttachment>& points() const { return points_; }
  /// The specs as given, plus the actual end-point last (Kind::LinkFraction, at = 1 on link m).
  const std::vector<PointSpec>& specs() const { return specs_; }
  /// Arc length (m) of point i from the base along the arm (used by the planner's f(i)).
  double arc_length(int i) const { return arc_lengths_[static_cast<size_t>(i)]; }

 private:
  Chain chain_;
  Task task_;
  std::vector<PointSpec> specs_;
  std::vector<PointAttachment> points_;
  std::vector<double> arc_lengths_;
};

}  // namespace varm
