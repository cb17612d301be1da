#include "varm/kinematics/priority_solver.hpp"

#include <random>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "support/alloc_counter.hpp"
#include "support/random.hpp"
#include "support/sample_arms.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::MatrixXd random_matrix(std::mt19937& rng, Eigen::Index r, Eigen::Index c) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd a(r, c);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  return a;
}

using test::random_vector;

StepBounds random_bounds(std::mt19937& rng, Eigen::Index m, double size) {
  StepBounds b;
  b.lower = -random_vector(rng, m, 0.0, size);
  b.upper = random_vector(rng, m, 0.0, size);
  return b;
}

bool inside(const Eigen::VectorXd& dq, const StepBounds& b) {
  return (dq.array() >= b.lower.array()).all() && (dq.array() <= b.upper.array()).all();
}

// The pseudo-inverse by SVD with the solver's default thresholds, relative and
// absolute (the independent reference).
Eigen::MatrixXd pinv(const Eigen::MatrixXd& a) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const auto& s = svd.singularValues();
  Eigen::MatrixXd si = Eigen::MatrixXd::Zero(a.cols(), a.rows());
  for (Eigen::Index i = 0; i < s.size(); ++i)
    if (s[i] > std::max(1e-9 * s[0], 1e-9)) si(i, i) = 1.0 / s[i];
  return svd.matrixV() * si * svd.matrixU().transpose();
}

// The recursive prioritised step (Siciliano and Slotine) with weights per level, by SVD.
Eigen::VectorXd reference_step(const Eigen::MatrixXd& J, const Eigen::VectorXd& w, const Eigen::VectorXd& dx,
                               const std::vector<int>& levels, const Eigen::VectorXd& u) {
  const Eigen::Index m = J.cols();
  Eigen::VectorXd dq = Eigen::VectorXd::Zero(m);
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(m, m);
  std::vector<int> order = levels;
  std::sort(order.begin(), order.end());
  order.erase(std::unique(order.begin(), order.end()), order.end());
  for (int level : order) {
    std::vector<Eigen::Index> rows;
    for (size_t r = 0; r < levels.size(); ++r)
      if (levels[r] == level) rows.push_back(static_cast<Eigen::Index>(r));
    Eigen::MatrixXd jk(rows.size(), m);
    Eigen::VectorXd sw(rows.size()), xk(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      jk.row(i) = J.row(rows[i]);
      sw[i] = std::sqrt(w[rows[i]]);
      xk[i] = dx[rows[i]];
    }
    const Eigen::MatrixXd a = jk * N;
    const Eigen::MatrixXd ap = pinv(sw.asDiagonal() * a);
    dq += ap * (sw.asDiagonal() * (xk - jk * dq));
    N -= pinv(a) * a;
  }
  if (u.size()) dq += N * (u - dq);
  return dq;
}

TEST(PrioritySolver, OneLevelWithoutBoundsIsTheVirtualArmStepBitForBit) {
  std::mt19937 rng(1);
  for (auto dec : {RankDecomposition::ColumnPivotingQR, RankDecomposition::FullPivotingLU, RankDecomposition::Svd})
    for (auto [r, c] : {std::pair<int, int>{3, 7}, {8, 5}, {6, 6}})
      for (double norm : {kInf, 0.05}) {
        SolverOptions o;
        o.decomposition = dec;
        o.max_step_norm = norm;
        Eigen::MatrixXd J = random_matrix(rng, r, c);
        if (r == 6) J.row(5) = J.row(4);  // singular
        const Eigen::VectorXd w = random_vector(rng, r, 0.5, 2.0), dx = random_vector(rng, r);
        const Eigen::VectorXd u = random_vector(rng, c);
        VirtualArmSolver plain(r, c, o);
        PrioritySolver levels(c, std::vector<int>(static_cast<size_t>(r), 1), o);
        Eigen::VectorXd dq0(c), dx0(r), dq1(c), dx1(r);
        for (bool with_u : {false, true}) {
          const IkResult a = with_u ? plain.solve(J, w, dx, u, dq0, dx0) : plain.solve(J, w, dx, dq0, dx0);
          const StepBounds wide{Eigen::VectorXd::Constant(c, -1e3), Eigen::VectorXd::Constant(c, 1e3)};
          for (const StepBounds* b : {static_cast<const StepBounds*>(nullptr), &wide}) {
            const PriorityResult p = levels.solve(J, w, dx, with_u ? u : Eigen::VectorXd(), b, dq1, dx1);
            EXPECT_TRUE(dq0 == dq1) << dq0.transpose() << " / " << dq1.transpose();
            EXPECT_TRUE(dx0 == dx1);
            EXPECT_EQ(a.rank, p.rank);
            EXPECT_EQ(a.ik_case, p.ik_case);
            EXPECT_EQ(a.clamped, p.clamped);
            EXPECT_EQ(p.saturated, 0);
            EXPECT_EQ(p.scale, 1.0);
          }
        }
      }
}

