#pragma once
// What a scenario will need, estimated from its keys before anything runs, so that a
// run that cannot fit is refused up front (by `satsim validate` and `satsim run` alike)
// rather than aborting hours later. The estimates count what the runner keeps for the
// whole run; they are upper-bound-ish round numbers, not measurements, and the budget is
// our choice (scenarios/README.md, "Resource limits").

#include <cstdint>
#include <string>

#include "config/following_scenario.h"
#include "config/gridworld_scenario.h"

namespace satsim::config {

// The most memory a run may be estimated to need: 16 GiB (our choice; a workstation's
// memory, and the same on every machine, so what validates here validates everywhere).
inline constexpr double kMemoryBudgetBytes = 16.0 * 1024 * 1024 * 1024;

// The most simulated car-following steps a run may take: 10^11 (our choice; about ten
// days at the simulator's 10^5 steps a second).
inline constexpr double kMaxSimulatedSteps = 1e11;

// The most speed knots a lead profile may lay out: 10^7 (our choice; 160 MB, and a profile
// is laid out again for every segment). A tiny interval or cycle over a long horizon would
// otherwise take forever to lay out.
inline constexpr double kMaxLeadKnots = 1e7;

// The most learning epochs a gridworld run may take over all its learners: 10^11 (our
// choice; an epoch is at least one step, so at the learners' ~3 x 10^7 steps a second this
// is at least an hour on one core, and with the tens of steps a real epoch takes, days; a
// run at the paper's scale, three algorithms x 1000 learners x 20 000 epochs, is 6 x 10^7).
inline constexpr double kMaxLearningEpochs = 1e11;

// The most pictures a car-following run's [render] may draw: 10 000 periodic snapshots over
// the rendered segments (our choice; `satsim render` has the same bound). Snapshot heights
// are within width / 20 .. 3 x width, so a filmstrip of 320 px thumbnails fits 8192 px.
inline constexpr double kMaxRenderedSnapshots = 1e4;

// Gridworld pictures draw every cell 8 px or more, at most 8192 px across: worlds up to
// this many cells wide and high fit (runner/gridworld/pictures.h checks the same rule).
inline constexpr int kMaxPictureWidthCells = 1008;
inline constexpr int kMaxPictureHeightCells = 1016;

// Bytes a gridworld run keeps, by what keeps them (doubles: products of 32-bit keys overflow).
struct GridMemoryEstimate {
  double test_points = 0;  // experiment.epochs / experiment.test_every
  double learners = 0;     // worlds x experiment.learners
  double traces = 0;       // (algorithms + 2) x learners x (32 bytes x test points + 256):
                           // every algorithm's traces, a copy for the curves and one in a checkpoint
  double curves = 0;       // algorithms x (worlds + 1) x test points x 256 bytes (curve rows and their CSV)
  double tables = 0;       // kept tables (output.tables) and the one in training: 64 bytes a cell each
  double worlds = 0;       // worlds x cells x 40 bytes (the map and its transition table)
  double learning_epochs = 0;  // algorithms x learners x experiment.epochs: work, not memory
  double total() const { return traces + curves + tables + worlds; }
};
GridMemoryEstimate estimate_grid_memory(const GridScenario& s);

// Steps and log bytes of a car-following run.
struct FollowingEstimate {
  double train_steps = 0;  // train_duration_s / dt_s when training runs, else 0
  double test_steps = 0;   // 2 segments x subjects x test_duration_s / dt_s when testing runs, else 0
  double log_rows = 0;     // rows of the training log and (output.segment_logs) the segment logs
  double memory = 0;       // log_rows x 200 bytes x 2: the log text and its copy among the outputs
  double lead_knots = 0;   // knots of one lead profile: random braking 1 + 4 x horizon / interval_min_s,
                           // stop-and-go 1 + 4 x horizon / (one cycle's cruise, stop and ramps)
  double steps() const { return train_steps + test_steps; }
};
FollowingEstimate estimate_following(const FollowingScenario& s);

// "1.5 GiB", "320 MiB", "12 KiB", "100 B": for messages.
std::string bytes_text(double bytes);

// Throw the located InputError of a scenario whose estimate exceeds a bound, naming the
// keys that drive it and the estimate. `root` is the scenario's root section.
void check_grid_resources(const GridScenario& s, Section& root);
void check_following_resources(const FollowingScenario& s, Section& root);

}  // namespace satsim::config
