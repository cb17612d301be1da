#include "varm/io/run/react_run.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "varm/dynamics/dynamics.hpp"
#include "varm/dynamics/inertia_gains.hpp"
#include "varm/error.hpp"
#include "varm/io/read/options_io.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/io/write/collision_model.hpp"
#include "varm/io/write/simulation_output.hpp"
#include "varm/io/write/viewer3d.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/planning/planar.hpp"

namespace varm::io {
namespace {

// The controller's planner options: the scenario's `planner:` over
// hybrid_local_defaults(), with reactive_planner_defaults()' mean avoidance
// unless the block gives mean_avoidance.
PlannerOptions react_planner_options(const Scenario& s) {
  PlannerOptions o = s.planner.hybrid;
  if (!s.planner.sets("mean_avoidance")) o.mean_avoidance = reactive_planner_defaults().mean_avoidance;
  return o;
}


// The q-th quantile (0..1) of `v` (sorted in place), nearest rank.
double quantile(std::vector<double>& v, double q) {
  if (v.empty()) return 0.0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(std::ceil(q * static_cast<double>(v.size()))) -
                                              (q > 0 ? 1 : 0));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

// Each joint's velocity limit: the scenario's (limits:, the URDF's <limit
// velocity>), else the chain's; a joint with none gets kDefaultSpeed and a warning.
constexpr double kDefaultSpeed = 1.0;  // rad/s or m/s

Eigen::VectorXd velocity_limits(const Scenario& s, std::vector<std::string>& warnings) {
  const int m = s.arms.dof();
  Eigen::VectorXd v(m);
  std::string missing;
  for (int k = 0; k < m; ++k) {
    double x = k < static_cast<int>(s.limits.velocity.size()) ? s.limits.velocity[static_cast<size_t>(k)].value
                                                                : std::numeric_limits<double>::quiet_NaN();
    const auto& lim = s.arms.chain().link(k).limits;
    if (!(x > 0 && std::isfinite(x)) && lim && std::isfinite(lim->velocity)) x = lim->velocity;
    if (!(x > 0 && std::isfinite(x))) {
      x = kDefaultSpeed;
      missing += (missing.empty() ? "" : ", ") + std::to_string(k + 1);
    }
    v[k] = x;
  }
  if (!missing.empty())
    warnings.push_back("joints " + missing + " have no velocity limit (limits.velocity or the URDF's <limit " +
                       "velocity>): the controller holds them to " + format_quantity(kDefaultSpeed, "rad/s"));
  return v;
}

// Whether some obstacle still moves at or after time t.
bool moves_after(const ObstacleMotions& motions, double t) {
  for (int i = 0; i < motions.size(); ++i) {
    const ObstacleMotion& m = motions[i];
    if (m.kind == MotionKind::Velocity && m.velocity.squaredNorm() > 0) return true;
    if (m.kind == MotionKind::Path && !m.times.empty() && t < m.times.back()) return true;
  }
  return false;
}

// Microseconds with one decimal.
std::string us(double x) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(1);
  o << x << " us";
  return o.str();
}

}  // namespace

