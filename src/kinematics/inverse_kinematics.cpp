#include "varm/kinematics/inverse_kinematics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/Cholesky>

#include "varm/error.hpp"

namespace varm {

std::string to_string(IkCase c) {
  switch (c) {
    case IkCase::Redundant: return "redundant";
    case IkCase::OverConstrained: return "over-constrained";
    case IkCase::Exact: return "exact";
    case IkCase::Singular: return "singular";
  }
  return "unknown";
}

std::string to_string(LimitMode mode) { return name_of(mode, kLimitModeNames); }

void validate(const SolverOptions& o, const char* section) {
  require_positive(o.rank_tolerance, section, "rank_tolerance");
  require(o.rank_tolerance < 1, section, "rank_tolerance", "a relative tolerance 0 < t < 1", o.rank_tolerance);
  require_non_negative(o.absolute_tolerance, section, "absolute_tolerance");
  require(o.max_step_norm > 0, section, "max_step_norm", "a positive number", o.max_step_norm);
}

IkCase classify(Eigen::Index rank, Eigen::Index rows, Eigen::Index cols) {
  if (rank < std::min(rows, cols)) return IkCase::Singular;
  if (rows == cols) return IkCase::Exact;
  return rows < cols ? IkCase::Redundant : IkCase::OverConstrained;
}

VirtualArmSolver::VirtualArmSolver(Eigen::Index rows, Eigen::Index cols,
                                   const SolverOptions& options)
    : rows_(rows), cols_(cols), options_(options) {
  assert(rows > 0 && cols > 0);
  assert(options_.rank_tolerance >= 0 && options_.absolute_tolerance >= 0);
  assert(options_.max_step_norm > 0);
  const Eigen::Index k = std::min(rows, cols);
  switch (options_.decomposition) {
    case RankDecomposition::ColumnPivotingQR:
      qr_ = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(rows, cols);
      qr_j_ = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(rows, cols);
      qr_j_of_.resize(rows, cols);
      break;
    case RankDecomposition::FullPivotingLU:
      lu_ = Eigen::FullPivLU<Eigen::MatrixXd>(rows, cols);
      break;
    case RankDecomposition::Svd:
      svd_ = Eigen::JacobiSVD<Eigen::MatrixXd>(rows, cols, Eigen::ComputeThinU | Eigen::ComputeThinV);
      break;
  }
  ls_ = Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(rows, k);
  q_.resize(rows, k);
  r_.resize(k, k);
  ja_.resize(rows, k);
  jb_.resize(k, cols);
  wq_.resize(rows, k);
  a_.resize(k, k);
  b_.resize(k, k);
  wj_.resize(rows, cols);
  sqrt_w_.resize(rows);
  wdx_.resize(rows);
  t_.resize(k, cols);
  dxb_.resize(k);
  y_.resize(k);
}

// Up to this ratio max W / min W, eq. (11) for LU and SVD goes through the
// normal equations of the well-conditioned Q; beyond, through a QR of W^1/2 Q.
constexpr double kNormalEquationsMaxRatio = 1e8;

// The number of leading pivots (or singular values, in decreasing order) above tol.
template <class Pivots>
static Eigen::Index count_leading_above(const Pivots& pivots, double tol) {
  Eigen::Index p = 0;
  while (p < pivots.size() && std::abs(pivots[p]) > tol) ++p;
  return p;
}

// The rank p: the leading pivots above both the relative and the absolute
// tolerance (the latter times `scale`, the largest row scaling of J).
template <class Pivots>
static Eigen::Index leading_above(const Pivots& pivots, double largest, const SolverOptions& o,
                                  double scale = 1.0) {
  return count_leading_above(pivots, std::max(o.rank_tolerance * largest, o.absolute_tolerance * scale));
}

// Q1^T v for the Householder reflectors of a QR: H_j = I - h_j v_j v_j^T,
// v_j = [0; 1; essential_j], j < count.
template <class QR>
static void apply_householder_transpose(const QR& qr, Eigen::Index count, Eigen::VectorXd& v) {
  const auto& m = qr.matrixQR();
  const auto& h = qr.hCoeffs();
  const Eigen::Index rows = m.rows();
  for (Eigen::Index j = 0; j < count; ++j) {
    const auto essential = m.col(j).tail(rows - j - 1);
    auto tail = v.tail(rows - j - 1);
    const double s = h[j] * (v[j] + essential.dot(tail));
    v[j] -= s;
    tail -= s * essential;
  }
}

// Jb = [I  R11^-1 R12] P^T from a column-pivoted QR's R and P: columns p..
// of [I T], T = R11^-1 R12, written to their unpermuted places.
void VirtualArmSolver::form_jb(const Eigen::MatrixXd& qr, const Eigen::VectorXi& perm, Eigen::Index p) const {
  jb_.topRows(p).setZero();
  for (Eigen::Index c = 0; c < p; ++c) jb_(c, perm[c]) = 1.0;
  if (p < cols_) {
    auto t = t_.topLeftCorner(p, cols_ - p);
    t = qr.block(0, p, p, cols_ - p);
    qr.topLeftCorner(p, p).triangularView<Eigen::Upper>().solveInPlace(t);
    for (Eigen::Index c = p; c < cols_; ++c) jb_.col(perm[c]).head(p) = t.col(c - p);
  }
}

// Ja = (J P)(:, 1:p), taken from W^1/2 J, and Jb as form_jb.
void VirtualArmSolver::form_qr_factors() const {
  const Eigen::Index p = rank_;
  const auto& qr = qr_.matrixQR();
  const auto& perm = qr_.colsPermutation().indices();
  for (Eigen::Index c = 0; c < p; ++c) ja_.col(c) = wj_.col(perm[c]).cwiseQuotient(sqrt_w_);
  form_jb(qr, perm, p);
  factors_formed_ = true;
}

Eigen::Block<const Eigen::MatrixXd> VirtualArmSolver::ja() const {
  if (!factors_formed_) form_qr_factors();
  return static_cast<const Eigen::MatrixXd&>(ja_).topLeftCorner(rows_, rank_);
}

Eigen::Block<const Eigen::MatrixXd> VirtualArmSolver::jb() const {
  if (!factors_formed_) form_qr_factors();
  return static_cast<const Eigen::MatrixXd&>(jb_).topLeftCorner(rank_, cols_);
}

// The rank from a column-pivoting QR of J, J P = Q [R11 R12]. At full rank
// min(rows, cols) the weighted QR's factors are exact (nothing is truncated)
// and stay; otherwise the factors come from this QR, whose truncation is small
// in the units of J (the weighted QR's pivot columns may span the wrong
// directions when W is far from uniform): Ja = (J P)(:, 1:p) (then Q := Ja,
// R := I for eq. 11) and Jb = [I  R11^-1 R12] P^T.
void VirtualArmSolver::decide_rank_on_j(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                        Eigen::Index p_weighted) {
  // The QR of J depends on J alone: recomputed only when J differs from the
  // last one's (exactly; a NaN never compares equal).
  if (!qr_j_valid_ || !(J.array() == qr_j_of_.array()).all()) {
    qr_j_.compute(J);
    qr_j_of_ = J;
    qr_j_valid_ = true;
  }
  const Eigen::Index p = leading_above(qr_j_.matrixQR().diagonal(), qr_j_.maxPivot(), options_);
  if (p == p_weighted && p == std::min(rows_, cols_)) return;
  const auto& qr = qr_j_.matrixQR();
  const auto& perm = qr_j_.colsPermutation().indices();
  for (Eigen::Index c = 0; c < p; ++c) ja_.col(c) = J.col(perm[c]);
  form_jb(qr, perm, p);
  q_.leftCols(p) = ja_.leftCols(p);
  r_.topLeftCorner(p, p).setIdentity();
  rank_ = p;
  factors_formed_ = true;
  general_ls_ = true;
}

// J = Ja Jb (eq. 5). For LU and SVD, Ja = Q R with Q (rows x p) well
// conditioned and R (p x p) upper triangular, and eq. (11) is evaluated as
// dXb = R^-1 z, z = argmin |W^1/2 (dX* - Q z)|: the same vector without
// squaring the condition number of R.
Eigen::Index VirtualArmSolver::decompose(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                       const Eigen::Ref<const Eigen::VectorXd>& sqrt_w) {
  Eigen::Index p = 0;
  switch (options_.decomposition) {
    case RankDecomposition::ColumnPivotingQR: {
      // W^1/2 J P = Q1 [R11 R12], so J = Ja Jb with Ja = (J P)(:, 1:p) =
      // W^-1/2 Q1 R11 and Jb = [I  R11^-1 R12] P^T. Q1 is never formed: eq. (11)
      // becomes dXb = R11^-1 Q1^T W^1/2 dX* (see solve_impl). The rank is that
      // of W^1/2 J, which equals rank J for a nonsingular W.
      wj_.noalias() = sqrt_w.asDiagonal() * J;
      qr_.compute(wj_);
      // |R_kk| does not increase with k (column pivoting).
      const auto pivots = qr_.matrixQR().diagonal();
      const double s_max = sqrt_w.maxCoeff(), s_min = sqrt_w.minCoeff();
      p = leading_above(pivots, qr_.maxPivot(), options_, s_max);
      // At full column rank the step needs neither Ja nor Jb (see solve_impl).
      rank_ = p;
      factors_formed_ = false;
      general_ls_ = false;
      // The rank is that of J. With kappa = s_max / s_min, sigma_k(W^1/2 J) /
      // sigma_1(W^1/2 J) lies within a factor kappa of sigma_k(J) / sigma_1(J),
      // and the absolute test within [s_min, s_max]: pivots above the upper
      // bound count for J whatever W, those below the lower bound do not. Only
      // pivots in between (unequal weights and a pivot near a tolerance, or an
      // extreme weight ratio) need J itself.
      if (s_max > s_min) {
        const double kappa = s_max / s_min, rel = options_.rank_tolerance * qr_.maxPivot();
        const double at = options_.absolute_tolerance;
        const Eigen::Index surely = count_leading_above(pivots, std::max(rel * kappa, at * s_max));
        const Eigen::Index maybe = count_leading_above(pivots, std::max(rel / kappa, at * s_min));
        if (surely != maybe) decide_rank_on_j(J, p);
      }
      if (!general_ls_ && p < cols_) form_qr_factors();
      p = rank_;
      break;
    }
    case RankDecomposition::FullPivotingLU: {
      // P J Q = L U: Ja = P^T L(:, 1:p), Jb = U(1:p, :) Q^T.
      lu_.compute(J);
      p = leading_above(lu_.matrixLU().diagonal(), lu_.maxPivot(), options_);
      const auto& lu = lu_.matrixLU();
      auto lp = wq_.leftCols(p);
      lp = lu.leftCols(p).triangularView<Eigen::UnitLower>();
      q_.leftCols(p) = lu_.permutationP().transpose() * lp;
      r_.topLeftCorner(p, p).setIdentity();
      auto up = t_.topRows(p);
      up = lu.topRows(p).triangularView<Eigen::Upper>();
      jb_.topRows(p) = up * lu_.permutationQ().transpose();
      ja_.leftCols(p) = q_.leftCols(p);
      general_ls_ = true;
      break;
    }
    case RankDecomposition::Svd: {
      // J = U S V^T: Ja = U_p S_p, Jb = V_p^T.
      svd_.compute(J);
      p = leading_above(svd_.singularValues(), svd_.singularValues()[0], options_);
      q_.leftCols(p) = svd_.matrixU().leftCols(p);
      r_.topLeftCorner(p, p) = svd_.singularValues().head(p).asDiagonal();
      jb_.topRows(p) = svd_.matrixV().leftCols(p).transpose();
      ja_.leftCols(p) = q_.leftCols(p) * svd_.singularValues().head(p).asDiagonal();
      general_ls_ = true;
      break;
    }
  }
  rank_ = p;
  return p;
}

IkResult VirtualArmSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                 const Eigen::Ref<const Eigen::VectorXd>& u,
                                 Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  assert(u.size() == cols_);
  return clamp(solve_impl(J, weights, dx_desired, u.data(), dq, dx), dq, dx);
}

