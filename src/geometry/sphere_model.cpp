#include "varm/geometry/sphere_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "varm/error.hpp"

namespace varm {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kUnbounded = std::numeric_limits<double>::infinity();

// Fitted radii are rounded outward by this much (m, plus a relative part):
// the coverage of a fit holds by construction, exactly; rounding must not undo it.
constexpr double kPad = 1e-9;
double padded(double r) { return r + kPad + 1e-12 * r; }

// A unit vector perpendicular to unit `u`, and the third of a right-handed frame.
void perpendiculars(const Eigen::Vector3d& u, Eigen::Vector3d& v, Eigen::Vector3d& w) {
  const Eigen::Vector3d t = std::abs(u.x()) < 0.6 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  v = u.cross(t).normalized();
  w = u.cross(v);
}

// `n` points spread over the unit sphere (a Fibonacci lattice).
std::vector<Eigen::Vector3d> unit_sphere_points(int n) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<size_t>(n));
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n;
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    out.emplace_back(s * std::cos(golden * i), s * std::sin(golden * i), z);
  }
  // The six axis directions: where the bulges of box and cylinder fits lie.
  for (int a = 0; a < 3; ++a)
    for (double sign : {-1.0, 1.0}) out.push_back(sign * Eigen::Vector3d::Unit(a));
  return out;
}

