// Scenario and request files, and the command line's JSON results.

#include "bindings.hpp"
#include <nlohmann/json.hpp>

#include "varm/io/run/ik_request.hpp"
#include "varm/io/read/moveit.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/run/plan_run.hpp"
#include "varm/io/read/planner_io.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/run/react_run.hpp"
#include "varm/io/run/simulate_run.hpp"
#include "varm/io/run/solve_request.hpp"

namespace varm::python {

namespace {

/// The document of a path (text None) or of the text of a dict (source "").
io::Field document(const std::optional<std::string>& text, const std::string& source) {
  return text ? io::parse_document(*text, "the dict") : io::load_document(source);
}

/// A YAML document as JSON: numbers, booleans and null by YAML's plain
/// scalars (a quoted scalar stays a string), maps with string keys.
nlohmann::json yaml_json(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : n) o[kv.first.Scalar()] = yaml_json(kv.second);
      return o;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : n) a.push_back(yaml_json(e));
      return a;
    }
    case YAML::NodeType::Scalar: {
      const std::string& s = n.Scalar();
      if (n.Tag() == "!") return s;  // quoted
      if (s == "true" || s == "True" || s == "yes") return true;
      if (s == "false" || s == "False" || s == "no") return false;
      if (s == "~" || s == "null") return nullptr;
      if (!s.empty() && s.find_first_not_of("+-0123456789") == std::string::npos) {
        try {
          return std::stoll(s);
        } catch (const std::exception&) {
        }
      }
      double d = 0;
      if (!s.empty() && s.find_first_not_of("+-0123456789.eE") == std::string::npos && YAML::convert<double>::decode(n, d))
        return d;
      return s;
    }
    default:
      return nullptr;
  }
}

std::shared_ptr<io::Scenario> scenario_in(const std::optional<std::string>& text, const std::string& source) {
  return std::make_shared<io::Scenario>(io::read_scenario(document(text, source), source));
}

/// A command's run with the GIL released and Ctrl-C honoured, then (its JSON text, the scenario's
/// warnings and the run's): `run` gives the run, `json` its text.
template <typename Run, typename Json>
py::tuple json_and_warnings(const io::Scenario& s, Run&& run, Json&& json) {
  std::vector<std::string> warnings = s.warnings;
  const std::string text = call_interruptible([&] {
    const auto r = run();
    warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
    return json(r);
  });
  return py::make_tuple(text, warnings);
}

}  // namespace