IkResult VirtualArmSolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                 Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  return clamp(solve_impl(J, weights, dx_desired, nullptr, dq, dx), dq, dx);
}

IkResult VirtualArmSolver::resolve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                   const Eigen::Ref<const Eigen::VectorXd>& weights,
                                   const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                   Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  return clamp(apply(J, weights, dx_desired, nullptr, dq, dx), dq, dx);
}

double limit_step_norm(double max_norm, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  const double n = dq.norm();
  if (!(n > max_norm)) return 1.0;
  const double scale = max_norm / n;
  dq *= scale;
  dx *= scale;
  return scale;
}

IkResult VirtualArmSolver::clamp(IkResult result, Eigen::Ref<Eigen::VectorXd> dq,
                                 Eigen::Ref<Eigen::VectorXd> dx) const {
  result.step_scale = limit_step_norm(options_.max_step_norm, dq, dx);
  result.clamped = result.step_scale != 1.0;
  return result;
}

IkResult VirtualArmSolver::solve_impl(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                      const Eigen::Ref<const Eigen::VectorXd>& weights,
                                      const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                      const double* u, Eigen::Ref<Eigen::VectorXd> dq,
                                      Eigen::Ref<Eigen::VectorXd> dx) {
  assert(J.rows() == rows_ && J.cols() == cols_);
  assert(weights.size() == rows_ && dx_desired.size() == rows_);
  assert(dq.size() == cols_ && dx.size() == rows_);
  sqrt_w_ = weights.cwiseSqrt();
  // Weights below max W / kMaxWeightRatio count as that (no change below the cap).
  sqrt_w_ = sqrt_w_.cwiseMax(sqrt_w_.maxCoeff() / std::sqrt(kMaxWeightRatio));
  decompose(J, sqrt_w_);
  return apply(J, weights, dx_desired, u, dq, dx);
}

