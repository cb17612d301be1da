#include "varm/path_metrics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "varm/kinematics.hpp"
#include "varm/path_check.hpp"

namespace varm {

double joint_path_length(const std::vector<Eigen::VectorXd>& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

double end_point_piece_length(const VirtualArms& arms, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                              double spacing, KinematicsData& data, Eigen::VectorXd& q, double limit) {
  assert(spacing > 0);
  const int tip = arms.num_points() - 1;
  compute_positions(arms, a, data);
  Eigen::Vector2d last = data.points.col(tip).head<2>();
  double length = 0.0;
  const int samples = std::max(1, static_cast<int>(std::ceil(motion_bound(arms, a, b) / spacing)));
  for (int s = 1; s <= samples; ++s) {
    q = a + (b - a) * (static_cast<double>(s) / samples);
    compute_positions(arms, q, data);
    const Eigen::Vector2d p = data.points.col(tip).head<2>();
    length += (p - last).norm();
    last = p;
    if (length > limit) break;
  }
  return length;
}

double end_point_path_length(const VirtualArms& arms, const std::vector<Eigen::VectorXd>& path, double spacing) {
  assert(spacing > 0);
  if (path.size() < 2) return 0.0;
  KinematicsData data(arms);
  Eigen::VectorXd q(arms.dof());
  double length = 0.0;
  for (size_t w = 0; w + 1 < path.size(); ++w)
    length += end_point_piece_length(arms, path[w], path[w + 1], spacing, data, q);
  return length;
}

}  // namespace varm
