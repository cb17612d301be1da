#pragma once
// Rigid-body dynamics of a chain of any length, M(q) qdd + C(q, qd) qd + g(q) = tau:
// inverse dynamics by the recursive Newton-Euler algorithm (RNEA), the mass
// matrix by the composite-rigid-body algorithm (CRBA), forward dynamics by a
// Cholesky (LLT) solve with that mass matrix. The paper simulates with the
// Gibbs-Appell equations; for a chain they give the same equations of motion.
//
// Spatial vectors (Featherstone) in link coordinates: a motion [w; v] of link k
// is expressed in F_k at F_k's origin (chain.hpp), a force [n; f] likewise.
// Transforms are kept as a rotation and a translation and inertias as
// (m, h, I), never as 6x6 matrices. The tip transform carries no mass and
// does not enter the dynamics; zero-length links are ordinary links.
//
// Units and contracts of every function below: q in rad (revolute) or m
// (prismatic), qd in rad/s or m/s, qdd in rad/s^2 or m/s^2, tau in N m or N,
// gravity in m/s^2 (world frame), energies in J. Every vector has m = dof
// entries (asserted) and `data` was made from `chain`; values are not checked
// (non-finite input gives non-finite output). Nothing throws.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/StdVector>

#include "varm/model/chain.hpp"

namespace varm {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A rigid body's inertia about a frame's origin, in that frame: mass m, first
/// moment h = m c (c the centre of mass) and rotational inertia
/// I = I_c - m [c]x [c]x about the origin. As a 6x6 spatial inertia it is
/// [I, [h]x; -[h]x, m 1] (Featherstone), applied here without forming it.
struct BodyInertia {
  double mass = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();
};

/// Workspace of the dynamics algorithms, sized once from the chain; it holds
/// the chain's constants in the form the algorithms use, so it belongs to the
/// chain it was made from.
struct DynamicsData {
  explicit DynamicsData(const Chain& chain);

  template <typename T>
  using Aligned = std::vector<T, Eigen::aligned_allocator<T>>;
  // Constants of link k: F_k at q_k = 0 in its parent's frame (link k-1's F_{k-1},
  // the world for k = 1) is (origin_rotation, origin_position).
  Aligned<Eigen::Matrix3d> origin_rotation;
  Aligned<Eigen::Vector3d> origin_position;
  std::vector<char> about_z;          ///< revolute about F_k's z (the rotation is cheaper)
  Aligned<BodyInertia> inertia;       ///< link k's inertia at F_k's origin
  // After update_transforms: F_k in its parent's frame is (rotation, position);
  // a motion [w; v] in the parent becomes [E w; E (v - p x w)] in F_k, E = R^T.
  Aligned<Eigen::Matrix3d> rotation;  ///< R_k
  Aligned<Eigen::Vector3d> position;  ///< p_k
  Aligned<BodyInertia> composite;     ///< CRBA: inertia of links k..m at F_k
  Aligned<Vector6d> axis;             ///< motion subspace S_k of joint k in F_k, constant
  Aligned<Vector6d> v, a, f;          ///< RNEA: velocity, acceleration, force of link k
  Eigen::MatrixXd mass_matrix;   ///< m x m, M(q), after mass_matrix()
  Eigen::VectorXd bias;          ///< m, C(q, qd) qd + g(q), after forward_dynamics()
  Eigen::VectorXd zeros;         ///< m zeros
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< of the mass matrix
};

/// Fills data.rotation and data.position for the joint values q (m entries).
void update_transforms(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                       DynamicsData& data);

/// RNEA: tau = M(q) qdd + C(q, qd) qd + g(q) for gravity `gravity` (world frame, m/s^2).
/// Allocates nothing.
void inverse_dynamics(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& qdd, const Eigen::Vector3d& gravity,
                      Eigen::Ref<Eigen::VectorXd> tau);

/// CRBA: M(q) into data.mass_matrix (symmetric, both triangles). Allocates nothing.
void mass_matrix(const Chain& chain, DynamicsData& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// Coriolis and centrifugal torques C(q, qd) qd (RNEA with qdd = 0, no gravity).
void coriolis_torques(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd, Eigen::Ref<Eigen::VectorXd> out);

/// Gravity torques g(q) (RNEA with qd = qdd = 0).
void gravity_torques(const Chain& chain, DynamicsData& data,
                     const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity,
                     Eigen::Ref<Eigen::VectorXd> out);

/// Forward dynamics: qdd = M(q)^-1 (tau - C(q, qd) qd - g(q)). Returns false when
/// M(q) is not positive definite (massless links) or the result is not finite
/// (qdd then holds no meaningful value).
/// Allocates nothing.
bool forward_dynamics(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd,
                      const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::Vector3d& gravity,
                      Eigen::Ref<Eigen::VectorXd> qdd);

/// Kinetic energy qd^T M(q) qd / 2 (computes the mass matrix).
double kinetic_energy(const Chain& chain, DynamicsData& data,
                      const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& qd);

/// Potential energy -sum_k m_k gravity . c_k, c_k link k's centre of mass in the world.
double potential_energy(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Eigen::Vector3d& gravity);

}  // namespace varm