TEST(PrioritySolver, LevelsWithoutBoundsAreTheRecursivePrioritisedStep) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Index m = 4 + trial % 6, r = 3 + trial % 9;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = random_vector(rng, r, 0.2, 5.0), dx = random_vector(rng, r);
    std::vector<int> levels(static_cast<size_t>(r));
    for (auto& l : levels) l = 1 + static_cast<int>(rng() % 3);
    const Eigen::VectorXd u = trial % 2 ? random_vector(rng, m) : Eigen::VectorXd();
    PrioritySolver s(m, levels);
    Eigen::VectorXd dq(m), out(r);
    s.solve(J, w, dx, u, nullptr, dq, out);
    const Eigen::VectorXd ref = reference_step(J, w, dx, levels, u);
    EXPECT_LT((dq - ref).norm(), 1e-9 * (1 + ref.norm())) << "trial " << trial;
    EXPECT_LT((out - J * dq).norm(), 1e-12 * (1 + out.norm()));
  }
}

TEST(PrioritySolver, TwoLevelsAreTheRecursivePrioritisedStepAtEveryRankOfTheSecond) {
  // Two levels take the second on J_2 Z where that has full column rank:
  // the step, its rank and its case must not tell the paths apart.
  std::mt19937 rng(12);
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Index m = 3 + trial % 6, r1 = 1 + trial % 3, r2 = 1 + (trial / 3) % 8;
    Eigen::MatrixXd J = random_matrix(rng, r1 + r2, m);
    if (trial % 4 == 1) J.row(1) = 2.0 * J.row(0);                      // a level with a repeated row
    if (trial % 4 == 2) J.bottomRows(r2).col(0).setZero();              // J_2 Z may lose rank
    if (trial % 4 == 3) J.bottomRows(1) = J.row(0);                     // level 2 repeats level 1
    std::vector<int> levels(static_cast<size_t>(r1 + r2), 2);
    for (Eigen::Index i = 0; i < r1; ++i) levels[static_cast<size_t>(i)] = 1;
    const Eigen::VectorXd w = random_vector(rng, r1 + r2, 0.2, 5.0), dx = random_vector(rng, r1 + r2);
    const Eigen::VectorXd u = trial % 3 == 0 ? random_vector(rng, m) : Eigen::VectorXd();
    PrioritySolver s(m, levels);
    Eigen::VectorXd dq(m), out(r1 + r2);
    s.solve(J, w, dx, u, nullptr, dq, out);
    const Eigen::VectorXd ref = reference_step(J, w, dx, levels, u);
    EXPECT_LT((dq - ref).norm(), 1e-9 * (1 + ref.norm())) << "trial " << trial;
    const Eigen::MatrixXd j1 = J.topRows(r1), n1 = Eigen::MatrixXd::Identity(m, m) - pinv(j1) * j1;
    const Eigen::MatrixXd a2 = J.bottomRows(r2) * n1;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(a2);
    const auto& sv = svd.singularValues();
    Eigen::Index rank = 0;
    for (Eigen::Index i = 0; i < sv.size(); ++i) rank += sv[i] > std::max(1e-9 * sv[0], 1e-9);
    ASSERT_GE(s.levels().size(), 2u);
    EXPECT_EQ(s.levels()[1].rank, rank) << "trial " << trial;
    EXPECT_EQ(s.levels()[1].ik_case, classify(rank, r2, m)) << "trial " << trial;
  }
}

