#include "varm/planning/bench_scenes_3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/path_check.hpp"

namespace varm {
namespace {
namespace scenes3d {  // distinct names in the unity build (bench_scenes.cpp has its own helpers)

constexpr double kMargin = 0.02;      // m: clearance of start and goal configuration
constexpr double kBaseRadius = 0.15;  // m: no obstacle within this of the base's axis ...
constexpr double kBaseAbove = 0.10;   // m: ... up to this above joint 2
constexpr double kPi = 3.14159265358979323846;
constexpr int kAttempts = 2000;       // starts tried per scene
constexpr int kGoalDraws = 200;       // goal configurations (and fixtures) per start

using Rng = std::mt19937;
// One draw per statement: the order in which a call's arguments are evaluated
// is unspecified, and the scenes must not depend on the compiler.
double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uni_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

Eigen::Matrix3d rz(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// The fixture frame: origin and yaw.
struct Frame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  Eigen::Vector3d world(const Eigen::Vector3d& local) const { return origin + rz(yaw) * local; }
  Eigen::Vector3d local(const Eigen::Vector3d& world) const { return rz(yaw).transpose() * (world - origin); }
  Eigen::Isometry3d isometry() const {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = rz(yaw);
    t.translation() = origin;
    return t;
  }
};

// A box given by its local bounds [lo, hi] in the frame, turned with it.
Shape local_box(const Frame& f, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double extra_yaw = 0.0) {
  return Shape::box(f.world(0.5 * (lo + hi)), hi - lo, rz(f.yaw + extra_yaw));
}

// The arm at start and at the goal configuration, and the obstacle-only
// checks of one more shape against both.
class Checker {
 public:
  Checker(const VirtualArms& arms, const ArmCollisionModel& model)
      : arms_(arms),
        model_(model),
        shapes_only_(obstacles_only(arms.chain(), model)),
        work_(model),
        shape_work_(shapes_only_),
        start_(arms),
        goal_(arms) {}

  const KinematicsData& start() const { return start_; }
  const KinematicsData& goal() const { return goal_; }
  void set_start(const Eigen::VectorXd& q) { compute_positions(arms_, q, start_); }
  void set_goal(const Eigen::VectorXd& q) { compute_positions(arms_, q, goal_); }
  // Self-collision and the ground at q (start_ or goal_ already placed).
  double whole_clearance(const std::vector<Shape>& shapes, const KinematicsData& kin) {
    return arm_clearance_3d(model_, Shapes(shapes), kin, work_).distance;
  }
  // Whether `s` keeps clear of the base column and of the arm at start and goal.
  bool clear(const Shape& s) {
    const Eigen::Vector3d base_top(0, 0, start_.joint_positions(2, std::min(1, arms_.dof() - 1)) + kBaseAbove);
    if (segment_proximity(s, Eigen::Vector3d::Zero(), base_top, kBaseRadius + 1).distance <= kBaseRadius)
      return false;
    const Shapes one({s});
    return arm_clearance_3d(shapes_only_, one, start_, shape_work_, 1.0).distance > kMargin &&
           arm_clearance_3d(shapes_only_, one, goal_, shape_work_, 1.0).distance > kMargin;
  }

 private:
  static ArmCollisionModel obstacles_only(const Chain& chain, const ArmCollisionModel& model) {
    std::vector<std::vector<LinkPrimitive>> prims(static_cast<size_t>(model.num_links()));
    for (int k = 0; k < model.num_links(); ++k)
      for (int p = model.link_begin(k); p < model.link_end(k); ++p)
        prims[static_cast<size_t>(k)].push_back(model.primitive(p));
    return ArmCollisionModel::with_primitives(chain, prims, {}, false);
  }

