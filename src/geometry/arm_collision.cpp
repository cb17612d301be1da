#include "varm/geometry/arm_collision.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "varm/error.hpp"

namespace varm {
namespace {

constexpr double kArmInf = std::numeric_limits<double>::infinity();
// A link segment shorter than this is zero-length (two joints at one point).
constexpr double kArmZeroLength = 1e-9;

std::string arm3d_pair_text(const LinkPair& p) {
  return "[" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + "]";
}

// Whether the gap between boxes [lo1, hi1] and [lo2, hi2] (per axis, 0
// where they overlap) is a lower bound >= `best` of every distance between
// what the boxes hold: the gap must be positive (a zero gap bounds nothing,
// the pair may penetrate) and at least `best`. Exact at every scale (squares
// only where they cannot overflow). Any 3-vector expressions (columns of the
// workspace's matrices are read in place).
template <class Lo1, class Hi1, class Lo2, class Hi2>
inline bool arm3d_boxes_beyond(const Lo1& lo1, const Hi1& hi1, const Lo2& lo2, const Hi2& hi2, double best) {
  double g[3], most = 0.0;
  for (int i = 0; i < 3; ++i) {
    g[i] = std::max(std::max(lo2[i] - hi1[i], lo1[i] - hi2[i]), 0.0);
    most = std::max(most, g[i]);
  }
  if (!(most > 0.0)) return false;
  if (best <= 0.0) return true;
  if (most >= best) return true;
  const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
  if (best < 1e150) return g2 >= best * best;
  return std::sqrt(g2) >= best;
}

// Whether a point at squared distance `d2` (a lower bound) from something,
// with `radius` (>= 0) to subtract, cannot come nearer than `best`. A slack
// of 1e-12 of |best| + radius keeps the test clear of the exact queries' own
// rounding (a few ulps of the same magnitudes); it decides nothing when
// best + radius is not positive or not finite (the caller measures the pair).
bool arm3d_point_beyond(double d2, double radius, double best) {
  const double reach = best + radius;
  if (!(reach > 0.0) || !(reach < 1e150)) return false;
  const double bound = reach + 1e-12 * (std::abs(best) + radius);
  return d2 > bound * bound;
}

// The squared distance from point c to the box [lo, hi] (0 inside).
template <class C>
inline double arm3d_point_box2(const C& c, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double g2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double g = std::max(std::max(lo[i] - c[i], c[i] - hi[i]), 0.0);
    g2 += g * g;
  }
  return g2;
}

Eigen::Vector3d closest_on_segment_3d(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      double& t) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return a + t * d;
}

// Each candidate pair of nearest points (s on the first segment, t on the second).
void consider_pair(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                   const Eigen::Vector3d& d, double s, double t, SegmentPair3d& best) {
  const Eigen::Vector3d p = a + s * (b - a), q = c + t * (d - c);
  const double dist = (q - p).norm();
  if (dist < best.distance) {
    best.distance = dist;
    best.s = s;
    best.t = t;
    best.on_first = p;
    best.on_second = q;
  }
}

}  // namespace

SegmentPair3d segment_segment_3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& d) {
  // Minimise |(a + s d1) - (c + t d2)|^2 over [0, 1]^2 (Ericson, Real-Time
  // Collision Detection, 5.1.9): the unconstrained s, clamped, then t for it,
  // clamped, then s again for a clamped t.
  const Eigen::Vector3d d1 = b - a, d2 = d - c, r = a - c;
  const double A = d1.squaredNorm(), E = d2.squaredNorm(), F = d2.dot(r);
  constexpr double tiny = std::numeric_limits<double>::min();
  double s = 0.0, t = 0.0;
  bool near_parallel = false;
  if (A <= tiny && E <= tiny) {
    s = t = 0.0;
  } else if (A <= tiny) {
    t = std::clamp(F / E, 0.0, 1.0);
  } else {
    const double C = d1.dot(r);
    if (E <= tiny) {
      s = std::clamp(-C / A, 0.0, 1.0);
    } else {
      const double B = d1.dot(d2);
      const double denom = A * E - B * B;  // A E sin^2 of the angle, >= 0
      near_parallel = denom <= 1e-6 * A * E;
      s = denom > 0.0 ? std::clamp((B * F - C * E) / denom, 0.0, 1.0) : 0.0;
      t = (B * s + F) / E;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-C / A, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((B - C) / A, 0.0, 1.0);
      }
    }
  }
  SegmentPair3d best;
  best.distance = kArmInf;
  consider_pair(a, b, c, d, s, t, best);
  if (near_parallel) {
    // The 2 x 2 system is ill-conditioned: the minimum over [0, 1]^2 is also
    // attained (or nearly) with an end-point of one segment; point-segment
    // distances are well-conditioned, so take the best of them too.
    double u = 0.0;
    closest_on_segment_3d(a, c, d, u);
    consider_pair(a, b, c, d, 0.0, u, best);
    closest_on_segment_3d(b, c, d, u);
    consider_pair(a, b, c, d, 1.0, u, best);
    closest_on_segment_3d(c, a, b, u);
    consider_pair(a, b, c, d, u, 0.0, best);
    closest_on_segment_3d(d, a, b, u);
    consider_pair(a, b, c, d, u, 1.0, best);
  }
  return best;
}

