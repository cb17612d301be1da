#include "varm/io/read/goal_io.hpp"

#include <cmath>

#include <Eigen/Geometry>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm::io {

Eigen::Vector3d read_point(const Field& p, bool planar) {
  const int dim = planar ? 2 : 3;
  if (!p.is_sequence() || static_cast<int>(p.node.size()) != dim)
    p.fail(planar ? "a position [x, y] (m)" : "a position [x, y, z] (m)", p.describe());
  Eigen::Vector3d out = Eigen::Vector3d::Zero();
  out.head(dim) = p.as_vector(dim);
  for (int i = 0; i < dim; ++i)
    if (std::abs(out[i]) > kMaxCoordinate)
      p.at(static_cast<size_t>(i)).fail(std::string("a coordinate ") + kCoordinateRangeText,
                                        p.at(static_cast<size_t>(i)).describe());
  return out;
}

std::optional<Eigen::Matrix3d> read_orientation(const Field& f, bool planar, double angle_scale) {
  if (planar) {
    if (!f.has("phi")) return std::nullopt;
    return Eigen::AngleAxisd(f.optional("phi").as_double() * angle_scale, Eigen::Vector3d::UnitZ())
        .toRotationMatrix();
  }
  if (f.has("rpy") && f.has("quaternion")) f.optional("quaternion").fail("either rpy or quaternion, not both", "both");
  if (f.has("rpy")) {
    const Field r = f.optional("rpy");
    if (!r.is_sequence() || r.node.size() != 3) r.fail("[roll, pitch, yaw]", r.describe());
    const Eigen::Vector3d rpy = r.as_vector(3) * angle_scale;
    for (int i = 0; i < 3; ++i)  // beyond, the rotation is rounding noise
      if (std::abs(rpy[i]) > 1e3)
        r.at(static_cast<size_t>(i))
            .fail(angle_scale == 1.0 ? "an angle within \u00b11000 rad" : "an angle within \u00b157295 deg",
                  r.at(static_cast<size_t>(i)).describe());
    // URDF's convention: R = Rz(yaw) Ry(pitch) Rx(roll).
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
  }
  if (f.has("quaternion")) {
    const Field qf = f.optional("quaternion");
    if (!qf.is_sequence() || qf.node.size() != 4) qf.fail("[w, x, y, z]", qf.describe());
    const Eigen::VectorXd v = qf.as_vector(4);
    const double norm = v.norm();
    if (!(std::abs(norm - 1.0) <= 1e-3))
      qf.fail("a unit quaternion [w, x, y, z] (norm 1 within 1e-3)", "norm " + format_number(norm));
    return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized().toRotationMatrix();
  }
  return std::nullopt;
}

GoalTarget read_goal_target(const Field& f, const VirtualArms& arms, double angle_scale) {
  const bool planar = arms.chain().is_planar();
  const int m = arms.dof();
  GoalTarget t;
  if (f.is_sequence()) {
    const int dim = planar ? 2 : 3;
    if (static_cast<int>(f.node.size()) != dim)
      f.fail(planar ? "the goal [x, y] of the actual end-point (2 numbers), or a pose or configuration mapping"
                    : "the goal [x, y, z] of the actual end-point (a spatial arm), or a pose or configuration mapping",
             f.describe());
    t.position = read_point(f, planar);
    return t;
  }
  const std::string point = planar ? "[x, y]" : "[x, y, z]";
  if (!f.is_map())
    f.fail("a point " + point + ", a pose {position, " + std::string(planar ? "phi" : "quaternion or rpy") +
               "} or a configuration {joints: [...]}",
           f.describe());
  if (f.has("joints")) {
    f.allow_only({"joints", "tolerance"});
    const Field j = f.optional("joints");
    if (!j.is_sequence() || static_cast<int>(j.node.size()) != m)
      j.fail(std::to_string(m) + " joint values (one per joint)", j.describe());
    t.kind = GoalKind::Joints;
    t.joints = j.as_vector(m) * angle_scale;
    for (int k = 0; k < m; ++k) {
      const auto& lim = arms.chain().link(k).limits;
      if (lim && (t.joints[k] < lim->lower || t.joints[k] > lim->upper))
        j.at(static_cast<size_t>(k))
            .fail("a value within joint " + std::to_string(k + 1) + "'s limits [" +
                      format_number(lim->lower / angle_scale) + ", " + format_number(lim->upper / angle_scale) + "]" +
                      (angle_scale == 1.0 ? "" : " deg"),
                  j.at(static_cast<size_t>(k)).describe());
      if (!lim && !(std::abs(t.joints[k]) <= kMaxCoordinate))  // validate's range, here with the line
        j.at(static_cast<size_t>(k)).fail("a joint value within \u00b11e6", j.at(static_cast<size_t>(k)).describe());
    }
    if (f.has("tolerance")) t.joint_tolerance = f.optional("tolerance").as_positive() * angle_scale;
    return t;
  }
  if (planar)
    f.allow_only({"position", "phi", "position_tolerance", "orientation_tolerance"});
  else
    f.allow_only({"position", "quaternion", "rpy", "position_tolerance", "orientation_tolerance"});
  t.position = read_point(f.required("position", "the tip's position " + point + " (m)"), planar);
  const std::optional<Eigen::Matrix3d> r = read_orientation(f, planar, angle_scale);
  if (r) {
    t.kind = GoalKind::Pose;
    t.orientation = *r;
    t.position_tolerance = 0.001;
  } else if (f.has("orientation_tolerance")) {
    f.optional("orientation_tolerance")
        .fail(std::string("an orientation (") + (planar ? "phi" : "quaternion or rpy") + ") beside it",
              "none");
  }
  if (f.has("position_tolerance")) t.position_tolerance = f.optional("position_tolerance").as_positive();
  if (f.has("orientation_tolerance"))
    t.orientation_tolerance = f.optional("orientation_tolerance").as_positive() * angle_scale;
  return t;
}

Goal read_goal(const Field& root, const VirtualArms& arms, double angle_scale) {
  const bool planar = arms.chain().is_planar();
  if (root.has("goal") && root.has("goals")) root.optional("goals").fail("either goal or goals, not both", "both");
  if (!root.has("goals")) {
    const Field f = root.required(
        "goal", planar ? "the goal [x, y] of the actual end-point" : "the goal [x, y, z] of the actual end-point");
    Goal goal({read_goal_target(f, arms, angle_scale)});
    validate(goal, arms, "goal");
    return goal;
  }
  const Field list = root.optional("goals");
  const size_t n = list.sequence_size(1);
  std::vector<GoalTarget> targets;
  for (size_t i = 0; i < n; ++i) targets.push_back(read_goal_target(list.at(i), arms, angle_scale));
  Goal goal(std::move(targets));
  validate(goal, arms, "goals");
  return goal;
}

}  // namespace varm::io
