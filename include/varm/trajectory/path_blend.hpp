#pragma once
// The path of a timing: the waypoints' polyline made differentiable at its
// corners by circular blends (Kunz and Stilman, RSS 2012, Sec. "circular
// blends"): at a corner of turn angle alpha between the unit directions y1 in
// and y2 out, a circle of radius r tangent to both pieces, touching them at
// distance l = r tan(alpha / 2) from the corner. Its nearest point to the
// corner is d = r (1 / cos(alpha / 2) - 1) = l tan(alpha / 4) away, so a
// deviation bound picks l = d / tan(alpha / 4), limited to half of each
// adjacent piece (blends never overlap). The path is parameterized by its
// arc length s: q(s) on a line piece p + (s - s0) y, on a blend
// c + r (x cos(theta) + y1 sin(theta)), theta = (s - s0) / r in [0, alpha].

#include <vector>

#include <Eigen/Core>

namespace varm {

/// One piece of a blended path: a straight line or a circular arc.
struct PathPiece {
  enum class Kind { Line, Arc };
  Kind kind = Kind::Line;
  double s0 = 0.0;      ///< arc length at its start
  double length = 0.0;  ///< > 0
  /// The path comes to rest at its start: the direction jumps there (a corner
  /// without blend, a reversal) or it is the path's start.
  bool stop_before = false;
  /// Line: its start point and unit direction (end = start + length * dir).
  /// Arc: center, radius, and the unit vectors x (from the center to its
  /// start) and y (its start tangent, the incoming direction); angle = length / radius.
  Eigen::VectorXd start, dir, end;  ///< line (end: stored, the exact next waypoint when unblended)
  Eigen::VectorXd center, x, y;     ///< arc
  double radius = 0.0, angle = 0.0;  ///< arc
  int corner = -1;  ///< arc: the index (in the deduplicated waypoints) of its corner
};

/// The waypoints' polyline with circular blends of bounded deviation.
class BlendedPath {
 public:
  /// `waypoints`: at least one, consecutive ones distinct (time_parameterize
  /// drops repeated ones first); `deviation[i]` (rad, inf-norm, >= 0) bounds
  /// the distance of the blend at interior waypoint i + 1 from it (size
  /// waypoints - 2, or empty: no blends). Corners of 0 deviation, reversals
  /// and corners whose blend would be negligible (radius below 1e-9 of the
  /// pieces) are not blended: the path stops there.
  BlendedPath(const std::vector<Eigen::VectorXd>& waypoints, const std::vector<double>& deviation);

  int dim() const { return dim_; }
  double length() const { return length_; }
  const std::vector<PathPiece>& pieces() const { return pieces_; }
  /// The arc length at which the path passes each waypoint (nearest to it):
  /// a blended one at the middle of its blend.
  const std::vector<double>& waypoint_s() const { return waypoint_s_; }
  /// rad: per interior waypoint, the inf-norm distance from it to its blend
  /// (0: not blended); <= the deviation asked.
  const std::vector<double>& deviation() const { return deviation_; }

  /// The piece that holds s (the first one at a junction is the earlier piece).
  int piece_at(double s) const;
  /// q(s), q'(s), q''(s) on piece `piece` (s clamped to it). Allocates nothing
  /// when the outputs have dim() entries.
  void evaluate(int piece, double s, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> dq,
                Eigen::Ref<Eigen::VectorXd> ddq) const;
  void position(int piece, double s, Eigen::Ref<Eigen::VectorXd> q) const;

 private:
  int dim_ = 0;
  double length_ = 0.0;
  std::vector<PathPiece> pieces_;
  std::vector<double> waypoint_s_;
  std::vector<double> deviation_;
};

}  // namespace varm
