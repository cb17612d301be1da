#pragma once
// Sphere models of a spatial arm (issue 29, "Sphere models of the arm"): every
// link's geometry as a set of spheres in its frame F_k, the form a vectorized
// checker takes. URDF spheres stay as they are; capsules, boxes and cylinders
// are covered by fitted spheres, conservatively: every point of the solid
// (surface and inside) lies inside some sphere, by construction, and checked
// on samples when fitted. Fitting picks the fewest spheres of its patterns
// that reach at most `max_excess` beyond the link's geometry; a fit that
// cannot is an InputError, never a model that leaves part of a link out.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "varm/geometry/arm_collision.hpp"
#include "varm/model/chain.hpp"

namespace varm {

/// How spheres are fitted.
struct SphereFitOptions {
  /// How far (m) a fitted sphere may reach beyond the geometry it covers
  /// (its link's primitives together): finite, > 0.
  double max_excess = 0.01;
  /// The most spheres one primitive may get: 1..4096.
  int max_spheres_per_primitive = 256;
};

/// Throws InputError naming `field` + ".max_excess" or
/// ".max_spheres_per_primitive" when out of range.
void check_sphere_fit_options(const SphereFitOptions& options, const std::string& field);

/// A solid to cover with spheres, in a link frame: a sphere (centre a), a
/// capsule (segment [a, b], radius >= 0: radius 0 is the bare segment), a box
/// (`size` full edge lengths along the axes of `pose`, centred at its origin)
/// or a cylinder (`radius`, `length` along pose's z, centred at its origin).
/// Sizes >= 0 (a flat box or cylinder is allowed).
struct SolidPrimitive {
  enum class Kind { Sphere, Capsule, Box, Cylinder };
  Kind kind = Kind::Sphere;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< box, cylinder
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  ///< sphere, capsule
  double radius = 0.0;                             ///< sphere, capsule, cylinder
  double length = 0.0;                             ///< cylinder
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  ///< box

  static SolidPrimitive sphere(const Eigen::Vector3d& center, double radius);
  static SolidPrimitive capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
  static SolidPrimitive box(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size);
  static SolidPrimitive cylinder(const Eigen::Isometry3d& pose, double radius, double length);
  /// A link primitive (capsule or sphere) as it is.
  static SolidPrimitive of(const LinkPrimitive& p);
};

/// A bounded 3D shape placed by `pose` as a solid (a cone as its cylinder, a
/// mesh as its vertices' bounding box); false for a plane (nothing added).
bool solid_of(const Shape& shape, const Eigen::Isometry3d& pose, std::vector<SolidPrimitive>& out);

/// Signed distance from `p` to the solid (< 0 inside), exact.
double solid_distance(const SolidPrimitive& s, const Eigen::Vector3d& p);

/// Spheres covering link k's solids `link_solids` (each of them), every
/// sphere reaching at most options.max_excess beyond their union: a sphere
/// as it is; a capsule by spheres on its axis (the fewest n + 1, their
/// spacing d and radius sqrt(r^2 + d^2 / 4)); a box by a grid of cells, one
/// sphere per cell of its half-diagonal; a cylinder by spheres on its axis
/// when their bulge past the flat ends stays within the union (as with the
/// end spheres URDFs add), else by cells of rings, sectors and layers. Each
/// fit's coverage is checked on samples. Throws InputError naming `field`
/// ("... needs more than max_spheres_per_primitive spheres to stay within
/// max_excess", or a fit found leaving part uncovered) and naming
/// `field` + "[i]" (from 1) for a non-finite or negative size.
std::vector<LinkPrimitive> fit_link_spheres(const std::vector<SolidPrimitive>& link_solids,
                                            const SphereFitOptions& options, const std::string& field);

/// The sphere model of `model` (built for `chain`): the same links, each
/// capsule covered by spheres (fit_link_spheres, a link's primitives
/// together), each sphere as it is, and the same self pairs. `field` names
/// the options in errors ("arm.spheres").
ArmCollisionModel sphere_model(const Chain& chain, const ArmCollisionModel& model, const SphereFitOptions& options,
                               const std::string& field = "arm.spheres");
/// The sphere model from each link's solids (m lists), with the self pairs
/// `self_pairs` (0-based, as ArmCollisionModel::self_pairs()).
ArmCollisionModel sphere_model(const Chain& chain, const std::vector<std::vector<SolidPrimitive>>& solids,
                               const std::vector<LinkPair>& self_pairs, const SphereFitOptions& options,
                               const std::string& field = "arm.spheres");

/// What the fast checks of a World use (world.hpp): `model` itself when its
/// primitives are all spheres, else its sphere model with a max_excess
/// of 1 cm; nullptr when that fit cannot meet it (the planners then
/// use the exact checks alone). Throws nothing.
std::shared_ptr<const ArmCollisionModel> covering_spheres(const Chain& chain, const ArmCollisionModel& model);

/// Points of the solid for coverage checks: on its surface (a grid of about
/// `n` per edge or per turn on each face) and inside it (a coarser grid).
std::vector<Eigen::Vector3d> solid_samples(const SolidPrimitive& s, int n);
/// The largest distance of a sample of the solid (solid_samples(s, n)) from
/// the union of `spheres` (Sphere primitives): 0 when every sample lies in a sphere.
double uncovered_distance(const SolidPrimitive& s, const std::vector<LinkPrimitive>& spheres, int n = 32);
/// The largest distance beyond the union of `solids` of a point of `spheres`,
/// on about `n` points of each sphere's surface: how far the spheres reach out.
double sphere_excess(const std::vector<SolidPrimitive>& solids, const std::vector<LinkPrimitive>& spheres,
                     int n = 400);

}  // namespace varm
