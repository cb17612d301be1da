#include "varm/io/read/model_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

#include "varm/io/read/shapes_io.hpp"
#include "varm/io/read/srdf.hpp"

namespace {
constexpr double kRadiansPerDegree = 3.14159265358979323846 / 180;
}

namespace varm::io {
namespace {

PlanarLink read_planar_link(const Field& f) {
  f.allow_only({"length", "mass", "com", "inertia", "count"});
  PlanarLink l;
  l.length = f.required("length", "a positive link length in metres").as_positive();
  if (f.has("mass")) l.mass = f.optional("mass").as_non_negative();
  if (f.has("com")) l.com = f.optional("com").as_double();
  if (f.has("inertia")) l.inertia = f.optional("inertia").as_non_negative();
  return l;
}

// Rethrows a description's InputError with the document's path in front.
template <typename F>
auto with_prefix(const std::string& prefix, F&& build) {
  try {
    return build();
  } catch (const InputError& e) {
    throw InputError::about(e.field().empty() ? std::string() : prefix + e.field(), prefix + e.what());
  }
}

// Adds the line of list element `list[i]` to an error about "name[i]...".
[[noreturn]] void rethrow_with_line(const InputError& e, const std::string& name, const Field& list) {
  const std::string& f = e.field();
  const std::string msg = e.what();
  if (f.rfind(name + "[", 0) == 0 && list.is_sequence()) {
    const size_t i = std::stoul(f.substr(name.size() + 1));
    if (i >= 1 && i <= list.node.size()) {
      const std::string where = list.at(i - 1).where();
      throw InputError::about(f, msg.substr(0, f.size()) + where + msg.substr(f.size()));
    }
  }
  throw e;
}

}  // namespace

double read_angle_unit(const Field& root) {
  if (!root.has("angles")) return 1.0;
  const std::string u = root.optional("angles").as_choice({"rad", "deg"}, "rad or deg (the unit of joint angles)");
  return u == "deg" ? kRadiansPerDegree : 1.0;
}

std::string source_directory(const std::string& source) {
  if (source.empty() || source == "-" || source == "stdin") return "";
  const size_t slash = source.find_last_of('/');
  return slash == std::string::npos ? "" : source.substr(0, slash + 1);
}

std::string resolve_path(const std::string& directory, const std::string& path) {
  if (path.empty() || path.front() == '/' || directory.empty()) return path;
  return directory + (directory.back() == '/' ? "" : "/") + path;
}

namespace {

// `arm.joint_values`: {URDF joint name: value} (rad or m), each key once; the
// names and values are checked against the URDF by parse_urdf.
std::map<std::string, double> read_joint_values(const Field& values) {
  std::map<std::string, double> out;
  if (!values.node.IsDefined()) return out;
  if (!values.is_map()) values.fail("a mapping {URDF joint name: value}", values.describe());
  for (const auto& kv : values.node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const Field k{kv.first, values.path + "." + key};
    if (!kv.first.IsScalar()) k.fail("a URDF joint name", k.describe());
    if (out.count(key)) throw InputError(k.path + k.where(), "each joint once", "the joint '" + key + "' repeated");
    out[key] = Field{kv.second, values.path + "." + key}.as_double();
  }
  return out;
}

// The URDF link `name`'s body (1..m; 0: the base's) and its frame there;
// -1 when it is not on the arm.
int urdf_body_of(const UrdfArm& urdf, const std::string& name, UrdfLinkFrame* frame = nullptr) {
  for (size_t i = 0; i < urdf.base_link_names.size(); ++i)
    if (urdf.base_link_names[i] == name) {
      if (frame) *frame = urdf.base_link_frames[i];
      return 0;
    }
  for (size_t k = 0; k < urdf.link_names.size(); ++k)
    for (size_t i = 0; i < urdf.link_names[k].size(); ++i)
      if (urdf.link_names[k][i] == name) {
        if (frame) *frame = urdf.link_frames[k][i];
        return static_cast<int>(k) + 1;
      }
  return -1;
}

std::vector<std::string> urdf_arm_link_names(const UrdfArm& urdf) {
  std::vector<std::string> all = urdf.base_link_names;
  for (const auto& names : urdf.link_names) all.insert(all.end(), names.begin(), names.end());
  return all;
}

// A shape as collision primitives of a link (`pose`: the shape's frame -> F_k),
// enclosing where a capsule or sphere cannot be exact, as URDF boxes and
// cylinders are: a box the capsule along its longest edge (radius: the
// half-diagonal of its cross-section), a cylinder or cone the capsule of its
// axis and radius, a mesh the capsule enclosing its vertices' bounding box.
void attached_primitives(const Shape& shape, const Eigen::Isometry3d& pose, const Field& f,
                         std::vector<LinkPrimitive>& out, std::vector<SolidPrimitive>& solids) {
  solid_of(shape, pose, solids);  // the solid as it is (what a sphere model fits)
  auto box_capsule = [&](const Eigen::Vector3d& centre, const Eigen::Matrix3d& R, const Eigen::Vector3d& h) {
    Eigen::Index axis = 0;
    h.maxCoeff(&axis);
    const Eigen::Vector3d half = R.col(axis) * h[axis];
    const double radius = std::sqrt(h.squaredNorm() - h[axis] * h[axis]);
    out.push_back(LinkPrimitive::capsule(pose * Eigen::Vector3d(centre - half), pose * Eigen::Vector3d(centre + half), radius));
  };
  switch (shape.kind()) {
    case ShapeKind::Sphere:
      out.push_back(LinkPrimitive::sphere(pose * shape.center(), shape.radius()));
      return;
    case ShapeKind::Capsule:
      out.push_back(LinkPrimitive::capsule(pose * shape.a(), pose * shape.b(), shape.radius()));
      return;
    case ShapeKind::Box:
      box_capsule(shape.center(), shape.rotation(), shape.half_size());
      return;
    case ShapeKind::Cylinder:
    case ShapeKind::Cone: {
      const Eigen::Vector3d half = shape.axis() * shape.half_size().z();
      out.push_back(LinkPrimitive::capsule(pose * Eigen::Vector3d(shape.center() - half),
                                           pose * Eigen::Vector3d(shape.center() + half), shape.radius()));
      return;
    }
    case ShapeKind::Mesh: {
      const Eigen::AlignedBox3d b = shape.bounds();
      box_capsule(b.center(), Eigen::Matrix3d::Identity(), 0.5 * b.sizes());
      return;
    }
    case ShapeKind::Plane:
      break;
  }
  f.fail("a bounded shape (sphere, box, capsule, cylinder, cone, mesh) to ride on a link", "a half-space");
}

// `arm.spheres: auto | none | {fit: auto | none, max_excess, max_spheres_per_primitive}`.
void read_spheres(const Field& f, ArmInfo& out) {
  const std::vector<std::string> fits{"auto", "none"};
  const std::string expected = "auto, none or {fit: auto, max_excess, max_spheres_per_primitive}";
  if (f.is_scalar()) {
    out.spheres = f.as_choice(fits, expected) == "auto";
    return;
  }
  if (!f.is_map()) f.fail(expected, f.describe());
  f.allow_only({"fit", "max_excess", "max_spheres_per_primitive"});
  out.spheres = !f.has("fit") || f.optional("fit").as_choice(fits, "auto or none") == "auto";
  if (f.has("max_excess")) out.sphere_fit.max_excess = f.optional("max_excess").as_positive();
  if (f.has("max_spheres_per_primitive")) {
    const Field n = f.optional("max_spheres_per_primitive");
    out.sphere_fit.max_spheres_per_primitive = n.as_int();
    if (out.sphere_fit.max_spheres_per_primitive < 1 || out.sphere_fit.max_spheres_per_primitive > 4096)
      n.fail("a number of spheres from 1 to 4096", std::to_string(out.sphere_fit.max_spheres_per_primitive));
  }
  try {
    check_sphere_fit_options(out.sphere_fit, f.path);
  } catch (const InputError&) {
    f.optional("max_excess").fail("a length > 0 (m, at most 1e6)", format_number(out.sphere_fit.max_excess));
  }
}

// `arm.attached: [{link, name, shapes, touch_links}]`: shapes in the URDF
// link's frame ride on its chain link.
void read_attached(const Field& arm, const UrdfArm& urdf, const std::string& source, ArmInfo& out) {
  if (!arm.has("attached")) return;
  const Field list = arm.optional("attached");
  const size_t n = list.sequence_size();
  const std::vector<std::string> names = urdf_arm_link_names(urdf);
  for (size_t i = 0; i < n; ++i) {
    const Field a = list.at(i);
    if (!a.is_map()) a.fail("a mapping {link, shapes, name, touch_links}", a.describe());
    a.allow_only({"link", "name", "shapes", "touch_links"});
    const Field lf = a.required("link", "the URDF link the object rides on");
    AttachedObject obj;
    obj.urdf_link = lf.as_string();
    obj.name = a.has("name") ? a.optional("name").as_string() : "attached[" + std::to_string(i + 1) + "]";
    if (obj.name.empty()) a.optional("name").fail("a name", "an empty string");
    UrdfLinkFrame frame;
    obj.link = urdf_body_of(urdf, obj.urdf_link, &frame);
    if (obj.link < 0) lf.fail("a link of the arm", "'" + obj.urdf_link + "'" + did_you_mean(obj.urdf_link, names));
    if (obj.link == 0)
      lf.fail("a link that moves with the arm (not base_link's body)", "'" + obj.urdf_link + "', fixed to the base");
    const Field shapes = a.required("shapes", "a list of 3D shapes in the link's frame");
    if (shapes.sequence_size(1) == 0) shapes.fail("at least one shape", "none");
    const Shapes read = read_shapes(shapes, source_directory(source));
    for (int k = 0; k < read.size(); ++k)
      attached_primitives(read[k], frame.pose, shapes.at(static_cast<size_t>(k)), obj.primitives, obj.solids);
    out.attached.push_back(std::move(obj));
  }
}

// `arm.ignore_link_pairs: [[a, b], ...]` (URDF links or attached objects by
// name) and the attached objects' `touch_links`, added to `disabled`.
void read_ignore_link_pairs(const Field& arm, const UrdfArm& urdf, const std::string& urdf_path, const ArmInfo& info,
                            std::set<std::pair<std::string, std::string>>& disabled) {
  std::vector<std::string> known = urdf_arm_link_names(urdf);
  for (const AttachedObject& a : info.attached) known.push_back(a.name);
  std::vector<std::string> in_file;
  bool read_file = false;
  auto check = [&](const Field& f) {
    const std::string name = f.as_string();
    if (std::find(known.begin(), known.end(), name) != known.end()) return name;
    if (!read_file) {
      in_file = urdf_link_names(read_description_file(urdf_path, f.path, "URDF file"));
      read_file = true;
    }
    if (std::find(in_file.begin(), in_file.end(), name) == in_file.end())
      f.fail("a link of the URDF or an attached object's name", "'" + name + "'" + did_you_mean(name, known));
    return name;  // in the URDF, off the arm: plays no part
  };
  if (arm.has("ignore_link_pairs")) {
    const Field pairs = arm.optional("ignore_link_pairs");
    const size_t n = pairs.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Field pr = pairs.at(i);
      if (!pr.is_sequence() || pr.node.size() != 2) pr.fail("a pair [link, link] of URDF link names", pr.describe());
      const std::string a = check(pr.at(0)), b = check(pr.at(1));
      if (a == b) pr.fail("two different links", "'" + a + "' twice");
      disabled.insert(std::minmax(a, b));
    }
  }
  if (arm.has("attached")) {
    const Field list = arm.optional("attached");
    for (size_t i = 0; i < info.attached.size(); ++i) {
      const Field touch = list.at(i).optional("touch_links");
      if (!touch.node.IsDefined() || touch.node.IsNull()) continue;
      const size_t n = touch.sequence_size();
      for (size_t t = 0; t < n; ++t) {
        const std::string name = check(touch.at(t));
        if (name != info.attached[i].name) disabled.insert(std::minmax(name, info.attached[i].name));
      }
    }
  }
}

// `arm: {urdf, base_link, tip_link, link_radius, ignore_self_pairs, joint_values}` (DESIGN.md, "Spatial arms").
Chain read_urdf_arm(const Field& arm, const std::string& source, ArmInfo* info) {
  arm.allow_only({"urdf", "base_link", "tip_link", "link_radius", "ignore_self_pairs", "joint_values", "srdf", "group",
                  "ignore_link_pairs", "attached", "spheres"});
  const Field file = arm.optional("urdf");
  const std::string written = file.as_string();
  if (written.empty()) file.fail("the path of a URDF file", "an empty string");
  const std::string path = resolve_path(source_directory(source), written);
  std::string base = arm.has("base_link") ? arm.optional("base_link").as_string() : "";
  std::string tip = arm.has("tip_link") ? arm.optional("tip_link").as_string() : "";
  if (arm.has("base_link") && base.empty()) arm.optional("base_link").fail("a link name", "an empty string");
  if (arm.has("tip_link") && tip.empty()) arm.optional("tip_link").fail("a link name", "an empty string");
  // `group`: the SRDF's group names the chain (base_link, tip_link).
  std::string srdf_path;
  if (arm.has("srdf")) {
    const Field srdf = arm.optional("srdf");
    const std::string srdf_written = srdf.as_string();
    if (srdf_written.empty()) srdf.fail("the path of an SRDF file", "an empty string");
    srdf_path = resolve_path(source_directory(source), srdf_written);
  }
  std::string group, group_tip;
  if (arm.has("group")) {
    const Field g = arm.optional("group");
    group = g.as_string();
    if (group.empty()) g.fail("the name of a group of arm.srdf", "an empty string");
    if (srdf_path.empty()) g.fail("a group of the SRDF file arm.srdf (give arm.srdf too)", "no arm.srdf");
    const SrdfGroup sg = srdf_group(read_description_file(srdf_path, arm.optional("srdf").path, "SRDF file"),
                                    read_description_file(path, file.path, "URDF file"), group, g.path + g.where(), srdf_path);
    if (!base.empty() && base != sg.base_link)
      arm.optional("base_link").fail("group " + g.node.Scalar() + "'s base link '" + sg.base_link + "' (or no base_link)",
                                     "'" + base + "'");
    base = sg.base_link;
    group_tip = sg.tip_link;
    if (tip.empty()) tip = sg.tip_link;
  }
  const Field values = arm.optional("joint_values");
  const std::map<std::string, double> joint_values = read_joint_values(values);
  const std::string prefix = arm.path.empty() ? "" : arm.path + ".";
  std::shared_ptr<UrdfArm> urdf;
  try {
    urdf = std::make_shared<UrdfArm>(load_urdf(path, base, tip, file.path + file.where(), prefix, joint_values));
  } catch (const InputError& e) {
    // A joint value's error gets its line.
    const std::string& f = e.field();
    const std::string head = values.path + ".";
    if (f.rfind(head, 0) != 0) throw;
    const std::string where = values.optional(f.substr(head.size())).where();
    const std::string msg = e.what();
    throw InputError::about(f, msg.substr(0, f.size()) + where + msg.substr(f.size()));
  }
  if (urdf->links.size() > kMaxLinks)
    file.fail("at most " + std::to_string(kMaxLinks) + " moving joints", std::to_string(urdf->links.size()));
  if (!group_tip.empty() && tip != group_tip) {
    // A tip_link beyond the group's tip: only fixed joints between them (the same moving joints).
    const UrdfArm of_group = load_urdf(path, base, group_tip, file.path + file.where(), prefix, joint_values);
    if (of_group.joint_names != urdf->joint_names)
      arm.optional("tip_link").fail("group " + group + "'s tip link '" + group_tip +
                                        "' or a link fixed to it (the group's moving joints)",
                                    "'" + tip + "'");
  }
  const size_t m = urdf->links.size();
  ArmInfo local;
  ArmInfo& out = info ? *info : local;
  out = ArmInfo{};
  if (arm.has("link_radius")) {
    const Field r = arm.optional("link_radius");
    if (r.is_scalar()) {
      out.link_radius.assign(m, r.as_positive());
    } else {
      if (!r.is_sequence() || r.node.size() != m)
        r.fail("a positive radius (m) or a list of " + std::to_string(m) + " (one per link)", r.describe());
      for (size_t k = 0; k < m; ++k) out.link_radius.push_back(r.at(k).as_positive());
    }
  }
  if (arm.has("ignore_self_pairs")) {
    const Field pairs = arm.optional("ignore_self_pairs");
    const size_t n = pairs.sequence_size();
    for (size_t i = 0; i < n; ++i) {
      const Field pr = pairs.at(i);
      if (!pr.is_sequence() || pr.node.size() != 2)
        pr.fail("a pair [i, j] of links (0 = base_link, 1.." + std::to_string(m) + ")", pr.describe());
      std::array<int, 2> ij{};
      for (size_t e = 0; e < 2; ++e) {
        ij[e] = pr.at(e).as_int();
        if (ij[e] < 0 || ij[e] > static_cast<int>(m))
          pr.at(e).fail("a link from 0 (base_link) to " + std::to_string(m), std::to_string(ij[e]));
      }
      if (ij[0] == ij[1]) pr.fail("two different links", "[" + std::to_string(ij[0]) + ", " + std::to_string(ij[1]) + "]");
      if (ij[0] > ij[1]) std::swap(ij[0], ij[1]);
      out.ignore_self_pairs.push_back(ij);
    }
  }
  out.group = group;
  if (arm.has("spheres")) read_spheres(arm.optional("spheres"), out);
  read_attached(arm, *urdf, source, out);
  const bool by_name = arm.has("ignore_link_pairs") || !out.attached.empty();
  std::set<std::pair<std::string, std::string>> disabled;
  if (arm.has("srdf")) {
    out.srdf = srdf_path;
    SrdfPairs read = load_srdf(out.srdf, *urdf, path, arm.optional("srdf").path);
    if (!by_name) {
      for (const auto& p : read.ignore)
        if (std::find(out.ignore_self_pairs.begin(), out.ignore_self_pairs.end(), p) == out.ignore_self_pairs.end())
          out.ignore_self_pairs.push_back(p);
      out.warnings = std::move(read.warnings);
    } else {
      out.warnings = std::move(read.skipped);
      disabled = std::move(read.disabled);
    }
  }
  if (by_name) {
    // arm.ignore_link_pairs, the attached objects' touch links and the SRDF's
    // pairs together, by the SRDF's conservative rule (io/read/srdf.hpp).
    read_ignore_link_pairs(arm, *urdf, path, out, disabled);
    std::vector<std::vector<std::string>> extra(m + 1);
    for (const AttachedObject& a : out.attached) extra[static_cast<size_t>(a.link)].push_back(a.name);
    SrdfPairs pairs = chain_pairs_from_links(*urdf, disabled, arm.has("srdf") ? arm.optional("srdf").path
                                                                              : arm.path + (arm.path.empty() ? "" : ".") +
                                                                                    "ignore_link_pairs",
                                             extra);
    for (const auto& p : pairs.ignore)
      if (std::find(out.ignore_self_pairs.begin(), out.ignore_self_pairs.end(), p) == out.ignore_self_pairs.end())
        out.ignore_self_pairs.push_back(p);
    out.warnings.insert(out.warnings.end(), pairs.warnings.begin(), pairs.warnings.end());
  }
  out.urdf = urdf;
  return urdf->chain();
}

}  // namespace

