#pragma once
// Triangle mesh files (STL ascii or binary, OBJ) read with assimp: the only
// place that reads mesh files.

#include <string>

#include <Eigen/Geometry>

#include "varm/geometry/shapes.hpp"

namespace varm::io {

/// Reads the triangles of `path` (faces with more than three vertices are
/// triangulated, duplicate vertices joined), scales the vertices by `scale`
/// then places them with `pose`. Throws InputError naming `field` (e.g.
/// "obstacles[3].mesh.file (line 7)"): a missing or unreadable file, one over
/// kMaxMeshFileBytes, a file
/// assimp cannot parse, no triangles, more than kMaxMeshTriangles triangles.
TriangleMesh read_mesh_file(const std::string& path, const std::string& field,
                            const Eigen::Vector3d& scale = Eigen::Vector3d::Ones(),
                            const Eigen::Isometry3d& pose = Eigen::Isometry3d::Identity());

}  // namespace varm::io
