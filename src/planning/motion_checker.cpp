#include "varm/planning/motion_checker.hpp"

#include <limits>

namespace varm {

MotionChecker::MotionChecker(const VirtualArms& arms, const World& world, const PathCheckOptions& check,
                             const Deadline& deadline)
    : arms_(arms), world_(world), check_(check), deadline_(deadline), kin_(arms), data_(world), q_(arms.dof()) {}

double MotionChecker::clearance(const Eigen::VectorXd& q) {
  ++counters_.configurations;
  return configuration_clearance(arms_, world_, q, kin_, data_);
}

bool MotionChecker::motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  ++counters_.motions;
  if (deadline_.expired()) return false;
  const double cb = clearance(b);
  if (!valid_clearance(cb)) return false;
  const double ca = clearance(a);
  if (!valid_clearance(ca)) return false;
  return piece(a, ca, b);
}

bool MotionChecker::motion_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b,
                                 double* clearance_b) {
  ++counters_.motions;
  if (clearance_b) *clearance_b = -std::numeric_limits<double>::infinity();
  // Past the deadline every motion is invalid (check_piece stops at it too).
  if (!valid_clearance(clearance_a) || deadline_.expired()) return false;
  // check_piece's last sample is b itself: its end first, so that a motion
  // into an obstacle fails after one clearance.
  const double cb = clearance(b);
  if (clearance_b) *clearance_b = cb;
  if (!valid_clearance(cb)) return false;
  return piece(a, clearance_a, b);
}

bool MotionChecker::piece_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b) {
  ++counters_.motions;
  if (!valid_clearance(clearance_a) || deadline_.expired()) return false;
  return piece(a, clearance_a, b);
}

bool MotionChecker::piece(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b) {
  const PieceCheckResult p = check_piece(arms_, world_, a, b, clearance_a, check_, true, kin_, data_, q_, deadline_);
  counters_.configurations += p.checks;
  if (p.collision_free) ++counters_.motions_valid;
  return p.collision_free;
}

bool MotionChecker::inner_clear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& buffer) {
  for (const double s : {0.5, 0.25, 0.75}) {
    buffer = a + (b - a) * s;
    if (!(clearance(buffer) > 0.0)) return false;
  }
  return true;
}

}  // namespace varm