Chain read_arm(const Field& arm, double angle_scale, const std::string& source, ArmInfo* info) {
  if (!arm.is_map()) arm.fail("a mapping {planar: ...} or {urdf: ...}", arm.describe());
  if (arm.has("urdf")) {
    if (arm.has("planar")) arm.fail("either 'planar' or 'urdf'", "both");
    return read_urdf_arm(arm, source, info);
  }
  if (info) *info = ArmInfo{};
  if (!arm.has("planar")) {
    arm.allow_only({"planar", "urdf", "limits"});
    arm.required("planar", "a planar arm description (links, base) or 'urdf: file'");
  }
  arm.allow_only({"planar", "limits"});
  const Field planar = arm.required("planar", "a planar arm description (links, base)");
  planar.allow_only({"links", "base"});
  Eigen::Vector2d base = Eigen::Vector2d::Zero();
  if (planar.has("base")) base = planar.optional("base").as_vector(2);
  const Field links = planar.required("links", "a list of links or {count: N, length: ...}");
  std::vector<PlanarLink> parsed;
  if (links.is_sequence()) {
    const size_t n = links.sequence_size(1);
    if (n > kMaxLinks)
      links.fail("at most " + std::to_string(kMaxLinks) + " links", "a list of " + std::to_string(n));
    for (size_t k = 0; k < n; ++k) {
      const Field lk = links.at(k);
      if (lk.has("count")) lk.fail("a link {length, mass, com, inertia}", "a 'count' inside a list");
      parsed.push_back(read_planar_link(lk));
    }
  } else if (links.is_map()) {
    links.allow_only({"length", "mass", "com", "inertia", "count"});  // a misspelt 'count' is named as such
    const int count = links.required("count", "the number of identical links").as_int();
    if (count < 1 || count > static_cast<int>(kMaxLinks))
      links.optional("count").fail("a number of links from 1 to " + std::to_string(kMaxLinks),
                                   std::to_string(count));
    parsed.assign(static_cast<size_t>(count), read_planar_link(links));
  } else {
    links.fail("a list of links or {count: N, length: ...}", links.describe());
  }
  std::vector<JointLimits> limits;
  if (arm.has("limits")) {
    const Field lim = arm.optional("limits");
    const size_t n = lim.sequence_size();
    if (n != parsed.size())
      lim.fail("one [lower, upper] pair per joint (" + std::to_string(parsed.size()) + ")",
               "a list of " + std::to_string(n));
    for (size_t k = 0; k < n; ++k) {
      const Field pair = lim.at(k);
      const Eigen::VectorXd v = pair.as_vector(2) * angle_scale;
      if (!(v[0] < v[1]))
        pair.fail("lower < upper", "[" + format_number(v[0] / angle_scale) + ", " + format_number(v[1] / angle_scale) + "]");
      limits.push_back({v[0], v[1]});
    }
  }
  return with_prefix(planar.path + ".", [&] { return make_planar_chain(parsed, base, limits); });
}

