// The dynamic simulation with the PD law of eq. (17) (Fig. 4).

#include "bindings.hpp"
#include "varm/io/read/simulation_io.hpp"
#include "varm/simulation/simulation.hpp"

namespace varm::python {

namespace {

/// The first `samples` columns of an m x capacity matrix, as samples x m.
Eigen::MatrixXd samples_rows(const Eigen::MatrixXd& m, int samples) { return m.leftCols(samples).transpose(); }

}  // namespace

void bind_simulation(py::module_& m) {
  py::enum_<SimulationStatus>(m, "SimulationStatus")
      .value("GoalReached", SimulationStatus::GoalReached)
      .value("TimeLimit", SimulationStatus::TimeLimit)
      .value("NumericalFailure", SimulationStatus::NumericalFailure)
      .value("Inaccurate", SimulationStatus::Inaccurate)
      .value("Collision", SimulationStatus::Collision)
      .value("Followed", SimulationStatus::Followed)
      .value("TrackingErrorExceeded", SimulationStatus::TrackingErrorExceeded)
      .value("EffortExceeded", SimulationStatus::EffortExceeded);

  py::class_<Trajectory>(m, "Trajectory", "The run sampled once per control period; row s is sample s")
      .def_property_readonly("t", [](const Trajectory& t) { return Eigen::VectorXd(t.t.head(t.samples)); })
      .def_property_readonly("q", [](const Trajectory& t) { return samples_rows(t.q, t.samples); })
      .def_property_readonly("qd", [](const Trajectory& t) { return samples_rows(t.qd, t.samples); })
      .def_property_readonly("tau", [](const Trajectory& t) { return samples_rows(t.tau, t.samples); })
      .def_property_readonly("points", [](const Trajectory& t) { return samples_rows(t.points, t.samples); });

  py::class_<SimulationResult>(m, "SimulationResult")
      .def_readonly("status", &SimulationResult::status)
      .def_readonly("reached", &SimulationResult::reached)
      .def_readonly("time", &SimulationResult::time)
      .def_readonly("time_to_goal", &SimulationResult::time_to_goal)
      .def_readonly("start_error", &SimulationResult::start_error)
      .def_readonly("end_error", &SimulationResult::end_error)
      .def_readonly("min_clearance", &SimulationResult::min_clearance)
      .def_readonly("peak_speed", &SimulationResult::peak_speed)
      .def_readonly("peak_torque", &SimulationResult::peak_torque)
      .def_readonly("periods", &SimulationResult::periods)
      .def_readonly("warnings", &SimulationResult::warnings)
      .def_readonly("final_q", &SimulationResult::final_q)
      .def_readonly("trajectory", &SimulationResult::trajectory);

  py::class_<Simulation, std::shared_ptr<Simulation>>(m, "Simulation",
                                                      "Immutable controller and options of a scenario's simulation:")
      .def_property_readonly("arms",
                             [](const std::shared_ptr<Simulation>& s) {
                               return std::shared_ptr<VirtualArms>(s, const_cast<VirtualArms*>(&s->arms()));
                             })
      .def(
          "run",
          [](const Simulation& s, const InArray& start) {
            const Eigen::VectorXd q0 = vector_in(start, s.arms().dof(), "start");
            py::gil_scoped_release release;
            return simulate(s, q0);
          },
          py::arg("start"), "The whole run from start at rest (the GIL released)");
}

}  // namespace varm::python
