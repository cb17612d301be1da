#pragma once
// Rigid-body dynamics of a chain of any length, M(q) qdd + C(q, qd) qd + g(q) = tau:
// inverse dynamics by the recursive Newton-Euler algorithm (RNEA), the mass
// matrix by the composite-rigid-body algorithm (CRBA), forward dynamics by a
// Cholesky (LLT) solve with that mass matrix. The paper simulates with the
// Gibbs-Appell equations; for a chain they give the same equations of motion.
//
// Spatial vectors (Featherstone) in link coordinates: a motion [w; v] of link k
// is expressed in F_k at F_k's origin (chain.hpp), a force [n; f] likewise.

#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/StdVector>

#include "varm/model/chain.hpp"

namespace varm {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Workspace of the dynamics algorithms, sized once from the chain.
struct DynamicsData {
  explicit DynamicsData(const Chain& chain);

  template <typename T>
  using Aligned = std::vector<T, Eigen::aligned_allocator<T>>;
  Aligned<Matrix6d> x;        ///< motion transform from link k-1's frame (world for k = 1) to F_k
  Aligned<Matrix6d> inertia;  ///< spatial inertia of link k at F_k's origin, constant
  Aligned<Matrix6d> composite;  ///< CRBA: inertia of links k..m at F_k
  Aligned<Vector6d> axis;     ///< motion subspace S_k of joint k in F_k, constant
  Aligned<Vector6d> v, a, f;  ///< RNEA: velocity, acceleration, force of link k
  Eigen::MatrixXd mass_matrix;   ///< m x m, M(q), after mass_matrix()
  Eigen::VectorXd bias;          ///< m, C(q, qd) qd + g(q), after forward_dynamics()
  Eigen::VectorXd zeros;         ///< m zeros
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< of the mass matrix
};

/// Fills data.x for the joint values q (m entries).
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
/// M(q) is not positive definite (massless links) or the result is not finite.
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