ArmCollisionModel::ArmCollisionModel(const Chain& chain, const std::vector<double>& link_radius,
                                     const std::vector<LinkPair>& ignore_self_pairs, bool self_collision) {
  const int m = chain.dof();
  const size_t given = link_radius.size();
  if (given != 1 && given != static_cast<size_t>(m))
    throw InputError("arm.link_radius", "one radius or " + std::to_string(m) + " (one per link)",
                     std::to_string(given) + " values");
  std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const double r = link_radius[given == 1 ? 0 : static_cast<size_t>(k)];
    if (!std::isfinite(r) || r < 0.0)
      throw InputError(given == 1 ? std::string("arm.link_radius")
                                  : "arm.link_radius[" + std::to_string(k + 1) + "]",
                       "a finite number >= 0 (m)", format_number(r));
    const Eigen::Vector3d end = chain.segment_end(k);
    prims[static_cast<size_t>(k)].push_back(chain.segment_length(k) < kArmZeroLength
                                                ? LinkPrimitive::sphere(Eigen::Vector3d::Zero(), r)
                                                : LinkPrimitive::capsule(Eigen::Vector3d::Zero(), end, r));
  }
  primitives_.reserve(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    primitives_.push_back(prims[static_cast<size_t>(k)][0]);
    primitive_link_.push_back(k);
  }
  link_begin_.resize(static_cast<size_t>(m) + 1);
  for (int k = 0; k <= m; ++k) link_begin_[static_cast<size_t>(k)] = k;
  build(chain, ignore_self_pairs, self_collision);
}

ArmCollisionModel ArmCollisionModel::with_primitives(const Chain& chain,
                                                     const std::vector<std::vector<LinkPrimitive>>& primitives,
                                                     const std::vector<LinkPair>& ignore_self_pairs,
                                                     bool self_collision) {
  ArmCollisionModel model;
  const int m = chain.dof();
  if (primitives.size() != static_cast<size_t>(m))
    throw InputError("arm.collision", std::to_string(m) + " lists of primitives (one per link)",
                     std::to_string(primitives.size()));
  model.link_begin_.push_back(0);
  for (int k = 0; k < m; ++k) {
    for (LinkPrimitive p : primitives[static_cast<size_t>(k)]) {
      const std::string field = "arm.collision[" + std::to_string(k + 1) + "]";
      if (!p.a.allFinite() || !p.b.allFinite())
        throw InputError(field, "finite end-points", "a non-finite value");
      if (!std::isfinite(p.radius) || p.radius < 0.0)
        throw InputError(field, "a radius >= 0 (m)", format_number(p.radius));
      if (p.kind == LinkPrimitive::Kind::Sphere) p.b = p.a;
      model.primitives_.push_back(p);
      model.primitive_link_.push_back(k);
    }
    model.link_begin_.push_back(static_cast<int>(model.primitives_.size()));
  }
  model.build(chain, ignore_self_pairs, self_collision);
  return model;
}

