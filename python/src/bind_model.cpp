// Chains, virtual points, tasks and VirtualArms (model/).

#include "bindings.hpp"
#include "varm/error.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/model/chain.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::python {

namespace {

TaskAxis axis_from(py::handle h, size_t i) {
  if (py::isinstance<TaskAxis>(h)) return h.cast<TaskAxis>();
  const std::string name = py::str(h);
  const std::vector<std::string> names = {"x", "y", "z", "rx", "ry", "rz", "phi"};
  for (size_t k = 0; k < names.size(); ++k)
    if (name == names[k]) return k == 6 ? TaskAxis::RZ : static_cast<TaskAxis>(k);
  throw InputError("task[" + std::to_string(i + 1) + "]", "one of x, y, z, rx, ry, rz, phi",
                   "\"" + name + "\"" + did_you_mean(name, names));
}

Eigen::Isometry3d isometry_or_identity(const py::object& o, const char* name) {
  if (o.is_none()) return Eigen::Isometry3d::Identity();
  const InArray a = InArray::ensure(o);
  if (!a) throw py::type_error(std::string(name) + ": expected a 4 x 4 array");
  return isometry_in(a, name);
}

std::vector<double> optional_values(const py::object& values, size_t n, const char* name) {
  if (values.is_none()) return std::vector<double>(n, 0.0);
  const InArray a = InArray::ensure(values);
  if (!a) throw py::type_error(std::string(name) + ": expected numbers");
  const auto v = vector_in(a, static_cast<Eigen::Index>(n), name);
  return {v.data(), v.data() + v.size()};
}

}  // namespace

