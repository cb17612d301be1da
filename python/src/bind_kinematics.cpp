// Kinematics and the concatenated Jacobian (eq. 1-4), and the solver (eq. 5-16).

#include <cmath>

#include "bindings.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm::python {

namespace {

struct PyKinematics {
  explicit PyKinematics(std::shared_ptr<VirtualArms> a) : arms(std::move(a)), data(*arms) {}
  std::shared_ptr<VirtualArms> arms;
  KinematicsData data;
  bool computed = false;  // J holds a compute() (joint_forces needs one)
};

struct SolveResult {
  IkResult ik;
  Eigen::VectorXd dq, dx;
};

void check_weights(const Eigen::Map<const Eigen::VectorXd>& w) {
  for (Eigen::Index i = 0; i < w.size(); ++i)
    if (!(w[i] > 0.0) || !std::isfinite(w[i]))
      throw py::value_error("weights[" + std::to_string(i) + "]: expected a finite number > 0");
}

}  // namespace

void bind_kinematics(py::module_& m) {
  py::class_<PyKinematics>(m, "Kinematics",
                           "Workspace of the kinematics of one VirtualArms: compute() fills the views in place")
      .def(py::init<std::shared_ptr<VirtualArms>>(), py::arg("arms"))
      .def(
          "compute",
          [](PyKinematics& k, const InArray& q) {
            compute_kinematics(*k.arms, vector_in(q, k.arms->dof(), "q"), k.data);
            k.computed = true;
          },
          py::arg("q"), "All points and the concatenated Jacobian J (eq. 1-3) in one pass")
      .def(
          "compute_positions",
          [](PyKinematics& k, const InArray& q) {
            compute_positions(*k.arms, vector_in(q, k.arms->dof(), "q"), k.data);
            k.computed = false;
          },
          py::arg("q"), "Points, joints and frames only (no J)")
      .def_property_readonly("points", [](const PyKinematics& k) -> const Eigen::Matrix3Xd& { return k.data.points; })
      .def_property_readonly("jacobian",
                             [](const PyKinematics& k) -> const Eigen::MatrixXd& { return k.data.jacobian; })
      .def_property_readonly("joint_positions",
                             [](const PyKinematics& k) -> const Eigen::Matrix3Xd& { return k.data.joint_positions; })
      .def(
          "joint_forces",
          [](const PyKinematics& k, const InArray& forces) {
            if (!k.computed) throw py::value_error("joint_forces: call compute(q) first");
            Eigen::VectorXd tau(k.arms->dof());
            joint_forces(k.data, vector_in(forces, k.arms->rows(), "forces"), tau);
            return tau;
          },
          py::arg("forces"), "Eq. (4): tau = J^T F at the last compute()");

  m.def(
      "kinematics",
      [](const std::shared_ptr<VirtualArms>& arms, const InArray& q) {
        KinematicsData data(*arms);
        compute_kinematics(*arms, vector_in(q, arms->dof(), "q"), data);
        return py::make_tuple(Eigen::Matrix3Xd(data.points), Eigen::MatrixXd(data.jacobian));
      },
      py::arg("arms"), py::arg("q"), "(points 3 x n, J (l n) x m) at q, as copies");

  py::enum_<IkCase>(m, "IkCase")
      .value("Redundant", IkCase::Redundant)
      .value("OverConstrained", IkCase::OverConstrained)
      .value("Exact", IkCase::Exact)
      .value("Singular", IkCase::Singular);
  py::enum_<RankDecomposition>(m, "RankDecomposition")
      .value("ColumnPivotingQR", RankDecomposition::ColumnPivotingQR)
      .value("FullPivotingLU", RankDecomposition::FullPivotingLU)
      .value("Svd", RankDecomposition::Svd);

  py::class_<SolverOptions>(m, "SolverOptions")
      .def(py::init([](RankDecomposition d, double rank_tolerance, double absolute_tolerance, double max_step_norm) {
             return SolverOptions{d, rank_tolerance, absolute_tolerance, max_step_norm};
           }),
           py::arg("decomposition") = RankDecomposition::ColumnPivotingQR, py::arg("rank_tolerance") = 1e-9,
           py::arg("absolute_tolerance") = 1e-9,
           py::arg("max_step_norm") = std::numeric_limits<double>::infinity())
      .def_readwrite("decomposition", &SolverOptions::decomposition)
      .def_readwrite("rank_tolerance", &SolverOptions::rank_tolerance)
      .def_readwrite("absolute_tolerance", &SolverOptions::absolute_tolerance)
      .def_readwrite("max_step_norm", &SolverOptions::max_step_norm);

  py::class_<IkResult>(m, "IkResult")
      .def_readonly("ik_case", &IkResult::ik_case)
      .def_readonly("rank", &IkResult::rank)
      .def_readonly("clamped", &IkResult::clamped)
      .def_readonly("step_scale", &IkResult::step_scale)
      .def("__repr__", [](const IkResult& r) {
        return "<varm.IkResult " + to_string(r.ik_case) + ", rank " + std::to_string(r.rank) + ">";
      });
  py::class_<SolveResult>(m, "SolveResult")
      .def_property_readonly("ik_case", [](const SolveResult& r) { return r.ik.ik_case; })
      .def_property_readonly("rank", [](const SolveResult& r) { return r.ik.rank; })
      .def_property_readonly("clamped", [](const SolveResult& r) { return r.ik.clamped; })
      .def_property_readonly("step_scale", [](const SolveResult& r) { return r.ik.step_scale; })
      .def_readonly("dq", &SolveResult::dq)
      .def_readonly("dx", &SolveResult::dx);

  py::class_<VirtualArmSolver>(m, "Solver",
                               "The virtual-arm solver (eq. 11-14) with all its buffers, for J of rows x cols")
      .def(py::init([](Eigen::Index rows, Eigen::Index cols, const SolverOptions& o) {
             if (rows < 1 || cols < 1) throw py::value_error("Solver: rows and cols must be >= 1");
             return VirtualArmSolver(rows, cols, o);
           }),
           py::arg("rows"), py::arg("cols"), py::arg("options") = SolverOptions{})
      .def(py::init([](const VirtualArms& arms, const SolverOptions& o) {
             return VirtualArmSolver(arms.rows(), arms.dof(), o);
           }),
           py::arg("arms"), py::arg("options") = SolverOptions{})
      .def_property_readonly("rows", &VirtualArmSolver::rows)
      .def_property_readonly("cols", &VirtualArmSolver::cols)
      .def_property_readonly("options", &VirtualArmSolver::options)
      .def(
          "solve",
          [](VirtualArmSolver& s, const InArrayF& J, const InArray& weights, const InArray& dx_desired,
             const py::object& u, const py::object& dq, const py::object& dx) -> py::object {
            const auto j = matrix_in(J, s.rows(), s.cols(), "J");
            const auto w = vector_in(weights, s.rows(), "weights");
            check_weights(w);
            const auto d = vector_in(dx_desired, s.rows(), "dx_desired");
            if (dq.is_none() != dx.is_none()) throw py::value_error("solve: give both dq and dx, or neither");
            InArray u_array;
            if (!u.is_none()) {
              u_array = InArray::ensure(u);
              if (!u_array) throw py::type_error("u: expected numbers");
            }
            if (!dq.is_none()) {  // in place: no allocation
              auto q_out = vector_out(dq, s.cols(), "dq");
              auto x_out = vector_out(dx, s.rows(), "dx");
              const IkResult r = u.is_none() ? s.solve(j, w, d, q_out, x_out)
                                             : s.solve(j, w, d, vector_in(u_array, s.cols(), "u"), q_out, x_out);
              return py::cast(r);
            }
            SolveResult r;
            r.dq.resize(s.cols());
            r.dx.resize(s.rows());
            r.ik = u.is_none() ? s.solve(j, w, d, r.dq, r.dx)
                               : s.solve(j, w, d, vector_in(u_array, s.cols(), "u"), r.dq, r.dx);
            return py::cast(std::move(r));
          },
          py::arg("J"), py::arg("weights"), py::arg("dx_desired"), py::arg("u") = py::none(),
          py::arg("dq") = py::none(), py::arg("dx") = py::none(),
          "One step of eq. (11), (12)/(13), (14). With dq and dx (writable float64 arrays) the step is written "
          "into them and an IkResult returned; otherwise a SolveResult holds new arrays")
      .def_property_readonly("ja", [](const VirtualArmSolver& s) { return Eigen::MatrixXd(s.ja()); })
      .def_property_readonly("jb", [](const VirtualArmSolver& s) { return Eigen::MatrixXd(s.jb()); });
}

}  // namespace varm::python
