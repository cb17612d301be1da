// The solver at and near singular configurations (arm stretched, folded back,
// points that coincide), through the public API only: VirtualArms,
// compute_kinematics and VirtualArmSolver.
//
// What is tested, for every decomposition:
//  * The step and the resulting displacement are finite.
//  * The step is bounded by the reported rank: with B = W^1/2 J and p the rank
//    the solver reports,  |dq| <= K |W^1/2 dX*| / sigma_p(B).  This is the
//    bound of the minimum-norm weighted least-squares step restricted to rank p
//    (K = 1 for the truncated SVD). A rank-revealing QR or LU truncates a
//    little differently from the SVD: its kept block R11 satisfies
//    sigma_min(R11) >= sigma_p / f with f a small factor for these sizes, so K
//    = 10 here. Because the solver counts a direction only when its pivot is
//    above rank_tolerance times the largest one, this also bounds every step
//    by  |dq| <= K |W^1/2 dX*| / (rank_tolerance sigma_1(B))  — finite, but
//    large when the arm is just outside the tolerance of a singularity.
//  * The resulting displacement never exceeds the desired one in the W norm:
//    |W^1/2 dX| <= |W^1/2 dX*| (eq. 14 is a W-orthogonal projection).
//  * Continuity away from rank changes: the step of eq. (11)-(13) for the
//    factorisation J~ = Ja Jb is dq = (W^1/2 J~)^+ W^1/2 dX*, and for two
//    samples a, b of equal rank Wedin's theorem gives
//      |dq_a - dq_b| <= 2 |B_a^+| |B_b^+| |B_a - B_b| |W^1/2 dX*|,  B = W^1/2 J~,
//    so the step changes by no more than J does, times the squared bound
//    above. Where the rank changes the step may jump (that is the singularity).

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/SVD>

#include "support/sample_arms.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

const char* name(RankDecomposition d) {
  switch (d) {
    case RankDecomposition::ColumnPivotingQR: return "qr";
    case RankDecomposition::FullPivotingLU: return "lu";
    case RankDecomposition::Svd: return "svd";
  }
  return "?";
}

constexpr double kTolerance = SolverOptions{}.rank_tolerance;
constexpr double kRankRevealingFactor = 10.0;  // K above

double sigma(const Eigen::MatrixXd& m, Eigen::Index i) {
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(m).singularValues();
  return i < s.size() ? s[i] : 0.0;
}

// One solve and what the properties above need.
struct Sample {
  double angle = 0;
  Eigen::VectorXd dq, dx;
  Eigen::Index rank = 0;
  IkCase ik_case = IkCase::Singular;
  bool clamped = false;
  double step_scale = 1.0;
  Eigen::MatrixXd J;       // the Jacobian
  Eigen::MatrixXd B;       // W^1/2 Ja Jb, the factorisation the step uses
  double sigma_p_J = 0;    // sigma_p(W^1/2 J), p = rank
  double sigma_p_B = 0;    // sigma_p(B) = 1 / |B^+|
  double sigma_1 = 0;      // sigma_1(W^1/2 J)
};

class Sweeper {
 public:
  Sweeper(VirtualArms arms, RankDecomposition d) : Sweeper(std::move(arms), options(d)) {}
  Sweeper(VirtualArms arms, const SolverOptions& o)
      : arms_(std::move(arms)), data_(arms_), solver_(arms_.rows(), arms_.dof(), o) {}
  static SolverOptions options(RankDecomposition d) {
    SolverOptions o;
    o.decomposition = d;
    return o;
  }

  const VirtualArms& arms() const { return arms_; }

