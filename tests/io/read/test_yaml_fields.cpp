// Reading documents (src/io/read/yaml_fields.cpp): the limits on size, nesting and
// counts of varm/input_limits.hpp are checked before the document is built
// (issue 18.5, 18.9), and misspelt keys get "did you mean" (issue 12.6).

#include "varm/io/read/yaml_fields.hpp"

#include <chrono>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "support/run_cli.hpp"
#include "varm/input_limits.hpp"
#include "varm/io/read/obstacles_io.hpp"
#include "varm/io/read/scenario.hpp"

namespace varm::io {
namespace {

std::string parse_error(const std::string& text) {
  try {
    parse_document(text, "doc.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string nested_json(int depth) {
  std::string s = "{\"arm\": ";
  for (int i = 0; i < depth; ++i) s += "[";
  for (int i = 0; i < depth; ++i) s += "]";
  return s + "}";
}

TEST(YamlFields, DeepNestingSaysNestedTooDeeply) {
  for (int depth : {kMaxNesting + 1, 500, 600, 100000}) {
    SCOPED_TRACE(depth);
    const std::string e = parse_error(nested_json(depth));
    EXPECT_NE(e.find("nested too deeply"), std::string::npos) << e;
    EXPECT_NE(e.find("at most " + std::to_string(kMaxNesting) + " levels"), std::string::npos) << e;
    EXPECT_EQ(e.find("bad file"), std::string::npos) << e;
  }
  // Unclosed brackets and block indentation, which the parser also descends.
  EXPECT_NE(parse_error("arm: " + std::string(100000, '[')).find("nested too deeply"), std::string::npos);
  std::string block;
  for (int i = 0; i < 300; ++i) block += std::string(static_cast<size_t>(i), ' ') + "k" + std::to_string(i) + ":\n";
  EXPECT_NE(parse_error(block).find("nested too deeply"), std::string::npos);
  std::string dashes;
  for (int i = 0; i < 300; ++i) dashes += "- ";
  EXPECT_NE(parse_error(dashes + "1\n").find("nested too deeply"), std::string::npos);
  // What a scenario needs is far below the limit.
  EXPECT_EQ(parse_error(nested_json(kMaxNesting - 2)), "");
  // Brackets inside quotes and comments are text.
  const std::string many(200, '[');
  EXPECT_EQ(parse_error("name: \"" + many + "\"\nother: '" + many + "''s'\n# " + many + "\n"), "");
}

// 10 MB of brackets took 69 s and 1.4 GB in yaml-cpp's scanner before its
// parser's first event: the text is checked first.
TEST(YamlFields, MillionsOfBracketsAreRefusedBeforeTheParserScansThem) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = parse_error(nested_json(5000000));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.find("doc.yaml (line 1, column " + std::to_string(8 + kMaxNesting) + ")"), std::string::npos) << e;
  EXPECT_NE(e.find("nested too deeply"), std::string::npos) << e;
  EXPECT_LT(seconds, 20.0);  // generous: a scan of 10 MB, even under ASan on a loaded machine
}

TEST(YamlFields, InputsLargerThanTheLimitAreRefusedBeforeParsing) {
  const std::string big = "a: \"" + std::string(kMaxInputBytes, 'x') + "\"\n";
  const std::string e = parse_error(big);
  EXPECT_NE(e.find("at most 16 MiB"), std::string::npos) << e;
  const std::string path = test::temp_file(big);
  try {
    load_document(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find(path), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("16 MiB"), std::string::npos) << err.what();
  }
  // Standard input is read no further than the limit.
  const test::CliRun r = test::run_varm({"plan", "-"}, big);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("stdin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("16 MiB"), std::string::npos) << r.err;
}

TEST(YamlFields, TooManyNodesAreRefusedWhileParsing) {
  std::string flat = "a: [";
  flat.reserve(2 * kMaxNodes + 16);
  for (size_t i = 0; i < kMaxNodes; ++i) flat += "0,";
  flat += "0]\n";
  const std::string e = parse_error(flat);
  EXPECT_NE(e.find("at most " + std::to_string(kMaxNodes)), std::string::npos) << e;
}

std::string yaml_circles(size_t n) {
  std::string s = "obstacles:\n";
  for (size_t i = 0; i < n; ++i) s += "  - {circle: {center: [" + std::to_string(i % 1000) + ", 5], radius: 0.1}}\n";
  return s;
}

// 821,000 circles took 69 s and 3.6 GB to parse; now the 10,001st stops the parse.
TEST(YamlFields, TooManyObstaclesAreRefusedAtTheFirstOneTooMany) {
  const std::string e = parse_error(yaml_circles(300000));
  EXPECT_NE(e.find("obstacles"), std::string::npos) << e;
  EXPECT_NE(e.find("at most " + std::to_string(kMaxObstacles) + " obstacles"), std::string::npos) << e;
  EXPECT_NE(e.find("line " + std::to_string(kMaxObstacles + 2)), std::string::npos) << e;
  // The limit itself is accepted and read.
  const Field root = parse_document(yaml_circles(kMaxObstacles), "doc.yaml");
  EXPECT_EQ(read_obstacles(root.optional("obstacles")).size(), static_cast<int>(kMaxObstacles));
}

std::string yaml_polygon(size_t n) {
  // A convex polygon with n vertices on a circle of radius 10 m.
  std::string s = "[";
  for (size_t i = 0; i < n; ++i) {
    const double t = 2 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    s += (i ? ", [" : "[") + std::to_string(10 * std::cos(t)) + ", " + std::to_string(10 * std::sin(t)) + "]";
  }
  return s + "]";
}

TEST(YamlFields, PolygonVerticesAreLimitedPerObstacleAndInAll) {
  const std::string e = parse_error("obstacles:\n  - {polygon: " + yaml_polygon(kMaxObstacleVertices + 1) + "}\n");
  EXPECT_NE(e.find("at most " + std::to_string(kMaxObstacleVertices) + " vertices"), std::string::npos) << e;
  EXPECT_EQ(parse_error("obstacles:\n  - {polyline: " + yaml_polygon(kMaxObstacleVertices) + "}\n"), "");
  // Aliases repeat a polygon without repeating its text: counted again when read.
  // 50 vertices, not kMaxObstacleVertices: the core's simple-polygon check is
  // quadratic per polygon (101 of 1000 vertices took 26 s under ASan).
  const size_t kAliased = 50;
  static_assert(kMaxTotalVertices / kAliased < kMaxObstacles, "the aliases stay within kMaxObstacles");
  std::string aliased = "obstacles:\n  - {polygon: &p " + yaml_polygon(kAliased) + "}\n";
  for (size_t i = 1; i <= kMaxTotalVertices / kAliased; ++i) aliased += "  - {polygon: *p}\n";
  const Field root = parse_document(aliased, "doc.yaml");
  try {
    read_obstacles(root.optional("obstacles"));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("vertices in all obstacles"), std::string::npos) << err.what();
  }
}

TEST(YamlFields, UnknownKeysSuggestTheNearestAllowedOne) {
  const Field root = parse_document("radiu: 1\n", "doc.yaml");
  try {
    root.allow_only({"center", "radius"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key 'radiu'; did you mean \"radius\"?"), std::string::npos)
        << e.what();
  }
  const Field far = parse_document("colour: red\n", "doc.yaml");
  try {
    far.allow_only({"center", "radius"});
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_document("k: svd\n", "d").optional("k").as_choice({"qr", "svd"}, "qr or svd"), "svd");
}

// A missing key or index gives a field that can still be asked (a YAML
// lookup's own result throws InvalidNode on IsMap(), IsSequence(), size()):
// readers of optional nested sections (MoveIt messages) chain optional().
TEST(YamlFields, MissingKeysAndIndicesGiveUndefinedFieldsThatCanBeAsked) {
  const Field root = parse_document("a: {b: [1]}\n", "d");
  const Field missing = root.optional("x").optional("y").at(2).optional("z");
  EXPECT_FALSE(missing.node.IsDefined());
  EXPECT_FALSE(missing.is_map());
  EXPECT_FALSE(missing.is_sequence());
  EXPECT_FALSE(missing.has("k"));
  EXPECT_EQ(missing.path, "x.y[3].z");
  EXPECT_FALSE(root.optional("a").optional("b").at(5).is_scalar());
  EXPECT_EQ(root.optional("a").optional("b").at(0).as_int(), 1);
}

}  // namespace
}  // namespace varm::io
