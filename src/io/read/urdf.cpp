#include "varm/io/read/urdf.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <sys/stat.h>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {
namespace {

// Collects urdfdom's console_bridge messages while it parses, so that they go
// into the InputError instead of onto the CLI's stderr.
class UrdfLogCapture : public console_bridge::OutputHandler {
 public:
  UrdfLogCapture() { console_bridge::useOutputHandler(this); }
  ~UrdfLogCapture() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfLogCapture(const UrdfLogCapture&) = delete;
  UrdfLogCapture& operator=(const UrdfLogCapture&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages_.empty()) messages_ += "; ";
    std::string t = text;
    while (!t.empty() && (t.back() == '\n' || t.back() == ' ')) t.pop_back();
    messages_ += t;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

Eigen::Isometry3d urdf_pose(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

std::string urdf_quoted(const std::string& s) { return "'" + s + "'"; }

std::string joint_type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

std::vector<std::string> all_link_names(const urdf::ModelInterface& model) {
  std::vector<std::string> names;
  for (const auto& kv : model.links_) names.push_back(kv.first);
  return names;
}

urdf::LinkConstSharedPtr find_link(const urdf::ModelInterface& model, const std::string& name,
                                   const std::string& field, const std::string& source) {
  urdf::LinkConstSharedPtr l = model.getLink(name);
  if (!l)
    throw InputError(field, "a link of " + source, urdf_quoted(name) + did_you_mean(name, all_link_names(model)));
  return l;
}

// Leaves of the tree below `link` (the link itself when it has no children),
// depth first in child order, by an explicit stack (any depth).
void collect_leaves(const urdf::LinkConstSharedPtr& root, std::vector<std::string>& out) {
  std::vector<urdf::LinkConstSharedPtr> stack{root};
  while (!stack.empty()) {
    const urdf::LinkConstSharedPtr link = stack.back();
    stack.pop_back();
    if (link->child_links.empty()) out.push_back(link->name);
    for (auto c = link->child_links.rbegin(); c != link->child_links.rend(); ++c) stack.push_back(*c);
  }
}

// One link of a rigid body, with its frame in the body's frame; `fixed`:
// reached through fixed joints only (else it rides on moving joints off the chain).
struct RigidPart {
  urdf::LinkConstSharedPtr link;
  Eigen::Isometry3d pose;
  bool fixed = true;
};

std::string urdf_vector_text(const urdf::Vector3& v) {
  return "(" + format_number(v.x) + ", " + format_number(v.y) + ", " + format_number(v.z) + ")";
}

bool urdf_within_range(const urdf::Vector3& v) {
  return std::abs(v.x) <= kMaxCoordinate && std::abs(v.y) <= kMaxCoordinate && std::abs(v.z) <= kMaxCoordinate;
}

// A joint's numbers before anything is normalised: an origin within ±1e6 m
// with a finite rotation, and a moving joint's axis within ±1e6 and not zero
// (|(0, 1e200, 0)| overflows: normalised, it would be zero).
void urdf_check_joint_numbers(const urdf::Joint& j, const std::string& field) {
  const urdf::Pose& o = j.parent_to_joint_origin_transform;
  if (!urdf_within_range(o.position))
    throw InputError(field, "joint " + urdf_quoted(j.name) + " with an origin " + kCoordinateRangeText,
                     "xyz " + urdf_vector_text(o.position));
  if (!std::isfinite(o.rotation.x) || !std::isfinite(o.rotation.y) || !std::isfinite(o.rotation.z) ||
      !std::isfinite(o.rotation.w))
    throw InputError(field, "joint " + urdf_quoted(j.name) + " with a finite origin rotation", "a non-finite one");
  const bool moving = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
                      j.type == urdf::Joint::PRISMATIC;
  if (!moving) return;
  const double n = std::sqrt(j.axis.x * j.axis.x + j.axis.y * j.axis.y + j.axis.z * j.axis.z);
  if (!urdf_within_range(j.axis) || !(n >= 1e-12))
    throw InputError(field, "joint " + urdf_quoted(j.name) + " with a non-zero axis of components within \u00b11e6",
                     "axis " + urdf_vector_text(j.axis));
}

// The unit axis of a moving joint (urdf_check_joint_numbers passed).
Eigen::Vector3d urdf_unit_axis(const urdf::Joint& j) {
  return Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
}

// The motion of a moving joint off the chain at `value`.
Eigen::Isometry3d urdf_joint_motion(const urdf::Joint& j, double value) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (j.type == urdf::Joint::PRISMATIC)
    t.translation() = value * urdf_unit_axis(j);
  else if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS)
    t.linear() = Eigen::AngleAxisd(value, urdf_unit_axis(j)).toRotationMatrix();
  return t;
}

// How a link off the chain is placed: at a value (moving joints off the
// chain), or not at all (why: a floating or planar joint, or a mimic of a
// chain joint).
struct UrdfPlacement {
  std::map<std::string, double> value;        // moving joints off the chain
  std::map<std::string, std::string> blocked;  // joint -> why its child cannot be placed
};

// `root` (a link on the chain) and every link hanging from it through joints
// that are not on the chain (`on_chain`: the chain's joint names), depth first
// in child order by an explicit stack. Links behind a joint in
// `placement.blocked` go to `left_out` (with collision elements only).
void urdf_collect_body(const urdf::LinkConstSharedPtr& root, const Eigen::Isometry3d& pose,
                       const std::map<std::string, bool>& on_chain, const UrdfPlacement& placement,
                       std::vector<RigidPart>& out,
                       std::vector<std::pair<urdf::LinkConstSharedPtr, std::string>>& left_out) {
  struct Item {
    urdf::LinkConstSharedPtr link;
    Eigen::Isometry3d pose;
    bool fixed;
    std::string blocked;  // non-empty: behind a joint that cannot be placed
  };
  std::vector<Item> stack{{root, pose, true, ""}};
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (it.blocked.empty())
      out.push_back({it.link, it.pose, it.fixed});
    else if (!it.link->collision_array.empty())
      left_out.push_back({it.link, it.blocked});
    for (auto c = it.link->child_links.rbegin(); c != it.link->child_links.rend(); ++c) {
      const urdf::JointConstSharedPtr& j = (*c)->parent_joint;
      if (!j || on_chain.count(j->name)) continue;  // the chain goes on: the next link's body
      Item next{*c, it.pose, it.fixed && j->type == urdf::Joint::FIXED, it.blocked};
      if (next.blocked.empty()) {
        const auto b = placement.blocked.find(j->name);
        if (b != placement.blocked.end()) {
          next.blocked = b->second;
        } else {
          const auto v = placement.value.find(j->name);
          next.pose = it.pose * urdf_pose(j->parent_to_joint_origin_transform) *
                      (v == placement.value.end() ? Eigen::Isometry3d::Identity() : urdf_joint_motion(*j, v->second));
        }
      }
      stack.push_back(std::move(next));
    }
  }
}

