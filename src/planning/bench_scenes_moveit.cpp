#include "varm/planning/bench_scenes_moveit.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <stdexcept>

#include "varm/error.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/kinematics/position_ik.hpp"
#include "varm/planning/world.hpp"

namespace varm {
namespace {
namespace mbm {  // distinct names in the unity build

constexpr double kPi = 3.14159265358979323846;

using Rng = std::mt19937;
// One draw per statement: the order in which a call's arguments are evaluated
// is unspecified, and the scenes must not depend on the compiler.
double uni(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uni_int(Rng& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

// Everything written is rounded to 1e-6 first: the checks see what a reader reads.
double r6(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0.0 ? 0.0 : r;  // no -0
}
Eigen::Vector3d r6(const Eigen::Vector3d& v) { return {r6(v.x()), r6(v.y()), r6(v.z())}; }
Eigen::Quaterniond r6(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond n = q.normalized();
  if (n.w() < 0) n.coeffs() = -n.coeffs();
  return Eigen::Quaterniond(r6(n.w()), r6(n.x()), r6(n.y()), r6(n.z()));
}
Eigen::Quaterniond yaw_q(double yaw) { return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())); }

Eigen::Isometry3d iso(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.normalized().toRotationMatrix();
  t.translation() = p;
  return t;
}

BenchPrimitive box(const Eigen::Vector3d& size, const Eigen::Vector3d& at,
                   const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return {PrimitiveType::Box, {r6(size.x()), r6(size.y()), r6(size.z())}, r6(at), r6(q)};
}
// A cylinder along the object's z (or turned by q): [height, radius].
BenchPrimitive cylinder(double height, double radius, const Eigen::Vector3d& at,
                        const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  return {PrimitiveType::Cylinder, {r6(height), r6(radius)}, r6(at), r6(q)};
}
BenchPrimitive sphere(double radius, const Eigen::Vector3d& at) {
  return {PrimitiveType::Sphere, {r6(radius)}, r6(at), Eigen::Quaterniond::Identity()};
}
BenchObject object(const std::string& id, const Eigen::Vector3d& at, double yaw) {
  BenchObject o;
  o.id = id;
  o.position = r6(at);
  o.orientation = r6(yaw_q(yaw));
  return o;
}
// A point of object o's frame in the planning frame.
Eigen::Vector3d world(const BenchObject& o, const Eigen::Vector3d& local) {
  return iso(o.position, o.orientation) * local;
}
Eigen::Vector3d world_dir(const BenchObject& o, const Eigen::Vector3d& local) {
  return o.orientation.normalized() * local;
}

// A grasp pose: the tool point and the direction the gripper points in; the
// fingers open along `fingers` (orthogonalised against the approach).
struct Grasp {
  Eigen::Vector3d position;
  Eigen::Vector3d approach;
  Eigen::Vector3d fingers;
};
using Cell = std::function<Grasp(Rng&)>;

struct Draft {
  std::vector<BenchObject> objects;
  std::vector<Cell> cells;  // the goal's cell first; the others may hold the start
};

// Tilts `d` by up to `angle` about a random axis orthogonal to it.
Eigen::Vector3d tilt(Rng& rng, const Eigen::Vector3d& d, double angle) {
  Eigen::Vector3d ortho = d.unitOrthogonal();
  ortho = Eigen::AngleAxisd(uni(rng, -kPi, kPi), d) * ortho;
  return (Eigen::AngleAxisd(uni(rng, 0, angle), ortho) * d).normalized();
}

// The floor: the Panda's base stands on it.
BenchObject floor_object() {
  BenchObject o = object("floor", {0, 0, -0.011}, 0.0);
  o.primitives.push_back(box({2.4, 2.4, 0.02}, {0, 0, 0}));
  return o;
}

// A table: top [dx, dy, thickness] at height h, four legs; the object's frame on the floor at its centre.
BenchObject table(const std::string& id, const Eigen::Vector3d& at, double yaw, double dx, double dy, double h) {
  BenchObject o = object(id, at, yaw);
  const double t = 0.03, leg = 0.025;
  o.primitives.push_back(box({dx, dy, t}, {0, 0, h - t / 2}));
  for (int i = 0; i < 4; ++i) {
    const double sx = i & 1 ? 1 : -1, sy = i & 2 ? 1 : -1;
    o.primitives.push_back(cylinder(h - t, leg, {sx * (dx / 2 - 0.05), sy * (dy / 2 - 0.05), (h - t) / 2}));
  }
  return o;
}

// A can (a cylinder with a rim) or a carton (a box with a lid), standing at `at`.
BenchObject item(Rng& rng, const std::string& id, const Eigen::Vector3d& at, bool can, double& radius,
                 double& height) {
  BenchObject o = object(id, at, uni(rng, -kPi, kPi));
  if (can) {
    radius = uni(rng, 0.02, 0.032);
    height = uni(rng, 0.09, 0.17);
    o.primitives.push_back(cylinder(height - 0.01, radius, {0, 0, (height - 0.01) / 2}));
    o.primitives.push_back(cylinder(0.01, radius + 0.004, {0, 0, height - 0.005}));
  } else {
    const double a = uni(rng, 0.04, 0.08), b = uni(rng, 0.04, 0.08);
    height = uni(rng, 0.06, 0.16);
    radius = 0.5 * std::hypot(a, b);
    o.primitives.push_back(box({a, b, height - 0.015}, {0, 0, (height - 0.015) / 2}));
    o.primitives.push_back(box({a + 0.006, b + 0.006, 0.015}, {0, 0, height - 0.0075}));
  }
  return o;
}

// A side grasp of an upright item (axis through `base`, top at base.z + height), from
// the robot's side, or one from above.
Cell item_cell(const Eigen::Vector3d& base, double radius, double height, bool from_above) {
  return [=](Rng& rng) {
    Grasp g;
    if (from_above) {
      g.approach = tilt(rng, -Eigen::Vector3d::UnitZ(), 0.2);
      g.position = base + Eigen::Vector3d(0, 0, height) - g.approach * uni(rng, 0.03, 0.05);
      g.fingers = Eigen::AngleAxisd(uni(rng, -kPi, kPi), Eigen::Vector3d::UnitZ()) * Eigen::Vector3d::UnitX();
    } else {
      const Eigen::Vector2d out = base.head<2>().normalized();
      const double yaw = std::atan2(out.y(), out.x()) + uni(rng, -0.5, 0.5);
      g.approach = Eigen::Vector3d(std::cos(yaw), std::sin(yaw), uni(rng, -0.15, 0.15)).normalized();
      const Eigen::Vector3d centre = base + Eigen::Vector3d(0, 0, height * uni(rng, 0.45, 0.7));
      g.position = centre - g.approach * (radius + uni(rng, 0.025, 0.045));
      g.fingers = Eigen::Vector3d::UnitZ().cross(g.approach);
    }
    return g;
  };
}

// A cell of a shelf or cage: the tool point in [lo, hi] of object o's frame,
// the gripper along o's +x (into it), the fingers horizontal.
Cell box_cell(const BenchObject& o, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double yaw_jitter) {
  return [=](Rng& rng) {
    Grasp g;
    const double z = uni(rng, lo.z(), hi.z()), y = uni(rng, lo.y(), hi.y());
    const Eigen::Vector3d local(uni(rng, lo.x(), hi.x()), y, z);
    g.position = world(o, local);
    const double yaw = uni(rng, -yaw_jitter, yaw_jitter);
    g.approach = world_dir(o, Eigen::Vector3d(std::cos(yaw), std::sin(yaw), uni(rng, -0.1, 0.1)).normalized());
    g.fingers = Eigen::Vector3d::UnitZ().cross(g.approach);
    return g;
  };
}

// Places `count` items on a rectangle of object `base`'s frame (x in [x0, x1],
// y in [y0, y1], standing at height z), apart by `gap`; each a cell.
void place_items(Rng& rng, Draft& d, const BenchObject& base, double x0, double x1, double y0, double y1, double z,
                 int count, double gap, bool cans_only, const std::string& prefix, bool from_above) {
  std::vector<Eigen::Vector3d> placed;
  std::vector<double> radii;
  for (int tries = 0; static_cast<int>(placed.size()) < count && tries < 60 * count; ++tries) {
    const Eigen::Vector3d at = world(base, {uni(rng, x0, x1), uni(rng, y0, y1), z});
    const bool can = cans_only || uni_int(rng, 0, 2) > 0;
    double radius = 0, height = 0;
    Rng probe = rng;  // the item's size without consuming draws twice
    BenchObject o = item(probe, prefix + std::to_string(placed.size() + 1), at, can, radius, height);
    bool ok = true;
    for (size_t i = 0; i < placed.size(); ++i)
      if ((placed[i] - at).head<2>().norm() < radius + radii[i] + gap) ok = false;
    if (!ok) continue;
    rng = probe;
    placed.push_back(at);
    radii.push_back(radius);
    d.objects.push_back(o);
    d.cells.push_back(item_cell(at, radius, height, from_above && uni_int(rng, 0, 1) == 1));
  }
}

// The scene's direction from the base: a bearing around +x.
double bearing(Rng& rng) { return uni(rng, -0.7, 0.7); }
Eigen::Vector3d along(double yaw, double r, double z = 0) { return {r * std::cos(yaw), r * std::sin(yaw), z}; }

void table_pick(Rng& rng, Draft& d) {
  const double yaw = bearing(rng), dx = uni(rng, 0.4, 0.55), dy = uni(rng, 0.8, 1.1), h = uni(rng, 0.2, 0.35);
  const double r = uni(rng, 0.3, 0.4) + dx / 2;
  const BenchObject t = table("table", along(yaw, r), yaw + uni(rng, -0.2, 0.2), dx, dy, h);
  d.objects.push_back(t);
  place_items(rng, d, t, -dx / 2 + 0.06, dx / 2 - 0.06, -0.35, 0.35, h, uni_int(rng, 3, 6), 0.07, false, "item",
              true);
}

void table_under_pick(Rng& rng, Draft& d) {
  const double yaw = bearing(rng), dx = uni(rng, 0.5, 0.65), dy = uni(rng, 0.9, 1.2), h = uni(rng, 0.5, 0.62);
  const double r = uni(rng, 0.28, 0.36) + dx / 2;
  const BenchObject t = table("table", along(yaw, r), yaw + uni(rng, -0.15, 0.15), dx, dy, h);
  d.objects.push_back(t);
  // A low stand under the top, the items on it.
  const double sh = uni(rng, 0.05, 0.15);
  BenchObject stand = object("stand", world(t, {0, 0, 0}), 0.0);
  stand.orientation = t.orientation;
  stand.primitives.push_back(box({dx - 0.16, dy - 0.2, sh}, {0, 0, sh / 2}));
  d.objects.push_back(stand);
  place_items(rng, d, t, -dx / 2 + 0.1, dx / 2 - 0.12, -0.3, 0.3, sh, uni_int(rng, 2, 4), 0.08, true, "item", false);
}

// A stand (a block on the floor) at `at`, top at height h.
BenchObject stand_block(const Eigen::Vector3d& at, double yaw, double sx, double sy, double h) {
  BenchObject o = object("stand", at, yaw);
  o.primitives.push_back(box({sx, sy, h}, {0, 0, h / 2}));
  return o;
}

void open_box(Rng& rng, Draft& d) {
  const double yaw = bearing(rng), r = uni(rng, 0.45, 0.62), hs = uni(rng, 0.08, 0.25);
  const double lx = uni(rng, 0.3, 0.42), ly = uni(rng, 0.32, 0.45), wall = uni(rng, 0.15, 0.25), t = uni(rng, 0.01, 0.02);
  const double turn = yaw + uni(rng, -0.5, 0.5);
  d.objects.push_back(stand_block(along(yaw, r), turn, lx + 0.1, ly + 0.1, hs));
  BenchObject b = object("box", along(yaw, r, hs), turn);
  b.primitives.push_back(box({lx, ly, t}, {0, 0, t / 2}));
  b.primitives.push_back(box({t, ly, wall}, {-(lx - t) / 2, 0, wall / 2}));
  b.primitives.push_back(box({t, ly, wall}, {(lx - t) / 2, 0, wall / 2}));
  b.primitives.push_back(box({lx - 2 * t, t, wall}, {0, -(ly - t) / 2, wall / 2}));
  b.primitives.push_back(box({lx - 2 * t, t, wall}, {0, (ly - t) / 2, wall / 2}));
  d.objects.push_back(b);
  // The goal: pointing down into the box, the fingers along its longer side.
  const double mx = lx / 2 - t - 0.07, my = ly / 2 - t - 0.11;
  d.cells.push_back([=](Rng& g_rng) {
    Grasp g;
    g.position = world(b, {uni(g_rng, -mx, mx), uni(g_rng, -my, my), t + uni(g_rng, 0.04, 0.09)});
    g.approach = tilt(g_rng, -Eigen::Vector3d::UnitZ(), 0.15);
    g.fingers = world_dir(b, Eigen::Vector3d(uni(g_rng, -0.2, 0.2), 1, 0).normalized());
    return g;
  });
  // A small item in a corner.
  const double sx = uni_int(rng, 0, 1) ? 1 : -1;
  double radius = 0, height = 0;
  d.objects.push_back(item(rng, "item1", world(b, {sx * (lx / 2 - t - 0.04), (ly / 2 - t - 0.04), t}), true,
                           radius, height));
}

struct ShelfKind {
  int cells_lo, cells_hi;
  double cell_lo, cell_hi;  // cell heights
  double board;             // board thickness
  double base_lo, base_hi;  // height of the lowest board
  double dist_lo, dist_hi;  // distance of the front from the base
  bool divider;             // a vertical board splitting the cells
};

void bookshelf(Rng& rng, Draft& d, const ShelfKind& k) {
  const double yaw = bearing(rng), r = uni(rng, k.dist_lo, k.dist_hi);
  const double depth = uni(rng, 0.28, 0.36), width = uni(rng, k.divider ? 0.7 : 0.55, k.divider ? 0.9 : 0.8);
  const double t = k.board;
  const int cells = uni_int(rng, k.cells_lo, k.cells_hi);
  std::vector<double> boards = {uni(rng, k.base_lo, k.base_hi)};  // board tops
  for (int i = 0; i < cells; ++i) boards.push_back(boards.back() + uni(rng, k.cell_lo, k.cell_hi));
  const double height = boards.back();
  BenchObject s = object("bookshelf", along(yaw, r), yaw + uni(rng, -0.25, 0.25));
  // Frame: the front's middle on the floor, x into the shelf.
  s.primitives.push_back(box({depth, t, height}, {depth / 2, -(width + t) / 2, height / 2}));
  s.primitives.push_back(box({depth, t, height}, {depth / 2, (width + t) / 2, height / 2}));
  s.primitives.push_back(box({t, width + 2 * t, height}, {depth + t / 2, 0, height / 2}));
  for (double z : boards) s.primitives.push_back(box({depth, width, t}, {depth / 2, 0, z - t / 2}));
  if (boards.front() > 0.05) s.primitives.push_back(box({depth, width, boards.front() - t}, {depth / 2, 0, (boards.front() - t) / 2}));
  if (k.divider) s.primitives.push_back(box({depth, t, height}, {depth / 2, 0, height / 2}));
  d.objects.push_back(s);
  const double half = k.divider ? (width / 2 - t / 2) : width;  // a cell's width
  std::vector<Cell> cells_found;
  for (int i = 0; i < cells; ++i) {
    const double z0 = boards[static_cast<size_t>(i)], z1 = boards[static_cast<size_t>(i) + 1] - t;
    if (z0 < 0.08 || z0 > 1.05) continue;  // out of reach
    const double lo_z = z0 + 0.065, hi_z = z1 - 0.065;
    if (hi_z <= lo_z) continue;
    for (int side = 0; side < (k.divider ? 2 : 1); ++side) {
      const double yc = k.divider ? (side == 0 ? -1 : 1) * (t / 2 + half / 2) : 0.0;
      const double my = half / 2 - 0.12;
      if (my <= 0) continue;
      cells_found.push_back(box_cell(s, {0.06, yc - my, lo_z}, {depth - 0.07, yc + my, hi_z}, 0.3));
    }
  }
  std::shuffle(cells_found.begin(), cells_found.end(), rng);
  d.cells = cells_found;
}

void cage(Rng& rng, Draft& d) {
  const double yaw = bearing(rng), r = uni(rng, 0.5, 0.62), hs = uni(rng, 0.1, 0.3);
  const double side = uni(rng, 0.38, 0.5), height = uni(rng, 0.3, 0.42), bar = uni(rng, 0.008, 0.014);
  const double turn = yaw + uni(rng, -0.3, 0.3);
  d.objects.push_back(stand_block(along(yaw, r), turn, side + 0.1, side + 0.1, hs));
  // Frame: the cage's floor centre; the open front at x = -side / 2 faces the base.
  BenchObject c = object("cage", along(yaw, r, hs), turn);
  const double s2 = side / 2;
  const Eigen::Quaterniond along_x(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond along_y(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));
  for (int i = 0; i < 4; ++i)  // the corner posts
    c.primitives.push_back(cylinder(height, bar, {i & 1 ? s2 : -s2, i & 2 ? s2 : -s2, height / 2}));
  // Middle posts at the back and the sides, bars around the top and the bottom
  // (the front's bottom bar low), bars across the top.
  c.primitives.push_back(cylinder(height, bar, {s2, 0, height / 2}));
  c.primitives.push_back(cylinder(height, bar, {0, -s2, height / 2}));
  c.primitives.push_back(cylinder(height, bar, {0, s2, height / 2}));
  for (double z : {height, 0.03}) {
    c.primitives.push_back(cylinder(side, bar, {-s2, 0, z}, along_y));
    c.primitives.push_back(cylinder(side, bar, {s2, 0, z}, along_y));
    c.primitives.push_back(cylinder(side, bar, {0, -s2, z}, along_x));
    c.primitives.push_back(cylinder(side, bar, {0, s2, z}, along_x));
  }
  c.primitives.push_back(cylinder(side, bar, {0, 0, height}, along_x));
  if (uni_int(rng, 0, 1)) c.primitives.push_back(sphere(0.03, {s2, s2, height}));  // a knob on a corner
  d.objects.push_back(c);
  // The target: a can inside, reached through the front.
  double radius = 0, height_item = 0;
  const Eigen::Vector3d at = world(c, {uni(rng, -0.02, s2 - 0.08), uni(rng, -s2 + 0.1, s2 - 0.1), 0.0});
  d.objects.push_back(item(rng, "item1", at, true, radius, height_item));
  const Eigen::Vector3d dir = world_dir(c, Eigen::Vector3d::UnitX());
  d.cells.push_back([=](Rng& g_rng) {
    Grasp g;
    const double a = std::atan2(dir.y(), dir.x()) + uni(g_rng, -0.35, 0.35);
    g.approach = Eigen::Vector3d(std::cos(a), std::sin(a), uni(g_rng, -0.1, 0.1)).normalized();
    const double back = radius + uni(g_rng, 0.025, 0.045);
    g.position = at + Eigen::Vector3d(0, 0, height_item * uni(g_rng, 0.45, 0.7)) - g.approach * back;
    g.fingers = Eigen::Vector3d::UnitZ().cross(g.approach);
    return g;
  });
}

void build(MoveitFamily f, Rng& rng, Draft& d) {
  d.objects.push_back(floor_object());
  switch (f) {
    case MoveitFamily::TablePick: return table_pick(rng, d);
    case MoveitFamily::TableUnderPick: return table_under_pick(rng, d);
    case MoveitFamily::Box: return open_box(rng, d);
    case MoveitFamily::BookshelfSmall: return bookshelf(rng, d, {2, 3, 0.26, 0.32, 0.02, 0.15, 0.3, 0.42, 0.55, false});
    case MoveitFamily::BookshelfTall: return bookshelf(rng, d, {4, 5, 0.26, 0.3, 0.025, 0.0, 0.1, 0.48, 0.6, false});
    case MoveitFamily::BookshelfThin: return bookshelf(rng, d, {3, 4, 0.22, 0.26, 0.01, 0.05, 0.25, 0.42, 0.55, true});
    case MoveitFamily::Cage: return cage(rng, d);
  }
}

// The tool frame of a grasp: z the approach, y the fingers' axis.
Eigen::Matrix3d grasp_frame(const Grasp& g) {
  const Eigen::Vector3d z = g.approach.normalized();
  Eigen::Vector3d y = g.fingers - g.fingers.dot(z) * z;
  if (y.norm() < 1e-6) y = z.unitOrthogonal();
  y.normalize();
  Eigen::Matrix3d r;
  r.col(0) = y.cross(z);
  r.col(1) = y;
  r.col(2) = z;
  return r;
}

class Solver {
 public:
  Solver(const MoveitBenchRobot& robot, const MoveitBenchOptions& options, const Shapes& shapes)
      : robot_(robot),
        world_(robot.model, shapes),
        data_(world_),
        kin_(robot.arms),
        options_(options) {}

