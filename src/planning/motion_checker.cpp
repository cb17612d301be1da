#include "varm/planning/motion_checker.hpp"

#include <cmath>
#include <limits>

namespace varm {

MotionChecker::MotionChecker(const VirtualArms& arms, const World& world, const PathCheckOptions& check,
                             const Deadline& deadline, bool fast)
    : arms_(arms), world_(world), check_(check), deadline_(deadline), kin_(arms), data_(world), q_(arms.dof()) {
  if (!fast || !world.spatial() || world.sphere_model() == nullptr) return;
  SphereCheckOptions o;
  o.margin = check_.resolution + kFastMotionStep;
  o.motion_step = kFastMotionStep;
  try {
    auto c = std::make_unique<const SphereChecker>(arms.chain(), *world.sphere_model(), world.shapes(), o);
    // A mesh among the shapes is only its box to the spheres: too coarse to answer first.
    if (c->supported()) {
      fast_ = std::move(c);
      o.margin = check_.resolution + kCoarseMotionStep;
      o.motion_step = kCoarseMotionStep;
      coarse_ = std::make_unique<const SphereChecker>(arms.chain(), *world.sphere_model(), world.shapes(), o);
      o.margin = check_.resolution + kNearMotionStep;
      o.motion_step = kNearMotionStep;
      near_ = std::make_unique<const SphereChecker>(arms.chain(), *world.sphere_model(), world.shapes(), o);
    }
  } catch (const InputError&) {
    // More spheres than the kernel takes: the exact checks alone.
  }
}

MotionChecker::~MotionChecker() = default;

double MotionChecker::clearance(const Eigen::VectorXd& q) {
  ++counters_.configurations;
  return configuration_clearance(arms_, world_, q, kin_, data_);
}

bool MotionChecker::valid(const Eigen::VectorXd& q) {
  if (fast_ && fast_->valid(q)) {
    ++counters_.fast_configurations;
    return true;
  }
  return clearance(q) > check_.resolution;
}

double MotionChecker::screened_clearance(const Eigen::VectorXd& q) {
  if (fast_ && fast_->valid(q)) {
    ++counters_.fast_configurations;
    return std::numeric_limits<double>::quiet_NaN();
  }
  return clearance(q);
}

bool MotionChecker::motion_valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return motion_valid(a, std::numeric_limits<double>::quiet_NaN(), b, nullptr, false);
}

bool MotionChecker::motion_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b,
                                 double* clearance_b) {
  return motion_valid(a, clearance_a, b, clearance_b, true);
}

bool MotionChecker::motion_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b,
                                 double* clearance_b, bool a_checked) {
  ++counters_.motions;
  if (clearance_b) *clearance_b = -std::numeric_limits<double>::infinity();
  // Past the deadline every motion is invalid (check_piece stops at it too).
  if (deadline_.expired()) return false;
  if (a_checked && !valid_clearance(clearance_a)) return false;
  const bool b_fast = fast_ && fast_->valid(b);
  if (b_fast && ((a_checked && std::isnan(clearance_a)) || fast_->valid(a))) {
    // Both ends clear for the spheres: their motion check decides.
    ++counters_.fast_motions;
    if (!fast_motion(a, b)) return false;
    if (clearance_b) *clearance_b = std::numeric_limits<double>::quiet_NaN();
    ++counters_.motions_valid;
    return true;
  }
  // check_piece's last sample is b itself: its end first, so that a motion
  // into an obstacle fails after one clearance.
  const double cb = clearance(b);
  if (clearance_b) *clearance_b = cb;
  if (!(cb > check_.resolution)) return false;
  double ca = clearance_a;
  if (std::isnan(ca)) {
    ca = clearance(a);
    if (!(ca > check_.resolution)) return false;
  }
  if (!b_fast) {
    const int near = near_motion(a, b);
    if (near >= 0) return near == 1;
  }
  return piece(a, ca, b, b_fast);
}

int MotionChecker::near_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  // Its margin is resolution + its step: what it accepts check_piece accepts
  // (sphere_check.hpp), as the fine check's; it refuses more near contact.
  if (!near_ || !near_->valid(b) || !near_->valid(a)) return -1;
  ++counters_.near_motions;
  if (!near_->motion_valid(a, b)) return 0;
  ++counters_.motions_valid;
  return 1;
}

bool MotionChecker::fast_motion(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  // Far from everything the coarse samples suffice, a among them (at the
  // motion's margins per link: the full coarse margin would refuse a link
  // that rests near an obstacle, e.g. the base links above a table); else
  // the fine ones decide (a is valid at their full margin).
  if (coarse_->motion_valid(a, b, true)) {
    ++counters_.coarse_motions;
    return true;
  }
  return fast_->motion_valid(a, b);
}

bool MotionChecker::piece_valid(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b) {
  ++counters_.motions;
  if (!valid_clearance(clearance_a) || deadline_.expired()) return false;
  const bool b_fast = fast_ && fast_->valid(b);
  if (b_fast && (std::isnan(clearance_a) || fast_->valid(a))) {
    ++counters_.fast_motions;
    if (!fast_motion(a, b)) return false;
    ++counters_.motions_valid;
    return true;
  }
  if (std::isnan(clearance_a)) {
    clearance_a = clearance(a);
    if (!(clearance_a > check_.resolution)) return false;
  }
  if (!b_fast) {
    const int near = near_motion(a, b);
    if (near >= 0) return near == 1;
  }
  return piece(a, clearance_a, b, b_fast);
}

namespace {
bool mc_sphere_valid(const void* checker, const Eigen::VectorXd& q) {
  return static_cast<const SphereChecker*>(checker)->valid(q);
}
}  // namespace

bool MotionChecker::piece(const Eigen::VectorXd& a, double clearance_a, const Eigen::VectorXd& b, bool b_fast) {
  // b clear for the spheres: the exact samples from a only until one is clear
  // for them too, the spheres' motion check from there (PieceHandoff).
  PieceHandoff handoff;
  if (b_fast) handoff = PieceHandoff{check_.resolution + kFastMotionStep, &mc_sphere_valid, fast_.get()};
  const PieceCheckResult p =
      check_piece(arms_, world_, a, b, clearance_a, check_, true, kin_, data_, q_, deadline_, b_fast ? &handoff : nullptr);
  counters_.configurations += p.checks;
  bool free = p.collision_free;
  if (free && p.handed_off >= 0) {
    ++counters_.handoffs;
    free = fast_motion(q_, b);
  }
  if (free) ++counters_.motions_valid;
  return free;
}

bool MotionChecker::inner_clear(const Eigen::VectorXd& a, const Eigen::VectorXd& b, Eigen::VectorXd& buffer) {
  // The spheres' motion check spreads its first samples over the motion itself.
  if (fast_) return true;
  for (const double s : {0.5, 0.25, 0.75}) {
    buffer = a + (b - a) * s;
    if (!(clearance(buffer) > 0.0)) return false;
  }
  return true;
}

}  // namespace varm
