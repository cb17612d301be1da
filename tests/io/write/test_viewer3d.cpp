// The 3D viewer's page (src/io/write/viewer3d.cpp): three.js and its licence are in
// it, and the numbers it embeds are the arm's forward kinematics at the path's
// configurations (checked against compute_positions / place_primitives).
// That a browser draws it: tests/browser/viewer_in_chromium.sh.

#include "varm/io/write/viewer3d.hpp"

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"
#include "support/sample_arms.hpp"
#include "support/spatial_scenes.hpp"
#include "varm/error.hpp"
#include "varm/io/read/scenario.hpp"
#include "varm/io/read/spatial_scene.hpp"
#include "varm/kinematics/kinematics.hpp"

namespace varm {
namespace {

std::string read_source_file(const std::string& relative) {
  std::ifstream in(std::string(VARM_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The page's JSON element.
nlohmann::json viewer_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"varm-data\">";
  const size_t begin = html.find(open);
  EXPECT_NE(begin, std::string::npos);
  const size_t from = begin + open.size();
  const size_t end = html.find("</script>", from);
  EXPECT_NE(end, std::string::npos);
  return nlohmann::json::parse(html.substr(from, end - from));
}

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

struct PandaScene {
  VirtualArms arms{test::panda_chain(), test::panda_points(), Task::spatial_xyz()};
  ArmCollisionModel model = test::panda_with_hand(arms.chain());
  Shapes shapes;
  PandaScene() {
    std::mt19937 rng(7);
    std::vector<Shape> all = test::random_shapes(rng, 8).all();  // spheres, boxes, capsules, cylinders
    all.push_back(Shape::plane({0, 0, 1}, -0.05));
    TriangleMesh tet;
    tet.vertices = {{0.6, 0.6, 0.1}, {0.8, 0.6, 0.1}, {0.6, 0.8, 0.1}, {0.6, 0.6, 0.3}};
    tet.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
    all.push_back(Shape::mesh(tet));
    shapes = Shapes(all);
  }
  io::Viewer3dInput input(std::vector<Eigen::VectorXd> path, std::vector<double> times) const {
    io::Viewer3dInput in;
    in.title = "panda </script> & <b>";
    in.arms = &arms;
    in.model = &model;
    in.shapes = &shapes;
    in.path = std::move(path);
    in.times = std::move(times);
    in.goal = Eigen::Vector3d(0.5, 0.2, 0.4);
    in.status = "reached";
    return in;
  }
};

Eigen::Vector3d at(const nlohmann::json& flat, size_t i) {
  return {flat.at(3 * i).get<double>(), flat.at(3 * i + 1).get<double>(), flat.at(3 * i + 2).get<double>()};
}

// Rounded to 1e-4 m: within half of it (and the double's own error).
constexpr double kRounding = 0.5e-4 + 1e-12;

TEST(Viewer3d, HoldsThreeJsAndItsLicenceVerbatim) {
  const PandaScene scene;
  const std::string html = io::viewer3d_html(scene.input({Eigen::VectorXd::Zero(7)}, {}));
  const std::string licence = read_source_file("third_party/three/LICENSE");
  const std::string three = read_source_file("third_party/three/three.min.js");
  ASSERT_GT(licence.size(), 500u);
  ASSERT_GT(three.size(), 100000u);
  EXPECT_NE(licence.find("three.js authors"), std::string::npos);
  EXPECT_NE(licence.find("MIT License"), std::string::npos);
  EXPECT_NE(html.find(licence), std::string::npos);
  EXPECT_NE(html.find(three), std::string::npos);
  // The licence sits in a comment that it cannot end early.
  EXPECT_EQ(licence.find("*/"), std::string::npos);
  EXPECT_LT(html.find("/*!"), html.find(licence));
  // The title is text, never markup: the page's four scripts end where they should.
  EXPECT_EQ(count_of(html, "</script>"), 4u);
  EXPECT_NE(html.find("<title>panda &lt;/script&gt; &amp; &lt;b&gt;</title>"), std::string::npos);
  EXPECT_EQ(viewer_data(html).at("title"), "panda </script> & <b>");
}

TEST(Viewer3d, FramesAreTheForwardKinematicsOfThePath) {
  const PandaScene scene;
  std::mt19937 rng(11);
  std::vector<Eigen::VectorXd> path;
  std::vector<double> times;
  for (int f = 0; f < 40; ++f) {
    path.push_back(test::random_within_limits(rng, scene.arms.chain()));
    times.push_back(0.05 * f * f);
  }
  const nlohmann::json d = viewer_data(io::viewer3d_html(scene.input(path, times)));
  EXPECT_EQ(d.at("unit"), "s");
  EXPECT_EQ(d.at("status"), "reached");
  ASSERT_EQ(d.at("arm").size(), path.size());  // under kViewerMaxFrames: every frame
  ASSERT_EQ(d.at("primitives").size(), static_cast<size_t>(scene.model.num_primitives()));
  for (int p = 0; p < scene.model.num_primitives(); ++p) {
    EXPECT_EQ(d["primitives"][p].at("link"), scene.model.primitive_link(p) + 1);
    EXPECT_NEAR(d["primitives"][p].at("radius").get<double>(), scene.model.primitive(p).radius, kRounding);
  }
  KinematicsData kin(scene.arms);
  ArmCollisionData placed(scene.model);
  const int n = scene.arms.num_points();
  ASSERT_EQ(d.at("traces").size(), static_cast<size_t>(n));
  const std::vector<double> b = d.at("bounds").get<std::vector<double>>();
  const Eigen::AlignedBox3d bounds(Eigen::Vector3d(b[0], b[1], b[2]), Eigen::Vector3d(b[3], b[4], b[5]));
  std::vector<size_t> matched(static_cast<size_t>(n), 0);  // trace points matched so far
  for (size_t f = 0; f < path.size(); ++f) {
    EXPECT_EQ(d["frame_index"][f], f);
    EXPECT_DOUBLE_EQ(d["time"][f].get<double>(), times[f]);
    compute_positions(scene.arms, path[f], kin);
    place_primitives(scene.model, kin, placed);
    const nlohmann::json& ends = d["arm"][f];
    ASSERT_EQ(ends.size(), static_cast<size_t>(6 * scene.model.num_primitives()));
    for (int p = 0; p < scene.model.num_primitives(); ++p) {
      EXPECT_LE((at(ends, 2 * static_cast<size_t>(p)) - placed.a.col(p)).lpNorm<Eigen::Infinity>(), kRounding);
      EXPECT_LE((at(ends, 2 * static_cast<size_t>(p) + 1) - placed.b.col(p)).lpNorm<Eigen::Infinity>(), kRounding);
      EXPECT_TRUE(bounds.exteriorDistance(placed.a.col(p)) <= 1e-4) << "frame " << f << " primitive " << p;
    }
    // Each trace is the point's positions, in order, a position left out only
    // when it rounds to the one before (points on joint 2 never move).
    for (int i = 0; i < n; ++i) {
      const nlohmann::json& trace = d["traces"][i];
      size_t& j = matched[static_cast<size_t>(i)];
      if (j < trace.size() / 3 && (at(trace, j) - kin.points.col(i)).lpNorm<Eigen::Infinity>() <= kRounding) {
        ++j;
      } else {
        ASSERT_GT(j, 0u) << "point " << i << " frame " << f;
        EXPECT_LE((at(trace, j - 1) - kin.points.col(i)).lpNorm<Eigen::Infinity>(), kRounding)
            << "point " << i << " frame " << f;
      }
    }
    if (f == 0) {
      for (int i = 0; i < n; ++i)
        EXPECT_LE((at(d["start"][i], 0) - kin.points.col(i)).lpNorm<Eigen::Infinity>(), kRounding);
    }
  }
  // A point that moves more than 1 mm between any two frames has all of them.
  Eigen::Matrix3Xd before(3, n);
  Eigen::VectorXd least_move = Eigen::VectorXd::Constant(n, 1.0);
  for (size_t f = 0; f < path.size(); ++f) {
    compute_positions(scene.arms, path[f], kin);
    if (f > 0) least_move = least_move.cwiseMin((kin.points - before).colwise().norm().transpose());
    before = kin.points;
  }
  int moving = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(3 * matched[static_cast<size_t>(i)], d["traces"][i].size()) << "point " << i;
    if (least_move[i] > 1e-3) {
      EXPECT_EQ(d["traces"][i].size(), 3 * path.size()) << "point " << i;
      ++moving;
    }
  }
  EXPECT_GT(moving, n / 2);
  EXPECT_LE((at(d["goal"], 0) - Eigen::Vector3d(0.5, 0.2, 0.4)).norm(), kRounding);
  // The base column: from the base frame's origin to joint 1's.
  EXPECT_LE(at(d.at("base"), 0).norm(), kRounding);
  EXPECT_LE((at(d["base"], 1) - kin.joint_positions.col(0)).lpNorm<Eigen::Infinity>(), kRounding);
  // Obstacles: every shape, in order, of its kind.
  ASSERT_EQ(d.at("obstacles").size(), static_cast<size_t>(scene.shapes.size()));
  for (int s = 0; s < scene.shapes.size(); ++s) {
    const nlohmann::json& o = d["obstacles"][s];
    EXPECT_EQ(o.at("kind"), to_string(scene.shapes[s].kind()));
    EXPECT_EQ(o.at("name"), Shapes::name(s));
    if (scene.shapes[s].kind() == ShapeKind::Mesh) {
      EXPECT_EQ(o.at("vertices").size(), 3 * scene.shapes[s].triangles().vertices.size());
      EXPECT_EQ(o.at("triangles").size(), 3 * scene.shapes[s].triangles().triangles.size());
    } else if (scene.shapes[s].kind() == ShapeKind::Plane) {
      // The square lies on the plane's boundary.
      const Eigen::Vector3d c = at(o.at("center"), 0);
      EXPECT_NEAR(scene.shapes[s].axis().dot(c), scene.shapes[s].offset(), 1e-4);
      EXPECT_GE(o.at("size").get<double>(), bounds.sizes().maxCoeff());
    } else if (scene.shapes[s].kind() == ShapeKind::Capsule) {
      EXPECT_LE((at(o.at("a"), 0) - scene.shapes[s].a()).norm(), 2 * kRounding);
      EXPECT_LE((at(o.at("b"), 0) - scene.shapes[s].b()).norm(), 2 * kRounding);
      EXPECT_NEAR(o.at("radius").get<double>(), scene.shapes[s].radius(), kRounding);
    } else {
      EXPECT_LE((at(o.at("center"), 0) - scene.shapes[s].center()).norm(), 2 * kRounding);
      if (scene.shapes[s].kind() == ShapeKind::Box) {
        EXPECT_LE((at(o.at("size"), 0) - 2 * scene.shapes[s].half_size()).norm(), 2 * kRounding);
        const std::vector<double> r = o.at("rotation").get<std::vector<double>>();  // row-major
        EXPECT_LE((Eigen::Matrix3d(Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data())) -
                   scene.shapes[s].rotation()).norm(), 1e-5);
      } else if (scene.shapes[s].kind() == ShapeKind::Cylinder) {
        EXPECT_LE((at(o.at("axis"), 0) - scene.shapes[s].axis()).norm(), 1e-5);
        EXPECT_NEAR(o.at("length").get<double>(), 2 * scene.shapes[s].half_size().z(), kRounding);
      }
    }
  }
}

TEST(Viewer3d, LongPathsAnimateAtMostMaxFramesAndTraceThemAll) {
  const PandaScene scene;
  const int frames = 2500;
  std::vector<Eigen::VectorXd> path;
  Eigen::VectorXd q0(7), q1(7);
  q0 << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  q1 << 0.8, -0.2, 0.3, -1.8, 0.2, 1.9, 0.2;
  for (int f = 0; f < frames; ++f) path.push_back(q0 + (q1 - q0) * (f / (frames - 1.0)));
  for (int f = 0; f < 300; ++f) path.push_back(q1);  // a hold: nothing new to trace
  const nlohmann::json d = viewer_data(io::viewer3d_html(scene.input(path, {})));
  EXPECT_EQ(d.at("unit"), "step");
  EXPECT_EQ(d.at("path_frames"), path.size());
  const nlohmann::json& index = d.at("frame_index");
  ASSERT_EQ(index.size(), static_cast<size_t>(io::kViewerMaxFrames));
  ASSERT_EQ(d.at("arm").size(), index.size());
  EXPECT_EQ(index.front(), 0u);
  EXPECT_EQ(index.back(), path.size() - 1);
  KinematicsData kin(scene.arms);
  ArmCollisionData placed(scene.model);
  for (size_t k = 0; k < index.size(); ++k) {
    const size_t f = index[k];
    if (k > 0) {
      EXPECT_GT(f, index[k - 1].get<size_t>());
    }
    EXPECT_EQ(d["time"][k].get<double>(), static_cast<double>(f));  // steps
    compute_positions(scene.arms, path[f], kin);
    place_primitives(scene.model, kin, placed);
    const int p = scene.model.num_primitives() - 1;  // the hand
    EXPECT_LE((at(d["arm"][k], 2 * static_cast<size_t>(p) + 1) - placed.b.col(p)).lpNorm<Eigen::Infinity>(),
              kRounding);
  }
  // The end-point's trace: more than the animation's frames, no repeats (the
  // hold adds nothing), and it ends where the path ends.
  const nlohmann::json& trace = d["traces"].back();
  EXPECT_GT(trace.size(), 3u * io::kViewerMaxFrames);
  EXPECT_LE(trace.size(), 3u * frames);
  for (size_t i = 1; i < trace.size() / 3; ++i) EXPECT_NE(at(trace, i), at(trace, i - 1)) << i;
  compute_positions(scene.arms, path.back(), kin);
  EXPECT_LE((at(trace, trace.size() / 3 - 1) - kin.points.col(scene.arms.num_points() - 1)).norm(), 2 * kRounding);
}

TEST(Viewer3d, BadInputIsAnInputErrorNamingTheField) {
  const PandaScene scene;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  const auto field_of = [](const io::Viewer3dInput& in) {
    try {
      io::viewer3d_html(in);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(field_of(scene.input({}, {})), "path");
  EXPECT_EQ(field_of(scene.input({q, Eigen::VectorXd::Zero(6)}, {})), "path[2]");
  Eigen::VectorXd bad = q;
  bad[3] = std::nan("");
  EXPECT_EQ(field_of(scene.input({q, bad}, {})), "path[2]");
  EXPECT_EQ(field_of(scene.input({q, q}, {0.0})), "times");
  EXPECT_EQ(field_of(scene.input({q, q, q}, {0.0, 0.2, 0.1})), "times[3]");
  EXPECT_EQ(field_of(scene.input({q, q}, {0.0, std::nan("")})), "times[2]");
  io::Viewer3dInput in = scene.input({q}, {});
  in.goal = Eigen::Vector3d(0, std::nan(""), 0);
  EXPECT_EQ(field_of(in), "goal");
  in = scene.input({q}, {});
  in.arms = nullptr;
  EXPECT_EQ(field_of(in), "viewer.arms");
  in = scene.input({q}, {});
  in.model = nullptr;
  EXPECT_EQ(field_of(in), "viewer.model");
  const VirtualArms three_links(test::planar_arm(3), {}, Task::planar_xy());
  in = scene.input({Eigen::VectorXd::Zero(3)}, {});
  in.arms = &three_links;
  EXPECT_EQ(field_of(in), "viewer.model");
  // The same input, well formed, is accepted; no obstacles is fine.
  in = scene.input({q, q}, {0.0, 0.0});
  in.shapes = nullptr;
  EXPECT_EQ(field_of(in), "(no error)");
}

TEST(Viewer3d, MovingObstaclesHaveTheirDisplacementAtEveryFrame) {
  const PandaScene scene;
  const int n = scene.shapes.size();
  std::vector<ObstacleMotion> list(static_cast<size_t>(n));
  list[0] = ObstacleMotion::constant({0.0, 0.3, 0.0});
  list[static_cast<size_t>(n - 1)] =  // the mesh, on a path
      ObstacleMotion::path({0.5, 1.0}, Points3d{Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0.1, 0.2, 0.4)});
  const ObstacleMotions motions(list);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(7);
  std::vector<Eigen::VectorXd> path(5, q);
  const std::vector<double> times = {0.0, 0.3, 0.6, 0.9, 1.5};
  io::Viewer3dInput in = scene.input(path, times);
  in.motions = &motions;
  const nlohmann::json d = viewer_data(io::viewer3d_html(in));
  EXPECT_EQ(d.at("moving_obstacles"), 2);
  const nlohmann::json& obstacles = d.at("obstacles");
  for (int i = 0; i < n; ++i) {
    const nlohmann::json& o = obstacles.at(static_cast<size_t>(i));
    if (!motions[i].moves()) {
      EXPECT_FALSE(o.contains("offsets")) << i;
      continue;
    }
    ASSERT_EQ(o.at("offsets").size(), times.size()) << i;
    for (size_t f = 0; f < times.size(); ++f) {
      const Eigen::Vector3d d_f(o.at("offsets")[f][0].get<double>(), o.at("offsets")[f][1].get<double>(),
                                o.at("offsets")[f][2].get<double>());
      EXPECT_LT((d_f - motions[i].displacement(times[f])).cwiseAbs().maxCoeff(), kRounding) << i << " " << f;
    }
  }
  // The bounds hold the sphere where it ends (0.45 m further along y).
  const double y_end = scene.shapes.box(0).max().y() + 0.45;
  EXPECT_GE(d.at("bounds")[4].get<double>(), y_end - kRounding);
  // Moving obstacles need the frames' times; still ones do not.
  in.times.clear();
  EXPECT_THROW(io::viewer3d_html(in), InputError);
  try {
    io::viewer3d_html(in);
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "times");
  }
  const ObstacleMotions still(std::vector<ObstacleMotion>(static_cast<size_t>(n)));
  in.motions = &still;
  EXPECT_EQ(viewer_data(io::viewer3d_html(in)).at("moving_obstacles"), 0);
}

TEST(Viewer3d, AMovedMeshIsDrawnWhereItIs) {
  const PandaScene scene;
  const Shape& mesh = scene.shapes[scene.shapes.size() - 1];
  const Eigen::Vector3d d(0.1, -0.2, 0.3);
  const Shapes moved({translated(mesh, d)});
  io::Viewer3dInput in = scene.input({Eigen::VectorXd::Zero(7)}, {});
  in.shapes = &moved;
  const nlohmann::json o = viewer_data(io::viewer3d_html(in)).at("obstacles").at(0);
  const nlohmann::json& v = o.at("vertices");
  for (size_t k = 0; k < mesh.triangles().vertices.size(); ++k)
    EXPECT_LT((at(v, k) - (mesh.triangles().vertices[k] + d)).cwiseAbs().maxCoeff(), kRounding);
}

TEST(Viewer3d, SimulateHtmlShowsTheSpatialRunAndRefusesAPlanarArm) {
  const std::string dir = test::temp_dir();
  const test::CliRun run = test::run_varm({"simulate", std::string(VARM_SOURCE_DIR) + "/scenarios/panda_reach.yaml",
                                           "--json", dir + "/s.json", "--html", dir + "/s.html"});
  ASSERT_LE(run.exit_code, 1) << run.err;
  const nlohmann::json result = nlohmann::json::parse(test::read_text(dir + "/s.json"));
  EXPECT_EQ(run.exit_code, result.at("reached").get<bool>() ? 0 : 1);
  const nlohmann::json d = viewer_data(test::read_text(dir + "/s.html"));
  EXPECT_EQ(d.at("path_frames"), result.at("samples"));
  EXPECT_EQ(d.at("unit"), "s");
  EXPECT_NEAR(d.at("time").back().get<double>(), result.at("time").get<double>(), 1e-12);
  EXPECT_EQ(d.at("status").get<std::string>().rfind(result.at("status").get<std::string>(), 0), 0u);
  EXPECT_EQ(d.at("obstacles").size(), 2u);  // the ground and the box
  EXPECT_EQ(d.at("primitives").size(), 7u);  // link_radius: one capsule per link
  // The end-point's trace ends where the run ended.
  const nlohmann::json& trace = d.at("traces").back();
  const std::vector<double> end = result.at("final_points").back().get<std::vector<double>>();
  EXPECT_LE((at(trace, trace.size() / 3 - 1) - Eigen::Vector3d(end[0], end[1], end[2])).norm(), 2 * kRounding);
  EXPECT_LE((at(d.at("goal"), 0) - Eigen::Vector3d(0.5, 0.2, 0.4)).norm(), kRounding);
  // A planar arm: refused before the run, nothing written.
  const test::CliRun planar = test::run_varm({"simulate", std::string(VARM_SOURCE_DIR) + "/scenarios/fig4a.yaml",
                                              "--json", dir + "/p.json", "--html", dir + "/p.html"});
  EXPECT_EQ(planar.exit_code, 2);
  EXPECT_NE(planar.err.find("--html"), std::string::npos) << planar.err;
  EXPECT_FALSE(test::file_exists(dir + "/p.html"));
  EXPECT_FALSE(test::file_exists(dir + "/p.json"));
}

TEST(Viewer3d, ThePandasFingersAreDrawnWhereTheModelPutsThem) {
  // URDF geometry, fingers open: link 7 carries 11 primitives (its own 6, the
  // hand's 3, a box per finger), all in the page, at their placed positions.
  const std::string dir = test::temp_dir();
  {
    std::ofstream out(dir + "/fingers.yaml");
    out << "arm: {urdf: " << VARM_SOURCE_DIR << "/robots/panda.urdf, tip_link: panda_hand_tcp, "
        << "joint_values: {panda_finger_joint1: 0.04}}\n"
        << "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\ngoal: [0.5, 0.2, 0.4]\n";
  }
  const io::Scenario s = io::load_scenario(dir + "/fingers.yaml");
  const io::SpatialScene scene = io::read_spatial_scene(s);
  io::Viewer3dInput in;
  in.title = "fingers";
  in.arms = &s.arms;
  in.model = &scene.model;
  in.shapes = &scene.shapes;
  in.path = {s.start};
  in.times = {0.0};
  in.goal = s.goal_point;
  in.status = "reached";
  const nlohmann::json d = viewer_data(io::viewer3d_html(in));
  size_t on_link7 = 0;
  for (const auto& p : d.at("primitives")) on_link7 += p.at("link") == 7 ? 1 : 0;
  EXPECT_EQ(on_link7, 11u);
  KinematicsData kin(s.arms);
  ArmCollisionData placed(scene.model);
  compute_positions(s.arms, s.start, kin);
  place_primitives(scene.model, kin, placed);
  const nlohmann::json& ends = d["arm"][0];
  for (int p = scene.model.link_end(6) - 2; p < scene.model.link_end(6); ++p)  // the fingers
    EXPECT_LE((at(ends, 2 * static_cast<size_t>(p)) - placed.a.col(p)).lpNorm<Eigen::Infinity>(), kRounding);
}

}  // namespace
}  // namespace varm
