#include "core/input_error.h"

#include <gtest/gtest.h>

namespace satsim {
namespace {

TEST(InputError, FormatsFileLineColumnKeyMessage) {
  InputError e({"a.toml", 3, 7}, "learner.gamma", "must be in [0, 1], got 1.5");
  EXPECT_STREQ(e.what(), "a.toml:3:7: learner.gamma: must be in [0, 1], got 1.5");
}

TEST(InputError, LeavesOutUnknownParts) {
  EXPECT_EQ(format_input_error({"m.txt", 0, 0}, "", "empty map"), "m.txt: empty map");
  EXPECT_EQ(format_input_error({"m.txt", 2, 0}, "", "bad cell"), "m.txt:2: bad cell");
}

TEST(InputError, IsAlwaysOneLine) {
  EXPECT_EQ(format_input_error({"f", 1, 1}, "k", "a\nb"), "f:1:1: k: a b");
}

}  // namespace
}  // namespace satsim
