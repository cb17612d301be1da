#include "varm/io/solve_request.hpp"

#include <nlohmann/json.hpp>

#include "varm/io/model_io.hpp"
#include "varm/io/solver_io.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::io {

SolveRequest read_solve_request(const Field& root, const std::string& source) {
  root.allow_only({"angles", "arm", "points", "task", "q", "dx", "weights", "u", "solver", "force"});
  const double angle_scale = read_angle_unit(root);
  VirtualArms arms = read_virtual_arms(root, angle_scale, source);
  const int m = arms.dof();
  const int rows = arms.rows();
  const std::string rows_text = std::to_string(rows) + " numbers (l n = " +
                                std::to_string(arms.task_dim()) + " x " +
                                std::to_string(arms.num_points()) + ", the actual end-point last)";
  SolveRequest r{std::move(arms), {}, {}, {}, {}, {}, {}};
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
  return r;
}

std::string run_solve(const SolveRequest& request) { return solve_json(request).dump() + "\n"; }

nlohmann::json solve_json(const SolveRequest& request) {
  const VirtualArms& arms = request.arms;
  KinematicsData data(arms);
  compute_kinematics(arms, request.q, data);
  VirtualArmSolver solver(arms.rows(), arms.dof(), request.solver);
  Eigen::VectorXd dq(arms.dof()), dx(arms.rows());
  const IkResult res = solver.solve(data.jacobian, request.weights, request.dx, request.u, dq, dx);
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