std::vector<PointSpec> read_points(const Field& points) {
  std::vector<PointSpec> out;
  if (!points.node.IsDefined() || points.node.IsNull()) return out;
  const size_t n = points.sequence_size();
  if (n > kMaxPoints)
    points.fail("at most " + std::to_string(kMaxPoints) + " virtual points", "a list of " + std::to_string(n));
  for (size_t i = 0; i < n; ++i) {
    const Field p = points.at(i);
    if (!p.is_map()) p.fail("{joint: k}, {link: k, at: f} or {link: k, offset: [x, y]}", p.describe());
    if (p.has("joint")) {
      p.allow_only({"joint"});
      out.push_back(PointSpec::on_joint(p.optional("joint").as_int()));
    } else if (p.has("link")) {
      p.allow_only({"link", "at", "offset"});
      const int k = p.optional("link").as_int();
      if (p.has("at") && p.has("offset")) p.fail("either 'at' or 'offset'", "both");
      if (p.has("offset")) {
        const Field off = p.optional("offset");
        const size_t sz = off.sequence_size();
        if (sz != 2 && sz != 3) off.fail("[x, y] or [x, y, z]", off.describe());
        Eigen::Vector3d o = Eigen::Vector3d::Zero();
        o.head(static_cast<Eigen::Index>(sz)) = off.as_vector(static_cast<int>(sz));
        out.push_back(PointSpec::at_offset(k, o));
      } else {
        const double at = p.required("at", "a fraction 0 < at <= 1 of the link's length").as_double();
        out.push_back(PointSpec::on_link(k, at));
      }
    } else {
      // An empty mapping ({}) has no first key: begin() is end() then (fuzz_scenario found it).
      const auto first = p.node.begin();
      const bool any = first != p.node.end();
      const std::string key = any && first->first.IsScalar() ? first->first.Scalar() : "";
      p.fail("a key 'joint' or 'link'",
             any ? "a mapping with '" + key + "'" + did_you_mean(key, {"joint", "link"}) : p.describe());
    }
  }
  return out;
}

