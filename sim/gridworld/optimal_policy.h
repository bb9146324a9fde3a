#pragma once
// Two reference policies of a gridworld, solved exactly from its slip model (no learner):
// controls for Section 4. When the reward-optimal policy itself never heads for the goal
// (the paper's "safe zone"), a learner that stays put is right by its objective; when it
// does, a learner that stays put has failed. No policy that reaches the goal can expect
// fewer collisions than the fewest-collision policy.

#include "sim/gridworld/grid_world.h"

namespace satsim::grid {

// Expected over a trial from the start to the goal; both +infinity when the policy does
// not reach the goal from the start.
struct PolicyOutcome {
  double steps = 0;
  double collisions = 0;
};

// The policy greedy in the optimal Q of `world` (its slips and rewards) for discount
// `gamma` in (0, 1), the first of equal actions: what a converged Q-learner's test trials
// do. Not a hot path: it allocates.
PolicyOutcome optimal_policy_outcome(const GridWorld& world, double gamma);

// Of the policies that reach the goal, the one that expects the fewest collisions: each
// bump costs 1 and each step 1e-4, undiscounted, so it would pass over one collision fewer
// a trial only for 10^4 more steps a trial.
PolicyOutcome fewest_collision_outcome(const GridWorld& world);

}  // namespace satsim::grid
