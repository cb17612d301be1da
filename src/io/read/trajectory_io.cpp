#include "varm/io/read/trajectory_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"

namespace varm::io {
namespace {

// "2.175 rad/s": a limit and its unit, for warnings.
std::string tl_with_unit(double v, JointType type, const char* per) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.6g %s/%s", v, type == JointType::Prismatic ? "m" : "rad", per);
  return buf;
}

// Runs `f`; an InputError inside the joint_limits file comes back prefixed by
// "limits.file: PATH: " (the field it names kept, as moveit problems do).
template <class F>
void tl_in_file(const Field& file, const std::string& path, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    const std::string head = file.path + file.where() + (path.empty() ? "" : ": " + path);
    throw InputError::about(file.path + (e.field().empty() ? "" : ": " + e.field()), head + ": " + e.what());
  }
}

// Keeps `value` from `from` when it is below what `limit` holds (or it holds none).
void tl_take_smaller(JointLimitSource& limit, double value, const std::string& from) {
  if (std::isnan(limit.value) || value < limit.value) limit = {value, from};
}

// `limits.<key>`: m numbers > 0 (times `scale` on revolute joints).
void tl_read_inline(const Field& list, const VirtualArms& arms, double scale, std::vector<JointLimitSource>& out) {
  const int m = arms.dof();
  if (!list.is_sequence() || static_cast<int>(list.node.size()) != m)
    list.fail(std::to_string(m) + " numbers > 0 (one per joint)", list.describe());
  for (int k = 0; k < m; ++k) {
    const Field f = list.at(static_cast<size_t>(k));
    const double v = f.as_double();
    if (!(v > 0)) f.fail("a number > 0", format_number(v));
    const double s = arms.chain().link(k).joint == JointType::Revolute ? scale : 1.0;
    tl_take_smaller(out[static_cast<size_t>(k)], v * s, f.path + f.where());
  }
}

// A scaling factor of MoveIt's: in (0, 1].
double tl_read_scaling(const Field& f) {
  const double v = f.as_double();
  if (!(v > 0 && v <= 1)) f.fail("a number in (0, 1]", format_number(v));
  return v;
}

// MoveIt's joint_limits.yaml: {default_velocity_scaling_factor,
// default_acceleration_scaling_factor, joint_limits: {NAME: {has_velocity_limits,
// max_velocity, has_acceleration_limits, max_acceleration, has_jerk_limits,
// max_jerk, (position and effort keys, ignored: the URDF's hold)}}}.
void tl_read_file(const Field& root, const std::string& shown, const VirtualArms& arms, const ArmInfo& info,
                  LimitsSection& out) {
  if (!root.is_map()) root.fail("a MoveIt joint_limits.yaml (a mapping with joint_limits:)", root.describe());
  root.allow_only({"joint_limits", "default_velocity_scaling_factor", "default_acceleration_scaling_factor"});
  if (root.has("default_velocity_scaling_factor"))
    out.default_velocity_scaling = tl_read_scaling(root.optional("default_velocity_scaling_factor"));
  if (root.has("default_acceleration_scaling_factor"))
    out.default_acceleration_scaling = tl_read_scaling(root.optional("default_acceleration_scaling_factor"));
  const Field joints = root.required("joint_limits", "a mapping: joint name -> its limits");
  if (!joints.is_map()) joints.fail("a mapping: joint name -> its limits", joints.describe());
  const std::vector<std::string> names = limit_joint_names(arms, info);
  std::vector<std::string> known = names;  // the chain's, then the joints off it (ignored)
  if (info.urdf)
    for (const UrdfJointValue& v : info.urdf->joint_values) known.push_back(v.name);
  std::vector<std::string> seen;
  for (const auto& kv : joints.node) {
    const std::string name = kv.first.Scalar();
    const Field j{kv.second, joints.path.empty() ? name : joints.path + "." + name};
    if (std::find(seen.begin(), seen.end(), name) != seen.end())
      Field{kv.first, j.path}.fail("each joint once", "'" + name + "' repeated");
    seen.push_back(name);
    size_t k = 0;
    while (k < names.size() && names[k] != name) ++k;
    bool off_chain = false;
    for (size_t i = names.size(); i < known.size(); ++i) off_chain = off_chain || known[i] == name;
    if (k == names.size() && !off_chain) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      Field key{kv.first, j.path};
      key.fail("a joint of the arm (" + list + ")", "'" + name + "'" + did_you_mean(name, known));
    }
    if (!j.is_map()) j.fail("a mapping of the joint's limits (has_velocity_limits, max_velocity, ...)", j.describe());
    j.allow_only({"has_position_limits", "min_position", "max_position", "has_velocity_limits", "max_velocity",
                  "has_acceleration_limits", "max_acceleration", "has_jerk_limits", "max_jerk", "has_effort_limits",
                  "max_effort"});
    for (const char* ignored : {"min_position", "max_position", "max_effort"})
      if (j.has(ignored)) j.optional(ignored).as_double();
    for (const char* ignored : {"has_position_limits", "has_effort_limits"})
      if (j.has(ignored)) j.optional(ignored).as_bool();
    if (off_chain) continue;
    // has_X_limits: true takes max_X (> 0); false ignores it; absent: max_X counts when given.
    auto take = [&](const char* has, const char* max, std::vector<JointLimitSource>& limits) {
      const bool given = j.has(has) ? j.optional(has).as_bool() : j.has(max);
      if (!given) {
        if (j.has(max)) j.optional(max).as_double();
        return;
      }
      const Field f = j.required(max, std::string("a number > 0 (") + has + " is true)");
      const double v = f.as_double();
      if (!(v > 0)) f.fail(std::string("a number > 0 (") + has + " is true)", format_number(v));
      tl_take_smaller(limits[k], v, shown + ": " + f.path + f.where());
    };
    take("has_velocity_limits", "max_velocity", out.velocity);
    take("has_acceleration_limits", "max_acceleration", out.acceleration);
    take("has_jerk_limits", "max_jerk", out.jerk);
  }
}

}  // namespace