double segment_point_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  const double t = dd > 0.0 ? std::clamp((p - a).dot(d) / dd, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Signed distance of a point from an axis-aligned box of half sizes h (or a
// 2D one): the outside part's norm, or minus the depth.
template <int N>
double box_signed(const Eigen::Matrix<double, N, 1>& q, const Eigen::Matrix<double, N, 1>& h) {
  const Eigen::Matrix<double, N, 1> d = q.cwiseAbs() - h;
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

// --- Capsule: n + 1 spheres of radius r + delta on the axis -----------------
// Centres at delta, delta + d, ..., L - delta (d = (L - 2 delta) / n). Each
// covers the capsule's slab within d / 2 of it when (r + delta)^2 = r^2 + d^2 / 4,
// and the end sphere, delta inside the end, its cap: the farthest cap point is
// r + delta from it. Those two give the quadratic
//   (4n^2 - 4) delta^2 + (8 n^2 r + 4 L) delta - L^2 = 0,
// whose root >= 0 is delta (n = 0: one sphere, delta = L / 2). The spheres
// reach delta beyond the capsule (their centres lie on its axis).
double capsule_delta(double L, double r, int n) {
  const double nn = static_cast<double>(n) * n;
  const double qa = 4.0 * nn - 4.0, qb = 8.0 * nn * r + 4.0 * L;
  return 2.0 * L * L / (qb + std::sqrt(std::max(0.0, qb * qb + 4.0 * qa * L * L)));
}

// --- Box: a grid of n1 x n2 x n3 cells, one sphere each ---------------------
// A cell of half sizes c holds the ball of radius min(c) about its centre, and
// the box holds the cell: a point of the cell's sphere (radius |c|) is within
// |c| - min(c) of the box (attained at a corner cell, along the axis of min(c)).
double cell_excess(const Eigen::Vector3d& c) { return c.norm() - c.minCoeff(); }

// --- Cylinder cells: ring [r0, r1] x sector of half angle alpha x layer ------
// The sphere about the point at rho on the sector's bisector reaches its
// farthest cell points at the corners (distance grows along each arc and is
// convex along the radial edges): its planar radius.
struct SectorSphere {
  double rho = 0.0;     // centre's distance from the axis
  double planar = 0.0;  // radius in the plane of the layer
};
SectorSphere sector_sphere(double r0, double r1, int sectors) {
  const double alpha = kPi / sectors, ca = std::cos(alpha);
  SectorSphere s;
  // Equal distances to the inner and outer corners (balanced), inside [0, r1].
  s.rho = ca > 1e-12 ? std::clamp((r0 + r1) / (2.0 * ca), 0.0, r1) : 0.0;
  for (double r : {r0, r1})
    s.planar = std::max(s.planar, std::sqrt(std::max(0.0, r * r + s.rho * s.rho - 2.0 * r * s.rho * ca)));
  return s;
}

struct Fit {
  std::vector<LinkPrimitive> spheres;
  bool ok = false;
};

std::string solid_name(const SolidPrimitive& s) {
  switch (s.kind) {
    case SolidPrimitive::Kind::Sphere: return "sphere";
    case SolidPrimitive::Kind::Capsule: return "capsule";
    case SolidPrimitive::Kind::Box: return "box";
    case SolidPrimitive::Kind::Cylinder: return "cylinder";
  }
  return "solid";
}

Fit fit_capsule(const SolidPrimitive& s, const SphereFitOptions& o) {
  Fit fit;
  const double L = (s.b - s.a).norm(), r = s.radius;
  if (!(L > 0.0)) {
    fit.spheres.push_back(LinkPrimitive::sphere(s.a, r));
    fit.ok = true;
    return fit;
  }
  for (int n = 0; n + 1 <= o.max_spheres_per_primitive; ++n) {
    const double delta = capsule_delta(L, r, n);
    if (delta > o.max_excess) continue;
    const Eigen::Vector3d u = (s.b - s.a) / L;
    const double d = n > 0 ? (L - 2.0 * delta) / n : 0.0;
    const double radius = padded(std::max(r + delta, std::sqrt(r * r + 0.25 * d * d)));
    for (int i = 0; i <= n; ++i) fit.spheres.push_back(LinkPrimitive::sphere(s.a + (delta + i * d) * u, radius));
    fit.ok = true;
    return fit;
  }
  return fit;
}

Fit fit_box(const SolidPrimitive& s, const SphereFitOptions& o) {
  Fit fit;
  const Eigen::Vector3d h = 0.5 * s.size;
  const int cap = o.max_spheres_per_primitive;
  std::array<int, 3> best{0, 0, 0};
  long best_count = cap + 1L;
  double best_excess = kUnbounded;
  for (int n1 = 1; n1 <= cap; ++n1)
    for (int n2 = 1; n1 * n2 <= cap; ++n2)
      for (int n3 = 1; n1 * n2 * n3 <= cap && n1 * n2 * n3 <= best_count; ++n3) {
        const Eigen::Vector3d c(h.x() / n1, h.y() / n2, h.z() / n3);
        const double e = cell_excess(c);
        const long count = static_cast<long>(n1) * n2 * n3;
        if (e <= o.max_excess && (count < best_count || (count == best_count && e < best_excess))) {
          best = {n1, n2, n3};
          best_count = count;
          best_excess = e;
        }
      }
  if (best[0] == 0) return fit;
  const Eigen::Vector3d c(h.x() / best[0], h.y() / best[1], h.z() / best[2]);
  const double radius = padded(c.norm());
  for (int i = 0; i < best[0]; ++i)
    for (int j = 0; j < best[1]; ++j)
      for (int k = 0; k < best[2]; ++k) {
        const Eigen::Vector3d local(-h.x() + (2 * i + 1) * c.x(), -h.y() + (2 * j + 1) * c.y(),
                                    -h.z() + (2 * k + 1) * c.z());
        fit.spheres.push_back(LinkPrimitive::sphere(s.pose * local, radius));
      }
  fit.ok = true;
  return fit;
}

// The cylinder's spheres on its axis: n of them, each covering a slab of
// thickness L / n (radius sqrt(r^2 + (L / 2n)^2)).
std::vector<LinkPrimitive> cylinder_axis_spheres(const SolidPrimitive& s, int n) {
  const double H = 0.5 * s.length, t = H / n;
  const double radius = padded(std::sqrt(s.radius * s.radius + t * t));
  std::vector<LinkPrimitive> out;
  for (int i = 0; i < n; ++i)
    out.push_back(LinkPrimitive::sphere(s.pose * Eigen::Vector3d(0, 0, -H + (2 * i + 1) * t), radius));
  return out;
}

// The fewest cells of one end layer (half-thickness t) of a cylinder of
// radius r, each within e: rings and sectors per ring; count 0 when none
// within `budget` spheres.
struct RingCells {
  int count = 0;
  int rings = 0;
  std::vector<int> sectors;
};
RingCells ring_cells(double r, double t, double e, long budget) {
  RingCells best;
  auto bound = [&](int j, double w, int ns) {
    const SectorSphere c = sector_sphere(j * w, (j + 1) * w, ns);
    return std::sqrt(c.planar * c.planar + t * t) - std::min(r - c.rho, t);
  };
  std::vector<int> sectors;
  for (int nr = 1; nr <= budget && (best.count == 0 || nr < best.count); ++nr) {
    const double w = r / nr;
    // Many sectors tend to a sphere over the ring's width: if even that
    // bulges too far in the outer ring, more rings are needed.
    if (std::sqrt(0.25 * w * w + t * t) - std::min(0.5 * w, t) > e) continue;
    const long limit = best.count == 0 ? budget : std::min<long>(budget, best.count - 1);
    sectors.assign(static_cast<size_t>(nr), 0);
    long total = 0;
    bool ok = true;
    for (int j = 0; j < nr; ++j) {
      // The most sectors this ring may get (each later ring needs one).
      const long most = limit - total - (nr - 1 - j);
      if (most < 1 || bound(j, w, static_cast<int>(most)) > e) {
        ok = false;
        break;
      }
      // The fewest sectors meeting the bound (it falls with more sectors, nearly monotonically).
      int lo = 1, hi = static_cast<int>(most);
      while (lo < hi) {
        const int mid = lo + (hi - lo) / 2;
        if (bound(j, w, mid) <= e)
          hi = mid;
        else
          lo = mid + 1;
      }
      sectors[static_cast<size_t>(j)] = lo;
      total += lo;
    }
    if (ok && total <= limit) {
      best.count = static_cast<int>(total);
      best.rings = nr;
      best.sectors = sectors;
    }
  }
  return best;
}

Fit fit_cylinder(const SolidPrimitive& s, const std::vector<SolidPrimitive>& link, const SphereFitOptions& o) {
  Fit fit;
  const double r = s.radius, H = 0.5 * s.length, e = o.max_excess;
  const int cap = o.max_spheres_per_primitive;
  // On the axis: the fewest spheres whose radial reach r + e holds (more
  // spheres only bulge further past the flat ends). Their end bulge sqrt(r^2 +
  // t^2) - t is within e, or within e of the link's other geometry (as when
  // the URDF caps the cylinder with spheres).
  if (H > 0.0) {
    const double t_max = std::sqrt(2.0 * r * e + e * e);
    const double need = std::ceil(H / t_max - 1e-12);
    // The fewest first; one or two more reach less far radially (a radial
    // reach of exactly e is measured with the rounding of the radii).
    for (int n = std::max(1, static_cast<int>(std::min<double>(need, cap + 1.0))); n <= cap && n <= need + 2; ++n) {
      const double t = H / n, R = std::sqrt(r * r + t * t);
      std::vector<LinkPrimitive> axis = cylinder_axis_spheres(s, n);
      // The bound is exact for the cylinder alone; beside other geometry, measured on dense samples.
      if (R - std::min(r, t) <= e || (link.size() > 1 && sphere_excess(link, axis, 2000) <= e + 2.0 * kPad)) {
        fit.spheres = std::move(axis);
        fit.ok = true;
        return fit;
      }
    }
  }
  // Cells of one layer of half-thickness t: rings of width w = r / nr,
  // sectors per ring. The ball inside the cylinder about a sphere's centre has
  // radius min(r - rho, H - |z|) (t in an end layer): a sphere reaches at most
  // its radius less that. Layers in the middle are bounded the same way (more
  // conservatively). Either uniform layers, or one end layer at each end and
  // the middle on the axis (its end spheres bulge into the end layers).
  const int plan_none = 0;
  int best_count = cap + 1;
  int best_layers = plan_none;  // > 0: uniform layers; < 0: -(end layer thickness index k)
  RingCells best_rings;
  int best_core = 0;
  double best_te = 0.0;
  auto consider_uniform = [&](int nz) {
    const RingCells rc = ring_cells(r, H / nz, e, (best_count - 1) / nz);
    if (rc.count > 0 && nz * rc.count < best_count) {
      best_count = nz * rc.count;
      best_layers = nz;
      best_rings = rc;
    }
  };
  for (int nz = 1; nz < best_count; ++nz) consider_uniform(nz);
  if (H > 0.0 && r > 0.0) {
    const double t_max = std::sqrt(2.0 * r * e + e * e);
    for (int k = 2; k <= 4 * cap && k < best_count * 4; ++k) {
      const double te = H / k;            // end layers: [H - 2 te, H] and its mirror
      const double Hc = H - 2.0 * te;     // the middle's half-length
      const int nc = std::max(1, static_cast<int>(std::ceil(Hc / t_max - 1e-12)));
      const double tc = Hc / nc, Rc = std::sqrt(r * r + tc * tc);
      if (Rc - std::min(r, tc + 2.0 * te) > e || nc >= best_count) continue;
      const RingCells rc = ring_cells(r, te, e, (best_count - 1 - nc) / 2);
      if (rc.count > 0 && 2 * rc.count + nc < best_count) {
        best_count = 2 * rc.count + nc;
        best_layers = -1;
        best_rings = rc;
        best_core = nc;
        best_te = te;
      }
    }
  }
  if (best_layers == plan_none) return fit;
  auto emit_layer = [&](double z, double t) {
    const double w = r / best_rings.rings;
    for (int j = 0; j < best_rings.rings; ++j) {
      const int ns = best_rings.sectors[static_cast<size_t>(j)];
      const SectorSphere c = sector_sphere(j * w, (j + 1) * w, ns);
      const double radius = padded(std::sqrt(c.planar * c.planar + t * t));
      for (int q = 0; q < ns; ++q) {
        const double phi = (q + 0.5) * 2.0 * kPi / ns;
        fit.spheres.push_back(
            LinkPrimitive::sphere(s.pose * Eigen::Vector3d(c.rho * std::cos(phi), c.rho * std::sin(phi), z), radius));
      }
    }
  };
  if (best_layers > 0) {
    const double t = H / best_layers;
    for (int i = 0; i < best_layers; ++i) emit_layer(-H + (2 * i + 1) * t, t);
  } else {
    emit_layer(-H + best_te, best_te);
    emit_layer(H - best_te, best_te);
    const double Hc = H - 2.0 * best_te, tc = Hc / best_core;
    const double radius = padded(std::sqrt(r * r + tc * tc));
    for (int i = 0; i < best_core; ++i)
      fit.spheres.push_back(LinkPrimitive::sphere(s.pose * Eigen::Vector3d(0, 0, -Hc + (2 * i + 1) * tc), radius));
  }
  fit.ok = true;
  return fit;
}

void check_solid(const SolidPrimitive& s, const std::string& field) {
  const bool finite = s.pose.matrix().allFinite() && s.a.allFinite() && s.b.allFinite() && std::isfinite(s.radius) &&
                      std::isfinite(s.length) && s.size.allFinite();
  if (!finite) throw InputError(field, "a " + solid_name(s) + " of finite numbers", "a non-finite value");
  if (s.radius < 0.0 || s.length < 0.0 || (s.size.array() < 0.0).any())
    throw InputError(field, "a " + solid_name(s) + " of sizes >= 0 (m)", "a negative size");
}

}  // namespace

void check_sphere_fit_options(const SphereFitOptions& options, const std::string& field) {
  if (!std::isfinite(options.max_excess) || !(options.max_excess > 0.0) || options.max_excess > 1e6)
    throw InputError(field + ".max_excess", "a length > 0 (m, at most 1e6)", format_number(options.max_excess));
  if (options.max_spheres_per_primitive < 1 || options.max_spheres_per_primitive > 4096)
    throw InputError(field + ".max_spheres_per_primitive", "a number of spheres from 1 to 4096",
                     std::to_string(options.max_spheres_per_primitive));
}

SolidPrimitive SolidPrimitive::sphere(const Eigen::Vector3d& center, double radius) {
  SolidPrimitive s;
  s.kind = Kind::Sphere;
  s.a = s.b = center;
  s.radius = radius;
  s.pose = Eigen::Isometry3d(Eigen::Translation3d(center));
  return s;
}

SolidPrimitive SolidPrimitive::capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  SolidPrimitive s;
  s.kind = Kind::Capsule;
  s.a = a;
  s.b = b;
  s.radius = radius;
  s.pose = Eigen::Isometry3d(Eigen::Translation3d(0.5 * (a + b)));
  return s;
}

SolidPrimitive SolidPrimitive::box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  SolidPrimitive s;
  s.kind = Kind::Box;
  s.pose = pose;
  s.size = size;
  s.a = s.b = pose.translation();
  return s;
}

