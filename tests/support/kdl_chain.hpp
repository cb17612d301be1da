#pragma once
// KDL versions of varm chains, for cross-checks in tests and benchmarks.
//
// A fixed base segment, then per link a fixed segment for its origin and a
// moving one (joint, then the link's length), then, unless it is the identity,
// a fixed segment for the tip. The first 2k segments end at joint k's origin;
// the first 2k + 1 at E_k (F_k moved by the link's length); all at the tip frame. KDL expresses a
// segment's inertia in its tip frame, here E_k (F_k moved along x by the
// link's length), so the centre of mass is shifted by -length along x.

#include <string>

#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/jntarray.hpp>

#include "panda_params.hpp"
#include "varm/model/chain.hpp"

namespace varm::test {

inline KDL::Frame to_kdl(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    KDL::Vector(t.translation().x(), t.translation().y(), t.translation().z()));
}

inline KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

inline KDL::Chain to_kdl(const Chain& chain) {
  KDL::Chain out;
  out.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::None), to_kdl(chain.base())));
  for (int k = 0; k < chain.dof(); ++k) {
    const LinkSpec& l = chain.link(k);
    out.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), to_kdl(l.origin)));
    const KDL::Joint j("j", KDL::Vector::Zero(), to_kdl(l.axis),
                       l.joint == JointType::Revolute ? KDL::Joint::RotAxis : KDL::Joint::TransAxis);
    const Eigen::Matrix3d& i = l.inertia;
    const KDL::RigidBodyInertia inertia(
        l.mass, to_kdl(l.com - Eigen::Vector3d(l.length, 0, 0)),
        KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
    out.addSegment(KDL::Segment(j, KDL::Frame(KDL::Vector(l.length, 0, 0)), inertia));
  }
  if (chain.tip().matrix() != Eigen::Matrix4d::Identity())
    out.addSegment(KDL::Segment("tip", KDL::Joint(KDL::Joint::None), to_kdl(chain.tip())));
  return out;
}

inline KDL::JntArray to_kdl_joints(const Eigen::VectorXd& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) out(static_cast<unsigned>(i)) = q[i];
  return out;
}

/// The Panda-like arm as kdl_parser builds it from robots/panda.urdf: one
/// segment per URDF joint (the joint placed at its origin, the segment's tip
/// the child link's frame, the link's inertia in that frame), the two fixed
/// joints (flange, TCP) as segments of their own. Built from the DH table with
/// KDL's own Frame::DH_Craig1989, independently of varm's Chain.
inline KDL::Chain panda_kdl_chain() {
  KDL::Chain out;
  for (int i = 0; i < panda::kDof; ++i) {
    const KDL::Frame origin = KDL::Frame::DH_Craig1989(panda::a[i], panda::alpha[i], panda::d[i], 0.0);
    const KDL::Joint joint("panda_joint" + std::to_string(i + 1), origin.p, origin.M * KDL::Vector(0, 0, 1),
                           KDL::Joint::RotAxis);
    const panda::Inertial& in = panda::links[i];
    const KDL::RigidBodyInertia inertia(
        in.mass, KDL::Vector(in.com[0], in.com[1], in.com[2]),
        KDL::RotationalInertia(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz));
    out.addSegment(KDL::Segment("panda_link" + std::to_string(i + 1), joint, origin, inertia));
  }
  out.addSegment(KDL::Segment("panda_link8", KDL::Joint(KDL::Joint::None),
                              KDL::Frame(KDL::Vector(0, 0, panda::flange_d))));
  out.addSegment(KDL::Segment("panda_hand_tcp", KDL::Joint(KDL::Joint::None),
                              KDL::Frame(KDL::Rotation::RotZ(panda::tcp_yaw), KDL::Vector(0, 0, panda::tcp_d))));
  return out;
}

}  // namespace varm::test
