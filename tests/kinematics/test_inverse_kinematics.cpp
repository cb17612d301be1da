#include "varm/kinematics/inverse_kinematics.hpp"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "support/alloc_counter.hpp"
#include "support/random.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

// Reference: the minimum-norm minimiser of ||W^1/2 (dx - J dq)||, by an SVD
// pseudo-inverse of W^1/2 J with the same relative rank tolerance.
Eigen::VectorXd reference_step(const Eigen::MatrixXd& J, const Eigen::VectorXd& w,
                               const Eigen::VectorXd& dx, double tol = 1e-9) {
  const Eigen::VectorXd s = w.cwiseSqrt();
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(s.asDiagonal() * J, Eigen::ComputeFullU | Eigen::ComputeFullV);
  svd.setThreshold(tol);
  return svd.solve(s.asDiagonal() * dx);
}

// A rows x cols matrix of rank `rank` (scaled to entries of order 1).
Eigen::MatrixXd random_matrix(std::mt19937& rng, int rows, int cols, int rank) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(rows, rank), b(rank, cols);
  for (int i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
  for (int i = 0; i < b.size(); ++i) b.data()[i] = g(rng);
  return a * b;
}

Eigen::VectorXd random_positive(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(0.1, 10.0);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w[i] = u(rng);
  return w;
}

struct Step {
  Eigen::VectorXd dq, dx;
  IkResult result;
};

Step solve(const Eigen::MatrixXd& J, const Eigen::VectorXd& w, const Eigen::VectorXd& dx,
           RankDecomposition d = RankDecomposition::ColumnPivotingQR,
           const Eigen::VectorXd* u = nullptr) {
  VirtualArmSolver solver(J.rows(), J.cols(), {d, 1e-9});
  Step s{Eigen::VectorXd(J.cols()), Eigen::VectorXd(J.rows()), {}};
  s.result = u ? solver.solve(J, w, dx, *u, s.dq, s.dx) : solver.solve(J, w, dx, s.dq, s.dx);
  // The factors reproduce J and have its rank (eq. 5).
  const Eigen::MatrixXd ja = solver.ja(), jb = solver.jb();
  EXPECT_LT((ja * jb - J).norm(), 1e-9 * (1 + J.norm()));
  EXPECT_EQ(ja.cols(), s.result.rank);
  EXPECT_EQ(jb.rows(), s.result.rank);
  return s;
}

// The 7-link planar arm of Fig. 3 with task [x, y, phi] in a generic pose.
struct Fig3 {
  VirtualArms arms;
  Eigen::VectorXd q;
  explicit Fig3(const std::vector<PointSpec>& pts)
      : arms(test::planar_arm(7, 0.3), pts, Task::planar_xyphi()), q(7) {
    q << 0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25;
  }
  Eigen::MatrixXd jacobian() const {
    KinematicsData d(arms);
    compute_kinematics(arms, q, d);
    return d.jacobian;
  }
};

TEST(InverseKinematics, Fig3aRedundantIsExact) {
  const Fig3 f({PointSpec::on_link(4, 0.5)});
  const Eigen::MatrixXd J = f.jacobian();
  ASSERT_EQ(J.rows(), 6);
  ASSERT_EQ(J.cols(), 7);
  std::mt19937 rng(7);
  for (RankDecomposition d : test::kAllDecompositions) {
    const Eigen::VectorXd dx = test::random_vector(rng, 6) * 0.01;
    const Step s = solve(J, random_positive(rng, 6), dx, d);
    EXPECT_EQ(s.result.rank, 6);
    EXPECT_EQ(s.result.ik_case, IkCase::Redundant);
    EXPECT_LT((J * s.dq - dx).norm(), 1e-12);
    EXPECT_LT((s.dx - dx).norm(), 1e-12);
    // Eq. (15): dq = J^+ dX*, independent of W.
    EXPECT_LT((s.dq - reference_step(J, Eigen::VectorXd::Ones(6), dx)).norm(), 1e-12);
  }
}