  const VirtualArms& arms_;
  const ArmCollisionModel& model_;
  ArmCollisionModel shapes_only_;
  ArmCollisionData work_, shape_work_;
  KinematicsData start_, goal_;
};

// What one family's builder sees: the goal end-point and approach, and the arm's size.
struct Goal {
  Eigen::Vector3d point;     // the end-point at q_g
  Eigen::Vector3d approach;  // the tip frame's z axis (the tool's direction)
  Eigen::Matrix3Xd chain;    // joint origins and the tip, 3 x (m + 1)
  double wrist = 0.04;       // the largest radius of the last two links
  double wrist_width = 0.1;  // what a gap must let through: 2 wrist + the longest short link before the last
  double radial() const { return point.head<2>().norm(); }
  double bearing() const { return std::atan2(point.y(), point.x()); }
};

struct Draft {
  std::vector<Shape> shapes;
  Frame frame;
  Eigen::AlignedBox3d region;
};

bool add(Checker& c, Draft& d, const Shape& s) {
  if (!c.clear(s)) return false;
  d.shapes.push_back(s);
  return true;
}

bool tabletop(Rng& rng, const Goal& g, Checker& c, Draft& d) {
  const double above = g.wrist + kMargin + uni(rng, 0.01, 0.06);
  const double top = g.point.z() - above;
  if (g.radial() < 0.35 || g.radial() > 0.75 || top < 0.05 || top > 0.45) return false;
  d.frame.yaw = g.bearing() + uni(rng, -0.3, 0.3);
  const Eigen::Vector3d p = d.frame.local(g.point);
  const double x0 = uni(rng, 0.22, 0.32);
  if (p.x() - x0 < 0.1) return false;
  const double x1 = p.x() + uni(rng, 0.15, 0.35), y0 = p.y() - uni(rng, 0.3, 0.6), y1 = p.y() + uni(rng, 0.3, 0.6);
  if (!add(c, d, local_box(d.frame, {x0, y0, 0}, {x1, y1, top}))) return false;
  d.region = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, top), Eigen::Vector3d(x1, y1, top + 0.2));
  // The clutter around the goal; the first two between the goal and the base.
  const int count = uni_int(rng, 4, 8);
  const double toward_base = std::atan2(-p.y(), -p.x());
  int placed = 0;
  for (int tries = 0; placed < count && tries < 40 * count; ++tries) {
    const double rho = uni(rng, 0.08 + g.wrist, 0.28);
    const double theta = placed < 2 ? toward_base + uni(rng, -0.7, 0.7) : uni(rng, -kPi, kPi);
    const Eigen::Vector2d xy = p.head<2>() + rho * Eigen::Vector2d(std::cos(theta), std::sin(theta));
    if (xy.x() < x0 + 0.03 || xy.x() > x1 - 0.03 || xy.y() < y0 + 0.03 || xy.y() > y1 - 0.03) continue;
    Shape item = Shape::sphere(Eigen::Vector3d::Zero(), 1);
    switch (uni_int(rng, 0, 2)) {
      case 0: {
        const double sz = uni(rng, 0.06, 0.25), sy = uni(rng, 0.04, 0.12);
        const Eigen::Vector3d size(uni(rng, 0.04, 0.12), sy, sz);
        const Eigen::Vector3d lo(xy.x() - size.x() / 2, xy.y() - size.y() / 2, top);
        item = local_box(d.frame, lo, lo + size, uni(rng, -kPi / 2, kPi / 2));
        break;
      }
      case 1: {
        const double r = uni(rng, 0.025, 0.06), h = uni(rng, 0.08, 0.25);
        item = Shape::cylinder(d.frame.world({xy.x(), xy.y(), top + h / 2}), Eigen::Vector3d::UnitZ(), r, h);
        break;
      }
      default: {
        const double r = uni(rng, 0.03, 0.07);
        item = Shape::sphere(d.frame.world({xy.x(), xy.y(), top + r}), r);
        break;
      }
    }
    if (add(c, d, item)) ++placed;
  }
  return placed >= 4;
}

bool bookshelf(Rng& rng, const Goal& g, Checker& c, Draft& d) {
  const Eigen::Vector2d h = g.approach.head<2>();
  if (std::abs(g.approach.z()) > 0.4 || h.norm() < 1e-6) return false;
  const Eigen::Vector2d out = g.point.head<2>() / std::max(g.radial(), 1e-9);
  if (h.normalized().dot(out) < 0.2 || g.radial() < 0.4 || g.radial() > 0.8 || g.point.z() < 0.12 ||
      g.point.z() > 1.0)
    return false;
  d.frame.yaw = std::atan2(h.y(), h.x()) + uni(rng, -0.15, 0.15);
  d.frame.origin = g.point;  // the goal is the frame's origin
  const double t = 0.02;
  const double depth = uni(rng, 0.10, 0.20), x0 = -depth, x1 = x0 + depth + uni(rng, 0.10, 0.20);
  const double width = uni(rng, 0.4, 0.7), yc = uni(rng, -(width / 2 - 0.1), width / 2 - 0.1);
  const double y0 = yc - width / 2, y1 = yc + width / 2;
  const double height = uni(rng, 0.22, 0.32);
  const double room = height - 2 * (g.wrist + 0.03);
  if (room <= 0) return false;
  const double floor = -(g.wrist + 0.03 + uni(rng, 0, room));
  const double ground = -g.point.z();  // the ground in the frame
  if (floor - t < ground + 0.03) return false;
  // Board tops (local z), the goal's compartment between floor and floor + height.
  std::vector<double> boards = {floor, floor + height};
  const int compartments = uni_int(rng, 2, 3);
  bool below = uni_int(rng, 0, 1) == 1;
  while (static_cast<int>(boards.size()) < compartments + 1) {
    const double step = uni(rng, 0.22, 0.32);
    if (below && boards.front() - step - t > ground + 0.03) boards.insert(boards.begin(), boards.front() - step);
    else boards.push_back(boards.back() + step);
    below = !below;
  }
  const double roof = boards.back() + t;
  for (double z : boards)
    if (!add(c, d, local_box(d.frame, {x0, y0 - t, z - t}, {x1, y1 + t, z}))) return false;
  if (!add(c, d, local_box(d.frame, {x0, y0 - t, ground}, {x1, y0, roof})) ||
      !add(c, d, local_box(d.frame, {x0, y1, ground}, {x1, y1 + t, roof})) ||
      !add(c, d, local_box(d.frame, {x1, y0 - t, ground}, {x1 + t, y1 + t, roof})))
    return false;
  d.region = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, floor), Eigen::Vector3d(x1, y1, floor + height - t));
  return true;
}

