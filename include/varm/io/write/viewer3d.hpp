#pragma once
// The 3D viewer: one HTML file, working offline, that animates a spatial
// arm's motion with three.js (third_party/three, embedded with its licence):
// the arm's collision primitives, the obstacles, every point's trace, start
// and goal; play/pause, a time slider, orbit and zoom, z up.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "varm/geometry/arm_collision.hpp"
#include "varm/geometry/obstacle_motion.hpp"
#include "varm/geometry/shapes.hpp"
#include "varm/model/virtual_arms.hpp"

namespace varm::io {

struct Viewer3dInput {
  std::string title;                         ///< shown in the page
  const VirtualArms* arms = nullptr;         ///< a spatial arm (task [x, y, z])
  const ArmCollisionModel* model = nullptr;  ///< its collision primitives (capsules / spheres per link)
  const Shapes* shapes = nullptr;            ///< the obstacles (nullptr: none), where they are at t = 0
  /// The obstacles' motions (nullptr or all still: they stay): each moving
  /// one is drawn where its motion puts it at each frame's time (`times`
  /// required then).
  const ObstacleMotions* motions = nullptr;
  std::vector<Eigen::VectorXd> path;         ///< joint values per frame, from the start (>= 1)
  std::vector<double> times;                 ///< s per frame, same size as path; empty: evenly spaced (steps)
  std::optional<Eigen::Vector3d> goal;       ///< the end-point goal, drawn as a marker
  std::string status;                        ///< e.g. "reached", shown in the overlay
};

/// The page. Forward kinematics (compute_positions, place_primitives) per
/// frame; the numbers (m, rounded to 1e-4) embedded as JSON in the element
/// <script type="application/json" id="varm-data">: the primitives' ends per
/// animation frame (at most kViewerMaxFrames, evenly picked, first and last
/// kept), every point's trace over all frames, start, goal and obstacles.
/// Throws InputError for no arm or model, a model of another chain, an empty
/// path, a configuration of the wrong size or not finite, times of another
/// size, not finite or decreasing, a goal not finite, moving obstacles
/// without times. A moving obstacle has "offsets": its displacement
/// (m, rounded to 1e-4) at every animation frame.
std::string viewer3d_html(const Viewer3dInput& in);

/// The most animation frames a page holds.
inline constexpr int kViewerMaxFrames = 600;

}  // namespace varm::io
