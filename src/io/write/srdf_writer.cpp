#include "varm/io/write/srdf_writer.hpp"

#include <tinyxml.h>

namespace varm::io {

std::string write_srdf(const UrdfArm& arm, const SelfPairsResult& pairs, const std::string& group,
                       const std::string& comment) {
  TiXmlDocument doc;
  doc.LinkEndChild(new TiXmlDeclaration("1.0", "utf-8", ""));
  doc.LinkEndChild(new TiXmlComment((" " + comment + " ").c_str()));
  auto* robot = new TiXmlElement("robot");
  robot->SetAttribute("name", arm.robot);
  doc.LinkEndChild(robot);
  auto* g = new TiXmlElement("group");
  g->SetAttribute("name", group);
  auto* chain = new TiXmlElement("chain");
  chain->SetAttribute("base_link", arm.base_link);
  chain->SetAttribute("tip_link", arm.tip_link);
  g->LinkEndChild(chain);
  robot->LinkEndChild(g);
  auto add = [&](const std::string& a, const std::string& b, const char* reason) {
    auto* d = new TiXmlElement("disable_collisions");
    d->SetAttribute("link1", a);
    d->SetAttribute("link2", b);
    d->SetAttribute("reason", reason);
    robot->LinkEndChild(d);
  };
  const int m = arm.dof();
  robot->LinkEndChild(new TiXmlComment(" Links of one rigid body (fixed joints): they never move apart. "));
  for (int b = 0; b <= m; ++b) {
    const std::vector<std::string> names = srdf_body_links(arm, b);
    for (size_t x = 0; x < names.size(); ++x)
      for (size_t y = x + 1; y < names.size(); ++y) add(names[x], names[y], "Adjacent");
  }
  robot->LinkEndChild(new TiXmlComment(" Pairs of chain links, found by sampling. "));
  for (const DisabledPair& p : pairs.disabled) {
    const std::vector<std::string> li = srdf_body_links(arm, p.links[0]), lj = srdf_body_links(arm, p.links[1]);
    for (const std::string& a : li)
      for (const std::string& b : lj) add(a, b, to_string(p.reason));
  }
  TiXmlPrinter printer;
  printer.SetIndent("  ");
  doc.Accept(&printer);
  std::string text = printer.Str();
  if (text.empty() || text.back() != '\n') text += '\n';
  return text;
}

}  // namespace varm::io