  Sample at(const Eigen::VectorXd& q, const Eigen::VectorXd& w, const Eigen::VectorXd& dx_star,
            double angle = 0) {
    compute_kinematics(arms_, q, data_);
    Sample s;
    s.angle = angle;
    s.dq.resize(arms_.dof());
    s.dx.resize(arms_.rows());
    const IkResult r = solver_.solve(data_.jacobian, w, dx_star, s.dq, s.dx);
    s.rank = r.rank;
    s.ik_case = r.ik_case;
    s.clamped = r.clamped;
    s.step_scale = r.step_scale;
    s.J = data_.jacobian;
    const Eigen::VectorXd sw = w.cwiseSqrt();
    const Eigen::MatrixXd ja = solver_.ja(), jb = solver_.jb();
    s.B = sw.asDiagonal() * (ja * jb);
    const Eigen::MatrixXd wj = sw.asDiagonal() * s.J;
    s.sigma_1 = sigma(wj, 0);
    if (s.rank > 0) {
      s.sigma_p_J = sigma(wj, s.rank - 1);
      s.sigma_p_B = sigma(s.B, s.rank - 1);
    }
    return s;
  }

 private:
  VirtualArms arms_;
  KinematicsData data_;
  VirtualArmSolver solver_;
};

// Finite, bounded by the reported rank, no growth of the displacement.
void expect_bounded(const Sample& s, const Eigen::VectorXd& w, const Eigen::VectorXd& dx_star,
                    const char* what) {
  SCOPED_TRACE(::testing::Message() << what << " at angle " << s.angle << ", rank " << s.rank);
  ASSERT_TRUE(s.dq.allFinite());
  ASSERT_TRUE(s.dx.allFinite());
  const double rhs = w.cwiseSqrt().cwiseProduct(dx_star).norm();
  // Rounding: the step is computed to a relative accuracy of about
  // eps * sigma_1 / sigma_p, which is 1e-8 just above the rank tolerance.
  const double conditioning = s.rank > 0 ? s.sigma_1 / s.sigma_p_J : 1.0;
  EXPECT_LE(w.cwiseSqrt().cwiseProduct(s.dx).norm(), rhs * (1 + 1e-9 + 1e-14 * conditioning) + 1e-15);
  if (s.rank == 0) {
    EXPECT_EQ(s.dq.norm(), 0.0);
    return;
  }
  EXPECT_GT(s.sigma_p_J, 0.0);
  EXPECT_LE(s.dq.norm(), kRankRevealingFactor * rhs / s.sigma_p_J);
  // The documented consequence of the relative rank tolerance.
  EXPECT_LE(s.dq.norm(), kRankRevealingFactor * rhs / (kTolerance * s.sigma_1));
}

// Wedin's bound between neighbours of equal rank (see the top of the file).
void expect_continuous(const std::vector<Sample>& sweep, const Eigen::VectorXd& w,
                       const Eigen::VectorXd& dx_star, const char* what) {
  const double rhs = w.cwiseSqrt().cwiseProduct(dx_star).norm();
  int compared = 0;
  for (size_t i = 1; i < sweep.size(); ++i) {
    const Sample& a = sweep[i - 1];
    const Sample& b = sweep[i];
    if (a.rank != b.rank || a.rank == 0) continue;
    ++compared;
    const double bound = 2.0 / (a.sigma_p_B * b.sigma_p_B) * sigma(a.B - b.B, 0) * rhs;
    const double rounding = 1e-7 * (a.dq.norm() + b.dq.norm()) + 1e-12;
    EXPECT_LE((a.dq - b.dq).norm(), bound + rounding)
        << what << " between angles " << a.angle << " and " << b.angle << ", rank " << a.rank;
  }
  EXPECT_GT(compared, static_cast<int>(sweep.size()) / 2) << what;
}

// Angles c + t for t on a uniform grid, plus t = +-10^-k approaching c, plus c.
std::vector<double> sweep_angles(double c, double half_width, int uniform) {
  std::vector<double> t;
  for (int i = 0; i <= uniform; ++i) t.push_back(-half_width + 2 * half_width * i / uniform);
  for (int k = 2; k <= 14; ++k) {
    t.push_back(std::pow(10.0, -k));
    t.push_back(-std::pow(10.0, -k));
  }
  t.push_back(0.0);
  std::sort(t.begin(), t.end());
  for (double& x : t) x += c;
  return t;
}

