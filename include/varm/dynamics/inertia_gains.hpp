#pragma once
// PD gains from an arm's own inertia (docs/REACTIVE.md, "Gains"), for the
// tracking law of `varm react` and `simulate`'s follow (eq. 17'), whose
// error obeys M e'' + B e' + K e = 0 to first order while the torque is held
// over each control period Tc. With D = diag(M(q)) at the configuration q,
//
//   K = omega^2 D,   B = 2 zeta omega D,   omega = mu / (2 zeta Tc lambda_max(M^-1 D)).
//
// Each joint is damped at the ratio zeta on its own inertia M_jj. Because K
// and B are both proportional to D, M^-1 B and M^-1 K share their
// eigenvectors: the linearised loop splits into modes (eigenvalues lambda_i
// of M^-1 D), mode i a unit mass with b_i = 2 zeta omega lambda_i and
// k_i = omega^2 lambda_i, and the held law's rule (docs/SIMULATION.md, "The
// stability rule": b Tc / m < 2 and k Tc / b < 2) is exact for it. omega puts
// the fastest mode at Tc lambda_max(M^-1 B) = mu; then Tc K_j / B_j =
// omega Tc / (2 zeta) = mu / (4 zeta^2 lambda_max(M^-1 D)) <= mu / (4 zeta^2)
// (lambda_max(M^-1 D) >= 1, D being M's diagonal). mu well below 2 leaves
// room for M changing along the motion.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "varm/dynamics/pd_control.hpp"
#include "varm/model/chain.hpp"

namespace varm {

struct InertiaGainOptions {
  double damping_ratio = 1.0;   ///< zeta > 0, on each joint's own inertia M_jj
  /// mu in (0, 2): Tc lambda_max(M^-1 B) at q, the held law's damping margin
  /// (unstable at 2). 0.25: 8 times below, so that it stays below 2 wherever
  /// the arm goes (tests/dynamics/test_inertia_gains.cpp checks both arms).
  double damping_margin = 0.25;
};

struct InertiaGains {
  PdGains gains;
  double bandwidth = 0.0;  ///< omega, rad/s
  double coupling = 0.0;   ///< lambda_max(M^-1 D) at q (>= 1; 1 for a diagonal M)
};

/// The gains above at q (m entries) for the control period Tc (s). Throws
/// InputError naming "control_period" (not finite > 0), "q" (not m finite
/// values), "damping_ratio" / "damping_margin" (out of range) or "arm" (a
/// mass matrix that is not positive definite at q).
InertiaGains inertia_gains(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, double control_period,
                           const InertiaGainOptions& options = {});

/// The buffers of the overload below for an arm of m joints, made once.
struct InertiaGainData {
  explicit InertiaGainData(int dof);
  Eigen::VectorXd d;                                         ///< diag(M)
  Eigen::LLT<Eigen::MatrixXd> llt;                           ///< of M
  Eigen::MatrixXd reduced;                                   ///< L^-1 D L^-T, M = L L^T
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen;      ///< its eigenvalues: those of M^-1 D
};

/// The gains above from M(q) already computed (`mass`, m x m: e.g.
/// DynamicsData::mass_matrix after mass_matrix(), or SimulationData's after
/// a period), into `out`: the same values as inertia_gains(chain, q, ...)
/// up to rounding. Allocates nothing once out's gains hold m entries.
/// Throws InputError naming "control_period", "damping_ratio" /
/// "damping_margin" or "arm" as the overload above; "mass" when it is not
/// data's size.
void inertia_gains(const Eigen::Ref<const Eigen::MatrixXd>& mass, double control_period, InertiaGainData& data,
                   InertiaGains& out, const InertiaGainOptions& options = {});

/// Tc lambda_max(M(q)^-1 B) for diagonal gains b (m entries) at q: the
/// damping margin of the held PD law at q (docs/SIMULATION.md; < 2 needed).
/// +infinity when M is not positive definite there.
double damping_margin(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& b, double control_period);

}  // namespace varm
