#include "varm/geometry/sphere_check.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "sphere_kernel.hpp"
#include "varm/error.hpp"

namespace varm {

namespace {

constexpr double kScPi = 3.14159265358979323846;
constexpr std::int64_t kMaxMotionSamples = 1000000000;

// The float at or above v (so that an inflated radius never shrinks); for
// v >= 0 the next float up is the next bit pattern (cheap: motion_valid
// rounds every radius of the motion).
inline float round_up(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) < v) {
    if (f >= 0.0f && f < std::numeric_limits<float>::max()) {
      std::uint32_t u;
      std::memcpy(&u, &f, sizeof u);
      ++u;
      std::memcpy(&f, &u, sizeof f);
    } else {
      f = std::nextafter(f, std::numeric_limits<float>::infinity());
    }
  }
  return f;
}

void store(float* out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) out[i] = static_cast<float>(v[i]);
}

void store_rows(float* out, const Eigen::Matrix3d& m) {  // row-major
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out[3 * r + c] = static_cast<float>(m(r, c));
}

void check_option(const char* field, double value, double lo, double hi) {
  if (!(std::isfinite(value) && value >= lo && value <= hi))
    throw InputError(std::string("sphere_check.") + field,
                     "a finite number in [" + format_number(lo) + ", " + format_number(hi) + "] m",
                     format_number(value));
}

bool cpu_has_avx2() {
#if (defined(__x86_64__) || defined(__i386__)) && (defined(__GNUC__) || defined(__clang__))
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

// The joint value as the kernels take it: a revolute one reduced to [-pi, pi]
// (exactly, in double), then rounded to float.
inline float kernel_value(double v, bool revolute) {
  if (revolute && std::abs(v) > kScPi) v = std::remainder(v, 2 * kScPi);
  return static_cast<float>(v);
}

}  // namespace

struct SphereChecker::Impl {
  std::vector<detail::SkJoint> joints;
  std::vector<detail::SkShape> shapes;
  std::vector<detail::SkLinkPair> link_pairs;
  std::vector<int> link_begin, pairs_of_link, sphere_pairs;
  std::vector<float> local, r_obs, r_self, bound;  // r_obs, bound[5k + 3] at the full margin
  std::vector<float> pair_full;                    // per link pair: the full margin
  std::vector<char> revolute;
  std::vector<double> link_reach, segment_length;
  std::vector<double> radius;        // per sphere
  std::vector<double> bound_extent;  // per link: max over its spheres of |centre - bound centre| + radius
  LinkMotionBounds motion_bounds;    // B_k of motion_valid's margins
  detail::SkModel km;

  // The kernel's radii against the shapes with link k's spheres at
  // margin[k] (m entries): r_obs = radius + margin + eps, and each link's
  // bound 2 eps larger than its spheres (centres and the pairs' radius
  // bound[5k + 4] copied from `bound`). out_obs: a float per sphere;
  // out_bound: 5 per link.
  void radii(const double* margin, double eps, float* out_obs, float* out_bound) const {
    const int m = static_cast<int>(joints.size());
    for (int k = 0; k < m; ++k) {
      const double mk = margin[k];
      for (int i = link_begin[static_cast<size_t>(k)]; i < link_begin[static_cast<size_t>(k) + 1]; ++i)
        out_obs[i] = round_up(radius[static_cast<size_t>(i)] + mk + eps);
      float* b = out_bound + 5 * k;
      const float* from = bound.data() + 5 * k;
      b[0] = from[0];
      b[1] = from[1];
      b[2] = from[2];
      b[4] = from[4];
      if (link_begin[static_cast<size_t>(k)] == link_begin[static_cast<size_t>(k) + 1]) {
        b[3] = 0.0f;
        continue;
      }
      b[3] = round_up(bound_extent[static_cast<size_t>(k)] + mk + eps + 2 * eps);
    }
  }

