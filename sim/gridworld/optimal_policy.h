#pragma once
// A reference for Section 4: the reward-optimal policy of a gridworld by value iteration
// on the exact slip probabilities, and how long it takes to reach the goal. When the
// optimum itself never reaches the goal (the paper's "safe zone"), a learner that stays put
// is right by its objective; when the optimum does, a learner that stays put has failed.

#include "sim/gridworld/grid_map.h"

namespace satsim::grid {

// Expected number of steps from the start to the goal of the policy greedy in the optimal
// Q for slip level `rc` and discount `gamma`, with the paper's rewards (+1 goal, -1
// collision). It is E[min(steps, cap)] after `cap` sweeps: a lower bound, exact when the
// goal is always reached sooner. Not a hot path: it allocates.
double optimal_policy_steps_to_goal(const GridMap& map, double rc, double gamma, int cap);

}  // namespace satsim::grid
