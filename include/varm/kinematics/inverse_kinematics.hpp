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

#include "varm/fields.hpp"

namespace varm {

/// What rank p = rank J says about eq. (2), with rows = l n and cols = m.
enum class IkCase {
  Redundant,        ///< p = rows < cols: J of full row rank (Fig. 3a, eq. 15)
  OverConstrained,  ///< p = cols < rows: J of full column rank (Fig. 3b, eq. 16)
  Exact,            ///< p = rows = cols: J square and invertible
  Singular,         ///< p < min(rows, cols) (Fig. 3c)
};
std::string to_string(IkCase c);  ///< "redundant", "over-constrained", "exact", "singular"
/// The case of rank p, 0 <= p <= min(rows, cols).
IkCase classify(Eigen::Index rank, Eigen::Index rows, Eigen::Index cols);

/// How J = Ja Jb (eq. 5) is computed. The step does not depend on the choice.
enum class RankDecomposition {
  /// Column-pivoting Householder QR of W^1/2 J, W^1/2 J P = Q [R11 R12]:
  /// Ja = the p pivot columns of J, Jb = [I  R11^-1 R12] P^T. Fast and
  /// well conditioned (no normal equations); the default. The rank is that of
  /// J: W^1/2 J decides it whenever its pivots leave no doubt for every J that
  /// W could have come from; otherwise (unequal weights near a tolerance, e.g.
  /// an extreme weight ratio) a column-pivoting QR of J itself decides.
  ColumnPivotingQR,
  /// Full-pivoting LU, P J Q = L U: Ja = P^T L(:, 1:p), Jb = U(1:p, :) Q^T.
  FullPivotingLU,
  /// SVD, J = U S V^T: Ja = U_p S_p, Jb = V_p^T. Most robust, slowest.
  Svd,
};

/// The largest ratio max W / min W the solver works with: a smaller weight is
/// raised to max W / kMaxWeightRatio. Beyond it the lighter rows of W^1/2 J
/// would fall below the rounding of the heavier ones in double precision, and
/// no rank decision or step could see them. Ordinary weights, and the
/// planner's (eq. 20-21 with Step 5's k_i^5 = 1e10, about 1e15), stay below it.
inline constexpr double kMaxWeightRatio = 1e20;

/// How joint limits are held in a step (PrioritySolver, the planners, goal
/// configurations): Hard, by saturation in the null space with task scaling;
/// Hold, by an active set without scaling (the joint farthest past its bound
/// is held at it and the whole hierarchy is solved again with the others:
/// a task bends instead of shrinking, what an iterative IK wants); Clamp, by
/// clipping each joint of the finished step to its bounds; Off, not at all.
enum class LimitMode { Hard, Hold, Clamp, Off };
std::string to_string(LimitMode mode);  ///< "hard", "hold", "clamp", "off"

/// The names of the enums in files and outputs (`solver:`).
inline constexpr EnumName<RankDecomposition> kRankDecompositionNames[] = {
    {RankDecomposition::ColumnPivotingQR, "qr"}, {RankDecomposition::FullPivotingLU, "lu"}, {RankDecomposition::Svd, "svd"}};
inline constexpr EnumName<LimitMode> kLimitModeNames[] = {
    {LimitMode::Hard, "hard"}, {LimitMode::Hold, "hold"}, {LimitMode::Clamp, "clamp"}, {LimitMode::Off, "off"}};

/// Not validated here: validate(SolverOptions) below checks the ranges (the
/// file readers call it); the solvers only assert them.
struct SolverOptions {
  RankDecomposition decomposition = RankDecomposition::ColumnPivotingQR;
  /// Rank tolerance, relative: a pivot (QR, LU) or singular value (SVD) of J
  /// counts toward the rank p when it is larger than rank_tolerance times the
  /// largest one. The weights W do not change the rank. 1e-9 keeps rounding noise (~1e-16 relative) out of the rank while a
  /// configuration within ~1e-9 rad-equivalent of a singularity is treated as
  /// singular.
  double rank_tolerance = 1e-9;
  /// Rank tolerance, absolute, in the units of J (m/rad for positions): a pivot
  /// or singular value counts only when it is also above this (on W^1/2 J, QR:
  /// times sqrt(max W), so that scaling W does not change the step). It keeps a Jacobian that is small as a whole (a tiny
  /// arm, every point near the base) from counting as full rank, which the
  /// relative tolerance alone cannot. 0 turns it off.
  double absolute_tolerance = 1e-9;
  /// Upper bound on |dtheta| (Euclidean norm): a larger step of eq. (11)-(14)
  /// is scaled down, dtheta and dX alike (dX = J dtheta still holds), and the
  /// result says so. Infinite (the default) leaves the step of the paper as is.
  double max_step_norm = std::numeric_limits<double>::infinity();
  /// Joint limits in PrioritySolver (VirtualArmSolver, one unbounded level, ignores it).
  LimitMode limits = LimitMode::Hard;