  // P_ij: how far link j's points move relative to link i's frame in the
  // motion a -> b (i < j; i = -1: in the world, LinkMotionBounds' B_j), as
  // LinkMotionBounds::compute with the sums over the joints i+1 .. j only
  // (joints 0 .. i move both links together: their distance stays). `dq`:
  // |b - a| per joint; `lever_len`: L_t (segment_length(t), plus the slide
  // of joint t+1 when it is prismatic).
  double relative_bound(const double* dq, const double* lever_len, int i, int j) const {
    double turn = 0.0, lever = 0.0, slide = 0.0;
    for (int k = i + 1; k <= j; ++k) {
      const size_t ku = static_cast<size_t>(k);
      if (k > i + 1) lever += turn * lever_len[ku - 1];
      if (revolute[ku])
        turn += dq[ku];
      else
        slide += dq[ku];
    }
    return lever + turn * link_reach[static_cast<size_t>(j)] + slide;
  }
};

SphereChecker::SphereChecker(const Chain& chain, const ArmCollisionModel& model, const Shapes& shapes,
                             const SphereCheckOptions& options)
    : options_(options), dof_(chain.dof()) {
  check_option("margin", options.margin, 0.0, 1e3);
  check_option("motion_step", options.motion_step, 1e-6, 1e3);
  const int m = dof_;
  if (model.num_links() != m)
    throw InputError("arm.collision", std::to_string(m) + " lists of primitives (one per link)",
                     std::to_string(model.num_links()));
  for (int p = 0; p < model.num_primitives(); ++p)
    if (model.primitive(p).kind != LinkPrimitive::Kind::Sphere)
      throw InputError("arm.collision[" + std::to_string(model.primitive_link(p) + 1) + "]",
                       "spheres only (the sphere checker)", "a capsule");
  num_spheres_ = model.num_primitives();
  if (num_spheres_ + m > detail::kSkMaxItems)
    throw InputError("arm.collision", "at most " + std::to_string(detail::kSkMaxItems) + " spheres and links in all",
                     std::to_string(num_spheres_) + " spheres on " + std::to_string(m) + " links");

  auto impl = std::make_unique<Impl>();
  Impl& d = *impl;

  // The size S of the float error bound (see the header).
  double size = chain.base().translation().norm();
  double max_reach = 0.0, max_radius = 0.0;
  for (int k = 0; k < m; ++k) {
    const LinkSpec& link = chain.link(k);
    size += link.origin.translation().norm() + link.length;
    if (link.joint == JointType::Prismatic && link.limits)
      size += std::max(std::abs(link.limits->lower), std::abs(link.limits->upper));
    max_reach = std::max(max_reach, model.link_reach(k));
  }
  for (int p = 0; p < num_spheres_; ++p) max_radius = std::max(max_radius, model.primitive(p).radius);
  double shape_size = 0.0;
  for (const Shape& s : shapes.all()) {
    double extent = 0.0;
    switch (s.kind()) {
      case ShapeKind::Plane: extent = std::abs(s.offset()); break;
      case ShapeKind::Capsule: extent = std::max(s.a().norm(), s.b().norm()) + s.radius(); break;
      case ShapeKind::Mesh: {
        const Eigen::AlignedBox3d box = s.bounds();
        extent = std::max(box.min().norm(), box.max().norm());
        break;
      }
      default: extent = s.center().norm() + s.half_size().norm() + s.radius(); break;
    }
    shape_size = std::max(shape_size, extent);
  }
  size += max_reach + shape_size + options.margin + max_radius;
  eps_ = 64.0 * (m + 4) * std::ldexp(1.0, -24) * size;

  // Joints: T_0 = base * origin_0, T_k = Translation(length_{k-1} x) * origin_k,
  // turned so that each revolute axis is z (sphere_kernel.hpp).
  d.joints.resize(static_cast<size_t>(m));
  d.revolute.resize(static_cast<size_t>(m));
  std::vector<Eigen::Matrix3d, Eigen::aligned_allocator<Eigen::Matrix3d>> turn(static_cast<size_t>(m));  // B_k
  Eigen::Matrix3d prev = Eigen::Matrix3d::Identity();                                                  // B_{k-1}
  for (int k = 0; k < m; ++k) {
    const LinkSpec& link = chain.link(k);
    const Eigen::Isometry3d T =
        k == 0 ? chain.base() * link.origin
               : Eigen::Isometry3d(Eigen::Translation3d(chain.link(k - 1).length, 0.0, 0.0)) * link.origin;
    const Eigen::Vector3d a = link.axis.normalized();
    const bool revolute = link.joint == JointType::Revolute;
    Eigen::Matrix3d B = Eigen::Matrix3d::Identity();
    if (revolute && a != Eigen::Vector3d::UnitZ()) {  // columns e1, a x e1, a
      const Eigen::Vector3d other = std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
      const Eigen::Vector3d e1 = (other - other.dot(a) * a).normalized();
      B << e1, a.cross(e1), a;
    }
    turn[static_cast<size_t>(k)] = B;
    detail::SkJoint& j = d.joints[static_cast<size_t>(k)];
    const Eigen::Matrix3d A = prev.transpose() * T.linear() * B;
    store(j.t, prev.transpose() * T.translation());
    store_rows(j.A, A);
    j.is_perm = 1;
    for (int c = 0; c < 3; ++c) {
      int ones = 0;
      for (int r = 0; r < 3; ++r) {
        const double v = A(r, c);
        if (std::abs(std::abs(v) - 1.0) < 1e-12) {
          ++ones;
          j.perm[c] = r;
          j.sign[c] = v > 0 ? 1.0f : -1.0f;
        } else if (std::abs(v) >= 1e-12) {
          j.is_perm = 0;
        }
      }
      if (ones != 1) j.is_perm = 0;
    }
    d.revolute[static_cast<size_t>(k)] = revolute;
    if (!revolute) {
      j.prismatic = 1;
      store(j.pa, A * a);
    }
    prev = B;
    d.link_reach.push_back(model.link_reach(k));
    d.segment_length.push_back(model.segment_length(k));
  }

  // Spheres (in the model's order: by link) and a bound per link (its radii
  // from Impl::radii, here at the full margin; motion_valid's per link).
  d.link_begin.resize(static_cast<size_t>(m) + 1);
  d.bound.assign(5 * static_cast<size_t>(m), 0.0f);
  d.bound_extent.assign(static_cast<size_t>(m), 0.0);
  for (int k = 0; k < m; ++k) {
    d.link_begin[static_cast<size_t>(k)] = model.link_begin(k);
    if (model.link_begin(k) == model.link_end(k)) continue;
    Eigen::AlignedBox3d box;
    for (int p = model.link_begin(k); p < model.link_end(k); ++p) box.extend(model.primitive(p).a);
    const Eigen::Vector3d centre = box.center();
    double extent = 0.0;
    for (int p = model.link_begin(k); p < model.link_end(k); ++p)
      extent = std::max(extent, (model.primitive(p).a - centre).norm() + model.primitive(p).radius);
    d.bound_extent[static_cast<size_t>(k)] = extent;
    store(d.bound.data() + 5 * k, turn[static_cast<size_t>(k)].transpose() * centre);
  }
  d.link_begin[static_cast<size_t>(m)] = num_spheres_;
  for (int p = 0; p < num_spheres_; ++p) {
    const LinkPrimitive& s = model.primitive(p);
    const Eigen::Vector3d c = turn[static_cast<size_t>(model.primitive_link(p))].transpose() * s.a;
    for (int i = 0; i < 3; ++i) d.local.push_back(static_cast<float>(c[i]));
    d.radius.push_back(s.radius);
  }
  d.r_obs.resize(static_cast<size_t>(num_spheres_));
  d.r_self.resize(static_cast<size_t>(num_spheres_));
  for (int p = 0; p < num_spheres_; ++p) d.r_self[static_cast<size_t>(p)] = round_up(d.radius[static_cast<size_t>(p)] + eps_);
  for (int k = 0; k < m; ++k)
    if (model.link_begin(k) != model.link_end(k))
      d.bound[5 * static_cast<size_t>(k) + 4] = round_up(d.bound_extent[static_cast<size_t>(k)] + eps_ + 2 * eps_);
  {
    const std::vector<double> full(static_cast<size_t>(m), options.margin);
    d.radii(full.data(), eps_, d.r_obs.data(), d.bound.data());
  }
  d.motion_bounds = LinkMotionBounds(chain, model);

  // Shapes in float, each with a bounding sphere (eps larger).
  for (const Shape& s : shapes.all()) {
    detail::SkShape f;
    Eigen::Vector3d centre = s.center();
    double reach = 0.0;
    switch (s.kind()) {
      case ShapeKind::Sphere:
        f.kind = detail::kSkSphere;
        store(f.p, s.center());
        f.p[3] = round_up(s.radius());
        reach = s.radius();
        break;
      case ShapeKind::Mesh: {
        // Its bounding box: conservative, coarse (supported() false).
        supported_ = false;
        const Eigen::AlignedBox3d box = s.bounds();
        f.kind = detail::kSkBox;
        centre = box.center();
        store(f.p, centre);
        store_rows(f.p + 3, Eigen::Matrix3d::Identity());
        for (int i = 0; i < 3; ++i) f.p[12 + i] = round_up(0.5 * box.sizes()[i]);
        reach = 0.5 * box.sizes().norm();
        break;
      }
      case ShapeKind::Box:
        f.kind = detail::kSkBox;
        store(f.p, s.center());
        store_rows(f.p + 3, s.rotation().transpose());  // rows: the box's axes
        for (int i = 0; i < 3; ++i) f.p[12 + i] = round_up(s.half_size()[i]);
        reach = s.half_size().norm();
        break;
      case ShapeKind::Capsule: {
        f.kind = detail::kSkCapsule;
        const Eigen::Vector3d dir = s.b() - s.a();
        double radius = s.radius();
        store(f.p, s.a());
        const float dd = static_cast<float>(dir.squaredNorm());
        if (dd > 1e-20f) {
          store(f.p + 3, dir);
          f.p[6] = 1.0f / dd;
        } else {
          radius += dir.norm();  // a sphere at a, around the whole capsule
        }
        f.p[7] = round_up(radius);
        centre = 0.5 * (s.a() + s.b());
        reach = 0.5 * dir.norm() + s.radius();
        break;
      }
      case ShapeKind::Cylinder:
      case ShapeKind::Cone:  // its enclosing cylinder: the same centre, axis, radius and length
        f.kind = detail::kSkCylinder;
        store(f.p, s.center());
        store(f.p + 3, s.axis());
        f.p[6] = round_up(s.radius());
        f.p[7] = round_up(s.half_size().z());
        reach = std::hypot(s.radius(), s.half_size().z());
        break;
      case ShapeKind::Plane:
        f.kind = detail::kSkPlane;
        store(f.p, s.axis());
        f.p[3] = static_cast<float>(s.offset());
        break;
    }
    store(f.bound, centre);
    f.bound[3] = round_up(reach + 2 * eps_);
    d.shapes.push_back(f);
  }

  // Self pairs, ordered by their later link (checked as soon as it is placed).
  std::vector<LinkPair> pairs = model.self_pairs();
  std::sort(pairs.begin(), pairs.end(),
            [](const LinkPair& x, const LinkPair& y) { return x[1] != y[1] ? x[1] < y[1] : x[0] < y[0]; });
  d.pairs_of_link.assign(static_cast<size_t>(m) + 1, 0);
  for (const LinkPair& lp : pairs) {
    detail::SkLinkPair p;
    p.a = lp[0];
    p.b = lp[1];
    p.begin = static_cast<int>(d.sphere_pairs.size() / 2);
    for (int i = model.link_begin(lp[0]); i < model.link_end(lp[0]); ++i)
      for (int j = model.link_begin(lp[1]); j < model.link_end(lp[1]); ++j) {
        d.sphere_pairs.push_back(i);
        d.sphere_pairs.push_back(j);
      }
    p.end = static_cast<int>(d.sphere_pairs.size() / 2);
    d.link_pairs.push_back(p);
    ++d.pairs_of_link[static_cast<size_t>(lp[1]) + 1];
  }
  for (int k = 0; k < m; ++k) d.pairs_of_link[static_cast<size_t>(k) + 1] += d.pairs_of_link[static_cast<size_t>(k)];
  d.pair_full.assign(d.link_pairs.size(), round_up(options.margin));

  detail::SkModel& km = d.km;
  km.dof = m;
  km.joints = d.joints.data();
  km.link_begin = d.link_begin.data();
  km.local = d.local.data();
  km.r_obs = d.r_obs.data();
  km.r_self = d.r_self.data();
  km.bound = d.bound.data();
  km.n_shapes = static_cast<int>(d.shapes.size());
  km.shapes = d.shapes.data();
  km.link_pairs = d.link_pairs.data();
  km.pairs_of_link = d.pairs_of_link.data();
  km.sphere_pairs = d.sphere_pairs.data();
  km.pair_margin = d.pair_full.data();
  impl_ = std::move(impl);

  lanes_ = !options.force_scalar && cpu_has_avx2() ? 8 : 1;
}

