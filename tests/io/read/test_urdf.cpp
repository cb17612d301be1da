// URDF arms (src/io/read/urdf.cpp, issue 13 item 2): the chain between two links
// against an independent chain of 4x4 products written here from the files'
// numbers (robots/panda.urdf, robots/ur5.urdf and a URDF in other
// conventions), the Jacobian against central differences of that chain, the
// folded inertias, the metadata, and every bad input naming its field.

#include "varm/io/read/urdf.hpp"

#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/io_section.hpp"
#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {
namespace {

const std::string kPanda = std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf";
const std::string kUr5 = std::string(VARM_SOURCE_DIR) + "/robots/ur5.urdf";

// One joint as the URDF writes it.
struct RefJoint {
  std::string type;  // revolute, continuous, prismatic, fixed
  Eigen::Vector3d xyz, rpy, axis;
};

// The URDF convention: Txyz * Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix4d ref_origin(const RefJoint& j) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const double cr = std::cos(j.rpy[0]), sr = std::sin(j.rpy[0]);
  const double cp = std::cos(j.rpy[1]), sp = std::sin(j.rpy[1]);
  const double cy = std::cos(j.rpy[2]), sy = std::sin(j.rpy[2]);
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  t.topLeftCorner<3, 3>() = rz * ry * rx;
  t.topRightCorner<3, 1>() = j.xyz;
  return t;
}

// Motion of a moving joint by q about (revolute) or along (prismatic) its unit axis.
Eigen::Matrix4d ref_motion(const RefJoint& j, double q) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  const Eigen::Vector3d a = j.axis.normalized();
  if (j.type == "prismatic") {
    t.topRightCorner<3, 1>() = q * a;
  } else {
    Eigen::Matrix3d k;
    k << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
    t.topLeftCorner<3, 3>() = Eigen::Matrix3d::Identity() + std::sin(q) * k + (1 - std::cos(q)) * k * k;  // Rodrigues
  }
  return t;
}

// The reference chain: world positions of every joint origin before its motion
// (joint_origin[k]), every moving link frame (frames[k]) and the tip.
struct RefFk {
  std::vector<Eigen::Vector3d> joint_origin;
  std::vector<Eigen::Matrix4d> frames;
  Eigen::Vector3d tip;
};

RefFk ref_fk(const std::vector<RefJoint>& path, const Eigen::VectorXd& q) {
  RefFk out;
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  int k = 0;
  for (const RefJoint& j : path) {
    t = t * ref_origin(j);
    if (j.type == "fixed") continue;
    out.joint_origin.push_back(t.topRightCorner<3, 1>());
    t = t * ref_motion(j, q[k++]);
    out.frames.push_back(t);
  }
  out.tip = t.topRightCorner<3, 1>();
  return out;
}

// The points the tests put on an arm of m links: joints 2..m, every link at 0.5
// and at 1, then the actual end-point (added by VirtualArms).
std::vector<PointSpec> all_points(int m) {
  std::vector<PointSpec> p;
  for (int k = 2; k <= m; ++k) p.push_back(PointSpec::on_joint(k));
  for (int k = 1; k <= m; ++k) {
    p.push_back(PointSpec::on_link(k, 0.5));
    p.push_back(PointSpec::on_link(k, 1.0));
  }
  return p;
}

// The same points on the reference chain (DESIGN.md's conventions): joint k's
// origin before its motion; link k at f from F_k's origin toward joint k+1's
// origin (the tip for the last link); the tip.
Eigen::VectorXd ref_points(const std::vector<RefJoint>& path, const Eigen::VectorXd& q) {
  const RefFk fk = ref_fk(path, q);
  const int m = static_cast<int>(fk.frames.size());
  std::vector<Eigen::Vector3d> pts;
  for (int k = 2; k <= m; ++k) pts.push_back(fk.joint_origin[static_cast<size_t>(k - 1)]);
  for (int k = 1; k <= m; ++k) {
    const Eigen::Vector3d from = fk.frames[static_cast<size_t>(k - 1)].topRightCorner<3, 1>();
    const Eigen::Vector3d to = k < m ? fk.joint_origin[static_cast<size_t>(k)] : fk.tip;
    for (double f : {0.5, 1.0}) pts.push_back((1 - f) * from + f * to);
  }
  pts.push_back(fk.tip);
  Eigen::VectorXd out(3 * static_cast<Eigen::Index>(pts.size()));
  for (size_t i = 0; i < pts.size(); ++i) out.segment<3>(3 * static_cast<Eigen::Index>(i)) = pts[i];
  return out;
}