// Three links, only the end-point, task [x, y]: stretched along x at q = 0,
// where J (2 x 3) loses a rank. Joint 2 sweeps through the singular value 0.
TEST(Singularities, StretchedArmStepIsBoundedAndContinuousAwayFromTheRankDrop) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    Sweeper sw(VirtualArms(test::planar_arm(3, 0.4), {}, Task::planar_xy()), d);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
    // Radial (the lost direction) and tangential (still reachable) goals.
    for (const Eigen::Vector2d& dx_star : {Eigen::Vector2d(0.01, 0.0), Eigen::Vector2d(0.0, 0.01),
                                          Eigen::Vector2d(0.01, 0.01)}) {
      std::vector<Sample> sweep;
      for (double a : sweep_angles(0.0, 0.3, 120)) {
        Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
        q[1] = a;
        sweep.push_back(sw.at(q, w, dx_star, a));
        expect_bounded(sweep.back(), w, dx_star, "stretched");
      }
      expect_continuous(sweep, w, dx_star, "stretched");
      // Exactly stretched: rank 1, the singular case; bent: rank 2, redundant.
      for (const Sample& s : sweep) {
        if (s.angle == 0.0) {
          EXPECT_EQ(s.rank, 1);
          EXPECT_EQ(s.ik_case, IkCase::Singular);
        } else if (std::abs(s.angle) >= 1e-6) {
          EXPECT_EQ(s.rank, 2) << s.angle;
          EXPECT_EQ(s.ik_case, IkCase::Redundant);
        }
      }
      // A tangential goal stays reachable through the singularity: its step
      // does not grow like 1 / sigma_2 but stays of the size it has away from it.
      if (dx_star.x() == 0.0) {
        const double away = std::max(sweep.front().dq.norm(), sweep.back().dq.norm());
        for (const Sample& s : sweep) EXPECT_LT(s.dq.norm(), 5 * away) << s.angle;
      }
    }
  }
}

// Three links folded back: joint 2 at pi lays link 2 back along link 1 (joint 3
// on the base) and joint 3 at pi brings link 3 forward again, so the end-point
// sits on the point on joint 2: every column of J (4 x 3) is then along the
// same direction and the rank drops from 3 to 1. Joint 2 sweeps through pi.
TEST(Singularities, FoldedBackArmStepIsBoundedAndContinuousAwayFromTheRankDrop) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    Sweeper sw(VirtualArms(test::planar_arm(3, 0.4), {PointSpec::on_joint(2)}, Task::planar_xy()),
               d);
    const Eigen::VectorXd w = (Eigen::VectorXd(4) << 1.0, 1.0, 5.0, 5.0).finished();
    const Eigen::VectorXd dx_star = (Eigen::VectorXd(4) << 0.0, 0.0, 0.01, -0.02).finished();
    std::vector<Sample> sweep;
    for (double a : sweep_angles(EIGEN_PI, 0.3, 120)) {
      Eigen::VectorXd q(3);
      q << 0.4, a, EIGEN_PI;
      sweep.push_back(sw.at(q, w, dx_star, a));
      expect_bounded(sweep.back(), w, dx_star, "folded");
    }
    expect_continuous(sweep, w, dx_star, "folded");
  }
}