ArmCollisionModel ArmCollisionModel::with_self_pairs(const Chain& chain,
                                                     const std::vector<std::vector<LinkPrimitive>>& primitives,
                                                     const std::vector<LinkPair>& self_pairs) {
  ArmCollisionModel model = with_primitives(chain, primitives, {}, false);
  const int m = chain.dof();
  for (size_t i = 0; i < self_pairs.size(); ++i) {
    const LinkPair& p = self_pairs[i];
    if (p[0] < 0 || p[0] >= m || p[1] < 0 || p[1] >= m || p[0] == p[1])
      throw InputError("arm.self_pairs[" + std::to_string(i + 1) + "]",
                       "two different links in 0.." + std::to_string(m - 1) + " (0-based)", arm3d_pair_text(p));
    model.self_pairs_.push_back({std::min(p[0], p[1]), std::max(p[0], p[1])});
  }
  std::sort(model.self_pairs_.begin(), model.self_pairs_.end());
  model.self_pairs_.erase(std::unique(model.self_pairs_.begin(), model.self_pairs_.end()), model.self_pairs_.end());
  return model;
}

void ArmCollisionModel::build(const Chain& chain, const std::vector<LinkPair>& ignore, bool self_collision) {
  const int m = chain.dof();
  link_radius_.assign(static_cast<size_t>(m), 0.0);
  link_reach_.assign(static_cast<size_t>(m), 0.0);
  segment_length_.resize(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) segment_length_[static_cast<size_t>(k)] = chain.segment_end(k).norm();
  for (int p = 0; p < num_primitives(); ++p) {
    const LinkPrimitive& prim = primitives_[static_cast<size_t>(p)];
    const size_t k = static_cast<size_t>(primitive_link_[static_cast<size_t>(p)]);
    link_radius_[k] = std::max(link_radius_[k], prim.radius);
    // The farthest point of a capsule from the origin is within the radius of an end-point.
    link_reach_[k] = std::max(link_reach_[k], std::max(prim.a.norm(), prim.b.norm()) + prim.radius);
  }
  motion_bounds_ = LinkMotionBounds(chain, *this);
  std::vector<char> ignored(static_cast<size_t>(m) * static_cast<size_t>(m), 0);
  for (size_t i = 0; i < ignore.size(); ++i) {
    const LinkPair& p = ignore[i];
    if (p[0] < 1 || p[0] > m || p[1] < 1 || p[1] > m || p[0] == p[1])
      throw InputError("arm.ignore_self_pairs[" + std::to_string(i + 1) + "]",
                       "two different links in 1.." + std::to_string(m), arm3d_pair_text(p));
    const int lo = std::min(p[0], p[1]) - 1, hi = std::max(p[0], p[1]) - 1;
    ignored[static_cast<size_t>(lo) * static_cast<size_t>(m) + static_cast<size_t>(hi)] = 1;
  }
  if (!self_collision) return;
  for (int i = 0; i < m; ++i)
    for (int j = i + 1; j < m; ++j) {
      if (touch(i, j) || ignored[static_cast<size_t>(i) * static_cast<size_t>(m) + static_cast<size_t>(j)]) continue;
      if (link_begin(i) == link_end(i) || link_begin(j) == link_end(j)) continue;
      self_pairs_.push_back({i, j});
    }
}

bool ArmCollisionModel::touch(int i, int j) const {
  if (i > j) std::swap(i, j);
  for (int k = i + 1; k < j; ++k)
    if (segment_length_[static_cast<size_t>(k)] >= kArmZeroLength) return false;
  return i != j;
}

ArmCollisionData::ArmCollisionData(const ArmCollisionModel& model)
    : a(3, model.num_primitives()),
      b(3, model.num_primitives()),
      lo(3, model.num_primitives()),
      hi(3, model.num_primitives()),
      link_lo(3, model.num_links()),
      link_hi(3, model.num_links()),
      nearest(static_cast<size_t>(model.num_links())),
      link_clearance(model.num_links()),
      link_bound(model.num_links()),
      shape_clearance(model.num_links()),
      pair_clearance(static_cast<Eigen::Index>(model.self_pairs().size())) {
  int most = 0;
  for (int k = 0; k < model.num_links(); ++k) most = std::max(most, model.link_end(k) - model.link_begin(k));
  near_first.resize(static_cast<size_t>(most));
  near_second.resize(static_cast<size_t>(most));
}