TEST(PrioritySolver, ALowerLevelNeverDisturbsAHigherOne) {
  // Level 1 alone and level 1 with levels below it, with the same bounds: J_1 dq is the same.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Index m = 5 + trial % 4, r1 = 2 + trial % 2, r2 = 4 + trial % 5;
    const Eigen::MatrixXd J = random_matrix(rng, r1 + r2, m);
    const Eigen::VectorXd w = random_vector(rng, r1 + r2, 0.5, 2.0), dx = random_vector(rng, r1 + r2);
    const StepBounds b = random_bounds(rng, m, trial % 3 == 0 ? 10.0 : 0.3);
    std::vector<int> two(static_cast<size_t>(r1 + r2), 2);
    std::fill(two.begin(), two.begin() + r1, 1);
    PrioritySolver both(m, two), top(m, std::vector<int>(static_cast<size_t>(r1), 1));
    Eigen::VectorXd dq(m), out(r1 + r2), dq1(m), out1(r1);
    const Eigen::VectorXd u = random_vector(rng, m);
    both.solve(J, w, dx, u, &b, dq, out);
    top.solve(J.topRows(r1), w.head(r1), dx.head(r1), Eigen::VectorXd(), &b, dq1, out1);
    EXPECT_TRUE(inside(dq, b)) << "trial " << trial;
    EXPECT_LT((J.topRows(r1) * dq - J.topRows(r1) * dq1).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(PrioritySolver, HardBoundsHoldOverRandomRequests) {
  std::mt19937 rng(4);
  int scaled = 0, saturated = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const Eigen::Index m = 2 + trial % 9, r = 1 + trial % 13;
    Eigen::MatrixXd J = random_matrix(rng, r, m);
    if (trial % 5 == 0 && r > 1) J.row(0) = J.row(r - 1);  // rank deficient
    const Eigen::VectorXd w = random_vector(rng, r, 1e-3, 1e3), dx = random_vector(rng, r, -2, 2);
    std::vector<int> levels(static_cast<size_t>(r));
    for (auto& l : levels) l = 1 + static_cast<int>(rng() % (1 + trial % 3));
    StepBounds b = random_bounds(rng, m, 0.5);
    if (trial % 7 == 0) b.lower[0] = 0.0;  // at a limit
    if (trial % 11 == 0) b.upper[m - 1] = kInf;
    SolverOptions o;
    o.decomposition = trial % 3 == 0 ? RankDecomposition::FullPivotingLU : RankDecomposition::ColumnPivotingQR;
    PrioritySolver s(m, levels, o, trial % 4 == 0 ? 1 : 0);
    Eigen::VectorXd dq(m), out(r);
    const Eigen::VectorXd u = trial % 2 ? random_vector(rng, m) : Eigen::VectorXd();
    const PriorityResult res = s.solve(J, w, dx, u, &b, dq, out);
    ASSERT_TRUE(dq.allFinite());
    EXPECT_TRUE(inside(dq, b)) << "trial " << trial << ": " << dq.transpose();
    EXPECT_LT((out - J * dq).norm(), 1e-12 * (1 + out.norm()));
    EXPECT_GE(res.scale, 0.0);
    EXPECT_LE(res.scale, 1.0);
    for (Eigen::Index j = 0; j < m; ++j) {
      if (s.saturated()[j] > 0) {
        EXPECT_NEAR(dq[j], b.upper[j], 1e-12);
      }
      if (s.saturated()[j] < 0) {
        EXPECT_NEAR(dq[j], b.lower[j], 1e-12);
      }
    }
    scaled += res.scale < 1.0;
    saturated += res.saturated > 0;
  }
  // The requests do reach the bounds (the test would pass vacuously otherwise).
  EXPECT_GT(scaled, 100);
  EXPECT_GT(saturated, 300);
}

TEST(PrioritySolver, HoldKeepsTheBoundsAndBendsInsteadOfScaling) {
  // Hold: every step within the bounds; held joints exactly at a bound; where
  // the unbounded step keeps the bounds it is the step; a redundant level with
  // joints to spare is met exactly, never scaled.
  std::mt19937 rng(13);
  int held = 0, met = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Index m = 3 + trial % 8, r = 1 + trial % 9;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = random_vector(rng, r, 0.1, 10.0), dx = random_vector(rng, r, -1, 1);
    std::vector<int> levels(static_cast<size_t>(r));
    for (auto& l : levels) l = 1 + static_cast<int>(rng() % (1 + trial % 3));
    const StepBounds b = random_bounds(rng, m, 0.4);
    const Eigen::VectorXd u = trial % 2 ? random_vector(rng, m) : Eigen::VectorXd();
    SolverOptions off, hold;
    off.limits = LimitMode::Off;
    hold.limits = LimitMode::Hold;
    PrioritySolver free(m, levels, off), s(m, levels, hold);
    Eigen::VectorXd dq(m), out(r), dq_free(m), out_free(r);
    free.solve(J, w, dx, u, &b, dq_free, out_free);
    const PriorityResult res = s.solve(J, w, dx, u, &b, dq, out);
    ASSERT_TRUE(dq.allFinite());
    EXPECT_TRUE(inside(dq, b)) << "trial " << trial;
    EXPECT_LT((out - J * dq).norm(), 1e-12 * (1 + out.norm()));
    EXPECT_EQ(res.saturated, s.saturated().cwiseAbs().sum());
    for (Eigen::Index j = 0; j < m; ++j) {
      if (s.saturated()[j] > 0) {
        EXPECT_NEAR(dq[j], b.upper[j], 1e-12);
      }
      if (s.saturated()[j] < 0) {
        EXPECT_NEAR(dq[j], b.lower[j], 1e-12);
      }
    }
    // The step is the hierarchy's on the free joints: J without the held
    // columns, dX* less the held moves; it leaves the held joints alone.
    Eigen::MatrixXd jf = J;
    Eigen::VectorXd held_move = Eigen::VectorXd::Zero(m), uf = u;
    for (Eigen::Index j = 0; j < m; ++j)
      if (s.saturated()[j]) {
        jf.col(j).setZero();
        held_move[j] = dq[j];
        if (uf.size()) uf[j] = 0.0;
      }
    PrioritySolver rest(m, levels, off);
    Eigen::VectorXd dq_rest(m), out_rest(r);
    rest.solve(jf, w, Eigen::VectorXd(dx - J * held_move), uf, nullptr, dq_rest, out_rest);
    for (Eigen::Index j = 0; j < m; ++j) {
      if (s.saturated()[j]) {
        EXPECT_LT(std::abs(dq_rest[j]), 1e-12) << "trial " << trial;
      }
    }
    EXPECT_LT((dq - held_move - dq_rest).cwiseAbs().maxCoeff(), 1e-9 * (1 + dq.norm())) << "trial " << trial;
    if (inside(dq_free, b)) {
      EXPECT_EQ(res.saturated, 0);
      EXPECT_TRUE(dq == dq_free) << "trial " << trial;
    }
    // One level of full row rank, the free joints still more than its rows: met exactly.
    const bool one_level = std::all_of(levels.begin(), levels.end(), [&](int l) { return l == levels[0]; });
    if (one_level && u.size() == 0 && r + res.saturated < m) {
      EXPECT_LT((out - dx).norm(), 1e-9 * (1 + dx.norm())) << "trial " << trial;
      ++met;
    }
    held += res.saturated > 0;
  }
  EXPECT_GT(held, 300);  // the bounds were reached
  EXPECT_GT(met, 100);
}

