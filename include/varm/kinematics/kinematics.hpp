#pragma once
// Positions of all points and the concatenated Jacobian J (eq. 1-3) in one pass
// over the chain; the force mapping tau = J^T F_v (eq. 4).

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/StdVector>

#include "varm/model/virtual_arms.hpp"

namespace varm {

/// Workspace of compute_kinematics, sized once from the description: use it
/// only with the VirtualArms it was made for. Lengths in m, angles in rad.
struct KinematicsData {
  explicit KinematicsData(const VirtualArms& arms);

  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> frames;  ///< F_k, world
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();  ///< the tip frame E_m * tip, world
  /// 3 x (m+1): origins of F_k, then the tip's origin. For a prismatic joint
  /// this origin slides with q_k, while a point "on joint k" stays where the
  /// slide starts, fixed on link k-1.
  Eigen::Matrix3Xd joint_positions;
  Eigen::Matrix3Xd link_ends;        ///< 3 x m: end of each link's segment (Chain::segment_end), world
  Eigen::Matrix3Xd joint_axes;       ///< 3 x m: joint axes in the world frame
  Eigen::VectorXd link_angles;       ///< m: planar chains: absolute angle phi_k of link k, unwrapped
  Eigen::Matrix3Xd points;           ///< 3 x n: point positions in the world frame
  Eigen::MatrixXd jacobian;          ///< (l n) x m: J = [J_1; ...; J_n] (eq. 3)
};

/// Forward kinematics of every link and point and the concatenated Jacobian,
/// in one pass: all row blocks share the joint positions and axes, and the
/// block of a point on link k is zero beyond column k. Allocates nothing.
/// `q` has m entries (rad for a revolute joint, m for a prismatic one; size
/// asserted, values not checked: a non-finite q gives non-finite results);
/// `data` was made for `arms`. J's position rows are in m/rad (revolute) or
/// m/m (prismatic), its rotation rows in rad/rad or 0. Throws nothing.
void compute_kinematics(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsData& data);

/// Forward kinematics only (frames, joint positions and axes, points); no
/// Jacobian (data.jacobian keeps what it held). Preconditions as compute_kinematics.
void compute_positions(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data);

/// Task coordinates of point i after compute_positions: x, y, z as selected,
/// and for planar rz the absolute angle phi of the point's link. Rotation
/// components of spatial tasks have no coordinate; they are reported as 0.
/// 0 <= i < n; `out` has l entries (asserted).
void point_task_coordinates(const VirtualArms& arms, const KinematicsData& data, int i,
                            Eigen::Ref<Eigen::VectorXd> out);

/// Absolute orientation of the link that point i (0 <= i < n) lies on
/// (world frame), after compute_positions.
inline const Eigen::Isometry3d& point_frame(const VirtualArms& arms, const KinematicsData& data,
                                            int i) {
  return data.frames[static_cast<size_t>(arms.point(i).link0)];
}

/// Eq. (4): joint forces from the concatenated point forces, tau = J^T F_v,
/// with J of the last compute_kinematics. `forces` has l n entries (N for
/// position rows, N m for rotation rows); `tau` m entries (N m for a
/// revolute joint, N for a prismatic one); sizes asserted.
void joint_forces(const KinematicsData& data, const Eigen::Ref<const Eigen::VectorXd>& forces,
                  Eigen::Ref<Eigen::VectorXd> tau);

}  // namespace varm
