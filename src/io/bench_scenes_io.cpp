#include "varm/io/bench_scenes_io.hpp"

#include <yaml-cpp/yaml.h>

namespace varm::io {
namespace {

void xy(YAML::Emitter& e, const Eigen::Vector2d& p) {
  e << YAML::Flow << YAML::BeginSeq << p.x() << p.y() << YAML::EndSeq;
}

void points(YAML::Emitter& e, const Points2d& pts) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const auto& p : pts) xy(e, p);
  e << YAML::EndSeq;
}

}  // namespace

std::string bench_scene_yaml(const BenchScene& s, unsigned seed) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << s.name;
  e << YAML::Key << "description" << YAML::Value
    << "varm bench-scenes: family " + to_string(s.family) + ", seed " + std::to_string(seed);
  e << YAML::Key << "arm" << YAML::Value << YAML::BeginMap << YAML::Key << "planar" << YAML::Value << YAML::BeginMap
    << YAML::Key << "links" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "count" << YAML::Value
    << s.links << YAML::Key << "length" << YAML::Value << s.link_length << YAML::EndMap << YAML::EndMap
    << YAML::EndMap;
  e << YAML::Key << "points" << YAML::Value << YAML::BeginSeq;
  for (const PointSpec& p : s.points) {
    e << YAML::Flow << YAML::BeginMap;
    if (p.kind == PointSpec::Kind::Joint) e << YAML::Key << "joint" << YAML::Value << p.index;
    else e << YAML::Key << "link" << YAML::Value << p.index << YAML::Key << "at" << YAML::Value << p.at;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "task" << YAML::Value << YAML::Flow << YAML::BeginSeq << "x" << "y" << YAML::EndSeq;
  e << YAML::Key << "start" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index k = 0; k < s.start.size(); ++k) e << s.start[k];
  e << YAML::EndSeq;
  e << YAML::Key << "goal" << YAML::Value;
  xy(e, s.goal);
  e << YAML::Key << "obstacles" << YAML::Value << YAML::BeginSeq;
  for (const Obstacle& o : s.obstacles) {
    e << YAML::Flow << YAML::BeginMap << YAML::Key << to_string(o.kind) << YAML::Value;
    if (o.kind == ObstacleKind::Circle) {
      e << YAML::Flow << YAML::BeginMap << YAML::Key << "center" << YAML::Value;
      xy(e, o.points[0]);
      e << YAML::Key << "radius" << YAML::Value << o.radius << YAML::EndMap;
    } else {
      points(e, o.points);
    }
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace varm::io