std::vector<std::string> limit_joint_names(const VirtualArms& arms, const ArmInfo& info) {
  if (info.urdf) return info.urdf->joint_names;
  std::vector<std::string> names;
  for (int k = 1; k <= arms.dof(); ++k) names.push_back("joint" + std::to_string(k));
  return names;
}

LimitsSection read_limits_section(const Field& limits, const VirtualArms& arms, const ArmInfo& info,
                                  const std::string& source, double angle_scale, std::vector<std::string>* warnings) {
  const int m = arms.dof();
  LimitsSection out;
  out.velocity.assign(static_cast<size_t>(m), {});
  out.acceleration.assign(static_cast<size_t>(m), {});
  out.jerk.assign(static_cast<size_t>(m), {});
  // The URDF's <limit velocity> (a chain's own on other arms): what `limits:` may only tighten.
  const std::vector<std::string> names = limit_joint_names(arms, info);
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    const double v = info.urdf ? info.urdf->velocity_limits[i]
                     : arms.chain().link(k).limits ? arms.chain().link(k).limits->velocity
                                                   : std::numeric_limits<double>::infinity();
    if (std::isfinite(v) && v > 0)
      out.velocity[i] = {v, info.urdf ? "arm.urdf <limit velocity> of '" + names[i] + "'" : "arm.limits"};
  }
  out.present = limits.node.IsDefined() && !limits.node.IsNull();
  if (!out.present) return out;
  if (!limits.is_map())
    limits.fail("a mapping {velocity: [...], acceleration: [...], jerk: [...], file: joint_limits.yaml}",
                limits.describe());
  limits.allow_only({"velocity", "acceleration", "jerk", "file"});
  const std::vector<JointLimitSource> robot = out.velocity;
  if (limits.has("velocity")) tl_read_inline(limits.optional("velocity"), arms, angle_scale, out.velocity);
  if (limits.has("acceleration")) tl_read_inline(limits.optional("acceleration"), arms, angle_scale, out.acceleration);
  if (limits.has("jerk")) tl_read_inline(limits.optional("jerk"), arms, angle_scale, out.jerk);
  if (limits.has("file")) {
    const Field file = limits.optional("file");
    const std::string written = file.as_string();
    if (written.empty()) file.fail("the path of a MoveIt joint_limits.yaml", "an empty string");
    out.file = resolve_path(source_directory(source), written);
    Field doc;
    tl_in_file(file, "", [&] { doc = load_document(out.file); });
    tl_in_file(file, out.file, [&] {
      LimitsSection read;
      read.velocity.assign(static_cast<size_t>(m), {});
      read.acceleration.assign(static_cast<size_t>(m), {});
      read.jerk.assign(static_cast<size_t>(m), {});
      tl_read_file(doc, out.file, arms, info, read);
      out.default_velocity_scaling = read.default_velocity_scaling;
      out.default_acceleration_scaling = read.default_acceleration_scaling;
      for (size_t i = 0; i < static_cast<size_t>(m); ++i) {
        if (!std::isnan(read.velocity[i].value)) tl_take_smaller(out.velocity[i], read.velocity[i].value, read.velocity[i].from);
        if (!std::isnan(read.acceleration[i].value))
          tl_take_smaller(out.acceleration[i], read.acceleration[i].value, read.acceleration[i].from);
        if (!std::isnan(read.jerk[i].value)) tl_take_smaller(out.jerk[i], read.jerk[i].value, read.jerk[i].from);
        // A velocity above the robot's own: the robot's kept, and said.
        if (warnings && !std::isnan(robot[i].value) && read.velocity[i].value > robot[i].value)
          warnings->push_back(read.velocity[i].from + ": a velocity limit of " +
                              tl_with_unit(read.velocity[i].value, arms.chain().link(static_cast<int>(i)).joint, "s") +
                              " is above " + robot[i].from + " (" +
                              tl_with_unit(robot[i].value, arms.chain().link(static_cast<int>(i)).joint, "s") +
                              "): the smaller is used");
      }
    });
  }
  // The same for limits.velocity.
  if (warnings && limits.has("velocity"))
    for (int k = 0; k < m; ++k) {
      const Field f = limits.optional("velocity").at(static_cast<size_t>(k));
      const double scale = arms.chain().link(k).joint == JointType::Revolute ? angle_scale : 1.0;
      const double v = f.as_double() * scale;
      const JointLimitSource& r = robot[static_cast<size_t>(k)];
      if (!std::isnan(r.value) && v > r.value)
        warnings->push_back(f.path + f.where() + ": a velocity limit of " +
                            tl_with_unit(v, arms.chain().link(k).joint, "s") + " is above " + r.from + " (" +
                            tl_with_unit(r.value, arms.chain().link(k).joint, "s") + "): the smaller is used");
    }
  return out;
}

