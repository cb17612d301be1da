#include "varm/io/read/mesh_io.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "varm/error.hpp"
#include "varm/input_limits.hpp"
#include "varm/io/read/yaml_fields.hpp"

namespace varm::io {
namespace {

// Assimp's file access, for regular files only: a FIFO, a device or /dev/stdin
// (named as the mesh or by an OBJ's mtllib) is not there for the importer,
// which would otherwise block on it or read it without end.
class RegularFilesOnly : public Assimp::DefaultIOSystem {
 public:
  static bool regular(const char* path) {
    struct stat st{};
    return path != nullptr && ::stat(path, &st) == 0 && S_ISREG(st.st_mode);
  }
  bool Exists(const char* path) const override { return regular(path); }
  Assimp::IOStream* Open(const char* path, const char* mode = "rb") override {
    return regular(path) ? Assimp::DefaultIOSystem::Open(path, mode) : nullptr;
  }
};

// The file's extension in lower case, with its dot ("" when none).
std::string mesh_io_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// A binary STL's triangle count from its 84-byte header, checked against the
// limit and the file's size before the importer reads it (an importer that
// parses a million triangles takes seconds and gigabytes before the count
// could be checked). An ascii STL (starting "solid" and not of a binary STL's
// size) is left to the importer.
void mesh_io_check_stl_header(const std::string& path, const std::string& field, std::uintmax_t bytes) {
  std::ifstream in(path, std::ios::binary);
  char header[84] = {};
  in.read(header, sizeof header);
  const auto got = static_cast<std::size_t>(in.gcount());
  const bool solid = got >= 5 && std::string(header, 5) == "solid";
  if (got < 84) {
    if (solid) return;  // a short ascii STL
    throw InputError(field, "an STL file (a binary STL has an 84-byte header)",
                     "'" + path + "' of " + std::to_string(bytes) + " bytes");
  }
  std::uint32_t count = 0;
  for (int i = 3; i >= 0; --i) count = (count << 8) | static_cast<unsigned char>(header[80 + i]);  // little-endian
  const std::uintmax_t binary_size = 84 + 50 * static_cast<std::uintmax_t>(count);
  if (solid && binary_size != bytes) return;  // ascii
  if (count > kMaxMeshTriangles)
    throw InputError(field, "at most " + std::to_string(kMaxMeshTriangles) + " triangles",
                     std::to_string(count) + " in the binary STL header of '" + path + "'");
  if (binary_size > bytes)
    throw InputError(field, "a binary STL of 84 + 50 bytes per triangle",
                     "'" + path + "' of " + std::to_string(bytes) + " bytes for the " + std::to_string(count) +
                         " triangles of its header (" + std::to_string(binary_size) + " bytes)");
}

// Adds the triangles of `node` and its children, placed by their node
// transforms (identity for STL; OBJ groups may carry one).
void mesh_io_collect(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent, TriangleMesh& out,
                     const Eigen::Vector3d& scale, const Eigen::Isometry3d& pose, const std::string& field,
                     const std::string& path) {
  const aiMatrix4x4 to_root = parent * node.mTransformation;
  for (unsigned k = 0; k < node.mNumMeshes; ++k) {
    const aiMesh& mesh = *scene.mMeshes[node.mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& raw = mesh.mVertices[v];
      // As the file has it: scaled and turned, an inf would read as nan.
      if (!std::isfinite(raw.x) || !std::isfinite(raw.y) || !std::isfinite(raw.z))
        throw InputError(field, "a mesh whose vertices are finite numbers",
                         "[" + format_number(raw.x) + ", " + format_number(raw.y) + ", " + format_number(raw.z) +
                             "] in '" + path + "'");
      const aiVector3D p = to_root * raw;
      out.vertices.push_back(pose * Eigen::Vector3d(p.x * scale.x(), p.y * scale.y(), p.z * scale.z()));
    }
    for (unsigned f = 0; f < mesh.mNumFaces; ++f) {
      const aiFace& face = mesh.mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines
      out.triangles.emplace_back(base + static_cast<int>(face.mIndices[0]), base + static_cast<int>(face.mIndices[1]),
                                 base + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node.mNumChildren; ++c) mesh_io_collect(scene, *node.mChildren[c], to_root, out, scale, pose, field, path);
}

}  // namespace

TriangleMesh read_mesh_file(const std::string& path, const std::string& field, const Eigen::Vector3d& scale,
                            const Eigen::Isometry3d& pose) {
  namespace fs = std::filesystem;
  require_utf8(path, field, "a mesh file name");
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    struct stat sst{};
    const int err = ::stat(path.c_str(), &sst) != 0 ? errno : ENOENT;
    throw InputError(field, "a mesh file (STL or OBJ)",
                     err == ENOENT ? "no file '" + path + "'" : "'" + path + "', " + path_error_text(err));
  }
  if (!fs::is_regular_file(st)) throw InputError(field, "a mesh file (STL or OBJ)", "'" + path + "', which is not a regular file");
  const std::uintmax_t bytes = fs::file_size(path, ec);
  if (!ec && bytes > kMaxMeshFileBytes)
    throw InputError(field, "a mesh file of at most " + std::to_string(kMaxMeshFileBytes >> 20) + " MiB",
                     "'" + path + "' of " + std::to_string(bytes >> 20) + " MiB");
  // Only the documented formats: the importer is chosen by the extension
  // (Assimp tries content signatures, PLY, OFF and forty more, only for an
  // extension it does not know).
  const std::string ext = mesh_io_extension(path);
  if (ext != ".stl" && ext != ".obj")
    throw InputError(field, "a mesh file (STL or OBJ, named .stl or .obj)",
                     "'" + path + "'" + (ext.empty() ? std::string(", without an extension") : ", a " + ext + " file"));
  if (ext == ".stl") mesh_io_check_stl_header(path, field, ec ? 0 : bytes);
  Assimp::Importer importer;
  importer.SetIOHandler(new RegularFilesOnly);  // the importer owns it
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
  mesh_io_collect(*scene, *scene->mRootNode, aiMatrix4x4(), out, scale, pose, field, path);
  if (out.triangles.empty()) throw InputError(field, "a mesh with triangles", "none in '" + path + "'");
  return out;
}

}  // namespace varm::io
