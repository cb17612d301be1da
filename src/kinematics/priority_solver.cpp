#include "varm/kinematics/priority_solver.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <optional>

#include <Eigen/Cholesky>
#include <Eigen/Householder>
#include <Eigen/QR>

namespace varm {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Rounding slack of a bound check: the step is within its bounds to this.
double slack(double bound) { return 1e-12 * std::max(1.0, std::abs(bound)); }
}  // namespace

bool StepBounds::any() const {
  return (lower.array() > -kInf).any() || (upper.array() < kInf).any();
}

void step_bounds(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, double dt,
                 StepBounds& out) {
  const int m = chain.dof();
  assert(q.size() == m);
  out.lower.resize(m);
  out.upper.resize(m);
  const bool velocity = dt > 0 && dt < kInf;
  for (int k = 0; k < m; ++k) {
    double lo = -kInf, hi = kInf;
    if (const auto& lim = chain.link(k).limits) {
      lo = std::min(lim->lower - q[k], 0.0);
      hi = std::max(lim->upper - q[k], 0.0);
      if (velocity && lim->velocity < kInf) {
        lo = std::min(std::max(lo, -lim->velocity * dt), 0.0);
        hi = std::max(std::min(hi, lim->velocity * dt), 0.0);
      }
    }
    out.lower[k] = lo;
    out.upper[k] = hi;
  }
}

// One entry of the hierarchy: a level's rows, or the null-space vector u.
struct PrioritySolver::Impl {
  struct Entry {
    int level = 1;
    bool is_u = false;
    std::vector<Eigen::Index> rows;  // rows of J (points' levels)
    VirtualArmSolver solver;         // on A = J_k Pbar (rows_k x m); unused for u
    Eigen::MatrixXd jk, a;           // J_k, J_k Pbar
    Eigen::VectorXd w, dxk, rhs, tdx;
    Entry(int lvl, bool u, std::vector<Eigen::Index> r, Eigen::Index m, const SolverOptions& o)
        : level(lvl), is_u(u), rows(std::move(r)),
          solver(std::max<Eigen::Index>(1, static_cast<Eigen::Index>(rows.size())), m, o) {
      const auto n = static_cast<Eigen::Index>(rows.size());
      jk.resize(n, m);
      a.resize(n, m);
      w.resize(n);
      dxk.resize(n);
      rhs.resize(n);
      tdx.resize(n);
    }
  };
  std::vector<Entry> entries;
  bool single = false;  // one level of points and u below it: VirtualArmSolver's step first
  // The projectors' buffers (m x m) and the hold's, sized at construction
  // (a first saturating solve or hold would size them otherwise: a control
  // or planner step must not allocate).
  std::optional<VirtualArmSolver> sat;  // on M = the saturated rows of P
  SolverOptions inner;
  Eigen::MatrixXd p, pbar, mrows, proj, y;
  Eigen::MatrixXd b;  // p x p
  Eigen::VectorXd dq_prev, x, base, d1, av, cand, c, cfull, tm, ones;
  Eigen::VectorXi sat_now, sat_best, sat_any;
  // Hold: J with the held joints' columns zeroed, dX* less their moves, u without them.
  Eigen::MatrixXd held;
  Eigen::VectorXd dx_held, dq_held, u_held;
  Eigen::VectorXi held_set;
  void ensure_hold(Eigen::Index rows, Eigen::Index m) {
    if (held.rows() == rows && held.cols() == m) return;
    held.resize(rows, m);
    dx_held.resize(rows);
    dq_held.resize(m);
    u_held.resize(m);
    held_set.resize(m);
  }
  bool p_identity = true;
  void ensure_projectors(Eigen::Index m);