// A collision number: finite, >= 0 for sizes, within ±1e6 m.
void urdf_check_collision_number(const std::string& field, const std::string& link, size_t element,
                                 const char* what, double v, bool size) {
  if (std::isfinite(v) && std::abs(v) <= kMaxCoordinate && (!size || v >= 0)) return;
  throw InputError(field,
                   "link " + urdf_quoted(link) + "'s <collision> element " + std::to_string(element) + " with a " +
                       what + (size ? " from 0 to 1e6 m" : std::string(" ") + kCoordinateRangeText),
                   format_number(v));
}

std::vector<UrdfCollision> collisions_of(const std::vector<RigidPart>& body, const std::string& field) {
  std::vector<UrdfCollision> out;
  for (const RigidPart& part : body) {
    size_t element = 0;
    for (const auto& c : part.link->collision_array) {
      ++element;
      if (!c || !c->geometry) continue;
      const std::string& name = part.link->name;
      const urdf::Vector3& at = c->origin.position;
      for (double v : {at.x, at.y, at.z}) urdf_check_collision_number(field, name, element, "origin", v, false);
      UrdfCollision s;
      s.link = name;
      s.pose = part.pose * urdf_pose(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE:
          s.kind = UrdfCollision::Kind::Sphere;
          s.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
          urdf_check_collision_number(field, name, element, "sphere radius", s.radius, true);
          if (!(s.radius > 0.0))  // a sphere of radius 0 covers nothing (issue 29: a clear error)
            throw InputError(field,
                             "link " + urdf_quoted(name) + "'s <collision> element " + std::to_string(element) +
                                 " with a sphere radius > 0 (m)",
                             format_number(s.radius));
          break;
        case urdf::Geometry::BOX: {
          const urdf::Vector3& d = static_cast<const urdf::Box&>(*c->geometry).dim;
          s.kind = UrdfCollision::Kind::Box;
          s.size = Eigen::Vector3d(d.x, d.y, d.z);
          for (double v : {d.x, d.y, d.z}) urdf_check_collision_number(field, name, element, "box size", v, true);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          s.kind = UrdfCollision::Kind::Cylinder;
          s.radius = cy.radius;
          s.length = cy.length;
          urdf_check_collision_number(field, name, element, "cylinder radius", s.radius, true);
          urdf_check_collision_number(field, name, element, "cylinder length", s.length, true);
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& m = static_cast<const urdf::Mesh&>(*c->geometry);
          s.kind = UrdfCollision::Kind::Mesh;
          s.filename = m.filename;
          s.scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
          break;
        }
      }
      if (!s.pose.matrix().allFinite())
        throw InputError(field, "link " + urdf_quoted(name) + "'s <collision> element " + std::to_string(element) +
                                    " with a finite placement", "a non-finite one");
      out.push_back(s);
    }
  }
  return out;
}

