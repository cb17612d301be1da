#include "varm/dynamics/inertia_gains.hpp"

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "varm/dynamics/dynamics.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

// lambda_max(M^-1 diag(b)): the largest generalised eigenvalue of diag(b) v = lambda M v.
double largest_eigenvalue(const Eigen::MatrixXd& mass, const Eigen::VectorXd& b) {
  const Eigen::MatrixXd bm = b.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(bm, mass, Eigen::EigenvaluesOnly);
  if (eig.info() != Eigen::Success) return std::numeric_limits<double>::infinity();
  return eig.eigenvalues().maxCoeff();
}

}  // namespace

double damping_margin(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::VectorXd>& b, double control_period) {
  DynamicsData dyn(chain);
  mass_matrix(chain, dyn, q);
  return control_period * largest_eigenvalue(dyn.mass_matrix, b);
}

InertiaGains inertia_gains(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, double control_period,
                           const InertiaGainOptions& o) {
  const int m = chain.dof();
  if (!(std::isfinite(control_period) && control_period > 0))
    throw InputError("control_period", "a finite time > 0 (s)", format_number(control_period));
  if (q.size() != m) throw InputError("q", std::to_string(m) + " joint values", std::to_string(q.size()));
  if (!q.allFinite()) throw InputError("q", "finite joint values", "a non-finite value");
  if (!(std::isfinite(o.damping_ratio) && o.damping_ratio > 0))
    throw InputError("damping_ratio", "a finite number > 0", format_number(o.damping_ratio));
  if (!(o.damping_margin > 0 && o.damping_margin < 2))
    throw InputError("damping_margin", "a number in (0, 2)", format_number(o.damping_margin));
  DynamicsData dyn(chain);
  mass_matrix(chain, dyn, q);
  const Eigen::VectorXd d = dyn.mass_matrix.diagonal();
  const double coupling = largest_eigenvalue(dyn.mass_matrix, d);
  if (!(d.minCoeff() > 0) || !std::isfinite(coupling))
    throw InputError("arm", "a mass matrix that is positive definite at the start (every joint moving some mass)",
                     "one that is not");
  InertiaGains out;
  out.coupling = coupling;
  out.bandwidth = o.damping_margin / (2.0 * o.damping_ratio * control_period * coupling);
  out.gains.k = (out.bandwidth * out.bandwidth) * d;
  out.gains.b = (2.0 * o.damping_ratio * out.bandwidth) * d;
  return out;
}

}  // namespace varm
