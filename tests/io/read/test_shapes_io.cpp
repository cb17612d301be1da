// The 3D `obstacles:` of a scenario: every form, mesh files (STL ascii and
// binary, OBJ) placed by xyz/rpy/scale, and errors naming the field and line.

#include "varm/io/read/shapes_io.hpp"

#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

#include "support/io_section.hpp"
#include "support/run_cli.hpp"
#include "varm/io/read/mesh_io.hpp"

namespace varm {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

Shapes shapes_io_test_read(const std::string& text, const std::string& dir = "") {
  return io::read_shapes(io::parse_document(text, "test").required("obstacles", "obstacles"), dir);
}
std::string shapes_io_test_error(const std::string& text, const std::string& dir = "") {
  return test::input_error_of([&] { shapes_io_test_read(text, dir); });
}

// A directory of mesh files for these tests: the unit cube [0, 1]^3 as ascii
// STL, binary STL and OBJ (quads), plus bad files.
class ShapesIo : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("varm_shapes_io_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    const Vector3d v[8] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}};
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    std::ofstream ascii(dir_ / "cube.stl");
    ascii << "solid cube\n";
    std::vector<std::array<int, 3>> tris;
    for (const auto& q : quads) tris.push_back({q[0], q[1], q[2]}), tris.push_back({q[0], q[2], q[3]});
    for (const auto& t : tris) {
      ascii << " facet normal 0 0 0\n  outer loop\n";
      for (int k : t) ascii << "   vertex " << v[k].x() << " " << v[k].y() << " " << v[k].z() << "\n";
      ascii << "  endloop\n endfacet\n";
    }
    ascii << "endsolid cube\n";
    ascii.close();
    std::ofstream binary(dir_ / "cube_binary.stl", std::ios::binary);
    char header[80] = {0};
    std::strncpy(header, "binary cube", sizeof header);
    binary.write(header, 80);
    const std::uint32_t count = static_cast<std::uint32_t>(tris.size());
    binary.write(reinterpret_cast<const char*>(&count), 4);
    for (const auto& t : tris) {
      float f[12] = {0, 0, 0};
      for (int k = 0; k < 3; ++k)
        for (int c = 0; c < 3; ++c) f[3 + 3 * k + c] = static_cast<float>(v[t[static_cast<size_t>(k)]][c]);
      binary.write(reinterpret_cast<const char*>(f), sizeof f);
      const std::uint16_t attr = 0;
      binary.write(reinterpret_cast<const char*>(&attr), 2);
    }
    binary.close();
    std::ofstream obj(dir_ / "cube.obj");
    for (const Vector3d& p : v) obj << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& q : quads) obj << "f " << q[0] + 1 << " " << q[1] + 1 << " " << q[2] + 1 << " " << q[3] + 1 << "\n";
    obj.close();
    std::ofstream(dir_ / "garbage.stl") << "this is not a mesh\x01\x02\n";
    std::ofstream(dir_ / "points.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static fs::path dir_;
};
fs::path ShapesIo::dir_;

TEST_F(ShapesIo, ReadsEveryPrimitive) {
  const Shapes s = shapes_io_test_read(R"(
obstacles:
  - {sphere: {center: [0.5, 0.0, 0.3], radius: 0.1}}
  - {box: {center: [0.6, 0.0, 0.2], size: [0.4, 0.8, 0.02], rpy: [0, 0, 1.5707963267948966]}}
  - {capsule: {a: [0.3, -0.3, 0.0], b: [0.3, -0.3, 0.6], radius: 0.03}}
  - {cylinder: {center: [0.4, 0.4, 0.3], axis: [0, 0, 2], radius: 0.05, length: 0.6}}
  - {plane: {normal: [0, 1, 0], offset: 0.5}}
  - {ground: {z: -0.1}}
  - {ground: {}}
  - {box: {center: [0, 0, 0], size: [1, 1, 1]}}
)");
  ASSERT_EQ(s.size(), 8);
  EXPECT_EQ(s[0].kind(), ShapeKind::Sphere);
  EXPECT_EQ(s[0].radius(), 0.1);
  EXPECT_EQ(s[1].kind(), ShapeKind::Box);
  // rpy yaw 90 degrees: the box's x axis along world y.
  EXPECT_LT((s[1].rotation().col(0) - Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_NEAR(s.box(1).sizes().x(), 0.8, 1e-15);
  EXPECT_EQ(s[2].kind(), ShapeKind::Capsule);
  EXPECT_EQ(s[2].b(), Vector3d(0.3, -0.3, 0.6));
  EXPECT_EQ(s[3].kind(), ShapeKind::Cylinder);
  EXPECT_EQ(s[3].axis(), Vector3d::UnitZ());
  EXPECT_EQ(s[3].half_size().z(), 0.3);
  EXPECT_EQ(s[4].kind(), ShapeKind::Plane);
  EXPECT_NEAR(point_proximity(s[4], Vector3d(0, 0.7, 0)).distance, 0.2, 1e-15);
  EXPECT_NEAR(point_proximity(s[5], Vector3d(0, 0, 0.4)).distance, 0.5, 1e-15);
  EXPECT_EQ(point_proximity(s[6], Vector3d(1, 2, 0.25)).distance, 0.25);
  EXPECT_EQ(s[7].rotation(), Eigen::Matrix3d::Identity());
  EXPECT_TRUE(io::read_shapes(io::Field{}).empty());
}

TEST_F(ShapesIo, ReadsMeshFilesPlacedByXyzRpyAndScale) {
  for (const char* file : {"cube.stl", "cube_binary.stl", "cube.obj"}) {
    const Shapes s = shapes_io_test_read(std::string("obstacles:\n  - {mesh: {file: ") + file +
                                             ", xyz: [1, 2, 3], rpy: [0, 0, 1.5707963267948966], scale: [0.2, 0.4, 0.6]}}\n",
                                         dir_.string());
    ASSERT_EQ(s.size(), 1) << file;
    EXPECT_EQ(s[0].kind(), ShapeKind::Mesh);
    EXPECT_EQ(s[0].triangles().triangles.size(), 12u) << file;
    // Scaled to 0.2 x 0.4 x 0.6, turned 90 degrees about z, moved to (1, 2, 3):
    // x in [0.6, 1], y in [2, 2.2], z in [3, 3.6].
    const Eigen::AlignedBox3d b = s.box(0);
    EXPECT_LT((b.min() - Vector3d(0.6, 2.0, 3.0)).norm(), 1e-7) << file << " " << b.min().transpose();
    EXPECT_LT((b.max() - Vector3d(1.0, 2.2, 3.6)).norm(), 1e-7) << file << " " << b.max().transpose();
    // It is that box: distances agree.
    const Shape box = Shape::box(b.center(), b.sizes());
    for (const Vector3d& p : {Vector3d(0, 0, 0), Vector3d(0.8, 2.1, 4.0), Vector3d(2, 2.1, 3.3)})
      EXPECT_NEAR(point_proximity(s[0], p).distance, point_proximity(box, p).distance, 1e-7) << file;
  }
  // Relative to the working directory without a base; a uniform scale.
  const Shapes abs = shapes_io_test_read("obstacles:\n  - {mesh: {file: " + (dir_ / "cube.obj").string() + ", scale: 2}}\n");
  EXPECT_NEAR(abs.box(0).max().z(), 2.0, 1e-12);
}

TEST_F(ShapesIo, ErrorsNameTheFieldTheLineAndWhatWasFound) {
  const std::string radius =
      shapes_io_test_error("obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1}}\n  - {sphere: {center: [0, 0, 0], radius: -0.1}}\n");
  EXPECT_NE(radius.find("obstacles[2].sphere.radius (line 3)"), std::string::npos) << radius;
  EXPECT_NE(radius.find("-0.1"), std::string::npos) << radius;
  const std::string size = shapes_io_test_error("obstacles:\n  - {box: {center: [0, 0, 0], size: [1, 0, 1]}}\n");
  EXPECT_NE(size.find("obstacles[1].box.size (line 2)"), std::string::npos) << size;
  const std::string far = shapes_io_test_error("obstacles:\n  - {capsule: {a: [0, 0, 0], b: [0, 0, 2e7], radius: 1}}\n");
  EXPECT_NE(far.find("obstacles[1].capsule.b (line 2)"), std::string::npos) << far;
  EXPECT_NE(far.find("1e6"), std::string::npos) << far;
  const std::string axis =
      shapes_io_test_error("obstacles:\n  - {cylinder: {center: [0, 0, 0], axis: [0, 0, 0], radius: 1, length: 1}}\n");
  EXPECT_NE(axis.find("obstacles[1].cylinder.axis (line 2)"), std::string::npos) << axis;
  const std::string normal = shapes_io_test_error("obstacles:\n  - {plane: {normal: [0, 0], offset: 0}}\n");
  EXPECT_NE(normal.find("obstacles[1].plane.normal"), std::string::npos) << normal;
  const std::string unknown = shapes_io_test_error("obstacles:\n  - {cone: {radius: 1}}\n");
  EXPECT_NE(unknown.find("obstacles[1].cone"), std::string::npos) << unknown;
  const std::string extra = shapes_io_test_error("obstacles:\n  - {sphere: {center: [0, 0, 0], radius: 1, color: red}}\n");
  EXPECT_NE(extra.find("obstacles[1].sphere.color"), std::string::npos) << extra;
  const std::string ground = shapes_io_test_error("obstacles:\n  - {ground: {height: 1}}\n");
  EXPECT_NE(ground.find("obstacles[1].ground.height"), std::string::npos) << ground;
  const std::string missing = shapes_io_test_error("obstacles:\n  - {mesh: {file: nothing_here.stl}}\n", dir_.string());
  EXPECT_NE(missing.find("obstacles[1].mesh.file (line 2)"), std::string::npos) << missing;
  EXPECT_NE(missing.find("nothing_here.stl"), std::string::npos) << missing;
  const std::string garbage = shapes_io_test_error("obstacles:\n  - {mesh: {file: garbage.stl}}\n", dir_.string());
  EXPECT_NE(garbage.find("obstacles[1].mesh.file (line 2)"), std::string::npos) << garbage;
  const std::string points = shapes_io_test_error("obstacles:\n  - {mesh: {file: points.obj}}\n", dir_.string());
  EXPECT_NE(points.find("obstacles[1].mesh.file (line 2)"), std::string::npos) << points;
  const std::string directory = shapes_io_test_error("obstacles:\n  - {mesh: {file: .}}\n", dir_.string());
  EXPECT_NE(directory.find("not a regular file"), std::string::npos) << directory;
  const std::string scale = shapes_io_test_error("obstacles:\n  - {mesh: {file: cube.obj, scale: [1, -1, 1]}}\n", dir_.string());
  EXPECT_NE(scale.find("obstacles[1].mesh.scale (line 2)"), std::string::npos) << scale;
  const std::string nofile = shapes_io_test_error("obstacles:\n  - {mesh: {xyz: [0, 0, 0]}}\n");
  EXPECT_NE(nofile.find("obstacles[1].mesh.file"), std::string::npos) << nofile;
  const std::string list = shapes_io_test_error("obstacles: {sphere: {center: [0, 0, 0], radius: 1}}\n");
  EXPECT_NE(list.find("obstacles"), std::string::npos) << list;
  EXPECT_NE(list.find("a list of obstacles"), std::string::npos) << list;
}

TEST_F(ShapesIo, MeshFileReaderNamesTheGivenField) {
  const std::string e = test::input_error_of([&] { io::read_mesh_file((dir_ / "none.stl").string(), "arm.link[2].mesh"); });
  EXPECT_EQ(e.rfind("arm.link[2].mesh: expected", 0), 0u) << e;
  const TriangleMesh m = io::read_mesh_file((dir_ / "cube.stl").string(), "f");
  EXPECT_EQ(m.triangles.size(), 12u);
  // Equal vertices joined: the cube has 8 corners (STL repeats them per facet).
  EXPECT_LE(m.vertices.size(), 24u);
}

// A cone (shape_msgs' CONE, FCL's Cone): the base disc at center - length/2
// axis, the apex at center + length/2 axis.
TEST(ShapesIoCone, ReadsACone) {
  const Shapes s = shapes_io_test_read("obstacles:\n  - {cone: {center: [0, 0, 1], axis: [0, 0, 2], radius: 0.2, length: 0.4}}\n");
  ASSERT_EQ(s.size(), 1);
  EXPECT_EQ(s[0].kind(), ShapeKind::Cone);
  EXPECT_LT(point_proximity(s[0], {0, 0, 1.19}).distance, 0.0);   // below the apex
  EXPECT_GT(point_proximity(s[0], {0, 0, 1.21}).distance, 0.0);
  EXPECT_LT(point_proximity(s[0], {0.19, 0, 0.81}).distance, 0.0);  // at the base's rim
  EXPECT_NEAR(point_proximity(s[0], {0, 0, 0.7}).distance, 0.1, 1e-12);  // below the base
  EXPECT_NE(shapes_io_test_error("obstacles:\n  - {cone: {center: [0, 0, 1], axis: [0, 0, 1], radius: -1, length: 0.4}}\n")
                .find("obstacles[1].cone.radius (line 2): expected a positive number, found -1"),
            std::string::npos);
}

// An inline mesh (MoveIt's shape_msgs/Mesh): vertices and triangles in the file.
TEST(ShapesIoInlineMesh, ReadsVerticesAndTrianglesPlacedByXyzRpyAndScale) {
  const Shapes s = shapes_io_test_read(
      "obstacles:\n  - mesh:\n      vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n      triangles: [[0, 1, 2]]\n"
      "      xyz: [1, 2, 3]\n      rpy: [0, 0, 1.5707963267948966]\n      scale: 2\n");
  ASSERT_EQ(s.size(), 1);
  ASSERT_EQ(s[0].kind(), ShapeKind::Mesh);
  const TriangleMesh& m = s[0].triangles();
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_LT((m.vertices[1] - Vector3d(1, 4, 3)).norm(), 1e-12);  // (2, 0, 0) turned to (0, 2, 0), moved
  EXPECT_LT((m.vertices[2] - Vector3d(-1, 2, 3)).norm(), 1e-12);
  const std::string mesh = "obstacles:\n  - mesh:\n      vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]\n";
  EXPECT_NE(shapes_io_test_error(mesh + "      triangles: []\n").find("obstacles[1].mesh.triangles (line 4): expected a mesh with at least one triangle, found none (an empty mesh)"),
            std::string::npos);
  EXPECT_NE(shapes_io_test_error("obstacles:\n  - mesh: {vertices: [], triangles: [[0, 1, 2]]}\n").find("obstacles[1].mesh.vertices"),
            std::string::npos);
  EXPECT_NE(shapes_io_test_error(mesh + "      triangles: [[0, 1, 3]]\n")
                .find("obstacles[1].mesh.triangles[1][3] (line 4): expected a vertex index from 0 to 2, found 3"),
            std::string::npos);
  EXPECT_NE(shapes_io_test_error(mesh + "      triangles: [[0, 1, 2]]\n      file: a.stl\n").find("expected either 'file' or 'vertices' and 'triangles'"),
            std::string::npos);
}

// docs/FORMAT.md, "3D obstacles": its example loads, and every key the loader
// accepts (from its own message for an unknown key) is documented there.
TEST(ShapesIoDoc, FormatDocumentsEveryKeyAndItsExampleLoads) {
  const std::string doc = test::read_text(std::string(VARM_SOURCE_DIR) + "/docs/FORMAT.md");
  const size_t start = doc.find("## 3D obstacles");
  ASSERT_NE(start, std::string::npos);
  const size_t end = doc.find("\n## ", start + 1);
  const std::string section = doc.substr(start, end == std::string::npos ? std::string::npos : end - start);
  const std::string marker = "<!-- 3d-fragment: obstacles -->\n```yaml\n";
  const size_t a = section.find(marker);
  ASSERT_NE(a, std::string::npos);
  const size_t b = section.find("```", a + marker.size());
  const Shapes example = shapes_io_test_read(section.substr(a + marker.size(), b - a - marker.size()));
  EXPECT_EQ(example.size(), 6);
  std::vector<std::string> keys;
  auto collect = [&](const std::string& text) {
    const std::string m = shapes_io_test_error(text);
    const size_t k = m.find("one of the keys "), f = m.find(", found", k);
    ASSERT_TRUE(k != std::string::npos && f != std::string::npos) << m;
    std::stringstream in(m.substr(k + 16, f - k - 16));
    for (std::string key; std::getline(in, key, ',');) keys.push_back(key.substr(key.find_first_not_of(' ')));
  };
  collect("obstacles:\n  - {zzz: 1}\n");
  for (const char* kind : {"sphere", "box", "capsule", "cylinder", "cone", "plane", "ground", "mesh"})
    collect(std::string("obstacles:\n  - {") + kind + ": {zzz: 1}}\n");
  EXPECT_GT(keys.size(), 20u);
  for (const std::string& k : keys) EXPECT_NE(section.find("`" + k + "`"), std::string::npos) << k;
}

}  // namespace
}  // namespace varm
