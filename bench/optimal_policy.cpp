// optimal_policy MAP [RC...]: the reward-optimal policy of a gridworld by value iteration
// (the paper's +1 goal, -1 collision) for gamma 0.9, 0.95 and 0.995, and the fewest-collision
// policy, with each one's exact expected steps and collisions from the start to the goal
// (sim/gridworld/optimal_policy.h). A reference for Section 4: when the optimum itself never
// heads for the goal (a "safe zone"), a learner that stays put is right; when it does, a
// learner that stays put has failed to learn.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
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
    std::printf("rc,policy,gamma,expected_steps_to_goal,expected_collisions\n");
    for (double rc : rcs) {
      const GridWorld world(map, rc);
      const auto row = [&](const char* policy, const char* gamma, const std::optional<PolicyOutcome>& o) {
        if (o) std::printf("%.2f,%s,%s,%.1f,%.4f\n", rc, policy, gamma, o->steps, o->collisions);
        else std::printf("%.2f,%s,%s,unsolved,unsolved\n", rc, policy, gamma);
      };
      for (const char* g : {"0.9", "0.95", "0.995"}) row("optimal", g, optimal_policy_outcome(world, std::atof(g)));
      row("fewest_collisions", "", fewest_collision_outcome(world));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