ReactRun run_react(const Scenario& scenario, const ReactRunOptions& options) {
  ReactRun run;
  ReactiveOptions ro = scenario.controller;
  if (options.damper) ro.damper = *options.damper;
  validate(ro);
  run.controller = ro;
  // The dynamics, the gains, the integrator and its checks of `simulate`;
  // the obstacles are not the simulation's: they move, and the executed
  // motion is checked against them afterwards (check_moving_motion).
  const Simulation base = read_simulation(scenario);
  SimulationOptions so = base.options();
  const double period = 1.0 / ro.rate;
  const double per = std::round(period / so.step);
  if (!(per >= 1) || std::abs(per * so.step - period) > 1e-9 * period)
    throw InputError("controller.rate", "a rate whose period is a whole number of simulation.step (" +
                                            format_quantity(so.step, "s") + ")",
                     format_number(ro.rate) + " Hz");
  so.control_period = period;
  const VirtualArms& arms = scenario.arms;
  const Chain& chain = arms.chain();
  // The gains: as written, else from the arm's own inertia at the start for
  // this control period (dynamics/inertia_gains.hpp, docs/REACTIVE.md "Gains").
  const PdController& pd = base.controller();
  PdGains gains = pd.gains();
  const SimulationSection& section = scenario.simulation;
  if (!section.k_written || !section.b_written) {
    const InertiaGains derived = inertia_gains(chain, scenario.start, period);
    if (!section.k_written) gains.k = derived.gains.k;
    if (!section.b_written) gains.b = derived.gains.b;
    run.gains_rule = section.k_written || section.b_written ? "partly inertia" : "inertia";
    run.bandwidth = derived.bandwidth;
  }
  run.gains = gains;  // at the start
  const bool rederive = !section.k_written || !section.b_written;
  run.simulation.emplace(PdController(arms, pd.rules(), pd.goal_point(), gains, pd.solver_options()), so);
  const Simulation& sim = *run.simulation;
  run.damping_margin = stability_margins(sim, scenario.start).damping;
  const int m = chain.dof(), n = arms.num_points();
  const PlannerOptions po = react_planner_options(scenario);
  std::optional<World> world;
  if (scenario.spatial()) {
    run.scene = read_spatial_scene(scenario);
    run.warnings = run.scene->warnings;
    check_spatial_start(scenario, *run.scene);
    world.emplace(run.scene->model, run.scene->shapes);
  } else {
    check_start_and_goal(scenario, scenario.obstacles, {po.link_radius, po.self_collision});
    world.emplace(scenario.obstacles, CollisionOptions{po.link_radius, po.self_collision});
  }
  const ObstacleMotions& motions = scenario.motions;
  const Eigen::VectorXd vmax = velocity_limits(scenario, run.warnings);
  ReactiveController controller(arms, *world, scenario.plan_goal, vmax, ro, po);

  SimulationData data(sim);
  reset_checked(sim, data, scenario.start);
  SimulationResult& result = run.result;
  result.warnings = stability_warnings(sim, scenario.start);
  const int capacity = sim.max_periods() + 2;
  const int d = sim.controller().point_dim();
  Trajectory& tr = result.trajectory;
  tr.resize(m, d * n, capacity);
  std::vector<double> step_times;
  step_times.reserve(static_cast<size_t>(capacity));

  // The reference q_r: the commands integrated (q_r += dq each period),
  // tracked by eq. (17) with the feed-forward of the inverse dynamics and
  // gravity compensated at the measured q (trajectory_following.hpp, 17').
  DynamicsData inverse(chain);
  Eigen::VectorXd q_r = scenario.start, qd_r = Eigen::VectorXd::Zero(m), qdd_r(m), q_mid(m), tau_ff(m), g(m);
  Eigen::VectorXd qd_prev = Eigen::VectorXd::Zero(m);
  const bool gravity = so.gravity.squaredNorm() > 0;
  InertiaGainData gain_data(m);
  InertiaGains period_gains;
  period_gains.gains = gains;  // sized m: the period's re-derivation allocates nothing
  KinematicsData& kin = data.control.kinematics;
  const double tol = so.tolerance;

  auto sample = [&](bool with_torque) {
    const int s = tr.samples++;
    compute_positions(arms, data.q, kin);
    tr.t[s] = data.t;
    tr.q.col(s) = data.q;
    tr.qd.col(s) = data.qd;
    if (with_torque)
      tr.tau.col(s) = data.tau;
    else
      tr.tau.col(s).setZero();
    for (int i = 0; i < n; ++i) tr.points.block(d * i, s, d, 1) = kin.points.col(i).head(d);
    const double error = end_point_error(sim.controller(), data.control);
    if (s == 0) result.start_error = error;
    result.end_error = error;
    if (error <= tol && result.time_to_goal < 0) result.time_to_goal = data.t;
    result.peak_speed = std::max(result.peak_speed, data.qd.cwiseAbs().maxCoeff());
    if (with_torque) result.peak_torque = std::max(result.peak_torque, data.tau.cwiseAbs().maxCoeff());
    result.time = data.t;
  };

  bool ended = false;
  result.status = SimulationStatus::TimeLimit;
  for (int p = 0;; ++p) {
    controller.place_obstacles(motions, data.t);
    const ControlCommand& cmd = controller.step(data.q, data.qd, data.t);
    step_times.push_back(cmd.step_time_us);
    run.damped_periods += cmd.damped;
    run.blocked_periods += cmd.status == ControlStatus::Blocked;
    run.peak_closing_speed = std::max(run.peak_closing_speed, cmd.closing_speed);
    if (!cmd.damper_met) ++run.damper_unmet_periods;
    // Eq. (17'): tau = tau_ff + K (q_r - q) - B (qd - qd_r), the reference's
    // velocity the command, its acceleration the change of command over the period.
    qd_r = cmd.qd;
    qdd_r = (cmd.qd - qd_prev) / period;
    q_mid = q_r + 0.5 * cmd.dq;
    inverse_dynamics(chain, inverse, q_mid, qd_r, qdd_r, Eigen::Vector3d::Zero(), tau_ff);
    if (gravity) {
      q_mid = data.q + (0.5 * period) * data.qd;
      gravity_torques(chain, inverse, q_mid, so.gravity, g);
      tau_ff += g;
    }
    // The derived gains follow the arm's inertia: re-derived at the measured
    // q every period (derived once at the start, the margin reached 2, the
    // held law's limit, where the Panda's joints 1 and 3 line up), from the
    // M(q) the integrator's energy check computed there, in buffers made once.
    if (rederive) {
      inertia_gains(data.dynamics.mass_matrix, period, gain_data, period_gains);
      if (!section.k_written) gains.k = period_gains.gains.k;
      if (!section.b_written) gains.b = period_gains.gains.b;
    }
    data.tau = tau_ff + gains.k.cwiseProduct(q_r - data.q) - gains.b.cwiseProduct(data.qd - qd_r);
    const bool finite = data.tau.allFinite() && cmd.status != ControlStatus::Numerical;
    sample(finite);
    if (!finite) {
      result.status = SimulationStatus::NumericalFailure;
      ended = true;
      break;
    }
    // The goal met with the arm at rest (as simulate's GoalReached): the run
    // ends there once nothing moves any more, else at `duration`.
    const bool at_goal =
        cmd.status == ControlStatus::AtGoal && !cmd.damped && data.qd.cwiseAbs().maxCoeff() <= so.rest_speed;
    if (at_goal && !moves_after(motions, data.t)) {
      result.status = SimulationStatus::GoalReached;
      break;
    }
    if (p >= sim.max_periods()) {
      if (at_goal) result.status = SimulationStatus::GoalReached;
      break;
    }
    const PeriodOutcome outcome = integrate_period(sim, data);
    if (outcome != PeriodOutcome::Ok) {
      ended = true;
      result.status = outcome == PeriodOutcome::NumericalFailure ? SimulationStatus::NumericalFailure
                      : outcome == PeriodOutcome::Collision      ? SimulationStatus::Collision
                                                                 : SimulationStatus::Inaccurate;
      if (outcome != PeriodOutcome::NumericalFailure) sample(false);
      break;
    }
    q_r += cmd.dq;
    qd_prev = cmd.qd;
    ++result.periods;
  }
  (void)ended;
  result.energy_error = data.checks.energy_error;
  result.max_joint_motion = data.checks.joint_motion;
  result.final_q = tr.q.col(tr.samples - 1);
  tr.t.conservativeResize(tr.samples);
  tr.q.conservativeResize(m, tr.samples);
  tr.qd.conservativeResize(m, tr.samples);
  tr.tau.conservativeResize(m, tr.samples);
  tr.points.conservativeResize(d * n, tr.samples);

  // The executed motion against the moving shapes, exactly (linear in joint
  // space between the samples, the obstacles on their motions).
  PathCheckOptions check;
  check.resolution = po.check_resolution;
  run.check = check_moving_motion(arms, *world, motions, tr.t, tr.q, check);
  result.min_clearance = run.check.min_clearance;
  // The goal met at the end, by the goal's own measure.
  const GoalMatch match = match_goal(arms, scenario.plan_goal, result.final_q, tol);
  if (result.status == SimulationStatus::GoalReached && !match.met()) result.status = SimulationStatus::TimeLimit;
  if (!run.check.collision_free) result.status = SimulationStatus::Collision;
  result.reached = result.status == SimulationStatus::GoalReached;
  run.warnings.insert(run.warnings.end(), result.warnings.begin(), result.warnings.end());

  std::vector<double> times = step_times;
  run.step_time_median_us = quantile(times, 0.5);
  run.step_time_p99_us = quantile(times, 0.99);
  run.step_time_max_us = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  const ArmClearance& c = run.check.nearest;
  std::string between;
  if (c.link >= 0)
    between = c.obstacle >= 0 ? " (link " + std::to_string(c.link + 1) + " to obstacles[" +
                                    std::to_string(c.obstacle + 1) + "] at t = " + format_quantity(run.check.time, "s") +
                                    ")"
                              : " (links " + std::to_string(c.link + 1) + " and " + std::to_string(c.other_link + 1) +
                                    " at t = " + format_quantity(run.check.time, "s") + ")";
  run.summary = to_string(result.status) + " at t = " + format_quantity(result.time, "s") + ", end-point error " +
                format_length(result.end_error) +
                (std::isfinite(result.min_clearance) ? ", min clearance " + format_length(result.min_clearance)
                                                     : std::string()) +
                between + ", step " + us(run.step_time_median_us) + " median, " + us(run.step_time_p99_us) + " p99";
  return run;
}

