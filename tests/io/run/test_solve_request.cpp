// `varm solve`: DESIGN.md's contract, on good and bad requests.

#include "varm/io/run/solve_request.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

using test::run_varm;
using test::temp_file;

const char* kGood = R"(
arm:
  planar:
    links: {count: 5, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}
points:
  - {link: 2, at: 0.5}
  - {joint: 4}
  - {link: 5, at: 0.5}
task: [x, y]
q: [0.3, 0.2, 0.1, 0.0, -0.1]
dx: [0, 0, 0, 0, 0, 0, 0.01, 0.0]
)";

TEST(SolveRequest, GoodRequestPrintsOneJsonObject) {
  for (const bool use_stdin : {false, true}) {
    const test::CliRun r =
        use_stdin ? run_varm({"solve", "-"}, kGood) : run_varm({"solve", temp_file(kGood)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["rows"], 8);
    EXPECT_EQ(j["cols"], 5);
    EXPECT_EQ(j["rank"], 5);
    EXPECT_EQ(j["case"], "over-constrained");
    EXPECT_EQ(j["dq"].size(), 5u);
    EXPECT_EQ(j["dx"].size(), 8u);
    EXPECT_EQ(j["points"].size(), 4u);
    EXPECT_EQ(j["jacobian"].size(), 8u);
    EXPECT_EQ(j["jacobian"][0].size(), 5u);
    // dx is J dq.
    for (size_t r0 = 0; r0 < 8; ++r0) {
      double s = 0;
      for (size_t c = 0; c < 5; ++c) s += j["jacobian"][r0][c].get<double>() * j["dq"][c].get<double>();
      EXPECT_NEAR(s, j["dx"][r0].get<double>(), 1e-12);
    }
    // The end-point is the last point: 5 links of 0.4 m from the base.
    const double x = j["points"][3][0], y = j["points"][3][1];
    EXPECT_LT(std::hypot(x, y), 2.0);
    EXPECT_GT(std::hypot(x, y), 1.5);
  }
}

TEST(SolveRequest, SingularRequestIsReportedAsSuch) {
  const std::string req = R"(
arm: {planar: {links: {count: 7, length: 0.3}}}
points: [{link: 6, at: 0.5}]
task: [x, y, phi]
q: [0.3, -0.4, 0.5, 0.2, -0.6, 0.7, 0.25]
dx: [0.01, 0, 0, 0, 0.01, 0]
weights: [1, 1, 1, 2, 2, 2]
u: [0, 0, 0, 0, 0, 0, 1]
)";
  const test::CliRun r = run_varm({"solve", temp_file(req)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["rank"], 4);
  EXPECT_EQ(j["case"], "singular");
}

// Bent 1e-6 rad from stretched, a radial goal asks for a huge step: with
// max_step_norm the answer is that step scaled down to the bound, flagged.
TEST(SolveRequest, MaxStepNormClampsAndFlagsTheStep) {
  const std::string base = R"(
arm: {planar: {links: {count: 3, length: 0.4}}}
task: [x, y]
q: [0, 1e-6, 0]
dx: [0.01, 0]
)";
  for (const char* d : {"qr", "lu", "svd"}) {
    const test::CliRun free_run = run_varm({"solve", temp_file(base + "solver: {decomposition: " + d + "}\n")});
    const test::CliRun clamped_run = run_varm(
        {"solve", temp_file(base + "solver: {decomposition: " + d + ", max_step_norm: 0.5}\n")});
    ASSERT_EQ(free_run.exit_code, 0) << free_run.err;
    ASSERT_EQ(clamped_run.exit_code, 0) << clamped_run.err;
    const nlohmann::json f = nlohmann::json::parse(free_run.out), c = nlohmann::json::parse(clamped_run.out);
    auto norm = [](const nlohmann::json& v) {
      double s = 0;
      for (const auto& x : v) s += x.get<double>() * x.get<double>();
      return std::sqrt(s);
    };
    EXPECT_FALSE(f["clamped"].get<bool>()) << d;
    EXPECT_GT(norm(f["dq"]), 1000.0) << d;
    EXPECT_TRUE(c["clamped"].get<bool>()) << d;
    EXPECT_NEAR(norm(c["dq"]), 0.5, 1e-12) << d;
    EXPECT_NEAR(c["step_scale"].get<double>(), 0.5 / norm(f["dq"]), 1e-9 * c["step_scale"].get<double>()) << d;
    for (size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(c["dq"][i].get<double>(), f["dq"][i].get<double>() * c["step_scale"].get<double>(), 1e-12) << d;
  }
}

struct BadRequest {
  const char* name;
  std::string text;
  const char* expect_in_message;  // the field the message must name
};
void PrintTo(const BadRequest& b, std::ostream* os) { *os << b.name; }

std::string with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string many_points(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "  - {link: 1, at: 0.5}\n";
  return s;
}

double dot(const nlohmann::json& row, const nlohmann::json& v) {
  double s = 0;
  for (size_t c = 0; c < v.size(); ++c) s += row[c].get<double>() * v[c].get<double>();
  return s;
}

TEST(SolveRequest, LevelsPutTheEndPointFirstAndReportEachLevel) {
  // The end-point at level 1 (2 rows of 5 joints: met exactly), the virtual
  // points below it: the end-point's rows of dx are dX* whatever the others ask.
  const std::string text = with("task: [x, y]", "task: [x, y]\nlevels: [2, 2, 2, 1]");
  const test::CliRun r = run_varm({"solve", temp_file(text)});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["levels"].size(), 3u);  // 1, 2, and u below them
  EXPECT_EQ(j["levels"][0]["level"], 1);
  EXPECT_EQ(j["levels"][0]["rows"], 2);
  EXPECT_EQ(j["levels"][0]["rank"], 2);
  EXPECT_EQ(j["levels"][0]["case"], "redundant");
  EXPECT_EQ(j["levels"][1]["rows"], 6);
  EXPECT_EQ(j["levels"][1]["rank"], 3);  // 5 joints less the 2 of level 1
  EXPECT_EQ(j["levels"][2]["task"], "u");
  EXPECT_EQ(j["rank"], 2);
  for (size_t r0 : {6u, 7u}) EXPECT_NEAR(dot(j["jacobian"][r0], j["dq"]), j["dx"][r0].get<double>(), 1e-12);
  EXPECT_NEAR(j["dx"][6].get<double>(), 0.01, 1e-12);
  EXPECT_NEAR(j["dx"][7].get<double>(), 0.0, 1e-12);
  // With one level (the default) the end-point is only least-squares.
  const nlohmann::json one = nlohmann::json::parse(run_varm({"solve", temp_file(kGood)}).out);
  EXPECT_GT(std::abs(one["dx"][6].get<double>() - 0.01), 1e-6);
}