// urdfdom drops a link's <collision> elements when it cannot read one (a
// decimal comma, a <collision> without <geometry>: sometimes with an error in
// its log, sometimes silently), and still returns the model. The elements as
// written (TinyXML, which urdfdom's Debian package depends on) against those
// read: a link that lost one is refused, naming it and urdfdom's log.
void urdf_check_collision_counts(const std::string& xml, const urdf::ModelInterface& model,
                                 const std::string& field, const std::string& log) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (!robot) return;  // urdfdom read it: nothing more to compare
  for (const TiXmlElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (!name) continue;
    size_t written = 0;
    for (const TiXmlElement* c = l->FirstChildElement("collision"); c; c = c->NextSiblingElement("collision")) ++written;
    const urdf::LinkConstSharedPtr link = model.getLink(name);
    size_t read = 0;
    if (link)
      for (const auto& c : link->collision_array) read += c && c->geometry ? 1 : 0;
    if (read == written) continue;
    throw InputError(field,
                     "every <collision> element of link " + urdf_quoted(name) + " read (it has " +
                         std::to_string(written) + ", urdfdom read " + std::to_string(read) + ")",
                     log.empty() ? std::string("one that urdfdom dropped without a message "
                                               "(a <collision> without <geometry>?)")
                                 : "one that urdfdom could not read: " + log);
  }
}

