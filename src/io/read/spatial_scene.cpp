#include "varm/io/read/spatial_scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "varm/error.hpp"
#include "varm/io/read/scenario_checks.hpp"
#include "varm/io/read/shapes_io.hpp"
#include "varm/io/read/urdf.hpp"

namespace varm::io {
namespace {

// A URDF <collision> element as primitives of link k, in F_k: conservative
// where a capsule or sphere cannot be exact (a cylinder becomes the capsule of
// its axis and radius, a box the capsule along its longest edge whose radius
// is the half-diagonal of its cross-section).
bool urdf_primitive(const UrdfCollision& c, std::vector<LinkPrimitive>& out) {
  const Eigen::Vector3d centre = c.pose.translation();
  switch (c.kind) {
    case UrdfCollision::Kind::Sphere:
      out.push_back(LinkPrimitive::sphere(centre, c.radius));
      return true;
    case UrdfCollision::Kind::Cylinder: {
      const Eigen::Vector3d half = c.pose.linear().col(2) * (0.5 * c.length);
      out.push_back(LinkPrimitive::capsule(centre - half, centre + half, c.radius));
      return true;
    }
    case UrdfCollision::Kind::Box: {
      Eigen::Index axis = 0;
      const Eigen::Vector3d h = 0.5 * c.size;
      h.maxCoeff(&axis);
      const Eigen::Vector3d half = c.pose.linear().col(axis) * h[axis];
      const double radius = std::sqrt(h.squaredNorm() - h[axis] * h[axis]);
      out.push_back(LinkPrimitive::capsule(centre - half, centre + half, radius));
      return true;
    }
    case UrdfCollision::Kind::Mesh:
      return false;
  }
  return false;
}

// How far primitive `p` (in F_k) reaches beyond the nearest of link k's
// capsules (<= 0: inside one). The distance of a point to a segment is convex
// along a segment, so the farthest points of p's axis are its ends.
double capsule_excess(const ArmCollisionModel& model, int k, const LinkPrimitive& p) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = model.link_begin(k); i < model.link_end(k); ++i) {
    const LinkPrimitive& c = model.primitive(i);
    const double far = std::max(segment_segment_3d(p.a, p.a, c.a, c.b).distance, segment_segment_3d(p.b, p.b, c.a, c.b).distance);
    best = std::min(best, far + p.radius - c.radius);
  }
  return best;
}

}  // namespace

namespace {

std::string scene_quoted(const std::string& s) { return "'" + s + "'"; }

// The warning of the links left out, one line: "'a' (why), 'b' (why)".
std::string left_out_warning(const std::string& field, const std::vector<UrdfLeftOut>& left_out) {
  std::string list;
  for (const UrdfLeftOut& l : left_out)
    list += (list.empty() ? "" : ", ") + scene_quoted(l.link) + " (" + l.reason + ")";
  return field + ": collision geometry left out of the collision model: " + list;
}

}  // namespace

std::vector<LinkPrimitive> urdf_base_primitives(const UrdfArm& urdf) {
  std::vector<LinkPrimitive> out;
  for (const UrdfCollision& c : urdf.base_collisions) urdf_primitive(c, out);
  return out;
}

SpatialScene read_spatial_scene(const Scenario& scenario) {
  return spatial_scene(scenario.arms.chain(), scenario.arm_info, scenario.shapes);
}

SpatialScene read_spatial_scene(const Chain& chain, const ArmInfo& info, const Field& obstacles,
                                const std::string& source) {
  return spatial_scene(chain, info, read_shapes(obstacles, source_directory(source)));
}