bool cage(Rng& rng, const Goal& g, Checker& c, Draft& d) {
  if (g.radial() < 0.35 || g.radial() > 0.8 || g.point.z() < 0.15 || g.point.z() > 0.8) return false;
  d.frame.yaw = g.bearing() + uni(rng, -kPi / 4, kPi / 4);
  d.frame.origin = g.point;
  const double side = uni(rng, 0.4, 0.6), height = uni(rng, 0.3, 0.45), bar = uni(rng, 0.008, 0.015);
  const double centre_y = uni(rng, -0.04, 0.04);
  const Eigen::Vector2d centre(uni(rng, -0.04, 0.04), centre_y);
  double bottom = -uni(rng, 0.35, 0.6) * height;
  bottom = std::max(bottom, -g.point.z());  // on the ground at the lowest
  if (-bottom < g.wrist + 0.05 || bottom + height < g.wrist + 0.05) return false;
  // Bars per side: every gap at least the wrist's width plus 5 cm.
  const double min_gap = g.wrist_width + 0.05;
  const int most = std::max(1, static_cast<int>(std::floor(side / (min_gap + 2 * bar))));
  const int spans = uni_int(rng, 1, std::min(3, most));
  const double top = bottom + height, s2 = side / 2;
  auto at = [&](double x, double y, double z) { return d.frame.world({centre.x() + x, centre.y() + y, z}); };
  for (int i = 0; i < spans; ++i)  // along each side, corners included once
    for (int k = 0; k < 4; ++k) {
      const double u = -s2 + side * i / spans;
      const Eigen::Vector2d pos = k == 0 ? Eigen::Vector2d(u, -s2)
                                : k == 1 ? Eigen::Vector2d(s2, u)
                                : k == 2 ? Eigen::Vector2d(-u, s2)
                                         : Eigen::Vector2d(-s2, -u);
      if (!add(c, d, Shape::cylinder(at(pos.x(), pos.y(), 0.5 * (bottom + top)), Eigen::Vector3d::UnitZ(), bar,
                                     height)))
        return false;
    }
  std::vector<double> rings = {bottom, top};
  if (height / 2 - 2 * bar >= min_gap && uni_int(rng, 0, 1) == 1) rings.push_back(bottom + height / 2);
  const Eigen::Vector2d corner[4] = {{-s2, -s2}, {s2, -s2}, {s2, s2}, {-s2, s2}};
  for (double z : rings)
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d& p = corner[k];
      const Eigen::Vector2d& q = corner[(k + 1) % 4];
      if (!add(c, d, Shape::capsule(at(p.x(), p.y(), z), at(q.x(), q.y(), z), bar))) return false;
    }
  for (int i = 1; i < spans; ++i) {  // bars across the top, as far apart as the side bars
    const double y = -s2 + side * i / spans;
    if (!add(c, d, Shape::capsule(at(-s2, y, top), at(s2, y, top), bar))) return false;
  }
  d.region = Eigen::AlignedBox3d(Eigen::Vector3d(centre.x() - s2, centre.y() - s2, bottom),
                                 Eigen::Vector3d(centre.x() + s2, centre.y() + s2, top));
  return true;
}

