#include "varm/dynamics/dynamics.hpp"

#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

namespace varm {
namespace {

Eigen::Matrix3d dyn_skew(const Eigen::Vector3d& p) {
  Eigen::Matrix3d s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

// Pose of F_k at q_k = 0 in its parent's frame (link k-1's F_{k-1}, or the world for k = 0):
// E_{k-1} * origin_k, with E_{k-1} = F_{k-1} * Tx(length_{k-1}).
Eigen::Isometry3d dyn_rest_pose(const Chain& chain, int k) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (k == 0)
    t = chain.base();
  else
    t.translation().x() = chain.link(k - 1).length;
  return t * chain.link(k).origin;
}

// Pose of F_k in its parent's frame for the joint value q.
Eigen::Isometry3d dyn_joint_pose(const Chain& chain, int k, double q) {
  const LinkSpec& l = chain.link(k);
  Eigen::Isometry3d t = dyn_rest_pose(chain, k);
  if (l.joint == JointType::Revolute)
    t.linear() = t.linear() * Eigen::AngleAxisd(q, l.axis).toRotationMatrix();
  else
    t.translation() += t.linear() * (q * l.axis);
  return t;
}

// Motion transform from the parent to F_k at (R, p): [E w; E (v - p x w)], E = R^T.
inline Vector6d dyn_motion_to_child(const Eigen::Matrix3d& r, const Eigen::Vector3d& p,
                                    const Vector6d& m) {
  Vector6d out;
  const Eigen::Vector3d w = m.head<3>();
  const Eigen::Vector3d v = m.tail<3>() - p.cross(w);
  out.head<3>().noalias() = r.transpose() * w;
  out.tail<3>().noalias() = r.transpose() * v;
  return out;
}

// Force transform from F_k at (R, p) to the parent (the transpose of the motion
// transform): [R n + p x (R f); R f].
inline Vector6d dyn_force_to_parent(const Eigen::Matrix3d& r, const Eigen::Vector3d& p,
                                    const Vector6d& f) {
  Vector6d out;
  out.tail<3>().noalias() = r * f.tail<3>();
  out.head<3>().noalias() = r * f.head<3>();
  out.head<3>() += p.cross(Eigen::Vector3d(out.tail<3>()));
  return out;
}

// Spatial inertia times a motion: [I w + h x v; m v - h x w].
inline Vector6d dyn_apply_inertia(const BodyInertia& b, const Vector6d& m) {
  Vector6d out;
  const Eigen::Vector3d w = m.head<3>(), v = m.tail<3>();
  out.head<3>().noalias() = b.rotational * w;
  out.head<3>() += b.h.cross(v);
  out.tail<3>() = b.mass * v - b.h.cross(w);
  return out;
}

// Adds a body's inertia given in F_k at (R, p) to one given in the parent's frame:
// m' = m, h' = R h + m p, I' = R I R^T - [p]x [R h]x - [R h + m p]x [p]x.
void dyn_add_inertia_to_parent(const Eigen::Matrix3d& r, const Eigen::Vector3d& p,
                               const BodyInertia& child, BodyInertia& parent) {
  const Eigen::Vector3d hr = r * child.h;
  const Eigen::Vector3d hp = hr + child.mass * p;
  const Eigen::Matrix3d ps = dyn_skew(p);
  parent.mass += child.mass;
  parent.h += hp;
  parent.rotational.noalias() += r * child.rotational * r.transpose();
  parent.rotational.noalias() -= ps * dyn_skew(hr);
  parent.rotational.noalias() -= dyn_skew(hp) * ps;
}

// Motion cross product v x m and force cross product v x* f.
inline Vector6d dyn_cross_motion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}
inline Vector6d dyn_cross_force(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

}  // namespace

DynamicsData::DynamicsData(const Chain& chain)
    : origin_rotation(static_cast<size_t>(chain.dof())),
      origin_position(static_cast<size_t>(chain.dof())),
      about_z(static_cast<size_t>(chain.dof()), 0),
      inertia(static_cast<size_t>(chain.dof())),
      rotation(static_cast<size_t>(chain.dof())),
      position(static_cast<size_t>(chain.dof())),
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
    const Eigen::Isometry3d rest = dyn_rest_pose(chain, k);
    origin_rotation[i] = rest.linear();
    origin_position[i] = rest.translation();
    about_z[i] = l.joint == JointType::Revolute && l.axis.x() == 0.0 && l.axis.y() == 0.0;
    rotation[i] = origin_rotation[i];
    position[i] = origin_position[i];
    // A body with mass m, centre of mass c and rotational inertia I_c about c
    // has, about F_k's origin, h = m c and I = I_c - m [c]x [c]x.
    const Eigen::Matrix3d c = dyn_skew(l.com);
    inertia[i].mass = l.mass;
    inertia[i].h = l.mass * l.com;
    inertia[i].rotational = l.inertia - l.mass * c * c;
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
    const LinkSpec& l = chain.link(k);
    const size_t i = static_cast<size_t>(k);
    const Eigen::Matrix3d& r0 = data.origin_rotation[i];
    Eigen::Matrix3d& r = data.rotation[i];
    if (l.joint == JointType::Prismatic) {
      r = r0;
      data.position[i] = data.origin_position[i] + r0 * (q[k] * l.axis);
      continue;
    }
    data.position[i] = data.origin_position[i];
    if (data.about_z[i]) {
      // r0 * Rz(+-q): the third column is r0's.
      const double angle = l.axis.z() * q[k];
      const double c = std::cos(angle), s = std::sin(angle);
      r.col(0) = c * r0.col(0) + s * r0.col(1);
      r.col(1) = c * r0.col(1) - s * r0.col(0);
      r.col(2) = r0.col(2);
    } else {
      r.noalias() = r0 * Eigen::AngleAxisd(q[k], l.axis).toRotationMatrix();
    }
  }
}

