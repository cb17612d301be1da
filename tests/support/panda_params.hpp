#pragma once
// The Panda-like arm's parameters, shared by panda_chain() (sample_arms.hpp)
// and panda_kdl_chain() (kdl_chain.hpp), so that tests and benchmarks build
// varm's chain and KDL's chain from the same numbers in two independent ways.
//
// Kinematics: the modified (Craig) DH table of robots/README.md (Franka Emika,
// "Robot and interface specifications"): joint i's origin is
// Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), then Rz(q_i); the flange is Tz(0.107)
// beyond link 7, the tip (panda_hand_tcp) flange * Rz(-pi/4) * Tz(0.1034).
// Dynamics: masses, centres of mass and inertias (about the centre of mass, in
// link i's frame) copied from robots/panda.urdf, which takes them from Gaz et
// al., IEEE RA-L 4(4) 2019, as transcribed in MuJoCo Menagerie (approximate).

namespace varm::test::panda {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr int kDof = 7;
inline constexpr double a[kDof] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};  ///< a_{i-1}
inline constexpr double d[kDof] = {0.333, 0, 0.316, 0, 0.384, 0, 0};     ///< d_i
inline constexpr double alpha[kDof] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
inline constexpr double flange_d = 0.107;
inline constexpr double tcp_yaw = -kPi / 4;
inline constexpr double tcp_d = 0.1034;
/// Joint limits (rad) of robots/panda.urdf.
inline constexpr double lower[kDof] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
inline constexpr double upper[kDof] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};

struct Inertial {
  double mass;
  double com[3];
  double ixx, ixy, ixz, iyy, iyz, izz;
};

/// panda_link1..panda_link7 of robots/panda.urdf.
inline constexpr Inertial links[kDof] = {
    {4.970684, {0.003875, 0.002081, -0.04762}, 0.70337, -0.000139, 0.006772, 0.70661, 0.019169, 0.009117},
    {0.646926, {-0.003141, -0.02872, 0.003495}, 0.007962, -0.003925, 0.010254, 0.02811, 0.000704, 0.025995},
    {3.228604, {0.027518, 0.039252, -0.066502}, 0.037242, -0.004761, -0.011396, 0.036155, -0.012805, 0.01083},
    {3.587895, {-0.05317, 0.104419, 0.027454}, 0.025853, 0.007796, -0.001332, 0.019552, 0.008641, 0.028323},
    {1.225946, {-0.011953, 0.041065, -0.038437}, 0.035549, -0.002117, -0.004037, 0.029474, 0.000229, 0.008627},
    {1.666555, {0.060149, -0.014117, -0.010517}, 0.001964, 0.000109, -0.001158, 0.004354, 0.000341, 0.005433},
    {0.735522, {0.010517, -0.004252, 0.061597}, 0.012516, -0.000428, -0.001196, 0.010027, -0.000741, 0.004815},
};

}  // namespace varm::test::panda