Task read_task(const Field& task) {
  const size_t n = task.sequence_size(1);
  std::vector<TaskAxis> axes;
  for (size_t i = 0; i < n; ++i) {
    const std::string s =
        task.at(i).as_choice({"x", "y", "z", "phi", "rz", "rx", "ry"}, "one of x, y, phi (planar) or x, y, z, rx, ry, rz");
    if (s == "x") axes.push_back(TaskAxis::X);
    else if (s == "y") axes.push_back(TaskAxis::Y);
    else if (s == "z") axes.push_back(TaskAxis::Z);
    else if (s == "phi" || s == "rz") axes.push_back(TaskAxis::RZ);
    else if (s == "rx") axes.push_back(TaskAxis::RX);
    else if (s == "ry") axes.push_back(TaskAxis::RY);
    else task.at(i).fail("one of x, y, phi (planar) or x, y, z, rx, ry, rz", "'" + s + "'");
  }
  return with_prefix(std::string(), [&] { return Task(axes); });
}

VirtualArms read_virtual_arms(const Field& root, double angle_scale, const std::string& source, ArmInfo* info) {
  Chain chain = read_arm(root.required("arm", "an arm description"), angle_scale, source, info);
  std::vector<PointSpec> points = read_points(root.optional("points"));
  // The default task: [x, y] on a planar arm, [x, y, z] on a spatial one.
  Task task = root.has("task")        ? read_task(root.optional("task"))
              : chain.is_planar()     ? Task::planar_xy()
                                      : Task::spatial_xyz();
  try {
    return VirtualArms(std::move(chain), points, std::move(task));
  } catch (const InputError& e) {
    if (e.field().rfind("task", 0) == 0) rethrow_with_line(e, "task", root.optional("task"));
    rethrow_with_line(e, "points", root.optional("points"));
  }
}

}  // namespace varm::io
