#include "varm/io/read/simulation_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "varm/error.hpp"
#include "varm/io/read/options_io.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/io/read/solver_io.hpp"
#include "varm/io/read/trajectory_file.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {
namespace {

// Defaults of the `simulation:` block (docs/SIMULATION.md).
constexpr double kDefaultK = 20.0;      // N m / rad, every joint
constexpr double kDefaultB = 2.0;       // N m s / rad, every joint
constexpr double kDefaultStep = 0.05;   // m, step length of the moving rules

// A scalar for every joint or a list of m numbers, all positive.
Eigen::VectorXd read_gain(const Field& f, int m) {
  Eigen::VectorXd g;
  if (f.is_scalar()) {
    g = Eigen::VectorXd::Constant(m, f.as_positive());
  } else {
    if (!f.is_sequence() || static_cast<int>(f.node.size()) != m)
      f.fail("a positive number or a list of " + std::to_string(m) + " (one per joint)", f.describe());
    g = f.as_vector(m);
    for (int j = 0; j < m; ++j)
      if (!(g[j] > 0))
        f.at(static_cast<size_t>(j)).fail("a positive gain (eq. 17 needs nonsingular K_j and B_j)",
                                           format_number(g[j]));
  }
  return g;
}

// {rule: goal | hold | point | joint, step, weight, point: [x, y] (spatial: [x, y, z]), joint: k}
PointRule read_rule(const Field& f, int m, const PointRule& fallback, int dim) {
  if (!f.is_map()) f.fail("a rule {rule: goal|hold|point|joint, ...}", f.describe());
  PointRule r = fallback;
  const Field kind = f.required("rule", "goal, hold, point or joint");
  const std::string k = kind.as_string();
  if (k == "goal") {
    f.allow_only({"rule", "step", "weight"});
    r.rule = DisplacementRule::Goal;
  } else if (k == "hold") {
    f.allow_only({"rule", "weight"});
    r.rule = DisplacementRule::Hold;
  } else if (k == "point") {
    f.allow_only({"rule", "point", "step", "weight"});
    r.rule = DisplacementRule::Point;
    const Field p = f.required("point", dim == 3 ? "the fixed point [x, y, z] to move toward"
                                                 : "the fixed point [x, y] to move toward");
    if (dim == 3 && !(p.is_sequence() && p.node.size() == 3))
      p.fail("the fixed point [x, y, z] to move toward (a spatial arm)", p.describe());
    r.target.setZero();
    r.target.head(dim) = p.as_vector(dim);
  } else if (k == "joint") {
    f.allow_only({"rule", "joint", "step", "weight"});
    r.rule = DisplacementRule::Joint;
    const Field j = f.required("joint", "the joint k (1.." + std::to_string(m) + ") to move toward");
    r.joint = j.as_int();
    if (r.joint < 1 || r.joint > m)
      j.fail("a joint from 1 to " + std::to_string(m), std::to_string(r.joint));
  } else {
    kind.fail("goal, hold, point or joint", "'" + k + "'" + did_you_mean(k, {"goal", "hold", "point", "joint"}));
  }
  if (f.has("step")) r.step = f.optional("step").as_positive();
  if (f.has("weight")) r.weight = f.optional("weight").as_positive();
  return r;
}

// `follow:` and its keys: the trajectory file read now (its errors name
// simulation.follow), the keys that only a goal-seeking run uses refused.
void read_follow(const Field& s, int m, const std::string& source_dir, SimulationSection& section) {
  const char* only_with[] = {"settle_time", "tracking_tolerance", "feed_forward", "gravity_compensation"};
  if (!s.has("follow")) {
    for (const char* key : only_with)
      if (s.has(key)) s.optional(key).fail("'" + std::string(key) + "' only with 'follow: FILE'", "no 'follow'");
    return;
  }
  const Field f = s.optional("follow");
  const char* not_with[] = {"duration", "tolerance", "rest_speed", "virtual_points", "rules", "end_point", "solver"};
  for (const char* key : not_with)
    if (s.has(key))
      s.optional(key).fail(
          "no '" + std::string(key) + "' with 'follow' (the trajectory and settle_time set the run's length; " +
              "eq. 17 acts on the trajectory's joint values, not on rules toward the goal)",
          "'" + std::string(key) + "'");
  if (section.avoid_obstacles.value_or(false))
    section.avoid_obstacles_place.fail("false with 'follow' (the trajectory's motion is checked, not changed)", "true");
  if (!f.is_scalar() || f.node.Scalar().empty())
    f.fail("the path of a trajectory file (.csv or .json, as varm plan --trajectory writes)", f.describe());
  section.follow_written = f.as_string();
  section.follow_path = resolve_path(source_dir, section.follow_written);
  section.follow_place = f.place();
  section.follow = std::make_shared<const TimedTrajectory>(
      read_trajectory_file(section.follow_path, m, f.place().name));
  FollowOptions& o = section.follow_options;
  if (s.has("settle_time")) o.settle_time = s.optional("settle_time").as_non_negative();
  if (s.has("tracking_tolerance")) o.tracking_tolerance = s.optional("tracking_tolerance").as_positive();
  if (s.has("feed_forward")) o.feed_forward = s.optional("feed_forward").as_bool();
  if (s.has("gravity_compensation")) {
    const Field g = s.optional("gravity_compensation");
    const std::string v = g.is_scalar() ? g.node.Scalar() : "";
    if (v != "measured" && v != "reference") g.fail("measured or reference", g.describe());
    o.gravity_at_measured = v == "measured";
  }
}

}  // namespace

