#include "varm/io/read/motion_io.hpp"

#include <string>
#include <utility>
#include <vector>

namespace varm::io {
namespace {

// The core's field ("velocity", "path", "path[3]", "path[3][1]", 1-based) as
// the document's field under `parent`, for its path and line.
Field motion_io_field(const Field& parent, const std::string& field) {
  const bool path = field.rfind("path", 0) == 0;
  Field f = parent.optional(path ? "path" : "velocity");
  size_t at = path ? 4 : 8;
  while (at < field.size() && field[at] == '[' && f.is_sequence()) {
    const size_t end = field.find(']', at);
    const size_t i = std::stoul(field.substr(at + 1, end - at - 1));
    if (i < 1 || i > f.node.size()) break;
    f = f.at(i - 1);
    at = end + 1;
  }
  return f;
}

}  // namespace

ObstacleMotion read_obstacle_motion(const Field& parent, int dim) {
  const bool has_velocity = parent.has("velocity"), has_path = parent.has("path");
  if (!has_velocity && !has_path) return ObstacleMotion::still();
  const std::string coords = dim == 2 ? "x, y" : "x, y, z";
  if (has_velocity && has_path)
    parent.optional("path").fail("either `velocity` or `path`, not both", "both");
  try {
    if (has_velocity) {
      const Field v = parent.optional("velocity");
      if (!v.is_sequence() || static_cast<int>(v.node.size()) != dim)
        v.fail(std::to_string(dim) + " numbers [v" + (dim == 2 ? std::string("x, vy") : std::string("x, vy, vz")) +
                   "] in m/s",
               v.describe());
      Eigen::Vector3d vel = Eigen::Vector3d::Zero();
      vel.head(dim) = v.as_vector(dim);
      return ObstacleMotion::constant(vel);
    }
    const Field p = parent.optional("path");
    const std::string point = "[t, " + coords + "]";
    if (!p.is_sequence() || p.node.size() < 2) p.fail("a list of at least 2 points " + point + " (s, m)", p.describe());
    std::vector<double> times;
    Points3d positions;
    for (size_t i = 0; i < p.node.size(); ++i) {
      const Field e = p.at(i);
      if (!e.is_sequence() || static_cast<int>(e.node.size()) != dim + 1)
        e.fail("a point " + point + " (" + std::to_string(dim + 1) + " numbers)", e.describe());
      const Eigen::VectorXd x = e.as_vector(dim + 1);
      times.push_back(x[0]);
      Eigen::Vector3d pos = Eigen::Vector3d::Zero();
      pos.head(dim) = x.tail(dim);
      positions.push_back(pos);
    }
    return ObstacleMotion::path(std::move(times), std::move(positions));
  } catch (const InputError& e) {
    const std::string field = e.field(), msg = e.what();
    if (field.empty() || field.find('.') != std::string::npos || field.rfind(parent.path, 0) == 0) throw;
    const Field f = motion_io_field(parent, field);
    throw InputError::about(parent.path + "." + field, parent.path + "." + field + f.where() + msg.substr(field.size()));
  }
}

}  // namespace varm::io
