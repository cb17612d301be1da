// `solver:` of a solve request or planner section: defaults, every key, errors
// naming the key.

#include "varm/io/read/solver_io.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "support/io_section.hpp"

namespace varm {
namespace {

SolverOptions read_solver(const std::string& text) {
  return test::read_section(text, "solver", io::read_solver_options);
}
std::string solver_error_of(const std::string& text) {
  return test::input_error_of([&] { read_solver(text); });
}

TEST(SolverIo, AbsentKeysKeepTheDefaults) {
  const SolverOptions d;
  const SolverOptions o = read_solver("solver: {}\n");
  EXPECT_EQ(o.decomposition, d.decomposition);
  EXPECT_EQ(o.rank_tolerance, d.rank_tolerance);
  EXPECT_EQ(o.absolute_tolerance, d.absolute_tolerance);
  EXPECT_TRUE(std::isinf(o.max_step_norm));
}

TEST(SolverIo, ReadsEveryKey) {
  const SolverOptions o = read_solver(
      "solver: {decomposition: svd, rank_tolerance: 1e-6, absolute_tolerance: 0, max_step_norm: "
      "0.3}\n");
  EXPECT_EQ(o.decomposition, RankDecomposition::Svd);
  EXPECT_EQ(o.rank_tolerance, 1e-6);
  EXPECT_EQ(o.absolute_tolerance, 0.0);
  EXPECT_EQ(o.max_step_norm, 0.3);
  EXPECT_EQ(read_solver("solver: {decomposition: lu}\n").decomposition,
            RankDecomposition::FullPivotingLU);
  EXPECT_EQ(read_solver("solver: {decomposition: qr}\n").decomposition,
            RankDecomposition::ColumnPivotingQR);
}

TEST(SolverIo, ErrorsNameTheKeyAndWhatWasFound) {
  struct Case {
    const char* text;
    const char* key;
    const char* found;
  };
  const Case cases[] = {
      {"solver: {decomposition: cholesky}\n", "solver.decomposition", "'cholesky'"},
      {"solver: {rank_tolerance: 1}\n", "solver.rank_tolerance", "1"},
      {"solver: {rank_tolerance: -1e-9}\n", "solver.rank_tolerance", "-1e-09"},
      {"solver: {absolute_tolerance: -1}\n", "solver.absolute_tolerance", "-1"},
      {"solver: {absolute_tolerance: .nan}\n", "solver.absolute_tolerance", ""},
      {"solver: {max_step_norm: 0}\n", "solver.max_step_norm", "0"},
      {"solver: {max_step_norm: [1]}\n", "solver.max_step_norm", ""},
      {"solver: {max_step: 1}\n", "max_step", ""},
  };
  for (const Case& c : cases) {
    const std::string e = solver_error_of(c.text);
    EXPECT_NE(e.find(c.key), std::string::npos) << c.text << " -> " << e;
    EXPECT_NE(e.find(c.found), std::string::npos) << c.text << " -> " << e;
  }
}

}  // namespace
}  // namespace varm
