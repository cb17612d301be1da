#include "varm/kinematics/kinematics.hpp"

#include <cassert>
#include <cmath>

namespace varm {

KinematicsData::KinematicsData(const VirtualArms& arms)
    : frames(static_cast<size_t>(arms.dof())),
      joint_positions(3, arms.dof() + 1),
      link_ends(3, arms.dof()),
      joint_axes(3, arms.dof()),
      link_angles(arms.dof()),
      points(3, arms.num_points()),
      jacobian(Eigen::MatrixXd::Zero(arms.rows(), arms.dof())) {}

namespace {

// Planar chains: the same frames from 2D rotations (no 3D products, no atan2).
void compute_positions_planar(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                              KinematicsData& data) {
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  double angle = chain.base_yaw();
  Eigen::Vector2d end = chain.base().translation().head<2>();  // E_{k-1}
  Eigen::Matrix2d rot_end = chain.base().linear().topLeftCorner<2, 2>();
  for (int k = 0; k < m; ++k) {
    const LinkSpec& link = chain.link(k);
    Eigen::Vector2d origin = end + rot_end * link.origin.translation().head<2>();
    angle += chain.origin_yaw(k);
    if (link.joint == JointType::Revolute) {
      angle += link.axis.z() * q[k];
    } else {
      const double c0 = std::cos(angle), s0 = std::sin(angle);
      origin += q[k] * (Eigen::Matrix2d() << c0, -s0, s0, c0).finished() * link.axis.head<2>();
    }
    const double c = std::cos(angle), s = std::sin(angle);
    Eigen::Isometry3d& f = data.frames[static_cast<size_t>(k)];
    f.matrix().setIdentity();
    f.linear().topLeftCorner<2, 2>() << c, -s, s, c;
    f.translation().head<2>() = origin;
    data.link_angles[k] = angle;
    data.joint_positions.col(k) << origin, 0.0;
    data.joint_axes.col(k) = f.linear() * link.axis;
    rot_end = f.linear().topLeftCorner<2, 2>();
    end = origin + link.length * Eigen::Vector2d(c, s);
    data.link_ends.col(k) << origin + rot_end * chain.segment_end(k).head<2>(), 0.0;
  }
  const Eigen::Isometry3d& tip = chain.tip();
  Eigen::Vector2d tip_origin = end + rot_end * tip.translation().head<2>();
  data.joint_positions.col(m) << tip_origin, 0.0;
  data.tip.matrix().setIdentity();
  data.tip.linear().topLeftCorner<2, 2>() = rot_end * tip.linear().topLeftCorner<2, 2>();
  data.tip.translation().head<2>() = tip_origin;
  for (int i = 0; i < arms.num_points(); ++i) {
    const PointAttachment& a = arms.point(i);
    const Eigen::Isometry3d& f = data.frames[static_cast<size_t>(a.link0)];
    data.points.col(i) << f.translation().head<2>() + f.linear().topLeftCorner<2, 2>() * a.offset.head<2>(),
        0.0;
  }
}

}  // namespace

void compute_positions(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data) {
  if (arms.chain().is_planar()) return compute_positions_planar(arms, q, data);
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  assert(q.size() == m);
  Eigen::Isometry3d end = chain.base();  // E_{k-1}
  double angle = chain.base_yaw();  // yaw(chain.base()), computed once by the chain
  for (int k = 0; k < m; ++k) {
    const LinkSpec& link = chain.link(k);
    Eigen::Isometry3d& f = data.frames[static_cast<size_t>(k)];
    f = end * link.origin;
    if (link.joint == JointType::Revolute)
      f.linear() = f.linear() * Eigen::AngleAxisd(q[k], link.axis).toRotationMatrix();
    else
      f.translation() += f.linear() * (q[k] * link.axis);
    data.joint_positions.col(k) = f.translation();
    data.joint_axes.col(k) = f.linear() * link.axis;
    data.link_ends.col(k) = f * chain.segment_end(k);
    angle += chain.origin_yaw(k) + (link.joint == JointType::Revolute ? link.axis.z() * q[k] : 0.0);
    data.link_angles[k] = angle;
    end = f;
    end.translation() += f.linear().col(0) * link.length;
  }
  data.tip = end * chain.tip();
  data.joint_positions.col(m) = data.tip.translation();
  for (int i = 0; i < arms.num_points(); ++i) {
    const PointAttachment& a = arms.point(i);
    data.points.col(i) = data.frames[static_cast<size_t>(a.link0)] * a.offset;
  }
}

void compute_kinematics(const VirtualArms& arms, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsData& data) {
  compute_positions(arms, q, data);
  const Chain& chain = arms.chain();
  const Task& task = arms.task();
  const int l = task.size();
  const int m = chain.dof();
  Eigen::MatrixXd& J = data.jacobian;
  // Eq. (1)-(3): row block i is J_i. Column j of a point on link k (0-based,
  // j <= k) is [z_j x (x_i - p_j); z_j] for a revolute joint and [z_j; 0] for
  // a prismatic one; columns j > k are zero. J is filled column by column, so
  // that the writes are contiguous (column-major storage).
  if (chain.is_planar()) {
    // In the plane: [vx, vy, wz] = a_j [-(y_i - y_j), x_i - x_j, 1] for a
    // revolute joint about a_j z, and [axis_x, axis_y, 0] for a prismatic one.
    int comp[6];
    for (int r = 0; r < l; ++r)
      comp[r] = task.axis(r) == TaskAxis::RZ ? 2 : static_cast<int>(task.axis(r));
    for (int j = 0; j < m; ++j) {
      const LinkSpec& link = chain.link(j);
      const bool revolute = link.joint == JointType::Revolute;
      const double az = link.axis.z();
      const double xj = data.joint_positions(0, j), yj = data.joint_positions(1, j);
      double* col = J.col(j).data();
      for (int i = 0; i < arms.num_points(); ++i) {
        double v[3] = {0.0, 0.0, 0.0};
        if (arms.point(i).link0 >= j) {
          if (revolute) {
            v[0] = -az * (data.points(1, i) - yj);
            v[1] = az * (data.points(0, i) - xj);
            v[2] = az;
          } else {
            v[0] = data.joint_axes(0, j);
            v[1] = data.joint_axes(1, j);
          }
        }
        for (int r = 0; r < l; ++r) col[i * l + r] = v[comp[r]];
      }
    }
    return;
  }
  for (int j = 0; j < m; ++j) {
    const bool revolute = chain.link(j).joint == JointType::Revolute;
    const Eigen::Vector3d z = data.joint_axes.col(j);
    const Eigen::Vector3d p = data.joint_positions.col(j);
    double* col = J.col(j).data();
    for (int i = 0; i < arms.num_points(); ++i) {
      Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
      if (arms.point(i).link0 >= j) {
        if (revolute) {
          twist.head<3>() = z.cross(data.points.col(i) - p);
          twist.tail<3>() = z;
        } else {
          twist.head<3>() = z;
        }
      }
      for (int r = 0; r < l; ++r) col[i * l + r] = twist[static_cast<int>(task.axis(r))];
    }
  }
}

void point_task_coordinates(const VirtualArms& arms, const KinematicsData& data, int i,
                            Eigen::Ref<Eigen::VectorXd> out) {
  const Task& task = arms.task();
  assert(out.size() == task.size());
  for (int r = 0; r < task.size(); ++r) {
    const int a = static_cast<int>(task.axis(r));
    if (a < 3) {
      out[r] = data.points(a, i);
    } else if (a == 5 && arms.chain().is_planar()) {
      out[r] = data.link_angles[arms.point(i).link0];
    } else {
      out[r] = 0.0;
    }
  }
}

void joint_forces(const KinematicsData& data, const Eigen::Ref<const Eigen::VectorXd>& forces,
                  Eigen::Ref<Eigen::VectorXd> tau) {
  assert(forces.size() == data.jacobian.rows() && tau.size() == data.jacobian.cols());
  tau.noalias() = data.jacobian.transpose() * forces;  // eq. (4)
}

}  // namespace varm
