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
  s.length = -0.1;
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

// A URDF chain: zero-length links, each joint's placement in its origin, a tip.
TEST(Chain, ZeroLengthLinksAndTheTipMakeTheSegments) {
  LinkSpec a, b, c;
  a.length = b.length = c.length = 0.0;
  b.origin.translation() << 0.0, 0.0, 0.333;  // joint 2 above joint 1
  c.origin = b.origin;
  c.origin.translation().setZero();           // joint 3 at joint 2: link 2 has no length
  Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();
  tip.translation() << 0.1, 0.0, 0.2;
  tip.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Chain chain({a, b, c}, Eigen::Isometry3d::Identity(), tip);
  EXPECT_FALSE(chain.is_planar());
  EXPECT_EQ(chain.segment_end(0), Eigen::Vector3d(0, 0, 0.333));
  EXPECT_EQ(chain.segment_length(1), 0.0);
  EXPECT_EQ(chain.segment_end(2), tip.translation());
  EXPECT_DOUBLE_EQ(chain.segment_length(2), std::hypot(0.1, 0.2));
  // A planar arm's segments are its links along x.
  const Chain planar = make_planar_chain({{0.4, 0, 0, 0}, {0.3, 0, 0, 0}});
  EXPECT_EQ(planar.segment_end(1), Eigen::Vector3d(0.3, 0, 0));
  EXPECT_EQ(planar.segment_length(0), 0.4);
  // A tip that is not rigid, or out of range, is refused by name.
  Eigen::Isometry3d bad = tip;
  bad.linear() *= 1.5;
  for (const Eigen::Isometry3d& t : {bad, Eigen::Isometry3d(Eigen::Translation3d(0, 0, 2e6))}) {
    try {
      Chain({a}, Eigen::Isometry3d::Identity(), t);
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "tip") << e.what();
    }
  }
  // A tip rotated out of the plane makes the arm spatial.
  EXPECT_TRUE(Chain(planar.links(), planar.base()).is_planar());
  EXPECT_FALSE(Chain(planar.links(), planar.base(), tip).is_planar());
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