// Points that coincide: {joint: 3} and the end of link 2 are the same point,
// so J has two equal row blocks and is singular in every configuration
// (rank 4 < min(6, 5)). With conflicting desired displacements the point goes
// to their weighted mean, in every pose of a sweep of joint 1 through a full turn.
TEST(Singularities, CoincidingPointsMoveToTheWeightedMeanOfTheirGoals) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    Sweeper sw(VirtualArms(test::planar_arm(5, 0.4),
                           {PointSpec::on_joint(3), PointSpec::on_link(2, 1.0)}, Task::planar_xy()),
               d);
    Eigen::VectorXd w(6), dx_star(6);
    w << 1, 1, 3, 3, 1, 1;
    dx_star << 0.02, 0.0, -0.02, 0.01, 0.005, -0.005;
    const Eigen::Vector2d mean = (1 * dx_star.segment<2>(0) + 3 * dx_star.segment<2>(2)) / 4;
    std::vector<Sample> sweep;
    for (int i = 0; i <= 72; ++i) {
      const double a = -EIGEN_PI + 2 * EIGEN_PI * i / 72;
      Eigen::VectorXd q(5);
      q << a, 0.7, -0.4, 0.5, 0.3;
      sweep.push_back(sw.at(q, w, dx_star, a));
      const Sample& s = sweep.back();
      expect_bounded(s, w, dx_star, "coinciding");
      EXPECT_EQ(s.rank, 4) << a;
      EXPECT_EQ(s.ik_case, IkCase::Singular) << a;
      // Both copies move alike, to the weighted mean; the end-point (3 joints
      // of its own for 2 coordinates) gets its full displacement.
      EXPECT_LT((s.dx.segment<2>(0) - mean).norm(), 1e-9) << a;
      EXPECT_LT((s.dx.segment<2>(2) - mean).norm(), 1e-9) << a;
      EXPECT_LT((s.dx.segment<2>(4) - dx_star.segment<2>(4)).norm(), 1e-9) << a;
    }
    expect_continuous(sweep, w, dx_star, "coinciding");
  }
}

// A virtual point that shrinks onto the base ({link: 1, at: f}, f -> 0) of a
// three-link arm whose end-point holds still: the point's rows of J (only
// joint 1 moves it) shrink with f and give J its third rank, until the rank
// tolerance drops them. The step for the point's goal grows like 1/f, stays
// within the bound, and is finite and small once the rows are dropped.
TEST(Singularities, PointApproachingTheBaseKeepsTheStepWithinTheToleranceBound) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    for (int k = 0; k <= 15; ++k) {
      const double f = std::pow(10.0, -k);
      Sweeper sw(VirtualArms(test::planar_arm(3, 0.4), {PointSpec::on_link(1, f)},
                             Task::planar_xy()),
                 d);
      const Eigen::VectorXd w = Eigen::VectorXd::Ones(4);
      const Eigen::VectorXd dx_star = (Eigen::VectorXd(4) << 0.01, 0.01, 0.0, 0.0).finished();
      const Eigen::Vector3d q(0.3, 0.6, -0.5);
      const Sample s = sw.at(q, w, dx_star, f);
      expect_bounded(s, w, dx_star, "point near the base");
      if (s.rank < 3) {
        EXPECT_LT(s.dq.norm(), 1.0) << f;
      }
    }
  }
}

// max_step_norm scales a step that is too long down to that norm: every step
// of a sweep through the stretched singularity is then within it, in the
// direction of the step of eq. (11)-(13), with dX = J dtheta still; shorter
// steps are untouched. The clamp is a projection onto a ball (1-Lipschitz), so
// the clamped steps keep the continuity bound of the unclamped ones.
TEST(Singularities, MaxStepNormBoundsEveryStepAndKeepsItsDirection) {
  constexpr double kMax = 0.2;
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    const VirtualArms arms(test::planar_arm(3, 0.4), {}, Task::planar_xy());
    SolverOptions clamped = Sweeper::options(d);
    clamped.max_step_norm = kMax;
    Sweeper free_sw(arms, d), clamp_sw(arms, clamped);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
    const Eigen::Vector2d dx_star(0.01, 0.002);
    std::vector<Sample> sweep;
    int n_clamped = 0, n_free = 0;
    for (double a : sweep_angles(0.0, 0.3, 120)) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
      q[1] = a;
      const Sample f = free_sw.at(q, w, dx_star, a);
      sweep.push_back(clamp_sw.at(q, w, dx_star, a));
      const Sample& c = sweep.back();
      SCOPED_TRACE(::testing::Message() << "angle " << a);
      ASSERT_TRUE(c.dq.allFinite());
      EXPECT_EQ(c.rank, f.rank);
      EXPECT_FALSE(f.clamped);
      EXPECT_LE(c.dq.norm(), kMax * (1 + 1e-12));
      EXPECT_LT((c.J * c.dq - c.dx).norm(), 1e-12 * (1 + c.dq.norm()));
      if (f.dq.norm() > kMax) {
        ++n_clamped;
        EXPECT_TRUE(c.clamped);
        EXPECT_NEAR(c.step_scale, kMax / f.dq.norm(), 1e-12 * c.step_scale);
        EXPECT_LT((c.dq - f.dq * (kMax / f.dq.norm())).norm(), 1e-9 * kMax);
      } else {
        ++n_free;
        EXPECT_FALSE(c.clamped);
        EXPECT_EQ(c.step_scale, 1.0);
        EXPECT_LT((c.dq - f.dq).norm(), 1e-15 + 1e-12 * f.dq.norm());
      }
    }
    // The sweep has both kinds of step, so both branches above were tested.
    EXPECT_GT(n_clamped, 0);
    EXPECT_GT(n_free, 0);
    expect_continuous(sweep, w, dx_star, "clamped");
  }
}