TEST(PrioritySolver, ARedundantTaskIsMetExactlyByTheOtherJointsWhenOneSaturates) {
  std::mt19937 rng(5);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Index m = 7, r = 3;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(r), dx = random_vector(rng, r);
    PrioritySolver s(m, std::vector<int>(r, 1));
    Eigen::VectorXd free(m), out(r), dq(m);
    s.solve(J, w, dx, Eigen::VectorXd(), nullptr, free, out);
    // Bound the largest joint of the free step to half of it; the others are unbounded.
    Eigen::Index j;
    free.cwiseAbs().maxCoeff(&j);
    StepBounds b{Eigen::VectorXd::Constant(m, -kInf), Eigen::VectorXd::Constant(m, kInf)};
    (free[j] > 0 ? b.upper[j] : b.lower[j]) = 0.5 * free[j];
    const PriorityResult res = s.solve(J, w, dx, Eigen::VectorXd(), &b, dq, out);
    EXPECT_TRUE(inside(dq, b));
    EXPECT_EQ(res.scale, 1.0);
    EXPECT_EQ(s.saturated()[j], free[j] > 0 ? 1 : -1);
    EXPECT_LT((J * dq - dx).norm(), 1e-9) << "trial " << trial;
    ++checked;
  }
  EXPECT_EQ(checked, 500);
}