SphereChecker::~SphereChecker() = default;
SphereChecker::SphereChecker(SphereChecker&&) noexcept = default;
SphereChecker& SphereChecker::operator=(SphereChecker&&) noexcept = default;

int SphereChecker::num_sphere_pairs() const { return static_cast<int>(impl_->sphere_pairs.size() / 2); }

namespace {
std::uint32_t run(const detail::SkModel& km, const float* soa, std::uint32_t live, bool stop_any, bool wide) {
#if defined(__x86_64__) || defined(__i386__)
  if (wide) return detail::sphere_kernel_avx2(km, soa, live, stop_any);
#else
  (void)wide;
#endif
  return detail::sphere_kernel_scalar(km, soa, live, stop_any);
}
}  // namespace

bool SphereChecker::valid(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  assert(q.size() == dof_);
  float soa[detail::kSkMaxItems];
  for (int k = 0; k < dof_; ++k) {
    if (!std::isfinite(q[k])) return false;
    soa[k] = kernel_value(q[k], impl_->revolute[static_cast<size_t>(k)]);
  }
  return run(impl_->km, soa, 1u, true, false) == 0;
}

std::uint64_t SphereChecker::valid_batch(const Eigen::Ref<const Eigen::MatrixXd>& qs) const {
  assert(qs.rows() == dof_ && qs.cols() <= 64);
  const int n = static_cast<int>(qs.cols());
  const int w = lanes_;
  float soa[detail::kSkMaxItems * 8];
  std::uint64_t ok = 0;
  for (int first = 0; first < n; first += w) {
    std::uint32_t live = 0;
    for (int l = 0; l < w; ++l) {
      const int col = std::min(first + l, n - 1);  // lanes past the end: copies of the last column
      bool finite = true;
      for (int k = 0; k < dof_; ++k) finite = finite && std::isfinite(qs(k, col));
      for (int k = 0; k < dof_; ++k)
        soa[k * w + l] = finite ? kernel_value(qs(k, col), impl_->revolute[static_cast<size_t>(k)]) : 0.0f;
      if (finite && first + l < n) live |= 1u << l;
    }
    const std::uint32_t hits = run(impl_->km, soa, live, false, w > 1);
    ok |= static_cast<std::uint64_t>(live & ~hits) << first;
  }
  return ok;
}

