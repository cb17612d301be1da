#include "varm/model/chain.hpp"

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"
#include "varm/error.hpp"

namespace varm {
namespace {

TEST(Chain, PlanarBuilderMakesThePapersArm) {
  const Chain c = test::paper_arm();
  EXPECT_EQ(c.dof(), 5);
  EXPECT_TRUE(c.is_planar());
  for (const LinkSpec& l : c.links()) {
    EXPECT_EQ(l.joint, JointType::Revolute);
    EXPECT_EQ(l.axis, Eigen::Vector3d::UnitZ());
    EXPECT_DOUBLE_EQ(l.length, 0.4);
    EXPECT_DOUBLE_EQ(l.mass, 0.5);
    EXPECT_DOUBLE_EQ(l.com.x(), 0.2);
    EXPECT_DOUBLE_EQ(l.inertia(2, 2), 0.0067);
  }
}

TEST(Chain, SpatialChainIsNotPlanar) {
  std::mt19937 rng(1);
  EXPECT_FALSE(test::random_chain(rng, 4, false).is_planar());
  EXPECT_TRUE(test::random_chain(rng, 4, true).is_planar());
}

TEST(Chain, AxisIsNormalised) {
  LinkSpec s;
  s.axis = Eigen::Vector3d(0, 0, 3);
  EXPECT_DOUBLE_EQ(Chain({s}).link(0).axis.norm(), 1.0);
}

// Each invalid description throws an InputError naming the link and field.
TEST(Chain, InvalidDescriptionsNameTheField) {
  auto expect_error = [](LinkSpec s, const std::string& field) {
    LinkSpec good;
    try {
      Chain({good, s});
      ADD_FAILURE() << "no error for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  LinkSpec s;
  s.length = 0;
  expect_error(s, "links[2].length");
  s = LinkSpec();
  s.length = std::nan("");
  expect_error(s, "links[2].length");
  s = LinkSpec();
  s.mass = -1;
  expect_error(s, "links[2].mass");
  s = LinkSpec();
  s.axis.setZero();
  expect_error(s, "links[2].axis");
  s = LinkSpec();
  s.inertia << 1, 2, 0, 0, 1, 0, 0, 0, 1;
  expect_error(s, "links[2].inertia");
  s = LinkSpec();
  s.inertia = -Eigen::Matrix3d::Identity();
  expect_error(s, "links[2].inertia");
  s = LinkSpec();
  s.limits = JointLimits{1.0, -1.0};
  expect_error(s, "links[2].limits");
  s = LinkSpec();
  s.origin.linear() *= 2.0;
  expect_error(s, "links[2].origin");
  EXPECT_THROW(Chain({}), InputError);
  EXPECT_THROW(make_planar_chain({{0.4, 0, 0, 0}}, Eigen::Vector2d::Zero(), {{-1, 1}, {-1, 1}}),
               InputError);
}

// Lengths, origins, the reach and the base within the range of coordinates (issue 18.1).
TEST(Chain, LengthsAndBaseBeyondTheCoordinateRangeAreRefused) {
  auto message = [](const std::vector<PlanarLink>& links, const Eigen::Vector2d& base) {
    try {
      make_planar_chain(links, base);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const PlanarLink ok{0.4, 0, 0, 0}, long_link{2e6, 0, 0, 0}, half{6e5, 0, 0, 0};
  EXPECT_NE(message({ok, long_link}, Eigen::Vector2d::Zero()).find("links[2].length"), std::string::npos);
  const std::string reach = message({half, half}, Eigen::Vector2d::Zero());
  EXPECT_NE(reach.find("links[2].length"), std::string::npos) << reach;
  EXPECT_NE(reach.find("reach"), std::string::npos) << reach;
  EXPECT_NE(reach.find("1e6 m"), std::string::npos) << reach;
  EXPECT_NE(message({ok}, Eigen::Vector2d(0, -1e7)).find("base"), std::string::npos);
  EXPECT_EQ(message({half, {4e5, 0, 0, 0}}, Eigen::Vector2d(1e6, -1e6)), "");
}

}  // namespace
}  // namespace varm
