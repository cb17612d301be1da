#include "varm/io/run/solve_request.hpp"

#include <nlohmann/json.hpp>

#include "varm/io/read/model_io.hpp"
#include "varm/io/read/solver_io.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/kinematics/priority_solver.hpp"

namespace varm::io {

SolveRequest read_solve_request(const Field& root, const std::string& source) {
  root.allow_only({"angles", "arm", "points", "task", "q", "dx", "weights", "u", "solver", "force", "levels",
                   "u_level", "dt"});
  const double angle_scale = read_angle_unit(root);
  VirtualArms arms = read_virtual_arms(root, angle_scale, source);
  const int m = arms.dof();
  const int rows = arms.rows();
  const std::string rows_text = std::to_string(rows) + " numbers (l n = " +
                                std::to_string(arms.task_dim()) + " x " +
                                std::to_string(arms.num_points()) + ", the actual end-point last)";
  SolveRequest r{std::move(arms), {}, {}, {}, {}, {}, {}, {}, 0, std::numeric_limits<double>::infinity()};
  auto vec = [&](const Field& f, int size, const std::string& what) {
    if (!f.is_sequence() || static_cast<int>(f.node.size()) != size)
      f.fail(what, f.describe());
    return f.as_vector(size);
  };
  r.q = vec(root.required("q", "joint angles, " + std::to_string(m) + " numbers"), m,
            std::to_string(m) + " joint values (one per joint)") *
        angle_scale;
  r.dx = vec(root.required("dx", "the desired displacement dX_v*, " + rows_text), rows, rows_text);
  // Rows of the rotation axes are angles too (l rows per point, eq. 3).
  const int l = r.arms.task_dim();
  for (int i = 0; i < rows; ++i)
    if (static_cast<int>(r.arms.task().axis(i % l)) >= static_cast<int>(TaskAxis::RX)) r.dx[i] *= angle_scale;
  r.weights = Eigen::VectorXd::Ones(rows);
  if (root.has("weights")) {
    const Field w = root.optional("weights");
    r.weights = vec(w, rows, rows_text);
    for (int i = 0; i < rows; ++i)
      if (!(r.weights[i] > 0))
        w.at(static_cast<size_t>(i)).fail("a positive weight (W is nonsingular, eq. 10)",
                                           format_number(r.weights[i]));
  }
  r.u = Eigen::VectorXd::Zero(m);
  if (root.has("u"))
    r.u = vec(root.optional("u"), m, std::to_string(m) + " numbers (one per joint)") * angle_scale;
  if (root.has("solver")) r.solver = read_solver_options(root.optional("solver"));
  // Forces (N) on the position rows and moments (N m) on the rotation rows: not angles.
  if (root.has("force")) r.force = vec(root.optional("force"), rows, rows_text);
  const int n = r.arms.num_points();
  r.levels.assign(static_cast<size_t>(n), 1);
  if (root.has("levels")) {
    const Field f = root.optional("levels");
    const std::string what = std::to_string(n) + " priority levels >= 1 (one per point, the actual end-point last)";
    if (!f.is_sequence() || static_cast<int>(f.node.size()) != n) f.fail(what, f.describe());
    for (int i = 0; i < n; ++i) {
      const Field e = f.at(static_cast<size_t>(i));
      const int v = e.as_int();
      if (v < 1) e.fail("an integer level >= 1 (1 is the highest priority)", std::to_string(v));
      r.levels[static_cast<size_t>(i)] = v;
    }
  }
  if (root.has("u_level")) {
    const Field f = root.optional("u_level");
    const int v = f.as_int();
    if (v < 1) f.fail("an integer level >= 1", std::to_string(v));
    r.u_level = v;
  }
  if (root.has("dt")) r.dt = root.optional("dt").as_positive();
  return r;
}

std::string run_solve(const SolveRequest& request) { return solve_json(request).dump() + "\n"; }

nlohmann::json solve_json(const SolveRequest& request) {
  const VirtualArms& arms = request.arms;
  KinematicsData data(arms);
  compute_kinematics(arms, request.q, data);
  const int l = arms.task_dim();
  std::vector<int> row_levels(static_cast<size_t>(arms.rows()), 1);
  for (int r = 0; r < arms.rows(); ++r)
    if (!request.levels.empty()) row_levels[static_cast<size_t>(r)] = request.levels[static_cast<size_t>(r / l)];
  PrioritySolver solver(arms.dof(), row_levels, request.solver, request.u_level);
  StepBounds bounds;
  step_bounds(arms.chain(), request.q, request.dt, bounds);
  Eigen::VectorXd dq(arms.dof()), dx(arms.rows());
  const PriorityResult res = solver.solve(data.jacobian, request.weights, request.dx, request.u, &bounds, dq, dx);
  if (!dq.allFinite() || !dx.allFinite())
    throw std::runtime_error("the step is not finite (a numerical failure in the solver)");

  using nlohmann::json;
  auto to_array = [](const Eigen::VectorXd& v) {
    json a = json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v[i]);
    return a;
  };
  json out;
  out["dq"] = to_array(dq);
  out["dx"] = to_array(dx);
  out["rank"] = res.rank;
  out["rows"] = arms.rows();
  out["cols"] = arms.dof();
  out["case"] = to_string(res.ik_case);
  out["clamped"] = res.clamped;
  out["step_scale"] = res.step_scale;
  out["limits"] = to_string(request.solver.limits);
  json levels = json::array();
  for (const LevelResult& lv : solver.levels()) {
    json e;
    e["level"] = lv.level;
    e["task"] = lv.null_space_vector ? "u" : "points";
    e["rows"] = lv.rows;
    e["rank"] = lv.rank;
    e["case"] = to_string(lv.ik_case);
    e["scale"] = lv.scale;
    levels.push_back(e);
  }
  out["levels"] = levels;
  json sat = json::array();
  for (Eigen::Index k = 0; k < solver.saturated().size(); ++k)
    sat.push_back(solver.saturated()[k] > 0 ? "upper" : solver.saturated()[k] < 0 ? "lower" : "free");
  out["joints"] = sat;
  out["task_scale"] = res.scale;
  json points = json::array();
  Eigen::VectorXd c(arms.task_dim());
  for (int i = 0; i < arms.num_points(); ++i) {
    point_task_coordinates(arms, data, i, c);
    points.push_back(to_array(c));
  }
  out["points"] = points;
  json jac = json::array();
  for (Eigen::Index r = 0; r < data.jacobian.rows(); ++r)
    jac.push_back(to_array(data.jacobian.row(r).transpose()));
  out["jacobian"] = jac;
  // Eq. (4): the joint torques that balance forces F on the points, tau = J^T F.
  if (request.force.size() > 0) {
    Eigen::VectorXd tau(arms.dof());
    joint_forces(data, request.force, tau);
    out["tau"] = to_array(tau);
  }
  return out;
}

}  // namespace varm::io
