#pragma once
// Strict priority levels and hard joint limits on the virtual-arm step:
// each level is the paper's weighted maximum-rank step (eq. 11-14) on its own
// rows, taken in the null space of the levels above it; joint bounds are held
// by saturation in the null space (Flacco, De Luca and Khatib, 2012), with a
// task scaling factor where a level cannot be met within them.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/model/chain.hpp"

namespace varm {

/// Bounds on one step dtheta, lower <= dtheta <= upper (m each; +-inf where a
/// joint has none). lower <= 0 <= upper always: standing still is allowed.
struct StepBounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
  bool any() const;  ///< some bound is finite
};

/// The step bounds at q (m entries, asserted): position limits as
/// (q_min - q, q_max - q), and, when dt (s) is finite and positive, velocity
/// limits as |dtheta| <= v_max dt. A joint
/// already beyond a limit may stay where it is but not go farther. Allocates
/// nothing when `out` is sized m.
void step_bounds(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, double dt,
                 StepBounds& out);

/// The outcome of one level.
struct LevelResult {
  int level = 1;              ///< the level's number as given (1 = highest priority)
  Eigen::Index rows = 0;      ///< rows of J in the level (m for the null-space vector's level)
  IkCase ik_case = IkCase::Singular;  ///< of the level's projected Jacobian J_k P_{k-1}
  Eigen::Index rank = 0;      ///< its rank, decided as in VirtualArmSolver
  /// Task scaling factor: the level's dX* was scaled by it to stay within the
  /// bounds (1: met as asked; 0: the level was given up to keep the bounds).
  double scale = 1.0;
  bool null_space_vector = false;  ///< this level is u's
};

struct PriorityResult {
  IkCase ik_case = IkCase::Singular;  ///< level 1's
  Eigen::Index rank = 0;              ///< level 1's
  int saturated = 0;                  ///< joints held at a bound (see PrioritySolver::saturated())
  double scale = 1.0;                 ///< the smallest level scale
  bool clamped = false;               ///< the step was scaled down to max_step_norm
  double step_scale = 1.0;            ///< the factor it was scaled by (1 when not clamped)
};

/// One step over levels. rows with the same level form one weighted step;
/// u (optional) is the task dtheta = u at `u_level` (by default below every
/// level, the paper's null-space term of eq. 12). With one level, u below it
/// and no bound reached, the step is VirtualArmSolver's, bit for bit.
/// solve() allocates nothing on the heap (QR and LU decompositions). Throws
/// nothing: sizes, levels and options are preconditions (asserted).
class PrioritySolver {
 public:
  /// cols > 0; `row_levels` (not empty) has one entry >= 1 per row of J;
  /// u_level >= 0; options as SolverOptions says. `u_level` 0 puts u below
  /// every level; a level k >= 1 puts it right after level k's rows. Levels
  /// need not be contiguous. options.limits says how bounds are held: Hard
  /// (saturation per level, task scaling), Hold (an active set over the whole
  /// hierarchy: the free joint farthest past its bound is held at it, its
  /// column of J zeroed and its move taken from dX*, and the hierarchy solved
  /// again, at most m + 1 times; no scaling), Clamp (the finished step, norm
  /// bound included, is clipped per joint), Off.
  PrioritySolver(Eigen::Index cols, std::vector<int> row_levels, const SolverOptions& options = {},
                 int u_level = 0);
  ~PrioritySolver();
  PrioritySolver(PrioritySolver&&) noexcept;
  PrioritySolver& operator=(PrioritySolver&&) noexcept;

  /// J (rows x cols), weights and dx_desired (rows) as VirtualArmSolver::solve;
  /// u (cols) or empty; bounds (cols each, lower <= 0 <= upper) or nullptr.
  /// dq receives dtheta, dx = J dtheta. Sizes asserted, values not checked.
  PriorityResult solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                       const Eigen::Ref<const Eigen::VectorXd>& weights,
                       const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                       const Eigen::Ref<const Eigen::VectorXd>& u, const StepBounds* bounds,
                       Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);

  Eigen::Index rows() const { return static_cast<Eigen::Index>(row_levels_.size()); }
  Eigen::Index cols() const { return cols_; }
  const SolverOptions& options() const { return options_; }
  int num_levels() const { return static_cast<int>(levels_.size()); }
  /// Per level, highest priority first, as of the last solve.
  const std::vector<LevelResult>& levels() const { return levels_; }
  /// Per joint: -1 held at its lower bound, +1 at its upper, 0 free (last solve).
  const Eigen::VectorXi& saturated() const { return saturated_; }

 private:
  struct Impl;
  // The hierarchy; the norm bound only when `bound_norm_here` (Hold bounds the whole step once).
  PriorityResult solve_impl(const Eigen::Ref<const Eigen::MatrixXd>& J,
                            const Eigen::Ref<const Eigen::VectorXd>& weights,
                            const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                            const Eigen::Ref<const Eigen::VectorXd>& u, const StepBounds* bounds,
                            Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx, bool bound_norm_here);
  PriorityResult hold(const Eigen::Ref<const Eigen::MatrixXd>& J, const Eigen::Ref<const Eigen::VectorXd>& weights,
                      const Eigen::Ref<const Eigen::VectorXd>& dx_desired, const Eigen::Ref<const Eigen::VectorXd>& u,
                      const StepBounds& bounds, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx);
  Eigen::Index cols_;
  std::vector<int> row_levels_;
  SolverOptions options_;
  std::vector<LevelResult> levels_;
  Eigen::VectorXi saturated_;
  std::unique_ptr<Impl> impl_;  // the buffers of every level
};

}  // namespace varm