  /// The fields by their names in `solver:` (varm/fields.hpp).
  template <class Visitor>
  void visit_fields(Visitor& v) {
    v("decomposition", decomposition, kRankDecompositionNames);
    v("rank_tolerance", rank_tolerance);
    v("absolute_tolerance", absolute_tolerance);
    v("max_step_norm", max_step_norm);
    v("limits", limits, kLimitModeNames);
  }
};

/// Throws InputError naming "<section>.<name>" for a value out of range:
/// rank_tolerance in (0, 1), absolute_tolerance finite >= 0, max_step_norm > 0
/// (infinity: no bound).
void validate(const SolverOptions& options, const char* section = "solver");

struct IkResult {
  IkCase ik_case = IkCase::Singular;
  Eigen::Index rank = 0;     ///< p
  bool clamped = false;      ///< the step was scaled down to max_step_norm
  double step_scale = 1.0;   ///< the factor it was scaled by (1 when not clamped)
};

/// SolverOptions::max_step_norm on a finished step: dq, and dx with it, scaled
/// down so that |dq| = max_norm (> 0; infinite: never) when it is longer.
/// Returns the factor in (0, 1] (1 when not scaled).
double limit_step_norm(double max_norm, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);

/// Solver object holding every buffer of the step, sized once for J of
/// rows x cols. solve() allocates nothing on the heap (ColumnPivotingQR and
/// FullPivotingLU; the SVD path may allocate inside Eigen). Throws nothing:
/// sizes and options are preconditions (asserted), values are not checked.
class VirtualArmSolver {
 public:
  /// rows, cols > 0; options as SolverOptions says (asserted).
  VirtualArmSolver(Eigen::Index rows, Eigen::Index cols, const SolverOptions& options = {});

  /// One step of eq. (11), (12)/(13) and (14):
  ///   dXb = (Ja^T W Ja)^-1 Ja^T W dX*                         (11)
  ///   dtheta = Jb^+ dXb + (I - Jb^+ Jb) u,  Jb^+ = Jb^T (Jb Jb^T)^-1   (12)
  ///   dX = Ja dXb                                             (14)
  /// `weights` is the diagonal of W (eq. 10), all > 0; `dx_desired` is dX_v*
  /// (rows); `u` the null-space vector (cols); `dq` (cols) and `dx` (rows)
  /// receive dtheta (rad or m per joint) and dX. Sizes are asserted; values
  /// are not checked here (non-finite input gives a non-finite step).
  /// Weights below max W / kMaxWeightRatio count as that. Eq. (11) is a
  /// weighted least-squares problem solved by Householder QR of W^1/2 Ja (or,
  /// for LU and SVD beyond a weight ratio of 1e8, of W^1/2 Q, Ja = Q R; below
  /// it by the normal equations of the well-conditioned Q), so that extreme
  /// weight ratios keep the step accurate.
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

  /// The step for another dX* with the J and weights of the last solve, whose
  /// decomposition it reuses (u = 0). The step is linear in dX*. Precondition:
  /// a solve() before, and J and weights unchanged since.
  IkResult resolve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                   const Eigen::Ref<const Eigen::VectorXd>& weights,
                   const Eigen::Ref<const Eigen::VectorXd>& dx_desired, Eigen::Ref<Eigen::VectorXd> dq,
                   Eigen::Ref<Eigen::VectorXd> dx);

  Eigen::Index rows() const { return rows_; }
  Eigen::Index cols() const { return cols_; }
  const SolverOptions& options() const { return options_; }

  /// The factors of the last solve (call one first): Ja (rows x p) and Jb
  /// (p x cols), J = Ja Jb; views valid until the next solve.
  /// (At full column rank the QR path does not need them for the step; they
  /// are then formed on the first call.)
  Eigen::Block<const Eigen::MatrixXd> ja() const;
  Eigen::Block<const Eigen::MatrixXd> jb() const;

 private:
  void form_qr_factors() const;
  void form_jb(const Eigen::MatrixXd& qr, const Eigen::VectorXi& perm, Eigen::Index p) const;
  void decide_rank_on_j(const Eigen::Ref<const Eigen::MatrixXd>& J, Eigen::Index p_weighted);
  IkResult clamp(IkResult result, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) const;
  Eigen::Index decompose(const Eigen::Ref<const Eigen::MatrixXd>& J,
                         const Eigen::Ref<const Eigen::VectorXd>& sqrt_w);
  IkResult apply(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& weights,
                 const Eigen::Ref<const Eigen::VectorXd>& dx_desired, const double* u,
                 Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);
  IkResult solve_impl(const Eigen::Ref<const Eigen::MatrixXd>& J,
                      const Eigen::Ref<const Eigen::VectorXd>& weights,
                      const Eigen::Ref<const Eigen::VectorXd>& dx_desired, const double* u,
                      Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);

  Eigen::Index rows_, cols_, rank_ = 0;
  SolverOptions options_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr_j_;  // QR of J when W^1/2 J leaves the rank in doubt
  // The J that qr_j_ holds the QR of: a solve with the same J (Step 5's
  // re-weightings change W only) reuses it, bit for bit the same QR.
  Eigen::MatrixXd qr_j_of_;
  bool qr_j_valid_ = false;
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> ls_;    // QR of [W^1/2 Q, 0] for eq. (11)
  bool general_ls_ = false;  // eq. (11) through Q, R and ls_ (LU, SVD, QR with the rank from J)
  Eigen::FullPivLU<Eigen::MatrixXd> lu_;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  // Ja = Q R (Q rows x p, R p x p upper triangular), Jb; W Q or [W^1/2 Q, 0];
  // Q^T W Q; Jb Jb^T.
  Eigen::MatrixXd q_, r_, wq_, a_, b_;
  mutable Eigen::MatrixXd t_;  // R11^-1 R12
  mutable Eigen::MatrixXd ja_, jb_;
  mutable bool factors_formed_ = true;
  Eigen::MatrixXd wj_;                   // W^1/2 J (QR path)
  Eigen::VectorXd dxb_, y_, sqrt_w_, wdx_;  // dXb, (Jb Jb^T)^-1 dXb, W^1/2, Q^T W^1/2 dX*
};

}  // namespace varm
