#include "core/did_you_mean.h"

#include <gtest/gtest.h>

namespace satsim {
namespace {

TEST(DidYouMean, EditDistanceCountsSingleCharacterEdits) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("lerner", "learner"), 1u);  // one insertion
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // k->s, e->i, +g
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("rnu", "run"), 2u);  // a transposition is two edits
}

TEST(DidYouMean, SuggestsOnlyANearName) {
  const std::vector<std::string> keys{"mode", "world", "learner", "experiment", "output"};
  EXPECT_EQ(did_you_mean("lerner", keys), " (did you mean 'learner'?)");
  EXPECT_EQ(did_you_mean("experimnet", keys), " (did you mean 'experiment'?)");  // 2 edits of 10
  EXPECT_EQ(did_you_mean("colour", keys), "") << "6 letters allow 2 edits; 'output' is 4 away";
  EXPECT_EQ(did_you_mean("x", keys), "");
  const std::vector<std::string> subcommands{"run", "validate", "check", "render", "bench", "sweep", "merge"};
  EXPECT_EQ(did_you_mean("rnu", subcommands), "") << "3 letters allow 1 edit";
  EXPECT_EQ(did_you_mean("rum", subcommands), " (did you mean 'run'?)");
  EXPECT_EQ(did_you_mean("swep", subcommands), " (did you mean 'sweep'?)");
  EXPECT_EQ(did_you_mean("valdiate", subcommands), " (did you mean 'validate'?)");
}

}  // namespace
}  // namespace satsim
