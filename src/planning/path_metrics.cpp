#include "varm/planning/path_metrics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {

double joint_path_length(const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Eigen::VectorXd joint_path_lengths(const std::vector<Eigen::VectorXd>& path) {
  if (path.empty()) return {};
  Eigen::VectorXd per = Eigen::VectorXd::Zero(path.front().size());
  for (size_t i = 1; i < path.size(); ++i) per += (path[i] - path[i - 1]).cwiseAbs();
  return per;
}

TraceWorkspace::TraceWorkspace(const VirtualArms& arms)
    : data(arms), q(arms.dof()), link(2, arms.dof()), turn(2, arms.dof()) {
  const Chain& c = arms.chain();
  rotating = c.is_planar();
  for (int k = 0; k < c.dof(); ++k) rotating = rotating && c.link(k).joint == JointType::Revolute;
}

double end_point_piece_length(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double spacing, TraceWorkspace& ws, double limit) {
  assert(spacing > 0);
  const int samples = std::max(1, static_cast<int>(std::ceil(motion_bound(arms, a, b) / spacing)));
  double length = 0.0;
  if (!arms.chain().is_planar()) {
    // compute_positions' frames up to the end-point's link: F_k = E_{k-1}
    // O_k Rot(axis_k, q_k) (revolute) or translated by q_k axis_k
    // (prismatic), E_k = F_k moved by length_k along its x axis, so the
    // end-point is base O_0 Rot_0 T_0 O_1 Rot_1 ... O_t Rot_t offset (T_k the
    // move by length_k along x): evaluated from the offset back to the base,
    // a rotation (Rodrigues) and a rigid map per joint, no frame products.
    // Along the piece q_k moves by a constant dq_k per sample, so each
    // rotation's (cos, sin) turns by those of dq_k (rounding aside: about
    // 1e-16 per sample). ws.link / ws.turn hold them per joint.
    const Chain& c = arms.chain();
    const PointAttachment& tip = arms.point(arms.num_points() - 1);
    const double n = static_cast<double>(samples);
    for (int k = 0; k <= tip.link0; ++k) {
      if (c.link(k).joint != JointType::Revolute) continue;
      const double d = (b[k] - a[k]) / n;
      ws.link.col(k) << std::cos(a[k]), std::sin(a[k]);
      ws.turn.col(k) << std::cos(d), std::sin(d);
    }
    const auto end_point = [&](double t) {
      Eigen::Vector3d v = tip.offset;
      for (int k = tip.link0; k >= 0; --k) {
        const LinkSpec& l = c.link(k);
        if (l.joint == JointType::Revolute) {
          const double co = ws.link(0, k), si = ws.link(1, k);
          const Eigen::Vector3d& ax = l.axis;
          v = co * v + si * ax.cross(v) + ((1 - co) * ax.dot(v)) * ax;
        } else {
          v += (a[k] + (b[k] - a[k]) * t) * l.axis;
        }
        v = l.origin * v;
        if (k > 0) v.x() += c.link(k - 1).length;
      }
      return Eigen::Vector3d(c.base() * v);
    };
    Eigen::Vector3d last = end_point(0.0);
    for (int s = 1; s <= samples; ++s) {
      for (int k = 0; k <= tip.link0; ++k) {
        if (c.link(k).joint != JointType::Revolute) continue;
        const double co = ws.link(0, k), si = ws.link(1, k), tc = ws.turn(0, k), ts = ws.turn(1, k);
        ws.link(0, k) = co * tc - si * ts;
        ws.link(1, k) = si * tc + co * ts;
      }
      const Eigen::Vector3d p = end_point(static_cast<double>(s) / samples);
      length += (p - last).norm();
      last = p;
      if (length > limit) break;
    }
    return length;
  }
  if (!ws.rotating) {
    const int tip = arms.num_points() - 1;
    compute_positions(arms, a, ws.data);
    Eigen::Vector3d last = ws.data.points.col(tip);
    for (int s = 1; s <= samples; ++s) {
      ws.q = a + (b - a) * (static_cast<double>(s) / samples);
      compute_positions(arms, ws.q, ws.data);
      const Eigen::Vector3d p = ws.data.points.col(tip);
      length += (p - last).norm();
      last = p;
      if (length > limit) break;
    }
    return length;
  }
  // The end-point of a planar revolute chain (as compute_positions places it):
  // base + R(base yaw) t_1 + sum_k R(phi_k) ((l_k, 0) + t_{k+1}), t_k the
  // translation of link k's origin (t_{m+1} = 0) and phi_k its link's
  // absolute angle, which moves by (b - a) summed up to k, times the axis
  // sign, over the piece: a constant turn per sample.
  const Chain& c = arms.chain();
  const int m = c.dof();
  double phi = c.base_yaw(), dphi = 0.0;
  const Eigen::Matrix2d base_rot = c.base().linear().topLeftCorner<2, 2>();
  Eigen::Vector2d fixed = c.base().translation().head<2>() + base_rot * c.link(0).origin.translation().head<2>();
  Eigen::Vector2d last = fixed;
  for (int k = 0; k < m; ++k) {
    const LinkSpec& l = c.link(k);
    phi += c.origin_yaw(k) + l.axis.z() * a[k];
    dphi += l.axis.z() * (b[k] - a[k]);
    Eigen::Vector2d local(l.length, 0.0);
    local += (k + 1 < m ? c.link(k + 1).origin : c.tip()).translation().head<2>();
    const double co = std::cos(phi), si = std::sin(phi);
    ws.link.col(k) << co * local.x() - si * local.y(), si * local.x() + co * local.y();
    const double step = dphi / samples;
    ws.turn.col(k) << std::cos(step), std::sin(step);
    last += ws.link.col(k);
  }
  for (int s = 1; s <= samples; ++s) {
    Eigen::Vector2d p = fixed;
    for (int k = 0; k < m; ++k) {
      const double x = ws.link(0, k), y = ws.link(1, k), tc = ws.turn(0, k), ts = ws.turn(1, k);
      ws.link(0, k) = tc * x - ts * y;
      ws.link(1, k) = ts * x + tc * y;
      p.x() += ws.link(0, k);
      p.y() += ws.link(1, k);
    }
    length += (p - last).norm();
    last = p;
    if (length > limit) break;
  }
  return length;
}

double end_point_path_length(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path, double spacing) {
  assert(spacing > 0);
  if (path.size() < 2) return 0.0;
  TraceWorkspace ws(arms);
  double length = 0.0;
  for (size_t w = 0; w + 1 < path.size(); ++w) length += end_point_piece_length(arms, path[w], path[w + 1], spacing, ws);
  return length;
}

}  // namespace varm
