#pragma once
// Two reference policies of a gridworld, solved exactly from its slip model (no learner):
// controls for Section 4. When the reward-optimal policy itself never heads for the goal
// (the paper's "safe zone"), a learner that stays put is right by its objective; when it
// does, a learner that stays put has failed. No policy that reaches the goal can expect
// fewer collisions than the fewest-collision policy.

#include <cstdint>
#include <optional>

#include "sim/gridworld/grid_world.h"

namespace satsim::grid {

// Expected over a trial from the start to the goal; both +infinity when the policy does
// not reach the goal from the start.
struct PolicyOutcome {
  double steps = 0;
  double collisions = 0;
};

// Worlds are solved up to this many cells (64 x 64; the paper's are 16 x 16): the solve is a
// sparse LU of a cells x cells system, and a report must not stall on a huge map.
inline constexpr std::uint32_t kMaxSolvedCells = 4096;
// Value iteration gives up after this many sweeps (the paper's worlds settle within a few
// thousand: 4218 at gamma 0.995 and rc 0.6 on the default corridor world).
inline constexpr int kMaxValueSweeps = 100000;

// Both: nullopt when `world` has more than kMaxSolvedCells cells or its values have not
// settled (a change below 1e-12) within kMaxValueSweeps sweeps. Not a hot path: they allocate.

// The policy greedy in the optimal Q of `world` (its slips and rewards) for discount
// `gamma` in [0, 1), the first of equal actions: what a converged Q-learner's test trials do.
std::optional<PolicyOutcome> optimal_policy_outcome(const GridWorld& world, double gamma);

// Of the policies that reach the goal, the one that expects the fewest collisions: each
// bump costs 1 and each step 1e-4, undiscounted, so it would pass over one collision fewer
// a trial only for 10^4 more steps a trial.
std::optional<PolicyOutcome> fewest_collision_outcome(const GridWorld& world);

}  // namespace satsim::grid
