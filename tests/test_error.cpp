#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "varm/error.hpp"

namespace varm {
namespace {

// format_number echoes a value exactly: it reads back to the same double, and
// an integer below 1e6 keeps its digits (20, not 2e+01).
TEST(Error, FormatNumberReadsBackExactlyAndKeepsSmallIntegersWhole) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> exponent(-300, 300), mantissa(-10, 10);
  for (int i = 0; i < 2000; ++i) {
    const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
    EXPECT_EQ(std::strtod(format_number(v).c_str(), nullptr), v) << format_number(v);
  }
  for (const double v : {1.0, 20.0, 360.0, 720.0, 123456.0, 999999.0, -30.0}) {
    const std::string s = format_number(v);
    EXPECT_EQ(s.find('e'), std::string::npos) << s;
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v);
  }
  EXPECT_EQ(format_number(std::nan("")), "nan");
  EXPECT_EQ(format_number(-HUGE_VAL), "-inf");
}

// One format for computed lengths: four significant digits, mm below 1 m.
TEST(Error, FormatLengthHasFourSignificantDigitsInMmBelowOneMetre) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> exponent(-5, 5);
  for (int i = 0; i < 500; ++i) {
    const double v = std::pow(10.0, exponent(rng));
    const std::string s = format_length(v);
    const bool mm = s.size() > 3 && s.compare(s.size() - 3, 3, " mm") == 0;
    EXPECT_EQ(mm, v < 1.0) << s;
    const double back = std::strtod(s.c_str(), nullptr) * (mm ? 1e-3 : 1.0);
    EXPECT_LE(std::abs(back - v), 5e-4 * v) << s;  // rounded to 4 significant digits
  }
  EXPECT_EQ(format_length(0.6668), "666.8 mm");
  EXPECT_EQ(format_quantity(3192.4, "rad/s"), "3192 rad/s");
}

// A near miss (one edit, a swap, another case) gets the nearest valid name;
// an exact name or a far word gets nothing.
TEST(Error, DidYouMeanSuggestsOnlyNearMisses) {
  const std::vector<std::string> keys = {"search_radius", "k_o", "hold", "joint", "local", "null_space"};
  EXPECT_EQ(did_you_mean("search_radus", keys), "; did you mean \"search_radius\"?");
  EXPECT_EQ(did_you_mean("hodl", keys), "; did you mean \"hold\"?");
  EXPECT_EQ(did_you_mean("jiont", keys), "; did you mean \"joint\"?");
  EXPECT_EQ(did_you_mean("LOCAL", keys), "; did you mean \"local\"?");
  EXPECT_EQ(did_you_mean("nul_space", keys), "; did you mean \"null_space\"?");
  EXPECT_EQ(did_you_mean("local", keys), "");
  EXPECT_EQ(did_you_mean("xyzzy", keys), "");
  EXPECT_EQ(did_you_mean("anything", {}), "");
}

// One check_choice for the CLI and the runs: a valid name passes, another
// names the option, the choices and the nearest one.
TEST(Error, CheckChoiceNamesTheOptionTheChoicesAndTheNearest) {
  const std::vector<std::string> valid = {"local", "hybrid", "null_space"};
  EXPECT_NO_THROW(check_choice("--planner", "hybrid", valid));
  try {
    check_choice("--planner", "hybird", valid);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("--planner"), std::string::npos) << m;
    EXPECT_NE(m.find("one of local, hybrid, null_space"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean \"hybrid\"?"), std::string::npos) << m;
  }
}

}  // namespace
}  // namespace varm
