// `varm solve` on URDF arms (src/cli/solve_command.cpp, issue 13 item 5): 3D
// points and the 3n x m Jacobian, tau = J^T F (eq. 4) when a force is given,
// `arm.urdf` relative to the request's file (stdin: the working directory),
// and every bad input exiting 2 with one line naming its field.

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

using test::run_varm;

const std::string kPandaFile = std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf";

// A request on the Panda up to its flange; `urdf` is the path as written.
std::string panda_request(const std::string& urdf, const std::string& extra = "") {
  return "arm:\n  urdf: " + urdf +
         "\n  tip_link: panda_link8\n"
         "points:\n  - {joint: 4}\n  - {link: 6, at: 0.5}\n"
         "task: [x, y, z]\n"
         "q: [0.1, -0.5, 0.2, -2.0, 0.3, 1.6, 0.7]\n"
         "dx: [0, 0, 0, 0, 0, 0, 0.01, -0.02, 0.005]\n" +
         extra;
}

// A fresh folder holding robots/arm.urdf (a copy of the Panda) and `request` at its top.
std::string folder_with_request(const std::string& request) {
  const std::string dir = test::temp_dir();
  ::mkdir((dir + "/robots").c_str(), 0700);
  std::ofstream(dir + "/robots/arm.urdf", std::ios::binary) << test::read_text(kPandaFile);
  std::ofstream(dir + "/request.yaml", std::ios::binary) << request;
  return dir;
}

TEST(SolveCommand, UrdfArmGivesSpatialPointsJacobianAndTau) {
  // The end-point force: a vertical 10 N, so that tau_1 (joint 1 about the vertical through the base) is 0.
  const std::string dir = folder_with_request(panda_request("robots/arm.urdf", "force: [1, 2, 3, 0, 0, 0, 0, 0, -10]\n"));
  const test::CliRun r = run_varm({"solve", dir + "/request.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rows"], 9);
  EXPECT_EQ(j["cols"], 7);
  ASSERT_EQ(j["points"].size(), 3u);
  for (const auto& p : j["points"]) EXPECT_EQ(p.size(), 3u);
  ASSERT_EQ(j["jacobian"].size(), 9u);
  for (const auto& row : j["jacobian"]) EXPECT_EQ(row.size(), 7u);
  // Joint 4 of the Panda lies sqrt(0.316^2 + 0.0825^2) m from the shoulder (0, 0, 0.333) at any q:
  // axis 3 passes through the shoulder, and joint 4 is 0.0825 m off it, square to it.
  const auto& p4 = j["points"][0];
  EXPECT_NEAR(std::hypot(p4[0].get<double>(), p4[1].get<double>(), p4[2].get<double>() - 0.333),
              std::hypot(0.316, 0.0825), 1e-12);
  // tau = J^T F from the printed Jacobian, and its virtual work: tau . dq = F . dX (eq. 4, 14).
  const std::vector<double> f = {1, 2, 3, 0, 0, 0, 0, 0, -10};
  ASSERT_EQ(j["tau"].size(), 7u);
  double work_joints = 0, work_points = 0;
  for (size_t c = 0; c < 7; ++c) {
    double t = 0;
    for (size_t row = 0; row < 9; ++row) t += j["jacobian"][row][c].get<double>() * f[row];
    EXPECT_NEAR(j["tau"][c].get<double>(), t, 1e-12 * (1 + std::abs(t)));
    work_joints += j["tau"][c].get<double>() * j["dq"][c].get<double>();
  }
  for (size_t row = 0; row < 9; ++row) work_points += f[row] * j["dx"][row].get<double>();
  EXPECT_NEAR(work_joints, work_points, 1e-12);
  // Without a force there is no tau.
  const std::string plain = folder_with_request(panda_request("robots/arm.urdf"));
  const test::CliRun p = run_varm({"solve", plain + "/request.yaml"});
  ASSERT_EQ(p.exit_code, 0) << p.err;
  EXPECT_FALSE(nlohmann::json::parse(p.out).contains("tau"));
}

