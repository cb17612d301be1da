#include "varm/io/run/ik_request.hpp"

#include <chrono>
#include <cmath>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "varm/input_limits.hpp"
#include "varm/io/read/goal_io.hpp"
#include "varm/io/read/model_io.hpp"
#include "varm/io/read/solver_io.hpp"
#include "varm/planning/collision_free_ik.hpp"
#include "varm/planning/world.hpp"

namespace varm::io {

namespace {

constexpr int kIkMaxCount = 1000000;  // iterations, restarts: beyond this a request is a mistake
constexpr double kIkMaxTimeLimit = 3600.0;

IkTarget ik_read_target(const Field& f, bool planar, double angle_scale) {
  IkTarget t;
  if (f.is_sequence()) {
    t.position = read_point(f, planar);
    return t;
  }
  if (!f.is_map())
    f.fail(planar ? "[x, y] or {position: [x, y], phi: angle}"
                  : "[x, y, z], {position: [x, y, z], rpy: [r, p, y]} or {position: [x, y, z], quaternion: [w, x, y, z]}",
           f.describe());
  if (planar)
    f.allow_only({"position", "phi"});
  else
    f.allow_only({"position", "rpy", "quaternion"});
  t.position = read_point(f.required("position", planar ? "a position [x, y] (m)" : "a position [x, y, z] (m)"),
                           planar);
  t.orientation = read_orientation(f, planar, angle_scale);
  return t;
}

Eigen::VectorXd ik_read_seed(const Field& f, int m, double angle_scale) {
  if (!f.is_sequence() || static_cast<int>(f.node.size()) != m)
    f.fail(std::to_string(m) + " joint values (one per joint)", f.describe());
  return f.as_vector(m) * angle_scale;
}

int ik_read_count(const Field& f, int lo) {
  const int v = f.as_int();
  if (v < lo || v > kIkMaxCount)
    f.fail("an integer from " + std::to_string(lo) + " to " + std::to_string(kIkMaxCount), std::to_string(v));
  return v;
}

}  // namespace

IkRequest read_ik_request(const Field& root, const std::string& source) {
  root.allow_only({"angles", "arm", "points", "levels", "posture", "target", "targets", "seed", "seeds",
                   "tolerance", "time_limit", "max_iterations", "max_restarts", "random_seed", "solver",
                   "obstacles", "min_clearance"});
  const double angle_scale = read_angle_unit(root);
  ArmInfo info;
  Chain chain = read_arm(root.required("arm", "an arm description"), angle_scale, source, &info);
  const bool planar = chain.is_planar();
  const int m = chain.dof();
  // The collision model and the obstacles, read as a scenario's.
  std::shared_ptr<const SpatialScene> scene;
  if (root.has("obstacles")) {
    const Field obstacles = root.optional("obstacles");
    if (planar) obstacles.fail("obstacles only for a spatial arm (a URDF arm: its collision model)", "a planar arm");
    scene = std::make_shared<const SpatialScene>(read_spatial_scene(chain, info, obstacles, source));
  }
  double min_clearance = 0.004;
  if (root.has("min_clearance")) {
    const Field c = root.optional("min_clearance");
    if (!scene) c.fail("min_clearance only with obstacles", "no obstacles");
    min_clearance = c.as_non_negative();
    if (min_clearance > 1.0) c.fail("a clearance 0 <= c <= 1 (m)", c.describe());
  }
  std::vector<PointSpec> points = read_points(root.optional("points"));

  if (root.has("target") && root.has("targets"))
    root.optional("targets").fail("either target or targets, not both", "both");
  std::vector<IkTarget> targets;
  const bool batch = root.has("targets");
  if (batch) {
    const Field list = root.optional("targets");
    const size_t count = list.sequence_size(1);
    for (size_t i = 0; i < count; ++i) targets.push_back(ik_read_target(list.at(i), planar, angle_scale));
  } else {
    targets.push_back(ik_read_target(
        root.required("target", planar ? "a target [x, y] or {position, phi}"
                                       : "a target [x, y, z] or {position, rpy or quaternion}"),
        planar, angle_scale));
  }
  bool oriented = false;
  for (const IkTarget& t : targets) oriented = oriented || t.orientation.has_value();
  Task task = planar ? (oriented ? Task::planar_xyphi() : Task::planar_xy())
                     : (oriented ? Task::spatial_full() : Task::spatial_xyz());
  VirtualArms arms = [&] {
    try {
      return VirtualArms(std::move(chain), points, std::move(task));
    } catch (const InputError& e) {
      const Field list = root.optional("points");
      const std::string& f = e.field();
      if (f.rfind("points[", 0) == 0 && list.is_sequence()) {
        const size_t i = std::stoul(f.substr(7));
        if (i >= 1 && i <= list.node.size()) {
          const std::string msg = e.what();
          throw InputError::about(f, msg.substr(0, f.size()) + list.at(i - 1).where() + msg.substr(f.size()));
        }
      }
      throw;
    }
  }();
  const int virtual_points = arms.num_points() - 1;

  Eigen::Matrix3Xd posture;
  if (root.has("posture")) {
    const Field p = root.optional("posture");
    if (!p.is_sequence() || static_cast<int>(p.node.size()) != virtual_points)
      p.fail(std::to_string(virtual_points) + " positions, one per virtual point in `points`", p.describe());
    posture.resize(3, virtual_points);
    for (int i = 0; i < virtual_points; ++i) posture.col(i) = read_point(p.at(static_cast<size_t>(i)), planar);
    for (IkTarget& t : targets) t.posture = posture;
  }

  PositionIkOptions options;
  if (root.has("levels")) {
    const Field l = root.optional("levels");
    if (!l.is_sequence() || static_cast<int>(l.node.size()) != virtual_points)
      l.fail(std::to_string(virtual_points) + " levels, one per virtual point in `points`", l.describe());
    for (int i = 0; i < virtual_points; ++i) {
      const Field li = l.at(static_cast<size_t>(i));
      const int v = li.as_int();
      if (v < 2 || v > 1000) li.fail("a level from 2 to 1000 (level 1 is the end-point's)", std::to_string(v));
      options.point_levels.push_back(v);
    }
  }
  if (root.has("tolerance")) {
    const Field t = root.optional("tolerance");
    options.tolerance = t.as_positive();
    if (options.tolerance > 1.0) t.fail("a tolerance 0 < t <= 1 (m; rad for orientation)", t.describe());
  }
  if (root.has("time_limit")) {
    const Field t = root.optional("time_limit");
    options.time_limit = t.as_positive();
    if (options.time_limit > kIkMaxTimeLimit) t.fail("a time limit 0 < t <= 3600 (s)", t.describe());
  }
  if (root.has("max_iterations")) options.max_iterations = ik_read_count(root.optional("max_iterations"), 1);
  if (root.has("max_restarts")) options.max_restarts = ik_read_count(root.optional("max_restarts"), 0);
  if (root.has("random_seed"))
    options.random_seed = static_cast<unsigned>(ik_read_count(root.optional("random_seed"), 0));
  if (root.has("solver")) options.solver = read_solver_options(root.optional("solver"));

  std::vector<Eigen::VectorXd> seeds(targets.size());
  if (root.has("seed") && root.has("seeds")) root.optional("seeds").fail("either seed or seeds, not both", "both");
  if (root.has("seed")) {
    const Eigen::VectorXd seed = ik_read_seed(root.optional("seed"), m, angle_scale);
    for (auto& s : seeds) s = seed;
  }
  if (root.has("seeds")) {
    const Field list = root.optional("seeds");
    if (!batch) list.fail("seeds only with targets (a batch); one seed: seed", "seeds");
    if (!list.is_sequence() || list.node.size() != targets.size())
      list.fail(std::to_string(targets.size()) + " seeds, one per target", list.describe());
    for (size_t i = 0; i < targets.size(); ++i) seeds[i] = ik_read_seed(list.at(i), m, angle_scale);
  }
  // Options that PositionIk checks again (and the levels against the points).
  PositionIk check(arms, options);
  std::vector<std::string> warnings = scene ? scene->warnings : std::vector<std::string>{};
  return IkRequest{std::move(arms),  std::move(targets), std::move(seeds),   std::move(options),
                   batch,            std::move(scene),   min_clearance,      std::move(warnings)};
}

std::vector<IkAnswer> solve_ik(const IkRequest& request) {
  std::vector<IkAnswer> answers(request.targets.size());
  if (!request.scene) {
    PositionIk ik(request.arms, request.options);
    for (size_t i = 0; i < request.targets.size(); ++i)
      answers[i].result = ik.solve(request.targets[i], request.seeds[i]);
    return answers;
  }
  // Every seed is one attempt; the restarts are CollisionFreeIk's seeds.
  const World world(request.scene->model, request.scene->shapes, request.scene->spheres);
  PositionIkOptions one = request.options;
  one.max_restarts = 0;
  CollisionFreeIk ik(request.arms, world, one, request.min_clearance);
  const double limit = request.options.time_limit;
  for (size_t i = 0; i < request.targets.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const Deadline deadline = limit < 1e6 ? Deadline::after(t0, limit) : Deadline::none();
    const CollisionFreeIkResult c = ik.solve_from_seeds(request.targets[i], request.seeds[i],
                                                        1 + request.options.max_restarts,
                                                        request.options.random_seed, deadline);
    IkAnswer& a = answers[i];
    a.result = c.ik;
    a.result.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    a.checked = true;
    a.solutions = c.solutions;
    a.collided = c.collided;
    if (c.status == CollisionFreeIkStatus::Clear) {
      a.clearance = c.nearest.distance;
      continue;
    }
    a.result.status = PositionIkStatus::NotSolved;
    a.reason = c.collided == 0 ? std::string("no solution found")
                               : "collides: each of the " + std::to_string(c.collided) +
                                     " solutions found meets an obstacle or the arm itself (or comes within "
                                     "min_clearance " + format_length(request.min_clearance) +
                                     "); at q: " + describe_pair(c.nearest);
  }
  return answers;
}

nlohmann::json ik_result_json(const IkAnswer& a) {
  using nlohmann::json;
  const PositionIkResult& r = a.result;
  json out;
  out["status"] = to_string(r.status);
  json q = json::array();
  for (Eigen::Index i = 0; i < r.q.size(); ++i) q.push_back(r.q[i]);
  out["q"] = q;
  out["position_error"] = r.position_error;
  out["orientation_error"] = std::isnan(r.orientation_error) ? json(nullptr) : json(r.orientation_error);
  out["iterations"] = r.iterations;
  out["restarts"] = r.restarts;
  out["time_ms"] = 1e3 * r.time_s;
  if (a.checked) {
    const bool solved = r.status == PositionIkStatus::Solved;
    out["clearance"] = solved && std::isfinite(a.clearance) ? json(a.clearance) : json(nullptr);
    out["solutions"] = a.solutions;
    out["collided"] = a.collided;
    if (!solved) out["reason"] = a.reason;
  }
  return out;
}

std::string ik_json_lines(const std::vector<IkAnswer>& answers) {
  std::string text;
  for (const IkAnswer& a : answers) text += ik_result_json(a).dump() + "\n";
  return text;
}

std::string run_ik(const IkRequest& request, bool* all_solved) {
  const std::vector<IkAnswer> answers = solve_ik(request);
  if (all_solved) {
    *all_solved = true;
    for (const IkAnswer& a : answers) *all_solved = *all_solved && a.result.status == PositionIkStatus::Solved;
  }
  return ik_json_lines(answers);
}

}  // namespace varm::io