SimulationSection read_simulation_section(const Field& s, const VirtualArms& arms, int dim,
                                          const std::string& source_dir) {
  const int m = arms.dof(), n = arms.num_points();
  SimulationSection section;
  section.present = s.node.IsDefined() && !s.node.IsNull();
  const bool present = section.present;
  // SimulationOptions' fields (read below) and the controller's keys.
  const std::vector<std::string> other_keys = {"gravity",         "gains",       "end_point",
                                               "virtual_points",  "rules",       "solver",
                                               "avoid_obstacles", "follow",      "settle_time",
                                               "tracking_tolerance", "feed_forward",
                                               "gravity_compensation"};
  if (present) {
    std::vector<std::string> keys = field_names<SimulationOptions>();
    keys.insert(keys.end(), other_keys.begin(), other_keys.end());
    s.allow_only(keys);
  }
  SimulationOptions& o = section.options;
  if (present) {
    read_fields(s, o, other_keys);
    if (s.has("gravity")) {
      const Field g = s.optional("gravity");
      if (g.is_sequence()) {
        o.gravity = g.as_vector(3);
      } else if (g.is_scalar()) {
        // Planar arms: -y of the plane; spatial arms: -z of the base frame.
        o.gravity = !g.as_bool() ? Eigen::Vector3d::Zero()
                    : dim == 3   ? Eigen::Vector3d(0, 0, -9.81)
                                 : Eigen::Vector3d(0, -9.81, 0);
      } else {
        g.fail("true, false or a vector [gx, gy, gz]", g.describe());
      }
    }
    check_as_written(s, "simulation", [&] { validate(o); });
  }
  PdGains& gains = section.gains;
  gains = {Eigen::VectorXd::Constant(m, kDefaultK), Eigen::VectorXd::Constant(m, kDefaultB)};
  if (present && s.has("gains")) {
    const Field g = s.optional("gains");
    g.allow_only({"k", "b"});
    if (g.has("k")) gains.k = read_gain(g.optional("k"), m);
    if (g.has("b")) gains.b = read_gain(g.optional("b"), m);
    section.k_written = g.has("k");
    section.b_written = g.has("b");
  }
  std::vector<PointRule>& rules = section.rules;
  rules.assign(static_cast<size_t>(n), PointRule::hold());
  for (PointRule& r : rules) r.step = kDefaultStep;
  rules.back() = PointRule::toward_goal(kDefaultStep);
  if (present) {
    if (s.has("virtual_points") && s.has("rules"))
      s.optional("rules").fail("either 'virtual_points' (one rule for all) or 'rules' (one per virtual point)",
                               "both");
    if (s.has("virtual_points")) {
      const PointRule r = read_rule(s.optional("virtual_points"), m, rules.front(), dim);
      for (int i = 0; i + 1 < n; ++i) rules[static_cast<size_t>(i)] = r;
    }
    if (s.has("rules")) {
      const Field list = s.optional("rules");
      if (!list.is_sequence() || static_cast<int>(list.node.size()) != n - 1)
        list.fail(std::to_string(n - 1) + " rules (one per virtual point, in the order of 'points')",
                  list.describe());
      for (int i = 0; i + 1 < n; ++i)
        rules[static_cast<size_t>(i)] =
            read_rule(list.at(static_cast<size_t>(i)), m, rules[static_cast<size_t>(i)], dim);
    }
    if (s.has("end_point")) rules.back() = read_rule(s.optional("end_point"), m, rules.back(), dim);
    for (const char* key : {"virtual_points", "rules", "end_point"})
      if (s.has(key)) section.rule_keys.emplace_back(key, s.optional(key).place());
  }
  if (present && s.has("solver")) section.solver = read_solver_options(s.optional("solver"));
  if (present && s.has("avoid_obstacles")) {
    const Field a = s.optional("avoid_obstacles");
    section.avoid_obstacles = a.as_bool();
    section.avoid_obstacles_place = a.place();
  }
  if (present) read_follow(s, arms.dof(), source_dir, section);
  return section;
}