TEST(InverseKinematics, Fig3bOverConstrainedSatisfiesNormalEquations) {
  std::vector<PointSpec> pts;
  for (int k = 2; k <= 6; ++k) pts.push_back(PointSpec::on_link(k, 0.5));
  const Fig3 f(pts);
  const Eigen::MatrixXd J = f.jacobian();
  ASSERT_EQ(J.rows(), 18);
  std::mt19937 rng(8);
  for (RankDecomposition d : test::kAllDecompositions) {
    const Eigen::VectorXd w = random_positive(rng, 18);
    const Eigen::VectorXd dx = test::random_vector(rng, 18) * 0.01;
    const Step s = solve(J, w, dx, d);
    EXPECT_EQ(s.result.rank, 7);
    EXPECT_EQ(s.result.ik_case, IkCase::OverConstrained);
    // Eq. (16): J^T W (dX* - J dq) = 0.
    const Eigen::VectorXd normal = J.transpose() * w.asDiagonal() * (dx - J * s.dq);
    EXPECT_LT(normal.norm(), 1e-12 * (J.transpose() * w.asDiagonal() * dx).norm() + 1e-15);
    EXPECT_LT((s.dx - J * s.dq).norm(), 1e-13);
    // dX* is not reachable exactly: the residual is not zero.
    EXPECT_GT((dx - s.dx).norm(), 1e-6);
  }
}

TEST(InverseKinematics, Fig3cSingularIsWeightedMinimumNorm) {
  const Fig3 f({PointSpec::on_link(6, 0.5)});
  const Eigen::MatrixXd J = f.jacobian();
  ASSERT_EQ(J.rows(), 6);
  std::mt19937 rng(9);
  for (RankDecomposition d : test::kAllDecompositions) {
    const Eigen::VectorXd w = random_positive(rng, 6);
    const Eigen::VectorXd dx = test::random_vector(rng, 6) * 0.01;
    const Step s = solve(J, w, dx, d);
    EXPECT_EQ(s.result.rank, 4);
    EXPECT_EQ(s.result.ik_case, IkCase::Singular);
    // Optimality: J^T W (dX* - J dq) = 0, and dq lies in the row space of J
    // (orthogonal to its null space), i.e. it is the minimum-norm minimiser.
    EXPECT_LT((J.transpose() * w.asDiagonal() * (dx - J * s.dq)).norm(), 1e-12);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
    const Eigen::MatrixXd null = svd.matrixV().rightCols(3);
    EXPECT_LT((null.transpose() * s.dq).norm(), 1e-12);
    EXPECT_LT((s.dq - reference_step(J, w, dx)).norm(), 1e-10);
  }
}

