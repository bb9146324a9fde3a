#pragma once
// One test trial of Section 4 (the experiment's every `test_every` epochs, and the
// replay drawn for pictures): from the world's start cell, the learner's test action at
// every step, until the goal or `step_cap` steps. The one loop both use, so a picture
// shows the trial the experiment counted.

#include <cstdint>

#include "core/rng.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::runner {

struct TestTrial {
  int steps = 0;
  int collisions = 0;
  bool reached = false;  // entered the goal within step_cap steps
};

// test_action(s, rng) is the learner's test action in state s; before_step(s, a, rng) is
// called with `rng` as the step will draw from it, after_step(s, r) with the step's
// outcome (either may do nothing).
template <class TestAction, class BeforeStep, class AfterStep>
TestTrial run_test_trial(const grid::GridWorld& world, int step_cap, Rng& rng, TestAction&& test_action,
                         BeforeStep&& before_step, AfterStep&& after_step) {
  TestTrial t;
  std::uint32_t s = world.start_state();
  while (t.steps < step_cap) {
    const auto a = test_action(s, rng);
    before_step(s, a, rng);
    const grid::GridStep r = world.step(s, a, rng);
    ++t.steps;
    t.collisions += r.collided ? 1 : 0;
    after_step(s, r);
    if (r.terminal) {
      t.reached = true;
      break;
    }
    s = r.next;
  }
  return t;
}

}  // namespace satsim::runner