bool box(Rng& rng, const Goal& g, Checker& c, Draft& d) {
  if (g.approach.z() > -0.75 || g.radial() < 0.35 || g.radial() > 0.75 || g.point.z() < 0.08 ||
      g.point.z() > 0.6)
    return false;
  d.frame.yaw = g.bearing() + uni(rng, -kPi / 4, kPi / 4);
  d.frame.origin = g.point;
  const double lx = uni(rng, 0.26, 0.4), ly = uni(rng, 0.26, 0.4), height = uni(rng, 0.18, 0.3);
  const double t = uni(rng, 0.01, 0.02);
  const double floor = -(g.wrist + kMargin + uni(rng, 0.01, 0.05));
  if (floor - t < -g.point.z()) return false;
  const double mx = lx / 2 - g.wrist - 0.05, my = ly / 2 - g.wrist - 0.05;
  if (mx <= 0 || my <= 0) return false;
  const double cx = uni(rng, -mx, mx), cy = uni(rng, -my, my);
  const double x0 = cx - lx / 2, x1 = cx + lx / 2, y0 = cy - ly / 2, y1 = cy + ly / 2, top = floor + height;
  if (!add(c, d, local_box(d.frame, {x0 - t, y0 - t, floor - t}, {x1 + t, y1 + t, floor})) ||
      !add(c, d, local_box(d.frame, {x0 - t, y0 - t, floor}, {x0, y1 + t, top})) ||
      !add(c, d, local_box(d.frame, {x1, y0 - t, floor}, {x1 + t, y1 + t, top})) ||
      !add(c, d, local_box(d.frame, {x0, y0 - t, floor}, {x1, y0, top})) ||
      !add(c, d, local_box(d.frame, {x0, y1, floor}, {x1, y1 + t, top})))
    return false;
  d.region = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, floor), Eigen::Vector3d(x1, y1, top));
  return true;
}