// Mass, centre of mass and inertia about it of a rigid body, in its frame:
// each URDF <inertial> (origin xyz + rpy, tensor in the rotated frame) moved
// to the body's frame and summed by the parallel axis theorem.
void fold_inertia(const std::vector<RigidPart>& body, LinkSpec& spec) {
  double mass = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  struct Part {
    double m;
    Eigen::Vector3d c;
    Eigen::Matrix3d i;
  };
  std::vector<Part> parts;
  for (const RigidPart& p : body) {
    const urdf::InertialSharedPtr& in = p.link->inertial;
    if (!in || !p.fixed) continue;  // links on moving joints off the chain are not folded
    const Eigen::Isometry3d frame = p.pose * urdf_pose(in->origin);
    Eigen::Matrix3d i;
    i << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
    const Eigen::Matrix3d r = frame.linear();
    parts.push_back({in->mass, frame.translation(), r * i * r.transpose()});
    mass += in->mass;
    first += in->mass * frame.translation();
  }
  spec.mass = mass;
  spec.com = mass > 0 ? Eigen::Vector3d(first / mass) : Eigen::Vector3d::Zero();
  spec.inertia.setZero();
  for (const Part& p : parts) {
    const Eigen::Vector3d d = p.c - spec.com;
    spec.inertia += p.i + p.m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  spec.inertia = 0.5 * (spec.inertia + spec.inertia.transpose());  // exactly symmetric
}

}  // namespace

Chain UrdfArm::chain() const { return Chain(links, Eigen::Isometry3d::Identity(), tip); }

