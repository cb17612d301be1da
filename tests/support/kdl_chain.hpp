#pragma once
// KDL versions of varm chains, for cross-checks in tests and benchmarks.
//
// A fixed base segment, then per link a fixed segment for its origin and a
// moving one (joint, then the link's length). The first 2k segments end at
// joint k's origin; the first 2k + 1 at link k's end. KDL expresses a
// segment's inertia in its tip frame, here E_k (F_k moved along x by the
// link's length), so the centre of mass is shifted by -length along x.

#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/jntarray.hpp>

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
  return out;
}

inline KDL::JntArray to_kdl_joints(const Eigen::VectorXd& q) {
  KDL::JntArray out(static_cast<unsigned>(q.size()));
  for (Eigen::Index i = 0; i < q.size(); ++i) out(static_cast<unsigned>(i)) = q[i];
  return out;
}

}  // namespace varm::test
