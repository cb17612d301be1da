#pragma once
// The Panda of robots/panda.urdf (panda_link0 to panda_hand_tcp) as a hand-made
// sphere model (about 20 spheres along its link segments and across the hand),
// for the sphere checker's tests and benchmarks. Not conservative for the real
// robot's meshes: both sides of every comparison use this same model.

#include <string>
#include <vector>

#include "varm/geometry/arm_collision.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/model/chain.hpp"

namespace varm::test {

inline Chain panda_urdf_chain() {
  return io::load_urdf(std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf", "panda_link0", "panda_hand_tcp").chain();
}

/// Spheres every ~0.1 m along each link's segment (F_k's origin to
/// Chain::segment_end(k)), one below joint 1 for link 1; link 7 from 0.07 m
/// beyond its origin to the TCP and the hand (three spheres across it).
/// Ignored, as in an SRDF: links 2 and 4 (1-based), which always overlap at
/// the elbow, and links 4 and 5 against 7, always within 4 cm across link 6.
inline ArmCollisionModel panda_sphere_model(const Chain& chain) {
  const double radius[7] = {0.06, 0.06, 0.05, 0.045, 0.04, 0.045, 0.035};
  std::vector<std::vector<LinkPrimitive>> prims(7);
  for (int k = 0; k < 7; ++k) {
    const Eigen::Vector3d end = chain.segment_end(k);
    const int n = 1 + static_cast<int>(end.norm() / 0.1 + 0.5);
    for (int i = 0; i < n; ++i)
      prims[static_cast<size_t>(k)].push_back(
          LinkPrimitive::sphere(n == 1 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(end * i / (n - 1)), radius[k]));
  }
  prims[6].clear();
  for (int i = 1; i <= 3; ++i) prims[6].push_back(LinkPrimitive::sphere(chain.segment_end(6) * i / 3.0, radius[6]));
  prims[0].push_back(LinkPrimitive::sphere({0, 0, -0.15}, 0.06));
  const Eigen::Vector3d mid(0, 0, 0.107 + 0.06);
  const Eigen::Vector3d across =
      Eigen::AngleAxisd(-3.14159265358979 / 4, Eigen::Vector3d::UnitZ()) * Eigen::Vector3d(0, 0.08, 0);
  for (int i = -1; i <= 1; ++i) prims[6].push_back(LinkPrimitive::sphere(mid + i * across, 0.03));
  return ArmCollisionModel::with_primitives(chain, prims, {{2, 4}, {4, 7}, {5, 7}});
}

}  // namespace varm::test
