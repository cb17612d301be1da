#include "varm/dynamics/dynamics.hpp"

#include <cassert>

#include <Eigen/Geometry>

namespace varm {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& p) {
  Eigen::Matrix3d s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

// Pose of F_k in its parent's frame (link k-1's F_{k-1}, or the world for k = 0).
Eigen::Isometry3d joint_pose(const Chain& chain, int k, double q) {
  const LinkSpec& l = chain.link(k);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (k == 0)
    t = chain.base();
  else
    t.translation().x() = chain.link(k - 1).length;
  t = t * l.origin;
  if (l.joint == JointType::Revolute)
    t.linear() = t.linear() * Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
  else
    t.translation() += t.linear() * (q * l.axis);
  return t;
}

// Motion cross product v x m and force cross product v x* f.
Vector6d cross_motion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}
Vector6d cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace

DynamicsData::DynamicsData(const Chain& chain)
    : x(static_cast<size_t>(chain.dof())),
      inertia(static_cast<size_t>(chain.dof())),
      composite(static_cast<size_t>(chain.dof())),
      axis(static_cast<size_t>(chain.dof())),
      v(static_cast<size_t>(chain.dof())),
      a(static_cast<size_t>(chain.dof())),
      f(static_cast<size_t>(chain.dof())),
      mass_matrix(Eigen::MatrixXd::Zero(chain.dof(), chain.dof())),
      bias(Eigen::VectorXd::Zero(chain.dof())),
      zeros(Eigen::VectorXd::Zero(chain.dof())),
      llt(chain.dof()) {
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& l = chain.link(k);
    const size_t i = static_cast<size_t>(k);
    // Spatial inertia at F_k's origin of a body with mass m, centre of mass c
    // and rotational inertia I_c about c: [I_c - m [c]x [c]x, m [c]x; -m [c]x, m 1].
    const Eigen::Matrix3d c = skew(l.com);
    inertia[i] << l.inertia - l.mass * c * c, l.mass * c, -l.mass * c,
        l.mass * Eigen::Matrix3d::Identity();
    axis[i].setZero();
    if (l.joint == JointType::Revolute)
      axis[i].head<3>() = l.axis;
    else
      axis[i].tail<3>() = l.axis;
  }
}

void update_transforms(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                       DynamicsData& data) {
  assert(q.size() == chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    const Eigen::Isometry3d t = joint_pose(chain, k, q[k]);
    const Eigen::Matrix3d rt = t.linear().transpose();
    // Child from parent: [R^T, 0; -R^T [p]x, R^T] for F_k at (R, p) in the parent.
    Matrix6d& x = data.x[static_cast<size_t>(k)];
    x << rt, Eigen::Matrix3d::Zero(), -rt * skew(t.translation()), rt;
  }
}

void inverse_dynamics(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
                      Eigen::Ref<Eigen::VectorXd> tau) {
  const int m = chain.dof();
  assert(qd.size() == m && qdd.size() == m && tau.size() == m);
  update_transforms(chain, q, data);
  // Forward pass: velocities and accelerations; gravity as a base acceleration -g.
  Vector6d v_parent = Vector6d::Zero(), a_parent;
  a_parent << Eigen::Vector3d::Zero(), -gravity;
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    const Vector6d vj = data.axis[i] * qd[k];
    data.v[i].noalias() = data.x[i] * v_parent;
    data.v[i] += vj;
    data.a[i].noalias() = data.x[i] * a_parent;
    data.a[i] += data.axis[i] * qdd[k] + cross_motion(data.v[i], vj);
    const Vector6d h = data.inertia[i] * data.v[i];
    data.f[i].noalias() = data.inertia[i] * data.a[i];
    data.f[i] += cross_force(data.v[i], h);
    v_parent = data.v[i];
    a_parent = data.a[i];
  }
  // Backward pass: joint torques and forces passed to the parent.
  for (int k = m - 1; k >= 0; --k) {
    const size_t i = static_cast<size_t>(k);
    tau[k] = data.axis[i].dot(data.f[i]);
    if (k > 0) data.f[i - 1].noalias() += data.x[i].transpose() * data.f[i];
  }
}

void mass_matrix(const Chain& chain, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  const int m = chain.dof();
  update_transforms(chain, q, data);
  for (int k = m - 1; k >= 0; --k) {
    const size_t i = static_cast<size_t>(k);
    data.composite[i] = data.inertia[i];
    if (k + 1 < m)
      data.composite[i].noalias() +=
          data.x[i + 1].transpose() * data.composite[i + 1] * data.x[i + 1];
  }
  Eigen::MatrixXd& M = data.mass_matrix;
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    Vector6d f = data.composite[i] * data.axis[i];
    M(k, k) = data.axis[i].dot(f);
    for (int j = k; j > 0; --j) {
      f = data.x[static_cast<size_t>(j)].transpose() * f;
      M(k, j - 1) = M(j - 1, k) = data.axis[static_cast<size_t>(j - 1)].dot(f);
    }
  }
}

void coriolis_torques(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> out) {
  inverse_dynamics(chain, data, q, qd, data.zeros, Eigen::Vector3d::Zero(), out);
}

void gravity_torques(const Chain& chain, DynamicsData& data,
                     const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                     Eigen::Ref<Eigen::VectorXd> out) {
  inverse_dynamics(chain, data, q, data.zeros, data.zeros, gravity, out);
}

bool forward_dynamics(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::Vector3d& gravity,
                      Eigen::Ref<Eigen::VectorXd> qdd) {
  inverse_dynamics(chain, data, q, qd, data.zeros, gravity, data.bias);  // C qd + g
  mass_matrix(chain, data, q);
  data.llt.compute(data.mass_matrix);
  if (data.llt.info() != Eigen::Success) return false;
  qdd = tau - data.bias;
  data.llt.solveInPlace(qdd);
  return qdd.allFinite();
}

double kinetic_energy(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd) {
  mass_matrix(chain, data, q);
  return 0.5 * qd.dot(data.mass_matrix * qd);
}

double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Vector3d& gravity) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  double energy = 0;
  for (int k = 0; k < chain.dof(); ++k) {
    frame = frame * joint_pose(chain, k, q[k]);
    energy -= chain.link(k).mass * gravity.dot(frame * chain.link(k).com);
  }
  return energy;
}

}  // namespace varm