// Issue 12.8: the planner's weights span up to ~1e15 (eq. 20-21 and Step 5's
// k_i^5 = 1e10). Whatever the ratio between the end-point's weights and the
// others', the solver reports the rank of J (not of W^1/2 J, which a relative
// tolerance misjudges at such ratios: before, QR reported 6 or fewer for this
// rank-7 J at 1e16 and 3 at 1e20), and its step still minimises the weighted
// cost: Ja^T W (dX* - Ja dXb) = 0 relative to |Ja|^T W |dX*|, and (a test the
// heavy rows cannot hide) projected onto the null space N of the heavy rows,
// N^T Ja_L^T (dX*_L - Ja_L dXb) = 0 for the light rows L alone.
TEST(InverseKinematics, RankOfJAtExtremeWeightRatios) {
  struct Case {
    const char* name;
    std::vector<PointSpec> points;
    Task task;
  };
  std::vector<PointSpec> five;
  for (int k = 2; k <= 6; ++k) five.push_back(PointSpec::on_link(k, 0.5));
  const std::vector<Case> cases = {
      {"fig3b x y phi", five, Task::planar_xyphi()},
      {"fig3b x y", five, Task::planar_xy()},
      {"fig3c singular", {PointSpec::on_link(6, 0.5)}, Task::planar_xyphi()},
      {"fig3a redundant", {PointSpec::on_link(4, 0.5)}, Task::planar_xyphi()},
  };
  std::mt19937 rng(12);
  for (const Case& c : cases) {
    VirtualArms arms(test::planar_arm(7, 0.3), c.points, c.task);
    KinematicsData data(arms);
    Eigen::VectorXd q(7);
    q << 0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25;
    compute_kinematics(arms, q, data);
    const Eigen::MatrixXd J = data.jacobian;
    const Eigen::Index rows = J.rows(), l = arms.task_dim();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_j(J, Eigen::ComputeFullV);
    const Eigen::VectorXd sv = svd_j.singularValues();
    Eigen::Index rank_j = 0;
    while (rank_j < sv.size() && sv[rank_j] > 1e-9 * sv[0]) ++rank_j;
    // Null space of the heavy rows (the actual end-point, last l rows).
    Eigen::JacobiSVD<Eigen::MatrixXd> svd_h(J.bottomRows(l), Eigen::ComputeFullV);
    Eigen::Index rank_h = 0;
    while (rank_h < svd_h.singularValues().size() && svd_h.singularValues()[rank_h] > 1e-9) ++rank_h;
    const Eigen::MatrixXd N = svd_h.matrixV().rightCols(7 - rank_h);
    const Eigen::VectorXd dx = test::random_vector(rng, rows) * 0.01;
    for (double ratio : {1.0, 1e4, 1e10, 1e16, 1e20}) {
      Eigen::VectorXd w = random_positive(rng, rows) / 10;  // 0.01..1
      w.tail(l).setConstant(ratio);
      // The weights the solver works with (kMaxWeightRatio), and the precision
      // double arithmetic leaves the light rows: ~eps sqrt(max W / min W).
      w = w.cwiseMax(w.maxCoeff() / kMaxWeightRatio);
      const double precision = 1e-15 * std::sqrt(w.maxCoeff() / w.minCoeff());
      Eigen::VectorXd first;
      for (RankDecomposition d : test::kAllDecompositions) {
        const Step s = solve(J, w, dx, d);
        const std::string where = std::string(c.name) + ", ratio " + std::to_string(ratio) +
                                  ", decomposition " + std::to_string(static_cast<int>(d));
        EXPECT_EQ(s.result.rank, rank_j) << where;
        VirtualArmSolver solver(rows, 7, {d, 1e-9});
        Eigen::VectorXd dq(7), res(rows);
        solver.solve(J, w, dx, dq, res);
        const Eigen::MatrixXd ja = solver.ja(), jb = solver.jb();
        const Eigen::VectorXd dxb = jb * dq;  // Jb Jb^+ = I
        const Eigen::VectorXd r = dx - ja * dxb;
        const Eigen::VectorXd g = ja.transpose() * w.asDiagonal() * r;
        const Eigen::VectorXd scale = ja.transpose().cwiseAbs() * w.asDiagonal() * dx.cwiseAbs();
        EXPECT_LT(g.norm(), 1e-12 * scale.norm()) << where;
        // The light rows' optimality where the heavy rows leave freedom.
        const Eigen::MatrixXd jl = J.topRows(rows - l);
        const Eigen::VectorXd wl = w.head(rows - l);
        if (N.cols() > 0 && rank_j == 7) {
          const Eigen::VectorXd gl = N.transpose() * jl.transpose() * wl.asDiagonal() * (dx.head(rows - l) - jl * dq);
          const double sl = (N.transpose() * jl.transpose()).cwiseAbs().norm() * (wl.asDiagonal() * dx.head(rows - l)).norm();
          // At ratio 1 the heavy rows are not constraints: the projection only
          // holds in the limit, to O(1 / ratio).
          if (ratio >= 1e10) {
            EXPECT_LT(gl.norm(), (1e-8 + 10 * precision) * sl) << where;
          }
        }
        // eq. (14): dX = Ja dXb, and the heavy rows reached as closely as J allows.
        EXPECT_LT((res - ja * dxb).norm(), 1e-12 * (1 + dx.norm())) << where;
        if (ratio >= 1e10 && rank_h == l) {
          EXPECT_LT((dx - J * dq).tail(l).norm(), 1e-8 * dx.norm()) << where;
        }
        EXPECT_TRUE(dq.allFinite()) << where;
        // The decompositions agree on the step.
        if (first.size() == 0) first = dq;
        EXPECT_LT((dq - first).norm(), (1e-7 + 10 * precision) * (1 + first.norm())) << where;
      }
    }
  }
}