std::int64_t SphereChecker::motion_plan(const Eigen::Ref<const Eigen::VectorXd>& a,
                                        const Eigen::Ref<const Eigen::VectorXd>& b, double* bounds) const {
  // n = max(1, ceil(max_k B_k / (2 step))): between two samples link k moves
  // at most x_k = B_k / n <= 2 step, and every configuration is within half
  // of that of a sample (SphereCheckOptions::motion_step).
  Eigen::Map<Eigen::VectorXd> B(bounds, dof_);
  impl_->motion_bounds.compute(a, b, B);
  double top = 0.0;
  for (int k = 0; k < dof_; ++k) {
    if (!std::isfinite(bounds[k])) return -1;
    top = std::max(top, bounds[k]);
  }
  const double n = std::ceil(top / (2.0 * options_.motion_step));
  if (!(n <= static_cast<double>(kMaxMotionSamples))) return -1;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(n));
}

std::int64_t SphereChecker::motion_samples(const Eigen::Ref<const Eigen::VectorXd>& a,
                                           const Eigen::Ref<const Eigen::VectorXd>& b) const {
  assert(a.size() == dof_ && b.size() == dof_);
  double bounds[detail::kSkMaxItems];
  return motion_plan(a, b, bounds);
}

namespace {
// max(0, margin - step + min(x / 2, step)) (<= margin): a link's or a link
// pair's margin in a motion in which it moves (relatively) x between two samples.
inline double motion_margin(double margin, double step, double x) {
  return std::min(margin, std::max(0.0, margin - step + std::min(0.5 * x, step)));
}
}  // namespace