TEST(SolveRequest, HardLimitsHoldTheStepWithinThemAndSayWhichJointIsHeld) {
  // Joint 2 at 0.2 with an upper limit of 0.2005: the step may not raise it.
  std::string text = with("task: [x, y]", "task: [x, y]\nlevels: [2, 2, 2, 1]");
  auto swap = [&](const std::string& from, const std::string& to) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  };
  swap("arm:\n  planar:", "arm:\n  limits: [[-3, 3], [-3, 0.2005], [-3, 3], [-3, 3], [-3, 3]]\n  planar:");
  swap("dx: [0, 0, 0, 0, 0, 0, 0.01, 0.0]", "dx: [0, 0, 0, 0, 0, 0, -0.05, 0.05]");
  for (const char* mode : {"hard", "hold", "clamp", "off"}) {
    const std::string t = text + "solver: {limits: " + mode + "}\n";
    const test::CliRun r = run_varm({"solve", temp_file(t)});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["limits"], mode);
    const double q2 = 0.2 + j["dq"][1].get<double>();
    for (size_t r0 = 0; r0 < 8; ++r0) EXPECT_NEAR(dot(j["jacobian"][r0], j["dq"]), j["dx"][r0].get<double>(), 1e-12);
    if (std::string(mode) == "off") {
      EXPECT_GT(q2, 0.2005);  // the free step passes the limit (else the test proves nothing)
      continue;
    }
    EXPECT_LE(q2, 0.2005 + 1e-15) << mode;
    EXPECT_EQ(j["joints"][1], "upper") << mode;
    if (std::string(mode) == "hard" || std::string(mode) == "hold") {
      // The other joints make up for joint 2: the end-point still moves as asked.
      EXPECT_EQ(j["levels"][0]["scale"], 1.0);
      EXPECT_NEAR(j["dx"][6].get<double>(), -0.05, 1e-12);
      EXPECT_NEAR(j["dx"][7].get<double>(), 0.05, 1e-12);
    }
  }
}

