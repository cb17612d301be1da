#include "varm/io/read/obstacles_io.hpp"

#include <algorithm>

#include "varm/input_limits.hpp"
#include "varm/io/read/motion_io.hpp"

namespace varm::io {
namespace {

Points2d read_points2d(const Field& f, size_t min_size, const std::string& what) {
  if (!f.is_sequence() || f.node.size() < min_size) f.fail(what, f.describe());
  if (f.node.size() > kMaxObstacleVertices)
    f.fail("at most " + std::to_string(kMaxObstacleVertices) + " vertices", "a list of " + std::to_string(f.node.size()));
  Points2d out;
  for (size_t i = 0; i < f.node.size(); ++i) out.emplace_back(f.at(i).as_vector(2));
  return out;
}

// `moving`: a circle's mapping may hold `velocity` or `path`, and an item of
// a list kind (polygon, segment, polyline) may hold one of them beside it.
Obstacle read_one(const Field& item, bool moving) {
  static const char* const kExpected = "one of {circle: ...}, {polygon: ...}, {segment: ...}, {polyline: ...}";
  if (!item.is_map()) item.fail(kExpected, item.describe());
  if (moving)
    item.allow_only({"circle", "polygon", "segment", "polyline", "velocity", "path"});
  else
    item.allow_only({"circle", "polygon", "segment", "polyline"});
  const size_t beside = (item.has("velocity") ? 1 : 0) + (item.has("path") ? 1 : 0);
  if (item.node.size() != 1 + beside) item.fail(kExpected, item.describe());
  if (beside > 0 && item.has("circle")) {
    const Field m = item.optional(item.has("velocity") ? "velocity" : "path");
    m.fail("a circle's motion inside its mapping ({circle: {center, radius, velocity | path}})", "it beside the circle");
  }
  if (item.has("circle")) {
    const Field c = item.optional("circle");
    if (moving)
      c.allow_only({"center", "radius", "velocity", "path"});
    else
      c.allow_only({"center", "radius"});
    return Obstacle::circle(c.required("center", "the center [x, y]").as_vector(2),
                            c.required("radius", "a positive radius in metres").as_positive());
  }
  if (item.has("polygon"))
    return Obstacle::polygon(read_points2d(item.optional("polygon"), 3, "a list of at least 3 vertices [x, y]"));
  if (item.has("segment")) {
    const Field s = item.optional("segment");
    if (!s.is_sequence() || s.node.size() != 2) s.fail("two end-points [[x, y], [x, y]]", s.describe());
    const Points2d p = read_points2d(s, 2, "two end-points [[x, y], [x, y]]");
    return Obstacle::segment(p[0], p[1]);
  }
  return Obstacle::polyline(read_points2d(item.optional("polyline"), 2, "a list of at least 2 vertices [x, y]"));
}

}  // namespace

namespace {

Obstacles obstacles_io_read(const Field& obstacles, ObstacleMotions* motions) {
  if (!obstacles.node.IsDefined() || obstacles.node.IsNull()) return Obstacles();
  if (!obstacles.is_sequence()) obstacles.fail("a list of obstacles", obstacles.describe());
  // parse_document counted these already; aliases (*name) can repeat a node
  // without repeating its text, so the document as built is counted again.
  if (obstacles.node.size() > kMaxObstacles)
    obstacles.fail("at most " + std::to_string(kMaxObstacles) + " obstacles",
                   "a list of " + std::to_string(obstacles.node.size()));
  std::vector<Obstacle> all;
  std::vector<ObstacleMotion> moves;
  size_t vertices = 0;
  for (size_t i = 0; i < obstacles.node.size(); ++i) {
    const Field item = obstacles.at(i);
    Obstacle o = read_one(item, motions != nullptr);
    if (motions) {
      moves.push_back(read_obstacle_motion(item.has("circle") ? item.optional("circle") : item, 2));
      // A path puts the reference point (a circle's centre, else the vertex
      // centroid) where the path is at t = 0.
      if (moves.back().kind == MotionKind::Path) {
        const Eigen::Vector3d d = moves.back().positions.front() - reference_point(o);
        for (Eigen::Vector2d& p : o.points) p += d.head<2>();
      }
    }
    vertices += o.points.size();
    if (vertices > kMaxTotalVertices)
      item.fail("at most " + std::to_string(kMaxTotalVertices) + " vertices in all obstacles",
                std::to_string(vertices) + " up to this one");
    // The geometric checks of the core, with the item's path and line.
    try {
      Obstacles single({o});
    } catch (const InputError& e) {
      const std::string prefix = "obstacles[1]";
      const std::string field = e.field(), msg = e.what();
      const std::string part = field.substr(prefix.size());
      const size_t dot = part.find('.', 1);
      const Field kind = item.optional(part.substr(1, dot == std::string::npos ? std::string::npos : dot - 1));
      throw InputError::about(item.path + part, item.path + part + kind.where() + msg.substr(field.size()));
    }
    all.push_back(std::move(o));
  }
  if (motions) *motions = ObstacleMotions(std::move(moves));
  return Obstacles(std::move(all));
}

}  // namespace

Obstacles read_obstacles(const Field& obstacles) { return obstacles_io_read(obstacles, nullptr); }

Obstacles read_obstacles_and_motions(const Field& obstacles, ObstacleMotions& motions) {
  return obstacles_io_read(obstacles, &motions);
}

}  // namespace varm::io
