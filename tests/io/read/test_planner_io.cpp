// `planner:` of a scenario: defaults, every key, and errors naming the key.

#include "varm/io/read/planner_io.hpp"

#include <gtest/gtest.h>

#include "varm/error.hpp"
#include "varm/fields.hpp"

#include "support/io_section.hpp"
#include "varm/planning/hybrid_planner.hpp"
#include "varm/planning/planar.hpp"

namespace varm {
namespace {

PlannerOptions read_planner(const std::string& text) {
  return test::read_section(text, "planner", [](const io::Field& f) { return io::read_planner_options(f); });
}
std::string planner_error_of(const std::string& text) {
  return test::input_error_of([&] { read_planner(text); });
}

TEST(PlannerIo, DefaultsAreThePapersConstants) {
  const PlannerOptions o = io::read_planner_options(io::Field{});
  EXPECT_EQ(o.k_o, 500.0);
  EXPECT_EQ(o.k_g, 300.0);
  EXPECT_EQ(o.k_i, 100.0);
  EXPECT_EQ(o.search_radius, 0.12);
  const PlannerOptions empty = read_planner("planner: {}\n");
  EXPECT_EQ(empty.max_steps, o.max_steps);
  EXPECT_EQ(o.stall_steps, 0);  // the paper's planner: no stall rule, the fixed step
  EXPECT_EQ(o.step_growth, 1.0);
  EXPECT_EQ(o.posture_gain, 0.0);  // and no posture level
}

TEST(PlannerIo, ReadsOverGivenDefaultsWhichTheBlockCanTurnOff) {
  const PlannerOptions hybrid = hybrid_local_defaults();
  ASSERT_GT(hybrid.stall_steps, 0);
  ASSERT_GT(hybrid.step_growth, 1.0);
  const PlannerOptions none = io::read_planner_options(io::Field{}, hybrid);
  EXPECT_EQ(none.stall_steps, hybrid.stall_steps);
  EXPECT_EQ(none.step_growth, hybrid.step_growth);
  const PlannerOptions off = test::read_section("planner: {stall_steps: 0, k_o: 400}\n", "planner",
                                                [&](const io::Field& f) { return io::read_planner_options(f, hybrid); });
  EXPECT_EQ(off.stall_steps, 0);
  EXPECT_EQ(off.step_growth, hybrid.step_growth);
  EXPECT_EQ(off.k_o, 400);
}

TEST(PlannerIo, ReadsEveryKey) {
  const PlannerOptions o = read_planner(R"(
planner:
  search_radius: 0.1
  k_o: 400
  k_g: 200
  k_i: 50
  weight_unit: 1
  step: 0.02
  max_point_step: 0.05
  goal_tolerance: 0.001
  margin: 0
  max_steps: 77
  max_reweights: 2
  max_halvings: 1
  deadlock_steps: 9
  deadlock_progress: 0.01
  self_collision: false
  link_radius: 0.02
  check_resolution: 0.001
  stall_steps: 12
  stall_approach: 0.02
  stall_motion: 0.1
  step_growth: 3
  posture_gain: 0.25
  posture_step: 0.02
  solver: {decomposition: svd, rank_tolerance: 1e-8}
)");
  EXPECT_EQ(o.posture_step, 0.02);
  EXPECT_EQ(o.stall_steps, 12);
  EXPECT_EQ(o.stall_approach, 0.02);
  EXPECT_EQ(o.stall_motion, 0.1);
  EXPECT_EQ(o.step_growth, 3);
  EXPECT_EQ(o.posture_gain, 0.25);
  EXPECT_EQ(o.search_radius, 0.1);
  EXPECT_EQ(o.k_o, 400);
  EXPECT_EQ(o.k_g, 200);
  EXPECT_EQ(o.k_i, 50);
  EXPECT_EQ(o.weight_unit, 1);
  EXPECT_EQ(o.step, 0.02);
  EXPECT_EQ(o.max_point_step, 0.05);
  EXPECT_EQ(o.goal_tolerance, 0.001);
  EXPECT_EQ(o.margin, 0);
  EXPECT_EQ(o.max_steps, 77);
  EXPECT_EQ(o.max_reweights, 2);
  EXPECT_EQ(o.max_halvings, 1);
  EXPECT_EQ(o.deadlock_steps, 9);
  EXPECT_EQ(o.deadlock_progress, 0.01);
  EXPECT_FALSE(o.self_collision);
  EXPECT_EQ(o.link_radius, 0.02);
  EXPECT_EQ(o.check_resolution, 0.001);
  EXPECT_EQ(o.solver.decomposition, RankDecomposition::Svd);
  EXPECT_EQ(o.solver.rank_tolerance, 1e-8);
}

TEST(PlannerIo, ErrorsNameTheKeyAndLine) {
  const std::string k = planner_error_of("planner:\n  k_o: 500\n  k_i: 1\n");
  EXPECT_NE(k.find("planner.k_i (line 3)"), std::string::npos) << k;
  EXPECT_NE(k.find("> 1"), std::string::npos) << k;
  const std::string neg = planner_error_of("planner:\n  k_o: -5\n");
  EXPECT_NE(neg.find("planner.k_o (line 2)"), std::string::npos) << neg;
  const std::string unknown = planner_error_of("planner:\n  k_s: 300\n");
  EXPECT_NE(unknown.find("planner.k_s (line 2)"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  const std::string steps = planner_error_of("planner:\n  max_steps: 0\n");
  EXPECT_NE(steps.find("planner.max_steps"), std::string::npos) << steps;
  const std::string frac = planner_error_of("planner:\n  max_steps: 2.5\n");
  EXPECT_NE(frac.find("an integer"), std::string::npos) << frac;
  const std::string dec = planner_error_of("planner:\n  solver: {decomposition: cholesky}\n");
  EXPECT_NE(dec.find("planner.solver.decomposition"), std::string::npos) << dec;
  const std::string b = planner_error_of("planner:\n  self_collision: maybe\n");
  EXPECT_NE(b.find("planner.self_collision"), std::string::npos) << b;
  for (const char* bad : {"stall_steps: -1", "stall_approach: 0", "stall_motion: 1.5", "step_growth: 0.5",
                          "step_growth: .inf", "posture_gain: -0.1", "posture_gain: 2", "posture_gain: .nan"}) {
    const std::string e = planner_error_of(std::string("planner:\n  ") + bad + "\n");
    const std::string key = std::string("planner.") + std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_NE(e.find(key + " (line 2)"), std::string::npos) << e;
  }
}

// The ranges are validate()'s alone: the file's errors are its messages with
// the key as written and its line, and validate() holds every bound the
// reader held (some were the reader's only).
TEST(PlannerIo, RangesAreValidatesWithTheKeyAndLineOfTheFile) {
  struct Case {
    const char* yaml;
    const char* message;
    void (*set)(PlannerOptions&);
  };
  const Case cases[] = {
      {"deadlock_steps: 2000000", "planner.deadlock_steps (line 2): expected an integer from 1 to 1000000, found 2000000",
       [](PlannerOptions& o) { o.deadlock_steps = 2000000; }},
      {"max_reweights: 101", "planner.max_reweights (line 2): expected an integer from 0 to 100, found 101",
       [](PlannerOptions& o) { o.max_reweights = 101; }},
      {"max_halvings: 31", "planner.max_halvings (line 2): expected an integer from 0 to 30, found 31",
       [](PlannerOptions& o) { o.max_halvings = 31; }},
      {"k_i: 0.5", "planner.k_i (line 2): expected a number > 1, found 0.5", [](PlannerOptions& o) { o.k_i = 0.5; }},
      {"posture_gain: 2", "planner.posture_gain (line 2): expected a number in [0, 1], found 2",
       [](PlannerOptions& o) { o.posture_gain = 2; }},
      {"step_growth: 0.5", "planner.step_growth (line 2): expected a finite number >= 1, found 0.5",
       [](PlannerOptions& o) { o.step_growth = 0.5; }},
      {"posture_step: 0", "planner.posture_step (line 2): expected a positive number, found 0",
       [](PlannerOptions& o) { o.posture_step = 0; }},
      {"solver: {rank_tolerance: 2}",
       "planner.solver.rank_tolerance (line 2): expected a relative tolerance 0 < t < 1, found 2",
       [](PlannerOptions& o) { o.solver.rank_tolerance = 2; }},
      {"solver: {max_step_norm: 0}", "planner.solver.max_step_norm (line 2): expected a positive number, found 0",
       [](PlannerOptions& o) { o.solver.max_step_norm = 0; }},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(planner_error_of(std::string("planner:\n  ") + c.yaml + "\n"), c.message);
    PlannerOptions o;
    c.set(o);
    const std::string key = std::string(c.message).substr(0, std::string(c.message).find(" (line"));
    try {
      validate(o);
      ADD_FAILURE() << "validate accepts " << c.yaml;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), key);
    }
  }
}

// The block accepts exactly the fields PlannerOptions lists (visit_fields).
TEST(PlannerIo, AcceptsTheFieldList) {
  const std::vector<std::string> keys = field_names<PlannerOptions>();
  EXPECT_EQ(keys.front(), "search_radius");
  EXPECT_EQ(keys.back(), "solver");
  const std::string unknown = planner_error_of("planner:\n  zzzzzz: 1\n");
  std::string list;
  for (const std::string& k : keys) list += (list.empty() ? "" : ", ") + k;
  EXPECT_NE(unknown.find("one of the keys " + list + ", found"), std::string::npos) << unknown;
  EXPECT_EQ(field_names<SolverOptions>(),
            (std::vector<std::string>{"decomposition", "rank_tolerance", "absolute_tolerance", "max_step_norm", "limits"}));
}

HybridSettings read_hybrid(const std::string& text) {
  return test::read_section(text, "hybrid", [](const io::Field& f) { return io::read_hybrid_settings(f); });
}

TEST(HybridIo, AnAbsentBlockIsTheDefaultsAndEveryKeyIsRead) {
  const HybridSettings d = io::read_hybrid_settings(io::Field{});
  const HybridSettings e = read_hybrid("hybrid: {}\n");
  EXPECT_EQ(d.shorten, HybridSettings{}.shorten);
  EXPECT_EQ(e.goal_count, HybridSettings{}.goal_count);
  const HybridSettings o = read_hybrid(R"(
hybrid:
  shorten: false
  shortening_attempts: 11
  spatial_shortening_attempts: 12
  goal_count: 2
  spatial_goal_count: 1
  spatial_goal_seeds: 13
  probe_steps: 0
  probe_iterations: 14
)");
  EXPECT_FALSE(o.shorten);
  EXPECT_EQ(o.shortening_attempts, 11);
  EXPECT_EQ(o.spatial_shortening_attempts, 12);
  EXPECT_EQ(o.goal_count, 2);
  EXPECT_EQ(o.spatial_goal_count, 1);
  EXPECT_EQ(o.spatial_goal_seeds, 13);
  EXPECT_EQ(o.probe_steps, 0);
  EXPECT_EQ(o.probe_iterations, 14);
}

TEST(HybridIo, ErrorsNameTheKeyAndLine) {
  const auto error_of = [](const std::string& text) { return test::input_error_of([&] { read_hybrid(text); }); };
  const std::string range = error_of("hybrid:\n  shorten: true\n  goal_count: 0\n");
  EXPECT_NE(range.find("hybrid.goal_count (line 3)"), std::string::npos) << range;
  const std::string unknown = error_of("hybrid:\n  goal_counts: 2\n");
  EXPECT_NE(unknown.find("hybrid.goal_counts (line 2)"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("did you mean"), std::string::npos) << unknown;
  const std::string kind = error_of("hybrid:\n  shorten: maybe\n");
  EXPECT_NE(kind.find("hybrid.shorten (line 2)"), std::string::npos) << kind;
  const std::string frac = error_of("hybrid:\n  probe_iterations: 2.5\n");
  EXPECT_NE(frac.find("an integer"), std::string::npos) << frac;
}

}  // namespace
}  // namespace varm
