#pragma once
// How a learner acts in a gridworld test trial. Q-learners and the normalised ablation take
// their greedy action (test_action). A satisficing learner has two rules:
//
// - Uniform (the default, the paper's Section 4: "the satisficing Q-learning algorithm chose
//   an action randomly from S"): uniform over the strongly satisficing set.
// - LargestMargin (a departure, off by default): uniform over the strongly satisficing
//   actions of largest mu_A - mu_R, the margin the update's future action (6) maximises. It
//   answers whether a long test path comes from the learned values or from the uniform draw
//   (docs/results/satisficing-test-rule.md).
//
// Both rules take one rng draw per step, so the test stream advances alike under either.

#include <iterator>
#include <optional>
#include <string_view>
#include <type_traits>

#include "core/rng.h"
#include "learner/satisficing_learner.h"
#include "learner/types.h"

namespace satsim::learner {

enum class SatisficingTestRule { Uniform, LargestMargin };

inline constexpr std::string_view kSatisficingTestRuleNames[] = {"uniform", "largest_margin"};

constexpr std::string_view test_rule_name(SatisficingTestRule r) {
  return kSatisficingTestRuleNames[static_cast<int>(r)];
}

inline std::optional<SatisficingTestRule> parse_test_rule(std::string_view name) {
  for (std::size_t i = 0; i < std::size(kSatisficingTestRuleNames); ++i)
    if (kSatisficingTestRuleNames[i] == name) return static_cast<SatisficingTestRule>(i);
  return std::nullopt;
}

// The test-trial action of `learner` at s under `rule` (which only a satisficing learner reads).
template <class Learner>
ActionId test_action(const Learner& learner, StateId s, Rng& rng, SatisficingTestRule rule) {
  if constexpr (std::is_same_v<Learner, SatisficingLearner>)
    if (rule == SatisficingTestRule::LargestMargin) return learner.largest_margin_action(s, rng);
  return learner.test_action(s, rng);
}

}  // namespace satsim::learner