// FK of every point vs the reference (1e-12) and J vs central differences of
// the reference (1e-9), at `trials` random configurations within the limits
// (+-pi where there are none).
void check_against_reference(const UrdfArm& urdf, const std::vector<RefJoint>& path, int trials) {
  const int m = urdf.dof();
  const VirtualArms arms(urdf.chain(), all_points(m), Task::spatial_xyz());
  KinematicsData data(arms);
  std::mt19937 rng(7);
  for (int t = 0; t < trials; ++t) {
    Eigen::VectorXd q(m);
    for (int k = 0; k < m; ++k) {
      const auto& lim = urdf.links[static_cast<size_t>(k)].limits;
      std::uniform_real_distribution<double> u(lim ? lim->lower : -3.14159, lim ? lim->upper : 3.14159);
      q[k] = u(rng);
    }
    compute_kinematics(arms, q, data);
    const Eigen::VectorXd expected = ref_points(path, q);
    ASSERT_EQ(expected.size(), 3 * arms.num_points());
    for (int i = 0; i < arms.num_points(); ++i)
      EXPECT_LT((data.points.col(i) - expected.segment<3>(3 * i)).norm(), 1e-12) << "point " << i + 1 << ", trial " << t;
    const double h = 1e-5;
    for (int k = 0; k < m; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      const Eigen::VectorXd fd = (ref_points(path, qp) - ref_points(path, qm)) / (2 * h);
      EXPECT_LT((data.jacobian.col(k) - fd).cwiseAbs().maxCoeff(), 1e-9) << "column " << k + 1 << ", trial " << t;
    }
  }
}

const double kHalfPi = 1.5707963267948966;

std::vector<RefJoint> panda_path() {
  // robots/panda.urdf, panda_joint1 .. panda_joint7, panda_joint8, panda_hand_tcp_joint.
  const Eigen::Vector3d z(0, 0, 1), none(1, 0, 0);
  return {{"revolute", {0, 0, 0.333}, {0, 0, 0}, z},
          {"revolute", {0, 0, 0}, {-kHalfPi, 0, 0}, z},
          {"revolute", {0, -0.316, 0}, {kHalfPi, 0, 0}, z},
          {"revolute", {0.0825, 0, 0}, {kHalfPi, 0, 0}, z},
          {"revolute", {-0.0825, 0.384, 0}, {-kHalfPi, 0, 0}, z},
          {"revolute", {0, 0, 0}, {kHalfPi, 0, 0}, z},
          {"revolute", {0.088, 0, 0}, {kHalfPi, 0, 0}, z},
          {"fixed", {0, 0, 0.107}, {0, 0, 0}, none},
          {"fixed", {0, 0, 0.1034}, {0, 0, -0.7853981633974483}, none}};
}

std::vector<RefJoint> ur5_path() {
  // robots/ur5.urdf, shoulder_pan_joint .. wrist_3_joint, wrist_3_link-tool0_fixed_joint.
  const Eigen::Vector3d z(0, 0, 1), none(1, 0, 0);
  return {{"revolute", {0, 0, 0.089159}, {0, 0, 0}, z},
          {"revolute", {0, 0, 0}, {kHalfPi, 0, 0}, z},
          {"revolute", {-0.425, 0, 0}, {0, 0, 0}, z},
          {"revolute", {-0.39225, 0, 0.10915}, {0, 0, 0}, z},
          {"revolute", {0, -0.09465, 0}, {kHalfPi, 0, 0}, z},
          {"revolute", {0, 0.0823, 0}, {-kHalfPi, 0, 0}, z},
          {"fixed", {0, 0, 0}, {0, 0, 0}, none}};
}