// The relative tolerance alone cannot tell a tiny Jacobian from a singular
// one: for an arm of 1e-11 m links every pivot is tiny but none is small
// relative to the largest, and the step to move the end-point 1 cm is 1e9 rad.
// The absolute tolerance (1e-9 m/rad by default) treats it as rank 0.
TEST(Singularities, AbsoluteToleranceTreatsATinyJacobianAsRankZero) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    const VirtualArms arms(test::planar_arm(3, 1e-11), {}, Task::planar_xy());
    SolverOptions relative_only = Sweeper::options(d);
    relative_only.absolute_tolerance = 0.0;
    Sweeper with_abs(arms, d), without_abs(arms, relative_only);
    const Eigen::VectorXd w = Eigen::VectorXd::Ones(2);
    const Eigen::Vector2d dx_star(0.01, 0.0);
    const Eigen::Vector3d q(0.3, 0.5, -0.4);
    const Sample s = with_abs.at(q, w, dx_star);
    expect_bounded(s, w, dx_star, "tiny arm");
    EXPECT_EQ(s.rank, 0);
    EXPECT_EQ(s.ik_case, IkCase::Singular);
    EXPECT_EQ(s.dq.norm(), 0.0);
    const Sample r = without_abs.at(q, w, dx_star);
    EXPECT_EQ(r.rank, 2);
    EXPECT_GT(r.dq.norm(), 1e8);
  }
}

// Eq. (11) does not change when W is scaled, dXb = (Ja^T cW Ja)^-1 Ja^T cW dX*,
// so neither may the rank nor the step, absolute tolerance included: through
// the stretched singularity (where the smallest pivot of W^1/2 J goes to 0
// like the angle), weights scaled by 1e-8 and by 1e8 give the same rank and
// the same step.
TEST(Singularities, ScalingTheWeightsChangesNeitherRankNorStep) {
  for (RankDecomposition d : test::kAllDecompositions) {
    SCOPED_TRACE(name(d));
    Sweeper sw(VirtualArms(test::planar_arm(3, 0.4), {}, Task::planar_xy()), d);
    const Eigen::VectorXd w = Eigen::Vector2d(2.0, 0.5);
    const Eigen::VectorXd dx_star = Eigen::Vector2d(0.004, -0.01);
    for (double a : sweep_angles(0.0, 0.3, 30)) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
      q[1] = a;
      const Sample base = sw.at(q, w, dx_star, a);
      for (double c : {1e-8, 1e8}) {
        const Sample scaled = sw.at(q, c * w, dx_star, a);
        EXPECT_EQ(scaled.rank, base.rank) << a << " c " << c;
        const double conditioning = base.rank > 0 ? base.sigma_1 / base.sigma_p_J : 1.0;
        EXPECT_LE((scaled.dq - base.dq).norm(), 1e-13 * conditioning * (1 + base.dq.norm()))
            << a << " c " << c;
      }
    }
  }
}

}  // namespace
}  // namespace varm
