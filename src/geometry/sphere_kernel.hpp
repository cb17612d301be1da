#pragma once
// The float model and the kernels of SphereChecker (sphere_check.hpp), kept
// free of Eigen and of every other header with inline code: the AVX2 kernel's
// translation unit (sphere_kernel_avx2.cpp, compiled with -mavx2 -mfma) must
// not emit an inline function that the linker could pick for the portable
// code. Plain data only: the checker owns the arrays the pointers point into.

#include <cstdint>

namespace varm::detail {

/// Joint k in float, in frames F'_k = F_k B_k turned so that a revolute
/// joint's axis is z (B_k a rotation taking z to the axis; identity for a
/// prismatic joint): F'_k = F'_{k-1} * T'_k * Rz(q_k), or * Translation(q_k
/// pa) for a prismatic joint, T'_k = B_{k-1}^T T_k B_k (B_{-1} = identity,
/// the base folded into T_0). A row-major; the spheres of link k are given in F'_k.
struct SkJoint {
  int prismatic = 0;
  float t[3] = {0, 0, 0};  ///< translation of T'_k
  float A[9] = {0};        ///< rotation of T'_k
  float pa[3] = {0, 0, 0}; ///< prismatic: the slide direction A a
  /// A is a signed permutation (to 1e-12; URDF rpy in multiples of pi/2):
  /// column c of A is sign[c] e_perm[c], and R A needs no arithmetic.
  int is_perm = 0;
  int perm[3] = {0, 1, 2};
  float sign[3] = {1, 1, 1};
};

enum SkKind : int { kSkSphere = 0, kSkBox, kSkCapsule, kSkCylinder, kSkPlane };

/// One obstacle in float. bound: a sphere around it (centre, radius; unused
/// for a plane). p: sphere (c, R); box (c, the three axes as rows, half
/// sizes); capsule (a, d = b - a, 1/|d|^2 or 0, R); cylinder (c, unit axis,
/// R, half length); plane (unit n, offset: solid n.x <= offset).
struct SkShape {
  int kind = kSkSphere;
  float bound[4] = {0, 0, 0, 0};
  float p[16] = {0};
};

/// Link pair (a < b) checked for self-collision: its sphere pairs are
/// sphere_pairs[2 begin .. 2 end).
struct SkLinkPair {
  int a = 0, b = 0, begin = 0, end = 0;
};

/// Spheres + links the kernels have room for (their workspace is on the stack).
constexpr int kSkMaxItems = 512;

struct SkModel {
  int dof = 0;
  const SkJoint* joints = nullptr;
  const int* link_begin = nullptr;  ///< dof + 1: link k's spheres [link_begin[k], link_begin[k+1])
  const float* local = nullptr;     ///< 3 per sphere: centre in F_k
  /// Radii per call (SphereChecker::Impl::radii): the full margin for a
  /// configuration, link k's margin m_k in a motion (sphere_check.hpp).
  const float* r_obs = nullptr;     ///< per sphere: radius + margin + eps (against shapes)
  const float* r_self = nullptr;    ///< per sphere: radius + eps (pairs; the margin is the pair's)
  const float* bound = nullptr;     ///< 5 per link: centre in F_k, radius over r_obs, over r_self
  /// Per link pair (link_pairs' order), per call: the margin of its sphere
  /// pairs (a pair meets when its distance is <= r_self + r_self + this).
  const float* pair_margin = nullptr;
  int n_shapes = 0;
  const SkShape* shapes = nullptr;
  const SkLinkPair* link_pairs = nullptr;  ///< sorted by b: link k's pairs with earlier links
  const int* pairs_of_link = nullptr;      ///< dof + 1: link_pairs [pairs_of_link[k], pairs_of_link[k+1])
  const int* sphere_pairs = nullptr;       ///< 2 per sphere pair (sphere indices)
};

/// The lanes (configurations) that collide, as bits, among `live`.
/// q: dof x W floats, joint-major (q[k * W + lane]), revolute values in
/// [-pi, pi] (about; the reduction is the caller's), finite. stop_any: return
/// at the first lane that collides (a motion), else when every live lane has.
/// Allocate nothing.
std::uint32_t sphere_kernel_scalar(const SkModel& model, const float* q, std::uint32_t live, bool stop_any);  // W = 1
std::uint32_t sphere_kernel_avx2(const SkModel& model, const float* q, std::uint32_t live, bool stop_any);    // W = 8

}  // namespace varm::detail