// A URDF in other conventions than the repository's: nonzero rpy origins
// everywhere, a fixed mount before joint 1, a fixed joint in the middle, a
// prismatic joint with an unnormalised axis, a continuous joint, off-chain
// branches (a fixed sensor, a revolute camera, a planar puck, a mimic joint)
// and a mesh behind package://.
const char* kForeign = R"(<?xml version="1.0"?>
<robot name="foreign">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/><child link="base"/>
    <origin xyz="0.1 -0.2 0.05" rpy="0.1 -0.2 0.3"/>
  </joint>
  <link name="base">
    <collision><origin xyz="0 0 0.02"/><geometry><box size="0.2 0.2 0.04"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.3" rpy="0.2 0.1 -0.4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2.5" velocity="1.5" effort="40"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.01 0.02 0.1" rpy="0.3 0.2 0.1"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0.001" ixz="-0.002" iyy="0.03" iyz="0.0005" izz="0.01"/>
    </inertial>
    <collision><origin xyz="0 0 0.1" rpy="0 0 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <joint name="mid" type="fixed">
    <parent link="l1"/><child link="l1b"/>
    <origin xyz="0.05 0 0.25" rpy="-0.5 0.3 0.2"/>
  </joint>
  <link name="l1b">
    <inertial>
      <origin xyz="0 0.03 0" rpy="0 0 0.4"/>
      <mass value="0.5"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.003"/>
    </inertial>
    <collision><geometry><mesh filename="package://foreign/meshes/l1b.stl" scale="0.001 0.001 0.001"/></geometry></collision>
  </link>
  <joint name="sensor_mount" type="fixed">
    <parent link="l1"/><child link="sensor"/>
    <origin xyz="0 0.08 0.05" rpy="0 0.7 0"/>
  </joint>
  <link name="sensor">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0" iyy="0.0003" iyz="0" izz="0.0001"/>
    </inertial>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="l1b"/><child link="l2"/>
    <origin xyz="0.1 0.05 0" rpy="0 0.4 0.2"/>
    <axis xyz="0.3 0 0.4"/>
    <limit lower="-0.1" upper="0.3" velocity="0.5" effort="200"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0.1 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="camera_joint" type="revolute">
    <parent link="l2"/><child link="camera"/>
    <origin xyz="0 0 0.1"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <link name="camera">
    <inertial><mass value="5.0"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <joint name="camera_mimic" type="revolute">
    <parent link="camera"/><child link="lens"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
    <mimic joint="camera_joint" multiplier="2"/>
  </joint>
  <link name="lens"/>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0.2 0 0.02" rpy="1.2 0 -0.3"/>
    <axis xyz="1 0 0"/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0.05 0 0"/><mass value="0.8"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="puck_joint" type="planar">
    <parent link="l3"/><child link="puck"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="puck"/>
  <joint name="j4" type="revolute">
    <parent link="l3"/><child link="l4"/>
    <origin xyz="0.15 -0.02 0.01" rpy="-0.3 0.5 0.9"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.5" velocity="2" effort="10"/>
  </joint>
  <link name="l4">
    <inertial><origin xyz="0 0 0.03"/><mass value="0.4"/><inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0002"/></inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="l4"/><child link="tool"/>
    <origin xyz="0.02 0.03 0.12" rpy="0.4 -0.1 0.6"/>
  </joint>
  <link name="tool"/>
</robot>
)";

std::vector<RefJoint> foreign_path() {
  return {{"fixed", {0.1, -0.2, 0.05}, {0.1, -0.2, 0.3}, {1, 0, 0}},
          {"revolute", {0, 0, 0.3}, {0.2, 0.1, -0.4}, {0, 0, 1}},
          {"fixed", {0.05, 0, 0.25}, {-0.5, 0.3, 0.2}, {1, 0, 0}},
          {"prismatic", {0.1, 0.05, 0}, {0, 0.4, 0.2}, {0.3, 0, 0.4}},
          {"continuous", {0.2, 0, 0.02}, {1.2, 0, -0.3}, {1, 0, 0}},
          {"revolute", {0.15, -0.02, 0.01}, {-0.3, 0.5, 0.9}, {0, 1, 0}},
          {"fixed", {0.02, 0.03, 0.12}, {0.4, -0.1, 0.6}, {1, 0, 0}}};
}

TEST(Urdf, PandaPointsAndJacobianMatchAnIndependentChain) {
  const UrdfArm panda = load_urdf(kPanda, "panda_link0", "panda_hand_tcp");
  ASSERT_EQ(panda.dof(), 7);
  check_against_reference(panda, panda_path(), 20);
}

TEST(Urdf, Ur5PointsAndJacobianMatchAnIndependentChain) {
  const UrdfArm ur5 = load_urdf(kUr5);  // root base_link, one leaf tool0
  EXPECT_EQ(ur5.base_link, "base_link");
  EXPECT_EQ(ur5.tip_link, "tool0");
  ASSERT_EQ(ur5.dof(), 6);
  check_against_reference(ur5, ur5_path(), 20);
}

TEST(Urdf, ForeignConventionsMatchAnIndependentChain) {
  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "", "tool");
  EXPECT_EQ(arm.base_link, "world");
  ASSERT_EQ(arm.dof(), 4);
  EXPECT_EQ(arm.links[1].joint, JointType::Prismatic);
  check_against_reference(arm, foreign_path(), 30);
}

