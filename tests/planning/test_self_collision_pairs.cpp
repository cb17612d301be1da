// The pairs that need no self-collision check, found by sampling as the
// MoveIt Setup Assistant does (src/planning/self_collision_pairs.cpp), on the
// shipped arms' URDF geometry and on small made-up chains.

#include "varm/planning/self_collision_pairs.hpp"
#include "varm/planning/planar.hpp"

#include <map>
#include <string>

#include <gtest/gtest.h>

#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

struct PairsArmScene {
  io::Scenario scenario;
  io::SpatialScene scene;
  std::vector<LinkPrimitive> base;
};

PairsArmScene pairs_urdf_arm(const std::string& urdf, const std::string& tip, const std::string& start) {
  const std::string text = "arm: {urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/" + urdf + ", tip_link: " + tip +
                           "}\nstart: " + start + "\ngoal: [0.3, 0.2, 0.4]\n";
  io::Scenario s = io::read_scenario(io::parse_document(text, "t"), "t");
  io::SpatialScene scene = io::read_spatial_scene(s);
  std::vector<LinkPrimitive> base = io::urdf_base_primitives(*s.arm_info.urdf);
  return {std::move(s), std::move(scene), std::move(base)};
}

const PairsArmScene& pairs_panda() {
  static const PairsArmScene a = pairs_urdf_arm("panda.urdf", "panda_hand_tcp", "[0, -0.785, 0, -2.356, 0, 1.571, 0.785]");
  return a;
}
const PairsArmScene& pairs_ur5() {
  static const PairsArmScene a = pairs_urdf_arm("ur5.urdf", "tool0", "[0, -1.571, 0, -1.571, 0, 0]");
  return a;
}

SelfPairsResult pairs_sample(const PairsArmScene& a, int samples, std::uint64_t seed) {
  SelfPairSampling opt;
  opt.samples = samples;
  opt.seed = seed;
  return find_disabled_pairs(a.scenario.arms, a.scene.model, a.base, opt);
}

std::map<std::array<int, 2>, DisabledReason> pairs_by_pair(const SelfPairsResult& r) {
  std::map<std::array<int, 2>, DisabledReason> m;
  for (const DisabledPair& p : r.disabled) m[p.links] = p.reason;
  return m;
}

TEST(SelfCollisionPairs, ConsecutiveLinksAreAdjacent) {
  for (const PairsArmScene* a : {&pairs_panda(), &pairs_ur5()}) {
    const auto m = pairs_by_pair(pairs_sample(*a, 200, 1));
    const int dof = a->scenario.arms.dof();
    for (int k = 0; k < dof; ++k) {
      const auto it = m.find({k, k + 1});
      ASSERT_NE(it, m.end()) << k;
      EXPECT_EQ(it->second, DisabledReason::Adjacent) << k;
    }
    // Links that touch at a joint through zero-length links are adjacent too.
    for (int i = 1; i <= dof; ++i)
      for (int j = i + 1; j <= dof; ++j)
        if (a->scene.model.touch(i - 1, j - 1)) {
          EXPECT_EQ(m.at({i, j}), DisabledReason::Adjacent) << i << " " << j;
        }
  }
}

// Every pair is either disabled (once) or checked, and only pairs with geometry appear.
TEST(SelfCollisionPairs, EveryPairIsClassifiedOnce) {
  const SelfPairsResult r = pairs_sample(pairs_panda(), 500, 4);
  const int m = pairs_panda().scenario.arms.dof();
  std::map<std::array<int, 2>, int> seen;
  for (const DisabledPair& p : r.disabled) ++seen[p.links];
  for (const auto& p : r.checked) ++seen[p];
  EXPECT_EQ(static_cast<int>(seen.size()), (m + 1) * m / 2);
  for (const auto& kv : seen) EXPECT_EQ(kv.second, 1);
  EXPECT_EQ((r.configurations - 500) % 200, 0);  // rounds of 200, then the samples
  EXPECT_GE(r.configurations, 700);
}

