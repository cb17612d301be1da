// Reading a scenario (src/io/read/scenario.cpp): the range of coordinates (issue
// 18.1), `angles: deg` and the warnings on angles of more than one turn, and
// "did you mean" for misspelt keys and values (issue 12.6).

#include "varm/io/read/scenario.hpp"

#include <sys/stat.h>

#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "support/io_section.hpp"
#include "support/run_cli.hpp"
#include "varm/error.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/io/run/solve_request.hpp"

namespace varm::io {
namespace {

const std::string kFig6a = std::string(VARM_SOURCE_DIR) + "/scenarios/fig6a.yaml";

std::string fig6a_text() {
  std::ifstream in(kFig6a);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// fig6a.yaml with its obstacles replaced by `obstacles` (a YAML list).
std::string fig6a_with_obstacles(const std::string& obstacles) {
  const std::string t = fig6a_text();
  const size_t from = t.find("obstacles:"), to = t.find("planner:");
  return t.substr(0, from) + "obstacles: " + obstacles + "\n" + t.substr(to);
}

std::string with_text(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The message of reading `text` as a scenario (its obstacles too), or "".
std::string scenario_error(const std::string& text) {
  try {
    read_scenario(parse_document(text, "scene.yaml"), "scene.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

Scenario scenario_from(const std::string& text) { return read_scenario(parse_document(text, "scene.yaml"), "scene.yaml"); }

const std::string kArm3 = "arm: {planar: {links: {count: 3, length: 0.4}}}\n";

// Issue 18.1's two reproductions: both were planned and reported reached.
TEST(Scenario, TheLongWallAndTheHugeCircleOfIssue18AreRefusedWithExitTwo) {
  const std::string wall = fig6a_with_obstacles("[{segment: [[0.9, -1e15], [0.9, 1e15]]}]");
  const std::string circle = fig6a_with_obstacles("[{circle: {center: [0.9, 1e155], radius: 1e155}}]");
  for (const std::string& text : {wall, circle}) {
    const test::CliRun r = test::run_varm({"plan", test::temp_file(text)});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find("1e6 m"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("obstacles[1]"), std::string::npos) << r.err;
  }
  // Within the range the same wall is a collision of the start (link 3 crosses x = 0.9).
  const test::CliRun r = test::run_varm({"plan", test::temp_file(fig6a_with_obstacles(
                                                     "[{segment: [[0.9, -1e6], [0.9, 1e6]]}]"))});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("free of collisions"), std::string::npos) << r.err;
}

TEST(Scenario, CoordinatesAndLengthsBeyondTheRangeNameTheField) {
  const std::string base = kArm3 + "start: [0.3, 0.3, 0.3]\ngoal: [0.3, 0.9]\n";
  struct Case {
    std::string from, to, field;
  } cases[] = {
      {"goal: [0.3, 0.9]", "goal: [0.3, 2e6]", "goal[2]"},
      {"links: {count: 3, length: 0.4}", "links: {count: 3, length: 2e6}", "arm.planar.links[1].length"},
      {"links: {count: 3, length: 0.4}", "links: {count: 3, length: 4e5}", "arm.planar.links[3].length"},  // reach
      {"links: {count: 3, length: 0.4}", "links: {count: 3, length: 0.4}, base: [-3e6, 0]", "arm.planar.base"},
  };
  for (const Case& c : cases) {
    const std::string e = scenario_error(with_text(base, c.from, c.to));
    EXPECT_NE(e.find(c.field), std::string::npos) << c.to << ": " << e;
    EXPECT_NE(e.find("1e6 m"), std::string::npos) << c.to << ": " << e;
  }
  EXPECT_EQ(scenario_error(with_text(base, "length: 0.4}", "length: 3e5}, base: [-1e6, 1e6]")), "");
  const std::string offset =
      scenario_error(base + "points: [{link: 1, offset: [0.1, 5e6]}]\n");
  EXPECT_NE(offset.find("points[1].offset"), std::string::npos) << offset;
}

TEST(Scenario, AnglesInDegreesAreReadAsRadians) {
  const Scenario rad = scenario_from(kArm3 + "start: [0.5, -0.25, 1.0]\ngoal: [0.3, 0.9]\n");
  const Scenario deg = scenario_from(kArm3 + "angles: deg\nstart: [0.5, -0.25, 1.0]\ngoal: [0.3, 0.9]\n");
  EXPECT_DOUBLE_EQ(rad.angle_scale, 1.0);
  EXPECT_DOUBLE_EQ(deg.angle_scale, M_PI / 180);
  for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(deg.start[k], rad.start[k] * M_PI / 180);
  // Limits too, and a start outside them is echoed as written.
  const std::string limited = "angles: deg\narm: {limits: [[-90, 90], [-90, 90], [-10, 10]], planar: {links: {count: 3, "
                              "length: 0.4}}}\ngoal: [0.3, 0.9]\n";
  const Scenario ok = scenario_from(limited + "start: [45, 0, 5]\n");
  EXPECT_DOUBLE_EQ(ok.arms.chain().link(0).limits->upper, M_PI / 2);
  const std::string e = scenario_error(limited + "start: [45, 0, 20]\n");
  EXPECT_NE(e.find("start[3]"), std::string::npos) << e;
  EXPECT_NE(e.find("[-10, 10]"), std::string::npos) << e;
  EXPECT_NE(e.find("found 20"), std::string::npos) << e;
  const std::string bad = scenario_error(kArm3 + "angles: degs\nstart: [0, 0, 0]\ngoal: [0.3, 0.9]\n");
  EXPECT_NE(bad.find("angles"), std::string::npos) << bad;
  EXPECT_NE(bad.find("did you mean \"deg\""), std::string::npos) << bad;
}

TEST(Scenario, AnglesInDegreesInASolveRequest) {
  const std::string req =
      "arm: {planar: {links: {count: 2, length: 0.5}}}\ntask: [x, y, phi]\nq: [90, 0]\ndx: [0, 0, 180]\nu: [1, 2]\n";
  const SolveRequest rad = read_solve_request(parse_document(req, "req.yaml"));
  const SolveRequest deg = read_solve_request(parse_document("angles: deg\n" + req, "req.yaml"));
  EXPECT_DOUBLE_EQ(deg.q[0], M_PI / 2);
  EXPECT_DOUBLE_EQ(deg.dx[2], M_PI);
  EXPECT_DOUBLE_EQ(deg.dx[0], rad.dx[0]);  // a length stays a length
  EXPECT_DOUBLE_EQ(deg.u[1], 2 * M_PI / 180);
}

TEST(Scenario, AStartOfMoreThanOneTurnIsAcceptedWithAWarning) {
  const Scenario thirty = scenario_from(kArm3 + "start: [30, 0, 0]\ngoal: [0.3, 0.9]\n");
  ASSERT_EQ(thirty.warnings.size(), 1u);
  EXPECT_NE(thirty.warnings[0].find("start[1] (line 2)"), std::string::npos) << thirty.warnings[0];
  EXPECT_NE(thirty.warnings[0].find("30 rad"), std::string::npos) << thirty.warnings[0];
  EXPECT_NE(thirty.warnings[0].find("angles: deg"), std::string::npos) << thirty.warnings[0];
  EXPECT_TRUE(scenario_from(kArm3 + "start: [6.28, -6.28, 0]\ngoal: [0.3, 0.9]\n").warnings.empty());
  EXPECT_TRUE(scenario_from(kArm3 + "angles: deg\nstart: [30, 0, 0]\ngoal: [0.3, 0.9]\n").warnings.empty());
  const Scenario turns = scenario_from(kArm3 + "angles: deg\nstart: [720, 0, 0]\ngoal: [0.3, 0.9]\n");
  ASSERT_EQ(turns.warnings.size(), 1u);
  EXPECT_NE(turns.warnings[0].find("720 deg"), std::string::npos) << turns.warnings[0];
  const Scenario limits =
      scenario_from("arm: {limits: [[-90, 90], [-1, 1], [-1, 1]], planar: {links: {count: 3, length: 0.4}}}\n"
           "start: [0, 0, 0]\ngoal: [0.3, 0.9]\n");
  ASSERT_EQ(limits.warnings.size(), 1u);
  EXPECT_NE(limits.warnings[0].find("arm.limits[1]"), std::string::npos) << limits.warnings[0];

  // The commands print it on stderr and run as before.
  std::string fig = with_text(fig6a_text(), "start: [0.3, 0.3, 0.3, 0.3, 0.3]", "start: [0.3, 0.3, 0.3, 0.3, 12.866]");
  const test::CliRun r = test::run_varm({"plan", test::temp_file(fig), "--planner", "local"});
  EXPECT_NE(r.err.find("varm: warning: start[5]"), std::string::npos) << r.err;
  EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
}

TEST(Scenario, MisspeltKeysAndValuesGetDidYouMean) {
  const std::string base = kArm3 + "start: [0.3, 0.3, 0.3]\ngoal: [0.3, 0.9]\n";
  struct Case {
    std::string text, field, suggestion;
  } cases[] = {
      {base + "obstacle: []\n", "obstacle", "did you mean \"obstacles\""},
      {base + "obstacles: [{circle: {center: [1, 1], radiu: 0.1}}]\n", "obstacles[1].circle.radiu",
       "did you mean \"radius\""},
      {base + "obstacles: [{cirle: {center: [1, 1], radius: 0.1}}]\n", "obstacles[1].cirle", "did you mean \"circle\""},
      {base + "task: [x, yy]\n", "task[2]", "did you mean \"y\""},
      {base + "task: [x, y, phy]\n", "task[3]", "did you mean \"phi\""},
      {base + "points: [{jont: 2}]\n", "points[1]", "did you mean \"joint\""},
      {base + "points: [{link: 2, att: 0.5}]\n", "points[1].att", "did you mean \"at\""},
      {with_text(base, "planar: {links", "planr: {links"), "arm.planr", "did you mean \"planar\""},
      {with_text(base, "count: 3", "cont: 3"), "arm.planar.links.cont", "did you mean \"count\""},
      {base + "planner: {serch_radius: 0.1}\n", "planner.serch_radius", "did you mean \"search_radius\""},
      {base + "simulation: {durations: 1}\n", "simulation.durations", "did you mean \"duration\""},
      {with_text(base, "length: 0.4}", "length: 0.4, mass: 0.5, com: 0.2, inertia: 0.0067}") +
           "simulation: {virtual_points: {rule: hld}}\n",
       "simulation.virtual_points.rule",
       "did you mean \"hold\""},
  };
  for (const Case& c : cases) {
    std::string e = scenario_error(c.text);
    if (e.empty() && c.field.rfind("planner", 0) == 0) {
      // The planner and simulation sections are read by their commands.
      const test::CliRun r = test::run_varm({"plan", test::temp_file(c.text)});
      e = r.err;
    } else if (e.empty()) {
      const test::CliRun r = test::run_varm({"simulate", test::temp_file(c.text)});
      e = r.err;
    }
    EXPECT_NE(e.find(c.field), std::string::npos) << c.field << ": " << e;
    EXPECT_NE(e.find(c.suggestion), std::string::npos) << c.field << ": " << e;
  }
}

// A point given as an empty mapping names the point and what it lacks (a
// fuzz_scenario input: the first key of {} was read past the end).
TEST(Scenario, AnEmptyPointIsAnInputErrorNamingIt) {
  const std::string e = scenario_error(kArm3 + "points: [{joint: 2}, {}]\nstart: [0.3, 0.3, 0.3]\ngoal: [0.3, 0.9]\n");
  EXPECT_EQ(e.rfind("points[2]", 0), 0u) << e;
  EXPECT_NE(e.find("expected a key 'joint' or 'link'"), std::string::npos) << e;
}

TEST(Scenario, MisspeltSolverValueGetsDidYouMean) {
  const std::string req = "arm: {planar: {links: {count: 2, length: 0.5}}}\nq: [0, 0]\ndx: [0, 0]\n"
                          "solver: {decomposition: svdd}\n";
  try {
    read_solve_request(parse_document(req, "req.yaml"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("solver.decomposition"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean \"svd\""), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace varm::io

// URDF arms (issue 13): `arm.urdf` relative to the scenario's folder, the 3D
// goal, `link_radius` and `ignore_self_pairs` kept for the geometry code.
namespace varm::io {
namespace {

TEST(Scenario, UrdfArmRelativeToTheFileWith3dGoal) {
  const std::string dir = test::temp_dir();
  ::mkdir((dir + "/robots").c_str(), 0700);
  std::ofstream(dir + "/robots/ur5.urdf") << test::read_text(std::string(VARM_SOURCE_DIR) + "/robots/ur5.urdf");
  const std::string text =
      "arm:\n  urdf: robots/ur5.urdf\n  link_radius: [0.06, 0.05, 0.05, 0.04, 0.04, 0.03]\n"
      "  ignore_self_pairs: [[3, 1], [0, 2]]\n"
      "start: [0, -1, 1, 0, 0.5, 0]\ngoal: [0.3, 0.2, 0.4]\n";
  std::ofstream(dir + "/scene.yaml") << text;
  const Scenario s = load_scenario(dir + "/scene.yaml");
  EXPECT_TRUE(s.spatial());
  EXPECT_EQ(s.arms.dof(), 6);
  EXPECT_EQ(s.arms.task_dim(), 3);  // the default task of a spatial arm: [x, y, z]
  EXPECT_EQ(s.goal_point, Eigen::Vector3d(0.3, 0.2, 0.4));
  EXPECT_EQ(s.goal, Eigen::Vector2d(0.3, 0.2));
  ASSERT_TRUE(s.arm_info.urdf);
  EXPECT_EQ(s.arm_info.urdf->tip_link, "tool0");
  EXPECT_EQ(s.arm_info.link_radius, (std::vector<double>{0.06, 0.05, 0.05, 0.04, 0.04, 0.03}));
  EXPECT_EQ(s.arm_info.ignore_self_pairs, (std::vector<std::array<int, 2>>{{1, 3}, {0, 2}}));
  // The same text from another folder does not find the file, and says which field.
  const std::string elsewhere = test::temp_file(text);
  const std::string msg = test::input_error_of([&] { load_scenario(elsewhere); });
  EXPECT_EQ(msg.rfind("arm.urdf (line 2): expected a readable URDF file", 0), 0u) << msg;
  // A planar arm keeps its 2D goal and no URDF data.
  const Scenario planar = load_scenario(kFig6a);
  EXPECT_FALSE(planar.spatial());
  EXPECT_FALSE(planar.arm_info.urdf);
  EXPECT_EQ(planar.goal_point.z(), 0.0);
}

// Issue 28: every section is read when the scenario is loaded. A bad
// `planner:`, `simulation:` or `obstacles:` block fails read_scenario itself
// (before, `planner:` failed only when planning, `simulation:` only when
// simulating), with the message the command gave.
TEST(Scenario, EverySectionIsReadAtLoad) {
  const std::string fig6a = fig6a_text();
  EXPECT_EQ(scenario_error(with_text(fig6a, "search_radius: 0.12", "search_radius: -0.12")),
            "planner.search_radius (line 27): expected a positive number, found -0.12");
  EXPECT_EQ(scenario_error(with_text(fig6a, "search_radius: 0.12", "search_radiuss: 0.12"))
                .rfind("planner.search_radiuss (line 27): expected one of the keys search_radius, ", 0),
            0u);
  EXPECT_EQ(scenario_error(fig6a + "simulation: {duration: -1}\n"),
            "simulation.duration (line 28): expected a positive number, found -1");
  EXPECT_EQ(scenario_error(fig6a + "simulation: {rules: [{rule: hold}]}\n"),
            "simulation.rules (line 28): expected 9 rules (one per virtual point, in the order of 'points'), found "
            "a list of 1");
  EXPECT_EQ(scenario_error(fig6a + "simulation: {avoid_obstacles: maybe}\n"),
            "simulation.avoid_obstacles (line 28): expected true or false, found 'maybe'");
  EXPECT_EQ(scenario_error(fig6a_with_obstacles("[{circle: {center: [0.6, 1.05], radius: -1}}]")),
            "obstacles[1].circle.radius (line 23): expected a positive number, found -1");
  // A spatial arm's 3D obstacles.
  const std::string panda = std::string(VARM_SOURCE_DIR) + "/scenarios/panda_reach.yaml";
  const std::string text = with_text(test::read_text(panda), "size: [0.2, 0.2, 0.2]", "size: [0.2, -0.2, 0.2]");
  try {
    read_scenario(parse_document(text, panda), panda);
    ADD_FAILURE() << "a box of negative size was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles[2].box.size"), std::string::npos) << e.what();
  }
}

// The commands that do not use a section still refuse a bad one (each used
// to read only its own): `varm plan` a bad `simulation:`, `varm simulate` a
// bad `planner:` of a scene without obstacles. Exit 2, nothing written.
TEST(Scenario, EveryCommandRefusesABadSection) {
  const std::string fig4a = test::read_text(std::string(VARM_SOURCE_DIR) + "/scenarios/fig4a.yaml");
  const std::string bad_simulation = with_text(fig4a, "duration: 20", "duration: -20");
  const std::string json = test::temp_dir() + "/plan.json";
  const test::CliRun plan = test::run_varm({"plan", test::temp_file(bad_simulation), "--planner", "local", "--json", json});
  EXPECT_EQ(plan.exit_code, 2) << plan.err;
  EXPECT_NE(plan.err.find("simulation.duration (line 30): expected a positive number, found -20"), std::string::npos)
      << plan.err;
  EXPECT_FALSE(std::ifstream(json).good());
  const test::CliRun sim = test::run_varm({"simulate", test::temp_file(fig4a + "planner: {k_o: 0}\n")});
  EXPECT_EQ(sim.exit_code, 2) << sim.err;
  EXPECT_NE(sim.err.find("planner.k_o (line 41): expected a positive number, found 0"), std::string::npos) << sim.err;
}

// What the sections hold: `planner:` over both default sets and where each
// key stood, the simulation's keys, the obstacles.
TEST(Scenario, TheSectionsAreTyped) {
  const Scenario s = scenario_from(fig6a_text() + "simulation: {duration: 3, avoid_obstacles: false}\n");
  EXPECT_EQ(s.planner.local.search_radius, 0.12);
  EXPECT_EQ(s.planner.hybrid.search_radius, 0.12);
  EXPECT_EQ(s.planner.local.stall_steps, PlannerOptions{}.stall_steps);
  EXPECT_EQ(s.planner.hybrid.stall_steps, hybrid_local_defaults().stall_steps);
  ASSERT_TRUE(s.planner.sets("search_radius"));
  EXPECT_EQ(s.planner.keys.at("search_radius").name, "planner.search_radius (line 27)");
  EXPECT_FALSE(s.planner.sets("k_o"));
  EXPECT_EQ(s.obstacles.size(), 2);
  EXPECT_TRUE(s.shapes.empty());
  EXPECT_TRUE(s.simulation.present);
  EXPECT_EQ(s.simulation.options.duration, 3.0);
  EXPECT_EQ(s.simulation.avoid_obstacles, std::optional<bool>(false));
  EXPECT_EQ(s.simulation.rules.size(), 10u);
  EXPECT_EQ(s.start_field.name, "start (line 21)");
  EXPECT_EQ(s.goal_field.name, "goal (line 22)");
}

}  // namespace
}  // namespace varm::io
