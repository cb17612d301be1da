// A catalogue of bad inputs across `varm solve`, `varm plan` and `varm simulate`
// (issue 6): every one exits 2 with one message on stderr that names the
// problem ("expected ...") and where it is (the field path, the file, the
// line), prints nothing on stdout and leaves no output file behind, not even a
// temporary one. The solve cases of tests/test_solve_request.cpp are not
// repeated here; the scenario cases run on both plan and simulate.

#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <cctype>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/run_cli.hpp"

namespace varm {
namespace {

using test::run_varm;
using test::temp_dir;
using test::temp_file;

// A valid scenario for both plan and simulate: three links, two virtual
// points, one obstacle of every kind, all far from the arm and the goal.
const std::string kScenario = R"(name: catalogue
arm:
  planar:
    links: {count: 3, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}
points:
  - {link: 1, at: 0.5}
  - {joint: 2}
task: [x, y]
start: [0.3, 0.3, 0.3]
goal: [0.3, 0.9]
obstacles:
  - {circle: {center: [0.9, 0.9], radius: 0.1}}
  - {polygon: [[-0.8, -0.2], [-0.6, -0.2], [-0.6, 0.0]]}
  - {segment: [[0.8, -0.5], [1.0, -0.4]]}
  - {polyline: [[-1.0, 1.0], [-0.8, 1.1], [-0.6, 1.0]]}
planner: {search_radius: 0.12}
simulation: {duration: 2}
)";

// A valid solve request on the same arm and points.
const std::string kRequest = R"(arm:
  planar:
    links: {count: 3, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}
points:
  - {link: 1, at: 0.5}
  - {joint: 2}
task: [x, y]
q: [0.3, 0.3, 0.3]
dx: [0, 0, 0, 0, 0.01, 0]
)";

