#pragma once
// The limits and options of a timed trajectory (`varm plan --trajectory`,
// trajectory/time_parameterization.hpp): the top-level `limits:` block (or a
// MoveIt joint_limits.yaml it names), the URDF's <limit velocity>, and the
// `trajectory:` block. Keys and precedence: docs/FORMAT.md, "Trajectories".

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/io/read/model_io.hpp"
#include "varm/io/read/yaml_fields.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm::io {

struct Scenario;

/// One joint limit (velocity, acceleration or jerk) as the scenario gives it:
/// the smallest of its sources, and where that one stood (for messages).
struct JointLimitSource {
  double value = std::numeric_limits<double>::quiet_NaN();  ///< NaN: no source gives one
  std::string from;  ///< "limits.acceleration[3] (line 7)", "arm.urdf <limit velocity> of 'panda_joint3'", ...
};

/// Every joint's limits as read when the scenario is loaded (each value given
/// checked finite and > 0, the counts and joint names checked); what is
/// missing is an error only when a trajectory is asked for (timing_limits).
struct LimitsSection {
  bool present = false;  ///< the file has a `limits:` block (not null)
  /// m each: the smallest of the URDF's <limit velocity>, `limits.velocity` and
  /// the file's max_velocity (has_velocity_limits: true); acceleration and
  /// jerk the same without the URDF.
  std::vector<JointLimitSource> velocity, acceleration, jerk;
  std::string file;  ///< `limits.file` resolved against the scenario's folder; "" when absent
  /// The file's default_velocity_scaling_factor / default_acceleration_scaling_factor (1 when absent).
  double default_velocity_scaling = 1.0, default_acceleration_scaling = 1.0;
};

/// The `trajectory:` block: TimingOptions by MoveIt's and the names.
struct TrajectorySection {
  bool present = false;  ///< the file has a `trajectory:` block (not null)
  TimingOptions options;
  bool sets_velocity_scaling = false, sets_acceleration_scaling = false;  ///< the keys were given
};

/// Joint names of the arm as `limits.file` names them: the URDF's joint names,
/// or "joint1".."jointm" for a planar arm.
std::vector<std::string> limit_joint_names(const VirtualArms& arms, const ArmInfo& info);

/// `limits:` (undefined or null: none) of the arm: `velocity`, `acceleration`,
/// `jerk` (m numbers each, > 0) and `file` (a MoveIt joint_limits.yaml, a path
/// relative to `source`'s folder). Throws InputError naming "limits.<key>[k]
/// (line N)" or, inside the file, "limits.file: <path>: joint_limits.<joint>.<key>
/// (line N)"; an unknown joint name in the file is an error (the URDF's joints
/// off the chain, the fingers, are allowed and ignored). A file's limit above
/// the URDF's velocity is kept at the URDF's, with a warning in `warnings`.
/// Inline values of revolute joints are in the file's angle unit per second
/// (times `angle_scale`, Scenario::angle_scale); the file's are SI, as MoveIt's.
LimitsSection read_limits_section(const Field& limits, const VirtualArms& arms, const ArmInfo& info,
                                  const std::string& source, double angle_scale = 1.0,
                                  std::vector<std::string>* warnings = nullptr);

/// `trajectory:` (undefined or null: the defaults): `rate` (Hz, > 0),
/// `max_deviation` (rad, >= 0), `method` (time_optimal or trapezoid),
/// `max_velocity_scaling_factor` and `max_acceleration_scaling_factor` (in
/// (0, 1]). Throws InputError naming "trajectory.<key> (line N)".
TrajectorySection read_trajectory_section(const Field& trajectory);
/// `over` with the keys that `block` gives replaced (Python's trajectory={...}).
TrajectorySection read_trajectory_section(const Field& block, const TrajectorySection& over);

/// The limits of a trajectory of the scenario's arm. Throws InputError naming
/// "limits.velocity" or "limits.acceleration" (and the joint) when a joint has
/// none, "limits.jerk" when some joints have a jerk limit and others not.
TimingLimits timing_limits(const Scenario& scenario);
/// The scenario's `trajectory:` options, with the joint_limits.yaml's default
/// scaling factors where `trajectory:` sets none.
TimingOptions timing_options(const Scenario& scenario);
/// The same over a given trajectory section (Python's trajectory={...}).
TimingOptions timing_options(const Scenario& scenario, const TrajectorySection& section);

/// "time_optimal" or "trapezoid".
const char* timing_method_name(TimingMethod method);

}  // namespace varm::io
