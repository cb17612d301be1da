#pragma once
// Collision of a spatial arm (DESIGN.md, "Spatial arms and 3D scenes"): each
// link carries collision primitives fixed in its frame F_k (today capsules and
// spheres: by default one capsule from F_k's origin to the link's segment end,
// of radius `link_radius`; a zero-length link is a sphere). The arm collides
// when a primitive meets a 3D shape, or two primitives of links that do not
// touch at a joint meet. Distances are signed (< 0: penetration), with the
// nearest points, so that a planner gets directions.

#include <array>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "varm/geometry/shapes.hpp"
#include "varm/kinematics/kinematics.hpp"
#include "varm/model/chain.hpp"

namespace varm {

/// One collision primitive of a link, in the link's frame F_k: every point
/// within `radius` of the segment [a, b]. A sphere has a == b. (Other kinds,
/// such as URDF boxes, would add their own kind and fields here.)
struct LinkPrimitive {
  enum class Kind { Capsule, Sphere };
  Kind kind = Kind::Capsule;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;  ///< >= 0 (m)

  static LinkPrimitive capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
    return {Kind::Capsule, a, b, radius};
  }
  static LinkPrimitive sphere(const Eigen::Vector3d& center, double radius) {
    return {Kind::Sphere, center, center, radius};
  }
};

class ArmCollisionModel;

/// A bound per link on how far the points of its primitives move along a
/// straight joint motion qa -> qb (per-link conservative advancement; the
/// arm-wide motion_bound of path_check.hpp is at least the largest of them):
///   B_k = sum_{j <= k} |dq_j| (sum_{i=j}^{k-1} L_i + link_reach(k))   (revolute j)
///       + sum_{j <= k} |dq_j|                                          (prismatic j),
/// L_i = segment_length(i) + the slide of joint i+1 when it is prismatic
/// (max(|qa|, |qb|) there), by the triangle inequality along the chain. A
/// value type (a checker may hold it): the numbers of the chain and model
/// that the bound needs.
class LinkMotionBounds {
 public:
  LinkMotionBounds() = default;
  /// `model` built on `chain` (ArmCollisionModel::motion_bounds() is this one).
  LinkMotionBounds(const Chain& chain, const ArmCollisionModel& model);
  int dof() const { return static_cast<int>(reach_.size()); }
  /// out[k] = B_k (out has dof() entries), O(dof()). Allocates nothing.
  void compute(const Eigen::Ref<const Eigen::VectorXd>& qa, const Eigen::Ref<const Eigen::VectorXd>& qb,
               Eigen::Ref<Eigen::VectorXd> out) const;

 private:
  std::vector<double> reach_, segment_;
  std::vector<char> revolute_;
};

/// A link pair (0-based, first < second).
using LinkPair = std::array<int, 2>;

/// Immutable, validated collision description of a chain: the primitives of
/// every link and the link pairs checked for self-collision, computed once.
class ArmCollisionModel {
 public:
  /// Every link one capsule from F_k's origin to Chain::segment_end(k) (a
  /// sphere when the link has zero length) of radius `link_radius`: one value
  /// for every link, or one per link (m values), each finite and >= 0 (m).
  /// `ignore_self_pairs`: link pairs in the paper's numbering (1..m) never
  /// checked against each other, as an SRDF's disable_collisions.
  /// `self_collision` false checks no pair at all.
  /// Throws InputError naming "arm.link_radius" (neither 1 nor m values),
  /// "arm.link_radius[k]" or "arm.link_radius" (not finite >= 0) or
  /// "arm.ignore_self_pairs[i]" (not two different links in 1..m); k, i from 1.
  ArmCollisionModel(const Chain& chain, const std::vector<double>& link_radius,
                    const std::vector<LinkPair>& ignore_self_pairs = {}, bool self_collision = true);
  /// Explicit primitives: `primitives[k]` are link k's (0-based; m lists, a
  /// list may be empty). Throws InputError naming "arm.collision" (not m
  /// lists), "arm.collision[k]" (from 1) for non-finite end-points or a
  /// radius not finite >= 0, and as above for the pairs.
  static ArmCollisionModel with_primitives(const Chain& chain,
                                           const std::vector<std::vector<LinkPrimitive>>& primitives,
                                           const std::vector<LinkPair>& ignore_self_pairs = {},
                                           bool self_collision = true);