SolidPrimitive SolidPrimitive::cylinder(const Eigen::Isometry3d& pose, double radius, double length) {
  SolidPrimitive s;
  s.kind = Kind::Cylinder;
  s.pose = pose;
  s.radius = radius;
  s.length = length;
  s.a = s.b = pose.translation();
  return s;
}

SolidPrimitive SolidPrimitive::of(const LinkPrimitive& p) {
  return p.kind == LinkPrimitive::Kind::Sphere ? sphere(p.a, p.radius) : capsule(p.a, p.b, p.radius);
}

bool solid_of(const Shape& shape, const Eigen::Isometry3d& pose, std::vector<SolidPrimitive>& out) {
  auto placed = [&](const Eigen::Vector3d& centre, const Eigen::Matrix3d& R) {
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.linear() = R;
    local.translation() = centre;
    return Eigen::Isometry3d(pose * local);
  };
  switch (shape.kind()) {
    case ShapeKind::Sphere: out.push_back(SolidPrimitive::sphere(pose * shape.center(), shape.radius())); return true;
    case ShapeKind::Capsule:
      out.push_back(SolidPrimitive::capsule(pose * shape.a(), pose * shape.b(), shape.radius()));
      return true;
    case ShapeKind::Box:
      out.push_back(SolidPrimitive::box(placed(shape.center(), shape.rotation()), 2.0 * shape.half_size()));
      return true;
    case ShapeKind::Cylinder:
    case ShapeKind::Cone:  // as its cylinder
      out.push_back(SolidPrimitive::cylinder(placed(shape.center(), shape.rotation()), shape.radius(),
                                             2.0 * shape.half_size().z()));
      return true;
    case ShapeKind::Mesh: {
      const Eigen::AlignedBox3d b = shape.bounds();
      out.push_back(SolidPrimitive::box(placed(b.center(), Eigen::Matrix3d::Identity()), b.sizes()));
      return true;
    }
    case ShapeKind::Plane: return false;
  }
  return false;
}