// `base` with the first occurrence of `from` replaced by `to`.
std::string with(const std::string& base, const std::string& from, const std::string& to) {
  std::string s = base;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the base text";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

enum class Kind {
  Text,            // the file holds `scenario` (plan, simulate) or `request` (solve)
  MissingFile,     // a path that does not exist
  Directory,       // a directory instead of a file
  UnwritableOut,   // a valid input, but --json into a folder that does not exist
  OutIsDirectory,  // a valid input, but --json names a directory
};

struct BadInput {
  std::string name;
  std::vector<std::string> commands;  // of "solve", "plan", "simulate"
  std::string scenario, request;      // the file for plan/simulate and for solve
  std::vector<std::string> message;   // every one must appear in stderr
  Kind kind = Kind::Text;
};
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

const std::vector<std::string> kScene = {"plan", "simulate"};
const std::vector<std::string> kAll = {"solve", "plan", "simulate"};
// Obstacles: the cases below run on plan; simulate reads them too (see the start/goal checks).
const std::vector<std::string> kPlan = {"plan"};

// A change of the scenario, for `commands` (plan and/or simulate).
BadInput S(std::string name, std::vector<std::string> commands, const std::string& from,
           const std::string& to, std::vector<std::string> message) {
  return {std::move(name), std::move(commands), with(kScenario, from, to), "", std::move(message)};
}
// The same change of the scenario and of the request, for all three commands.
BadInput A(std::string name, const std::string& from, const std::string& to,
           std::vector<std::string> message) {
  return {std::move(name), kAll, with(kScenario, from, to), with(kRequest, from, to),
          std::move(message)};
}
// The same file for all three commands.
BadInput R(std::string name, const std::string& text, std::vector<std::string> message) {
  return {std::move(name), kAll, text, text, std::move(message)};
}
// A problem with the paths rather than the content.
BadInput P(std::string name, std::vector<std::string> commands, Kind kind,
           std::vector<std::string> message) {
  return {std::move(name), std::move(commands), kScenario, kRequest, std::move(message), kind};
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  if (DIR* d = ::opendir(dir.c_str())) {
    while (const dirent* e = ::readdir(d)) {
      const std::string n = e->d_name;
      if (n != "." && n != "..") names.push_back(n);
    }
    ::closedir(d);
  }
  return names;
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputs, ExitTwoWithAMessageNamingTheProblemAndNoOutputFile) {
  const BadInput& b = GetParam();
  for (const std::string& command : b.commands) {
    SCOPED_TRACE(command);
    const std::string& text = command == "solve" ? b.request : b.scenario;
    const std::string in_dir = temp_dir();
    std::string input = in_dir + "/input.yaml";
    if (b.kind == Kind::MissingFile) input = in_dir + "/missing.yaml";
    else if (b.kind == Kind::Directory) ::mkdir(input.c_str(), 0755);
    else write_text(input, text);

    // Outputs go to a fresh folder that must still be empty afterwards.
    const std::string out_dir = temp_dir();
    std::vector<std::string> args = {command, input};
    std::string json = out_dir + "/out.json";
    if (b.kind == Kind::UnwritableOut) json = out_dir + "/no/such/folder/out.json";
    if (b.kind == Kind::OutIsDirectory) ::mkdir(json.c_str(), 0755);
    if (command != "solve")
      args.insert(args.end(), {"--json", json, "--csv", out_dir + "/out.csv", "--svg",
                               out_dir + "/out.svg"});
    const test::CliRun r = run_varm(args);

    EXPECT_EQ(r.exit_code, 2) << b.name << ": " << r.err;
    EXPECT_EQ(r.out, "") << b.name;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << b.name << ": " << r.err;
    EXPECT_NE(r.err.find("expected"), std::string::npos) << b.name << ": " << r.err;
    for (const std::string& m : b.message)
      EXPECT_NE(r.err.find(m), std::string::npos) << b.name << ": no '" << m << "' in " << r.err;
    std::vector<std::string> left = files_in(out_dir);
    if (b.kind == Kind::OutIsDirectory) left.erase(std::remove(left.begin(), left.end(), "out.json"), left.end());
    EXPECT_TRUE(left.empty()) << b.name << ": left " << (left.empty() ? "" : left.front());
  }
}

// 5000 nested lists: a parser that recurses without a limit overflows its stack.
const std::string kNested = [] {
  std::string s = "arm: ";
  for (int i = 0; i < 5000; ++i) s += "[";
  return s + "\n";
}();

const std::string kNested600 = [] {
  std::string s = "{\"arm\": ";
  for (int i = 0; i < 600; ++i) s += "[";
  for (int i = 0; i < 600; ++i) s += "]";
  return s + "}";
}();

const std::string kSimulation = "simulation: {duration: 2}";
const std::string kObstacles = kScenario.substr(kScenario.find("obstacles:"), kScenario.find("planner:") - kScenario.find("obstacles:"));
const std::string kPlanner = "planner: {search_radius: 0.12}";
const std::string kTriangle = "[[-0.8, -0.2], [-0.6, -0.2], [-0.6, 0.0]]";
const std::string kManyObstacles = [] {
  std::string s = "obstacles:\n";
  for (int i = 0; i < 10001; ++i) s += "  - {circle: {center: [" + std::to_string(5 + i % 100) + ", 5], radius: 0.1}}\n";
  return s;
}();

const BadInput kCatalogue[] = {
    // Files and paths.
    P("missing file", kAll, Kind::MissingFile, {"missing.yaml", "no such file"}),
    P("directory instead of a file", kAll, Kind::Directory, {"input.yaml", "directory"}),
    P("output in a missing folder", kScene, Kind::UnwritableOut, {"--json", "no/such/folder: no such folder"}),
    P("output path is a directory", kScene, Kind::OutIsDirectory, {"out.json", "directory"}),
    R("binary garbage", std::string("\x7f" "ELF\x02\x01\x00\x00\xff\xfe", 10), {"input.yaml", "binary"}),
    R("empty file", "", {"input.yaml", "empty"}),
    R("only a comment", "# nothing here\n", {"input.yaml", "empty"}),
    R("top level is a list", "- arm\n- start\n", {"input.yaml", "mapping"}),
    R("deeply nested lists", kNested, {"input.yaml"}),
    // Syntax.
    A("unclosed bracket", "task: [x, y]", "task: [x, y", {"input.yaml", "line"}),
    A("unterminated quote", "task: [x, y]", "task: [\"x, y]", {"input.yaml", "line"}),
    A("mapping inside a scalar", "task: [x, y]", "task: x: y", {"input.yaml", "line"}),
    A("tab indentation", "task: [x, y]", "task:\n\t- x", {"input.yaml", "line"}),
    S("unknown anchor", kScene, "start: [0.3, 0.3, 0.3]", "start: *nowhere", {"input.yaml"}),
    // Keys.
    S("missing start", kScene, "start: [0.3, 0.3, 0.3]\n", "", {"start", "missing"}),
    S("missing goal", kScene, "goal: [0.3, 0.9]\n", "", {"goal", "missing"}),
    A("missing links", "    links: {count: 3, length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}\n", "    base: [0, 0]\n", {"arm.planar.links", "missing"}),
    S("unknown top-level key", kScene, "goal: [0.3, 0.9]", "goal: [0.3, 0.9]\nspeed: 3", {"speed", "unknown key"}),
    S("unknown obstacle kind", kPlan, "{segment: [[0.8", "{wall: [[0.8", {"obstacles[3]", "wall"}),
    S("unknown circle key", kPlan, "radius: 0.1}", "radius: 0.1, colour: red}", {"obstacles[1].circle.colour"}),
    // Start and goal against the obstacles and the arm's reach (io::check_start_and_goal).
    S("start in collision with an obstacle", kScene, "center: [0.9, 0.9]", "center: [0.35, 0.1]", {"start", "free of collisions", "obstacles[1]"}),
    {"start in collision with itself", kScene,
     with(with(kScenario, "count: 3", "count: 4"), "start: [0.3, 0.3, 0.3]", "start: [0, 3.0, 3.0, 0]"), "",
     {"start", "free of collisions", "link"}},
    S("goal inside an obstacle", kScene, "goal: [0.3, 0.9]", "goal: [0.9, 0.9]", {"goal", "inside obstacles[1]"}),
    S("goal out of reach", kScene, "goal: [0.3, 0.9]", "goal: [5, 5]", {"goal", "reach"}),
    S("negative radius in a simulated scene", {"simulate"}, "radius: 0.1", "radius: -0.1", {"obstacles[1].circle.radius", "positive"}),
    S("unknown planner key", {"plan"}, kPlanner, "planner: {search_radius: 0.12, speed: 2}", {"planner.speed"}),
    S("unknown simulation key", {"simulate"}, kSimulation, "simulation: {duration: 2, speed: 2}", {"simulation.speed"}),
    A("unknown point key", "{joint: 2}", "{joint: 2, colour: red}", {"points[2].colour"}),
    // Types.
    S("start is a number", kScene, "start: [0.3, 0.3, 0.3]", "start: 0.3", {"start", "'0.3'"}),
    S("goal is a mapping", kScene, "goal: [0.3, 0.9]", "goal: {x: 0.3, y: 0.9}", {"goal.x", "unknown key 'x'", "position"}),
    S("radius is text", kPlan, "radius: 0.1", "radius: big", {"obstacles[1].circle.radius", "'big'"}),
    S("obstacles is a mapping", kPlan, kObstacles, "obstacles: {circle: {center: [0.9, 0.9], radius: 0.1}}\n", {"obstacles", "list"}),
    A("link count is fractional", "count: 3", "count: 2.5", {"arm.planar.links.count", "integer"}),
    A("arm is a list", "arm:\n  planar:", "arm:\n  - planar:", {"arm", "mapping"}),
    S("planner max_steps is text", {"plan"}, kPlanner, "planner: {max_steps: many}", {"planner.max_steps"}),
    S("simulation gravity is text", {"simulate"}, kSimulation, "simulation: {gravity: maybe}", {"simulation.gravity"}),
    // Sizes.
    S("start too short", kScene, "start: [0.3, 0.3, 0.3]", "start: [0.3, 0.3]", {"start", "3 joint"}),
    S("start too long", kScene, "start: [0.3, 0.3, 0.3]", "start: [0.3, 0.3, 0.3, 0.3]", {"start", "3 joint"}),
    S("goal with three numbers", kScene, "goal: [0.3, 0.9]", "goal: [0.3, 0.9, 0.1]", {"goal", "2 numbers"}),
    S("circle center with one number", kPlan, "center: [0.9, 0.9]", "center: [0.9]", {"obstacles[1].circle.center"}),
    S("segment with three points", kPlan, "{segment: [[0.8, -0.5], [1.0, -0.4]]}", "{segment: [[0.8, -0.5], [1.0, -0.4], [1.1, -0.4]]}", {"obstacles[3].segment"}),
    S("gains of the wrong count", {"simulate"}, kSimulation, "simulation: {gains: {k: [1, 2]}}", {"simulation.gains.k"}),
    A("base with three numbers", "  planar:\n", "  planar:\n    base: [0, 0, 0]\n", {"arm.planar.base", "2 numbers"}),
    // Numbers.
    S("NaN in start", kScene, "start: [0.3,", "start: [.nan,", {"start[1]", "finite"}),
    S("infinite goal", kScene, "goal: [0.3,", "goal: [-.inf,", {"goal[1]", "finite"}),
    S("start too large for a double", kScene, "start: [0.3,", "start: [1e400,", {"start[1]", "fits a double"}),
    A("link length too large for a double", "length: 0.4", "length: 1e999", {"arm.planar.links.length", "fits a double"}),
    S("NaN circle radius", kPlan, "radius: 0.1", "radius: .NaN", {"obstacles[1].circle.radius", "finite"}),
    S("negative circle radius", kPlan, "radius: 0.1", "radius: -0.1", {"obstacles[1].circle.radius", "positive"}),
    S("zero circle radius", kPlan, "radius: 0.1", "radius: 0", {"obstacles[1].circle.radius", "positive"}),
    A("zero-length link", "length: 0.4", "length: 0", {"arm.planar.links.length", "positive"}),
    A("negative denormal link length", "length: 0.4", "length: -4e-320", {"arm.planar.links.length", "positive"}),
    A("NaN link mass", "mass: 0.5", "mass: .nan", {"arm.planar.links.mass", "finite"}),
    S("malformed number", kScene, "goal: [0.3,", "goal: [0.3.1,", {"goal[1]", "number"}),
    S("negative planner radius", {"plan"}, kPlanner, "planner: {search_radius: -0.12}", {"planner.search_radius", "positive"}),
    S("k_i not above one", {"plan"}, kPlanner, "planner: {k_i: 1}", {"planner.k_i"}),
    S("negative simulation step", {"simulate"}, kSimulation, "simulation: {step: -0.001}", {"simulation.step", "positive"}),
    S("infinite simulation duration", {"simulate"}, kSimulation, "simulation: {duration: .inf}", {"simulation.duration", "finite"}),
    S("absurd simulation duration", {"simulate"}, kSimulation, "simulation: {duration: 1e12}", {"simulation.duration"}),
    S("start outside joint limits", kScene, "arm:\n  planar:", "arm:\n  limits: [[-1, 1], [-1, 1], [-0.1, 0.1]]\n  planar:", {"start[3]", "limits"}),
    // Geometry.
    S("polygon with two vertices", kPlan, kTriangle, "[[-0.8, -0.2], [-0.6, -0.2]]", {"obstacles[2].polygon", "3 vertices"}),
    S("polygon with collinear vertices", kPlan, kTriangle, "[[-0.8, -0.2], [-0.7, -0.2], [-0.6, -0.2]]", {"obstacles[2].polygon"}),
    S("self-intersecting polygon", kPlan, kTriangle, "[[-0.8, -0.2], [-0.6, 0.0], [-0.6, -0.2], [-0.8, 0.0]]", {"obstacles[2].polygon"}),
    S("polygon with a repeated vertex", kPlan, kTriangle, "[[-0.8, -0.2], [-0.6, -0.2], [-0.6, -0.2], [-0.6, 0.0]]", {"obstacles[2].polygon"}),
    S("zero-length segment", kPlan, "[[0.8, -0.5], [1.0, -0.4]]", "[[0.8, -0.5], [0.8, -0.5]]", {"obstacles[3].segment"}),
    A("point on a missing link", "{link: 1, at: 0.5}", "{link: 4, at: 0.5}", {"points[1].link"}),
    A("point at fraction zero", "{link: 1, at: 0.5}", "{link: 1, at: 0}", {"points[1].at"}),
    A("point on the base joint", "{joint: 2}", "{joint: 1}", {"points[2].joint"}),
    S("three-coordinate task for the planner", {"plan"}, "task: [x, y]", "task: [x, y, phi]", {"task"}),
    // Range and size (issue 18.1, 18.5, 18.9).
    S("wall beyond the coordinate range", kPlan, "{segment: [[0.8, -0.5], [1.0, -0.4]]}",
      "{segment: [[0.9, -1e15], [0.9, 1e15]]}", {"obstacles[3].segment[1]", "1e6 m"}),
    S("circle beyond the coordinate range", kPlan, "center: [0.9, 0.9], radius: 0.1", "center: [0.9, 1e155], radius: 1e155",
      {"obstacles[1].circle.center", "1e6 m"}),
    S("goal beyond the coordinate range", kScene, "goal: [0.3, 0.9]", "goal: [0.3, 2e6]", {"goal[2]", "1e6 m", "2e6"}),
    A("link longer than the coordinate range", "length: 0.4", "length: 2e6", {"arm.planar.links[1].length", "1e6 m"}),
    A("base beyond the coordinate range", "  planar:\n", "  planar:\n    base: [0, -5e6]\n", {"arm.planar.base", "1e6 m"}),
    R("JSON nested 600 deep", kNested600, {"input.yaml (line 1", "nested too deeply"}),
    S("more obstacles than the limit", kPlan, kObstacles, kManyObstacles, {"obstacles", "at most 10000 obstacles"}),
    // Misspellings (issue 12.6).
    S("misspelt top-level key", kScene, "goal: [0.3, 0.9]", "goal: [0.3, 0.9]\nobstacle: []", {"obstacle", "did you mean \"obstacles\""}),
    A("misspelt task axis", "task: [x, y]", "task: [x, yy]", {"task[2]", "did you mean \"y\""}),
    A("misspelt angles value", "task: [x, y]", "task: [x, y]\nangles: degs", {"angles", "did you mean \"deg\""}),
    S("misspelt obstacle kind", kPlan, "{circle: {center", "{cirle: {center", {"obstacles[1].cirle", "did you mean \"circle\""}),
};

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputs, ::testing::ValuesIn(kCatalogue),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           std::string n = info.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(BadInputs, CatalogueCoversEveryCommandAndFortyCases) {
  int solve = 0, plan = 0, simulate = 0;
  for (const BadInput& b : kCatalogue)
    for (const std::string& c : b.commands) {
      solve += c == "solve";
      plan += c == "plan";
      simulate += c == "simulate";
    }
  EXPECT_GE(sizeof(kCatalogue) / sizeof(kCatalogue[0]), 40u);
  EXPECT_GE(solve, 20);
  EXPECT_GE(plan, 40);
  EXPECT_GE(simulate, 30);
}

// The base inputs themselves are good: no case above fails for a reason
// other than the one it names.
TEST(BadInputs, BaseInputsAreValid) {
  const std::string dir = temp_dir();
  const std::string scenario = dir + "/base.yaml", req = dir + "/request.yaml";
  write_text(scenario, kScenario);
  write_text(req, kRequest);
  EXPECT_EQ(run_varm({"solve", req}).exit_code, 0);
  for (const char* c : {"plan", "simulate"}) {
    const test::CliRun r = run_varm({c, scenario, "--json", dir + "/" + c + ".json"});
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << c << ": " << r.err;
    EXPECT_TRUE(test::file_exists(dir + "/" + c + ".json")) << c;
  }
}


// ---- Issue 26, item 7: the red team's inputs of the new surfaces ----------

const std::string kSource = VARM_SOURCE_DIR;

std::string red_scenario(const std::string& name) { return kSource + "/scenarios/" + name + ".yaml"; }

// panda_reach.yaml with its URDF path made absolute (the copy lives elsewhere),
// a short simulation, and `extra` appended.
std::string red_panda(const std::string& extra = "") {
  std::string text = test::read_text(red_scenario("panda_reach"));
  text = with(text, "../robots/panda.urdf", kSource + "/robots/panda.urdf");
  text = with(text, "duration: 10", "duration: 0.2");
  return text + extra;
}

TEST(RedTeam, EveryCommandExitsThreeWhenStandardOutputCannotBeWritten) {
  struct stat st{};
  if (::stat("/dev/full", &st) != 0 || !S_ISCHR(st.st_mode)) GTEST_SKIP() << "no /dev/full";
  const std::string dir = temp_dir();
  write_text(dir + "/fig6a.yaml", test::read_text(red_scenario("fig6a")));
  const std::vector<std::vector<std::string>> commands = {
      {"solve", kSource + "/examples/fig3c.yaml"},
      {"ik", kSource + "/examples/ik_planar.yaml"},
      {"plan", red_scenario("fig6a"), "--planner", "local"},
      {"plan", red_scenario("fig6a"), "--planner", "local", "--csv", "-"},
      {"simulate", red_scenario("fig4a")},
      {"bench-plan", dir, "--planners", "local"},
  };
  for (const auto& args : commands) {
    const test::CliRun r = test::run_varm_with_stdout(args, "/dev/full");
    EXPECT_EQ(r.exit_code, 3) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("standard output"), std::string::npos) << args[0] << ": " << r.err;
    // The same command into a file succeeds (0, or 1 for a plan that did not reach).
    const test::CliRun ok = test::run_varm_with_stdout(args, dir + "/out.txt");
    EXPECT_TRUE(ok.exit_code == 0 || ok.exit_code == 1) << args[0] << ": " << ok.err;
  }
}

