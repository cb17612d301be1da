// tests/support/random.hpp: a test's random inputs depend on its own seed
// alone, not on what was drawn before it in the process; and no test, support
// file, library source or benchmark draws from a process-wide generator
// (Eigen's Random, std::rand), whose state depends on the order tests run in.

#include "support/random.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/sample_arms.hpp"

namespace varm::test {
namespace {

// What test_a draws from its own seed.
struct Draws {
  Eigen::VectorXd v;
  Eigen::MatrixXd m;
  Eigen::VectorXd q;
  bool operator==(const Draws& o) const { return v == o.v && m == o.m && q == o.q; }
};

Draws test_a() {
  std::mt19937 rng(42);
  return {random_vector(rng, 7, -0.5, 2.0), random_matrix(rng, 3, 4), random_q(rng, 5)};
}

TEST(Random, TheSameSeedGivesTheSameDrawsWhateverWasDrawnBefore) {
  const Draws first = test_a();
  // Other tests drawing in between: their own generators and the process-wide ones.
  std::mt19937 other(7);
  for (int i = 0; i < 100; ++i) other();
  std::srand(12345u);
  for (int i = 0; i < 100; ++i) (void)std::rand();
  const Eigen::MatrixXd global = Eigen::MatrixXd::Random(4, 4);  // what the helpers replace
  (void)global;
  (void)random_chain(other, 6, false);
  EXPECT_TRUE(test_a() == first);
}

TEST(Random, RandomChainDependsOnItsGeneratorAlone) {
  std::mt19937 a(5), b(5);
  const Chain first = random_chain(a, 6, false);
  std::srand(999u);
  (void)Eigen::Matrix3d::Random();
  const Chain second = random_chain(b, 6, false);
  for (int k = 0; k < first.dof(); ++k) {
    EXPECT_TRUE(first.link(k).inertia == second.link(k).inertia) << "link " << k + 1;
    EXPECT_TRUE(first.link(k).axis == second.link(k).axis) << "link " << k + 1;
    EXPECT_TRUE(first.link(k).origin.matrix() == second.link(k).origin.matrix()) << "link " << k + 1;
  }
}

TEST(Random, EntriesLieInTheirRange) {
  std::mt19937 rng(3);
  const Eigen::VectorXd v = random_vector(rng, 1000, -0.25, 0.75);
  EXPECT_GE(v.minCoeff(), -0.25);
  EXPECT_LT(v.maxCoeff(), 0.75);
  const Eigen::MatrixXd m = random_matrix(rng, 20, 30, 2.0, 3.0);
  EXPECT_GE(m.minCoeff(), 2.0);
  EXPECT_LT(m.maxCoeff(), 3.0);
  // Not a constant: the draws spread over the range.
  EXPECT_GT(v.maxCoeff() - v.minCoeff(), 0.9);
}

// The calls that draw from std::rand's state (this file makes them on purpose).
const std::vector<std::string> kGlobalDraws = {"::Random(", "setRandom(", "std::rand(", "srand(", " rand()", "(rand()"};

TEST(Random, NoSourceDrawsFromAProcessWideGenerator) {
  namespace fs = std::filesystem;
  const fs::path root = VARM_SOURCE_DIR;
  std::vector<std::string> found;
  int files = 0;
  for (const char* dir : {"tests", "src", "bench", "fuzz", "python/src", "include"}) {
    if (!fs::is_directory(root / dir)) continue;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root / dir)) {
      const std::string ext = e.path().extension().string();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp" && ext != ".h")) continue;
      if (e.path().filename() == "test_random.cpp") continue;
      ++files;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n)
        for (const std::string& call : kGlobalDraws)
          if (line.find(call) != std::string::npos)
            found.push_back(fs::relative(e.path(), root).string() + ":" + std::to_string(n) + ": " + line);
    }
  }
  EXPECT_GT(files, 100);
  std::ostringstream list;
  for (const std::string& f : found) list << f << "\n";
  EXPECT_TRUE(found.empty()) << "draws from std::rand's process-wide state (use tests/support/random.hpp):\n"
                             << list.str();
}

}  // namespace
}  // namespace varm::test
