#pragma once
// The timing's profile along a BlendedPath: phases of constant path
// acceleration s'' (the time_optimal.cpp and trapezoid.cpp results, sampled
// by time_parameterization.cpp). Internal to src/trajectory.

#include <vector>

#include <Eigen/Core>

#include "varm/trajectory/path_blend.hpp"

namespace varm::timing {

/// From t0 on: s(t) = s0 + v0 (t - t0) + a (t - t0)^2 / 2 + j (t - t0)^3 / 6 on
/// piece `piece`, until the next phase's t0 (the last: until the profile's
/// duration). j is 0 but in the jerk-limited baseline.
struct Phase {
  double t0 = 0.0, s0 = 0.0, v0 = 0.0, a = 0.0;
  int piece = 0;
  double j = 0.0;
};

struct Profile {
  std::vector<Phase> phases;
  double duration = 0.0;
};

/// Appends the fastest motion along a straight stretch [s0, s0 + length] of
/// piece `piece` from path speed^2 xa to xb (xa, xb <= vmax2, and each reachable
/// from the other within amax): accelerate at amax, cruise at sqrt(vmax2),
/// decelerate at amax. Returns its duration.
double append_line_phases(Profile& profile, int piece, double s0, double length, double xa, double xb,
                          double amax, double vmax2);

/// The path speed and acceleration bounds of a line piece of unit direction
/// `dir`: min_i v_i / |dir_i| and min_i a_i / |dir_i|.
void line_bounds(const Eigen::VectorXd& dir, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax, double& speed,
                 double& accel);

/// Appends the fastest rest-to-rest motion over [s0, s0 + length] of piece
/// `piece` within path speed vmax, acceleration amax and jerk jmax (an
/// S-curve: jerk +-jmax, then constant acceleration, then cruise, mirrored).
void append_scurve_phases(Profile& profile, int piece, double s0, double length, double vmax, double amax,
                          double jmax);

/// The baseline: rest at every waypoint, a trapezoid (or triangle) per
/// straight piece with all joints synchronized; with `jmax` (not empty) an
/// S-curve per piece within the jerk limits. `path` has no blends.
Profile trapezoid_profile(const BlendedPath& path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax,
                          const Eigen::VectorXd& jmax = {});

/// The time-optimal profile (time_optimal.cpp).
Profile time_optimal_profile(const BlendedPath& path, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax);

/// The time at which the profile reaches arc length s.
double time_at(const Profile& profile, double s);

}  // namespace varm::timing
