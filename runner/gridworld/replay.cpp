#include "runner/gridworld/replay.h"

#include <stdexcept>
#include <variant>

#include "core/rng.h"
#include "learner/any_learner.h"
#include "runner/gridworld/test_trial.h"

namespace satsim::runner {

std::uint32_t neighbour_cell(const grid::GridMap& map, std::uint32_t cell, std::uint32_t action) {
  int x = map.x_of(cell), y = map.y_of(cell);
  switch (action) {
    case grid::North: ++y; break;  // y grows north (grid_map.h)
    case grid::South: --y; break;
    case grid::East: ++x; break;
    default: --x; break;
  }
  return map.contains(x, y) ? map.index(x, y) : cell;
}

TrialReplay replay_test_trial(learner::Algorithm algorithm, const learner::Tables& tables,
                              const learner::LearnerParams& params, const grid::GridWorld& world, int step_cap,
                              std::uint64_t seed, learner::SatisficingTestRule rule) {
  if (step_cap < 1) throw std::invalid_argument("replay_test_trial: step_cap must be >= 1");
  if (tables.num_states() != world.num_states() || tables.num_actions() != grid::kNumActions ||
      tables.kind() != learner::table_kind(algorithm))
    throw std::invalid_argument("replay_test_trial: tables do not match the world or the algorithm");
  learner::AnyLearner agent = learner::make_learner(algorithm, world.num_states(), grid::kNumActions, params);
  std::visit([&](auto& l) { l.tables() = tables; }, agent);

  Rng rng(seed);
  TrialReplay t;
  t.cells.push_back(world.start_state());
  std::uint32_t direction = 0;  // of the step being taken, after slip
  const TestTrial trial = run_test_trial(
      world, step_cap, rng,
      [&](std::uint32_t s, Rng& r) {
        return std::visit([&](const auto& l) { return learner::test_action(l, s, r, rule); }, agent);
      },
      [&](std::uint32_t, auto a, const Rng& r) {
        // The slip draw is peeked on a copy so the hazard cell entered can be drawn too;
        // world.step then makes the same draw.
        Rng peek = r;
        direction = world.actual_direction(a, peek);
      },
      [&](std::uint32_t s, const grid::GridStep& r) {
        if (r.collided) t.bumps.emplace_back(s, direction);
        if (r.hazard) {
          ++t.hazards;
          t.cells.push_back(neighbour_cell(world.map(), s, direction));
        }
        t.cells.push_back(r.next);
      });
  t.steps = trial.steps;
  t.collisions = trial.collisions;
  t.reached = trial.reached;
  return t;
}

}  // namespace satsim::runner