TEST(Urdf, FrameValuesOfRobotsReadme) {
  // robots/README.md, "Frames": at q = 0 the Panda's flange is at (0.088, 0,
  // 0.926), its TCP at (0.088, 0, 0.8226); the UR5's tool0 at (a2 + a3, -(d4 + d6), d1 - d5).
  auto end_point = [](const UrdfArm& urdf) {
    const VirtualArms arms(urdf.chain(), {}, Task::spatial_xyz());
    KinematicsData data(arms);
    compute_positions(arms, Eigen::VectorXd::Zero(urdf.dof()), data);
    return Eigen::Vector3d(data.points.col(0));
  };
  EXPECT_LT((end_point(load_urdf(kPanda, "", "panda_link8")) - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  EXPECT_LT((end_point(load_urdf(kPanda, "", "panda_hand_tcp")) - Eigen::Vector3d(0.088, 0, 0.8226)).norm(), 1e-12);
  EXPECT_LT((end_point(load_urdf(kUr5)) - Eigen::Vector3d(-0.425 - 0.39225, -(0.10915 + 0.0823), 0.089159 - 0.09465))
                .norm(),
            1e-12);
}

TEST(Urdf, MetadataOfTheChain) {
  const UrdfArm panda = load_urdf(kPanda, "", "panda_hand_tcp");
  EXPECT_EQ(panda.robot, "panda");
  EXPECT_EQ(panda.joint_names.front(), "panda_joint1");
  EXPECT_EQ(panda.joint_names.back(), "panda_joint7");
  // Link 7 carries the flange, the TCP and the hand (fixed), then the fingers (behind prismatic joints).
  EXPECT_EQ(panda.link_names.back(), (std::vector<std::string>{"panda_link7", "panda_link8", "panda_hand", "panda_hand_tcp",
                                                               "panda_leftfinger", "panda_rightfinger"}));
  ASSERT_TRUE(panda.links[3].limits.has_value());
  EXPECT_EQ(panda.links[3].limits->lower, -3.0718);
  EXPECT_EQ(panda.links[3].limits->upper, -0.0698);
  EXPECT_EQ(panda.velocity_limits[0], 2.175);
  EXPECT_EQ(panda.velocity_limits[6], 2.61);
  EXPECT_EQ(panda.effort_limits[0], 87.0);
  EXPECT_EQ(panda.effort_limits[6], 12.0);
  for (const LinkSpec& l : panda.links) EXPECT_EQ(l.length, 0.0);

  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "", "tool");
  EXPECT_EQ(arm.joint_names, (std::vector<std::string>{"j1", "j2", "j3", "j4"}));
  EXPECT_EQ(arm.link_names[0], (std::vector<std::string>{"l1", "l1b", "sensor"}));
  // The camera rides on link 2 behind a revolute joint, the lens behind its mimic joint.
  EXPECT_EQ(arm.link_names[1], (std::vector<std::string>{"l2", "camera", "lens"}));
  EXPECT_EQ(arm.base_link_names, (std::vector<std::string>{"world", "base"}));
  EXPECT_EQ(arm.continuous, (std::vector<bool>{false, false, true, false}));
  EXPECT_FALSE(arm.links[2].limits.has_value());
  EXPECT_TRUE(std::isinf(arm.velocity_limits[2]));
  EXPECT_EQ(arm.links[1].limits->upper, 0.3);
  EXPECT_EQ(arm.velocity_limits[1], 0.5);
  EXPECT_EQ(arm.effort_limits[1], 200.0);
  // Collisions: the base's box; link 1's cylinder, the l1b mesh (recorded, not read) and the sensor's sphere.
  ASSERT_EQ(arm.base_collisions.size(), 1u);
  EXPECT_EQ(arm.base_collisions[0].kind, UrdfCollision::Kind::Box);
  EXPECT_EQ(arm.base_collisions[0].size, Eigen::Vector3d(0.2, 0.2, 0.04));
  ASSERT_EQ(arm.collisions[0].size(), 3u);
  EXPECT_EQ(arm.collisions[0][1].kind, UrdfCollision::Kind::Mesh);
  EXPECT_EQ(arm.collisions[0][1].filename, "package://foreign/meshes/l1b.stl");
  EXPECT_EQ(arm.collisions[0][1].scale, Eigen::Vector3d::Constant(0.001));
  // The sensor's sphere sits at the sensor's origin, placed in l1's frame.
  EXPECT_EQ(arm.collisions[0][2].kind, UrdfCollision::Kind::Sphere);
  EXPECT_LT((arm.collisions[0][2].pose.translation() - Eigen::Vector3d(0, 0.08, 0.05)).norm(), 1e-15);
  // The mid link's mesh frame is l1b's, i.e. the fixed joint "mid" in l1's frame.
  const Eigen::Matrix4d mid = ref_origin({"fixed", {0.05, 0, 0.25}, {-0.5, 0.3, 0.2}, {1, 0, 0}});
  EXPECT_LT((arm.collisions[0][1].pose.matrix() - mid).cwiseAbs().maxCoeff(), 1e-15);
  // The tip: tool_joint in l4's frame.
  const Eigen::Matrix4d tool = ref_origin({"fixed", {0.02, 0.03, 0.12}, {0.4, -0.1, 0.6}, {1, 0, 0}});
  EXPECT_LT((arm.tip.matrix() - tool).cwiseAbs().maxCoeff(), 1e-15);
}

// Mass, first moment and inertia about F_k's origin of a list of URDF
// inertials (mass, origin, tensor) placed by `frames` in F_k: what the folded
// link must carry, computed about the origin instead of the combined centre.
struct RefInertial {
  double mass;
  RefJoint origin;  // xyz, rpy of <inertial><origin>
  Eigen::Matrix3d tensor;
  Eigen::Matrix4d frame;  // the URDF link's frame in F_k
};

TEST(Urdf, FixedChildrenAreFoldedIntoTheirMovingLink) {
  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "", "tool");
  const Eigen::Vector3d none(1, 0, 0);
  Eigen::Matrix3d i_l1, i_l1b, i_sensor;
  i_l1 << 0.02, 0.001, -0.002, 0.001, 0.03, 0.0005, -0.002, 0.0005, 0.01;
  i_l1b = Eigen::Vector3d(0.004, 0.002, 0.003).asDiagonal();
  i_sensor = Eigen::Vector3d(0.0002, 0.0003, 0.0001).asDiagonal();
  const std::vector<RefInertial> parts = {
      {2.0, {"fixed", {0.01, 0.02, 0.1}, {0.3, 0.2, 0.1}, none}, i_l1, Eigen::Matrix4d::Identity()},
      {0.5, {"fixed", {0, 0.03, 0}, {0, 0, 0.4}, none}, i_l1b, ref_origin({"fixed", {0.05, 0, 0.25}, {-0.5, 0.3, 0.2}, none})},
      {0.25, {"fixed", {0.01, 0, 0}, {0, 0, 0}, none}, i_sensor, ref_origin({"fixed", {0, 0.08, 0.05}, {0, 0.7, 0}, none})}};
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d about_origin = Eigen::Matrix3d::Zero();
  for (const RefInertial& p : parts) {
    const Eigen::Matrix4d f = p.frame * ref_origin(p.origin);
    const Eigen::Matrix3d r = f.topLeftCorner<3, 3>();
    const Eigen::Vector3d c = f.topRightCorner<3, 1>();
    mass += p.mass;
    first += p.mass * c;
    about_origin += r * p.tensor * r.transpose() + p.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  const LinkSpec& l1 = arm.links[0];
  EXPECT_NEAR(l1.mass, 2.75, 1e-15);
  EXPECT_NEAR(l1.mass, mass, 1e-15);
  EXPECT_LT((l1.mass * l1.com - first).norm(), 1e-15);
  const Eigen::Matrix3d folded =
      l1.inertia + l1.mass * (l1.com.squaredNorm() * Eigen::Matrix3d::Identity() - l1.com * l1.com.transpose());
  EXPECT_LT((folded - about_origin).cwiseAbs().maxCoeff(), 1e-15);
  // The camera (behind a revolute joint) is not folded into link 2.
  EXPECT_EQ(arm.links[1].mass, 1.0);
  EXPECT_LT((arm.links[1].com - Eigen::Vector3d(0.1, 0, 0)).norm(), 1e-15);
  // The Panda's hand (0.73 kg, fixed to the flange) rides on link 7.
  const UrdfArm panda = load_urdf(kPanda, "", "panda_hand_tcp");
  EXPECT_NEAR(panda.links[6].mass, 0.735522 + 0.73, 1e-12);
}

TEST(Urdf, BaseLinkInsideTheTree) {
  // From l2 down: the camera, the puck and the tool are leaves; with the tip given, j3 and j4 remain.
  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "l2", "tool");
  EXPECT_EQ(arm.joint_names, (std::vector<std::string>{"j3", "j4"}));
  std::vector<RefJoint> path = foreign_path();
  path.erase(path.begin(), path.begin() + 4);
  check_against_reference(arm, path, 5);
}