namespace {

// A URDF <collision> element as a solid in F_k, as it is (a mesh: none).
bool urdf_solid(const UrdfCollision& c, std::vector<SolidPrimitive>& out) {
  switch (c.kind) {
    case UrdfCollision::Kind::Sphere: out.push_back(SolidPrimitive::sphere(c.pose.translation(), c.radius)); return true;
    case UrdfCollision::Kind::Box: out.push_back(SolidPrimitive::box(c.pose, c.size)); return true;
    case UrdfCollision::Kind::Cylinder: out.push_back(SolidPrimitive::cylinder(c.pose, c.radius, c.length)); return true;
    case UrdfCollision::Kind::Mesh: return false;
  }
  return false;
}

// The solids of every link behind the scene's model: the link_radius capsules
// or the bare segments as ArmCollisionModel places them, or the URDF's
// elements (boxes and cylinders as they are, a bare link its segment), and
// the attached objects.
std::vector<std::vector<SolidPrimitive>> scene_solids(const Chain& chain, const ArmInfo& info, const SpatialScene& scene) {
  const size_t m = static_cast<size_t>(chain.dof());
  std::vector<std::vector<SolidPrimitive>> solids(m);
  if (scene.geometry == "urdf") {
    const UrdfArm& urdf = *info.urdf;
    for (size_t k = 0; k < m && k < urdf.collisions.size(); ++k)
      for (const UrdfCollision& c : urdf.collisions[k]) urdf_solid(c, solids[k]);
    const ArmCollisionModel bare(chain, {0.0});
    for (int k : scene.bare_segments)
      solids[static_cast<size_t>(k - 1)].push_back(SolidPrimitive::of(bare.primitive(bare.link_begin(k - 1))));
  } else {
    const ArmCollisionModel own = scene.geometry == "link_radius" ? ArmCollisionModel(chain, info.link_radius)
                                                                   : ArmCollisionModel(chain, {0.0});
    for (int k = 0; k < own.num_links(); ++k)
      for (int p = own.link_begin(k); p < own.link_end(k); ++p)
        solids[static_cast<size_t>(k)].push_back(SolidPrimitive::of(own.primitive(p)));
  }
  for (const AttachedObject& a : info.attached)
    solids[static_cast<size_t>(a.link - 1)].insert(solids[static_cast<size_t>(a.link - 1)].end(), a.solids.begin(),
                                                   a.solids.end());
  return solids;
}

}  // namespace

SpatialScene spatial_scene(const Chain& chain, const ArmInfo& info, Shapes shapes) {
  SpatialScene scene = primitive_scene(chain, info, std::move(shapes));
  if (!info.spheres) {
    scene.spheres = covering_spheres(chain, scene.model);
    return scene;
  }
  // arm.spheres: the same links and self pairs, every solid covered by spheres.
  scene.model = sphere_model(chain, scene_solids(chain, info, scene), scene.model.self_pairs(), info.sphere_fit,
                             "arm.spheres");
  scene.fitted_from = scene.geometry;
  scene.geometry = "spheres";
  scene.spheres = covering_spheres(chain, scene.model);
  return scene;
}

