#include "varm/io/write/collision_model.hpp"

namespace varm::io {

nlohmann::json collision_model_json(const SpatialScene& scene, const ArmInfo& info) {
  nlohmann::json left_out = nlohmann::json::array();
  for (const UrdfLeftOut& l : scene.left_out) left_out.push_back({{"link", l.link}, {"reason", l.reason}});
  nlohmann::json j = {{"geometry", scene.geometry}, {"left_out", left_out}, {"bare_segments", scene.bare_segments}};
  if (!scene.fitted_from.empty()) {  // a sphere model: what it covers, and how many spheres
    j["fitted_from"] = scene.fitted_from;
    j["spheres"] = scene.model.num_primitives();
  }
  nlohmann::json values = nlohmann::json::object();
  if (info.urdf)
    for (const UrdfJointValue& v : info.urdf->joint_values) values[v.name] = v.value;
  j["joint_values"] = values;
  return j;
}

}  // namespace varm::io
