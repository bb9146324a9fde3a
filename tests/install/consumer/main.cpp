// Trains a satisficing learner on the installed figure-1 map and prints the lower-right
// cell's strongly satisficing set (the paper: only North remains).
#include <cstdio>

#include "core/rng.h"
#include "learner/satisficing_learner.h"
#include "satsim/version.h"
#include "sim/gridworld/grid_map.h"
#include "sim/gridworld/grid_world.h"

int main() {
  using namespace satsim;
  const grid::GridWorld world(grid::load_map(SATSIM_DATA_DIR "/scenarios/maps/figure1.txt"), 0.9);
  learner::SatisficingLearner agent(world.num_states(), grid::kNumActions, learner::LearnerParams{});
  Rng rng(derive_named_seed(1, "learn"));
  const auto open = world.open_cells();
  for (std::uint64_t epoch = 0; epoch < 3000; ++epoch) {
    agent.begin_epoch(epoch);
    std::uint32_t s = open[rng.below(static_cast<std::uint32_t>(open.size()))];
    for (int step = 0; step < 100000; ++step) {
      const auto a = agent.explore(s, rng);
      const grid::GridStep r = world.step(s, a, rng);
      agent.update(s, a, r.reward, r.next, r.terminal, rng);
      if (r.terminal) break;
      s = r.next;
    }
  }
  const std::uint32_t lower_right = world.map().index(world.map().width - 1, 0);
  std::printf("satsim %s: lower-right strongly satisficing set 0x%x\n", kVersion,
              agent.strongly_satisficing(lower_right));
  return agent.strongly_satisficing(lower_right) == 1u ? 0 : 1;  // North only
}