UrdfArm parse_urdf(const std::string& xml, const std::string& source, const std::string& base_link,
                   const std::string& tip_link, const std::string& field, const std::string& field_prefix,
                   const std::map<std::string, double>& joint_values) {
  // Its names (links, joints) reach the JSON and the viewer: UTF-8, as the
  // documents (yaml_fields.hpp).
  if (const size_t bad = invalid_utf8_at(xml); bad != std::string::npos)
    throw InputError(field, "a URDF file in UTF-8",
                     urdf_quoted(source) + ", whose line " +
                         std::to_string(1 + std::count(xml.begin(), xml.begin() + static_cast<std::ptrdiff_t>(bad), '\n')) +
                         " has a byte that is not UTF-8");
  urdf::ModelInterfaceSharedPtr model;
  std::string log;
  {
    UrdfLogCapture capture;
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      model.reset();
      log = e.what();
    }
    if (log.empty()) log = capture.messages();
  }
  if (!model || !model->getRoot())
    throw InputError(field, "a URDF robot description (" + source + ")",
                     "one that urdfdom refuses" + (log.empty() ? std::string() : ": " + log));
  // A link owns its children (shared pointers): releasing a chain of 30,000
  // links would recurse 30,000 deep. Cut the ownership first, however this
  // function ends; the model's map still owns every link.
  struct UrdfTreeRelease {
    urdf::ModelInterface& model;
    ~UrdfTreeRelease() {
      for (auto& kv : model.links_) kv.second->child_links.clear();
    }
  } release{*model};
  urdf_check_collision_counts(xml, *model, field, log);
  for (const auto& kv : model->joints_) urdf_check_joint_numbers(*kv.second, field);

  UrdfArm arm;
  arm.source = source;
  arm.robot = model->getName();
  const std::string base_field = field_prefix + "base_link";
  const std::string tip_field = field_prefix + "tip_link";
  const urdf::LinkConstSharedPtr base =
      base_link.empty() ? model->getRoot() : find_link(*model, base_link, base_field, source);
  arm.base_link = base->name;

  urdf::LinkConstSharedPtr tip;
  if (tip_link.empty()) {
    std::vector<std::string> leaves;
    collect_leaves(base, leaves);
    if (leaves.size() > 1) {
      std::string list;
      for (size_t i = 0; i < leaves.size(); ++i) list += (i ? ", " : "") + leaves[i];
      throw InputError(tip_field,
                       "the tip link: the tree below " + urdf_quoted(arm.base_link) + " has " +
                           std::to_string(leaves.size()) + " leaves (" + list + ")",
                       "nothing");
    }
    tip = model->getLink(leaves.front());
  } else {
    tip = find_link(*model, tip_link, tip_field, source);
  }
  arm.tip_link = tip->name;

  // The joints from the base to the tip, walking up from the tip.
  std::vector<urdf::JointConstSharedPtr> path;
  urdf::LinkConstSharedPtr at = tip;
  while (at && at != base) {
    path.push_back(at->parent_joint);
    at = at->getParent();
  }
  if (!at || tip == base)
    throw InputError(tip_field, "a link below base_link " + urdf_quoted(arm.base_link),
                     urdf_quoted(arm.tip_link) + (tip == base ? ", the base itself" : ", which is not below it"));
  std::reverse(path.begin(), path.end());

  Eigen::Isometry3d folded = Eigen::Isometry3d::Identity();  // fixed joints since the last moving one
  std::vector<urdf::LinkConstSharedPtr> moving_links;
  for (const urdf::JointConstSharedPtr& j : path) {
    const Eigen::Isometry3d origin = urdf_pose(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      folded = folded * origin;
      continue;
    }
    const bool moving = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS ||
                        j->type == urdf::Joint::PRISMATIC;
    if (!moving)
      throw InputError(field, "revolute, continuous, prismatic or fixed joints between " + urdf_quoted(arm.base_link) +
                                  " and " + urdf_quoted(arm.tip_link),
                       "joint " + urdf_quoted(j->name) + " of type " + joint_type_name(j->type));
    if (j->mimic)
      throw InputError(field, "independent joints between " + urdf_quoted(arm.base_link) + " and " + urdf_quoted(arm.tip_link),
                       "joint " + urdf_quoted(j->name) + ", which mimics " + urdf_quoted(j->mimic->joint_name));
    LinkSpec spec;
    spec.joint = j->type == urdf::Joint::PRISMATIC ? JointType::Prismatic : JointType::Revolute;
    spec.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
    spec.origin = folded * origin;
    spec.length = 0.0;
    const bool continuous = j->type == urdf::Joint::CONTINUOUS;
    if (!continuous && j->limits)
      spec.limits = JointLimits{j->limits->lower, j->limits->upper,
                                j->limits->velocity > 0 ? j->limits->velocity : std::numeric_limits<double>::infinity()};
    if (spec.limits && !(spec.limits->lower < spec.limits->upper))
      throw InputError(field, "joint " + urdf_quoted(j->name) + " with limits lower < upper",
                       "lower " + format_number(spec.limits->lower) + ", upper " + format_number(spec.limits->upper));
    const double inf = std::numeric_limits<double>::infinity();
    arm.velocity_limits.push_back(j->limits && j->limits->velocity > 0 ? j->limits->velocity : inf);
    arm.effort_limits.push_back(j->limits && j->limits->effort > 0 ? j->limits->effort : inf);
    arm.continuous.push_back(continuous);
    arm.joint_names.push_back(j->name);
    arm.links.push_back(spec);
    moving_links.push_back(model->getLink(j->child_link_name));
    folded = Eigen::Isometry3d::Identity();
  }
  if (arm.links.empty())
    throw InputError(tip_field, "a tip link with a moving joint between it and " + urdf_quoted(arm.base_link),
                     urdf_quoted(arm.tip_link) + ", reached through fixed joints only");
  arm.tip = folded;

  // The moving joints off the chain at their values (DESIGN.md, "Spatial
  // arms"): given, or 0 clamped into the limits; a mimic joint follows its
  // master (value = multiplier * master + offset).
  std::map<std::string, bool> on_chain;  // the chain's moving joints
  for (const urdf::JointConstSharedPtr& j : path)
    if (j->type != urdf::Joint::FIXED) on_chain[j->name] = true;
  auto is_moving = [](const urdf::Joint& j) {
    return j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS || j.type == urdf::Joint::PRISMATIC;
  };
  std::vector<std::string> settable;  // the joints `joint_values` may name
  for (const auto& kv : model->joints_)
    if (is_moving(*kv.second) && !on_chain.count(kv.first) && !kv.second->mimic) settable.push_back(kv.first);
  for (const auto& [name, value] : joint_values) {
    const std::string vfield = field_prefix + "joint_values." + name;
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    if (!j)
      throw InputError(vfield, "a moving joint of " + source + " off the chain",
                       urdf_quoted(name) + did_you_mean(name, settable));
    if (on_chain.count(name))
      throw InputError(vfield, "a joint off the chain (a chain joint's value is the configuration)",
                       "joint " + urdf_quoted(name) + ", on the chain");
    if (!is_moving(*j))
      throw InputError(vfield, "a revolute, continuous or prismatic joint",
                       "joint " + urdf_quoted(name) + " of type " + joint_type_name(j->type));
    if (j->mimic)
      throw InputError(vfield, "an independent joint (a mimic joint follows its master)",
                       "joint " + urdf_quoted(name) + ", which mimics " + urdf_quoted(j->mimic->joint_name));
    if (j->type != urdf::Joint::CONTINUOUS && j->limits && (value < j->limits->lower || value > j->limits->upper))
      throw InputError(vfield,
                       "a value within joint " + urdf_quoted(name) + "'s limits [" + format_number(j->limits->lower) +
                           ", " + format_number(j->limits->upper) + "]",
                       format_number(value));
    if (!(std::abs(value) <= kMaxCoordinate))
      throw InputError(vfield, "a joint value within \u00b11e6", format_number(value));
  }
  UrdfPlacement placement;
  auto own_value = [&](const urdf::Joint& j) {
    const auto given = joint_values.find(j.name);
    if (given != joint_values.end()) return given->second;
    if (j.type == urdf::Joint::CONTINUOUS || !j.limits) return 0.0;
    return std::clamp(0.0, j.limits->lower, j.limits->upper);
  };
  for (const auto& kv : model->joints_) {
    const urdf::Joint& j = *kv.second;
    if (on_chain.count(j.name)) continue;
    if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR) {
      placement.blocked[j.name] = "behind " + joint_type_name(j.type) + " joint " + urdf_quoted(j.name);
      continue;
    }
    if (!is_moving(j)) continue;
    // Follow the mimic chain to an independent joint (at most one step per joint: longer is a cycle).
    const urdf::Joint* at_joint = &j;
    double multiplier = 1.0, offset = 0.0;
    size_t steps = 0;
    while (at_joint->mimic) {
      const std::string& master = at_joint->mimic->joint_name;
      const urdf::JointConstSharedPtr m = model->getJoint(master);
      if (!m || !is_moving(*m))
        throw InputError(field, "mimic joints that follow a revolute, continuous or prismatic joint",
                         "joint " + urdf_quoted(at_joint->name) + ", which mimics " + urdf_quoted(master) +
                             (m ? " of type " + joint_type_name(m->type) : ", no joint of " + source));
      if (++steps > model->joints_.size())
        throw InputError(field, "mimic joints without a cycle", "joint " + urdf_quoted(j.name) + "'s mimic chain loops");
      offset += multiplier * at_joint->mimic->offset;
      multiplier *= at_joint->mimic->multiplier;
      at_joint = m.get();
    }
    if (on_chain.count(at_joint->name)) {
      placement.blocked[j.name] = "behind joint " + urdf_quoted(j.name) + ", which mimics the chain's joint " +
                                  urdf_quoted(at_joint->name);
      continue;
    }
    const double value = multiplier * own_value(*at_joint) + offset;
    if (!std::isfinite(value) || std::abs(value) > kMaxCoordinate)
      throw InputError(field, "mimic joint " + urdf_quoted(j.name) + " at a value within \u00b11e6", format_number(value));
    placement.value[j.name] = value;
    arm.joint_values.push_back({j.name, value, j.mimic ? j.mimic->joint_name : std::string()});
  }

  // Each body: the chain link's URDF link, then what hangs from it through
  // fixed joints, then what it carries on moving joints off the chain.
  std::vector<std::pair<urdf::LinkConstSharedPtr, std::string>> blocked;
  std::map<std::string, bool> carried;
  auto body_of = [&](const urdf::LinkConstSharedPtr& root, std::vector<std::string>& names,
                     std::vector<UrdfLinkFrame>& frames) {
    std::vector<RigidPart> body;
    urdf_collect_body(root, Eigen::Isometry3d::Identity(), on_chain, placement, body, blocked);
    std::stable_partition(body.begin() + 1, body.end(), [](const RigidPart& p) { return p.fixed; });
    for (const RigidPart& p : body) {
      names.push_back(p.link->name);
      frames.push_back({p.pose, p.fixed});
      carried[p.link->name] = true;
    }
    return body;
  };
  arm.base_collisions = collisions_of(body_of(base, arm.base_link_names, arm.base_link_frames), field);
  for (size_t k = 0; k < moving_links.size(); ++k) {
    std::vector<std::string> names;
    std::vector<UrdfLinkFrame> frames;
    const std::vector<RigidPart> body = body_of(moving_links[k], names, frames);
    arm.link_names.push_back(names);
    arm.link_frames.push_back(std::move(frames));
    arm.collisions.push_back(collisions_of(body, field));
    fold_inertia(body, arm.links[k]);
  }
  std::map<std::string, std::string> why;
  for (const auto& [link, reason] : blocked) why[link->name] = reason;
  for (const auto& kv : model->links_) {
    const bool geometry = std::any_of(kv.second->collision_array.begin(), kv.second->collision_array.end(),
                                      [](const urdf::CollisionSharedPtr& c) { return c && c->geometry; });
    if (!geometry || carried.count(kv.first)) continue;
    const auto w = why.find(kv.first);
    arm.left_out.push_back({kv.first, w != why.end() ? w->second : "not below base_link " + urdf_quoted(arm.base_link)});
  }

  // The chain's own checks (inertia, axis, sizes), named by the URDF joint.
  try {
    (void)arm.chain();
  } catch (const InputError& e) {
    std::string joint;
    const std::string& f = e.field();
    if (f.rfind("links[", 0) == 0) {
      const size_t k = std::stoul(f.substr(6));
      if (k >= 1 && k <= arm.joint_names.size())
        joint = " (joint " + urdf_quoted(arm.joint_names[k - 1]) + ", link " + urdf_quoted(arm.link_names[k - 1].front()) + ")";
    }
    throw InputError::about(field, field + ": " + source + joint + ": " + e.what());
  }
  return arm;
}