bool has_text(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string urdf_error_of(const std::string& base, const std::string& tip, const std::string& xml = kForeign) {
  return test::input_error_of([&] { parse_urdf(xml, "foreign.urdf", base, tip); });
}

TEST(Urdf, BadInputsNameTheirField) {
  EXPECT_PRED2(has_text, urdf_error_of("bse", "tool"), ("arm.base_link: expected a link of foreign.urdf, found 'bse'; did you mean \"base\"?"));
  EXPECT_PRED2(has_text, urdf_error_of("", "tol"), ("arm.tip_link: expected a link of foreign.urdf, found 'tol'"));
  EXPECT_PRED2(has_text, urdf_error_of("", "tol"), ("did you mean \"tool\""));
  EXPECT_PRED2(has_text, urdf_error_of("l3", "l1"), ("arm.tip_link: expected a link below base_link 'l3', found 'l1', which is not below it"));
  EXPECT_PRED2(has_text, urdf_error_of("l3", "l3"), ("arm.tip_link"));
  // Several leaves and no tip: all of them listed.
  const std::string leaves = urdf_error_of("", "");
  EXPECT_PRED2(has_text, leaves, ("arm.tip_link: expected the tip link: the tree below 'world' has 4 leaves"));
  for (const char* leaf : {"sensor", "lens", "puck", "tool"}) EXPECT_PRED2(has_text, leaves, (leaf));
  EXPECT_PRED2(has_text, leaves, ("found nothing"));
  // A planar joint or a mimic joint on the chain.
  EXPECT_PRED2(has_text, urdf_error_of("", "puck"), ("arm.urdf: expected revolute, continuous, prismatic or fixed joints"));
  EXPECT_PRED2(has_text, urdf_error_of("", "puck"), ("joint 'puck_joint' of type planar"));
  EXPECT_PRED2(has_text, urdf_error_of("", "lens"), ("joint 'camera_mimic', which mimics 'camera_joint'"));
  // Fixed joints only between base and tip.
  EXPECT_PRED2(has_text, urdf_error_of("world", "base"), ("arm.tip_link: expected a tip link with a moving joint"));
  // Malformed XML and a robot urdfdom refuses, with urdfdom's message.
  const std::string bad_xml = urdf_error_of("", "", "<robot name='x'><link name='a'></robot>");
  EXPECT_PRED2(has_text, bad_xml, ("arm.urdf: expected a URDF robot description (foreign.urdf), found one that urdfdom refuses: "));
  EXPECT_GT(bad_xml.size(), std::string("arm.urdf: expected a URDF robot description (foreign.urdf), found one that urdfdom refuses: ").size());
  EXPECT_PRED2(has_text, urdf_error_of("", "", "not xml at all"), ("arm.urdf: expected a URDF robot description"));
  EXPECT_PRED2(has_text, urdf_error_of("", "", ""), ("arm.urdf: expected a URDF robot description"));
  // Joint data the chain refuses (an indefinite inertia), named by the URDF joint.
  std::string bad_inertia = kForeign;
  bad_inertia.replace(bad_inertia.find("ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\""), 20, "ixx=\"-0.5\" ixy=\"0\"  ");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", bad_inertia), ("arm.urdf: foreign.urdf (joint 'j2', link 'l2'): links[2].inertia"));
  // Missing file and a directory.
  EXPECT_PRED2(has_text, test::input_error_of([] { load_urdf("/nonexistent/arm.urdf"); }),
               "arm.urdf: expected a readable URDF file, found '/nonexistent/arm.urdf'");
  EXPECT_PRED2(has_text, test::input_error_of([] { load_urdf(VARM_SOURCE_DIR); }), ("arm.urdf: expected a readable URDF file"));
}

// Where link 7 carries a Panda finger's box: its centre in F_7.
Eigen::Vector3d finger_centre(const UrdfArm& panda, const std::string& finger) {
  for (const UrdfCollision& c : panda.collisions[6])
    if (c.link == finger) return c.pose.translation();
  ADD_FAILURE() << finger << " has no collision element on link 7";
  return Eigen::Vector3d::Constant(std::nan(""));
}

TEST(Urdf, FingersRideOnLink7AtTheirJointValuesAndTheMimicFollows) {
  // The hand's frame in F_7: the flange (z 0.107) turned -pi/4 about z; the
  // finger joints at z 0.0584 of it, the boxes' centres 0.0085 beside and
  // 0.0255 above: the left finger moves along the hand's +y, the right one
  // (panda_finger_joint2 mimics joint1, axis -y) mirrors it.
  const Eigen::Isometry3d hand = Eigen::Translation3d(0, 0, 0.107) * Eigen::AngleAxisd(-kHalfPi / 2, Eigen::Vector3d::UnitZ());
  for (double open : {0.0, 0.013, 0.04}) {
    const UrdfArm panda = load_urdf(kPanda, "", "panda_hand_tcp", "arm.urdf", "arm.",
                                    open == 0.0 ? std::map<std::string, double>{}
                                                : std::map<std::string, double>{{"panda_finger_joint1", open}});
    EXPECT_LT((finger_centre(panda, "panda_leftfinger") - hand * Eigen::Vector3d(0, open + 0.0085, 0.0839)).norm(), 1e-12)
        << open;
    EXPECT_LT((finger_centre(panda, "panda_rightfinger") - hand * Eigen::Vector3d(0, -open - 0.0085, 0.0839)).norm(), 1e-12)
        << open;
    ASSERT_EQ(panda.joint_values.size(), 2u);
    EXPECT_EQ(panda.joint_values[0].name, "panda_finger_joint1");
    EXPECT_EQ(panda.joint_values[0].value, open);
    EXPECT_EQ(panda.joint_values[1].name, "panda_finger_joint2");
    EXPECT_EQ(panda.joint_values[1].mimics, "panda_finger_joint1");
    EXPECT_EQ(panda.joint_values[1].value, open);
    // Link 7: its own 6 (two capsules), the hand's 3 (one capsule), one box per finger; the base has panda_link0's 3.
    EXPECT_EQ(panda.collisions[6].size(), 11u);
    EXPECT_EQ(panda.base_collisions.size(), 3u);
    EXPECT_TRUE(panda.left_out.empty());
    // The fingers' mass is not folded (only the fixed hand's).
    EXPECT_NEAR(panda.links[6].mass, 0.735522 + 0.73, 1e-12);
  }
  // The foreign arm's camera (revolute, default 0 within [-1, 1]) and lens (mimic x2): at 0.5 the lens turns by 1.
  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "", "tool", "arm.urdf", "arm.", {{"camera_joint", 0.5}});
  ASSERT_EQ(arm.joint_values.size(), 2u);
  EXPECT_EQ(arm.joint_values[0].name, "camera_joint");
  EXPECT_EQ(arm.joint_values[1].name, "camera_mimic");
  EXPECT_EQ(arm.joint_values[1].value, 1.0);
}

