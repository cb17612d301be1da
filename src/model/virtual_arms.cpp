#include "varm/model/virtual_arms.hpp"

#include <cmath>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm {

Task::Task(std::vector<TaskAxis> axes) : axes_(std::move(axes)) {
  if (axes_.empty()) throw InputError("task", "at least one coordinate", "none");
  for (size_t i = 0; i < axes_.size(); ++i)
    for (size_t j = 0; j < i; ++j)
      if (axes_[i] == axes_[j])
        throw InputError("task[" + std::to_string(i + 1) + "]", "each coordinate once",
                         "a repeated coordinate");
}

bool Task::has_rotation() const {
  for (TaskAxis a : axes_)
    if (static_cast<int>(a) >= 3) return true;
  return false;
}

std::vector<std::string> Task::names(bool planar) const {
  static const char* spatial[] = {"x", "y", "z", "rx", "ry", "rz"};
  std::vector<std::string> out;
  for (TaskAxis a : axes_)
    out.emplace_back(planar && a == TaskAxis::RZ ? "phi" : spatial[static_cast<int>(a)]);
  return out;
}

VirtualArms::VirtualArms(Chain chain, const std::vector<PointSpec>& virtual_points, Task task)
    : chain_(std::move(chain)), task_(std::move(task)) {
  const int m = chain_.dof();
  if (chain_.is_planar())
    for (int i = 0; i < task_.size(); ++i) {
      const TaskAxis a = task_.axis(i);
      if (a == TaskAxis::Z || a == TaskAxis::RX || a == TaskAxis::RY)
        throw InputError("task[" + std::to_string(i + 1) + "]", "x, y or phi for a planar arm",
                         task_.names(false)[static_cast<size_t>(i)]);
    }
  specs_ = virtual_points;
  specs_.push_back(PointSpec::on_link(m, 1.0));
  // Arc length from the base to the start of link k (0-based), along the chain.
  std::vector<double> start(static_cast<size_t>(m) + 1, 0.0);
  for (int k = 0; k < m; ++k)
    start[static_cast<size_t>(k) + 1] = start[static_cast<size_t>(k)] + chain_.segment_length(k);
  for (size_t i = 0; i < specs_.size(); ++i) {
    const PointSpec& s = specs_[i];
    const std::string field = "points[" + std::to_string(i + 1) + "]";
    PointAttachment a{0, Eigen::Vector3d::Zero()};
    double arc = 0.0;
    switch (s.kind) {
      case PointSpec::Kind::Joint: {
        if (s.index == 1)
          throw InputError(field + ".joint", "a joint 2.." + std::to_string(m) +
                               " (joint 1 is the fixed base, its Jacobian is zero)", "1");
        if (s.index < 2 || s.index > m)
          throw InputError(field + ".joint", "a joint 2.." + std::to_string(m),
                           std::to_string(s.index));
        // Joint k is the origin of F_k, fixed in link k-1's frame.
        const int k0 = s.index - 2;  // link k-1, 0-based
        a.link0 = k0;
        a.offset = chain_.segment_end(k0);
        arc = start[static_cast<size_t>(k0) + 1];
        break;
      }
      case PointSpec::Kind::LinkFraction:
      case PointSpec::Kind::LinkOffset: {
        if (s.index < 1 || s.index > m)
          throw InputError(field + ".link", "a link 1.." + std::to_string(m),
                           std::to_string(s.index));
        a.link0 = s.index - 1;
        const Eigen::Vector3d& end = chain_.segment_end(a.link0);
        const double len = chain_.segment_length(a.link0);
        if (s.kind == PointSpec::Kind::LinkFraction) {
          if (!std::isfinite(s.at) || !(s.at > 0.0) || s.at > 1.0)
            throw InputError(field + ".at", "a fraction 0 < at <= 1", format_number(s.at));
          a.offset = s.at * end;
        } else {
          if (!s.offset.allFinite())
            throw InputError(field + ".offset", "finite numbers", "a non-finite value");
          if (s.offset.cwiseAbs().maxCoeff() > kMaxCoordinate)
            throw InputError(field + ".offset", std::string("coordinates ") + kCoordinateRangeText,
                             format_number(s.offset.cwiseAbs().maxCoeff()) + " m");
          if (chain_.is_planar() && s.offset.z() != 0.0)
            throw InputError(field + ".offset", "z = 0 on a planar arm", format_number(s.offset.z()));
          a.offset = s.offset;
        }
        // Along the segment: the fraction's length, or the offset's projection.
        const double along = s.kind == PointSpec::Kind::LinkFraction ? s.at * len
                             : len > 0                               ? a.offset.dot(end) / len
                                                                     : 0.0;
        arc = start[static_cast<size_t>(a.link0)] + std::max(0.0, std::min(along, len));
        break;
      }
    }
    points_.push_back(a);
    arc_lengths_.push_back(arc);
  }
}

}  // namespace varm
