#pragma once
// Spatial scenes shared by the 3D clearance tests and benchmarks: random
// mixed primitives around a Panda-like arm, random configurations within the
// limits, and the Panda-like arm's 8 capsules.

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/chain.hpp"

namespace varm::test {

// Twenty mixed primitives (spheres, boxes, capsules, cylinders) around the Panda's workspace.
inline Shapes random_shapes(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.02, 0.12);
  std::vector<Shape> shapes;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d c(0.7 * u(rng), 0.7 * u(rng), 0.5 + 0.5 * u(rng));
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    switch (i % 4) {
      case 0: shapes.push_back(Shape::sphere(c, size(rng))); break;
      case 1:
        shapes.push_back(Shape::box(c, Eigen::Vector3d(2 * size(rng), 2 * size(rng), 2 * size(rng)),
                                    Eigen::AngleAxisd(3 * u(rng), dir).toRotationMatrix()));
        break;
      case 2: shapes.push_back(Shape::capsule(c - 2 * size(rng) * dir, c + 2 * size(rng) * dir, size(rng))); break;
      default: shapes.push_back(Shape::cylinder(c, dir, size(rng), 4 * size(rng))); break;
    }
  }
  return Shapes(shapes);
}

inline Eigen::VectorXd random_within_limits(std::mt19937& rng, const Chain& chain) {
  Eigen::VectorXd q(chain.dof());
  for (int k = 0; k < chain.dof(); ++k) {
    const JointLimits l = *chain.link(k).limits;
    q[k] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
  }
  return q;
}

// The 8 capsules of the benchmark: one per link (spheres for the zero-length
// links 1 and 5), and the hand across the flange on link 7.
inline ArmCollisionModel panda_with_hand(const Chain& chain) {
  // Radii so that only links 2 and 4 (0.0825 m apart at the elbow) always
  // overlap (they are ignored); links 4 and 5 come within 0.088 m of link 7
  // in every configuration (across link 6), and keep 13 mm and 18 mm from it.
  const double radius[7] = {0.06, 0.06, 0.05, 0.04, 0.035, 0.045, 0.035};
  std::vector<std::vector<LinkPrimitive>> prims(7);
  for (int k = 0; k < 7; ++k) {
    const Eigen::Vector3d end = chain.segment_end(k);
    prims[static_cast<size_t>(k)].push_back(end.norm() > 0 ? LinkPrimitive::capsule({0, 0, 0}, end, radius[k])
                                                           : LinkPrimitive::sphere({0, 0, 0}, radius[k]));
  }
  // The hand: 0.2 m across, 0.1034 m beyond the flange before the TCP, in link 7's frame.
  const Eigen::Vector3d mid(0, 0, 0.107 + 0.06);
  const Eigen::Vector3d across = Eigen::AngleAxisd(-3.14159265358979 / 4, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Vector3d(0, 0.1, 0);
  prims[6].push_back(LinkPrimitive::capsule(mid - across, mid + across, 0.03));
  return ArmCollisionModel::with_primitives(chain, prims, {{2, 4}});
}

// Each capsule of `model` as spheres along its axis, at most `spacing` apart
// (n + 1 spheres for n equal intervals), each of radius sqrt(r^2 + (h/2)^2)
// for interval h: every point of the capsule lies in some sphere. Spheres stay
// as they are; the checked link pairs are the model's own.
inline ArmCollisionModel spheres_along_capsules(const Chain& chain, const ArmCollisionModel& model,
                                                double spacing = 0.02) {
  const int m = model.num_links();
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(m));
  for (int p = 0; p < model.num_primitives(); ++p) {
    const LinkPrimitive& c = model.primitive(p);
    auto& list = prims[static_cast<size_t>(model.primitive_link(p))];
    const double length = (c.b - c.a).norm();
    if (c.kind == LinkPrimitive::Kind::Sphere || !(length > 0)) {
      list.push_back(LinkPrimitive::sphere(c.a, c.radius));
      continue;
    }
    const int n = static_cast<int>(std::ceil(length / spacing));
    const double h = length / n;
    const double r = std::sqrt(c.radius * c.radius + 0.25 * h * h);
    for (int i = 0; i <= n; ++i) list.push_back(LinkPrimitive::sphere(c.a + (c.b - c.a) * (double(i) / n), r));
  }
  // Every pair the model does not check is ignored (paper numbering, from 1).
  std::vector<LinkPair> ignore;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      const auto& pairs = model.self_pairs();
      if (std::find(pairs.begin(), pairs.end(), LinkPair{i, j}) == pairs.end()) ignore.push_back({i + 1, j + 1});
    }
  return ArmCollisionModel::with_primitives(chain, prims, ignore, !model.self_pairs().empty());
}

}  // namespace varm::test
