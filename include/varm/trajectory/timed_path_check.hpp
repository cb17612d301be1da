#pragma once
// Timing a planned path with its blends certified: every blended
// configuration is checked by the same exact path check as the plan
// (check_path of planning/world.hpp). A blend is a circular arc, not a
// straight piece: it is checked as a polyline of points on the arc, so close
// that the arm's points move at most half the check's resolution between two
// of them (the motion bound of the arc, below). A blend that fails is tried
// again with half its deviation, down to none (the corner's straight pieces,
// which the plan's check already passed).

#include <vector>

#include <Eigen/Core>

#include "varm/model/virtual_arms.hpp"
#include "varm/planning/path_check.hpp"
#include "varm/planning/world.hpp"
#include "varm/trajectory/path_blend.hpp"
#include "varm/trajectory/time_parameterization.hpp"

namespace varm {

/// Points on arc piece `piece` of `path` (its start, ..., its end): on the arc
/// between two consecutive ones the arm's points move by at most
/// `resolution` / 2. Why that certifies the arc: along q(theta) a point
/// moves by at most sum_k R_k |q_k'| per unit of s (motion_bound's R_k), and
/// |q_k'| <= rho_k (the joint's amplitude on the arc), so between two points
/// s apart by at most sum_k R_k rho_k s (R_k taken at |q_k| bounds over the
/// whole arc, for prismatic joints). check_path passes only when every point
/// has a clearance above the resolution; a configuration on the arc between
/// two of them is within m_a + m_b <= resolution / 2 of motion from them, and a
/// clearance changes by at most twice the motion: it stays above
/// resolution / 2 > 0.
std::vector<Eigen::VectorXd> arc_check_points(const VirtualArms& arms, const World& world, const BlendedPath& path,
                                              int piece, double resolution);

/// The whole blended path as check_path's polyline: the lines' ends and every
/// arc's arc_check_points.
std::vector<Eigen::VectorXd> blended_check_polyline(const VirtualArms& arms, const World& world,
                                                    const BlendedPath& path, double resolution);

/// time_parameterize with every blend checked: each blend's arc_check_points
/// pass check_path in `world` or its deviation is halved (TimingResult::
/// blends_shrunk) until it does or until it is below 1/1024 of the one asked,
/// then none (blends_removed: the trajectory stops at that corner). `check`
/// (optional): check_path of the final blended_check_polyline (its
/// first_bad_piece and nearest_at count pieces of that polyline); it fails
/// only if the input path itself does. Throws as time_parameterize.
TimingResult time_parameterize_checked(const VirtualArms& arms, const World& world,
                                       const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                                       const TimingOptions& options = {}, const PathCheckOptions& check_options = {},
                                       PathCheckResult* check = nullptr);

}  // namespace varm