TEST(PrioritySolver, AnUnreachableStepIsScaledNotBent) {
  // Level 1 of full row rank: the bounded step moves the task along dX*, by at
  // least the factor that scaling the free step would give.
  std::mt19937 rng(6);
  int scaled = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Index m = 3 + trial % 5, r = 2;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(r), dx = random_vector(rng, r, -3, 3);
    const StepBounds b = random_bounds(rng, m, 0.4);
    PrioritySolver s(m, std::vector<int>(r, 1));
    Eigen::VectorXd free(m), out(r), dq(m);
    s.solve(J, w, dx, Eigen::VectorXd(), nullptr, free, out);
    double uniform = 1.0;
    for (Eigen::Index k = 0; k < m; ++k) {
      if (free[k] > b.upper[k]) uniform = std::min(uniform, b.upper[k] / free[k]);
      if (free[k] < b.lower[k]) uniform = std::min(uniform, b.lower[k] / free[k]);
    }
    const PriorityResult res = s.solve(J, w, dx, Eigen::VectorXd(), &b, dq, out);
    EXPECT_TRUE(inside(dq, b));
    EXPECT_GE(res.scale, uniform - 1e-12) << "trial " << trial;
    EXPECT_LT((J * dq - res.scale * dx).norm(), 1e-9 * (1 + dx.norm())) << "trial " << trial;
    scaled += res.scale < 1.0;
  }
  EXPECT_GT(scaled, 100);
}

TEST(PrioritySolver, ClampClipsTheFinishedUnboundedStep) {
  // Off and then each joint clipped, at one and two levels, with and without
  // a norm bound; the result says when the norm bound scaled the step.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 400; ++trial) {
    const Eigen::Index m = 6, r = 4;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(r), dx = random_vector(rng, r);
    const StepBounds b = random_bounds(rng, m, 0.3);
    const std::vector<int> levels = trial % 2 ? std::vector<int>{1, 1, 2, 2} : std::vector<int>{1, 1, 1, 1};
    SolverOptions off, clamp;
    off.limits = LimitMode::Off;
    clamp.limits = LimitMode::Clamp;
    off.max_step_norm = clamp.max_step_norm = trial % 4 < 2 ? kInf : 0.2;
    PrioritySolver a(m, levels, off), c(m, levels, clamp);
    Eigen::VectorXd dqa(m), dqc(m), out(r);
    const PriorityResult ra = a.solve(J, w, dx, Eigen::VectorXd(), &b, dqa, out);
    const PriorityResult rc = c.solve(J, w, dx, Eigen::VectorXd(), &b, dqc, out);
    for (Eigen::Index k = 0; k < m; ++k) EXPECT_EQ(dqc[k], std::clamp(dqa[k], b.lower[k], b.upper[k]));
    EXPECT_LT((out - J * dqc).norm(), 1e-12);
    EXPECT_EQ(rc.clamped, ra.clamped) << "trial " << trial;
    EXPECT_EQ(rc.step_scale, ra.step_scale) << "trial " << trial;
    if (trial % 4 >= 2) {
      EXPECT_LE(dqc.norm(), 0.2 * (1 + 1e-12));
    }
  }
}