std::string joint_values_error(const std::map<std::string, double>& values) {
  return test::input_error_of([&] { load_urdf(kPanda, "", "panda_hand_tcp", "arm.urdf", "arm.", values); });
}

TEST(Urdf, JointValuesAreCheckedByName) {
  EXPECT_PRED2(has_text, joint_values_error({{"panda_finger_joint1", 0.05}}),
               "arm.joint_values.panda_finger_joint1: expected a value within joint 'panda_finger_joint1''s limits [0, 0.04], found 0.05");
  EXPECT_PRED2(has_text, joint_values_error({{"panda_finger_joint1", -0.001}}), "arm.joint_values.panda_finger_joint1: expected a value within");
  const std::string unknown = joint_values_error({{"panda_finger_jiont1", 0.01}});
  EXPECT_PRED2(has_text, unknown, "arm.joint_values.panda_finger_jiont1: expected a moving joint of");
  EXPECT_PRED2(has_text, unknown, "did you mean \"panda_finger_joint1\"");
  EXPECT_PRED2(has_text, joint_values_error({{"panda_finger_joint2", 0.01}}),
               "arm.joint_values.panda_finger_joint2: expected an independent joint (a mimic joint follows its master), found joint 'panda_finger_joint2', which mimics 'panda_finger_joint1'");
  EXPECT_PRED2(has_text, joint_values_error({{"panda_joint3", 0.1}}), "arm.joint_values.panda_joint3: expected a joint off the chain");
  EXPECT_PRED2(has_text, joint_values_error({{"panda_hand_joint", 0.1}}), "arm.joint_values.panda_hand_joint: expected a revolute, continuous or prismatic joint, found joint 'panda_hand_joint' of type fixed");
}