class SolveBadRequest : public ::testing::TestWithParam<BadRequest> {};

TEST_P(SolveBadRequest, ExitsTwoWithOneClearMessage) {
  const BadRequest& b = GetParam();
  const test::CliRun r = run_varm({"solve", temp_file(b.text)});
  EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.err;
  EXPECT_EQ(r.out, "") << b.name;
  EXPECT_NE(r.err.find(b.expect_in_message), std::string::npos) << b.name << ": " << r.err;
  EXPECT_NE(r.err.find("expected"), std::string::npos) << b.name << ": " << r.err;
  // One line.
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

const BadRequest kBad[] = {
    {"missing arm", with("arm:\n  planar:\n    links: {count: 5, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}\n", ""), "arm"},
    {"missing q", with("q: [0.3, 0.2, 0.1, 0.0, -0.1]\n", ""), "q"},
    {"missing dx", with("dx: [0, 0, 0, 0, 0, 0, 0.01, 0.0]\n", ""), "dx"},
    {"q too short", with("q: [0.3, 0.2, 0.1, 0.0, -0.1]", "q: [0.3, 0.2]"), "q"},
    {"dx too long", with("dx: [0, 0, 0, 0, 0, 0, 0.01, 0.0]", "dx: [0, 0, 0, 0, 0, 0, 0.01, 0.0, 1]"), "dx"},
    {"weights wrong length", with("task: [x, y]", "task: [x, y]\nweights: [1, 1]"), "weights"},
    {"u wrong length", with("task: [x, y]", "task: [x, y]\nu: [1, 1]"), "u"},
    {"NaN in q", with("q: [0.3,", "q: [.nan,"), "q[1]"},
    {"infinite in dx", with("dx: [0,", "dx: [.inf,"), "dx[1]"},
    {"too large for a double", with("dx: [0,", "dx: [1e999,"), "dx[1]"},
    {"text instead of a number", with("q: [0.3,", "q: [abc,"), "q[1]"},
    {"point on link 0", with("{link: 2, at: 0.5}", "{link: 0, at: 0.5}"), "points[1].link"},
    {"point beyond the last link", with("{link: 5, at: 0.5}", "{link: 6, at: 0.5}"), "points[3].link"},
    {"point on joint 1", with("{joint: 4}", "{joint: 1}"), "points[2].joint"},
    {"point on joint beyond the last", with("{joint: 4}", "{joint: 6}"), "points[2].joint"},
    {"fraction out of range", with("at: 0.5}\n  - {joint", "at: 1.5}\n  - {joint"), "points[1].at"},
    {"point without a place", with("{joint: 4}", "{where: 2}"), "points[2]"},
    {"negative weight", with("task: [x, y]", "task: [x, y]\nweights: [1, 1, 1, -1, 1, 1, 1, 1]"), "weights[4]"},
    {"zero weight", with("task: [x, y]", "task: [x, y]\nweights: [1, 1, 1, 0, 1, 1, 1, 1]"), "weights[4]"},
    {"non-positive link length", with("length: 0.4", "length: -0.4"), "arm.planar.links.length"},
    {"zero link length", with("length: 0.4", "length: 0"), "arm.planar.links.length"},
    {"negative mass", with("mass: 0.5", "mass: -1"), "arm.planar.links.mass"},
    {"zero link count", with("count: 5", "count: 0"), "arm.planar.links.count"},
    {"unknown top-level key", with("task: [x, y]", "task: [x, y]\nspeed: 3"), "speed"},
    {"unknown link key", with("com: 0.2", "com: 0.2, colour: red"), "colour"},
    {"unknown task axis", with("task: [x, y]", "task: [x, w]"), "task[2]"},
    {"spatial axis on planar arm", with("task: [x, y]", "task: [x, y, z]"), "task[3]"},
    {"repeated task axis", with("task: [x, y]", "task: [x, x]"), "task[2]"},
    {"malformed YAML", with("q: [0.3, 0.2, 0.1, 0.0, -0.1]", "q: [0.3, 0.2, 0.1, 0.0, -0.1"), "line"},
    {"not a mapping", "- 1\n- 2\n", "mapping"},
    {"empty document", "", "empty"},
    {"limits of the wrong count", with("arm:\n  planar:", "arm:\n  limits: [[-1, 1]]\n  planar:"), "arm.limits"},
    {"limits reversed", with("arm:\n  planar:", "arm:\n  limits: [[1, -1], [-1, 1], [-1, 1], [-1, 1], [-1, 1]]\n  planar:"), "arm.limits[1]"},
    {"repeated key", with("task: [x, y]", "task: [x, y]\ntask: [x, y]"), "task"},
    {"repeated nested key", with("com: 0.2", "com: 0.2, com: 0.3"), "arm.planar.links.com"},
    {"unknown decomposition", with("task: [x, y]", "task: [x, y]\nsolver: {decomposition: magic}"), "solver.decomposition"},
    {"negative absolute tolerance", with("task: [x, y]", "task: [x, y]\nsolver: {absolute_tolerance: -1}"), "solver.absolute_tolerance"},
    {"zero max step norm", with("task: [x, y]", "task: [x, y]\nsolver: {max_step_norm: 0}"), "solver.max_step_norm"},
    {"too many links", with("count: 5", "count: 1001"), "arm.planar.links.count"},
    {"too many points", with("points:\n", "points:\n" + many_points(4001)), "points"},
    {"levels of the wrong count", with("task: [x, y]", "task: [x, y]\nlevels: [1, 2]"), "levels"},
    {"level zero", with("task: [x, y]", "task: [x, y]\nlevels: [2, 2, 0, 1]"), "levels[3]"},
    {"fractional level", with("task: [x, y]", "task: [x, y]\nlevels: [2, 1.5, 2, 1]"), "levels[2]"},
    {"u level zero", with("task: [x, y]", "task: [x, y]\nu_level: 0"), "u_level"},
    {"unknown limit mode", with("task: [x, y]", "task: [x, y]\nsolver: {limits: soft}"), "solver.limits"},
    {"zero dt", with("task: [x, y]", "task: [x, y]\ndt: 0"), "dt"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, SolveBadRequest, ::testing::ValuesIn(kBad),
                         [](const ::testing::TestParamInfo<BadRequest>& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(SolveRequest, MissingFileAndDirectoryAndUsage) {
  test::CliRun r = run_varm({"solve", "/nonexistent/request.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  r = run_varm({"solve", "/tmp"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("directory"), std::string::npos) << r.err;
  r = run_varm({"solve"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_varm({"frobnicate"});
  EXPECT_EQ(r.exit_code, 2);
  r = run_varm({"solve", "-"}, std::string("\x01\x02\x00\xff", 4));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace varm