TEST(SolveCommand, VerticalForceAtTheEndPointLoadsNoVerticalJoint) {
  // Only the end-point, F vertical: joint 1 turns about the vertical, so tau_1 = 0 for any q.
  const std::string req = "arm: {urdf: " + kPandaFile +
                          ", tip_link: panda_hand_tcp}\ntask: [x, y, z]\n"
                          "q: [0.4, -0.3, 0.5, -1.9, -0.6, 1.2, 0.3]\ndx: [0, 0, 0]\nforce: [0, 0, -20]\n";
  const test::CliRun r = run_varm({"solve", test::temp_file(req)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["tau"][0].get<double>(), 0.0, 1e-12);
  EXPECT_GT(std::abs(j["tau"][1].get<double>()), 1.0);  // joint 2 carries the moment
}

TEST(SolveCommand, UrdfPathFromStdinIsRelativeToTheWorkingDirectory) {
  const std::string dir = folder_with_request("");
  char old[4096];
  ASSERT_NE(::getcwd(old, sizeof old), nullptr);
  ASSERT_EQ(::chdir(dir.c_str()), 0);
  const test::CliRun r = run_varm({"solve", "-"}, panda_request("robots/arm.urdf"));
  const test::CliRun wrong = run_varm({"solve", "-"}, panda_request("arm.urdf"));
  ASSERT_EQ(::chdir(old), 0);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(wrong.exit_code, 2);
  EXPECT_NE(wrong.err.find("arm.urdf"), std::string::npos) << wrong.err;
}

struct BadUrdfRequest {
  const char* name;
  std::string request;      // written as request.yaml beside robots/arm.urdf
  const char* field;        // the message must name it
};
void PrintTo(const BadUrdfRequest& b, std::ostream* os) { *os << b.name; }

std::string with_text(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

const std::string kGoodUrdf = panda_request("robots/arm.urdf");

class SolveBadUrdf : public ::testing::TestWithParam<BadUrdfRequest> {};

TEST_P(SolveBadUrdf, ExitsTwoWithOneLineNamingTheField) {
  const BadUrdfRequest& b = GetParam();
  const std::string dir = folder_with_request(b.request);
  std::ofstream(dir + "/robots/broken.urdf") << "<robot name='x'><link name='a'></robot>";
  std::ofstream(dir + "/robots/two_roots.urdf") << "<robot name='x'><link name='a'/><link name='b'/></robot>";
  const test::CliRun r = run_varm({"solve", dir + "/request.yaml"});
  EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.err;
  EXPECT_EQ(r.out, "") << b.name;
  EXPECT_NE(r.err.find(b.field), std::string::npos) << b.name << ": " << r.err;
  EXPECT_NE(r.err.find("expected"), std::string::npos) << b.name << ": " << r.err;
  // One line: urdfdom's own console output does not reach stderr.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

const BadUrdfRequest kBadUrdf[] = {
    {"missing file", with_text(kGoodUrdf, "robots/arm.urdf", "robots/none.urdf"), "arm.urdf"},
    {"malformed xml", with_text(kGoodUrdf, "robots/arm.urdf", "robots/broken.urdf"), "arm.urdf"},
    {"two roots", with_text(kGoodUrdf, "robots/arm.urdf", "robots/two_roots.urdf"), "arm.urdf"},
    {"a directory", with_text(kGoodUrdf, "robots/arm.urdf", "robots"), "arm.urdf"},
    {"empty path", with_text(kGoodUrdf, "robots/arm.urdf", "''"), "arm.urdf"},
    // A device without end is refused after kMaxInputBytes, not read forever.
    {"endless device", with_text(kGoodUrdf, "robots/arm.urdf", "/dev/zero"), "arm.urdf"},
    {"unknown base", with_text(kGoodUrdf, "  tip_link:", "  base_link: panda_link00\n  tip_link:"), "arm.base_link"},
    {"unknown tip", with_text(kGoodUrdf, "panda_link8", "panda_lnk8"), "arm.tip_link"},
    {"tip above base", with_text(kGoodUrdf, "  tip_link:", "  base_link: panda_hand\n  tip_link:"), "arm.tip_link"},
    {"several leaves", with_text(kGoodUrdf, "  tip_link: panda_link8\n", ""), "arm.tip_link"},
    {"planar and urdf", with_text(kGoodUrdf, "  tip_link:", "  planar: {links: {count: 2, length: 1}}\n  tip_link:"), "arm"},
    {"unknown arm key", with_text(kGoodUrdf, "  tip_link:", "  limits: [[0, 1]]\n  tip_link:"), "arm.limits"},
    {"link radius count", with_text(kGoodUrdf, "  tip_link:", "  link_radius: [0.1, 0.1]\n  tip_link:"), "arm.link_radius"},
    {"negative link radius", with_text(kGoodUrdf, "  tip_link:", "  link_radius: -0.1\n  tip_link:"), "arm.link_radius"},
    {"self pair out of range", with_text(kGoodUrdf, "  tip_link:", "  ignore_self_pairs: [[2, 8]]\n  tip_link:"),
     "arm.ignore_self_pairs[1][2]"},
    {"self pair of one link", with_text(kGoodUrdf, "  tip_link:", "  ignore_self_pairs: [[3, 3]]\n  tip_link:"),
     "arm.ignore_self_pairs[1]"},
    {"self pair not a pair", with_text(kGoodUrdf, "  tip_link:", "  ignore_self_pairs: [[1, 2, 3]]\n  tip_link:"),
     "arm.ignore_self_pairs[1]"},
    {"q of a planar count", with_text(kGoodUrdf, "q: [0.1, -0.5, 0.2, -2.0, 0.3, 1.6, 0.7]", "q: [0.1, 0.2]"), "q"},
    {"force too short", kGoodUrdf + "force: [1, 2]\n", "force"},
    {"force not finite", kGoodUrdf + "force: [1, 2, 3, 4, 5, 6, 7, 8, .nan]\n", "force[9]"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, SolveBadUrdf, ::testing::ValuesIn(kBadUrdf),
                         [](const ::testing::TestParamInfo<BadUrdfRequest>& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace varm