TEST(Urdf, ThirtyThousandFixedJointsParseWithoutRecursion) {
  // A chain of 30,000 fixed links after one revolute joint, and as deep a
  // fixed branch off it: every walk (leaves, bodies) is iterative.
  const int n = 30000;
  std::string xml = "<robot name=\"deep\"><link name=\"base\"/>"
                    "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"c0\"/><axis xyz=\"0 0 1\"/>"
                    "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint><link name=\"c0\"/>";
  for (int i = 1; i <= n; ++i) {
    for (const char* branch : {"c", "b"}) {
      const std::string parent = i == 1 ? "c0" : branch + std::to_string(i - 1);
      const std::string child = branch + std::to_string(i);
      xml += "<joint name=\"f" + child + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + child +
             "\"/><origin xyz=\"0.00001 0 0\"/></joint><link name=\"" + child + "\">" +
             (i == n ? "<collision><geometry><sphere radius=\"0.01\"/></geometry></collision>" : "") + "</link>";
    }
  }
  xml += "</robot>";
  const UrdfArm arm = parse_urdf(xml, "deep.urdf", "", "c" + std::to_string(n));
  EXPECT_EQ(arm.dof(), 1);
  EXPECT_EQ(arm.link_names[0].size(), static_cast<size_t>(2 * n + 1));
  ASSERT_EQ(arm.collisions[0].size(), 2u);  // both ends, placed 30,000 x 10 um out
  for (const UrdfCollision& c : arm.collisions[0]) EXPECT_NEAR(c.pose.translation().x(), n * 0.00001, 1e-9);
  // No tip: the two leaves are listed.
  EXPECT_PRED2(has_text, urdf_error_of("", "", xml), "has 2 leaves");
}