  // Two levels on a short chain: the second is solved on J_2 Z, with Z an
  // orthonormal basis of the first's null space (P_1 = Z Z^T), where J_2 Z
  // has full column rank: the same step as on J_2 P_1 (both are the
  // least-squares solution within range P_1, unique there), from a smaller
  // decomposition without Jb. P_1 is formed only when that path does not do.
  // The path is taken only when level 1 has full row rank, so Z always has
  // r = m - rows_1 columns.
  static constexpr Eigen::Index kBasisMaxCols = 32;
  std::optional<VirtualArmSolver> basis;  // on J_2 Z (rows_2 x r); present when the path applies
  Eigen::Index basis_cols = 0;            // r
  bool p_lazy = false;                    // P_1 = Z Z^T, not formed yet
  Eigen::HouseholderQR<Eigen::MatrixXd> null_qr;  // of J_1^T, m x rows_1
  Eigen::MatrixXd z, az;                  // m x m (Q; Z = its last r columns), rows_2 x r
  Eigen::VectorXd zwork, zy;              // zy: level 2's step in Z's coordinates (r)
  // P_1 = Z Z^T, when the basis path needs the projector after all.
  void materialize_p() {
    if (!p_lazy) return;
    const auto zr = z.rightCols(basis_cols);
    p.noalias() = zr.lazyProduct(zr.transpose());
    p_lazy = false;
  }

  Impl(Eigen::Index m, const SolverOptions& o) : inner(o) {
    for (Eigen::VectorXd* v : {&dq_prev, &x, &base, &d1, &av, &cand, &c, &cfull, &tm}) v->resize(m);
    ones = Eigen::VectorXd::Ones(m);
    sat_now.resize(m);
    sat_best.resize(m);
    sat_any.resize(m);
  }
};

void PrioritySolver::Impl::ensure_projectors(Eigen::Index m) {
  if (sat) return;
  sat.emplace(m, m, inner);
  for (Eigen::MatrixXd* a : {&p, &pbar, &mrows, &proj, &y, &b}) a->resize(m, m);
}

PrioritySolver::~PrioritySolver() = default;
PrioritySolver::PrioritySolver(PrioritySolver&&) noexcept = default;
PrioritySolver& PrioritySolver::operator=(PrioritySolver&&) noexcept = default;

PrioritySolver::PrioritySolver(Eigen::Index cols, std::vector<int> row_levels, const SolverOptions& options,
                               int u_level)
    : cols_(cols), row_levels_(std::move(row_levels)), options_(options) {
  assert(cols > 0 && !row_levels_.empty() && u_level >= 0);
  SolverOptions inner = options_;
  inner.max_step_norm = kInf;  // the norm bound applies to the whole step, at the end
  impl_ = std::make_unique<Impl>(cols, inner);
  std::vector<int> distinct = row_levels_;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  assert(distinct.front() >= 1);
  bool u_placed = false;
  auto place_u = [&] {
    impl_->entries.emplace_back(u_level, true, std::vector<Eigen::Index>{}, cols, inner);
    u_placed = true;
  };
  for (int level : distinct) {
    if (!u_placed && u_level > 0 && u_level < level) place_u();
    std::vector<Eigen::Index> rows;
    for (size_t r = 0; r < row_levels_.size(); ++r)
      if (row_levels_[r] == level) rows.push_back(static_cast<Eigen::Index>(r));
    impl_->entries.emplace_back(level, false, std::move(rows), cols, inner);
    if (!u_placed && u_level == level) place_u();
  }
  if (!u_placed) place_u();
  impl_->single = distinct.size() == 1 && impl_->entries.back().is_u;
  impl_->ensure_projectors(cols);
  impl_->ensure_hold(rows(), cols);
  // Two levels of points (u, if any, below both) on a short chain: level 2 may be solved on J_2 Z.
  Impl& s = *impl_;
  const size_t count = s.entries.size();
  const auto rows_1 = static_cast<Eigen::Index>(s.entries[0].rows.size());
  if (cols <= Impl::kBasisMaxCols && rows_1 < cols && count >= 2 && !s.entries[0].is_u && !s.entries[1].is_u &&
      (count == 2 || (count == 3 && s.entries[2].is_u))) {
    const auto nk = static_cast<Eigen::Index>(s.entries[1].rows.size());
    s.basis_cols = cols - rows_1;
    s.basis.emplace(nk, s.basis_cols, inner);
    s.null_qr = Eigen::HouseholderQR<Eigen::MatrixXd>(cols, rows_1);
    s.z.resize(cols, cols);
    s.az.resize(nk, s.basis_cols);
    s.zwork.resize(cols);
    s.zy.resize(s.basis_cols);
  }
  levels_.resize(impl_->entries.size());
  saturated_ = Eigen::VectorXi::Zero(cols);
}

