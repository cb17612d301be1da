// The allocation counter behind every "allocates nothing" test: where it is
// meant to work it must, or those tests would all skip and prove nothing.

#include "support/alloc_counter.hpp"

#include <vector>

#include <gtest/gtest.h>

namespace varm {
namespace {

TEST(AllocationCounter, CountsInEveryBuildWithoutSanitizers) {
#ifdef VARM_SANITIZE
  EXPECT_FALSE(test::allocation_counting_available());  // the sanitizers own malloc
#else
  ASSERT_TRUE(test::allocation_counting_available());
  test::AllocationCounter c;
  std::vector<double> v(1000, 1.0);
  asm volatile("" : : "g"(v.data()) : "memory");  // v escapes: its allocation may not be elided
  EXPECT_GE(c.count(), 1u);
  const std::size_t after = c.count();
  v[0] = 2.0;
  EXPECT_EQ(c.count(), after);
#endif
}

}  // namespace
}  // namespace varm
