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

namespace {

void require_gain_options(double control_period, const InertiaGainOptions& o) {
  if (!(std::isfinite(control_period) && control_period > 0))
    throw InputError("control_period", "a finite time > 0 (s)", format_number(control_period));
  if (!(std::isfinite(o.damping_ratio) && o.damping_ratio > 0))
    throw InputError("damping_ratio", "a finite number > 0", format_number(o.damping_ratio));
  if (!(o.damping_margin > 0 && o.damping_margin < 2))
    throw InputError("damping_margin", "a number in (0, 2)", format_number(o.damping_margin));
}

}  // namespace

InertiaGainData::InertiaGainData(int dof)
    : d(Eigen::VectorXd::Zero(dof)), llt(dof), reduced(Eigen::MatrixXd::Zero(dof, dof)), eigen(dof) {}

void inertia_gains(const Eigen::Ref<const Eigen::MatrixXd>& mass, double control_period, InertiaGainData& data,
                   InertiaGains& out, const InertiaGainOptions& o) {
  require_gain_options(control_period, o);
  const Eigen::Index m = data.d.size();
  if (mass.rows() != m || mass.cols() != m)
    throw InputError("mass", std::to_string(m) + " x " + std::to_string(m) + " (the arm's joints)",
                     std::to_string(mass.rows()) + " x " + std::to_string(mass.cols()));
  // lambda_max(M^-1 D): the eigenvalues of L^-1 D L^-T (M = L L^T), the
  // reduction GeneralizedSelfAdjointEigenSolver makes, in buffers made once.
  data.d = mass.diagonal();
  data.llt.compute(mass);
  double coupling = std::numeric_limits<double>::infinity();
  if (data.llt.info() == Eigen::Success && mass.allFinite()) {
    data.reduced.setZero();
    data.reduced.diagonal() = data.d;
    data.llt.matrixL().solveInPlace(data.reduced);
    data.llt.matrixU().solveInPlace<Eigen::OnTheRight>(data.reduced);
    data.eigen.compute(data.reduced, Eigen::EigenvaluesOnly);
    if (data.eigen.info() == Eigen::Success) coupling = data.eigen.eigenvalues().maxCoeff();
  }
  if (!(data.d.minCoeff() > 0) || !std::isfinite(coupling))
    throw InputError("arm", "a mass matrix that is positive definite at the start (every joint moving some mass)",
                     "one that is not");
  out.coupling = coupling;
  out.bandwidth = o.damping_margin / (2.0 * o.damping_ratio * control_period * coupling);
  out.gains.k = (out.bandwidth * out.bandwidth) * data.d;
  out.gains.b = (2.0 * o.damping_ratio * out.bandwidth) * data.d;
}

InertiaGains inertia_gains(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, double control_period,
                           const InertiaGainOptions& o) {
  const int m = chain.dof();
  require_gain_options(control_period, o);
  if (q.size() != m) throw InputError("q", std::to_string(m) + " joint values", std::to_string(q.size()));
  if (!q.allFinite()) throw InputError("q", "finite joint values", "a non-finite value");
  DynamicsData dyn(chain);
  mass_matrix(chain, dyn, q);
  InertiaGainData data(m);
  InertiaGains out;
  inertia_gains(dyn.mass_matrix, control_period, data, out, o);
  return out;
}

}  // namespace varm