  // A goal configuration for the grasp (its rounded values), or empty.
  Eigen::VectorXd ik(Rng& rng, const Grasp& g, Eigen::Isometry3d* pose) {
    PositionIkOptions o;
    o.tolerance = 1e-7;
    o.time_limit = std::numeric_limits<double>::infinity();
    o.max_restarts = options_.ik_restarts;
    o.random_seed = static_cast<unsigned>(rng());
    PositionIk solver(robot_.pose_arms, o);
    IkTarget t;
    t.position = g.position;
    t.orientation = grasp_frame(g);
    // From the ready pose turned toward the target (joint 1), then random restarts.
    Eigen::VectorXd seed = robot_.ready;
    seed[0] = std::atan2(g.position.y(), g.position.x());
    const PositionIkResult r = solver.solve(t, seed);
    if (r.status != PositionIkStatus::Solved) return {};
    if (pose) *pose = iso(t.position, Eigen::Quaterniond(*t.orientation));
    return rounded(r.q);
  }
  Eigen::VectorXd rounded(const Eigen::VectorXd& q) const {
    Eigen::VectorXd out(q.size());
    for (Eigen::Index k = 0; k < q.size(); ++k) {
      double v = r6(q[k]);
      const auto& l = robot_.arms.chain().link(static_cast<int>(k)).limits;
      if (l) {
        if (v > l->upper) v = r6(l->upper - 1e-6);
        if (v < l->lower) v = r6(l->lower + 1e-6);
      }
      out[k] = v;
    }
    return out;
  }
  double clearance(const Eigen::VectorXd& q) {
    return configuration_clearance(robot_.arms, world_, q, kin_, data_);
  }
  bool line_free(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    return check_path(robot_.arms, world_, {a, b}).collision_free;
  }

