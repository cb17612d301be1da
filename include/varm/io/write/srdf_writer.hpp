#pragma once
// SRDF files written from the self-collision pairs that sampling finds
// (planning/self_collision_pairs.hpp; the `varm srdf` command). Read by io/read/srdf.hpp.

#include <string>

#include "varm/io/read/srdf.hpp"
#include "varm/io/read/urdf.hpp"
#include "varm/planning/self_collision_pairs.hpp"

namespace varm::io {

/// An SRDF document: <robot name> with one group (a chain from base_link to
/// tip_link) and a disable_collisions for every pair of URDF links with
/// geometry of each disabled chain-link pair (reason as MSA writes it), and
/// for the pairs within one rigid body ("Adjacent": they never move apart).
/// `comment` goes into an XML comment at the top.
std::string write_srdf(const UrdfArm& arm, const SelfPairsResult& pairs, const std::string& group,
                       const std::string& comment);

}  // namespace varm::io
