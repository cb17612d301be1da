#pragma once
// Arms shared by the tests: the paper's five-link arm (Table 1), the seven-link
// arm of Fig. 3, and random planar and spatial chains.

#include <random>
#include <vector>

#include "varm/model/chain.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::test {

/// Every rank-revealing decomposition the solver offers.
inline constexpr RankDecomposition kAllDecompositions[] = {
    RankDecomposition::ColumnPivotingQR, RankDecomposition::FullPivotingLU, RankDecomposition::Svd};

/// Table 1: five links of 0.4 m, 0.5 kg, com 0.2 m, inertia 0.0067 kg m^2.
Chain paper_arm();
/// The nine virtual points of Fig. 4a / 6: the middle of every link and every
/// joint but the first.
std::vector<PointSpec> paper_points(int links = 5);
/// A planar arm of `links` identical links of length `length`.
Chain planar_arm(int links, double length = 0.4);

/// A random chain of `links` links: planar (revolute about z) or spatial
/// (random axes, origins, revolute and prismatic joints).
Chain random_chain(std::mt19937& rng, int links, bool planar);
/// Random points on joints, link fractions and offsets.
std::vector<PointSpec> random_points(std::mt19937& rng, int links, int count, bool planar);
Eigen::VectorXd random_q(std::mt19937& rng, int n, double scale = 1.5);

/// A Panda-like 7-DoF chain (kinematics and limits only, no masses) from the
/// modified DH table of robots/README.md: origin_i = Tx(a_{i-1}) Rx(alpha_{i-1})
/// Tz(d_i), every link of zero length (links 1 and 5 have zero-length
/// segments), tip = flange * Rz(-pi/4) * Tz(0.1034), the flange at Tz(0.107).
Chain panda_like_chain();

}  // namespace varm::test

namespace varm::test {

/// The Panda-like 7-DoF arm for dynamics and benchmarks (tests/support/panda_params.hpp):
/// zero-length links, origin_i = Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), joints about z,
/// tip = Tz(0.107) Rz(-pi/4) Tz(0.1034) (panda_hand_tcp), inertias and limits of
/// robots/panda.urdf.
Chain panda_chain();
/// 14 virtual points on the Panda-like arm, 15 with the end-point that
/// VirtualArms appends: joints 2..7, the middle of every link, a quarter of link 3.
std::vector<PointSpec> panda_points();
/// A configuration inside the Panda's joint limits.
Eigen::VectorXd panda_random_q(std::mt19937& rng);

}  // namespace varm::test
