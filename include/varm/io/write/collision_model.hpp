#pragma once
// A spatial arm's collision model in the result files (plan and simulate JSON).

#include <nlohmann/json.hpp>

#include "varm/io/read/model_io.hpp"
#include "varm/io/read/spatial_scene.hpp"

namespace varm::io {

/// `{"geometry", "left_out": [{"link", "reason"}], "bare_segments": [k],
/// "joint_values": {name: value}}`: the plan's and the simulation's JSON.
nlohmann::json collision_model_json(const SpatialScene& scene, const ArmInfo& info);

}  // namespace varm::io