SpatialScene primitive_scene(const Chain& chain, const ArmInfo& info, Shapes shapes) {
  std::vector<LinkPair> ignore;
  for (const auto& p : info.ignore_self_pairs)
    if (p[0] >= 1 && p[1] >= 1) ignore.push_back({p[0], p[1]});
  const UrdfArm* urdf = info.urdf.get();
  const std::string field = urdf ? "arm.urdf (" + urdf->source + ")" : "arm.urdf";
  std::vector<UrdfLeftOut> left_out;
  std::vector<std::string> warnings;
  auto finish = [&](SpatialScene scene) {
    if (urdf) left_out.insert(left_out.end(), urdf->left_out.begin(), urdf->left_out.end());
    if (!left_out.empty()) warnings.push_back(left_out_warning(field, left_out));
    scene.left_out = std::move(left_out);
    scene.warnings = std::move(warnings);
    return scene;
  };
  // The base's body is fixed: it is not in the collision model (named, never silently).
  auto leave_out_base = [&] {
    if (!urdf) return;
    std::vector<std::string> with_geometry;
    for (const UrdfCollision& c : urdf->base_collisions)
      if (std::find(with_geometry.begin(), with_geometry.end(), c.link) == with_geometry.end())
        with_geometry.push_back(c.link);
    for (const std::string& l : with_geometry)
      left_out.push_back({l, "the fixed base before joint 1: not checked against the arm"});
  };
  // Attached objects (arm.attached) ride on their link: primitives of that link.
  auto add_attached = [&](std::vector<std::vector<LinkPrimitive>>& primitives) {
    for (const AttachedObject& a : info.attached)
      primitives[static_cast<size_t>(a.link - 1)].insert(primitives[static_cast<size_t>(a.link - 1)].end(),
                                                          a.primitives.begin(), a.primitives.end());
  };
  if (!info.link_radius.empty()) {
    ArmCollisionModel model(chain, info.link_radius, ignore);
    if (!info.attached.empty()) {
      // The capsules of link_radius (as ArmCollisionModel places them), and the attached objects.
      std::vector<std::vector<LinkPrimitive>> primitives(static_cast<size_t>(chain.dof()));
      for (int k = 0; k < chain.dof(); ++k)
        for (int p = model.link_begin(k); p < model.link_end(k); ++p) primitives[static_cast<size_t>(k)].push_back(model.primitive(p));
      add_attached(primitives);
      model = ArmCollisionModel::with_primitives(chain, primitives, ignore);
    }
    // Each link the capsule of its segment: a URDF link of link k's body whose
    // own geometry pokes out of that capsule is not (wholly) in the model.
    if (urdf)
      for (size_t k = 0; k < urdf->collisions.size(); ++k) {
        std::vector<std::pair<std::string, double>> outside;  // URDF link -> how far beyond the capsule (m)
        for (const UrdfCollision& c : urdf->collisions[k]) {
          std::vector<LinkPrimitive> own;
          // A mesh is not read: not known to lie inside the capsule.
          const double excess = urdf_primitive(c, own) ? capsule_excess(model, static_cast<int>(k), own.front())
                                                       : std::numeric_limits<double>::infinity();
          if (!(excess > 1e-9)) continue;
          auto at = std::find_if(outside.begin(), outside.end(), [&](const auto& o) { return o.first == c.link; });
          if (at == outside.end())
            outside.emplace_back(c.link, excess);
          else
            at->second = std::max(at->second, excess);
        }
        for (const auto& [link, excess] : outside)
          left_out.push_back({link, std::isinf(excess) ? "its <collision> meshes are not read, nor known to lie inside link " +
                                                             std::to_string(k + 1) + "'s arm.link_radius capsule"
                                                       : "its <collision> geometry lies up to " + format_length(excess) +
                                                             " outside link " + std::to_string(k + 1) +
                                                             "'s arm.link_radius capsule"});
      }
    leave_out_base();
    return finish({std::move(model), "link_radius", 0, std::move(shapes), {}, {}, {}});
  }
  bool any = false;
  int skipped = 0;
  std::vector<std::vector<LinkPrimitive>> primitives(static_cast<size_t>(chain.dof()));
  if (urdf) {
    for (size_t k = 0; k < primitives.size() && k < urdf->collisions.size(); ++k) {
      // Meshes are not read: per URDF link, how many of its elements were left out.
      std::vector<std::pair<std::string, std::array<int, 2>>> meshes;  // link -> {meshes, elements}
      for (const UrdfCollision& c : urdf->collisions[k]) {
        auto at = std::find_if(meshes.begin(), meshes.end(), [&](const auto& m) { return m.first == c.link; });
        if (at == meshes.end()) at = meshes.insert(meshes.end(), {c.link, {0, 0}});
        ++at->second[1];
        if (urdf_primitive(c, primitives[k])) {
          any = true;
        } else {
          ++skipped;
          ++at->second[0];
        }
      }
      for (const auto& [link, n] : meshes)
        if (n[0] > 0)
          left_out.push_back({link, n[0] == n[1] ? std::string("its <collision> meshes are not read")
                                                 : std::to_string(n[0]) + " of its " + std::to_string(n[1]) +
                                                       " <collision> elements are meshes, not read"});
    }
  }
  leave_out_base();
  if (!any && info.attached.empty())
    return finish({ArmCollisionModel(chain, {0.0}, ignore), "segments", skipped, std::move(shapes), {}, {}, {}});
  if (!any) {  // bare segments, and the attached objects
    ArmCollisionModel bare_model(chain, {0.0}, ignore);
    for (int k = 0; k < chain.dof(); ++k)
      for (int p = bare_model.link_begin(k); p < bare_model.link_end(k); ++p) primitives[static_cast<size_t>(k)].push_back(bare_model.primitive(p));
    add_attached(primitives);
    return finish({ArmCollisionModel::with_primitives(chain, primitives, ignore), "segments", skipped, std::move(shapes), {}, {}, {}});
  }
  // A link without a primitive, when others have them, is its bare segment
  // (radius 0), never nothing.
  std::vector<int> bare;
  std::string bare_list;
  for (size_t k = 0; k < primitives.size(); ++k) {
    if (!primitives[k].empty()) continue;
    const int ki = static_cast<int>(k);
    primitives[k].push_back(chain.segment_length(ki) < 1e-9
                                ? LinkPrimitive::sphere(Eigen::Vector3d::Zero(), 0.0)
                                : LinkPrimitive::capsule(Eigen::Vector3d::Zero(), chain.segment_end(ki), 0.0));
    bare.push_back(ki + 1);
    bare_list += (bare_list.empty() ? "" : ", ") + std::to_string(ki + 1) + " (" +
                 scene_quoted(urdf->link_names[k].front()) + ")";
  }
  if (!bare.empty())
    warnings.push_back(field + ": link" + (bare.size() > 1 ? "s " : " ") + bare_list +
                       " without a <collision> element that is read: checked as the bare segment (radius 0)");
  add_attached(primitives);
  SpatialScene scene{ArmCollisionModel::with_primitives(chain, primitives, ignore), "urdf", skipped, std::move(shapes),
                     {}, {}, bare};
  return finish(std::move(scene));
}

