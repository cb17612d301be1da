// Kinematics and the concatenated Jacobian (eq. 1-4), and the solver (eq. 5-16).

#include <ctime>
#include <optional>
#include <cmath>

#include "bindings.hpp"
#include "varm/kinematics/inverse_kinematics.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/kinematics/priority_solver.hpp"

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

struct PySolver {
  // The solvers only assert their options' ranges: checked here, as the file readers do.
  PySolver(Eigen::Index rows, Eigen::Index cols, const SolverOptions& o) : s(rows, cols, checked(o)) {}
  static const SolverOptions& checked(const SolverOptions& o) {
    validate(o, "solver");
    return o;
  }
  VirtualArmSolver s;
  IkResult last;
};

/// The inputs of a solve, checked: J (rows x cols), weights (> 0), dX*, and u or none.
/// py::handle and array_in: arrays that fit are used as they are, with no conversion call.
struct SolveInputs {
  SolveInputs(const VirtualArmSolver& s, py::handle J, py::handle weights, py::handle dx_desired, py::handle u)
      : j_array(array_in<py::array::f_style | py::array::forcecast>(J, "J")),
        w_array(array_in<py::array::c_style | py::array::forcecast>(weights, "weights")),
        d_array(array_in<py::array::c_style | py::array::forcecast>(dx_desired, "dx_desired")),
        j(matrix_in(j_array, s.rows(), s.cols(), "J")),
        w(vector_in(w_array, s.rows(), "weights")),
        d(vector_in(d_array, s.rows(), "dx_desired")),
        has_u(!u.is_none()) {
    check_weights(w);
    if (has_u) {
      u_array = array_in<py::array::c_style | py::array::forcecast>(u, "u");
      new (&u_map) Eigen::Map<const Eigen::VectorXd>(vector_in(u_array, s.cols(), "u"));
    }
  }
  IkResult solve(VirtualArmSolver& s, Eigen::Ref<Eigen::VectorXd> dq, Eigen::Ref<Eigen::VectorXd> dx) const {
    return has_u ? s.solve(j, w, d, u_map, dq, dx) : s.solve(j, w, d, dq, dx);
  }
  InArrayF j_array;
  InArray w_array, d_array, u_array;
  Eigen::Map<const Eigen::MatrixXd> j;
  Eigen::Map<const Eigen::VectorXd> w, d;
  bool has_u;
  Eigen::Map<const Eigen::VectorXd> u_map{nullptr, 0};
};

struct PyPrioritySolver {
  PyPrioritySolver(Eigen::Index cols, std::vector<int> levels, const SolverOptions& o, int u_level)
      : s(cols, std::move(levels), PySolver::checked(o), u_level) {}
  PrioritySolver s;
  PriorityResult last;
};

struct PrioritySolveResult {
  PriorityResult result;
  std::vector<LevelResult> levels;
  Eigen::VectorXi saturated;
  Eigen::VectorXd dq, dx;
};

}  // namespace

