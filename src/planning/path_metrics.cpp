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
    : data(arms), q(arms.dof()), link(2, arms.dof()), turn(2, arms.dof()),
      pending_rot(2, arms.dof() * static_cast<int>(pending.size())), half_turn(2, arms.dof() * (kMaxDepth + 1)) {
  const Chain& c = arms.chain();
  rotating = c.is_planar();
  for (int k = 0; k < c.dof(); ++k) rotating = rotating && c.link(k).joint == JointType::Revolute;
}

namespace {

// The end-point at a + t (b - a) on a spatial chain, from the tip's offset
// back to the base (one rotation, Rodrigues, and rigid map per joint), with
// each revolute joint's (cos, sin) at t given in rot (2 values per joint).
Eigen::Vector3d spatial_end_point(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double t,
                                  const double* rot) {
  const Chain& c = arms.chain();
  const PointAttachment& tip = arms.point(arms.num_points() - 1);
  Eigen::Vector3d v = tip.offset;
  for (int k = tip.link0; k >= 0; --k) {
    const LinkSpec& l = c.link(k);
    if (l.joint == JointType::Revolute) {
      const double co = rot[2 * k], si = rot[2 * k + 1];
      const Eigen::Vector3d& ax = l.axis;
      v = co * v + si * ax.cross(v) + ((1 - co) * ax.dot(v)) * ax;
    } else {
      v += (a[k] + (b[k] - a[k]) * t) * l.axis;
    }
    v = l.origin * v;
    if (k > 0) v.x() += c.link(k - 1).length;
  }
  return c.base() * v;
}

}  // namespace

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
    const auto end_point = [&](double t) { return spatial_end_point(arms, a, b, t, ws.link.data()); };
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


double end_point_piece_length_adaptive(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                                       double spacing, double tolerance, TraceWorkspace& ws, double limit) {
  assert(spacing > 0 && tolerance > 0);
  constexpr double kCoarse = 8.0;  // the first segments: at most this many spacings of motion bound
  const Chain& c = arms.chain();
  const int m = c.dof();
  const bool planar = c.is_planar();
  const int last = planar ? -1 : arms.point(arms.num_points() - 1).link0;  // the joints that move the end-point
  const double bound = motion_bound(arms, a, b);
  // The end-point at the start of segment slot s plus `offset` (0 or one
  // half-turn of its depth: its midpoint, rotations written to slot `out`).
  const auto point = [&](int s, double t, int out, bool mid) -> Eigen::Vector3d {
    if (planar) {
      ws.q = a + (b - a) * t;
      compute_positions(arms, ws.q, ws.data);
      return ws.data.points.col(arms.num_points() - 1);
    }
    double* dst = ws.pending_rot.data() + 2 * m * out;
    if (mid) {
      const double* src = ws.pending_rot.data() + 2 * m * s;
      const double* h = ws.half_turn.data() + 2 * m * ws.pending[s].depth;
      for (int k = 0; k <= last; ++k) {
        const double co = src[2 * k], si = src[2 * k + 1], hc = h[2 * k], hs = h[2 * k + 1];
        dst[2 * k] = co * hc - si * hs;
        dst[2 * k + 1] = si * hc + co * hs;
      }
    }
    return spatial_end_point(arms, a, b, t, dst);
  };
  int levels = 0;  // depths of half_turn filled for this piece
  const auto fill_level = [&](int d) {
    double* h = ws.half_turn.data() + 2 * m * d;
    const double scale = std::ldexp(1.0, -(d + 1));
    for (int k = 0; k <= last; ++k) {
      const double angle = (b[k] - a[k]) * scale;
      if (d == 0 || std::abs(angle) > 1.0) {
        h[2 * k] = std::cos(angle);
        h[2 * k + 1] = std::sin(angle);
      } else {  // half the angle of depth d - 1 (|angle| <= 1: its cosine is positive)
        const double* up = h - 2 * m;
        const double co = std::sqrt(0.5 * (1.0 + up[2 * k]));
        h[2 * k] = co;
        h[2 * k + 1] = up[2 * k + 1] / (2.0 * co);
      }
    }
  };
  // Segments of motion bound beta = bound 2^-depth: split whatever their
  // chords while beta > kCoarse spacing, never once beta <= spacing.
  double taken = 0.0, pending = 0.0;  // the taken segments' lengths, the pending ones' chords
  auto& stack = ws.pending;
  int top = 0;
  {
    TraceWorkspace::Segment& s = stack[0];
    s.t0 = 0.0;
    s.depth = 0;
    if (!planar) {
      // Slot 1 holds the end's rotations for a moment (overwritten by the first split).
      double* r0 = ws.pending_rot.data();
      double* r1 = r0 + 2 * m;
      for (int k = 0; k <= last; ++k) {
        r0[2 * k] = std::cos(a[k]);
        r0[2 * k + 1] = std::sin(a[k]);
        r1[2 * k] = std::cos(b[k]);
        r1[2 * k + 1] = std::sin(b[k]);
      }
    }
    s.p0 = point(0, 0.0, 0, false);
    s.p1 = point(1, 1.0, 1, false);
    s.chord = (s.p1 - s.p0).norm();
    pending = s.chord;
    top = 1;
  }
  while (top > 0) {
    if (taken + pending > limit) break;
    const int i = top - 1;
    TraceWorkspace::Segment& s = stack[i];
    pending -= s.chord;
    const double beta = std::ldexp(bound, -s.depth);
    if (beta <= spacing || s.depth >= TraceWorkspace::kMaxDepth) {
      taken += s.chord;
      --top;
      continue;
    }
    if (s.depth >= levels) fill_level(levels++);
    const double tm = s.t0 + std::ldexp(1.0, -(s.depth + 1));
    const Eigen::Vector3d pm = point(i, tm, i + 1, true);  // its rotations into slot i + 1
    const double c0 = (pm - s.p0).norm(), c1 = (s.p1 - pm).norm(), h = c0 + c1;
    if (beta <= kCoarse * spacing && h - s.chord <= tolerance * h) {
      taken += h;
      --top;
      continue;
    }
    // Slot i keeps the left half (its rotations at t0), slot i + 1 the right one.
    TraceWorkspace::Segment& r = stack[i + 1];
    r.t0 = tm;
    r.depth = s.depth + 1;
    r.p0 = pm;
    r.p1 = s.p1;
    r.chord = c1;
    s.depth += 1;
    s.p1 = pm;
    s.chord = c0;
    pending += h;
    top = i + 2;
  }
  return top == 0 ? taken : taken + pending;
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
