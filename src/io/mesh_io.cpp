#include "varm/io/mesh_io.hpp"

#include <cstdint>
#include <filesystem>
#include <string>
#include <system_error>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"

namespace varm::io {
namespace {

// Adds the triangles of `node` and its children, placed by their node
// transforms (identity for STL; OBJ groups may carry one).
void mesh_io_collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out,
                     const Eigen::Vector3d& scale, const Eigen::Isometry3d& pose) {
  const aiMatrix4x4 to_root = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D p = to_root * mesh.mVertices[v];
      out.vertices.push_back(pose * Eigen::Vector3d(p.x * scale.x(), p.y * scale.y(), p.z * scale.z()));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) mesh_io_collect(scene, *node.mChildren[c], to_root, out, scale, pose);
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path, const std::string& field, const Eigen::Vector3d& scale,
                            const Eigen::Isometry3d& pose) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(field, "a mesh file (STL or OBJ)", "no file '" + path + "'");
  if (!fs::is_regular_file(st)) throw InputError(field, "a mesh file (STL or OBJ)", "'" + path + "', which is not a regular file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    throw InputError(field, "a mesh file of at most " + std::to_string(kMaxMeshFileBytes >> 20) + " MiB",
                     "'" + path + "' of " + std::to_string(bytes >> 20) + " MiB");
  Assimp::Importer importer;
  // Remove everything but the geometry, triangulate polygons, join equal vertices.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (scene == nullptr || scene->mRootNode == nullptr)
    throw InputError(field, "a readable STL or OBJ mesh", "'" + path + "': " + importer.GetErrorString());
  std::size_t triangles = 0;
  for (unsigned k = 0; k < scene->mNumMeshes; ++k) triangles += scene->mMeshes[k]->mNumFaces;
  if (triangles > kMaxMeshTriangles)
    throw InputError(field, "at most " + std::to_string(kMaxMeshTriangles) + " triangles",
                     std::to_string(triangles) + " in '" + path + "'");
  TriangleMesh out;
  mesh_io_collect(*scene, *scene->mRootNode, aiMatrix4x4(), out, scale, pose);
  if (out.triangles.empty()) throw InputError(field, "a mesh with triangles", "none in '" + path + "'");
  return out;
}

}  // namespace varm::io
