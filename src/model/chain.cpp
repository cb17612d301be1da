#include "varm/model/chain.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm {
namespace {

std::string link_field(size_t k0, const char* what) {
  return "links[" + std::to_string(k0 + 1) + "]." + what;
}

bool finite(const Eigen::MatrixXd& m) { return m.allFinite(); }

// A rotation about z plus an xy translation.
bool is_planar_transform(const Eigen::Isometry3d& t) {
  const double tol = 1e-12;
  const Eigen::Matrix3d& r = t.linear();
  return std::abs(t.translation().z()) < tol && std::abs(r(2, 2) - 1.0) < tol &&
         std::abs(r(0, 2)) < tol && std::abs(r(1, 2)) < tol;
}

}  // namespace

Chain::Chain(std::vector<LinkSpec> links, const Eigen::Isometry3d& base, const Eigen::Isometry3d& tip)
    : links_(std::move(links)), base_(base), tip_(tip) {
  if (links_.empty()) throw InputError("links", "at least one link", "none");
  const std::string range = std::string(kCoordinateRangeText);
  for (const auto& [name, t] : {std::pair<const char*, const Eigen::Isometry3d*>{"base", &base_}, {"tip", &tip_}}) {
    if (!t->matrix().allFinite()) throw InputError(name, "finite numbers", "a non-finite value");
    const Eigen::Matrix3d r = t->linear();
    if (!(r.transpose() * r).isIdentity(1e-9) || r.determinant() < 0)
      throw InputError(name, "a rigid transform", "a non-orthonormal rotation");
    if (t->translation().cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InputError(name, "coordinates " + range,
                       format_number(t->translation().cwiseAbs().maxCoeff()) + " m");
  }
  planar_ = is_planar_transform(base_) && is_planar_transform(tip_);
  double reach = 0;
  for (size_t k = 0; k < links_.size(); ++k) {
    LinkSpec& l = links_[k];
    if (!finite(l.axis) || l.axis.norm() < 1e-12)
      throw InputError(link_field(k, "axis"), "a finite non-zero vector", "a zero or non-finite one");
    l.axis.normalize();
    if (!l.origin.matrix().allFinite())
      throw InputError(link_field(k, "origin"), "finite numbers", "a non-finite value");
    const Eigen::Matrix3d r = l.origin.linear();
    if (!(r.transpose() * r).isIdentity(1e-9) || r.determinant() < 0)
      throw InputError(link_field(k, "origin"), "a rigid transform", "a non-orthonormal rotation");
    if (!std::isfinite(l.length) || l.length < 0)
      throw InputError(link_field(k, "length"), "a non-negative number", format_number(l.length));
    if (l.length > kMaxCoordinate)
      throw InputError(link_field(k, "length"), "a length " + range, format_number(l.length) + " m");
    if (l.origin.translation().cwiseAbs().maxCoeff() > kMaxCoordinate)
      throw InputError(link_field(k, "origin"), "a translation " + range,
                       format_number(l.origin.translation().cwiseAbs().maxCoeff()) + " m");
    reach += l.length + l.origin.translation().norm();
    if (reach > kMaxCoordinate)
      throw InputError(link_field(k, "length"), "a reach (sum of the link lengths) " + range,
                       "a reach of " + format_length(reach) + " up to this link");
    if (!std::isfinite(l.mass) || l.mass < 0)
      throw InputError(link_field(k, "mass"), "a non-negative number", format_number(l.mass));
    if (!finite(l.com)) throw InputError(link_field(k, "com"), "finite numbers", "a non-finite value");
    if (!finite(l.inertia))
      throw InputError(link_field(k, "inertia"), "finite numbers", "a non-finite value");
    if ((l.inertia - l.inertia.transpose()).cwiseAbs().maxCoeff() >
        1e-12 * std::max(1.0, l.inertia.cwiseAbs().maxCoeff()))
      throw InputError(link_field(k, "inertia"), "a symmetric matrix", "a non-symmetric one");
    const Eigen::Vector3d eig = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues();
    if (eig.minCoeff() < -1e-12 * std::max(1.0, eig.maxCoeff()))
      throw InputError(link_field(k, "inertia"), "a positive semi-definite matrix",
                       "an eigenvalue " + format_number(eig.minCoeff()));
    if (l.limits) {
      const JointLimits& lim = *l.limits;
      if (!std::isfinite(lim.lower) || !std::isfinite(lim.upper) || !(lim.lower < lim.upper))
        throw InputError(link_field(k, "limits"), "finite lower < upper",
                         "[" + format_number(lim.lower) + ", " + format_number(lim.upper) + "]");
      if (!(lim.velocity > 0))
        throw InputError(link_field(k, "limits"), "a velocity limit > 0", format_number(lim.velocity));
    }
    const bool axis_z = std::abs(std::abs(l.axis.z()) - 1.0) < 1e-12;
    const bool axis_xy = std::abs(l.axis.z()) < 1e-12;
    const bool joint_planar = l.joint == JointType::Revolute ? axis_z : axis_xy;
    planar_ = planar_ && joint_planar && is_planar_transform(l.origin);
    origin_yaw_.push_back(std::atan2(l.origin.linear()(1, 0), l.origin.linear()(0, 0)));
  }
  base_yaw_ = std::atan2(base_.linear()(1, 0), base_.linear()(0, 0));
  const double tip_reach = reach + tip_.translation().norm();
  if (tip_reach > kMaxCoordinate)
    throw InputError("tip", "a reach (sum of the link lengths) " + range, "a reach of " + format_length(tip_reach));
  for (size_t k = 0; k < links_.size(); ++k) {
    const Eigen::Vector3d next =
        k + 1 < links_.size() ? links_[k + 1].origin.translation() : tip_.translation();
    segment_ends_.push_back(Eigen::Vector3d(links_[k].length, 0, 0) + next);
    segment_lengths_.push_back(segment_ends_.back().norm());
  }
}

Chain make_planar_chain(const std::vector<PlanarLink>& links, const Eigen::Vector2d& base,
                        const std::vector<JointLimits>& limits) {
  if (!limits.empty() && limits.size() != links.size())
    throw InputError("limits", std::to_string(links.size()) + " pairs (one per joint)",
                     std::to_string(limits.size()));
  std::vector<LinkSpec> specs;
  specs.reserve(links.size());
  for (size_t k = 0; k < links.size(); ++k) {
    const PlanarLink& p = links[k];
    LinkSpec s;
    s.joint = JointType::Revolute;
    s.axis = Eigen::Vector3d::UnitZ();
    s.length = p.length;
    s.mass = p.mass;
    s.com = Eigen::Vector3d(p.com, 0, 0);
    // A thin rod in the plane: the given inertia about z, and about y.
    s.inertia = Eigen::Vector3d(0, p.inertia, p.inertia).asDiagonal();
    if (!limits.empty()) s.limits = limits[k];
    specs.push_back(s);
  }
  Eigen::Isometry3d b = Eigen::Isometry3d::Identity();
  b.translation() << base.x(), base.y(), 0.0;
  return Chain(std::move(specs), b);
}

}  // namespace varm