namespace {

std::string describe(const ArmClearance& c) {
  if (c.link < 0) return "";
  if (c.obstacle >= 0) return "link " + std::to_string(c.link + 1) + " meeting " + Shapes::name(c.obstacle);
  return "link " + std::to_string(c.link + 1) + " meeting link " + std::to_string(c.other_link + 1);
}

// The way out of a self-collision at the start that the real robot does not
// have (links whose envelopes always overlap): an SRDF or ignore pairs.
std::string self_pair_hint(const ArmClearance& c) {
  if (c.link < 0 || c.obstacle >= 0 || c.other_link < 0) return "";
  const std::string pair =
      "[" + std::to_string(std::min(c.link, c.other_link) + 1) + ", " + std::to_string(std::max(c.link, c.other_link) + 1) + "]";
  return "; if these links cannot meet on the real robot, disable the pair with arm.srdf (an SRDF file; "
         "`varm srdf` writes one by sampling) or arm.ignore_self_pairs: [" + pair + "]";
}

}  // namespace

void check_spatial_start(const Scenario& scenario, const SpatialScene& scene) {
  KinematicsData kin(scenario.arms);
  ArmCollisionData work(scene.model);
  compute_positions(scenario.arms, scenario.start, kin);
  const ArmClearance c = arm_clearance_3d(scene.model, scene.shapes, kin, work);
  if (c.distance <= 0)
    scenario.start_field.fail(
        "a start clear of the obstacles and of the arm itself (geometry: " + scene.geometry + ")",
        describe(c) + (c.distance < 0 ? " (" + format_length(-c.distance) + " deep)" : " (touching)") +
            self_pair_hint(c));
}

void check_spatial_plan(const Scenario& scenario, const SpatialScene& scene, double resolution) {
  check_spatial_start(scenario, scene);
  KinematicsData kin(scenario.arms);
  ArmCollisionData work(scene.model);
  compute_positions(scenario.arms, scenario.start, kin);
  const ArmClearance c = arm_clearance_3d(scene.model, scene.shapes, kin, work);
  // The final path check passes only above its resolution: such a start can never pass it.
  if (c.distance <= resolution)
    scenario.start_field.fail(
        "a start whose clearance is above the check resolution (planner.check_resolution, " +
            format_length(resolution) + ")",
        "clearance " + format_length(c.distance) + " (" + describe(c) + ")" + self_pair_hint(c));
  check_spatial_goal(scenario);
  check_spatial_goal_point(scenario, scene);
}

void check_spatial_goal_point(const Scenario& scenario, const SpatialScene& scene) {
  if (!scenario.plan_goal.is_single_point()) return;  // the planners check other goals
  // A goal inside an obstacle is refused only where the tip link's own
  // geometry would have to be too: when the tool point lies within one of
  // that link's primitives (whatever the orientation, that primitive then
  // meets the obstacle). Between open fingers it may lie inside what they
  // grasp; near or on a surface it is the planner's question, answered by
  // its status.
  const int n = scenario.arms.num_points();
  const PointAttachment& tool = scenario.arms.point(n - 1);
  const ArmCollisionModel& model = scene.model;
  bool on_tip_geometry = false;
  for (int p = model.link_begin(tool.link0); p < model.link_end(tool.link0) && !on_tip_geometry; ++p) {
    const LinkPrimitive& prim = model.primitive(p);
    const Eigen::Vector3d ab = prim.b - prim.a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((tool.offset - prim.a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    on_tip_geometry = (tool.offset - (prim.a + t * ab)).norm() <= prim.radius;
  }
  if (!on_tip_geometry) return;
  const double rounding = min_check_resolution(scenario.arms);  // on a surface but for rounding: not inside
  for (int k = 0; k < scene.shapes.size(); ++k) {
    const double d = point_proximity(scene.shapes[k], scenario.goal_point).distance;
    if (d < -rounding)
      scenario.goal_field.fail(
          "a goal outside every obstacle, or inside one only where the tip link's collision geometry is not "
          "(the tool point lies within link " +
              std::to_string(tool.link0 + 1) + "'s geometry, " + scene.geometry + ")",
          "a point " + format_length(-d) + " inside " + Shapes::name(k));
  }
}

PathCheckResult check_spatial_motion(const Scenario& scenario, const SpatialScene& scene,
                                       const Eigen::MatrixXd& q, int samples) {
  std::vector<Eigen::VectorXd> path;
  path.reserve(static_cast<size_t>(samples));
  for (int s = 0; s < samples; ++s) path.emplace_back(q.col(s));
  return check_path(scenario.arms, scene.model, scene.shapes, path);
}

}  // namespace varm::io