namespace {

// RNEA after update_transforms.
void dyn_rnea(const Chain& chain, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& qd,
              const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
              Eigen::Ref<Eigen::VectorXd> tau) {
  const int m = chain.dof();
  assert(qd.size() == m && qdd.size() == m && tau.size() == m);
  // Forward pass: velocities and accelerations; gravity as a base acceleration -g.
  Vector6d v_parent = Vector6d::Zero(), a_parent;
  a_parent << Eigen::Vector3d::Zero(), -gravity;
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    const Eigen::Matrix3d& r = data.rotation[i];
    const Eigen::Vector3d& p = data.position[i];
    const Vector6d vj = data.axis[i] * qd[k];
    data.v[i] = dyn_motion_to_child(r, p, v_parent) + vj;
    data.a[i] = dyn_motion_to_child(r, p, a_parent) + data.axis[i] * qdd[k] +
                dyn_cross_motion(data.v[i], vj);
    const Vector6d h = dyn_apply_inertia(data.inertia[i], data.v[i]);
    data.f[i] = dyn_apply_inertia(data.inertia[i], data.a[i]) + dyn_cross_force(data.v[i], h);
    v_parent = data.v[i];
    a_parent = data.a[i];
  }
  // Backward pass: joint torques and forces passed to the parent.
  for (int k = m - 1; k >= 0; --k) {
    const size_t i = static_cast<size_t>(k);
    tau[k] = data.axis[i].dot(data.f[i]);
    if (k > 0) data.f[i - 1] += dyn_force_to_parent(data.rotation[i], data.position[i], data.f[i]);
  }
}

// CRBA after update_transforms.
void dyn_crba(const Chain& chain, DynamicsData& data) {
  const int m = chain.dof();
  for (int k = m - 1; k >= 0; --k) {
    const size_t i = static_cast<size_t>(k);
    data.composite[i] = data.inertia[i];
    if (k + 1 < m)
      dyn_add_inertia_to_parent(data.rotation[i + 1], data.position[i + 1], data.composite[i + 1],
                                data.composite[i]);
  }
  Eigen::MatrixXd& M = data.mass_matrix;
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    Vector6d f = dyn_apply_inertia(data.composite[i], data.axis[i]);
    M(k, k) = data.axis[i].dot(f);
    for (int j = k; j > 0; --j) {
      const size_t ji = static_cast<size_t>(j);
      f = dyn_force_to_parent(data.rotation[ji], data.position[ji], f);
      M(k, j - 1) = M(j - 1, k) = data.axis[ji - 1].dot(f);
    }
  }
}

}  // namespace

void inverse_dynamics(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
                      Eigen::Ref<Eigen::VectorXd> tau) {
  update_transforms(chain, q, data);
  dyn_rnea(chain, data, qd, qdd, gravity, tau);
}

void mass_matrix(const Chain& chain, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  update_transforms(chain, q, data);
  dyn_crba(chain, data);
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
  update_transforms(chain, q, data);  // once for both
  dyn_rnea(chain, data, qd, data.zeros, gravity, data.bias);  // C qd + g
  dyn_crba(chain, data);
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
    frame = frame * dyn_joint_pose(chain, k, q[k]);
    energy -= chain.link(k).mass * gravity.dot(frame * chain.link(k).com);
  }
  return energy;
}

}  // namespace varm
