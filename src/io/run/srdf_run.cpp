#include "varm/io/write/srdf_writer.hpp"
#include "varm/io/run/srdf_run.hpp"

#include <utility>

#include "varm/io/read/model_io.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/io/read/srdf.hpp"

namespace varm::io {

SrdfRun generate_srdf(const Field& root, const std::string& source, const SelfPairSampling& options,
                      const std::string& command, const std::string& group) {
  if (!root.is_map()) root.fail("a mapping with an 'arm:' block", root.describe());
  root.allow_only({"name", "description", "angles", "arm", "points", "task", "start", "goal", "obstacles",
                   "planner", "simulation"});
  const double angle_scale = read_angle_unit(root);
  const Field arm = root.required("arm", "a URDF arm {urdf: FILE, ...}");
  ArmInfo info;
  Chain chain = read_arm(arm, angle_scale, source, &info);
  if (!info.urdf) arm.fail("a URDF arm {urdf: FILE, ...} (an SRDF names URDF links)", "a planar arm");
  const int m = chain.dof();
  info.ignore_self_pairs.clear();  // sampled from scratch, as MSA does
  Scenario scenario{source, "", VirtualArms(std::move(chain), {}, Task::spatial_xyz()), Eigen::VectorXd::Zero(m),
                    Eigen::Vector2d::Zero(), Eigen::Vector3d::Zero(), {}, {}, {}, {}, {}, {}, {},
                    angle_scale, {}, info, {}, {}, {}, {}, {}};
  const SpatialScene scene = read_spatial_scene(scenario);
  const std::vector<LinkPrimitive> base =
      scene.geometry == "urdf" ? urdf_base_primitives(*info.urdf) : std::vector<LinkPrimitive>{};
  SrdfRun run;
  run.geometry = scene.geometry;
  run.pairs = find_disabled_pairs(scenario.arms, scene.model, base, options);
  const std::string comment =
      "Written by `" + command + "`: " + std::to_string(options.samples) + " random configurations, seed " +
      std::to_string(options.seed) + ", geometry " + scene.geometry +
      ".\n     The reasons, as the MoveIt Setup Assistant's: Adjacent, the links meet at a joint;\n"
      "     Default, in collision at the default configuration; Always, in collision in more than " +
      std::to_string(static_cast<int>(options.always_fraction * 100 + 0.5)) + "%\n     of a round of " +
      std::to_string(options.always_round) +
      " random configurations; Never, in collision in none of them.\n"
      "     Regenerate it after any change of the URDF's collision geometry.";
  run.text = write_srdf(*info.urdf, run.pairs, group.empty() ? info.urdf->robot + "_arm" : group, comment);
  return run;
}

}  // namespace varm::io
