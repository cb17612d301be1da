#pragma once
// Inverse kinematics of the virtual arms through a maximum-rank decomposition
// (eq. 5-16): one method for the redundant, over-constrained and singular
// cases of Fig. 3.

#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/QR>
#include <Eigen/SVD>

namespace varm {

/// What rank p = rank J says about eq. (2), with rows = l n and cols = m.
enum class IkCase {
  Redundant,        ///< p = rows < cols: J of full row rank (Fig. 3a, eq. 15)
  OverConstrained,  ///< p = cols < rows: J of full column rank (Fig. 3b, eq. 16)
  Exact,            ///< p = rows = cols: J square and invertible
  Singular,         ///< p < min(rows, cols) (Fig. 3c)
};
std::string to_string(IkCase c);
IkCase classify(Eigen::Index rank, Eigen::Index rows, Eigen::Index cols);

/// How J = Ja Jb (eq. 5) is computed. The step does not depend on the choice.
enum class RankDecomposition {
  /// Column-pivoting Householder QR of W^1/2 J, W^1/2 J P = Q [R11 R12]:
  /// Ja = the p pivot columns of J, Jb = [I  R11^-1 R12] P^T. Fast and
  /// well conditioned (no normal equations); the default. The rank is decided
  /// on W^1/2 J, which has the rank of J.
  ColumnPivotingQR,
  /// Full-pivoting LU, P J Q = L U: Ja = P^T L(:, 1:p), Jb = U(1:p, :) Q^T.
  FullPivotingLU,
  /// SVD, J = U S V^T: Ja = U_p S_p, Jb = V_p^T. Most robust, slowest.
  Svd,
};

struct SolverOptions {
  RankDecomposition decomposition = RankDecomposition::ColumnPivotingQR;
  /// Rank tolerance, relative: a pivot (QR, LU) or singular value (SVD) counts
  /// toward the rank p when it is larger than rank_tolerance times the largest
  /// one. 1e-9 keeps rounding noise (~1e-16 relative) out of the rank while a
  /// configuration within ~1e-9 rad-equivalent of a singularity is treated as
  /// singular.
  double rank_tolerance = 1e-9;
  /// Rank tolerance, absolute, in the units of J (m/rad for positions): a pivot
  /// or singular value counts only when it is also above this (times
  /// sqrt(max W) for QR, which works on W^1/2 J, so that scaling W does not
  /// change the step). It keeps a Jacobian that is small as a whole (a tiny
  /// arm, every point near the base) from counting as full rank, which the
  /// relative tolerance alone cannot. 0 turns it off.
  double absolute_tolerance = 1e-9;
  /// Upper bound on |dtheta| (Euclidean norm): a larger step of eq. (11)-(14)
  /// is scaled down, dtheta and dX alike (dX = J dtheta still holds), and the
  /// result says so. Infinite (the default) leaves the step of the paper as is.
  double max_step_norm = std::numeric_limits<double>::infinity();
};

struct IkResult {
  IkCase ik_case = IkCase::Singular;
  Eigen::Index rank = 0;     ///< p
  bool clamped = false;      ///< the step was scaled down to max_step_norm
  double step_scale = 1.0;   ///< the factor it was scaled by (1 when not clamped)
};

/// Solver object holding every buffer of the step, sized once for J of
/// rows x cols. solve() allocates nothing on the heap (ColumnPivotingQR and
/// FullPivotingLU; the SVD path may allocate inside Eigen).
class VirtualArmSolver {
 public:
  VirtualArmSolver(Eigen::Index rows, Eigen::Index cols, const SolverOptions& options = {});

  /// One step of eq. (11), (12)/(13) and (14):
  ///   dXb = (Ja^T W Ja)^-1 Ja^T W dX*                         (11)
  ///   dtheta = Jb^+ dXb + (I - Jb^+ Jb) u,  Jb^+ = Jb^T (Jb Jb^T)^-1   (12)
  ///   dX = Ja dXb                                             (14)
  /// `weights` is the diagonal of W (eq. 10), all > 0; `dx_desired` is dX_v*
  /// (rows); `u` the null-space vector (cols); `dq` (cols) and `dx` (rows)
  /// receive dtheta and dX. Sizes are asserted; values are not checked here.
  IkResult solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                 const Eigen::Ref<const Eigen::VectorXd>& u, Eigen::Ref<Eigen::VectorXd> dq,
                 Eigen::Ref<Eigen::VectorXd> dx);
  /// The same with u = 0 (eq. 13): the minimum-norm step.
  IkResult solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                 const Eigen::Ref<const Eigen::VectorXd>& weights,
                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                 Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  const SolverOptions& options() const { return options_; }

  /// The factors of the last solve: Ja (rows x p) and Jb (p x cols), J = Ja Jb.
  /// (At full column rank the QR path does not need them for the step; they
  /// are then formed on the first call.)
  Eigen::Block<const Eigen::MatrixXd> ja() const;
  Eigen::Block<const Eigen::MatrixXd> jb() const;

 private:
  void form_qr_factors() const;
  IkResult clamp(IkResult result, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) const;
  Eigen::Index decompose(const Eigen::Ref<const Eigen::MatrixXd>& J,
                         const Eigen::Ref<const Eigen::VectorXd>& sqrt_w);
  IkResult solve_impl(const Eigen::Ref<const Eigen::MatrixXd>& J,
                      const Eigen::Ref<const Eigen::VectorXd>& weights,
                      const Eigen::Ref<const Eigen::VectorXd>& dx_desired, const double* u,
                      Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);

  Eigen::Index rows_, cols_, rank_ = 0;
  SolverOptions options_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  // Ja = Q R (Q rows x p, R p x p upper triangular), Jb; W Q; Q^T W Q; Jb Jb^T.
  Eigen::MatrixXd q_, r_, wq_, a_, b_;
  mutable Eigen::MatrixXd t_;  // R11^-1 R12
  mutable Eigen::MatrixXd ja_, jb_;
  mutable bool factors_formed_ = true;
  Eigen::MatrixXd wj_;                   // W^1/2 J (QR path)
  Eigen::VectorXd dxb_, y_, sqrt_w_, wdx_;  // dXb, (Jb Jb^T)^-1 dXb, W^1/2, Q^T W^1/2 dX*
};

}  // namespace varm