ScenarioController::ScenarioController(Scenario scenario, const ReactRunOptions& options)
    : scenario_(std::move(scenario)) {
  ReactiveOptions ro = scenario_.controller;
  if (options.damper) ro.damper = *options.damper;
  validate(ro);
  const PlannerOptions po = react_planner_options(scenario_);
  if (scenario_.spatial()) {
    scene_ = read_spatial_scene(scenario_);
    warnings_ = scene_->warnings;
    check_spatial_start(scenario_, *scene_);
    world_.emplace(scene_->model, scene_->shapes);
  } else {
    check_start_and_goal(scenario_, scenario_.obstacles, {po.link_radius, po.self_collision});
    world_.emplace(scenario_.obstacles, CollisionOptions{po.link_radius, po.self_collision});
  }
  velocity_limits_ = io::velocity_limits(scenario_, warnings_);
  controller_.emplace(scenario_.arms, *world_, scenario_.plan_goal, velocity_limits_, ro, po);
}

std::string react_run_json(const Scenario& scenario, const ReactRun& run) {
  using nlohmann::json;
  json j = json::parse(simulation_json(scenario, *run.simulation, run.result));
  j.erase("avoid_obstacles");
  j.erase("rules");
  auto num = [](double x) { return std::isfinite(x) ? json(x) : json(); };
  j["min_clearance"] = num(run.check.min_clearance);
  const ArmClearance& c = run.check.nearest;
  json between;
  if (c.link >= 0) {
    between = {{"link", c.link + 1}};
    if (c.obstacle >= 0) between["obstacle"] = c.obstacle + 1;
    if (c.other_link >= 0) between["other_link"] = c.other_link + 1;
  }
  j["min_clearance_between"] = between;
  j["min_clearance_time"] = num(run.check.time);
  j["contact"] = run.contact();
  j["moving_check"] = {{"collision_free", run.check.collision_free},
                       {"timed_out", run.check.timed_out},
                       {"checks", run.check.checks}};
  j["step_time_us"] = {{"median", num(run.step_time_median_us)},
                       {"p99", num(run.step_time_p99_us)},
                       {"max", num(run.step_time_max_us)}};
  j["damped_periods"] = run.damped_periods;
  j["blocked_periods"] = run.blocked_periods;
  j["damper_unmet_periods"] = run.damper_unmet_periods;
  j["peak_closing_speed"] = num(run.peak_closing_speed);
  j["controller"] = fields_json(run.controller);
  j["gains"] = {{"k", std::vector<double>(run.gains.k.data(), run.gains.k.data() + run.gains.k.size())},
                {"b", std::vector<double>(run.gains.b.data(), run.gains.b.data() + run.gains.b.size())},
                {"rule", run.gains_rule},
                {"bandwidth", run.bandwidth > 0 ? json(run.bandwidth) : json()},
                {"damping_margin", num(run.damping_margin)}};
  if (run.scene) {
    j["collision_geometry"] = run.scene->geometry;
    j["collision_model"] = collision_model_json(*run.scene, scenario.arm_info);
  }
  json w = json::array();
  for (const std::string& s : run.warnings) w.push_back(s);
  j["warnings"] = w;
  return j.dump(2) + "\n";
}

std::string react_run_csv(const ReactRun& run) { return simulation_csv(*run.simulation, run.result, nullptr); }

std::string react_run_html(const Scenario& scenario, const ReactRun& run) {
  if (!run.scene)
    throw InputError("--html", "a spatial arm (the 3D viewer)", "a planar arm");
  Viewer3dInput view;
  view.title = "varm react: " + scenario.name;
  view.arms = &scenario.arms;
  view.model = &run.scene->model;
  view.shapes = &run.scene->shapes;
  view.motions = &scenario.motions;  // the obstacles moving with the frames
  const Trajectory& tr = run.result.trajectory;
  for (int k = 0; k < tr.samples; ++k) {
    view.path.push_back(tr.q.col(k));
    view.times.push_back(tr.t[k]);
  }
  view.goal = scenario.goal_point;
  view.status = to_string(run.result.status) + ", end-point error " + format_length(run.result.end_error) +
                (std::isfinite(run.result.min_clearance)
                     ? ", min clearance " + format_length(run.result.min_clearance)
                     : std::string());
  return viewer3d_html(view);
}

}  // namespace varm::io