Simulation read_simulation(const Scenario& scenario) {
  const VirtualArms& arms = scenario.arms;
  const int m = arms.dof();
  const SimulationSection& s = scenario.simulation;
  // The dynamics needs mass on every link (a massless link can make M singular).
  const std::shared_ptr<const UrdfArm>& urdf = scenario.arm_info.urdf;
  for (int k = 0; k < m; ++k)
    if (!(arms.chain().link(k).mass > 0))
      throw InputError(urdf ? "arm.urdf" : "arm.planar.links[" + std::to_string(k + 1) + "].mass",
                       urdf ? "a positive mass on link " + std::to_string(k + 1) + " ('" +
                                  urdf->link_names[static_cast<size_t>(k)].front() +
                                  "' and its fixed children: the simulation needs the dynamics)"
                            : "a positive mass (the simulation needs the dynamics, Table 1)",
                       format_number(arms.chain().link(k).mass));
  const int dim = scenario.spatial() ? 3 : 2;
  // Obstacles: avoided by Steps 1-3 (eq. 18-21) with the planner's constants,
  // or (avoid_obstacles: false) only checked; the start must be clear of them.
  std::optional<SimulationObstacles> scene;
  if (dim == 3) {
    check_spatial_goal(scenario);  // 3D obstacles are checked along the motion by the command, not avoided
    if (s.avoid_obstacles.value_or(false))
      s.avoid_obstacles_place.fail("false on a spatial arm (its 3D obstacles are checked along the motion, not avoided)",
                                   "true");
  }
  if (dim == 2 && !scenario.obstacles.empty()) {
    scene.emplace();
    scene->planner = scenario.planner.local;
    scene->avoid = s.follow ? false : s.avoid_obstacles.value_or(scene->avoid);
    if (scene->avoid && !s.rule_keys.empty())
      s.rule_keys.front().second.fail(
          "no rules among obstacles: Steps 1-3 (eq. 18-21) set every point's displacement "
          "and weight (avoid_obstacles: false drives the arm by the rules instead)",
          "'" + s.rule_keys.front().first + "'");
    check_start_and_goal(scenario, scenario.obstacles, {scene->planner.link_radius, scene->planner.self_collision});
    scene->obstacles = scenario.obstacles;
  }
  try {
    return Simulation(PdController(arms, s.rules, scenario.goal_point, s.gains, s.solver), s.options,
                      std::move(scene));
  } catch (const InputError& e) {
    const std::string what = e.what();
    throw InputError(what.rfind("simulation.", 0) == 0 || what.rfind("planner.", 0) == 0 ? what
                                                                                          : "simulation." + what);
  }
}

TrajectoryFollowing read_following(const Scenario& scenario) {
  const SimulationSection& s = scenario.simulation;
  if (!s.follow) throw InputError("simulation.follow", "a trajectory file", "none");
  FollowOptions options = s.follow_options;
  if (const std::shared_ptr<const UrdfArm>& urdf = scenario.arm_info.urdf)
    options.effort = Eigen::Map<const Eigen::VectorXd>(urdf->effort_limits.data(),
                                                        static_cast<Eigen::Index>(urdf->effort_limits.size()));
  Simulation simulation = read_simulation(scenario);
  try {
    return TrajectoryFollowing(std::move(simulation), *s.follow, options);
  } catch (const InputError& e) {
    // "follow.settle_time: ..." -> "simulation.settle_time: ..."; the others are the file's.
    const std::string what = e.what();
    const std::string key = what.substr(0, what.find(':'));
    if (key == "follow.settle_time" || key == "follow.tracking_tolerance")
      throw InputError::about("simulation." + key.substr(7), "simulation." + what.substr(7));
    throw InputError::about("simulation.follow", s.follow_place.name + ": " + what.substr(what.find(": ") + 2) +
                                                     " ('" + s.follow_written + "')");
  }
}

}  // namespace varm::io
