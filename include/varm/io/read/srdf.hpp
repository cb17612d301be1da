#pragma once
// SRDF files (MoveIt's Semantic Robot Description Format) for URDF arms: the
// `<disable_collisions link1= link2= reason=/>` elements read as ignored
// self-collision pairs of the chain (`arm.srdf`, docs/FORMAT.md). Written from
// the pairs that sampling finds by io/write/srdf_writer.hpp (the `varm srdf`
// command).
//
// URDF links map to chain links through UrdfArm::link_names (chain link k+1's
// rigid body) and base_link's body (link 0: base_link and the links of its
// <collision> elements). A chain-link pair (i, j) is ignored only when every
// pair of URDF links with collision geometry between body i and body j is
// disabled (a body without geometry counts all its links); a pair disabled in
// part stays checked, with a warning.

#include <array>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "varm/io/read/urdf.hpp"
#include "varm/planning/self_collision_pairs.hpp"

namespace varm::io {

struct SrdfPairs {
  std::vector<std::array<int, 2>> ignore;  ///< chain-link pairs i < j (0 = base), sorted
  std::vector<std::string> warnings;       ///< pairs disabled in part; links not on the arm
  /// parse_srdf: the disabled pairs of URDF links of the arm, each (a, b) with a < b.
  std::set<std::pair<std::string, std::string>> disabled;
  std::vector<std::string> skipped;        ///< parse_srdf: the warnings of links not on the arm alone
};

/// The chain-link pairs that disabled URDF-link pairs (each (a, b) with a < b)
/// ignore, by the conservative rule above; names not on the arm play no part.
/// `extra[b]`: names of further geometry of body b (attached objects, by
/// their name), counted as links of that body with geometry. Warnings name `field`.
SrdfPairs chain_pairs_from_links(const UrdfArm& arm, const std::set<std::pair<std::string, std::string>>& disabled,
                                 const std::string& field, const std::vector<std::vector<std::string>>& extra = {});

/// An SRDF <group>: its chain's base and tip links.
struct SrdfGroup {
  std::string name, base_link, tip_link;
};
/// The group `group` of an SRDF text: a <chain base_link= tip_link=/>, or a
/// list of <joint>s (the SRDF's virtual joints skipped) forming one chain in
/// the URDF text `urdf_xml`: from the parent link of the first to the child
/// link of the last. InputError naming `field` for a group not in the file
/// (did you mean), joints not in the URDF, or joints that do not form one chain.
SrdfGroup srdf_group(const std::string& srdf_xml, const std::string& urdf_xml, const std::string& group,
                     const std::string& field = "arm.group", const std::string& source = "");

/// The URDF links of chain link `body` (0 = base) that carry <collision>
/// elements, or all of its links when none does.
std::vector<std::string> srdf_body_links(const UrdfArm& arm, int body);

/// Parses SRDF text for `arm`. `urdf_links`: every link of the URDF file (a
/// name among them but not on the arm is skipped with a warning). Throws
/// InputError naming `field` for malformed XML, a root that is not <robot>, a
/// disable_collisions without link1 or link2, or a link name that is not in
/// the URDF (with "did you mean").
SrdfPairs parse_srdf(const std::string& xml, const UrdfArm& arm, const std::vector<std::string>& urdf_links,
                     const std::string& field = "arm.srdf", const std::string& source = "");
/// Reads `path` (at most kMaxInputBytes) and parses it; the URDF's link
/// names come from `urdf_path`. InputError naming `field` when unreadable.
SrdfPairs load_srdf(const std::string& path, const UrdfArm& arm, const std::string& urdf_path,
                    const std::string& field = "arm.srdf");

/// The names of the <link> elements of a URDF text (for parse_srdf).
std::vector<std::string> urdf_link_names(const std::string& urdf_xml);

}  // namespace varm::io