bool window(Rng& rng, const Goal& g, Checker& c, Draft& d) {
  if (g.radial() < 0.45 || g.radial() > 0.8 || g.point.z() < 0.15 || g.point.z() > 0.9) return false;
  d.frame.yaw = g.bearing() + uni(rng, -0.3, 0.3);  // origin at the base: x is the distance from it
  const Eigen::Vector3d p = d.frame.local(g.point);
  const double xf = p.x() - uni(rng, 0.08, 0.2), xn = xf - uni(rng, 0.03, 0.06), xm = 0.5 * (xn + xf);
  if (xn < 0.25) return false;
  // Where q_g's arm (joints and tip) crosses the wall's middle plane: the window goes there.
  Eigen::Vector3d first = Eigen::Vector3d::Zero(), last = Eigen::Vector3d::Zero();
  int crossings = 0;
  for (Eigen::Index k = 0; k + 1 < g.chain.cols(); ++k) {
    const Eigen::Vector3d a = d.frame.local(g.chain.col(k)), b = d.frame.local(g.chain.col(k + 1));
    if ((a.x() - xm) * (b.x() - xm) > 0 || a.x() == b.x()) continue;
    const Eigen::Vector3d x = a + (b - a) * ((xm - a.x()) / (b.x() - a.x()));
    if (crossings++ == 0) first = x;
    last = x;
  }
  if (crossings == 0 || (first - last).norm() > 0.1) return false;
  // The start stays wholly in front of the wall.
  for (Eigen::Index k = 0; k < c.start().joint_positions.cols(); ++k)
    if (d.frame.local(c.start().joint_positions.col(k)).x() > xn - 0.05) return false;
  const double w = uni(rng, 0.26, 0.38), h = uni(rng, 0.26, 0.38);
  const double yc = first.y() + uni(rng, -0.03, 0.03), zc = first.z() + uni(rng, -0.03, 0.03);
  const double wy0 = yc - w / 2, wy1 = yc + w / 2, wz0 = zc - h / 2, wz1 = zc + h / 2;
  if (wz0 < 0.05) return false;
  const double y0 = wy0 - uni(rng, 0.4, 0.7), y1 = wy1 + uni(rng, 0.4, 0.7), top = wz1 + uni(rng, 0.25, 0.5);
  if (!add(c, d, local_box(d.frame, {xn, y0, 0}, {xf, wy0, top})) ||
      !add(c, d, local_box(d.frame, {xn, wy1, 0}, {xf, y1, top})) ||
      !add(c, d, local_box(d.frame, {xn, wy0, 0}, {xf, wy1, wz0})) ||
      !add(c, d, local_box(d.frame, {xn, wy0, wz1}, {xf, wy1, top})))
    return false;
  d.region = Eigen::AlignedBox3d(Eigen::Vector3d(xf, y0, 0), Eigen::Vector3d(xf + 0.5, y1, top));
  return true;
}

bool build(SceneFamily3d family, Rng& rng, const Goal& g, Checker& c, Draft& d) {
  switch (family) {
    case SceneFamily3d::Tabletop: return tabletop(rng, g, c, d);
    case SceneFamily3d::Bookshelf: return bookshelf(rng, g, c, d);
    case SceneFamily3d::Cage: return cage(rng, g, c, d);
    case SceneFamily3d::Box: return box(rng, g, c, d);
    case SceneFamily3d::Window: return window(rng, g, c, d);
  }
  return false;
}

}  // namespace scenes3d
}  // namespace

std::string to_string(SceneFamily3d f) {
  switch (f) {
    case SceneFamily3d::Tabletop: return "tabletop";
    case SceneFamily3d::Bookshelf: return "bookshelf";
    case SceneFamily3d::Cage: return "cage";
    case SceneFamily3d::Box: return "box";
    case SceneFamily3d::Window: return "window";
  }
  return "unknown";
}

const std::vector<SceneFamily3d>& all_scene_families_3d() {
  static const std::vector<SceneFamily3d> all = {SceneFamily3d::Tabletop, SceneFamily3d::Bookshelf,
                                                 SceneFamily3d::Cage, SceneFamily3d::Box, SceneFamily3d::Window};
  return all;
}

bool is_scene_family_3d(const std::string& name) {
  for (SceneFamily3d f : all_scene_families_3d())
    if (to_string(f) == name) return true;
  return false;
}

SceneFamily3d parse_scene_family_3d(const std::string& name, const std::string& field) {
  for (SceneFamily3d f : all_scene_families_3d())
    if (to_string(f) == name) return f;
  throw InputError(field, "one of tabletop, bookshelf, cage, box, window", "\"" + name + "\"");
}