// Step 5 re-weights with J unchanged: the solver keeps the QR of J it
// decides the rank on (at extreme weight ratios) for the next solve with the
// same J. That solve, and one with another J after it, are those of a fresh
// solver, bit for bit, ranks below full included.
TEST(InverseKinematics, AReweightedSolveOnTheSameJIsAFreshSolversStep) {
  std::mt19937 rng(31);
  for (int rank : {7, 5}) {
    const Eigen::MatrixXd j1 = random_matrix(rng, 45, 7, rank);
    Eigen::MatrixXd j2 = j1;
    j2(44, 6) += 1e-3;
    const Eigen::VectorXd dx = test::random_vector(rng, 45) * 0.01, u = test::random_vector(rng, 7) * 0.01;
    Eigen::VectorXd w = random_positive(rng, 45);
    w.tail(3) *= 1e8;  // the end-point's heavy rows: the rank is decided on J
    VirtualArmSolver kept(45, 7);
    Eigen::VectorXd dq(7), out(45), dq_fresh(7), out_fresh(45);
    kept.solve(j1, w, dx, u, dq, out);
    for (int reweight = 0; reweight < 6; ++reweight) {
      const Eigen::MatrixXd& J = reweight == 5 ? j2 : j1;
      w.segment(3 * reweight, 6) *= 100.0;  // Step 5's k_i on two points
      const IkResult r = kept.solve(J, w, dx, u, dq, out);
      VirtualArmSolver fresh(45, 7);
      const IkResult f = fresh.solve(J, w, dx, u, dq_fresh, out_fresh);
      EXPECT_EQ(r.rank, f.rank) << "rank " << rank << ", re-weighting " << reweight;
      EXPECT_EQ(dq, dq_fresh) << "rank " << rank << ", re-weighting " << reweight;
      EXPECT_EQ(out, out_fresh) << "rank " << rank << ", re-weighting " << reweight;
      EXPECT_EQ(Eigen::MatrixXd(kept.jb()), Eigen::MatrixXd(fresh.jb()));
    }
  }
}

// PrioritySolver's bounded single level solves J again, for another dX*,
// after VirtualArmSolver's step with u: it resolves instead. That is a fresh
// solver's minimum-norm step for that dX*, bit for bit.
TEST(InverseKinematics, AResolveAfterASolveWithUIsAFreshSolve) {
  std::mt19937 rng(32);
  for (int rank : {7, 4}) {
    const Eigen::MatrixXd J = random_matrix(rng, 45, 7, rank);
    Eigen::VectorXd w = random_positive(rng, 45);
    w.tail(3) *= 1e10;
    const Eigen::VectorXd dx1 = test::random_vector(rng, 45), dx2 = test::random_vector(rng, 45);
    const Eigen::VectorXd u = test::random_vector(rng, 7);
    VirtualArmSolver solver(45, 7), fresh(45, 7);
    Eigen::VectorXd dq(7), out(45), dq_fresh(7), out_fresh(45);
    solver.solve(J, w, dx1, u, dq, out);
    const IkResult r = solver.resolve(J, w, dx2, dq, out);
    const IkResult f = fresh.solve(J, w, dx2, dq_fresh, out_fresh);
    EXPECT_EQ(r.rank, f.rank);
    EXPECT_EQ(r.ik_case, f.ik_case);
    EXPECT_EQ(dq, dq_fresh) << "rank " << rank;
    EXPECT_EQ(out, out_fresh) << "rank " << rank;
  }
}