double solid_distance(const SolidPrimitive& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case SolidPrimitive::Kind::Sphere: return (p - s.a).norm() - s.radius;
    case SolidPrimitive::Kind::Capsule: return segment_point_distance(p, s.a, s.b) - s.radius;
    case SolidPrimitive::Kind::Box: {
      const Eigen::Vector3d q = s.pose.inverse() * p;
      return box_signed<3>(q, 0.5 * s.size);
    }
    case SolidPrimitive::Kind::Cylinder: {
      const Eigen::Vector3d q = s.pose.inverse() * p;
      return box_signed<2>(Eigen::Vector2d(q.head<2>().norm(), q.z()), Eigen::Vector2d(s.radius, 0.5 * s.length));
    }
  }
  return kUnbounded;
}

std::vector<LinkPrimitive> fit_link_spheres(const std::vector<SolidPrimitive>& link_solids,
                                            const SphereFitOptions& options, const std::string& field) {
  check_sphere_fit_options(options, field);
  for (size_t i = 0; i < link_solids.size(); ++i)
    check_solid(link_solids[i], field + "[" + std::to_string(i + 1) + "]");
  std::vector<LinkPrimitive> out;
  for (size_t i = 0; i < link_solids.size(); ++i) {
    const SolidPrimitive& s = link_solids[i];
    Fit fit;
    switch (s.kind) {
      case SolidPrimitive::Kind::Sphere:
        fit.spheres.push_back(LinkPrimitive::sphere(s.a, s.radius));
        fit.ok = true;
        break;
      case SolidPrimitive::Kind::Capsule: fit = fit_capsule(s, options); break;
      case SolidPrimitive::Kind::Box: fit = fit_box(s, options); break;
      case SolidPrimitive::Kind::Cylinder: fit = fit_cylinder(s, link_solids, options); break;
    }
    const std::string what = solid_name(s) + " " + std::to_string(i + 1);
    if (!fit.ok)
      throw InputError(field, "spheres covering " + what + " within max_excess " + format_length(options.max_excess) +
                                  ", at most max_spheres_per_primitive (" +
                                  std::to_string(options.max_spheres_per_primitive) + ") of them",
                       "more needed (raise max_excess or max_spheres_per_primitive)");
    // The coverage holds by construction; a fit found leaving part out is refused, never used.
    const double uncovered = uncovered_distance(s, fit.spheres, 16);
    const double scale = std::max({s.radius, s.size.maxCoeff(), s.length, (s.b - s.a).norm()});
    if (uncovered > 1e-9 + 1e-9 * scale)
      throw InputError(field, "spheres covering every point of " + what,
                       "a point " + format_length(uncovered) + " outside every sphere");
    out.insert(out.end(), fit.spheres.begin(), fit.spheres.end());
  }
  return out;
}