void bind_kinematics(py::module_& m) {
  py::class_<PyKinematics>(m, "Kinematics",
                           "Workspace of the kinematics of one VirtualArms: compute() fills the views in place")
      .def(py::init<std::shared_ptr<VirtualArms>>(), py::arg("arms"))
      .def(
          "compute",
          [](PyKinematics& k, py::handle q) {
            const InArray a = array_in<py::array::c_style | py::array::forcecast>(q, "q");
            compute_kinematics(*k.arms, vector_in(a, k.arms->dof(), "q"), k.data);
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

  py::enum_<LimitMode>(m, "LimitMode")
      .value("Hard", LimitMode::Hard)
      .value("Hold", LimitMode::Hold)
      .value("Clamp", LimitMode::Clamp)
      .value("Off", LimitMode::Off);

  py::class_<SolverOptions> solver_options(m, "SolverOptions");
  solver_options.def(py::init([](RankDecomposition d, double rank_tolerance, double absolute_tolerance, double max_step_norm,
                       LimitMode limits) {
             return SolverOptions{d, rank_tolerance, absolute_tolerance, max_step_norm, limits};
           }),
           py::arg("decomposition") = RankDecomposition::ColumnPivotingQR, py::arg("rank_tolerance") = 1e-9,
           py::arg("absolute_tolerance") = 1e-9,
           py::arg("max_step_norm") = std::numeric_limits<double>::infinity(), py::arg("limits") = LimitMode::Hard);
  def_fields(solver_options);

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

  py::class_<PySolver>(m, "Solver", "The virtual-arm solver (eq. 11-14) with all its buffers, for J of rows x cols")
      .def(py::init([](Eigen::Index rows, Eigen::Index cols, const SolverOptions& o) {
             if (rows < 1 || cols < 1) throw py::value_error("Solver: rows and cols must be >= 1");
             return std::make_unique<PySolver>(rows, cols, o);
           }),
           py::arg("rows"), py::arg("cols"), py::arg("options") = SolverOptions{})
      .def(py::init([](const VirtualArms& arms, const SolverOptions& o) {
             return std::make_unique<PySolver>(arms.rows(), arms.dof(), o);
           }),
           py::arg("arms"), py::arg("options") = SolverOptions{})
      .def_property_readonly("rows", [](const PySolver& p) { return p.s.rows(); })
      .def_property_readonly("cols", [](const PySolver& p) { return p.s.cols(); })
      .def_property_readonly("options", [](const PySolver& p) { return p.s.options(); })
      .def(
          "solve",
          [](PySolver& p, py::handle J, py::handle weights, py::handle dx_desired, py::handle u) {
            const SolveInputs in(p.s, J, weights, dx_desired, u);
            SolveResult r;
            r.dq.resize(p.s.cols());
            r.dx.resize(p.s.rows());
            r.ik = p.last = in.solve(p.s, r.dq, r.dx);
            return r;
          },
          py::arg("J"), py::arg("weights"), py::arg("dx_desired"), py::arg("u") = py::none(),
          "One step of eq. (11), (12)/(13), (14): dtheta and dX = J dtheta in new arrays, with the case and rank")
      .def(
          "solve_into",
          [](PySolver& p, py::handle J, py::handle weights, py::handle dx_desired, py::handle dq, py::handle dx,
             py::handle u) {
            const SolveInputs in(p.s, J, weights, dx_desired, u);
            auto q_out = vector_out(dq, p.s.cols(), "dq");
            auto x_out = vector_out(dx, p.s.rows(), "dx");
            p.last = in.solve(p.s, q_out, x_out);
            return p.last.rank;
          },
          py::arg("J"), py::arg("weights"), py::arg("dx_desired"), py::arg("dq"), py::arg("dx"),
          py::arg("u") = py::none(),
          "The same step written into dq (m) and dx (l n), writable float64 arrays; returns the rank p "
          "(Solver.last has the whole IkResult). Allocates nothing")
      .def_property_readonly("last", [](const PySolver& p) { return p.last; }, "The IkResult of the last solve")
      .def_property_readonly("ja", [](const PySolver& p) { return Eigen::MatrixXd(p.s.ja()); })
      .def_property_readonly("jb", [](const PySolver& p) { return Eigen::MatrixXd(p.s.jb()); })
      // bench/python_overhead.py: solve_into's step, `iterations` times in a C++ loop; CPU seconds.
      .def(
          "_time_solve_loop",
          [](PySolver& p, py::handle J, py::handle weights, py::handle dx_desired, py::handle dq, py::handle dx,
             int iterations) {
            const SolveInputs in(p.s, J, weights, dx_desired, py::none());
            auto q_out = vector_out(dq, p.s.cols(), "dq");
            auto x_out = vector_out(dx, p.s.rows(), "dx");
            // CPU time of this thread, as Python's time.process_time (the machine may be shared).
            timespec t0{}, t1{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
            for (int i = 0; i < iterations; ++i) p.s.solve(in.j, in.w, in.d, q_out, x_out);
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
            return static_cast<double>(t1.tv_sec - t0.tv_sec) + 1e-9 * static_cast<double>(t1.tv_nsec - t0.tv_nsec);
          },
          py::arg("J"), py::arg("weights"), py::arg("dx_desired"), py::arg("dq"), py::arg("dx"),
          py::arg("iterations"));

  m.def(
      "step_bounds",
      [](const Chain& chain, const InArray& q, double dt) {
        StepBounds b;
        step_bounds(chain, vector_in(q, chain.dof(), "q"), dt, b);
        return py::make_tuple(b.lower, b.upper);
      },
      py::arg("chain"), py::arg("q"), py::arg("dt") = std::numeric_limits<double>::infinity(),
      "(lower, upper): the joint limits at q as bounds on one step dq (and the velocity limits times dt)");

  py::class_<LevelResult>(m, "LevelResult")
      .def_readonly("level", &LevelResult::level)
      .def_readonly("rows", &LevelResult::rows)
      .def_readonly("ik_case", &LevelResult::ik_case)
      .def_readonly("rank", &LevelResult::rank)
      .def_readonly("scale", &LevelResult::scale)
      .def_readonly("null_space_vector", &LevelResult::null_space_vector)
      .def("__repr__", [](const LevelResult& l) {
        return "<varm.LevelResult level " + std::to_string(l.level) + ", " + to_string(l.ik_case) + ", rank " +
               std::to_string(l.rank) + ", scale " + std::to_string(l.scale) + ">";
      });
  py::class_<PrioritySolveResult>(m, "PrioritySolveResult")
      .def_property_readonly("ik_case", [](const PrioritySolveResult& r) { return r.result.ik_case; })
      .def_property_readonly("rank", [](const PrioritySolveResult& r) { return r.result.rank; })
      .def_property_readonly("scale", [](const PrioritySolveResult& r) { return r.result.scale; })
      .def_property_readonly("clamped", [](const PrioritySolveResult& r) { return r.result.clamped; })
      .def_readonly("levels", &PrioritySolveResult::levels)
      .def_readonly("saturated", &PrioritySolveResult::saturated)
      .def_readonly("dq", &PrioritySolveResult::dq)
      .def_readonly("dx", &PrioritySolveResult::dx);

  py::class_<PyPrioritySolver>(m, "PrioritySolver",
                               "Strict priority levels and hard joint limits on the virtual-arm step")
      .def(py::init([](Eigen::Index cols, std::vector<int> levels, const SolverOptions& o, int u_level) {
             if (cols < 1) throw py::value_error("PrioritySolver: cols must be >= 1");
             if (levels.empty()) throw py::value_error("PrioritySolver: levels must have one entry per row");
             for (size_t i = 0; i < levels.size(); ++i)
               if (levels[i] < 1) throw py::value_error("levels[" + std::to_string(i) + "]: expected a level >= 1");
             if (u_level < 0) throw py::value_error("u_level: expected 0 (below every level) or a level >= 1");
             return std::make_unique<PyPrioritySolver>(cols, std::move(levels), o, u_level);
           }),
           py::arg("cols"), py::arg("levels"), py::arg("options") = SolverOptions{}, py::arg("u_level") = 0)
      .def_property_readonly("rows", [](const PyPrioritySolver& p) { return p.s.rows(); })
      .def_property_readonly("cols", [](const PyPrioritySolver& p) { return p.s.cols(); })
      .def(
          "solve",
          [](PyPrioritySolver& p, const InArray& J, const InArray& weights, const InArray& dx_desired,
             const std::optional<InArray>& u, const std::optional<InArray>& lower,
             const std::optional<InArray>& upper) {
            const Eigen::Index r = p.s.rows(), c = p.s.cols();
            const auto jf = array_in<py::array::f_style | py::array::forcecast>(J, "J");
            const auto jm = matrix_in(jf, r, c, "J");
            const auto w = vector_in(weights, r, "weights");
            check_weights(w);
            const auto d = vector_in(dx_desired, r, "dx_desired");
            Eigen::VectorXd uv;
            if (u) uv = vector_in(*u, c, "u");
            StepBounds b{Eigen::VectorXd::Constant(c, -std::numeric_limits<double>::infinity()),
                         Eigen::VectorXd::Constant(c, std::numeric_limits<double>::infinity())};
            if (lower) b.lower = vector_in(*lower, c, "lower");
            if (upper) b.upper = vector_in(*upper, c, "upper");
            for (Eigen::Index k = 0; k < c; ++k)
              if (!(b.lower[k] <= 0.0) || !(b.upper[k] >= 0.0))
                throw py::value_error("bounds[" + std::to_string(k) + "]: expected lower <= 0 <= upper");
            PrioritySolveResult res;
            res.dq.resize(c);
            res.dx.resize(r);
            res.result = p.last = p.s.solve(jm, w, d, uv, &b, res.dq, res.dx);
            res.levels = p.s.levels();
            res.saturated = p.s.saturated();
            return res;
          },
          py::arg("J"), py::arg("weights"), py::arg("dx_desired"), py::arg("u") = py::none(),
          py::arg("lower") = py::none(), py::arg("upper") = py::none(),
          "One step over the levels within lower <= dq <= upper (each default unbounded)");
}

}  // namespace varm::python
