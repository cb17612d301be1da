// Mesh files (io/read/mesh_io.hpp): only STL and OBJ, only regular files given to
// the importer (an OBJ's mtllib included), a binary STL's triangle count
// checked from its header before it is parsed, vertices as the file has them.

#include "varm/io/read/mesh_io.hpp"

#include <sys/stat.h>
#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "support/io_section.hpp"
#include "support/run_cli.hpp"
#include "varm/input_limits.hpp"

namespace varm {
namespace {

const std::string kTriangleObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

void mesh_io_put(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string mesh_io_error(const std::string& path) {
  return test::input_error_of([&] { io::read_mesh_file(path, "obstacles[1].mesh.file"); });
}

TEST(MeshIo, OnlyStlAndObjAreRead) {
  const std::string dir = test::temp_dir();
  // A valid PLY and a valid OFF of one triangle: formats the importer knows
  // but the documentation does not name.
  mesh_io_put(dir + "/t.ply",
              "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
              "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  mesh_io_put(dir + "/t.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  mesh_io_put(dir + "/t", kTriangleObj);
  for (const char* name : {"/t.ply", "/t.off", "/t"}) {
    const std::string e = mesh_io_error(dir + name);
    EXPECT_EQ(e.rfind("obstacles[1].mesh.file: expected", 0), 0u) << e;
    EXPECT_NE(e.find("STL or OBJ"), std::string::npos) << e;
  }
  // The same PLY named .stl is not read as a PLY either.
  mesh_io_put(dir + "/ply.stl", test::read_text(dir + "/t.ply"));
  EXPECT_EQ(mesh_io_error(dir + "/ply.stl").rfind("obstacles[1].mesh.file: expected", 0), 0u);
  // The documented ones, in either case.
  mesh_io_put(dir + "/t.OBJ", kTriangleObj);
  EXPECT_EQ(io::read_mesh_file(dir + "/t.OBJ", "f").triangles.size(), 1u);
}

TEST(MeshIo, BinaryStlTriangleCountIsCheckedFromItsHeader) {
  const std::string dir = test::temp_dir();
  // 84 bytes whose header claims one triangle over the limit: refused by the
  // count, before any triangle is read.
  std::string header(84, '\0');
  const std::uint32_t count = static_cast<std::uint32_t>(kMaxMeshTriangles + 1);
  for (int i = 0; i < 4; ++i) header[80 + i] = static_cast<char>((count >> (8 * i)) & 0xFF);
  mesh_io_put(dir + "/big.stl", header);
  const std::string e = mesh_io_error(dir + "/big.stl");
  EXPECT_NE(e.find("at most " + std::to_string(kMaxMeshTriangles) + " triangles"), std::string::npos) << e;
  EXPECT_NE(e.find(std::to_string(count) + " in the binary STL header"), std::string::npos) << e;
  // A header that claims more triangles than the file holds.
  header[80] = 10, header[81] = header[82] = header[83] = 0;
  mesh_io_put(dir + "/short.stl", header + std::string(50, '\0'));
  const std::string s = mesh_io_error(dir + "/short.stl");
  EXPECT_NE(s.find("10 triangles of its header"), std::string::npos) << s;
}

TEST(MeshIo, AnMtllibThatIsNotARegularFileIsNeverOpened) {
  const std::string dir = test::temp_dir();
  const std::string fifo = dir + "/pipe.mtl";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  mesh_io_put(dir + "/m.obj", "mtllib pipe.mtl\nusemtl red\n" + kTriangleObj);
  // A writer that waits for a reader of the FIFO: the importer, if it opened it.
  std::atomic<bool> loaded{false}, opened_while_loading{false};
  std::thread writer([&] {
    const int fd = ::open(fifo.c_str(), O_WRONLY);
    if (!loaded) opened_while_loading = true;
    if (fd >= 0) {
      const std::string mtl = "newmtl red\nKd 1 0 0\n";
      (void)!::write(fd, mtl.data(), mtl.size());
      ::close(fd);
    }
  });
  const TriangleMesh m = io::read_mesh_file(dir + "/m.obj", "f");
  loaded = true;
  // Release the writer: open the read end ourselves.
  const int rd = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  writer.join();
  if (rd >= 0) ::close(rd);
  EXPECT_FALSE(opened_while_loading) << "the importer opened the FIFO named by mtllib";
  EXPECT_EQ(m.triangles.size(), 1u);
  // The mesh file itself: a FIFO is refused before the importer sees it.
  const std::string obj_fifo = dir + "/fifo.obj";
  ASSERT_EQ(::mkfifo(obj_fifo.c_str(), 0600), 0);
  EXPECT_NE(mesh_io_error(obj_fifo).find("not a regular file"), std::string::npos);
}

TEST(MeshIo, NonFiniteVerticesAreReportedAsTheFileHasThem) {
  const std::string dir = test::temp_dir();
  mesh_io_put(dir + "/inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nf 1 2 3\n");
  // Turned by a pose, an inf coordinate would come out as nan.
  const Eigen::Isometry3d pose(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()));
  const std::string e = test::input_error_of(
      [&] { io::read_mesh_file(dir + "/inf.obj", "obstacles[1].mesh.file", Eigen::Vector3d::Ones(), pose); });
  EXPECT_NE(e.find("finite"), std::string::npos) << e;
  EXPECT_NE(e.find("inf"), std::string::npos) << e;
  EXPECT_EQ(e.find("nan"), std::string::npos) << e;
}

}  // namespace
}  // namespace varm