bool SphereChecker::motion_margins(const Eigen::Ref<const Eigen::VectorXd>& a, const Eigen::Ref<const Eigen::VectorXd>& b,
                                   Eigen::Ref<Eigen::VectorXd> out) const {
  assert(a.size() == dof_ && b.size() == dof_ && out.size() == dof_);
  if (!a.allFinite() || !b.allFinite()) return false;
  double bounds[detail::kSkMaxItems];
  const std::int64_t n = motion_plan(a, b, bounds);
  if (n < 0) return false;
  const double samples = static_cast<double>(n);
  for (int k = 0; k < dof_; ++k) out[k] = motion_margin(options_.margin, options_.motion_step, bounds[k] / samples);
  return true;
}

bool SphereChecker::motion_valid(const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& b, bool check_start) const {
  assert(a.size() == dof_ && b.size() == dof_);
  if (!a.allFinite() || !b.allFinite()) return false;
  const Impl& d = *impl_;
  double margin[detail::kSkMaxItems];  // B_k, then m_k
  const std::int64_t n = motion_plan(a, b, margin);
  if (n < 0) return false;
  const double samples = static_cast<double>(n);
  const double full = options_.margin, step = options_.motion_step;
  for (int k = 0; k < dof_; ++k) margin[k] = motion_margin(full, step, margin[k] / samples);
  // The kernel's model with this motion's radii (margins per link) and
  // margins per link pair (their relative motion P_ij; with more pairs than
  // the buffer holds, the full margin, which is >= each).
  float r_obs[detail::kSkMaxItems], bound[5 * detail::kSkMaxItems], pair_margin[detail::kSkMaxItems];
  d.radii(margin, eps_, r_obs, bound);
  detail::SkModel km = d.km;
  km.r_obs = r_obs;
  km.bound = bound;
  if (d.link_pairs.size() <= static_cast<size_t>(detail::kSkMaxItems)) {
    double dq[detail::kSkMaxItems], lever_len[detail::kSkMaxItems];
    for (int k = 0; k < dof_; ++k) {
      const size_t ku = static_cast<size_t>(k);
      dq[ku] = std::abs(b[k] - a[k]);
      lever_len[ku] = d.segment_length[ku];
      if (k + 1 < dof_ && !d.revolute[ku + 1]) lever_len[ku] += std::max(std::abs(a[k + 1]), std::abs(b[k + 1]));
    }
    for (size_t lp = 0; lp < d.link_pairs.size(); ++lp) {
      const double P = d.relative_bound(dq, lever_len, d.link_pairs[lp].a, d.link_pairs[lp].b);
      pair_margin[lp] = round_up(motion_margin(full, step, P / samples));
    }
    km.pair_margin = pair_margin;
  }
  const int w = lanes_;
  // VAMP's rake: round j checks sample first + l r + j in lane l (r rounds
  // of 8; first = 1, or 0 with check_start), so that the first round already
  // spans the motion. The portable kernel takes the same 8 samples of a
  // round one after the other.
  constexpr int kRake = 8;
  const std::int64_t first = check_start ? 0 : 1;
  const std::int64_t rounds = (n - first + 1 + kRake - 1) / kRake;
  float soa[detail::kSkMaxItems * 8];
  const double inv_n = 1.0 / samples;
  for (std::int64_t j = 0; j < rounds; ++j) {
    for (int lane = 0; lane < kRake; ++lane) {
      const std::int64_t i = std::min<std::int64_t>(n, first + lane * rounds + j);
      const double s = static_cast<double>(i) * inv_n;
      const int l = w > 1 ? lane : 0;
      for (int k = 0; k < dof_; ++k) {
        const double v = i == n ? b[k] : a[k] + s * (b[k] - a[k]);
        soa[k * w + l] = kernel_value(v, d.revolute[static_cast<size_t>(k)]);
      }
      if (w == 1 && run(km, soa, 1u, true, false) != 0) return false;
    }
    if (w > 1 && run(km, soa, 0xffu, true, true) != 0) return false;
  }
  return true;
}

}  // namespace varm