TrajectorySection read_trajectory_section(const Field& block, const TrajectorySection& over) {
  TrajectorySection out = over;
  if (!block.node.IsDefined() || block.node.IsNull()) return out;
  if (!block.is_map())
    block.fail("a mapping {rate, max_deviation, method, max_velocity_scaling_factor, max_acceleration_scaling_factor}",
               block.describe());
  out.present = true;
  block.allow_only({"rate", "max_deviation", "method", "max_velocity_scaling_factor", "max_acceleration_scaling_factor"});
  TimingOptions& o = out.options;
  if (block.has("rate")) {
    const Field f = block.optional("rate");
    o.rate = f.as_double();
    if (!(o.rate > 0)) f.fail("a number of samples per second > 0", format_number(o.rate));
  }
  if (block.has("max_deviation")) {
    const Field f = block.optional("max_deviation");
    o.max_deviation = f.as_double();
    if (!(o.max_deviation >= 0)) f.fail("a number >= 0 (rad; 0: no blends)", format_number(o.max_deviation));
  }
  if (block.has("method")) {
    const std::string method =
        block.optional("method").as_choice({"time_optimal", "trapezoid"}, "time_optimal or trapezoid");
    o.method = method == "trapezoid" ? TimingMethod::Trapezoid : TimingMethod::TimeOptimal;
  }
  if (block.has("max_velocity_scaling_factor")) {
    o.velocity_scaling = tl_read_scaling(block.optional("max_velocity_scaling_factor"));
    out.sets_velocity_scaling = true;
  }
  if (block.has("max_acceleration_scaling_factor")) {
    o.acceleration_scaling = tl_read_scaling(block.optional("max_acceleration_scaling_factor"));
    out.sets_acceleration_scaling = true;
  }
  return out;
}

TrajectorySection read_trajectory_section(const Field& block) { return read_trajectory_section(block, {}); }

TimingLimits timing_limits(const Scenario& s) {
  const int m = s.arms.dof();
  const LimitsSection& l = s.limits;
  const std::vector<std::string> names = limit_joint_names(s.arms, s.arm_info);
  auto joint = [&](int k) {
    return "joint " + std::to_string(k + 1) + (s.arm_info.urdf ? " ('" + names[static_cast<size_t>(k)] + "')" : "");
  };
  const std::string file_hint = s.arm_info.urdf ? ", or a MoveIt joint_limits.yaml as limits.file" : "";
  TimingLimits out;
  out.velocity.resize(m);
  out.acceleration.resize(m);
  for (int k = 0; k < m; ++k) {
    const size_t i = static_cast<size_t>(k);
    if (std::isnan(l.velocity.at(i).value))
      throw InputError("limits.velocity",
                       "a velocity limit for every joint (" +
                           std::string(s.arm_info.urdf ? "the URDF's <limit velocity>, " : "") +
                           "limits.velocity: [one per joint]" + file_hint + ")",
                       "none for " + joint(k));
    if (std::isnan(l.acceleration.at(i).value))
      throw InputError("limits.acceleration",
                       "an acceleration limit for every joint (limits.acceleration: [one per joint]" + file_hint + ")",
                       "none for " + joint(k));
    out.velocity[k] = l.velocity[i].value;
    out.acceleration[k] = l.acceleration[i].value;
  }
  int with_jerk = 0;
  for (const JointLimitSource& j : l.jerk) with_jerk += std::isnan(j.value) ? 0 : 1;
  if (with_jerk > 0 && with_jerk < m)
    for (int k = 0; k < m; ++k)
      if (std::isnan(l.jerk[static_cast<size_t>(k)].value))
        throw InputError("limits.jerk", "a jerk limit for every joint or for none", "none for " + joint(k));
  if (with_jerk == m) {
    out.jerk.resize(m);
    for (int k = 0; k < m; ++k) out.jerk[k] = l.jerk[static_cast<size_t>(k)].value;
  }
  return out;
}

TimingOptions timing_options(const Scenario& s, const TrajectorySection& t) {
  TimingOptions o = t.options;
  if (!t.sets_velocity_scaling) o.velocity_scaling = s.limits.default_velocity_scaling;
  if (!t.sets_acceleration_scaling) o.acceleration_scaling = s.limits.default_acceleration_scaling;
  return o;
}

TimingOptions timing_options(const Scenario& s) { return timing_options(s, s.trajectory); }

const char* timing_method_name(TimingMethod method) {
  return method == TimingMethod::Trapezoid ? "trapezoid" : "time_optimal";
}

}  // namespace varm::io