void place_primitives(const ArmCollisionModel& model, const KinematicsData& kin, ArmCollisionData& data) {
  for (int k = 0; k < model.num_links(); ++k) {
    const Eigen::Isometry3d& f = kin.frames[static_cast<size_t>(k)];
    Eigen::Vector3d llo = Eigen::Vector3d::Constant(kArmInf), lhi = Eigen::Vector3d::Constant(-kArmInf);
    for (int p = model.link_begin(k); p < model.link_end(k); ++p) {
      const LinkPrimitive& prim = model.primitive(p);
      if (prim.kind == LinkPrimitive::Kind::Sphere) {  // one point: its box is the centre +- r
        const Eigen::Vector3d c = f * prim.a;
        data.a.col(p) = c;
        data.b.col(p) = c;
        const Eigen::Vector3d plo = c.array() - prim.radius, phi = c.array() + prim.radius;
        data.lo.col(p) = plo;
        data.hi.col(p) = phi;
        llo = llo.cwiseMin(plo);
        lhi = lhi.cwiseMax(phi);
        continue;
      }
      data.a.col(p) = f * prim.a;
      data.b.col(p) = prim.kind == LinkPrimitive::Kind::Sphere ? data.a.col(p) : f * prim.b;
      data.lo.col(p) = data.a.col(p).cwiseMin(data.b.col(p)).array() - prim.radius;
      data.hi.col(p) = data.a.col(p).cwiseMax(data.b.col(p)).array() + prim.radius;
      llo = llo.cwiseMin(data.lo.col(p));
      lhi = lhi.cwiseMax(data.hi.col(p));
    }
    data.link_lo.col(k) = llo;
    data.link_hi.col(k) = lhi;
  }
}

