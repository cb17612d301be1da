#include "varm/io/scenario.hpp"

#include "varm/io/model_io.hpp"

namespace varm::io {

Scenario read_scenario(const Field& root, const std::string& source) {
  root.allow_only({"name", "description", "arm", "points", "task", "start", "goal", "obstacles",
                   "planner", "simulation"});
  VirtualArms arms = read_virtual_arms(root);
  const int m = arms.dof();
  Scenario s{source, "", std::move(arms), {}, Eigen::Vector2d::Zero(), root.optional("obstacles"),
             root.optional("planner"), root.optional("simulation"), root};
  if (root.has("name")) s.name = root.optional("name").as_string();
  if (root.has("description")) root.optional("description").as_string();
  if (s.name.empty()) {
    const size_t slash = source.find_last_of('/');
    std::string stem = slash == std::string::npos ? source : source.substr(slash + 1);
    const size_t dot = stem.find_last_of('.');
    if (dot != std::string::npos && dot > 0) stem = stem.substr(0, dot);
    s.name = stem;
  }
  const Field start = root.required("start", std::to_string(m) + " initial joint angles");
  if (!start.is_sequence() || static_cast<int>(start.node.size()) != m)
    start.fail(std::to_string(m) + " joint angles (one per joint)", start.describe());
  s.start = start.as_vector(m);
  for (int k = 0; k < m; ++k) {
    const LinkSpec& l = s.arms.chain().link(k);
    if (l.limits && (s.start[k] < l.limits->lower || s.start[k] > l.limits->upper))
      start.at(static_cast<size_t>(k))
          .fail("a value within joint " + std::to_string(k + 1) + "'s limits [" +
                    format_number(l.limits->lower) + ", " + format_number(l.limits->upper) + "]",
                format_number(s.start[k]));
  }
  s.goal = root.required("goal", "the goal [x, y] of the actual end-point").as_vector(2);
  return s;
}

Scenario load_scenario(const std::string& path) {
  return read_scenario(load_document(path), path);
}

}  // namespace varm::io
