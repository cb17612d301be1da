#include "varm/io/read/srdf.hpp"

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <utility>

#include <sys/stat.h>

#include <tinyxml.h>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm::io {
namespace {

std::string srdf_quoted(const std::string& s) { return "'" + s + "'"; }

// TinyXML parses nested elements recursively: the text's element nesting is
// bounded first (a conservative count: "<x" opens, "</" and "/>" close).
int srdf_max_nesting(const std::string& xml) {
  int depth = 0, deepest = 0;
  for (size_t i = 0; i + 1 < xml.size(); ++i) {
    if (xml[i] == '<') {
      const char c = xml[i + 1];
      if (c == '/') --depth;
      else if (c != '!' && c != '?') deepest = std::max(deepest, ++depth);
    } else if (xml[i] == '/' && xml[i + 1] == '>') {
      --depth;
    }
  }
  return deepest;
}

TiXmlDocument srdf_parse_xml(const std::string& xml, const std::string& field, const std::string& what) {
  if (srdf_max_nesting(xml) > kMaxNesting)
    throw InputError(field, what + " nested at most " + std::to_string(kMaxNesting) + " elements deep",
                     "deeper nesting");
  TiXmlDocument doc;
  doc.Parse(xml.c_str(), nullptr, TIXML_ENCODING_UTF8);
  if (doc.Error())
    throw InputError(field, what, "malformed XML (" + std::string(doc.ErrorDesc()) + " at line " +
                                      std::to_string(doc.ErrorRow()) + ", column " + std::to_string(doc.ErrorCol()) +
                                      ")");
  if (!doc.RootElement()) throw InputError(field, what, "no XML element");
  return doc;
}

// Every URDF link of chain link `body` (0 = base: base_link and its collisions' links).
std::vector<std::string> srdf_all_body_links(const UrdfArm& arm, int body) {
  std::vector<std::string> out;
  if (body == 0) {
    out.push_back(arm.base_link);
    for (const UrdfCollision& c : arm.base_collisions)
      if (std::find(out.begin(), out.end(), c.link) == out.end()) out.push_back(c.link);
    return out;
  }
  return arm.link_names[static_cast<size_t>(body - 1)];
}

std::string srdf_pair_text(int i, int j) { return "[" + std::to_string(i) + ", " + std::to_string(j) + "]"; }

}  // namespace

std::vector<std::string> srdf_body_links(const UrdfArm& arm, int body) {
  const std::vector<UrdfCollision>& cs =
      body == 0 ? arm.base_collisions : arm.collisions[static_cast<size_t>(body - 1)];
  std::vector<std::string> out;
  // In the order of the body's links, each once.
  for (const std::string& name : srdf_all_body_links(arm, body))
    if (std::any_of(cs.begin(), cs.end(), [&](const UrdfCollision& c) { return c.link == name; }))
      out.push_back(name);
  return out.empty() ? srdf_all_body_links(arm, body) : out;
}