 private:
  const MoveitBenchRobot& robot_;
  World world_;
  WorldData data_;
  KinematicsData kin_;
  const MoveitBenchOptions& options_;
};

}  // namespace mbm
}  // namespace

std::string to_string(MoveitFamily f) {
  switch (f) {
    case MoveitFamily::TablePick: return "table_pick";
    case MoveitFamily::TableUnderPick: return "table_under_pick";
    case MoveitFamily::Box: return "box";
    case MoveitFamily::BookshelfSmall: return "bookshelf_small";
    case MoveitFamily::BookshelfTall: return "bookshelf_tall";
    case MoveitFamily::BookshelfThin: return "bookshelf_thin";
    case MoveitFamily::Cage: return "cage";
  }
  return "unknown";
}

const std::vector<MoveitFamily>& all_moveit_families() {
  static const std::vector<MoveitFamily> all = {
      MoveitFamily::TablePick,     MoveitFamily::TableUnderPick, MoveitFamily::Box,  MoveitFamily::BookshelfSmall,
      MoveitFamily::BookshelfTall, MoveitFamily::BookshelfThin,  MoveitFamily::Cage};
  return all;
}

MoveitFamily parse_moveit_family(const std::string& name, const std::string& field) {
  for (MoveitFamily f : all_moveit_families())
    if (to_string(f) == name) return f;
  throw InputError(field,
                   "one of table_pick, table_under_pick, box, bookshelf_small, bookshelf_tall, bookshelf_thin, cage",
                   "\"" + name + "\"");
}

std::vector<Shape> bench_object_shapes(const std::vector<BenchObject>& objects) {
  std::vector<Shape> out;
  for (const BenchObject& o : objects) {
    const Eigen::Isometry3d to = mbm::iso(o.position, o.orientation);
    for (const BenchPrimitive& p : o.primitives) {
      const Eigen::Isometry3d t = to * mbm::iso(p.position, p.orientation);
      const std::vector<double>& d = p.dimensions;
      switch (p.type) {
        case PrimitiveType::Box: out.push_back(Shape::box(t.translation(), {d[0], d[1], d[2]}, t.linear())); break;
        case PrimitiveType::Sphere: out.push_back(Shape::sphere(t.translation(), d[0])); break;
        case PrimitiveType::Cylinder:
          out.push_back(Shape::cylinder(t.translation(), t.linear().col(2), d[1], d[0]));
          break;
        case PrimitiveType::Cone: throw std::logic_error("bench_object_shapes: varm has no cone shape");
      }
    }
  }
  return out;
}

MoveitBenchProblem generate_moveit_problem(const MoveitBenchRobot& robot, MoveitFamily family, int index,
                                           unsigned seed, const MoveitBenchOptions& options) {
  using namespace mbm;
  const int m = robot.arms.dof();
  if (robot.ready.size() != m || robot.model.num_links() != m || robot.pose_arms.dof() != m)
    throw std::logic_error("generate_moveit_problem: the robot's parts do not fit");
  // Each problem its own stream: the seed, the family and the index.
  std::seed_seq seq{seed, 2000u + static_cast<unsigned>(family), static_cast<unsigned>(index)};
  Rng rng(seq);
  MoveitBenchProblem p;
  p.family = family;
  p.index = index;
  const Eigen::VectorXd& ready = robot.ready;
  const int nontrivial_draws = static_cast<int>(std::ceil(options.nontrivial_fraction * options.scene_draws));
  for (int draw = 0; draw < options.scene_draws; ++draw) {
    Draft d;
    build(family, rng, d);
    if (d.cells.empty()) {
      ++p.rejected.scene;
      continue;
    }
    const std::vector<Shape> list = bench_object_shapes(d.objects);
    const Shapes shapes(list);
    Solver solver(robot, options, shapes);
    for (int gd = 0; gd < options.goal_draws; ++gd) {
      Eigen::Isometry3d pose;
      const Eigen::VectorXd goal = solver.ik(rng, d.cells.front()(rng), &pose);
      if (goal.size() == 0) {
        ++p.rejected.goal_ik;
        continue;
      }
      const double cg = solver.clearance(goal);
      if (!(cg >= options.margin)) {
        ++p.rejected.goal_clear;
        continue;
      }
      for (int sd = 0; sd < options.start_draws; ++sd) {
        // The start: a grasp in another cell (half the time, when there is one), else the ready pose perturbed.
        Eigen::VectorXd start;
        const bool grasp = d.cells.size() > 1 && uni_int(rng, 0, 1) == 1;
        if (grasp) {
          const size_t c = static_cast<size_t>(uni_int(rng, 1, static_cast<int>(d.cells.size()) - 1));
          start = solver.ik(rng, d.cells[c](rng), nullptr);
          if (start.size() == 0) {
            ++p.rejected.start_ik;
            continue;
          }
        } else {
          start = ready;
          for (int k = 0; k < m; ++k) start[k] += uni(rng, -0.2, 0.2);
          start = solver.rounded(start);
        }
        const double cs = solver.clearance(start);
        if (!(cs >= options.margin)) {
          ++p.rejected.start_clear;
          continue;
        }
        const bool free = solver.line_free(start, goal);
        if (free && draw < nontrivial_draws) {
          ++p.rejected.trivial;
          continue;
        }
        p.objects = d.objects;
        p.start = start;
        p.goal = goal;
        p.goal_pose = pose;
        p.start_is_grasp = grasp;
        p.start_clearance = cs;
        p.goal_clearance = cg;
        p.straight_line_collides = !free;
        return p;
      }
    }
  }
  throw std::logic_error("generate_moveit_problem: no " + to_string(family) + " problem " + std::to_string(index) +
                         " in " + std::to_string(options.scene_draws) + " scenes");
}

}  // namespace varm