ArmCollisionModel sphere_model(const Chain& chain, const std::vector<std::vector<SolidPrimitive>>& solids,
                               const std::vector<LinkPair>& self_pairs, const SphereFitOptions& options,
                               const std::string& field) {
  check_sphere_fit_options(options, field);
  if (solids.size() != static_cast<size_t>(chain.dof()))
    throw InputError(field, std::to_string(chain.dof()) + " lists of solids (one per link)",
                     std::to_string(solids.size()));
  std::vector<std::vector<LinkPrimitive>> spheres(solids.size());
  for (size_t k = 0; k < solids.size(); ++k)
    spheres[k] = fit_link_spheres(solids[k], options, field + " (link " + std::to_string(k + 1) + ")");
  return ArmCollisionModel::with_self_pairs(chain, spheres, self_pairs);
}

ArmCollisionModel sphere_model(const Chain& chain, const ArmCollisionModel& model, const SphereFitOptions& options,
                               const std::string& field) {
  std::vector<std::vector<SolidPrimitive>> solids(static_cast<size_t>(model.num_links()));
  for (int k = 0; k < model.num_links(); ++k)
    for (int p = model.link_begin(k); p < model.link_end(k); ++p)
      solids[static_cast<size_t>(k)].push_back(SolidPrimitive::of(model.primitive(p)));
  return sphere_model(chain, solids, model.self_pairs(), options, field);
}