  /// Explicit primitives (as with_primitives) and explicit self pairs
  /// (0-based, e.g. another model's self_pairs(), as a sphere model keeps its
  /// source's): each two different links in 0..m-1; stored sorted, first <
  /// second, each once. Throws InputError naming "arm.collision..." as
  /// with_primitives, or "arm.self_pairs[i]" (from 1) for a pair out of range.
  static ArmCollisionModel with_self_pairs(const Chain& chain,
                                           const std::vector<std::vector<LinkPrimitive>>& primitives,
                                           const std::vector<LinkPair>& self_pairs);

  int num_links() const { return static_cast<int>(link_begin_.size()) - 1; }  ///< m
  int num_primitives() const { return static_cast<int>(primitives_.size()); }
  const LinkPrimitive& primitive(int p) const { return primitives_[static_cast<size_t>(p)]; }
  int primitive_link(int p) const { return primitive_link_[static_cast<size_t>(p)]; }
  /// Link k's primitives are [link_begin(k), link_end(k)).
  int link_begin(int k) const { return link_begin_[static_cast<size_t>(k)]; }
  int link_end(int k) const { return link_begin_[static_cast<size_t>(k) + 1]; }
  /// The largest radius among link k's primitives (0 when it has none).
  double link_radius(int k) const { return link_radius_[static_cast<size_t>(k)]; }
  /// The link pairs checked against each other (first < second, sorted): all
  /// pairs with primitives on both links, except the pairs that touch at a
  /// joint (see touch()) and the ignored ones. Empty without self-collision.
  const std::vector<LinkPair>& self_pairs() const { return self_pairs_; }
  /// Whether links i and j (0-based) touch at a joint: they are neighbours, or
  /// every link between them has a zero-length segment (Chain::segment_length
  /// below 1e-9 m), as the Panda's 4 and 6 through 5.
  bool touch(int i, int j) const;
  /// The farthest point of link k's primitives from F_k's origin, radius
  /// included (0 when it has none): the motion bound of path checks uses it.
  double link_reach(int k) const { return link_reach_[static_cast<size_t>(k)]; }
  /// |Chain::segment_end(k)|: the distance from joint k's origin to joint k+1's
  /// (before joint k+1's own motion) or to the tip.
  double segment_length(int k) const { return segment_length_[static_cast<size_t>(k)]; }
  /// The per-link motion bounds of this model on its chain (built once).
  const LinkMotionBounds& motion_bounds() const { return motion_bounds_; }

 private:
  ArmCollisionModel() = default;
  void build(const Chain& chain, const std::vector<LinkPair>& ignore, bool self_collision);

  std::vector<LinkPrimitive> primitives_;
  std::vector<int> primitive_link_;
  std::vector<int> link_begin_;
  std::vector<double> link_radius_;
  std::vector<double> link_reach_;
  std::vector<double> segment_length_;
  std::vector<LinkPair> self_pairs_;
  LinkMotionBounds motion_bounds_;
};

/// The nearest pair found by arm_clearance_3d.
struct ArmClearance {
  /// Smallest signed distance between a primitive and a shape, or two
  /// primitives of a checked link pair, radii subtracted; < 0 penetration;
  /// +infinity when there is nothing (nearer than the cutoff) to collide with.
  double distance = std::numeric_limits<double>::infinity();
  int link = -1;        ///< 0-based link of the nearest pair
  int primitive = -1;   ///< its primitive (model index)
  int obstacle = -1;    ///< shape index, or -1 when the pair is two links
  int other_link = -1;  ///< the other link of a link pair (> link), else -1
  int other_primitive = -1;
  /// Nearest points: on the link's primitive axis (segment [a, b]), and on the
  /// shape's surface or the other primitive's axis; when apart, distance =
  /// |on_other - on_link| less the radii, and on_other - on_link points from
  /// the link toward what is nearest.
  Eigen::Vector3d on_link = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_other = Eigen::Vector3d::Zero();
};