namespace {

// dst = a b: coefficient-based for small sizes (GEMM's setup costs more than
// the product there), GEMM beyond.
template <class A, class B>
void multiply(Eigen::MatrixXd& dst, const A& a, const B& b) {
  if (a.rows() * a.cols() * b.cols() <= 8192) dst.noalias() = a.lazyProduct(b);
  else dst.noalias() = a * b;
}

// The orthogonal projector onto the row space of Jb (p x m, full row rank):
// Jb^T (Jb Jb^T)^-1 Jb, into proj.
void row_space_projector(const Eigen::Ref<const Eigen::MatrixXd>& jb, Eigen::MatrixXd& b, Eigen::MatrixXd& y,
                         Eigen::MatrixXd& proj) {
  const Eigen::Index p = jb.rows(), m = jb.cols();
  if (p == 0) {
    proj.setZero();
    return;
  }
  Eigen::Ref<Eigen::MatrixXd> bb = b.topLeftCorner(p, p);
  bb.noalias() = jb.lazyProduct(jb.transpose());
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(bb);
  auto yy = y.topLeftCorner(p, m);
  yy = jb;
  llt.solveInPlace(yy);
  multiply(proj, jb.transpose(), yy);
}

bool within(const Eigen::VectorXd& v, const StepBounds& bd) {
  for (Eigen::Index j = 0; j < v.size(); ++j)
    if (v[j] < bd.lower[j] - slack(bd.lower[j]) || v[j] > bd.upper[j] + slack(bd.upper[j])) return false;
  return true;
}

}  // namespace

PriorityResult PrioritySolver::solve(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                     const Eigen::Ref<const Eigen::VectorXd>& weights,
                                     const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                     const Eigen::Ref<const Eigen::VectorXd>& u, const StepBounds* bounds,
                                     Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  return solve_impl(J, weights, dx_desired, u, bounds, dq, dx, true);
}

PriorityResult PrioritySolver::hold(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                    const Eigen::Ref<const Eigen::VectorXd>& weights,
                                    const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                    const Eigen::Ref<const Eigen::VectorXd>& u, const StepBounds& bounds,
                                    Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) {
  const Eigen::Index m = cols_;
  Impl& s = *impl_;
  const bool has_u = u.size() == m;
  s.dq_held.setZero();
  s.held_set.setZero();
  s.held = J;
  if (has_u) s.u_held = u;
  PriorityResult r;
  bool free_within = false;
  for (Eigen::Index pass = 0; pass <= m && !free_within; ++pass) {
    s.dx_held = dx_desired;
    s.dx_held.noalias() -= J * s.dq_held;
    r = solve_impl(s.held, weights, s.dx_held, has_u ? Eigen::Ref<const Eigen::VectorXd>(s.u_held) : u, nullptr,
                   dq, dx, false);
    dq += s.dq_held;
    Eigen::Index worst = -1;
    double excess = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      if (s.held_set[j]) continue;
      const double v = std::max(dq[j] - bounds.upper[j], bounds.lower[j] - dq[j]);
      if (v > excess) excess = v, worst = j;
    }
    free_within = worst < 0;
    if (free_within) break;
    s.held_set[worst] = dq[worst] > bounds.upper[worst] ? 1 : -1;
    s.dq_held[worst] = s.held_set[worst] > 0 ? bounds.upper[worst] : bounds.lower[worst];
    s.held.col(worst).setZero();
    if (has_u) s.u_held[worst] = 0.0;  // the null-space term leaves a held joint alone too
  }
  if (!free_within) dq = dq.cwiseMax(bounds.lower).cwiseMin(bounds.upper);  // not reached in exact arithmetic
  // A held joint's column is zero, so the hierarchy leaves it where it is
  // held, up to rounding: exactly there.
  for (Eigen::Index j = 0; j < m; ++j)
    if (s.held_set[j]) dq[j] = s.dq_held[j];
  saturated_ = s.held_set;
  dx.noalias() = J * dq;
  r.step_scale = limit_step_norm(options_.max_step_norm, dq, dx);
  r.clamped = r.step_scale != 1.0;
  r.saturated = static_cast<int>(saturated_.cwiseAbs().sum());
  return r;
}