// Weights cannot lift a direction of J below the rank tolerance into the
// rank, nor push one above it out: the rank is decided on J.
TEST(InverseKinematics, WeightsDoNotChangeTheRank) {
  Eigen::MatrixXd J(3, 2);
  J << 10, 0, 0, 5e-9, 0, 0;  // sigma_2 / sigma_1 = 5e-10 < 1e-9: rank 1
  for (RankDecomposition d : test::kAllDecompositions) {
    for (double w2 : {1.0, 1e4, 1e8, 1e16, 1e20}) {
      Eigen::VectorXd w(3);
      w << 1, w2, 1;
      const Step s = solve(J, w, Eigen::Vector3d(0.01, 0.01, 0), d);
      EXPECT_EQ(s.result.rank, 1) << "w2 " << w2 << " decomposition " << static_cast<int>(d);
      EXPECT_LT(s.dq.norm(), 1.0);
    }
  }
  Eigen::MatrixXd K(3, 2);
  K << 10, 0, 0, 1e-7, 0, 0;  // sigma_2 / sigma_1 = 1e-8: rank 2, however light its row
  for (RankDecomposition d : test::kAllDecompositions) {
    for (double w1 : {1.0, 1e4, 1e8, 1e16, 1e20}) {
      Eigen::VectorXd w(3);
      w << w1, 1, 1;
      const Step s = solve(K, w, Eigen::Vector3d(0.01, 1e-9, 0), d);
      EXPECT_EQ(s.result.rank, 2) << "w1 " << w1 << " decomposition " << static_cast<int>(d);
      EXPECT_NEAR(s.dq[1], 1e-2, 1e-8);
    }
  }
}

// Beyond kMaxWeightRatio a weight counts as max W / kMaxWeightRatio: the step
// for a larger ratio is the step at the cap.
TEST(InverseKinematics, WeightRatioIsCapped) {
  std::vector<PointSpec> five;
  for (int k = 2; k <= 6; ++k) five.push_back(PointSpec::on_link(k, 0.5));
  const Fig3 f(five);
  const Eigen::MatrixXd J = f.jacobian();
  std::mt19937 rng(13);
  const Eigen::VectorXd dx = test::random_vector(rng, J.rows()) * 0.01;
  for (RankDecomposition d : test::kAllDecompositions) {
    Eigen::VectorXd capped = Eigen::VectorXd::Ones(J.rows()), beyond = capped;
    capped.tail(3).setConstant(kMaxWeightRatio);
    beyond.tail(3).setConstant(1e30);
    beyond.head(3).setConstant(1e-5);
    Eigen::VectorXd at_cap = beyond.cwiseMax(1e30 / kMaxWeightRatio);
    const Step a = solve(J, at_cap, dx, d), b = solve(J, beyond, dx, d), c = solve(J, capped, dx, d);
    EXPECT_EQ(b.result.rank, 7);
    EXPECT_EQ((a.dq - b.dq).norm(), 0.0);
    // The same ratio, W scaled by 1e10: equal to the precision eps sqrt(1e20).
    EXPECT_LT((c.dq - b.dq).norm(), 1e-4 * c.dq.norm());
  }
}

TEST(InverseKinematics, RandomProblemsMatchWeightedPseudoInverse) {
  std::mt19937 rng(10);
  std::uniform_int_distribution<int> size(1, 24);
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = size(rng), cols = size(rng);
    const int rank = std::uniform_int_distribution<int>(1, std::min(rows, cols))(rng);
    const Eigen::MatrixXd J = random_matrix(rng, rows, cols, rank);
    const Eigen::VectorXd w = random_positive(rng, rows);
    const Eigen::VectorXd dx = test::random_vector(rng, rows);
    const Eigen::VectorXd ref = reference_step(J, w, dx);
    Eigen::VectorXd first;
    for (RankDecomposition d : test::kAllDecompositions) {
      const Step s = solve(J, w, dx, d);
      EXPECT_EQ(s.result.rank, rank) << rows << "x" << cols;
      EXPECT_EQ(s.result.ik_case, classify(rank, rows, cols));
      EXPECT_LT((s.dq - ref).norm(), 1e-8 * (1 + ref.norm())) << rows << "x" << cols << " rank " << rank;
      // The choice of decomposition does not change the step.
      if (first.size() == 0) first = s.dq;
      EXPECT_LT((s.dq - first).norm(), 1e-8 * (1 + ref.norm()));
      // Scaling W by a constant changes nothing.
      const Step scaled = solve(J, 37.5 * w, dx, d);
      EXPECT_LT((scaled.dq - s.dq).norm(), 1e-10 * (1 + ref.norm()));
      // The null-space term leaves J dq unchanged (eq. 12).
      const Eigen::VectorXd u = test::random_vector(rng, cols);
      const Step with_u = solve(J, w, dx, d, &u);
      EXPECT_LT((J * with_u.dq - J * s.dq).norm(), 1e-9 * (1 + (J * s.dq).norm()));
      // ... and it adds exactly the projection of u onto the null space of J.
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeFullV);
      svd.setThreshold(1e-9);
      const Eigen::MatrixXd n = svd.matrixV().rightCols(cols - rank);
      EXPECT_LT((with_u.dq - s.dq - n * (n.transpose() * u)).norm(), 1e-8 * (1 + u.norm()));
    }
  }
}

