#include "runner/following_experiment.h"

#include <gtest/gtest.h>

namespace satsim::runner {
namespace {

void set_row(learner::Tables& t, learner::StateId s, std::array<double, 3> g, std::array<double, 3> l) {
  for (learner::ActionId a = 0; a < 3; ++a) {
    t.g(s, a) = g[a];
    t.l(s, a) = l[a];
  }
}

// Section 5.2: "no force" when strongly satisficing, else the satisficing action of maximal mu_A.
TEST(FollowingTestPolicy, NoForceUnlessAnotherActionIsJustified) {
  learner::Tables t(81, 3, learner::TableKind::GainLoss, 1.0);
  // State 0 stays uniform: all three tie, none dominates, "no force" is strongly satisficing.
  // State 1: mu_A = .25 .5 .25, mu_R = .5 .25 .25 -> S = {1, 2}; the most acceptable is 1.
  set_row(t, 1, {1, 2, 1}, {2, 1, 1});
  // State 2: mu_A = .2 .2 .6, mu_R = .6 .2 .2 -> S = {1, 2}; the most acceptable is 2 (large).
  set_row(t, 2, {1, 1, 3}, {3, 1, 1});
  // State 3: mu_A = .6 .2 .2, mu_R = 1/3 each -> S = {0}: no force.
  set_row(t, 3, {3, 1, 1}, {1, 1, 1});
  // State 4: mu_A = 1/3 1/2 1/6, mu_R = 1/3 each -> S = {0, 1}; 0 is satisficing but dominated
  // by 1 (more acceptable, equally rejectable), so the rule picks 1.
  set_row(t, 4, {2, 3, 1}, {1, 1, 1});
  // State 5: no force is dominated by large (mu_A .25 < .5, mu_R .5 > .25) and not satisficing.
  set_row(t, 5, {1, 1, 2}, {2, 1, 1});
  const std::vector<std::int32_t> p = test_policy(t, 1.0);
  ASSERT_EQ(p.size(), 81u);
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 1);
  EXPECT_EQ(p[2], 2);
  EXPECT_EQ(p[3], 0);
  EXPECT_EQ(p[4], 1);
  EXPECT_EQ(p[5], 2);
  for (std::size_t s = 6; s < 81; ++s) EXPECT_EQ(p[s], 0);
}

}  // namespace
}  // namespace satsim::runner