BenchScene3d generate_bench_scene_3d(const VirtualArms& arms, const ArmCollisionModel& model,
                                     const BenchArm3d& arm, SceneFamily3d family, int index, unsigned seed) {
  using namespace scenes3d;
  const Chain& chain = arms.chain();
  const int m = chain.dof();
  if (arm.ready.size() != m || model.num_links() != m)
    throw std::logic_error("generate_bench_scene_3d: the ready pose or the model does not fit the arm");
  // Each scene has its own stream: the seed, the family, the index and the arm's name.
  std::vector<unsigned> key = {seed, 1000u + static_cast<unsigned>(family), static_cast<unsigned>(index)};
  for (char ch : arm.name) key.push_back(static_cast<unsigned char>(ch));
  std::seed_seq seq(key.begin(), key.end());
  Rng rng(seq);

  std::vector<double> lo(static_cast<size_t>(m)), hi(static_cast<size_t>(m));
  for (int k = 0; k < m; ++k) {
    const auto& l = chain.link(k).limits;
    const double r = arm.ready[k];
    lo[static_cast<size_t>(k)] = std::max(l ? l->lower : -kPi, r - kPi);
    hi[static_cast<size_t>(k)] = std::min(l ? l->upper : kPi, r + kPi);
  }
  const std::vector<Shape> ground = {Shape::plane(Eigen::Vector3d::UnitZ(), 0.0)};
  Checker check(arms, model);
  scenes3d::Goal g;  // not varm::Goal (goal.hpp, in the unity build)
  g.wrist = std::max(model.link_radius(m - 1), m > 1 ? model.link_radius(m - 2) : 0.0);
  double offset = 0.0;  // the wrist's links before the last, up to the first long one (the Panda's 6, the UR5's 4, 5)
  for (int k = m - 2; k >= 0 && chain.segment_length(k) < 0.15; --k)
    offset = std::max(offset, chain.segment_length(k));
  g.wrist_width = 2 * g.wrist + offset;
  Eigen::VectorXd start(m), qg(m);
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    // The start: the ready pose jittered, clear of itself and of the ground.
    for (int k = 0; k < m; ++k) {
      const auto& l = chain.link(k).limits;
      start[k] = arm.ready[k] + uni(rng, -0.15, 0.15);
      if (l) start[k] = std::clamp(start[k], l->lower, l->upper);
    }
    check.set_start(start);
    if (!(check.whole_clearance(ground, check.start()) > kMargin)) continue;
    for (int draw = 0; draw < kGoalDraws; ++draw) {
      for (int k = 0; k < m; ++k) qg[k] = uni(rng, lo[static_cast<size_t>(k)], hi[static_cast<size_t>(k)]);
      check.set_goal(qg);
      if (!(check.whole_clearance(ground, check.goal()) > kMargin)) continue;
      g.point = check.goal().tip.translation();
      g.approach = check.goal().tip.linear().col(2);
      g.chain = check.goal().joint_positions;
      Draft d;
      d.shapes = ground;
      if (!build(family, rng, g, check, d)) continue;
      // The whole scene, self-collision included.
      const double cs = check.whole_clearance(d.shapes, check.start());
      const double cg = check.whole_clearance(d.shapes, check.goal());
      if (!(cs > kMargin && cg > kMargin)) continue;
      // Not trivial: the straight joint-space line from the start to q_g collides.
      if (check_path(arms, model, Shapes(d.shapes), {start, qg}).collision_free) continue;
      BenchScene3d s;
      char name[96];
      std::snprintf(name, sizeof name, "%s-%s-%02d", arm.name.c_str(), to_string(family).c_str(), index);
      s.name = name;
      s.family = family;
      s.start = start;
      s.goal = g.point;
      s.goal_configuration = qg;
      s.obstacles = d.shapes;
      s.start_clearance = cs;
      s.goal_clearance = cg;
      s.fixture = d.frame.isometry();
      s.goal_region = d.region;
      return s;
    }
  }
  throw std::logic_error("generate_bench_scene_3d: no " + to_string(family) + " scene for " + arm.name);
}

}  // namespace varm
