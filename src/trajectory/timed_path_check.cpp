#include "varm/trajectory/timed_path_check.hpp"

#include <algorithm>
#include <cmath>

#include "timing_steps.hpp"

namespace varm {

std::vector<Eigen::VectorXd> arc_check_points(const VirtualArms& arms, const World& world, const BlendedPath& path,
                                              int piece, double resolution) {
  const PathPiece& p = path.pieces()[piece];
  const int n = path.dim();
  // |q_k| <= |q_k(start)| + rho_k L on the arc and q_k varies by at most rho_k L:
  // motion_bound from qa to qb below bounds the motion along the whole arc.
  Eigen::VectorXd rho(n);
  for (int k = 0; k < n; ++k) rho[k] = std::hypot(p.x[k], p.y[k]);
  const Eigen::VectorXd qa = p.start.cwiseAbs() + rho * p.length;
  const Eigen::VectorXd qb = qa + rho * p.length;
  const double motion = motion_bound(arms, world, qa, qb);
  const double pieces = std::ceil(motion / (0.5 * resolution));
  const int count = static_cast<int>(std::clamp(pieces, 1.0, 1e7));
  std::vector<Eigen::VectorXd> points(count + 1, Eigen::VectorXd(n));
  for (int j = 0; j <= count; ++j) path.position(piece, p.s0 + p.length * j / count, points[j]);
  return points;
}

std::vector<Eigen::VectorXd> blended_check_polyline(const VirtualArms& arms, const World& world,
                                                    const BlendedPath& path, double resolution) {
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < static_cast<int>(path.pieces().size()); ++k) {
    const PathPiece& p = path.pieces()[k];
    if (p.kind == PathPiece::Kind::Line) {
      if (out.empty() || out.back() != p.start) out.push_back(p.start);
      out.push_back(p.end);
    } else {
      std::vector<Eigen::VectorXd> arc = arc_check_points(arms, world, path, k, resolution);
      if (!out.empty() && out.back() == arc.front()) arc.erase(arc.begin());
      out.insert(out.end(), arc.begin(), arc.end());
    }
  }
  return out;
}

TimingResult time_parameterize_checked(const VirtualArms& arms, const World& world,
                                       const std::vector<Eigen::VectorXd>& path, const TimingLimits& limits,
                                       const TimingOptions& options, const PathCheckOptions& check_options,
                                       PathCheckResult* check) {
  timing::validate_timing(path, limits, options);
  std::vector<int> index;
  const std::vector<Eigen::VectorXd> kept = timing::drop_repeated(path, index);
  const int corners = std::max<int>(static_cast<int>(kept.size()) - 2, 0);
  const double asked = options.method == TimingMethod::Trapezoid ? 0.0 : options.max_deviation;
  // check_path raises a smaller resolution to this one.
  const double resolution = std::max(check_options.resolution, min_check_resolution(arms));
  std::vector<double> deviation(corners, asked);
  std::vector<char> passed(corners, 0), shrunk(corners, 0), removed(corners, 0);
  for (;;) {
    const BlendedPath blended(kept, deviation);
    bool again = false;
    for (int k = 0; k < static_cast<int>(blended.pieces().size()); ++k) {
      const PathPiece& p = blended.pieces()[k];
      if (p.kind != PathPiece::Kind::Arc || passed[p.corner - 1]) continue;
      const int c = p.corner - 1;
      if (check_path(arms, world, arc_check_points(arms, world, blended, k, resolution), check_options)
              .collision_free) {
        passed[c] = 1;
        continue;
      }
      // Half the deviation it has (the halves of its pieces may have bounded it below the one asked).
      shrunk[c] = 1;
      deviation[c] = 0.5 * blended.deviation()[c];
      if (deviation[c] < asked / 1024) {
        deviation[c] = 0.0;
        removed[c] = 1;
      }
      again = true;
    }
    if (again) continue;
    TimingResult r;
    timing::time_blended(path, kept, index, blended, limits, options, r);
    r.blends_shrunk = static_cast<int>(std::count(shrunk.begin(), shrunk.end(), 1));
    r.blends_removed = static_cast<int>(std::count(removed.begin(), removed.end(), 1));
    if (check) *check = check_path(arms, world, blended_check_polyline(arms, world, blended, resolution), check_options);
    return r;
  }
}

}  // namespace varm