std::vector<Eigen::Vector3d> solid_samples(const SolidPrimitive& s, int n) {
  n = std::max(n, 2);
  std::vector<Eigen::Vector3d> out;
  auto lin = [n](int i) { return static_cast<double>(i) / (n - 1); };  // 0..1, ends included
  switch (s.kind) {
    case SolidPrimitive::Kind::Sphere: {
      out.push_back(s.a);
      for (const Eigen::Vector3d& u : unit_sphere_points(n * n))
        for (double f : {0.5, 1.0}) out.push_back(s.a + f * s.radius * u);
      break;
    }
    case SolidPrimitive::Kind::Capsule: {
      const Eigen::Vector3d d = s.b - s.a;
      const double L = d.norm();
      const Eigen::Vector3d u = L > 0.0 ? Eigen::Vector3d(d / L) : Eigen::Vector3d::UnitZ();
      Eigen::Vector3d v, w;
      perpendiculars(u, v, w);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d c = s.a + lin(i) * d;
        out.push_back(c);
        for (int j = 0; j < n; ++j) {
          const double phi = 2.0 * kPi * j / n;
          for (double f : {0.5, 1.0}) out.push_back(c + f * s.radius * (std::cos(phi) * v + std::sin(phi) * w));
        }
      }
      for (const Eigen::Vector3d& q : unit_sphere_points(n * n)) {
        out.push_back(s.a + s.radius * q);
        out.push_back(s.b + s.radius * q);
      }
      break;
    }
    case SolidPrimitive::Kind::Box: {
      const Eigen::Vector3d h = 0.5 * s.size;
      // Every face's grid (edges and corners included), and the inside.
      for (int a = 0; a < 3; ++a) {
        const int b = (a + 1) % 3, c = (a + 2) % 3;
        for (double side : {-1.0, 1.0})
          for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
              Eigen::Vector3d q;
              q[a] = side * h[a];
              q[b] = (2.0 * lin(i) - 1.0) * h[b];
              q[c] = (2.0 * lin(j) - 1.0) * h[c];
              out.push_back(s.pose * q);
            }
      }
      const int m = std::max(2, n / 3);
      for (int i = 0; i < m; ++i)
        for (int j = 0; j < m; ++j)
          for (int k = 0; k < m; ++k) {
            const double fi = static_cast<double>(i) / (m - 1), fj = static_cast<double>(j) / (m - 1),
                         fk = static_cast<double>(k) / (m - 1);
            out.push_back(s.pose * Eigen::Vector3d((2 * fi - 1) * h.x(), (2 * fj - 1) * h.y(), (2 * fk - 1) * h.z()));
          }
      break;
    }
    case SolidPrimitive::Kind::Cylinder: {
      const double H = 0.5 * s.length;
      for (int i = 0; i < n; ++i) {
        const double z = (2.0 * lin(i) - 1.0) * H;
        const bool end = i == 0 || i == n - 1;
        // The side at every height; discs (rings inward) on the ends, and inside at mid-radius.
        for (int ring = 0; ring < n; ++ring) {
          const double rho = s.radius * (1.0 - static_cast<double>(ring) / (n - 1));
          if (!end && ring != 0 && ring != n / 2) continue;
          for (int j = 0; j < n; ++j) {
            const double phi = 2.0 * kPi * (j + 0.5 * (ring % 2)) / n;
            out.push_back(s.pose * Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z));
          }
        }
      }
      break;
    }
  }
  return out;
}