/// Workspace of the queries, sized once from the model: the primitives placed
/// in the world and their bounding boxes. Allocation-free after construction.
struct ArmCollisionData {
  explicit ArmCollisionData(const ArmCollisionModel& model);
  Eigen::Matrix3Xd a, b;              ///< 3 x P: primitive segment end-points, world
  Eigen::Matrix3Xd lo, hi;            ///< 3 x P: primitive boxes (radius included)
  Eigen::Matrix3Xd link_lo, link_hi;  ///< 3 x m: link boxes (empty box when no primitive)
  /// After link_clearances_3d: link k's nearest pair (m entries), as
  /// link_nearest_3d(k) with the same frames and cutoff returns it (distance
  /// out[k]; link -1 when nothing is nearer than the cutoff), so that a caller
  /// needs no second query at the same frames. Unspecified after other queries.
  std::vector<ArmClearance> nearest;
  std::vector<int> near_first, near_second;  ///< link pair culling: the primitives of each link left
  /// m each: the path check's per-link conservative advancement (path_check.hpp):
  /// the links' clearances at its last sample and their motion bounds on its piece.
  Eigen::VectorXd link_clearance, link_bound;
  /// After link_clearances_3d: each link's clearance to the shapes alone (m
  /// entries) and a lower bound of each self pair's distance (one per
  /// model.self_pairs(), same order), both exact below the cutoff and at
  /// least min(the exact value, cutoff) otherwise; a pair's bound is also at
  /// least the larger of its links' clearances (out).
  Eigen::VectorXd shape_clearance, pair_clearance;
};

/// Places the primitives at the frames of `kin` (compute_positions) into
/// `data`. The queries below call it themselves. Every query takes `kin` of
/// the chain the model was built from and `data` made from the model;
/// distances in m; nothing throws.
void place_primitives(const ArmCollisionModel& model, const KinematicsData& kin, ArmCollisionData& data);

/// Nearest points of segments [a, b] and [c, d] in 3D.
struct SegmentPair3d {
  double distance = 0.0;
  double s = 0.0, t = 0.0;  ///< on_first = a + s (b - a), on_second = c + t (d - c)
  Eigen::Vector3d on_first = Eigen::Vector3d::Zero();
  Eigen::Vector3d on_second = Eigen::Vector3d::Zero();
};
/// Distance between two segments (either may be a point), robust for
/// parallel and near-parallel segments. Allocates nothing.
SegmentPair3d segment_segment_3d(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& d);

/// Clearance of the whole arm at the frames of `kin` (compute_positions):
/// exact when below `cutoff` (> 0); otherwise some value >= cutoff, possibly
/// +infinity, with the pair fields then unspecified. Pairs whose bounding
/// boxes cannot beat the nearest so far are skipped. Allocates nothing.
ArmClearance arm_clearance_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                              ArmCollisionData& data,
                              double cutoff = std::numeric_limits<double>::infinity());

/// The clearance of every link k into out[k] (out has m entries): to every shape and
/// to every link it is checked against, each pair measured once; exact when
/// below `cutoff`, otherwise some value >= cutoff. Allocates nothing.
void link_clearances_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                        ArmCollisionData& data, Eigen::Ref<Eigen::VectorXd> out,
                        double cutoff = std::numeric_limits<double>::infinity());

/// The nearest pair of link k alone (to every shape and every link it is
/// checked against; 0 <= k < m) at the frames of `kin`: exact when below `cutoff`,
/// otherwise some value >= cutoff with link -1. A self pair comes with
/// link < other_link, whichever of the two k is. Allocates nothing.
ArmClearance link_nearest_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                             ArmCollisionData& data, int k,
                             double cutoff = std::numeric_limits<double>::infinity());

/// The nearest pair of link k and shape o alone (0 <= k < m, 0 <= o <
/// shapes.size()) at the primitives already placed in `data`
/// (place_primitives): exact when below `cutoff`, otherwise some value >=
/// cutoff with link -1. on_link is on the primitive's axis, on_other on the
/// shape's surface. Allocates nothing.
ArmClearance link_shape_nearest_3d(const ArmCollisionModel& model, const Shapes& shapes, const ArmCollisionData& data,
                                   int k, int o, double cutoff = std::numeric_limits<double>::infinity());

/// The nearest pair of links i < j alone (their primitives, whether or not
/// the model checks the pair) at the primitives already placed in `data`
/// (place_primitives): exact when below `cutoff`, otherwise some value >=
/// cutoff with link -1; link i, other_link j, on_link and on_other on the
/// primitives' axes. `data`'s buffers only are written. Allocates nothing.
ArmClearance link_pair_nearest_3d(const ArmCollisionModel& model, ArmCollisionData& data, int i, int j,
                                  double cutoff = std::numeric_limits<double>::infinity());

/// True when a primitive touches or penetrates a shape or a primitive of a
/// checked link pair (clearance <= 0); stops at the first such pair.
/// Allocates nothing.
bool in_collision_3d(const ArmCollisionModel& model, const Shapes& shapes, const KinematicsData& kin,
                     ArmCollisionData& data);

}  // namespace varm
