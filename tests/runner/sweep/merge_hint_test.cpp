#include "runner/sweep/merge_hint.h"

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

TEST(MergeHint, NamesEveryShardFolderWhenTheNameHoldsTheIndex) {
  EXPECT_EQ(merge_hint("satsim merge", "out/s43_1", {1, 3}), "satsim merge out/s43_0 out/s43_1 out/s43_2");
  EXPECT_EQ(merge_hint("satsim merge", "out/tinys0", {0, 2}), "satsim merge out/tinys0 out/tinys1");
  EXPECT_EQ(merge_hint("satsim merge", "out/shard2of4/", {2, 4}),
            "satsim merge out/shard0of4 out/shard1of4 out/shard2of4 out/shard3of4")
      << "the last run of digits that is the index; a trailing / is dropped";
}

TEST(MergeHint, AGlobBeyondEightShards) {
  EXPECT_EQ(merge_hint("satsim merge", "out/x_3", {3, 12}), "satsim merge out/x_*");
  EXPECT_EQ(merge_hint("satsim bench paper --from", "runs/b7-big", {7, 9}), "satsim bench paper --from runs/b*-big");
}

TEST(MergeHint, SharedFolderWhenTheNameDoesNotHoldTheIndex) {
  EXPECT_EQ(merge_hint("satsim merge", "out/s43", {1, 3}), "satsim merge out/s43");
  EXPECT_EQ(merge_hint("satsim merge", "out/run10", {1, 3}), "satsim merge out/run10") << "10 is not 1";
  EXPECT_EQ(merge_hint("satsim merge", "out/my runs_1", {1, 2}), "satsim merge 'out/my runs_0' 'out/my runs_1'");
}

}  // namespace
}  // namespace satsim::runner