namespace {

// Link k's primitives against every shape: the nearest into `best` when
// below best.distance. A shape is skipped when the link's box (then the
// primitive's) is no nearer. True when stopping at a contact.
// Link k's primitives against shape o: the nearest into `best` when below
// best.distance, skipped when the link's box (then the primitive's) is no
// nearer. True when stopping at a contact.
bool arm3d_link_shape(const ArmCollisionModel& model, const Shapes& shapes, const ArmCollisionData& data, int k,
                      int o, bool stop_at_contact, ArmClearance& best) {
  const bool single = model.link_end(k) - model.link_begin(k) == 1;
  const Eigen::AlignedBox3d& box = shapes.box(o);
  if (arm3d_boxes_beyond(data.link_lo.col(k), data.link_hi.col(k), box.min(), box.max(), best.distance)) return false;
  for (int p = model.link_begin(k); p < model.link_end(k); ++p) {
    const LinkPrimitive& prim = model.primitive(p);
    const double r = prim.radius;
    if (prim.kind == LinkPrimitive::Kind::Sphere) {
      // A sphere: its centre's distance to the shape's box, less r, bounds it.
      if (arm3d_point_beyond(arm3d_point_box2(data.a.col(p), box.min(), box.max()), r, best.distance)) continue;
    } else if (!single &&
               arm3d_boxes_beyond(data.lo.col(p), data.hi.col(p), box.min(), box.max(), best.distance)) {
      continue;
    }
    // The query is exact below `limit` only (above, any value >= limit): a
    // value at or above it is not a distance, however it rounds less r.
    // One ulp up, so that no distance nearer than best by rounding is missed.
    const double limit = std::nextafter(best.distance + r, kArmInf);
    const ShapeProximity s = segment_proximity(shapes[o], data.a.col(p), data.b.col(p), limit);
    if (!(s.distance < limit)) continue;
    const double d = s.distance - r;
    if (d < best.distance) {
      best.distance = d;
      best.link = k;
      best.primitive = p;
      best.obstacle = o;
      best.other_link = best.other_primitive = -1;
      best.on_link = s.on_segment;
      best.on_other = s.on_shape;
      if (stop_at_contact && d <= 0.0) return true;
    }
  }
  return false;
}

// Link k's primitives against every shape (arm3d_link_shape each).
bool arm3d_link_shapes(const ArmCollisionModel& model, const Shapes& shapes, const ArmCollisionData& data, int k,
                       bool stop_at_contact, ArmClearance& best) {
  if (model.link_begin(k) == model.link_end(k)) return false;
  for (int o = 0; o < shapes.size(); ++o)
    if (arm3d_link_shape(model, shapes, data, k, o, stop_at_contact, best)) return true;
  return false;
}

// A link pair's distance d (primitives p of link i, q of link j, with their
// nearest points) into `best` when it is nearer; true when it stops the query.
bool arm3d_take_pair(double d, int i, int p, int j, int q, const Eigen::Vector3d& on_first,
                     const Eigen::Vector3d& on_second, bool stop_at_contact, ArmClearance& best) {
  if (!(d < best.distance)) return false;
  best.distance = d;
  best.link = i;
  best.primitive = p;
  best.obstacle = -1;
  best.other_link = j;
  best.other_primitive = q;
  best.on_link = on_first;
  best.on_other = on_second;
  return stop_at_contact && d <= 0.0;
}

// Primitives p and q (of links i and j) against each other, into `best`.
// Two spheres: the distance of their centres, as segment_segment_3d gives it
// for two points, skipped when its square cannot beat `best`.
bool arm3d_primitive_pair(const ArmCollisionModel& model, const ArmCollisionData& data, int i, int j, int p, int q,
                          bool stop_at_contact, ArmClearance& best) {
  const LinkPrimitive& pp = model.primitive(p);
  const LinkPrimitive& pq = model.primitive(q);
  double dist;
  Eigen::Vector3d on_first, on_second;
  if (pp.kind == LinkPrimitive::Kind::Sphere && pq.kind == LinkPrimitive::Kind::Sphere) {
    on_first = data.a.col(p);
    on_second = data.a.col(q);
    const double d2 = (on_second - on_first).squaredNorm();
    if (arm3d_point_beyond(d2, pp.radius + pq.radius, best.distance)) return false;
    dist = (on_second - on_first).norm();
  } else {
    if (arm3d_boxes_beyond(data.lo.col(p), data.hi.col(p), data.lo.col(q), data.hi.col(q), best.distance))
      return false;
    const SegmentPair3d s = segment_segment_3d(data.a.col(p), data.b.col(p), data.a.col(q), data.b.col(q));
    dist = s.distance;
    on_first = s.on_first;
    on_second = s.on_second;
  }
  return arm3d_take_pair(dist - pp.radius - pq.radius, i, p, j, q, on_first, on_second, stop_at_contact, best);
}

// The primitives of links i and j against each other, into `best`. With
// several primitives, first those of each link whose box is within best of
// the other link's box (best only falls, so none that could beat it is left
// out), then the pairs among them in the same order as without.
bool arm3d_link_pair(const ArmCollisionModel& model, ArmCollisionData& data, int i, int j, bool stop_at_contact,
                     ArmClearance& best) {
  if (arm3d_boxes_beyond(data.link_lo.col(i), data.link_hi.col(i), data.link_lo.col(j), data.link_hi.col(j),
                         best.distance))
    return false;
  const int ni = model.link_end(i) - model.link_begin(i), nj = model.link_end(j) - model.link_begin(j);
  if (ni == 1 && nj == 1) {
    const int p = model.link_begin(i), q = model.link_begin(j);
    const SegmentPair3d s = segment_segment_3d(data.a.col(p), data.b.col(p), data.a.col(q), data.b.col(q));
    return arm3d_take_pair(s.distance - model.primitive(p).radius - model.primitive(q).radius, i, p, j, q,
                           s.on_first, s.on_second, stop_at_contact, best);
  }
  int count_i = 0, count_j = 0;
  for (int p = model.link_begin(i); p < model.link_end(i); ++p)
    if (!arm3d_boxes_beyond(data.lo.col(p), data.hi.col(p), data.link_lo.col(j), data.link_hi.col(j), best.distance))
      data.near_first[static_cast<size_t>(count_i++)] = p;
  if (count_i == 0) return false;
  for (int q = model.link_begin(j); q < model.link_end(j); ++q)
    if (!arm3d_boxes_beyond(data.lo.col(q), data.hi.col(q), data.link_lo.col(i), data.link_hi.col(i), best.distance))
      data.near_second[static_cast<size_t>(count_j++)] = q;
  for (int u = 0; u < count_i; ++u)
    for (int v = 0; v < count_j; ++v)
      if (arm3d_primitive_pair(model, data, i, j, data.near_first[static_cast<size_t>(u)],
                               data.near_second[static_cast<size_t>(v)], stop_at_contact, best))
        return true;
  return false;
}

ArmClearance arm3d_nearest(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                           ArmCollisionData& data, double cutoff, bool stop_at_contact) {
  place_primitives(model, kin, data);
  ArmClearance best;
  best.distance = cutoff;
  for (int k = 0; k < model.num_links(); ++k)
    if (arm3d_link_shapes(model, shapes, data, k, stop_at_contact, best)) return best;
  for (const LinkPair& pair : model.self_pairs())
    if (arm3d_link_pair(model, data, pair[0], pair[1], stop_at_contact, best)) return best;
  return best;
}

}  // namespace