// A "Never" pair is collision-free on an independent sample. As for MSA, this
// is statistical: a pair that collides in a fraction p of the joint space
// escapes N samples with probability (1 - p)^N. With N = 10000 a region of
// p = 0.1% escapes with probability 4.5e-5, so the fresh sample may see a
// Never pair collide in at most 0.1% of its configurations.
TEST(SelfCollisionPairs, NeverPairsStayClearOnAFreshSample) {
  int never = 0;  // the Panda has some; the UR5, whose joints turn +-2 pi, none
  for (const PairsArmScene* a : {&pairs_panda(), &pairs_ur5()}) {
    const SelfPairsResult r = pairs_sample(*a, 10000, 1);
    const VirtualArms& arms = a->scenario.arms;
    KinematicsData kin(arms);
    ArmCollisionData data(a->scene.model);
    Eigen::VectorXd q(arms.dof());
    std::uint64_t state = 977;  // another stream than the seed's
    const int fresh = 10000;
    std::map<std::array<int, 2>, int> hits;
    for (int s = 0; s < fresh; ++s) {
      random_configuration(arms.chain(), state, q);
      compute_positions(arms, q, kin);
      place_primitives(a->scene.model, kin, data);
      for (const DisabledPair& p : r.disabled)
        if (p.reason == DisabledReason::Never &&
            link_pair_in_collision(a->scene.model, a->base, arms.chain().base(), data, p.links[0], p.links[1]))
          ++hits[p.links];
    }
    for (const DisabledPair& p : r.disabled) never += p.reason == DisabledReason::Never;
    for (const auto& kv : hits)
      EXPECT_LE(kv.second, fresh / 1000) << "pair [" << kv.first[0] << ", " << kv.first[1] << "]";
    // And the pairs left checked do collide somewhere: they were seen in collision.
    EXPECT_FALSE(r.checked.empty());
  }
  EXPECT_GT(never, 0);
}

TEST(SelfCollisionPairs, TheSameSeedGivesTheSamePairs) {
  const SelfPairsResult a = pairs_sample(pairs_ur5(), 2000, 7), b = pairs_sample(pairs_ur5(), 2000, 7);
  ASSERT_EQ(a.disabled.size(), b.disabled.size());
  for (size_t k = 0; k < a.disabled.size(); ++k) {
    EXPECT_EQ(a.disabled[k].links, b.disabled[k].links);
    EXPECT_EQ(a.disabled[k].reason, b.disabled[k].reason);
  }
  EXPECT_EQ(a.checked, b.checked);
  EXPECT_EQ(a.configurations, b.configurations);
}

TEST(SelfCollisionPairs, RandomConfigurationsLieWithinTheLimits) {
  const Chain& chain = pairs_panda().scenario.arms.chain();
  std::uint64_t state = 3;
  Eigen::VectorXd q(chain.dof());
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(chain.dof(), 1e9), hi = -lo;
  for (int s = 0; s < 2000; ++s) {
    random_configuration(chain, state, q);
    for (int k = 0; k < chain.dof(); ++k) {
      ASSERT_GE(q[k], chain.link(k).limits->lower);
      ASSERT_LE(q[k], chain.link(k).limits->upper);
    }
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  // They cover the range (each joint within 2% of both limits).
  for (int k = 0; k < chain.dof(); ++k) {
    const double span = chain.link(k).limits->upper - chain.link(k).limits->lower;
    EXPECT_LT(lo[k] - chain.link(k).limits->lower, 0.02 * span);
    EXPECT_LT(chain.link(k).limits->upper - hi[k], 0.02 * span);
  }
  // The default: 0, or the middle of limits that exclude 0 (the Panda's joint 4).
  const Eigen::VectorXd d = default_configuration(chain);
  EXPECT_EQ(d[0], 0.0);
  EXPECT_DOUBLE_EQ(d[3], 0.5 * (chain.link(3).limits->lower + chain.link(3).limits->upper));
}

// Three links of 0.1 m, capsules of 0.3 m: links 1 and 3 overlap wherever the
// arm is (Default at the default configuration, before any sampling), and a
// link without geometry makes its neighbours adjacent.
TEST(SelfCollisionPairs, OverlappingAndBareLinks) {
  const Chain chain = make_planar_chain({{0.1}, {0.1}, {0.1}, {0.1}});
  const VirtualArms arms(chain, {}, Task::planar_xy());
  std::vector<std::vector<LinkPrimitive>> prims(4);
  for (int k = 0; k < 4; ++k)
    if (k != 2) prims[static_cast<size_t>(k)].push_back(LinkPrimitive::capsule(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0, 0), 0.3));
  const ArmCollisionModel model = ArmCollisionModel::with_primitives(chain, prims);
  SelfPairSampling opt;
  opt.samples = 100;
  const auto m = pairs_by_pair(find_disabled_pairs(arms, model, {}, opt));
  EXPECT_EQ(m.at({1, 2}), DisabledReason::Adjacent);
  EXPECT_EQ(m.at({2, 4}), DisabledReason::Adjacent);  // link 3 has no geometry
  EXPECT_EQ(m.at({1, 4}), DisabledReason::Default);
  EXPECT_EQ(m.count({2, 3}), 0u);  // no geometry on link 3: not a pair
  EXPECT_EQ(m.count({0, 1}), 0u);  // no base geometry
  EXPECT_THROW(
      [&] {
        SelfPairSampling none;
        none.samples = 0;
        find_disabled_pairs(arms, model, {}, none);
      }(),
      InputError);
}

}  // namespace
}  // namespace varm