std::string read_description_file(const std::string& path, const std::string& field, const std::string& what) {
  struct stat st{};
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(field, "a readable " + what, urdf_quoted(path) + ", " + path_error_text(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(field, "a readable " + what, urdf_quoted(path) + ", a directory");
  if (S_ISREG(st.st_mode) && static_cast<unsigned long long>(st.st_size) > kMaxInputBytes)
    throw InputError(field, "a " + what + " of at most " + std::to_string(kMaxInputBytes) + " bytes",
                     urdf_quoted(path) + " of " + std::to_string(st.st_size) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(field, "a readable " + what, urdf_quoted(path) + ", which cannot be opened");
  // At most kMaxInputBytes + 1 bytes: a device or pipe without end (/dev/zero)
  // is refused, not read forever.
  std::string text;
  char buffer[1 << 16];
  while (in && text.size() <= kMaxInputBytes) {
    in.read(buffer, sizeof buffer);
    text.append(buffer, static_cast<size_t>(in.gcount()));
  }
  if (text.size() > kMaxInputBytes)
    throw InputError(field, "a " + what + " of at most " + std::to_string(kMaxInputBytes) + " bytes",
                     urdf_quoted(path) + ", which has more");
  return text;
}

UrdfArm load_urdf(const std::string& path, const std::string& base_link, const std::string& tip_link,
                  const std::string& field, const std::string& field_prefix,
                  const std::map<std::string, double>& joint_values) {
  require_utf8(path, field, "a URDF file name");
  const std::string text = read_description_file(path, field, "URDF file");
  return parse_urdf(text, path, base_link, tip_link, field, field_prefix, joint_values);
}

}  // namespace varm::io