void bind_model(py::module_& m) {
  py::enum_<JointType>(m, "JointType")
      .value("Revolute", JointType::Revolute)
      .value("Prismatic", JointType::Prismatic);

  py::class_<LinkSpec>(m, "LinkSpec", "One link of a chain with the joint at its start (SI units)")
      .def(py::init([](JointType joint, const Eigen::Vector3d& axis, const py::object& origin, double length,
                       double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia,
                       std::optional<std::pair<double, double>> limits) {
             LinkSpec s;
             s.joint = joint;
             s.axis = axis;
             s.origin = isometry_or_identity(origin, "origin");
             s.length = length;
             s.mass = mass;
             s.com = com;
             s.inertia = inertia;
             if (limits) s.limits = JointLimits{limits->first, limits->second};
             return s;
           }),
           py::arg("joint") = JointType::Revolute, py::arg("axis") = Eigen::Vector3d::UnitZ(),
           py::arg("origin") = py::none(),
           py::arg("length") = 1.0, py::arg("mass") = 0.0, py::arg("com") = Eigen::Vector3d::Zero(),
           py::arg("inertia") = Eigen::Matrix3d::Zero(), py::arg("limits") = py::none())
      .def_readwrite("joint", &LinkSpec::joint)
      .def_readwrite("axis", &LinkSpec::axis)
      .def_property(
          "origin", [](const LinkSpec& s) { return isometry_out(s.origin); },
          [](LinkSpec& s, const InArray& a) { s.origin = isometry_in(a, "origin"); })
      .def_readwrite("length", &LinkSpec::length)
      .def_readwrite("mass", &LinkSpec::mass)
      .def_readwrite("com", &LinkSpec::com)
      .def_readwrite("inertia", &LinkSpec::inertia)
      .def_property(
          "limits",
          [](const LinkSpec& s) -> std::optional<std::pair<double, double>> {
            if (!s.limits) return std::nullopt;
            return std::make_pair(s.limits->lower, s.limits->upper);
          },
          [](LinkSpec& s, std::optional<std::pair<double, double>> l) {
            if (l) s.limits = JointLimits{l->first, l->second};
            else s.limits.reset();
          });

  py::class_<Chain, std::shared_ptr<Chain>>(m, "Chain",
                                            "Immutable, validated serial chain (InputError naming links[k])")
      .def(py::init([](std::vector<LinkSpec> links, const py::object& base, const py::object& tip) {
             return std::make_shared<Chain>(std::move(links), isometry_or_identity(base, "base"),
                                            isometry_or_identity(tip, "tip"));
           }),
           py::arg("links"), py::arg("base") = py::none(), py::arg("tip") = py::none())
      .def_static(
          "planar",
          [](const InArray& lengths, const py::object& masses, const py::object& coms, const py::object& inertias,
             const Eigen::Vector2d& base, const std::vector<std::pair<double, double>>& limits) {
            const auto l = vector_in(lengths, -1, "lengths");
            const size_t n = static_cast<size_t>(l.size());
            const std::vector<double> ms = optional_values(masses, n, "masses");
            const std::vector<double> cs = optional_values(coms, n, "coms");
            const std::vector<double> is = optional_values(inertias, n, "inertias");
            std::vector<PlanarLink> links(n);
            for (size_t k = 0; k < n; ++k) links[k] = {l[static_cast<Eigen::Index>(k)], ms[k], cs[k], is[k]};
            std::vector<JointLimits> lim;
            for (const auto& p : limits) lim.push_back({p.first, p.second});
            return std::make_shared<Chain>(make_planar_chain(links, base, lim));
          },
          py::arg("lengths"), py::arg("masses") = py::none(), py::arg("coms") = py::none(),
          py::arg("inertias") = py::none(), py::arg("base") = Eigen::Vector2d::Zero(),
          py::arg("limits") = std::vector<std::pair<double, double>>{},
          "The paper's planar arm: links along x, revolute joints about z, relative angles")
      .def_static(
          "from_urdf",
          [](const std::string& path, const std::string& base_link, const std::string& tip_link) {
            return std::make_shared<Chain>(io::load_urdf(path, base_link, tip_link, "urdf", "").chain());
          },
          py::arg("path"), py::arg("base_link") = "", py::arg("tip_link") = "",
          "The moving joints of a URDF file between base_link (default: the root) and tip_link (default: the one "
          "leaf), fixed joints folded in; limits, masses and inertias as the file gives them")
      .def_property_readonly("dof", &Chain::dof)
      .def_property_readonly("is_planar", &Chain::is_planar)
      .def_property_readonly("links", &Chain::links)
      .def_property_readonly("base", [](const Chain& c) { return isometry_out(c.base()); })
      .def_property_readonly("tip", [](const Chain& c) { return isometry_out(c.tip()); })
      .def("__repr__", [](const Chain& c) {
        return "<varm.Chain " + std::to_string(c.dof()) + " links" + (c.is_planar() ? ", planar>" : ">");
      });

  py::class_<PointSpec> point(m, "PointSpec", "Where a virtual end-point sits (links and joints from 1)");
  py::enum_<PointSpec::Kind>(point, "Kind")
      .value("Joint", PointSpec::Kind::Joint)
      .value("LinkFraction", PointSpec::Kind::LinkFraction)
      .value("LinkOffset", PointSpec::Kind::LinkOffset);
  point.def_static("on_joint", &PointSpec::on_joint, py::arg("k"))
      .def_static("on_link", &PointSpec::on_link, py::arg("k"), py::arg("at"))
      .def_static("at_offset", &PointSpec::at_offset, py::arg("k"), py::arg("offset"))
      .def_readwrite("kind", &PointSpec::kind)
      .def_readwrite("index", &PointSpec::index)
      .def_readwrite("at", &PointSpec::at)
      .def_readwrite("offset", &PointSpec::offset);

  py::enum_<TaskAxis>(m, "TaskAxis")
      .value("X", TaskAxis::X)
      .value("Y", TaskAxis::Y)
      .value("Z", TaskAxis::Z)
      .value("RX", TaskAxis::RX)
      .value("RY", TaskAxis::RY)
      .value("RZ", TaskAxis::RZ);

  py::class_<Task>(m, "Task", "Task coordinates of every point")
      .def(py::init([](const py::sequence& axes) {
             std::vector<TaskAxis> a;
             for (size_t i = 0; i < axes.size(); ++i) a.push_back(axis_from(axes[i], i));
             return Task(std::move(a));
           }),
           py::arg("axes"))
      .def_static("planar_xy", &Task::planar_xy)
      .def_static("spatial_xyz", &Task::spatial_xyz)
      .def_property_readonly("axes", &Task::axes)
      .def("__len__", &Task::size);

  py::class_<VirtualArms, std::shared_ptr<VirtualArms>>(
      m, "VirtualArms", "The chain, its virtual points (the actual end-point is added last) and the task")
      .def(py::init([](const Chain& chain, const std::vector<PointSpec>& points, std::optional<Task> task) {
             Task t = task ? *task : (chain.is_planar() ? Task::planar_xy() : Task::spatial_xyz());
             return std::make_shared<VirtualArms>(chain, points, std::move(t));
           }),
           py::arg("chain"), py::arg("points") = std::vector<PointSpec>{}, py::arg("task") = py::none())
      .def_property_readonly("chain", [](const std::shared_ptr<VirtualArms>& a) {
        return std::shared_ptr<Chain>(a, const_cast<Chain*>(&a->chain()));  // shares the arms' lifetime
      })
      .def_property_readonly("task", &VirtualArms::task)
      .def_property_readonly("dof", &VirtualArms::dof)
      .def_property_readonly("num_points", &VirtualArms::num_points)
      .def_property_readonly("task_dim", &VirtualArms::task_dim)
      .def_property_readonly("rows", &VirtualArms::rows)
      .def("arc_length", [](const VirtualArms& a, int i) {
        if (i < 0 || i >= a.num_points()) throw py::index_error("point index out of range");
        return a.arc_length(i);
      })
      .def("__repr__", [](const VirtualArms& a) {
        return "<varm.VirtualArms " + std::to_string(a.dof()) + " joints, " + std::to_string(a.num_points()) +
               " points, task of " + std::to_string(a.task_dim()) + ">";
      });
}

}  // namespace varm::python
