// Obstacles, worlds and the planners: Steps 1-5 (eq. 18-21), the null-space
// baseline, the hybrid and OMPL alone.

#include <algorithm>
#include <limits>

#include "bindings.hpp"
#include "varm/error.hpp"
#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/geometry/sphere_model.hpp"
#include "varm/planning/global_planner.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/null_space_planner.hpp"
#include "varm/planning/planner.hpp"
#include "varm/planning/planner_registry.hpp"
#include "varm/planning/planar.hpp"

namespace varm::python {

std::shared_ptr<PyWorld> PyWorld::planar(std::shared_ptr<const Obstacles> obstacles, double link_radius,
                                         bool self_collision) {
  auto w = std::make_shared<PyWorld>();
  w->obstacles = std::move(obstacles);
  w->world.emplace(*w->obstacles, CollisionOptions{link_radius, self_collision});
  return w;
}

std::shared_ptr<PyWorld> PyWorld::spatial(std::shared_ptr<const io::SpatialScene> scene) {
  auto w = std::make_shared<PyWorld>();
  w->scene = std::move(scene);
  w->world.emplace(w->scene->model, w->scene->shapes, w->scene->spheres);
  return w;
}

namespace {

Points2d points_in(const InArray& a, const char* name) {
  if (a.ndim() != 2 || a.shape(1) != 2) throw InputError(name, "a (k x 2) array of vertices", "another shape");
  Points2d p(static_cast<size_t>(a.shape(0)));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) p[static_cast<size_t>(i)] = {r(i, 0), r(i, 1)};
  return p;
}

struct PyPlanner {
  PyPlanner(std::shared_ptr<VirtualArms> a, std::shared_ptr<PyWorld> w, const Eigen::Vector3d& g,
            const PlannerOptions& o)
      : arms(std::move(a)), world(std::move(w)), goal(g), options(o), ws(*arms, *world->world, options) {}
  std::shared_ptr<VirtualArms> arms;
  std::shared_ptr<PyWorld> world;
  Eigen::Vector3d goal;
  PlannerOptions options;
  PlannerWorkspace ws;
};

// O(**kwargs) of an options struct: its defaults with the keyword arguments
// set by their field names; an unknown one is an InputError naming
// "<section>.<key>" (as the scenario's block would).
template <class O>
O options_from_kwargs(const py::kwargs& kw, const char* section, const char* what) {
  static const std::vector<std::string> keys = field_names<O>();
  py::object o = py::cast(O{});
  for (const auto& item : kw) {
    const std::string key = py::str(item.first);
    if (std::find(keys.begin(), keys.end(), key) == keys.end())
      throw InputError(std::string(section) + "." + key, what, "'" + key + "'" + did_you_mean(key, keys));
    o.attr(item.first) = item.second;
  }
  return o.cast<O>();
}

// The pair that stopped Step 5, as the JSON's blocked_by (1-based), or None.
py::object blocking_out(const ArmClearance& b) {
  if (b.link < 0) return py::none();
  py::dict d;
  if (b.obstacle >= 0) {
    d["link"] = b.link + 1;
    d["obstacle"] = b.obstacle + 1;
  } else {
    d["links"] = py::make_tuple(b.link + 1, b.other_link + 1);
  }
  d["clearance"] = b.distance;
  return d;
}

GlobalAlgorithm algorithm_in(const py::object& a) {
  if (py::isinstance<GlobalAlgorithm>(a)) return a.cast<GlobalAlgorithm>();
  return parse_global_algorithm(py::str(a), "algorithm");
}

HybridResult run_hybrid(const VirtualArms& arms, const PyWorld& world, const InArray& start, const InArray& goal,
                        const PlannerOptions& options, const py::object& algorithm, double time_limit, unsigned seed,
                        const HybridSettings& settings, bool local_first) {
  validate(settings);
  HybridOptions h;
  apply(settings, h);
  h.local = options;
  h.global.algorithm = algorithm_in(algorithm);
  h.seed = seed;
  h.local_first = local_first;
  const Eigen::VectorXd q0 = vector_in(start, arms.dof(), "start");
  const Eigen::Vector3d g = goal_in(goal);
  return call_interruptible([&] { return plan_hybrid(arms, *world.world, q0, g, h, Deadline::in(time_limit)); });
}

}  // namespace

