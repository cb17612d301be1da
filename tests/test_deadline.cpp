// varm::Deadline: none never expires, a zero (or negative, NaN) time expires
// at once, a phase's sub-deadline is never later than its parent's, and an
// interrupt expires every deadline. Nothing here waits on the clock.

#include "varm/deadline.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "varm/interrupt.hpp"

namespace varm {
namespace {

TEST(Deadline, NoneNeverExpires) {
  const Deadline none;
  EXPECT_TRUE(none.is_none());
  EXPECT_FALSE(none.expired());
  EXPECT_EQ(none.seconds_left(), HUGE_VAL);
  EXPECT_TRUE(Deadline::none().is_none());
  // Beyond 1e9 s (infinity included) is none, as the old time limits were.
  EXPECT_TRUE(Deadline::in(std::numeric_limits<double>::infinity()).is_none());
  EXPECT_TRUE(Deadline::in(2e9).is_none());
  EXPECT_FALSE(Deadline::in(1e9).is_none());
  EXPECT_FALSE(Deadline::in(1e9).expired());
}

TEST(Deadline, ZeroNegativeOrNaNExpiresAtOnce) {
  for (const double s : {0.0, -1.0, -HUGE_VAL, std::nan("")}) {
    const Deadline d = Deadline::in(s);
    EXPECT_FALSE(d.is_none()) << s;
    EXPECT_TRUE(d.expired()) << s;
    EXPECT_EQ(d.seconds_left(), 0.0) << s;
  }
  const auto t0 = Deadline::Clock::now();
  EXPECT_EQ(Deadline::after(t0, 0.0).time(), t0);
  EXPECT_EQ(Deadline::after(t0, 0.5).time(), t0 + std::chrono::milliseconds(500));
}

TEST(Deadline, SubDeadlineIsNeverLaterThanItsParent) {
  const Deadline parent = Deadline::in(100.0);
  EXPECT_EQ(parent.sooner(1e6).time(), parent.time());       // a longer share: the parent's
  EXPECT_LE(parent.sooner(1.0).time(), parent.time());       // a shorter one: earlier
  EXPECT_LT(parent.sooner(1.0).time(), parent.time());
  EXPECT_EQ(parent.sooner(Deadline::none()).time(), parent.time());
  EXPECT_EQ(Deadline::none().sooner(parent).time(), parent.time());
  EXPECT_FALSE(Deadline::none().sooner(5.0).is_none());
  EXPECT_TRUE(Deadline::none().sooner(HUGE_VAL).is_none());
  EXPECT_TRUE(parent.sooner(0.0).expired());
  EXPECT_LE(parent.sooner(1.0).seconds_left(), parent.seconds_left());
}

TEST(Deadline, AnInterruptExpiresEveryDeadline) {
  bool stop = false;
  const Deadline none, far = Deadline::in(1e6);
  {
    InterruptScope scope([](void* data) { return *static_cast<bool*>(data); }, &stop);
    EXPECT_FALSE(none.expired());
    stop = true;
    // interrupted() runs the check at most every 10 ms: poll until it has.
    bool seen = false;
    for (long i = 0; i < 100000000 && !seen; ++i) seen = none.expired();
    EXPECT_TRUE(seen);
    EXPECT_TRUE(none.expired());
    EXPECT_TRUE(far.expired());
  }
  EXPECT_FALSE(none.expired());  // the scope ended
  EXPECT_FALSE(far.expired());
}

}  // namespace
}  // namespace varm