TEST(RedTeam, AnExistingRegularFileUnderDevIsReplacedWhole) {
  struct stat st{};
  if (::stat("/dev/shm", &st) != 0 || !S_ISDIR(st.st_mode) || ::access("/dev/shm", W_OK) != 0)
    GTEST_SKIP() << "no writable /dev/shm";
  const std::string out = "/dev/shm/varm-test-" + std::to_string(::getpid()) + ".json";
  write_text(out, std::string(1 << 20, ' ') + "garbage that a shorter output would leave behind");
  const test::CliRun r = run_varm({"plan", red_scenario("fig6a"), "--planner", "local", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = test::read_text(out);
  ::unlink(out.c_str());
  EXPECT_EQ(text.find("garbage"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::accept(text));
}

TEST(RedTeam, IkTargetsAreCoordinatesWithinTheRange) {
  const std::string arm = "arm: {urdf: " + kSource + "/robots/panda.urdf, tip_link: panda_hand_tcp}\n";
  struct Case {
    std::string text, field;
  };
  const Case cases[] = {
      {arm + "target: [1e7, 0, 0]\n", "target[1]"},
      {arm + "target: [0, 0, 1e300]\n", "target[3]"},
      {arm + "target: {position: [0.4, -1e300, 0.5]}\n", "target.position[2]"},
      {arm + "targets: [[0.4, 0.1, 0.5], [2e6, 0, 0]]\n", "targets[2][1]"},
      {arm + "target: {position: [0.4, 0.1, 0.5], rpy: [1e300, 0, 0]}\n", "target.rpy[1]"},
  };
  for (const Case& c : cases) {
    const test::CliRun r = run_varm({"ik", "-"}, c.text);
    EXPECT_EQ(r.exit_code, 2) << c.text << r.err << r.out;
    EXPECT_NE(r.err.find(c.field), std::string::npos) << c.text << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  // At the range's edge: an answer (not solved), with joint values within the limits.
  const test::CliRun edge = run_varm({"ik", "-"}, arm + "target: [1e6, 0, 0]\nmax_restarts: 2\n");
  EXPECT_EQ(edge.exit_code, 1) << edge.err;
  const nlohmann::json j = nlohmann::json::parse(edge.out);
  ASSERT_EQ(j["q"].size(), 7u);
  for (const auto& v : j["q"]) EXPECT_LT(std::abs(v.get<double>()), 3.1) << edge.out;
}

TEST(RedTeam, StringsThatAreNotUtf8AreRefusedWhenRead) {
  const std::string dir = temp_dir();
  struct Case {
    std::string label, text, message;
  };
  const Case cases[] = {
      {"a raw byte in name", with(kScenario, "name: catalogue", "name: caf\xE9"), "name"},
      {"a raw byte in description", with(kScenario, "name: catalogue", "name: x\ndescription: \xFF\xFE"), "description"},
  };
  for (const Case& c : cases) {
    for (const char* command : {"plan", "simulate"}) {
      write_text(dir + "/s.yaml", c.text);
      const test::CliRun r = run_varm({command, dir + "/s.yaml", "--json", dir + "/out.json"});
      EXPECT_EQ(r.exit_code, 2) << c.label << ": " << r.err;
      EXPECT_NE(r.err.find("UTF-8"), std::string::npos) << c.label << ": " << r.err;
      EXPECT_NE(r.err.find(c.message), std::string::npos) << c.label << ": " << r.err;
      EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
      EXPECT_FALSE(test::file_exists(dir + "/out.json")) << c.label;
    }
  }
  // A file name (the scenario's name without `name:`) that is not UTF-8.
  const std::string bad = dir + "/caf\xE9.yaml";
  write_text(bad, with(kScenario, "name: catalogue\n", ""));
  for (const char* command : {"plan", "simulate"}) {
    const test::CliRun r = run_varm({command, bad, "--json", dir + "/out.json"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("UTF-8"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("\\xE9"), std::string::npos) << r.err;  // shown, not written raw
    EXPECT_FALSE(test::file_exists(dir + "/out.json"));
  }
}

// The JSON embedded in an HTML output: between `open` and the next "</script>"
// (or, with `close`, up to it).
std::string embedded(const std::string& html, const std::string& open, const std::string& close) {
  const size_t a = html.find(open);
  if (a == std::string::npos) return "";
  const size_t from = a + open.size();
  return html.substr(from, html.find(close, from) - from);
}

TEST(RedTeam, JsonInHtmlHasNoMarkup) {
  const std::string name = "<!--<script> </script><b>&amp;";
  const std::string dir = temp_dir();
  // The planar plan's canvas page: `const D = {...};`.
  write_text(dir + "/planar.yaml",
             with(test::read_text(red_scenario("fig6a")), "name: fig6a", "name: \"" + name + "\""));
  const test::CliRun planar = run_varm({"plan", dir + "/planar.yaml", "--planner", "local", "--html", dir + "/p.html"});
  ASSERT_EQ(planar.exit_code, 0) << planar.err;
  const std::string d = embedded(test::read_text(dir + "/p.html"), "const D = ", ";\n");
  ASSERT_FALSE(d.empty());
  EXPECT_EQ(d.find_first_of("<>&"), std::string::npos) << d.substr(0, 200);
  EXPECT_EQ(nlohmann::json::parse(d)["name"], name);
  // The 3D viewer's <script type="application/json">.
  write_text(dir + "/spatial.yaml", with(red_panda(), "name: panda_reach", "name: \"" + name + "\""));
  const test::CliRun spatial = run_varm({"simulate", dir + "/spatial.yaml", "--html", dir + "/s.html"});
  ASSERT_TRUE(spatial.exit_code == 0 || spatial.exit_code == 1) << spatial.err;
  const std::string v =
      embedded(test::read_text(dir + "/s.html"), "<script type=\"application/json\" id=\"varm-data\">", "</script>");
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.find_first_of("<>&"), std::string::npos) << v.substr(0, 200);
  EXPECT_NE(nlohmann::json::parse(v).dump().find("<!--<script>"), std::string::npos);
}

TEST(RedTeam, MessagesSayWhatIsWrongInTheFilesTerms) {
  // --time-limit 0: a short message, not the largest double in 309 digits.
  for (const char* t : {"0", "-1", "inf", "nan", "x"}) {
    const test::CliRun r = run_varm({"plan", red_scenario("fig6a"), "--time-limit", t});
    EXPECT_EQ(r.exit_code, 2) << t;
    EXPECT_NE(r.err.find("positive finite number of seconds"), std::string::npos) << r.err;
    EXPECT_LT(r.err.size(), 200u) << r.err;
  }
  // angles: deg on a URDF arm: the limits in degrees beside the start in degrees
  // (joint 4 of the Panda: -176 .. -4 deg).
  const std::string deg = with(red_panda(), "start: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]",
                               "angles: deg\nstart: [0, -45, 0, 10, 0, 90, 45]");
  const test::CliRun d = run_varm({"simulate", "-"}, deg);
  EXPECT_EQ(d.exit_code, 2) << d.err;
  EXPECT_NE(d.err.find("start[4]"), std::string::npos) << d.err;
  EXPECT_NE(d.err.find("-176"), std::string::npos) << d.err;
  EXPECT_NE(d.err.find("deg"), std::string::npos) << d.err;
  EXPECT_EQ(d.err.find("-3.07"), std::string::npos) << d.err;  // not the radians
  // rpy out of range: which element, and its value.
  const test::CliRun rpy =
      run_varm({"simulate", "-"}, red_panda("  - {box: {center: [0.5, 0.3, 0.1], size: [0.1, 0.1, 0.1], rpy: [0, 1e300, 0]}}\n"));
  EXPECT_EQ(rpy.exit_code, 2) << rpy.err;
  EXPECT_NE(rpy.err.find("rpy[2]"), std::string::npos) << rpy.err;
  EXPECT_NE(rpy.err.find("1e300"), std::string::npos) << rpy.err;
  EXPECT_EQ(rpy.err.find("a list of 3"), std::string::npos) << rpy.err;
  // A symbolic link loop is not "no such file".
  const std::string dir = temp_dir();
  ASSERT_EQ(::symlink((dir + "/loop.yaml").c_str(), (dir + "/loop.yaml").c_str()), 0);
  const test::CliRun loop = run_varm({"plan", dir + "/loop.yaml"});
  EXPECT_EQ(loop.exit_code, 2);
  EXPECT_NE(loop.err.find("symbolic link loop"), std::string::npos) << loop.err;
  write_text(dir + "/mesh.yaml", red_panda("  - {mesh: {file: loop.yaml}}\n"));
  const test::CliRun mesh = run_varm({"simulate", dir + "/mesh.yaml"});
  EXPECT_EQ(mesh.exit_code, 2);
  EXPECT_NE(mesh.err.find("symbolic link loop"), std::string::npos) << mesh.err;
  write_text(dir + "/urdf.yaml", with(red_panda(), kSource + "/robots/panda.urdf", dir + "/loop.yaml"));
  const test::CliRun urdf = run_varm({"simulate", dir + "/urdf.yaml"});
  EXPECT_EQ(urdf.exit_code, 2);
  EXPECT_NE(urdf.err.find("symbolic link loop"), std::string::npos) << urdf.err;
}

TEST(RedTeam, BenchScenesFindsTheShippedRobotsFromAnyFolder) {
  const std::string dir = temp_dir();
  const test::CliRun r = test::run_varm_with_stdout(
      {"bench-scenes", dir + "/scenes", "--arm", "ur5", "--families", "tabletop", "--per-family", "1"},
      dir + "/stdout", dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<std::string> scenes = files_in(dir + "/scenes");
  ASSERT_EQ(scenes.size(), 1u);
  // The scene it wrote loads from there too.
  const test::CliRun check = run_varm({"plan", dir + "/scenes/" + scenes[0], "--planner", "local", "--json", dir + "/p.json"});
  EXPECT_TRUE(check.exit_code == 0 || check.exit_code == 1) << check.err;
}

}  // namespace
}  // namespace varm

namespace varm {
namespace {

// A MoveIt problem (docs/FORMAT.md, "MoveIt problems") whose scene or request
// is bad: exit 2, one line naming the file's role and the message's field.
TEST(BadInputs, MoveitScenesAndRequestsNameTheFileAndTheField) {
  const std::string data = std::string(VARM_SOURCE_DIR) + "/tests/data/moveit/";
  const std::string scene = test::read_text(data + "scene_all.yaml");
  const std::string request = test::read_text(data + "request_joints.yaml");
  struct Case {
    const char* name;
    std::string scene, request, message;
  };
  const std::vector<Case> cases = {
      {"scene not YAML", "world: [unclosed\n", request, "moveit.scene: "},
      {"request not YAML", scene, "goal_constraints: {\n", "moveit.request: "},
      {"unknown joint", scene, with(request, "panda_finger_joint1]", "panda_joint9]"),
       "moveit.request: start_state.joint_state.name[8] (line 10): expected joints of the URDF, found 'panda_joint9'"},
      {"no start", with(scene, "  joint_state:\n", "  joint_statx:\n"), with(request, "  joint_state:\n", "  joint_statx:\n"),
       "moveit.request: start_state.joint_state: expected a start"},
      {"primitive type 7", with(scene, "        - type: 2                 # SPHERE [radius]", "        - type: 7"), request,
       "moveit.scene: world.collision_objects[2].primitives[1].type (line 53): expected 1 (box), 2 (sphere), 3 "
       "(cylinder) or 4 (cone), found 7"},
      {"empty mesh", with(scene, "            - vertex_indices: [0, 2, 1]\n            - vertex_indices: [0, 1, 3]\n"
                                 "            - vertex_indices: [0, 3, 2]\n            - vertex_indices: [1, 2, 3]\n",
                          "            []\n"),
       request, "moveit.scene: world.collision_objects[4].meshes[1].triangles"},
      {"zero quaternion", with(scene, "orientation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}",
                               "orientation: {x: 0, y: 0, z: 0, w: 0}"),
       request, "moveit.scene: world.collision_objects[1].pose.orientation (line 42): expected a unit quaternion"},
      {"goal beyond a limit", scene, with(request, "panda_joint4, position: -2.0", "panda_joint4, position: 0.5"),
       "moveit.request: goal_constraints[1].joint_constraints[4].position (line 19): expected a value within joint "
       "'panda_joint4''s limits [-3.0718, -0.0698], found 0.5"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string dir = temp_dir();
    write_text(dir + "/scene.yaml", c.scene);
    write_text(dir + "/request.yaml", c.request);
    write_text(dir + "/problem.yaml", "arm: {urdf: " + std::string(VARM_SOURCE_DIR) + "/robots/panda.urdf, srdf: " + data +
                                          "panda_moveit.srdf, group: panda_arm, tip_link: panda_hand_tcp}\n"
                                          "moveit: {scene: scene.yaml, request: request.yaml}\n");
    const test::CliRun r = run_varm({"plan", dir + "/problem.yaml", "--json", dir + "/out.json"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_FALSE(test::file_exists(dir + "/out.json"));
  }
}

}  // namespace
}  // namespace varm
