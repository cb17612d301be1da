#pragma once
// A lower bound on the length of any collision-free end-point path between
// two points: in the plane, the shortest path of a point around the
// obstacles (a visibility graph over the obstacles' vertices, searched with
// Dijkstra); in space, the straight-line distance. The arm's reach, its other
// links and its link radius are ignored, which only shortens paths.
//  - A circle is replaced by its inscribed regular polygon (`circle_sides`
//    vertices on the circle): a path around it is never longer than one
//    around the circle.
//  - A segment or polyline (no thickness) is thickened by `thickness` to both
//    sides (mitred corners, capped ends), so that a path cannot slip through
//    one of its vertices. A path whose clearance from it exceeds
//    thickness / cos(half its sharpest turn) stays outside the thin polygon;
//    the final check's clearance (PathCheckOptions::resolution, 1 mm or more)
//    is far above the default 0.1 mm.
// A start or goal inside an obstacle gives the straight-line distance (no
// collision-free path exists; the bound stays finite and true). The search
// allocates (graph of the obstacles' vertices): call it once per run.
// The semantics are those of scripts/end_point_bound.py.


#include <Eigen/Core>

#include "varm/deadline.hpp"
#include "varm/geometry/obstacles.hpp"
#include "varm/model/virtual_arms.hpp"
#include "varm/planning/world.hpp"

namespace varm {

struct EndPointBoundOptions {
  int circle_sides = 64;     ///< >= 3: vertices of a circle's inscribed polygon
  double thickness = 1e-4;   ///< m, > 0: half width of a segment's or polyline's thin polygon
};

/// Throws InputError naming "bound.<name>" for a value out of range.
void validate(const EndPointBoundOptions& options);

/// In a planar world the bound from `from` to `to` around its obstacles (z
/// ignored); symmetric in `from` and `to`, >= |to - from|, equal to it when
/// the segment is free; infinity when the obstacles separate the two points.
/// In space the straight-line distance. Throws InputError for non-finite
/// points or bad options. When `deadline` passes, the search stops and
/// returns the distance it had settled last (or the straight line, if
/// longer): a lower bound still, only a weaker one.
double end_point_bound(const World& world, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                       const EndPointBoundOptions& options = {}, const Deadline& deadline = {});
/// From the end-point of the configuration `start` to `goal` (planar: z ignored).
double end_point_bound(const VirtualArms& arms, const World& world, const Eigen::VectorXd& start,
                       const Eigen::Vector3d& goal, const EndPointBoundOptions& options = {},
                       const Deadline& deadline = {});

}  // namespace varm