void bind_io(py::module_& m) {
  py::class_<io::Scenario, std::shared_ptr<io::Scenario>>(m, "Scenario", "A scenario file, read and validated")
      .def_readonly("name", &io::Scenario::name)
      .def_property_readonly("arms",
                             [](const std::shared_ptr<io::Scenario>& s) {
                               return std::shared_ptr<VirtualArms>(s, &s->arms);
                             })
      .def_readonly("start", &io::Scenario::start)
      .def_readonly("goal", &io::Scenario::goal_point)
      .def_property_readonly("spatial", &io::Scenario::spatial)
      .def_readonly("warnings", &io::Scenario::warnings)
      .def_property_readonly(
          "motions",
          [](const io::Scenario& s) {
            // One dict per obstacle: {"kind": "still" | "velocity" | "path", "velocity": [..] | "times", "positions"}.
            py::list out;
            for (int i = 0; i < s.motions.size(); ++i) {
              const ObstacleMotion& m = s.motions[i];
              py::dict d;
              d["kind"] = to_string(m.kind);
              if (m.kind == MotionKind::Velocity) d["velocity"] = Eigen::Vector3d(m.velocity);
              if (m.kind == MotionKind::Path) {
                Eigen::MatrixXd positions(static_cast<Eigen::Index>(m.positions.size()), 3);
                for (size_t k = 0; k < m.positions.size(); ++k) positions.row(static_cast<Eigen::Index>(k)) = m.positions[k];
                d["times"] = m.times;
                d["positions"] = positions;
              }
              out.append(d);
            }
            return out;
          },
          "The obstacles' motions (obstacles: velocity / path), one dict per obstacle")
      .def_property_readonly("obstacles",
                             [](const io::Scenario& s) {
                               return std::make_shared<Obstacles>(s.spatial() ? Obstacles()
                                                                              : s.obstacles);
                             })
      .def(
          "planner_options",
          [](const io::Scenario& s, bool hybrid) {
            return hybrid ? s.planner.hybrid : s.planner.local;
          },
          py::arg("hybrid") = false, "planner: over the paper's defaults, or (hybrid) over the hybrid's local phase's")
      .def(
          "hybrid_settings", [](const io::Scenario& s) { return s.hybrid; },
          "hybrid: (its keys over HybridSettings' defaults)")
      .def(
          "world",
          [](const io::Scenario& s) {
            if (s.spatial())
              return PyWorld::spatial(std::make_shared<const io::SpatialScene>(io::read_spatial_scene(s)));
            const PlannerOptions o = s.planner.local;
            return PyWorld::planar(std::make_shared<const Obstacles>(s.obstacles), o.link_radius,
                                   o.self_collision);
          },
          "The planar world of planner: and obstacles:, or the spatial arm's collision model and 3D obstacles")
      .def("simulation", [](const io::Scenario& s) { return std::make_shared<Simulation>(io::read_simulation(s)); });

  py::class_<io::SolveRequest, std::shared_ptr<io::SolveRequest>>(m, "SolveRequest")
      .def_property_readonly("arms",
                             [](const std::shared_ptr<io::SolveRequest>& r) {
                               return std::shared_ptr<VirtualArms>(r, &r->arms);
                             })
      .def_readonly("q", &io::SolveRequest::q)
      .def_readonly("dx", &io::SolveRequest::dx)
      .def_readonly("weights", &io::SolveRequest::weights)
      .def_readonly("u", &io::SolveRequest::u)
      .def_readonly("solver", &io::SolveRequest::solver)
      .def_readonly("force", &io::SolveRequest::force);

  m.def("_load_scenario", &scenario_in, py::arg("text"), py::arg("source"));
  m.def(
      "_load_solve_request",
      [](const std::optional<std::string>& text, const std::string& source) {
        return std::make_shared<io::SolveRequest>(io::read_solve_request(document(text, source), source));
      },
      py::arg("text"), py::arg("source"));
  // The commands' JSON text, and the warnings the command line prints on stderr.
  m.def(
      "_solve_json",
      [](const std::optional<std::string>& text, const std::string& source) {
        const io::SolveRequest r = io::read_solve_request(document(text, source), source);
        return call_interruptible([&] { return io::run_solve(r); });
      },
      py::arg("text"), py::arg("source"));
  // `varm ik`'s JSON lines, whether the request was a batch (`targets:`), and
  // its warnings (with `obstacles:`, the links left out of the collision model).
  m.def(
      "_ik_json",
      [](const std::optional<std::string>& text, const std::string& source) {
        const io::IkRequest r = io::read_ik_request(document(text, source), source);
        const std::string lines = call_interruptible([&] { return io::run_ik(r); });
        return py::make_tuple(lines, r.batch, r.warnings);
      },
      py::arg("text"), py::arg("source"));
  // `varm plan`'s JSON, the warnings, and with `trajectory` (the JSON of a
  // `trajectory:` block whose keys replace the scenario's; "{}": the
  // scenario's own) the --trajectory OUT.json text (None: no trajectory).
  m.def(
      "_plan_json",
      [](const std::optional<std::string>& text, const std::string& source, const std::string& planner,
         const std::string& global_planner, double time_limit, unsigned seed,
         const std::optional<std::string>& trajectory) {
        const io::Scenario s = io::read_scenario(document(text, source), source);
        io::PlanRunOptions options{planner, global_planner, time_limit, seed, false, std::nullopt};
        if (trajectory) {
          options.trajectory = true;
          options.trajectory_options = io::read_trajectory_section(
              io::Field{io::parse_document(*trajectory, "trajectory=").node, "trajectory"}, s.trajectory);
        }
        std::vector<std::string> warnings = s.warnings;
        std::optional<std::string> timed;
        const std::string json = call_interruptible([&] {
          const io::PlanRun r = io::run_plan(s, options);
          warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
          if (r.timed()) timed = io::plan_run_trajectory_json(r);
          return io::plan_run_json(s, r);
        });
        return py::make_tuple(json, warnings, timed);
      },
      py::arg("text"), py::arg("source"), py::arg("planner"), py::arg("global_planner"), py::arg("time_limit"),
      py::arg("seed"), py::arg("trajectory") = py::none());
  // varm.load_moveit: the scenario document of a MoveIt problem, as JSON text.
  m.def(
      "_load_moveit_json",
      [](const std::optional<std::string>& arm_text, const std::string& arm_source, const std::string& scene,
         const std::string& request) {
        const io::Field root = document(arm_text, arm_source);
        const bool section = root.has("urdf") && !root.has("arm");  // the arm: section itself
        const io::Field arm = section ? root : root.required("arm", "the arm {urdf: ..., srdf: ..., group: ...}");
        if (!section) root.allow_only({"arm", "points", "task", "planner", "simulation", "description", "name"});
        YAML::Node doc = io::moveit_document(arm, arm_source, scene, request, "");
        if (!section)
          for (const auto& kv : root.node)
            if (kv.first.Scalar() != "arm") doc[kv.first.Scalar()] = kv.second;
        return yaml_json(doc).dump();
      },
      py::arg("arm_text"), py::arg("arm_source"), py::arg("scene"), py::arg("request"));
  m.def(
      "_simulate_json",
      [](const std::optional<std::string>& text, const std::string& source) {
        const io::Scenario s = io::read_scenario(document(text, source), source);
        return json_and_warnings(
            s, [&] { return io::run_simulate(s); },
            [&](const io::SimulateRun& r) { return io::simulate_run_json(s, r); });
      },
      py::arg("text"), py::arg("source"));
  m.def(
      "_react_json",
      [](const std::optional<std::string>& text, const std::string& source, std::optional<bool> damper) {
        const io::Scenario s = io::read_scenario(document(text, source), source);
        io::ReactRunOptions options;
        options.damper = damper;
        return json_and_warnings(
            s, [&] { return io::run_react(s, options); },
            [&](const io::ReactRun& r) { return io::react_run_json(s, r); });
      },
      py::arg("text"), py::arg("source"), py::arg("damper") = py::none());
  // varm.Controller: the scenario's reactive controller, stepped by the caller.
  py::class_<io::ScenarioController>(m, "_Controller")
      .def(py::init([](const std::optional<std::string>& text, const std::string& source, std::optional<bool> damper) {
             io::ReactRunOptions options;
             options.damper = damper;
             return std::make_unique<io::ScenarioController>(io::read_scenario(document(text, source), source),
                                                             options);
           }),
           py::arg("text"), py::arg("source"), py::arg("damper") = py::none())
      .def_property_readonly("warnings",
                             [](const io::ScenarioController& c) {
                               std::vector<std::string> w = c.scenario().warnings;
                               w.insert(w.end(), c.warnings().begin(), c.warnings().end());
                               return w;
                             })
      .def_property_readonly("start", [](const io::ScenarioController& c) { return c.scenario().start; })
      .def_property_readonly("velocity_limits", &io::ScenarioController::velocity_limits)
      .def_property_readonly("rate", [](const io::ScenarioController& c) { return c.controller().options().rate; })
      .def_property_readonly("num_obstacles",
                             [](const io::ScenarioController& c) { return c.controller().num_obstacles(); })
      .def(
          "step",
          [](io::ScenarioController& c, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
            const ControlCommand& cmd = c.controller().step(q, qd, t);
            py::dict d;
            d["status"] = to_string(cmd.status);
            d["qd"] = cmd.qd;
            d["dq"] = cmd.dq;
            d["clearance"] = cmd.clearance;
            d["closing_speed"] = cmd.closing_speed;
            d["goal_distance"] = cmd.goal_distance;
            d["damped"] = cmd.damped;
            d["step_time_us"] = cmd.step_time_us;
            d["planner"] = to_string(cmd.planner);
            // Per point (n each) and per link (m each) the dampers, as ControlCommand has them.
            d["distance"] = cmd.distance;
            d["approach"] = cmd.approach;
            d["bound"] = cmd.bound;
            d["active"] = cmd.active;
            d["link_distance"] = cmd.link_distance;
            d["link_approach"] = cmd.link_approach;
            d["link_bound"] = cmd.link_bound;
            d["link_active"] = cmd.link_active;
            d["self_distance"] = cmd.self_distance;
            d["self_active"] = cmd.self_active;
            d["damper_met"] = cmd.damper_met;
            // The step's work, counted.
            d["reweights"] = cmd.reweights;
            d["halvings"] = cmd.halvings;
            d["frozen"] = cmd.frozen;
            d["remembered"] = cmd.remembered;
            d["damper_solves"] = cmd.damper_solves;
            d["link_pairs"] = cmd.link_pairs;
            return d;
          },
          py::arg("q"), py::arg("qd"), py::arg("t"))
      .def(
          "place_obstacles",
          [](io::ScenarioController& c, double t) { c.controller().place_obstacles(c.scenario().motions, t); },
          py::arg("t"))
      .def(
          "set_obstacle_pose",
          [](io::ScenarioController& c, int i, const Eigen::Vector3d& position, const Eigen::Vector3d& velocity) {
            c.controller().set_obstacle_pose(i, position, velocity);
          },
          py::arg("i"), py::arg("position"), py::arg("velocity") = Eigen::Vector3d::Zero().eval())
      .def(
          "set_goal_point",
          [](io::ScenarioController& c, const Eigen::Vector3d& position) {
            c.controller().set_goal(Goal::point(position));
          },
          py::arg("position"))
      .def(
          "set_goal_joints",
          [](io::ScenarioController& c, const Eigen::VectorXd& q) { c.controller().set_goal(Goal::joints(q)); },
          py::arg("q"));
}

}  // namespace varm::python