PriorityResult PrioritySolver::solve_impl(const Eigen::Ref<const Eigen::MatrixXd>& J,
                                          const Eigen::Ref<const Eigen::VectorXd>& weights,
                                          const Eigen::Ref<const Eigen::VectorXd>& dx_desired,
                                          const Eigen::Ref<const Eigen::VectorXd>& u, const StepBounds* bounds,
                                          Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx,
                                          bool bound_norm_here) {
  const Eigen::Index m = cols_, rows_j = rows();
  assert(J.rows() == rows_j && J.cols() == m && weights.size() == rows_j && dx_desired.size() == rows_j);
  assert(u.size() == 0 || u.size() == m);
  assert(dq.size() == m && dx.size() == rows_j);
  Impl& s = *impl_;
  const bool has_u = u.size() == m;
  const bool bounded = bounds && options_.limits != LimitMode::Off && bounds->any();
  if (bounded) assert(bounds->lower.size() == m && bounds->upper.size() == m);
  if (bounded && options_.limits == LimitMode::Hold) return hold(J, weights, dx_desired, u, *bounds, dq, dx);
  saturated_.setZero();
  for (size_t k = 0; k < s.entries.size(); ++k)
    if (s.entries[k].is_u) levels_[k] = {s.entries[k].level, m, classify(0, m, m), 0, 1.0, true};
  PriorityResult out;

  // The result's summary of the levels and the joints.
  auto summarize = [&](PriorityResult r) {
    for (const LevelResult& l : levels_)
      if (!l.null_space_vector) {
        r.ik_case = l.ik_case;
        r.rank = l.rank;
        break;
      }
    r.saturated = static_cast<int>(saturated_.cwiseAbs().sum());
    r.scale = 1.0;
    for (const LevelResult& l : levels_) r.scale = std::min(r.scale, l.scale);
    return r;
  };
  // The norm bound, as VirtualArmSolver's: the whole step and dX alike.
  auto bound_norm = [&](PriorityResult r) {
    if (!bound_norm_here) return r;
    r.step_scale = limit_step_norm(options_.max_step_norm, dq, dx);
    r.clamped = r.step_scale != 1.0;
    return r;
  };
  auto finish = [&](PriorityResult r) { return summarize(bound_norm(r)); };

  // One level of points and u below it: the paper's step as VirtualArmSolver takes it.
  // e.solver then holds the decomposition of J with these weights, which the
  // hierarchy's first solve of level 1 (the same J, unsaturated) reuses.
  bool single_decomposed = false;
  if (s.single) {
    Impl::Entry& e = s.entries.front();
    const IkResult ik = has_u ? e.solver.solve(J, weights, dx_desired, u, dq, dx)
                              : e.solver.solve(J, weights, dx_desired, dq, dx);
    levels_[0] = {e.level, rows_j, ik.ik_case, ik.rank, 1.0, false};
    single_decomposed = true;
    if (has_u) levels_[1] = {s.entries.back().level, m, classify(m - ik.rank, m, m), m - ik.rank, 1.0, true};
    s.cand = dq;
    if (!bounded) return finish(out);
    if (within(s.cand, *bounds)) {
      // Within rounding of a bound: exactly on it.
      bool moved = false;
      for (Eigen::Index j = 0; j < m; ++j) {
        const double c = std::clamp(dq[j], bounds->lower[j], bounds->upper[j]);
        moved = moved || c != dq[j];
        dq[j] = c;
      }
      if (moved) dx.noalias() = J * dq;
      return finish(out);
    }
  }

  if (bounded && options_.limits == LimitMode::Clamp) {
    // The finished unbounded step (norm bound included), then each joint clipped.
    out = s.single ? bound_norm(out) : solve_impl(J, weights, dx_desired, u, nullptr, dq, dx, bound_norm_here);
    saturated_.setZero();
    for (Eigen::Index j = 0; j < m; ++j) {
      if (dq[j] > bounds->upper[j]) dq[j] = bounds->upper[j], saturated_[j] = 1;
      else if (dq[j] < bounds->lower[j]) dq[j] = bounds->lower[j], saturated_[j] = -1;
    }
    dx.noalias() = J * dq;
    return summarize(out);
  }

  // The last level on J_k Z (Impl::basis): true when J_k Z has full
  // column rank and the step keeps the bounds; then d1 = Z y is the step.
  auto basis_step = [&](Impl::Entry& e, Eigen::Index nk, IkResult& ik) {
    const auto zr = s.z.rightCols(s.basis_cols);
    s.az.noalias() = e.jk.lazyProduct(zr);
    e.rhs = e.dxk;
    e.rhs.noalias() -= e.jk * s.base;
    const IkResult b = s.basis->solve(s.az, e.w, e.rhs, s.zy, e.tdx);
    if (b.rank < s.basis_cols) return false;
    s.d1.noalias() = zr * s.zy;
    if (bounded) {
      s.tm = s.base + s.d1;
      if (!within(s.tm, *bounds)) return false;
    }
    ik = b;
    ik.ik_case = classify(b.rank, nk, m);
    return true;
  };

  // The hierarchy (with bounds: saturation in the null space, Flacco et al. 2012).
  s.p_identity = true;
  s.p_lazy = false;
  s.dq_prev.setZero();
  s.sat_any.setZero();
  const size_t count = s.entries.size();
  for (size_t k = 0; k < count; ++k) {
    Impl::Entry& e = s.entries[k];
    // Nothing below to keep out of this level's way (u absent counts as nothing).
    const bool last = k + 1 == count || (k + 2 == count && s.entries[k + 1].is_u && !has_u);
    const auto nk = static_cast<Eigen::Index>(e.rows.size());
    if (!e.is_u) {
      for (Eigen::Index r = 0; r < nk; ++r) {
        const Eigen::Index row = e.rows[static_cast<size_t>(r)];
        e.jk.row(r) = J.row(row);
        e.w[r] = weights[row];
        e.dxk[r] = dx_desired[row];
      }
    } else if (!has_u) {
      continue;
    }
    LevelResult& lr = levels_[k];
    lr = {e.level, e.is_u ? m : nk, IkCase::Singular, 0, 1.0, e.is_u};
    s.sat_now.setZero();
    double best = -1.0;
    Eigen::Index rank0 = -1;
    bool unsaturated_decomposition = false;  // e.solver holds the decomposition of J_k P_{k-1}
    bool done = false, restore = false;
    for (Eigen::Index iter = 0; iter <= m + 2 && !done; ++iter) {
      const bool any_sat = (s.sat_now.array() != 0).any();
      const bool try_basis = iter == 0 && last && s.p_lazy && !e.is_u;
      if (!try_basis) s.materialize_p();
      // Pbar: P_{k-1} without the saturated joints' directions; x: the
      // saturated joints' move to their bounds within P_{k-1}.
      s.cfull.setZero();
      for (Eigen::Index j = 0; j < m; ++j)
        if (s.sat_now[j]) s.cfull[j] = (s.sat_now[j] > 0 ? bounds->upper[j] : bounds->lower[j]) - s.dq_prev[j];
      if (s.p_identity) {
        s.x = s.cfull;
      } else if (any_sat) {
        for (Eigen::Index j = 0; j < m; ++j) {
          if (s.sat_now[j]) s.mrows.row(j) = s.p.row(j);
          else s.mrows.row(j).setZero();
        }
        s.sat->solve(s.mrows, s.ones, s.cfull, s.x, s.tm);
        row_space_projector(s.sat->jb(), s.b, s.y, s.proj);
        s.pbar = s.p - s.proj;
      } else {
        s.x.setZero();
      }
      s.base = s.dq_prev + s.x;
      IkResult ik{};
      if (e.is_u) {
        // Task dtheta = u: A = Pbar, A^+ = Pbar.
        const Eigen::MatrixXd& pb = any_sat ? s.pbar : s.p;
        if (s.p_identity) {
          s.d1 = u - s.base;
          s.av = u;
          for (Eigen::Index j = 0; j < m; ++j)
            if (s.sat_now[j]) s.d1[j] = s.av[j] = 0.0;
          ik.rank = m - (s.sat_now.array() != 0).count();
        } else {
          s.tm = u - s.base;
          s.d1.noalias() = pb * s.tm;
          s.av.noalias() = pb * u;
          ik.rank = static_cast<Eigen::Index>(std::lround(pb.trace()));
        }
        ik.ik_case = classify(ik.rank, m, m);
      } else if (try_basis && basis_step(e, nk, ik)) {
        // Full column rank on J_k Z, and within the bounds (or none): the step.
      } else {
        s.materialize_p();
        if (s.p_identity) {
          e.a = e.jk;
          for (Eigen::Index j = 0; j < m; ++j)
            if (s.sat_now[j]) e.a.col(j).setZero();
        } else {
          multiply(e.a, e.jk, any_sat ? s.pbar : s.p);
        }
        e.rhs = e.dxk;
        if (k > 0 || any_sat) e.rhs.noalias() -= e.jk * s.base;  // base = 0 otherwise
        // One level (single): A = J with the weights just decomposed above
        // (its rows in order), so the same step without a second decomposition.
        const bool same = single_decomposed && k == 0 && !any_sat && s.p_identity;
        ik = same ? e.solver.resolve(e.a, e.w, e.rhs, s.d1, e.tdx) : e.solver.solve(e.a, e.w, e.rhs, s.d1, e.tdx);
        unsaturated_decomposition = !any_sat;
      }
      if (iter == 0) {
        rank0 = ik.rank;
        lr.ik_case = ik.ik_case;
        lr.rank = ik.rank;
      }
      s.cand = s.base + s.d1;
      if (restore) {
        // The best scaled step found: c + s* a.
        if (!e.is_u) e.solver.resolve(e.a, e.w, e.dxk, s.av, e.tdx);
        s.c = s.cand - s.av;
        s.cand = s.c + best * s.av;
        lr.scale = best;
        if (!within(s.cand, *bounds)) s.cand = s.dq_prev, lr.scale = 0.0;
        done = true;
        break;
      }
      // A level met exactly (full row rank) that lost rank to saturation cannot be
      // met any more: take the best scaled step (Flacco et al.'s rule).
      const Eigen::Index target_rank = e.is_u ? m : nk;
      if (iter > 0 && rank0 == target_rank && ik.rank < target_rank) {
        if (best >= 0) {
          s.sat_now = s.sat_best;
          restore = true;
          continue;
        }
        s.cand = s.dq_prev;
        lr.scale = 0.0;
        done = true;
        break;
      }
      if (!bounded || within(s.cand, *bounds)) {
        done = true;
        break;
      }
      // dtheta(s) = c + s a: the largest s in [0, 1] within the bounds, and the
      // joint that limits it first.
      if (!e.is_u) e.solver.resolve(e.a, e.w, e.dxk, s.av, e.tdx);
      s.c = s.cand - s.av;
      double s_lo = 0.0, s_hi = 1.0, first = kInf;
      Eigen::Index critical = -1;
      for (Eigen::Index j = 0; j < m; ++j) {
        if (s.sat_now[j]) continue;
        const double lo = bounds->lower[j] - s.c[j], hi = bounds->upper[j] - s.c[j], aj = s.av[j];
        double t_lo, t_hi;
        if (aj > 0) t_lo = lo / aj, t_hi = hi / aj;
        else if (aj < 0) t_lo = hi / aj, t_hi = lo / aj;
        else {
          t_lo = lo <= slack(lo) ? -kInf : kInf;
          t_hi = hi >= -slack(hi) ? kInf : -kInf;
        }
        s_lo = std::max(s_lo, t_lo);
        s_hi = std::min(s_hi, t_hi);
        const bool violated = s.cand[j] < bounds->lower[j] - slack(bounds->lower[j]) ||
                              s.cand[j] > bounds->upper[j] + slack(bounds->upper[j]);
        if (violated && t_hi < first) first = t_hi, critical = j;
      }
      if (s_lo <= s_hi && s_hi > best) {
        best = s_hi;
        s.sat_best = s.sat_now;
      }
      if (critical < 0) {  // violated only within rounding of a saturated joint
        s.cand = s.dq_prev;
        lr.scale = 0.0;
        done = true;
        break;
      }
      s.sat_now[critical] = s.cand[critical] > bounds->upper[critical] ? 1 : -1;
      // A least-squares level (not met exactly anyway) saturates every joint
      // past a bound at once: a long chain then needs a few solves, not one per joint.
      if (rank0 < target_rank)
        for (Eigen::Index j = 0; j < m; ++j)
          if (!s.sat_now[j] && (s.cand[j] > bounds->upper[j] + slack(bounds->upper[j]) ||
                                s.cand[j] < bounds->lower[j] - slack(bounds->lower[j])))
            s.sat_now[j] = s.cand[j] > bounds->upper[j] ? 1 : -1;
    }
    if (!done) s.cand = s.dq_prev, lr.scale = 0.0;
    for (Eigen::Index j = 0; j < m; ++j)
      if (s.sat_now[j]) s.sat_any[j] = s.sat_now[j];
    s.dq_prev = s.cand;
    if (last) break;
    // P_k = P_{k-1} - (J_k P_{k-1})^+ (J_k P_{k-1}); u's level leaves nothing.
    if (e.is_u) {
      s.p.setZero();
    } else {
      const bool next_last = k + 2 == count || (k + 3 == count && s.entries[k + 2].is_u && !has_u);
      if (s.basis && k == 0 && next_last && rank0 == nk) {
        // Level 1 at full row rank (null Jb_1 = null J_1): Z = the last m - rows_1
        // columns of Q in J_1^T = Q R. P_1 = Z Z^T is formed only if needed.
        s.null_qr.compute(e.jk.transpose());
        s.null_qr.householderQ().evalTo(s.z, s.zwork);
        s.p_lazy = true;
      } else {
        if (!unsaturated_decomposition) {
          if (s.p_identity) e.a = e.jk;
          else multiply(e.a, e.jk, s.p);
          e.rhs.setZero();
          e.solver.solve(e.a, e.w, e.rhs, s.d1, e.tdx);
        }
        row_space_projector(e.solver.jb(), s.b, s.y, s.proj);
        if (s.p_identity) s.p = Eigen::MatrixXd::Identity(m, m) - s.proj;
        else s.p -= s.proj;
      }
    }
    s.p_identity = false;
  }
  dq = s.dq_prev;
  if (bounded) {
    for (Eigen::Index j = 0; j < m; ++j) {
      dq[j] = std::clamp(dq[j], bounds->lower[j], bounds->upper[j]);  // rounding
      if (!s.sat_any[j]) continue;
      const double lo = bounds->lower[j], hi = bounds->upper[j];
      if (hi < kInf && std::abs(dq[j] - hi) <= slack(hi)) saturated_[j] = 1;
      else if (lo > -kInf && std::abs(dq[j] - lo) <= slack(lo)) saturated_[j] = -1;
    }
  }
  dx.noalias() = J * dq;
  return finish(out);
}

}  // namespace varm