IkResult VirtualArmSolver::apply(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired, const double* u,
                                 Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  assert(dx_desired.size() == rows_ && dq.size() == cols_ && dx.size() == rows_);
  const Eigen::Index p = rank_;
  const IkResult result{classify(p, rows_, cols_), p};
  if (p == 0) {
    if (u)
      dq = Eigen::Map<const Eigen::VectorXd>(u, cols_);
    else
      dq.setZero();
    dx.setZero();
    return result;
  }
  const auto R = r_.topLeftCorner(p, p);
  const auto Jb = jb_.topRows(p);
  auto dxb = dxb_.head(p);
  auto y = y_.head(p);

  // Eq. (11): dXb = (Ja^T W Ja)^-1 Ja^T W dX*, the minimiser of |W^1/2 (dX* - Ja dXb)|.
  Eigen::VectorXd& v = wdx_;
  v = sqrt_w_.cwiseProduct(dx_desired);
  if (!general_ls_) {
    // With W^1/2 Ja = Q1 R11: dXb = R11^-1 Q1^T W^1/2 dX*.
    apply_householder_transpose(qr_, p, v);
    dxb = v.head(p);
    qr_.matrixQR().topLeftCorner(p, p).triangularView<Eigen::Upper>().solveInPlace(dxb);
  } else if (options_.decomposition != RankDecomposition::ColumnPivotingQR &&
             weights.maxCoeff() <= kNormalEquationsMaxRatio * weights.minCoeff()) {
    // Moderate weights and Q well conditioned (LU, SVD): the normal equations
    // (Q^T W Q) z = Q^T W dX*, accurate to ~1e-16 x the weight ratio, and cheaper.
    const auto Q = q_.leftCols(p);
    auto wq = wq_.leftCols(p);
    wq.noalias() = weights.asDiagonal() * Q;
    Eigen::Ref<Eigen::MatrixXd> a = a_.topLeftCorner(p, p);
    // Coefficient-based products: GEMM's blocking would allocate for large arms.
    a.noalias() = Q.transpose().lazyProduct(wq);
    dxb.noalias() = wq.transpose() * dx_desired;
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt_a(a);
    llt_a.solveInPlace(dxb);
    R.triangularView<Eigen::Upper>().solveInPlace(dxb);
  } else {
    // z = argmin |W^1/2 (dX* - Q z)| by a column-pivoting QR of [W^1/2 Q, 0]
    // (the zero columns keep the buffer's size and come last), then dXb = R^-1 z.
    // Q has full column rank p, so W^1/2 Q has too; a pivot that is exactly
    // zero (underflow) gets z = 0.
    const Eigen::Index k = wq_.cols();
    wq_.leftCols(p).noalias() = sqrt_w_.asDiagonal() * q_.leftCols(p);
    wq_.rightCols(k - p).setZero();
    ls_.compute(wq_);
    const Eigen::Index pl = std::min(p, count_leading_above(ls_.matrixQR().diagonal(), 0.0));
    apply_householder_transpose(ls_, pl, v);
    auto zl = y_.head(pl);
    zl = v.head(pl);
    ls_.matrixQR().topLeftCorner(pl, pl).triangularView<Eigen::Upper>().solveInPlace(zl);
    const auto& perm = ls_.colsPermutation().indices();
    dxb.setZero();
    for (Eigen::Index c = 0; c < pl; ++c) dxb[perm[c]] = zl[c];
    R.triangularView<Eigen::Upper>().solveInPlace(dxb);
  }

  if (p == cols_ && !general_ls_) {
    // Full column rank (eq. 16): Jb = P^T is a permutation, Jb^+ = P, and the
    // null-space term vanishes; eq. (14) is then dX = Ja dXb = J dtheta.
    const auto& perm = qr_.colsPermutation().indices();
    for (Eigen::Index c = 0; c < p; ++c) dq[perm[c]] = dxb[c];
    dx.noalias() = J * dq;
    return result;
  }

  // Eq. (14): dX = Ja dXb.
  dx.noalias() = ja_.leftCols(p) * dxb;

  // Eq. (12)-(13): dtheta = Jb^T (Jb Jb^T)^-1 dXb + (I - Jb^+ Jb) u.
  Eigen::Ref<Eigen::MatrixXd> b = b_.topLeftCorner(p, p);
  b.noalias() = Jb.lazyProduct(Jb.transpose());
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt_b(b);
  y = dxb;
  if (u) {
    const Eigen::Map<const Eigen::VectorXd> uv(u, cols_);
    y.noalias() -= Jb * uv;  // (Jb Jb^T)^-1 (dXb - Jb u), then dtheta = u + Jb^T (...)
    llt_b.solveInPlace(y);
    dq = uv;
    dq.noalias() += Jb.transpose() * y;
  } else {
    llt_b.solveInPlace(y);
    dq.noalias() = Jb.transpose() * y;
  }
  return result;
}

}  // namespace varm