void bind_planning(py::module_& m) {
  py::enum_<ObstacleKind>(m, "ObstacleKind")
      .value("Circle", ObstacleKind::Circle)
      .value("Polygon", ObstacleKind::Polygon)
      .value("Segment", ObstacleKind::Segment)
      .value("Polyline", ObstacleKind::Polyline);
  py::class_<Obstacle>(m, "Obstacle", "A planar obstacle: circle, polygon, segment or polyline")
      .def_static("circle", &Obstacle::circle, py::arg("center"), py::arg("radius"))
      .def_static(
          "polygon", [](const InArray& v) { return Obstacle::polygon(points_in(v, "vertices")); }, py::arg("vertices"))
      .def_static("segment", &Obstacle::segment, py::arg("a"), py::arg("b"))
      .def_static(
          "polyline", [](const InArray& v) { return Obstacle::polyline(points_in(v, "vertices")); },
          py::arg("vertices"))
      .def_property_readonly("kind", [](const Obstacle& o) { return o.kind; })
      .def_property_readonly("points",
                             [](const Obstacle& o) {
                               Eigen::MatrixX2d p(static_cast<Eigen::Index>(o.points.size()), 2);
                               for (size_t i = 0; i < o.points.size(); ++i)
                                 p.row(static_cast<Eigen::Index>(i)) = o.points[i].transpose();
                               return p;
                             })
      .def_property_readonly("radius", [](const Obstacle& o) { return o.radius; });
  py::class_<Obstacles, std::shared_ptr<Obstacles>>(m, "Obstacles",
                                                    "Immutable, validated planar obstacles (InputError naming obstacles[i])")
      .def(py::init([](std::vector<Obstacle> o) { return std::make_shared<Obstacles>(std::move(o)); }),
           py::arg("obstacles") = std::vector<Obstacle>{})
      .def("__len__", &Obstacles::size)
      .def("__getitem__", [](const Obstacles& o, int i) {
        if (i < 0) i += o.size();
        if (i < 0 || i >= o.size()) throw py::index_error("obstacle index out of range");
        return o[i];
      });

  py::enum_<ShapeKind>(m, "ShapeKind")
      .value("Sphere", ShapeKind::Sphere)
      .value("Box", ShapeKind::Box)
      .value("Capsule", ShapeKind::Capsule)
      .value("Cylinder", ShapeKind::Cylinder)
      .value("Plane", ShapeKind::Plane)
      .value("Mesh", ShapeKind::Mesh)
      .value("Cone", ShapeKind::Cone);
  py::class_<Shape>(m, "Shape", "A 3D obstacle (InputError naming e.g. sphere.radius); meshes come from scenario files")
      .def_static("sphere", &Shape::sphere, py::arg("center"), py::arg("radius"))
      .def_static("box", &Shape::box, py::arg("center"), py::arg("size"),
                  py::arg("rotation") = Eigen::Matrix3d::Identity().eval(),
                  "size: full edge lengths along the box's own axes (the columns of rotation)")
      .def_static("capsule", &Shape::capsule, py::arg("a"), py::arg("b"), py::arg("radius"))
      .def_static("cylinder", &Shape::cylinder, py::arg("center"), py::arg("axis"), py::arg("radius"),
                  py::arg("length"))
      .def_static("cone", &Shape::cone, py::arg("center"), py::arg("axis"), py::arg("radius"), py::arg("length"),
                  "A solid cone: base disc of radius at center - length/2 axis, apex at center + length/2 axis")
      .def_static("plane", &Shape::plane, py::arg("normal"), py::arg("offset"),
                  "The half-space normal . x <= offset is solid (the ground: plane((0, 0, 1), 0))")
      .def_property_readonly("kind", &Shape::kind);

  m.def(
      "fit_spheres",
      [](const Shape& shape, double max_excess, int max_spheres_per_primitive) {
        std::vector<SolidPrimitive> solids;
        if (!solid_of(shape, Eigen::Isometry3d::Identity(), solids))
          throw InputError("shape", "a bounded shape (sphere, box, capsule, cylinder, cone, mesh)", "a plane");
        const std::vector<LinkPrimitive> fit =
            fit_link_spheres(solids, {max_excess, max_spheres_per_primitive}, "spheres");
        Eigen::Matrix<double, Eigen::Dynamic, 4> out(static_cast<Eigen::Index>(fit.size()), 4);
        for (size_t i = 0; i < fit.size(); ++i)
          out.row(static_cast<Eigen::Index>(i)) << fit[i].a.transpose(), fit[i].radius;
        return out;
      },
      py::arg("shape"), py::arg("max_excess") = 0.01, py::arg("max_spheres_per_primitive") = 256,
      "Spheres covering every point of the shape (a cone as its cylinder, a mesh as its box), each reaching at "
      "most max_excess (m) beyond it, the fewest of the fit's pattern: rows [x, y, z, radius] (arm.spheres' fit)");

  using Check = PathCheckResult;
  py::class_<Check>(m, "PathCheck", "The whole-path check: conservative advancement along straight joint-space pieces")
      .def_readonly("collision_free", &Check::collision_free)
      .def_readonly("min_clearance", &Check::min_clearance)
      .def_readonly("first_bad_piece", &Check::first_bad_piece)
      .def_readonly("checks", &Check::checks)
      .def_readonly("timed_out", &Check::timed_out)
      .def_property_readonly("nearest", [](const Check& c) { return describe_nearest(c); })
      .def_readonly("nearest_at", &Check::nearest_at);

  py::class_<PyWorld, std::shared_ptr<PyWorld>>(
      m, "World", "What the planners plan among: planar obstacles, or a spatial arm's collision model among 3D shapes")
      .def_static(
          "planar",
          [](std::shared_ptr<Obstacles> o, double link_radius, bool self_collision) {
            require_non_negative(link_radius, "planner", "link_radius");
            return PyWorld::planar(std::move(o), link_radius, self_collision);
          },
          py::arg("obstacles"), py::arg("link_radius") = 0.0, py::arg("self_collision") = true)
      .def_static(
          "spatial",
          [](const VirtualArms& arms, std::vector<Shape> shapes, const py::object& link_radius,
             const std::vector<LinkPair>& ignore_self_pairs, bool self_collision) {
            std::vector<double> radii;
            if (py::isinstance<py::float_>(link_radius) || py::isinstance<py::int_>(link_radius))
              radii.push_back(link_radius.cast<double>());
            else
              radii = link_radius.cast<std::vector<double>>();
            auto scene = std::make_shared<io::SpatialScene>(io::SpatialScene{
                ArmCollisionModel(arms.chain(), radii, ignore_self_pairs, self_collision), "link_radius", 0,
                Shapes(std::move(shapes)), {}, {}, {}});
            scene->spheres = covering_spheres(arms.chain(), scene->model);
            return PyWorld::spatial(std::move(scene));
          },
          py::arg("arms"), py::arg("shapes"), py::arg("link_radius"),
          py::arg("ignore_self_pairs") = std::vector<LinkPair>{}, py::arg("self_collision") = true,
          "A spatial arm among 3D shapes: every link a capsule of link_radius (one value, or one per link), "
          "ignore_self_pairs [[i, j], ...] (links from 1) never checked")
      .def_property_readonly("is_spatial", [](const PyWorld& w) { return w.world->spatial(); })
      .def_property_readonly("dim", [](const PyWorld& w) { return w.world->dim(); })
      .def(
          "clearance",
          [](const PyWorld& w, const VirtualArms& arms, const InArray& q) {
            w.world->require_arm(arms);
            KinematicsData kin(arms);
            WorldData data(*w.world);
            return configuration_clearance(arms, *w.world, vector_in(q, arms.dof(), "q"), kin, data);
          },
          py::arg("arms"), py::arg("q"))
      .def(
          "check_path",
          [](const PyWorld& w, const VirtualArms& arms, const InArray& path, double resolution) {
            w.world->require_arm(arms);
            require_positive(resolution, "planner", "check_resolution");
            const std::vector<Eigen::VectorXd> p = path_in(path, arms.dof(), "path");
            PathCheckOptions o;
            o.resolution = resolution;
            return call_interruptible([&] { return check_path(arms, *w.world, p, o); });
          },
          py::arg("arms"), py::arg("path"), py::arg("resolution") = 0.002);

  py::class_<PlannerOptions> planner_options(m, "PlannerOptions", "The scenario's planner: keys, same names and defaults");
  planner_options
      .def(py::init([](const py::kwargs& kw) {
        return options_from_kwargs<PlannerOptions>(kw, "planner", "a planner option");
      }))
      .def("validate", [](const PlannerOptions& o) { validate(o); });
  def_fields(planner_options);

  py::class_<HybridSettings> hybrid_settings(m, "HybridSettings",
                                             "The scenario's hybrid: keys, same names and defaults");
  hybrid_settings
      .def(py::init([](const py::kwargs& kw) {
        return options_from_kwargs<HybridSettings>(kw, "hybrid", "a hybrid option");
      }))
      .def("validate", [](const HybridSettings& o) { validate(o); });
  def_fields(hybrid_settings);

  py::enum_<StepStatus>(m, "StepStatus")
      .value("Moved", StepStatus::Moved)
      .value("AtGoal", StepStatus::AtGoal)
      .value("Blocked", StepStatus::Blocked)
      .value("MarginBlocked", StepStatus::MarginBlocked)
      .value("Numerical", StepStatus::Numerical)
      .value("TimeLimit", StepStatus::TimeLimit);
  py::class_<StepResult>(m, "StepResult")
      .def_readonly("status", &StepResult::status)
      .def_readonly("reweights", &StepResult::reweights)
      .def_readonly("halvings", &StepResult::halvings)
      .def_readonly("goal_distance", &StepResult::goal_distance)
      .def_readonly("clearance", &StepResult::clearance)
      .def_readonly("commanded", &StepResult::commanded)
      .def_readonly("rank", &StepResult::rank)
      .def_readonly("frozen", &StepResult::frozen)
      .def_property_readonly("blocking", [](const StepResult& r) { return blocking_out(r.blocking); });

  py::class_<PyPlanner>(m, "Planner", "Steps 1-5 one at a time, with a PlannerWorkspace sized once")
      .def(py::init([](std::shared_ptr<VirtualArms> arms, std::shared_ptr<PyWorld> world, const InArray& goal,
                       const PlannerOptions& options) {
             return std::make_unique<PyPlanner>(std::move(arms), std::move(world), goal_in(goal), options);
           }),
           py::arg("arms"), py::arg("world"), py::arg("goal"), py::arg("options") = PlannerOptions{})
      .def(
          "step",
          [](PyPlanner& p, py::handle q) {
            auto qm = vector_out(q, p.arms->dof(), "q");
            return planner_step(*p.arms, *p.world->world, p.goal, p.options, p.ws, qm);
          },
          py::arg("q"), "One iteration of Steps 1-5 from q, in place (on Moved q holds the new joint values)")
      .def_property_readonly("dx_star", [](const PyPlanner& p) -> const Eigen::VectorXd& { return p.ws.dx_star; })
      .def_property_readonly("weights", [](const PyPlanner& p) -> const Eigen::VectorXd& { return p.ws.weights; });

  py::enum_<PlanStatus>(m, "PlanStatus")
      .value("Reached", PlanStatus::Reached)
      .value("Deadlock", PlanStatus::Deadlock)
      .value("Stalled", PlanStatus::Stalled)
      .value("StepBlocked", PlanStatus::StepBlocked)
      .value("MarginBlocked", PlanStatus::MarginBlocked)
      .value("StepLimit", PlanStatus::StepLimit)
      .value("StartInCollision", PlanStatus::StartInCollision)
      .value("PathInCollision", PlanStatus::PathInCollision)
      .value("Numerical", PlanStatus::Numerical)
      .value("TimeLimit", PlanStatus::TimeLimit);
  py::class_<PlanResult>(m, "PlanResult")
      .def_readonly("status", &PlanResult::status)
      .def_property_readonly("reached", &PlanResult::reached)
      .def_readonly("steps", &PlanResult::steps)
      .def_property_readonly("path",
                             [](const PlanResult& r) {
                               return path_out(r.path, r.path.empty() ? 0 : r.path.front().size());
                             })
      .def_readonly("end_error", &PlanResult::end_error)
      .def_readonly("min_clearance", &PlanResult::min_clearance)
      .def_readonly("reweights", &PlanResult::reweights)
      .def_readonly("halvings", &PlanResult::halvings)
      .def_readonly("time_ms", &PlanResult::time_ms)
      .def_readonly("check", &PlanResult::check)
      .def_property_readonly("blocking", [](const PlanResult& r) { return blocking_out(r.blocking); })
      .def_readonly("hint", &PlanResult::hint)
      .def("__repr__", [](const PlanResult& r) {
        return "<varm.PlanResult " + to_string(r.status) + ", " + std::to_string(r.steps) + " steps>";
      });

  py::enum_<HybridStatus>(m, "HybridStatus")
      .value("ReachedLocal", HybridStatus::ReachedLocal)
      .value("ReachedGlobal", HybridStatus::ReachedGlobal)
      .value("StartInCollision", HybridStatus::StartInCollision)
      .value("NoGoalConfiguration", HybridStatus::NoGoalConfiguration)
      .value("GlobalFailed", HybridStatus::GlobalFailed)
      .value("PathInCollision", HybridStatus::PathInCollision)
      .value("TimeLimit", HybridStatus::TimeLimit);
  py::class_<PhaseInfo>(m, "Phase")
      .def_readonly("name", &PhaseInfo::name)
      .def_readonly("status", &PhaseInfo::status)
      .def_readonly("time_ms", &PhaseInfo::time_ms)
      .def_readonly("waypoints", &PhaseInfo::waypoints);
  py::class_<HybridResult>(m, "HybridResult")
      .def_readonly("status", &HybridResult::status)
      .def_readonly("plan", &HybridResult::plan)
      .def_readonly("phases", &HybridResult::phases)
      .def_readonly("goal_configurations", &HybridResult::goal_configurations)
      .def_readonly("used_global", &HybridResult::used_global)
      .def_readonly("time_limited", &HybridResult::time_limited);
  py::enum_<GlobalAlgorithm>(m, "GlobalAlgorithm")
      .value("RRTConnect", GlobalAlgorithm::RRTConnect)
      .value("PRM", GlobalAlgorithm::PRM)
      .value("KPIECE1", GlobalAlgorithm::KPIECE1)
      .value("BiTRRT", GlobalAlgorithm::BiTRRT)
      .value("RRT", GlobalAlgorithm::RRT)
      .value("VarmRRTConnect", GlobalAlgorithm::VarmRRTConnect);

  m.def(
      "plan_local",
      [](const VirtualArms& arms, const PyWorld& world, const InArray& start, const InArray& goal,
         const PlannerOptions& options, double time_limit) {
        const Eigen::VectorXd q0 = vector_in(start, arms.dof(), "start");
        const Eigen::Vector3d g = goal_in(goal);
        return call_interruptible([&] { return plan(arms, *world.world, q0, g, options, Deadline::in(time_limit)); });
      },
      py::arg("arms"), py::arg("world"), py::arg("start"), py::arg("goal"), py::arg("options") = PlannerOptions{},
      py::arg("time_limit") = std::numeric_limits<double>::infinity(),
      "Steps 1-5 until the goal or a stop, then the final path check (time_limit: s, beyond 1e9: none)");
  m.def(
      "plan_null_space",
      [](const VirtualArms& arms, const PyWorld& world, const InArray& start, const InArray& goal,
         const PlannerOptions& options, double time_limit) {
        const Eigen::VectorXd q0 = vector_in(start, arms.dof(), "start");
        const Eigen::Vector3d g = goal_in(goal);
        const NullSpaceOptions o = null_space_options(options);
        return call_interruptible(
            [&] { return plan_null_space(arms, *world.world, q0, g, o, Deadline::in(time_limit)); });
      },
      py::arg("arms"), py::arg("world"), py::arg("start"), py::arg("goal"), py::arg("options") = PlannerOptions{},
      py::arg("time_limit") = std::numeric_limits<double>::infinity(),
      "The Maciejewski-Klein baseline with the same limits and tolerances as options");
  m.def(
      "plan_hybrid",
      [](const VirtualArms& arms, const PyWorld& world, const InArray& start, const InArray& goal,
         const PlannerOptions& options, const py::object& algorithm, double time_limit, unsigned seed,
         const HybridSettings& hybrid) {
        return run_hybrid(arms, world, start, goal, options, algorithm, time_limit, seed, hybrid, true);
      },
      py::arg("arms"), py::arg("world"), py::arg("start"), py::arg("goal"), py::arg("options") = hybrid_local_defaults(),
      py::arg("algorithm") = "varm_rrt_connect", py::arg("time_limit") = 5.0, py::arg("seed") = 1u,
      py::arg("hybrid") = HybridSettings{},
      "Local first, then goal configurations and a global search (varm's RRTConnect by default) on a deadlock, "
      "the finish and the shortening");
  m.def(
      "plan_global",
      [](const VirtualArms& arms, const PyWorld& world, const InArray& start, const InArray& goal,
         const PlannerOptions& options, const py::object& algorithm, double time_limit, unsigned seed,
         const HybridSettings& hybrid) {
        return run_hybrid(arms, world, start, goal, options, algorithm, time_limit, seed, hybrid, false);
      },
      py::arg("arms"), py::arg("world"), py::arg("start"), py::arg("goal"), py::arg("options") = PlannerOptions{},
      py::arg("algorithm") = "rrt_connect", py::arg("time_limit") = 5.0, py::arg("seed") = 1u,
      py::arg("hybrid") = HybridSettings{},
      "OMPL alone toward the same goal configurations");
}

}  // namespace varm::python
