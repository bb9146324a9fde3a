// optimal_policy MAP [RC...]: the reward-optimal policy of a gridworld by value iteration
// (the paper's +1 goal, -1 collision), and its expected number of steps from the start to
// the goal (capped at 3000), for gamma 0.9, 0.95 and 0.995. A reference for Section 4:
// when the optimum itself never reaches the goal (a "safe zone"), a learner that stays put
// is right; when the optimum does, a learner that stays put has failed to learn.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <vector>

#include "sim/gridworld/optimal_policy.h"

using namespace satsim::grid;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: optimal_policy MAP [RC...]\n");
    return 2;
  }
  try {
    const GridMap map = load_map(argv[1]);
    std::vector<double> rcs;
    for (int i = 2; i < argc; ++i) rcs.push_back(std::atof(argv[i]));
    if (rcs.empty()) rcs = {0.6, 0.7, 0.9, 0.99};
    std::printf("rc,gamma,expected_steps_to_goal\n");
    for (double rc : rcs)
      for (double g : {0.9, 0.95, 0.995})
        std::printf("%.2f,%.3f,%.1f\n", rc, g, optimal_policy_steps_to_goal(map, rc, g, 3000));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