double uncovered_distance(const SolidPrimitive& s, const std::vector<LinkPrimitive>& spheres, int n) {
  double worst = 0.0;
  for (const Eigen::Vector3d& p : solid_samples(s, n)) {
    double nearest = kUnbounded;
    for (const LinkPrimitive& b : spheres) {
      nearest = std::min(nearest, (p - b.a).norm() - b.radius);
      if (nearest <= 0.0) break;
    }
    worst = std::max(worst, nearest);
  }
  return worst;
}

double sphere_excess(const std::vector<SolidPrimitive>& solids, const std::vector<LinkPrimitive>& spheres, int n) {
  const std::vector<Eigen::Vector3d> dirs = unit_sphere_points(n);
  double worst = 0.0;
  for (const LinkPrimitive& b : spheres)
    for (const Eigen::Vector3d& u : dirs) {
      const Eigen::Vector3d p = b.a + b.radius * u;
      double d = kUnbounded;
      for (const SolidPrimitive& s : solids) d = std::min(d, solid_distance(s, p));
      worst = std::max(worst, d);
    }
  return worst;
}

// m: how far the spheres of covering_spheres may reach beyond the model.
constexpr double kCoveringExcess = 0.003;

std::shared_ptr<const ArmCollisionModel> covering_spheres(const Chain& chain, const ArmCollisionModel& model) {
  bool spheres = true;
  for (int p = 0; p < model.num_primitives(); ++p)
    spheres = spheres && model.primitive(p).kind == LinkPrimitive::Kind::Sphere;
  if (spheres) return std::make_shared<const ArmCollisionModel>(model);
  try {
    SphereFitOptions o;
    o.max_excess = kCoveringExcess;
    return std::make_shared<const ArmCollisionModel>(sphere_model(chain, model, o));
  } catch (const InputError&) {
    return nullptr;
  }
}

}  // namespace varm