TEST(InverseKinematics, ZeroJacobianGivesNullSpaceStep) {
  const Eigen::MatrixXd J = Eigen::MatrixXd::Zero(4, 3);
  std::mt19937 rng(14);
  const Eigen::VectorXd u = test::random_vector(rng, 3);
  const Step s = solve(J, Eigen::VectorXd::Ones(4), Eigen::VectorXd::Ones(4),
                       RankDecomposition::ColumnPivotingQR, &u);
  EXPECT_EQ(s.result.rank, 0);
  EXPECT_EQ(s.result.ik_case, IkCase::Singular);
  EXPECT_LT((s.dq - u).norm(), 1e-15);
  EXPECT_EQ(s.dx.norm(), 0.0);
}

TEST(InverseKinematics, CaseNames) {
  EXPECT_EQ(to_string(IkCase::Redundant), "redundant");
  EXPECT_EQ(to_string(IkCase::OverConstrained), "over-constrained");
  EXPECT_EQ(to_string(IkCase::Exact), "exact");
  EXPECT_EQ(to_string(IkCase::Singular), "singular");
  EXPECT_EQ(classify(3, 3, 3), IkCase::Exact);
  EXPECT_EQ(classify(2, 3, 3), IkCase::Singular);
  EXPECT_EQ(classify(3, 3, 5), IkCase::Redundant);
  EXPECT_EQ(classify(5, 8, 5), IkCase::OverConstrained);
}

TEST(InverseKinematics, KinematicsAndSolveAllocateNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocations are not countable here";
  struct Case {
    Chain chain;
    std::vector<PointSpec> points;
    Task task;
  };
  std::mt19937 rng(11);
  const std::vector<Case> cases = {
      {test::paper_arm(), test::paper_points(5), Task::planar_xy()},
      {test::planar_arm(7), test::paper_points(7), Task::planar_xyphi()},
      {test::planar_arm(100), test::paper_points(100), Task::planar_xy()},
      {test::random_chain(rng, 12, false), test::random_points(rng, 12, 8, false), Task::spatial_full()},
      {test::planar_arm(7), {PointSpec::on_link(6, 0.5)}, Task::planar_xyphi()},  // singular
  };
  for (const Case& c : cases) {
    for (RankDecomposition d : {RankDecomposition::ColumnPivotingQR, RankDecomposition::FullPivotingLU}) {
      const VirtualArms arms(c.chain, c.points, c.task);
      KinematicsData data(arms);
      VirtualArmSolver solver(arms.rows(), arms.dof(), {d, 1e-9});
      Eigen::VectorXd q = test::random_q(rng, arms.dof());
      const Eigen::VectorXd w = random_positive(rng, arms.rows());
      const Eigen::VectorXd dx = test::random_vector(rng, arms.rows()) * 0.01;
      const Eigen::VectorXd u = test::random_vector(rng, arms.dof());
      Eigen::VectorXd dq(arms.dof()), res(arms.rows()), tau(arms.dof());
      test::AllocationCounter counter;
      for (int it = 0; it < 20; ++it) {
        compute_kinematics(arms, q, data);
        solver.solve(data.jacobian, w, dx, dq, res);
        solver.solve(data.jacobian, w, dx, u, dq, res);
        joint_forces(data, dx, tau);
        q += dq;
      }
      EXPECT_EQ(counter.count(), 0u) << "dof " << arms.dof() << " rows " << arms.rows()
                                     << " decomposition " << static_cast<int>(d);
    }
  }
}

}  // namespace
}  // namespace varm
