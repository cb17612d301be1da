#pragma once
// Shared pieces of the Python module's translation units.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "varm/fields.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/interrupt.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/world.hpp"

namespace varm::python {

namespace py = pybind11;

/// The check that varm::InterruptScope installs for a call with the GIL
/// released: the GIL re-acquired, PyErr_CheckSignals (Python's handlers run
/// on the main thread: SIGINT raises KeyboardInterrupt); true, the exception
/// left set and *static_cast<bool*>(raised) = true, when a handler raised.
bool python_signal_check(void* raised);

/// f() with the GIL released and Ctrl-C honoured: the core polls
/// python_signal_check every 10 ms from its deadline checks, stops as at its
/// time limit, and the handler's exception (KeyboardInterrupt) is raised here
/// instead of a result.
template <typename F>
auto call_interruptible(F&& f) -> decltype(f()) {
  bool raised = false;
  std::optional<decltype(f())> out;
  try {
    py::gil_scoped_release release;
    InterruptScope scope(&python_signal_check, &raised);
    out.emplace(f());
  } catch (...) {
    if (raised) throw py::error_already_set();
    throw;
  }
  if (raised) throw py::error_already_set();
  return std::move(*out);
}

namespace detail {
template <class O, class... Extra>
struct DefField {
  py::class_<O, Extra...>& cls;
  const O& proto;
  template <class T>
  void operator()(const char* name, T& field) const {
    const std::ptrdiff_t at = reinterpret_cast<const char*>(&field) - reinterpret_cast<const char*>(&proto);
    cls.def_property(
        name, [at](const O& o) -> const T& { return *reinterpret_cast<const T*>(reinterpret_cast<const char*>(&o) + at); },
        [at](O& o, const T& v) { *reinterpret_cast<T*>(reinterpret_cast<char*>(&o) + at) = v; });
  }
  template <class E, std::size_t N>
  void operator()(const char* name, E& field, const EnumName<E> (&)[N]) const {
    (*this)(name, field);
  }
};
}  // namespace detail

/// The attributes of an options struct from its field list (visit_fields,
/// varm/fields.hpp), by the same names, as def_readwrite would define them:
/// a field's place is its offset in a default-built O (as Drake's
/// DefAttributesUsingSerialize); a nested struct is returned by reference
/// (o.solver.limits = ... changes o).
template <class O, class... Extra>
void def_fields(py::class_<O, Extra...>& cls) {
  O proto;
  detail::DefField<O, Extra...> def{cls, proto};
  proto.visit_fields(def);
}

/// Read-only input arrays: the array itself when it is float64 and contiguous
/// in that order (no copy), otherwise a converted copy (lists, other dtypes).
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using InArrayF = py::array_t<double, py::array::f_style | py::array::forcecast>;

/// `h` as a float64 array in the order of Flags: itself when it already is
/// one (a quick check, no conversion call), else a converted copy; TypeError
/// naming `name` when it holds no numbers.
template <int Flags>
py::array_t<double, Flags> array_in(py::handle h, const char* name) {
  using A = py::array_t<double, Flags>;
  if (A::check_(h)) return py::reinterpret_borrow<A>(h);
  A a = A::ensure(h);
  if (!a) throw py::type_error(std::string(name) + ": expected an array of numbers");
  return a;
}

/// A 1-D input of n values (n < 0: any), mapped without copy; ValueError naming `name` otherwise.
Eigen::Map<const Eigen::VectorXd> vector_in(const InArray& a, Eigen::Index n, const char* name);
/// A writable float64 contiguous 1-D array of n values, mapped; ValueError/TypeError otherwise.
Eigen::Map<Eigen::VectorXd> vector_out(py::handle h, Eigen::Index n, const char* name);
/// A 2-D input of rows x cols (either < 0: any), Fortran order (column-major, as Eigen).
Eigen::Map<const Eigen::MatrixXd> matrix_in(const InArrayF& a, Eigen::Index rows, Eigen::Index cols,
                                            const char* name);

/// 4 x 4 homogeneous matrix <-> rigid transform (InputError naming `name` when not 4 x 4).
Eigen::Isometry3d isometry_in(const InArray& a, const char* name);
Eigen::Matrix4d isometry_out(const Eigen::Isometry3d& t);

/// A path of waypoints as a (waypoints x m) array (a copy), and back.
py::array_t<double> path_out(const std::vector<Eigen::VectorXd>& path, Eigen::Index m);
std::vector<Eigen::VectorXd> path_in(const InArray& a, Eigen::Index m, const char* name);

/// What the planners plan among, owning what the World refers to.
struct PyWorld {
  std::shared_ptr<const Obstacles> obstacles;
  std::shared_ptr<const io::SpatialScene> scene;
  std::optional<World> world;
  static std::shared_ptr<PyWorld> planar(std::shared_ptr<const Obstacles> obstacles, double link_radius,
                                         bool self_collision);
  static std::shared_ptr<PyWorld> spatial(std::shared_ptr<const io::SpatialScene> scene);
};

/// A goal of 2 (planar) or 3 values as 3D (z = 0).
Eigen::Vector3d goal_in(const InArray& a);

void bind_model(py::module_& m);
void bind_kinematics(py::module_& m);
void bind_planning(py::module_& m);
void bind_simulation(py::module_& m);
void bind_io(py::module_& m);

}  // namespace varm::python