TEST(Urdf, AxisAndOriginNumbersAreRangeCheckedBeforeNormalising) {
  std::string huge_axis = kForeign;
  huge_axis.replace(huge_axis.find("<axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\""), 19, "<axis xyz=\"0 1e200 0\"/>");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", huge_axis),
               "arm.urdf: expected joint 'j4' with a non-zero axis of components within \u00b11e6, found axis (0, 1e");
  std::string zero_axis = kForeign;
  zero_axis.replace(zero_axis.find("<axis xyz=\"0 1 0\"/>\n    <limit lower=\"-1.5\""), 19, "<axis xyz=\"0 0 0\"/>");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", zero_axis), "joint 'j4' with a non-zero axis");
  std::string far = kForeign;
  far.replace(far.find("xyz=\"0.15 -0.02 0.01\""), 21, "xyz=\"1e7 -0.02 0.01\"");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", far), "arm.urdf: expected joint 'j4' with an origin within \u00b11e6 m");
}

TEST(Urdf, ACollisionElementUrdfdomDropsIsRefusedNamingTheLink) {
  // urdfdom logs "radius [0,03] is not a valid float", drops every collision
  // element of the link, and returns the model.
  std::string comma = kForeign;
  comma.replace(comma.find("<sphere radius=\"0.03\"/>"), 23, "<sphere radius=\"0,03\"/>");
  const std::string e = urdf_error_of("", "tool", comma);
  EXPECT_PRED2(has_text, e, "arm.urdf: expected every <collision> element of link 'sensor' read (it has 1, urdfdom read 0)");
  EXPECT_PRED2(has_text, e, "radius [0,03] is not a valid float");
  // A <collision> without <geometry> (alone, urdfdom drops it without a message).
  std::string empty = kForeign;
  empty.replace(empty.find("<link name=\"l2\">"), 16, "<link name=\"l2\"><collision></collision>");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", empty), "every <collision> element of link 'l2' read (it has 1, urdfdom read 0), found one that urdfdom");
  // Numbers urdfdom takes but no geometry has: a negative radius, a size beyond 1e6 m.
  std::string negative = kForeign;
  negative.replace(negative.find("<sphere radius=\"0.03\"/>"), 23, "<sphere radius=\"-0.03\"/>");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", negative),
               "arm.urdf: expected link 'sensor''s <collision> element 1 with a sphere radius from 0 to 1e6 m, found -0.03");
  // A sphere of radius 0 covers nothing: refused (issue 29), naming the element.
  std::string zero = kForeign;
  zero.replace(zero.find("<sphere radius=\"0.03\"/>"), 23, "<sphere radius=\"0\"/>");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", zero),
               "arm.urdf: expected link 'sensor''s <collision> element 1 with a sphere radius > 0 (m), found 0");
  std::string huge = kForeign;
  huge.replace(huge.find("size=\"0.2 0.2 0.04\""), 19, "size=\"0.2 2e6 0.04\"");
  EXPECT_PRED2(has_text, urdf_error_of("", "tool", huge), "link 'base''s <collision> element 1 with a box size from 0 to 1e6 m, found 2");
}

TEST(Urdf, LinksNoChainLinkCarriesAreNamed) {
  // From l2: the base's box, l1's cylinder, l1b's mesh and the sensor's sphere are above the base.
  const UrdfArm arm = parse_urdf(kForeign, "foreign.urdf", "l2", "tool");
  std::vector<std::string> names;
  for (const UrdfLeftOut& l : arm.left_out) {
    names.push_back(l.link);
    EXPECT_EQ(l.reason, "not below base_link 'l2'");
  }
  EXPECT_EQ(names, (std::vector<std::string>{"base", "l1", "l1b", "sensor"}));
  // Behind a planar joint: the puck cannot be placed.
  std::string puck = kForeign;
  puck.replace(puck.find("<link name=\"puck\"/>"), 19,
               "<link name=\"puck\"><collision><geometry><sphere radius=\"0.02\"/></geometry></collision></link>");
  const UrdfArm with_puck = parse_urdf(puck, "foreign.urdf", "", "tool");
  ASSERT_EQ(with_puck.left_out.size(), 1u);
  EXPECT_EQ(with_puck.left_out[0].link, "puck");
  EXPECT_EQ(with_puck.left_out[0].reason, "behind planar joint 'puck_joint'");
}

}  // namespace
}  // namespace varm::io