TEST(PrioritySolver, TheNullSpaceVectorAtItsLevelLeavesTheLevelsAboveAlone) {
  std::mt19937 rng(8);
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Index m = 8, r = 6;
    const Eigen::MatrixXd J = random_matrix(rng, r, m);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(r), dx = random_vector(rng, r), u = random_vector(rng, m);
    const std::vector<int> levels = {1, 1, 1, 3, 3, 3};
    PrioritySolver mid(m, levels, {}, 2), none(m, levels);
    Eigen::VectorXd dqm(m), dqn(m), out(r);
    mid.solve(J, w, dx, u, nullptr, dqm, out);
    none.solve(J, w, dx, Eigen::VectorXd(), nullptr, dqn, out);
    EXPECT_LT((J.topRows(3) * (dqm - dqn)).norm(), 1e-9);
    // Level 2 is u: levels 1 and 2 together take 3 + 5 of 8 directions; level 3
    // keeps none, so the step is level 1's plus u projected.
    ASSERT_EQ(mid.num_levels(), 3);
    EXPECT_TRUE(mid.levels()[1].null_space_vector);
    EXPECT_EQ(mid.levels()[2].rank, 0);
    const Eigen::MatrixXd n1 = Eigen::MatrixXd::Identity(m, m) - pinv(J.topRows(3)) * J.topRows(3);
    const Eigen::VectorXd ref = pinv(J.topRows(3)) * dx.head(3) + n1 * u;
    EXPECT_LT((dqm - ref).norm(), 1e-9);
  }
}

TEST(PrioritySolver, StepBoundsKeepStandingStillAllowed) {
  Chain chain = test::planar_arm(3);
  std::vector<LinkSpec> links = chain.links();
  links[0].limits = JointLimits{-1.0, 1.0, 2.0};
  links[1].limits = JointLimits{-0.5, 0.5};
  Chain limited(links);
  StepBounds b;
  step_bounds(limited, Eigen::Vector3d(0.2, 0.7, 5.0), 0.1, b);
  EXPECT_DOUBLE_EQ(b.lower[0], -0.2);  // velocity 2 x 0.1
  EXPECT_DOUBLE_EQ(b.upper[0], 0.2);
  EXPECT_DOUBLE_EQ(b.lower[1], -1.2);  // beyond its upper limit: may go back, not farther
  EXPECT_EQ(b.upper[1], 0.0);
  EXPECT_EQ(b.lower[2], -kInf);
  EXPECT_EQ(b.upper[2], kInf);
  step_bounds(limited, Eigen::Vector3d(0.2, 0.7, 5.0), kInf, b);
  EXPECT_DOUBLE_EQ(b.lower[0], -1.2);
  EXPECT_DOUBLE_EQ(b.upper[0], 0.8);
}

TEST(PrioritySolver, ASaturatingStepOverLevelsAllocatesNothing) {
  if (!test::allocation_counting_available()) GTEST_SKIP() << "allocations are not countable here";
  VirtualArms arms(test::paper_arm(), test::paper_points(5), Task::planar_xy());
  const Eigen::Index m = arms.dof(), r = arms.rows();
  KinematicsData data(arms);
  std::mt19937 rng(9);
  compute_kinematics(arms, test::random_q(rng, m, 0.8), data);
  std::vector<int> levels(static_cast<size_t>(r), 2);
  levels[static_cast<size_t>(r - 2)] = levels[static_cast<size_t>(r - 1)] = 1;  // the end-point first
  for (LimitMode mode : {LimitMode::Hard, LimitMode::Hold, LimitMode::Clamp})
    for (bool with_u : {true, false}) {
      SolverOptions o;
      o.limits = mode;
      PrioritySolver s(m, levels, o);
      const Eigen::VectorXd w = Eigen::VectorXd::Ones(r), dx = random_vector(rng, r, -0.5, 0.5);
      const Eigen::VectorXd u = with_u ? random_vector(rng, m) : Eigen::VectorXd();
      StepBounds b = random_bounds(rng, m, 0.05);
      const StepBounds wide{Eigen::VectorXd::Constant(m, -1e3), Eigen::VectorXd::Constant(m, 1e3)};
      Eigen::VectorXd dq(m), out(r);
      s.solve(data.jacobian, w, dx, u, &b, dq, out);
      s.solve(data.jacobian, w, dx, u, &wide, dq, out);
      test::AllocationCounter counter;
      for (int i = 0; i < 20; ++i) s.solve(data.jacobian, w, dx, u, i % 2 ? &b : &wide, dq, out);
      EXPECT_EQ(counter.count(), 0u);
      s.solve(data.jacobian, w, dx, u, &b, dq, out);
      EXPECT_GT(s.saturated().cwiseAbs().sum(), 0);  // the bounds were reached
    }
}

}  // namespace
}  // namespace varm
