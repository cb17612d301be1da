#pragma once
// `varm srdf`: the SRDF of a URDF arm, its disable_collisions found by
// sampling (planning/self_collision_pairs.hpp) on the collision model that
// `varm plan` would build from the same `arm:` block (io/read/spatial_scene.hpp).

#include <string>

#include "varm/io/read/yaml_fields.hpp"
#include "varm/planning/self_collision_pairs.hpp"

namespace varm::io {

struct SrdfRun {
  std::string text;        ///< the SRDF document
  SelfPairsResult pairs;   ///< chain-link pairs (0 = base)
  std::string geometry;    ///< "urdf", "link_radius" or "segments" (SpatialScene::geometry)
};

/// Reads `arm:` (a URDF arm; other keys of a scenario are allowed and not
/// read; `arm.srdf` and `arm.ignore_self_pairs` play no part) from `root`
/// and samples with `options`. `command` is recorded in the SRDF's comment.
/// The group (a chain from base_link to tip_link) is named `group`, or, when
/// empty, "<robot>_arm" after the URDF's <robot name> ("panda_arm", as
/// MoveIt's Panda configuration names it). InputError for a planar arm or bad
/// options.
SrdfRun generate_srdf(const Field& root, const std::string& source, const SelfPairSampling& options,
                      const std::string& command, const std::string& group = "");

}  // namespace varm::io