ArmClearance arm_clearance_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                              ArmCollisionData& data, double cutoff) {
  return arm3d_nearest(model, shapes, kin, data, cutoff, false);
}

LinkMotionBounds::LinkMotionBounds(const Chain& chain, const ArmCollisionModel& model) {
  const int m = chain.dof();
  for (int k = 0; k < m; ++k) {
    reach_.push_back(model.link_reach(k));
    segment_.push_back(model.segment_length(k));
    revolute_.push_back(chain.link(k).joint == JointType::Revolute);
  }
}

void LinkMotionBounds::compute(const Eigen::Ref<const Eigen::VectorXd>& qa, const Eigen::Ref<const Eigen::VectorXd>& qb,
                               Eigen::Ref<Eigen::VectorXd> out) const {
  // Running sums over j <= k: turn = sum |dq_j| (revolute), lever = sum |dq_j|
  // sum_{i=j}^{k-1} L_i (revolute), slide = sum |dq_j| (prismatic).
  double turn = 0.0, lever = 0.0, slide = 0.0;
  const int m = dof();
  for (int k = 0; k < m; ++k) {
    const size_t ku = static_cast<size_t>(k);
    if (k > 0) {
      double link = segment_[ku - 1];
      if (!revolute_[ku]) link += std::max(std::abs(qa[k]), std::abs(qb[k]));
      lever += turn * link;
    }
    const double dq = std::abs(qb[k] - qa[k]);
    if (revolute_[ku])
      turn += dq;
    else
      slide += dq;
    out[k] = lever + turn * reach_[ku] + slide;
  }
}

void link_clearances_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                        ArmCollisionData& data, Eigen::Ref<Eigen::VectorXd> out, double cutoff) {
  place_primitives(model, kin, data);
  for (int k = 0; k < model.num_links(); ++k) {
    ArmClearance& c = data.nearest[static_cast<size_t>(k)];
    c = ArmClearance();
    c.distance = cutoff;
    arm3d_link_shapes(model, shapes, data, k, false, c);
    out[k] = data.shape_clearance[k] = c.distance;
  }
  // A pair's distance is the same from either link: measured once, and
  // skipped when it cannot lower either link's clearance. The first pair
  // that lowers a link's is its nearest, as link_nearest_3d finds it.
  // The pair's value (exact, or the starting bound it did not beat: the
  // clearances only fall, so it stays >= both links' final ones).
  Eigen::Index e = 0;
  for (const LinkPair& pair : model.self_pairs()) {
    ArmClearance c;
    c.distance = std::max(out[pair[0]], out[pair[1]]);
    arm3d_link_pair(model, data, pair[0], pair[1], false, c);
    data.pair_clearance[e++] = c.distance;
    for (const int k : pair)
      if (c.distance < out[k]) {
        out[k] = c.distance;
        data.nearest[static_cast<size_t>(k)] = c;
      }
  }
}

ArmClearance link_nearest_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                             ArmCollisionData& data, int k, double cutoff) {
  place_primitives(model, kin, data);
  ArmClearance best;
  best.distance = cutoff;
  arm3d_link_shapes(model, shapes, data, k, false, best);
  for (const LinkPair& pair : model.self_pairs())
    if (pair[0] == k || pair[1] == k) arm3d_link_pair(model, data, pair[0], pair[1], false, best);
  return best;
}

ArmClearance link_shape_nearest_3d(const ArmCollisionModel& model, const Shapes& shapes, const ArmCollisionData& data,
                                   int k, int o, double cutoff) {
  ArmClearance best;
  best.distance = cutoff;
  if (model.link_begin(k) != model.link_end(k)) arm3d_link_shape(model, shapes, data, k, o, false, best);
  return best;
}

ArmClearance link_pair_nearest_3d(const ArmCollisionModel& model, ArmCollisionData& data, int i, int j,
                                  double cutoff) {
  ArmClearance best;
  best.distance = cutoff;
  if (model.link_begin(i) != model.link_end(i) && model.link_begin(j) != model.link_end(j))
    arm3d_link_pair(model, data, i, j, false, best);
  return best;
}

bool in_collision_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                     ArmCollisionData& data) {
  // Only pairs that may touch are measured: a positive cutoff below every
  // positive distance that matters.
  return arm3d_nearest(model, shapes, kin, data, std::numeric_limits<double>::denorm_min(), true).distance <= 0.0;
}

}  // namespace varm