std::vector<std::string> urdf_link_names(const std::string& urdf_xml) {
  std::vector<std::string> names;
  const TiXmlDocument doc = srdf_parse_xml(urdf_xml, "arm.urdf", "a URDF robot description");
  for (const TiXmlElement* l = doc.RootElement()->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (const char* n = l->Attribute("name")) names.emplace_back(n);
  return names;
}

SrdfPairs chain_pairs_from_links(const UrdfArm& arm, const std::set<std::pair<std::string, std::string>>& disabled,
                                 const std::string& field, const std::vector<std::vector<std::string>>& extra) {
  const int m = arm.dof();
  std::map<std::string, int> body_of;
  for (int b = 0; b <= m; ++b) {
    for (const std::string& name : srdf_all_body_links(arm, b)) body_of.emplace(name, b);
    if (static_cast<size_t>(b) < extra.size())
      for (const std::string& name : extra[static_cast<size_t>(b)]) body_of.emplace(name, b);
  }
  auto geometry_links = [&](int b) {
    std::vector<std::string> out = srdf_body_links(arm, b);
    if (static_cast<size_t>(b) < extra.size() && !extra[static_cast<size_t>(b)].empty()) {
      // A body without URDF geometry but with attached objects: the objects are its geometry.
      const std::vector<UrdfCollision>& cs = b == 0 ? arm.base_collisions : arm.collisions[static_cast<size_t>(b - 1)];
      if (cs.empty()) out.clear();
      out.insert(out.end(), extra[static_cast<size_t>(b)].begin(), extra[static_cast<size_t>(b)].end());
    }
    return out;
  };
  SrdfPairs out;
  std::set<std::pair<int, int>> mentioned;
  for (const auto& d : disabled) {
    const auto a = body_of.find(d.first), b = body_of.find(d.second);
    if (a == body_of.end() || b == body_of.end()) continue;
    if (a->second != b->second) mentioned.insert(std::minmax(a->second, b->second));
  }
  for (const auto& [i, j] : mentioned) {
    const std::vector<std::string> li = geometry_links(i), lj = geometry_links(j);
    std::vector<std::string> missing;
    for (const std::string& a : li)
      for (const std::string& b : lj)
        if (!disabled.count(std::minmax(a, b))) missing.push_back(a + "/" + b);
    if (missing.empty()) {
      out.ignore.push_back({i, j});
      continue;
    }
    const size_t total = li.size() * lj.size();
    std::string list;
    for (size_t k = 0; k < missing.size() && k < 4; ++k) list += (k ? ", " : "") + missing[k];
    if (missing.size() > 4) list += ", ...";
    out.warnings.push_back(field + ": chain links " + srdf_pair_text(i, j) + " are disabled in part (" +
                           std::to_string(total - missing.size()) + " of " + std::to_string(total) +
                           " pairs of their URDF links with geometry; not " + list + "): the pair is still checked");
  }
  return out;
}

SrdfPairs parse_srdf(const std::string& xml, const UrdfArm& arm, const std::vector<std::string>& urdf_links,
                     const std::string& field, const std::string& source) {
  const std::string what = "an SRDF robot description" + (source.empty() ? "" : " (" + source + ")");
  const TiXmlDocument doc = srdf_parse_xml(xml, field, what);
  const TiXmlElement* root = doc.RootElement();
  if (root->ValueStr() != "robot") throw InputError(field, what + " with a <robot> root", "<" + root->ValueStr() + ">");

  // Every URDF link of the arm.
  const int m = arm.dof();
  std::set<std::string> on_arm_links;
  std::vector<std::string> arm_links;
  for (int b = 0; b <= m; ++b)
    for (const std::string& name : srdf_all_body_links(arm, b))
      if (on_arm_links.insert(name).second) arm_links.push_back(name);

  std::set<std::pair<std::string, std::string>> disabled;
  std::set<std::string> off_arm;
  for (const TiXmlElement* e = root->FirstChildElement("disable_collisions"); e;
       e = e->NextSiblingElement("disable_collisions")) {
    const std::string at = field + " (" + (source.empty() ? std::string() : source + " ") + "line " +
                           std::to_string(e->Row()) + ")";
    std::string names[2];
    bool on_arm = true;
    for (int k = 0; k < 2; ++k) {
      const char* attribute = k == 0 ? "link1" : "link2";
      const char* v = e->Attribute(attribute);
      if (!v) throw InputError(at, "<disable_collisions> with link1 and link2", "no " + std::string(attribute));
      names[k] = v;
      if (on_arm_links.count(names[k])) continue;
      if (std::find(urdf_links.begin(), urdf_links.end(), names[k]) == urdf_links.end())
        throw InputError(at, "a link of " + (arm.source.empty() ? std::string("the URDF") : arm.source) + " in " +
                                 attribute,
                         srdf_quoted(names[k]) + did_you_mean(names[k], arm_links));
      off_arm.insert(names[k]);
      on_arm = false;
    }
    if (on_arm) disabled.insert(std::minmax(names[0], names[1]));
  }
  SrdfPairs out = chain_pairs_from_links(arm, disabled, field);
  std::vector<std::string> warnings;
  for (const std::string& name : off_arm)
    warnings.push_back(field + ": link " + srdf_quoted(name) +
                       " is in the URDF but not on the arm's collision model; its disable_collisions are skipped");
  out.skipped = warnings;
  warnings.insert(warnings.end(), out.warnings.begin(), out.warnings.end());
  out.warnings = std::move(warnings);
  out.disabled = std::move(disabled);
  return out;
}

SrdfGroup srdf_group(const std::string& srdf_xml, const std::string& urdf_xml, const std::string& group,
                     const std::string& field, const std::string& source) {
  const std::string what = "an SRDF robot description" + (source.empty() ? "" : " (" + source + ")");
  const TiXmlDocument doc = srdf_parse_xml(srdf_xml, field, what);
  const TiXmlElement* root = doc.RootElement();
  if (root->ValueStr() != "robot") throw InputError(field, what + " with a <robot> root", "<" + root->ValueStr() + ">");
  std::vector<std::string> names;
  const TiXmlElement* g = nullptr;
  for (const TiXmlElement* e = root->FirstChildElement("group"); e; e = e->NextSiblingElement("group")) {
    const char* n = e->Attribute("name");
    if (!n) continue;
    names.emplace_back(n);
    if (group == n && !g) g = e;
  }
  if (!g)
    throw InputError(field, "a <group name=...> of " + (source.empty() ? std::string("the SRDF") : source),
                     srdf_quoted(group) + (names.empty() ? std::string(" (the SRDF has no group)") : did_you_mean(group, names)));
  const std::string at = field + " (" + (source.empty() ? std::string() : source + " ") + "line " + std::to_string(g->Row()) + ")";
  if (const TiXmlElement* c = g->FirstChildElement("chain")) {
    const char* base = c->Attribute("base_link");
    const char* tip = c->Attribute("tip_link");
    if (!base || !tip) throw InputError(at, "<chain base_link= tip_link=/> in group " + srdf_quoted(group), "a <chain> without both");
    return {group, base, tip};
  }
  // A list of joints: the chain they form, from the parent of the first to the child of the last.
  std::map<std::string, std::pair<std::string, std::string>> joints;  // name -> parent, child
  const TiXmlDocument urdf = srdf_parse_xml(urdf_xml, field, "a URDF robot description");
  for (const TiXmlElement* j = urdf.RootElement()->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* n = j->Attribute("name");
    const TiXmlElement* p = j->FirstChildElement("parent");
    const TiXmlElement* c = j->FirstChildElement("child");
    if (n && p && c && p->Attribute("link") && c->Attribute("link")) joints[n] = {p->Attribute("link"), c->Attribute("link")};
  }
  std::set<std::string> virtual_joints;
  for (const TiXmlElement* v = root->FirstChildElement("virtual_joint"); v; v = v->NextSiblingElement("virtual_joint"))
    if (const char* n = v->Attribute("name")) virtual_joints.insert(n);
  std::vector<std::pair<std::string, std::string>> edges;
  std::vector<std::string> known;
  for (const auto& kv : joints) known.push_back(kv.first);
  for (const TiXmlElement* j = g->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* n = j->Attribute("name");
    if (!n) throw InputError(at, "<joint name=...> in group " + srdf_quoted(group), "a <joint> without a name");
    if (virtual_joints.count(n)) continue;  // the robot's place in the world, not a joint of the chain
    const auto it = joints.find(n);
    if (it == joints.end())
      throw InputError(at, "joints of the URDF in group " + srdf_quoted(group), srdf_quoted(n) + did_you_mean(n, known));
    edges.push_back(it->second);
  }
  if (edges.empty())
    throw InputError(at, "group " + srdf_quoted(group) + " as a <chain base_link= tip_link=/> or a list of <joint>s",
                     "neither (subgroups and <link> lists are not read)");
  std::set<std::string> parents, children;
  for (const auto& e : edges) {
    parents.insert(e.first);
    children.insert(e.second);
  }
  std::vector<std::string> bases, tips;
  for (const auto& e : edges) {
    if (!children.count(e.first) && std::find(bases.begin(), bases.end(), e.first) == bases.end()) bases.push_back(e.first);
    if (!parents.count(e.second)) tips.push_back(e.second);
  }
  if (bases.size() != 1 || tips.size() != 1 || edges.size() != children.size())
    throw InputError(at, "group " + srdf_quoted(group) + "'s joints forming one chain (one base link, one tip link)",
                     std::to_string(bases.size()) + " base link(s) and " + std::to_string(tips.size()) + " tip link(s)");
  return {group, bases.front(), tips.front()};
}

SrdfPairs load_srdf(const std::string& path, const UrdfArm& arm, const std::string& urdf_path,
                    const std::string& field) {
  const std::string text = read_description_file(path, field, "SRDF file");
  const std::vector<std::string> links = urdf_link_names(read_description_file(urdf_path, field, "URDF file"));
  return parse_srdf(text, arm, links, field, path);
}

}  // namespace varm::io
