#pragma once
// Pictures of a gridworld run (written under pictures/ when [output] pictures = true):
//   pictures/<algorithm>_policy.png  the world, each cell's chosen actions as arrows (the
//       paper's Figure 1) and one replayed test trial as a line from the start (a square)
//       to where it ended (an outlined square). Chosen actions: the strongly satisficing
//       set (satisficing, with learner.caution_q), the greedy actions on Q (Q-learners),
//       the greedy actions on mu_A - mu_R (normalized_softmax). Exact ties all show.
//   pictures/<algorithm>_values.png  per-action heat maps, one wedge per action in each
//       cell (the wedge toward North is the value of North, and so on): two panels side
//       by side, mu_A (normalised G) left and mu_R (normalised L) right, for satisficing
//       and normalized_softmax; one panel of Q for the Q-learners. Each panel has its own
//       colour bar, spanning that panel's smallest to largest value over the cells the agent
//       acts in (obstacles, hazards and the goal keep their initial values and are clamped
//       into that range).
// They show learner 0 of world 0 (AlgorithmResult::tables[0]); an algorithm without
// saved tables ([output] tables = "none") gets no pictures. The trial is replayed with
// the seed picture_trial_seed(scenario seed), the same for every algorithm, so the
// bytes depend on the scenario and its seed only (never on the thread count).

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "learner/algorithm.h"
#include "learner/learner_params.h"
#include "learner/tables.h"
#include "render/gridworld_picture.h"
#include "render/renderer.h"
#include "runner/gridworld/experiment.h"
#include "runner/gridworld/replay.h"
#include "sim/gridworld/grid_world.h"

namespace satsim::runner {

// Seed of the replayed test trial (documented: pictures depend on it never changing).
std::uint64_t picture_trial_seed(std::uint64_t root_seed);

// The world's cells in picture order (row 0 = north), no arrows, heat or trajectory.
render::GridPicture world_picture(const grid::GridMap& map);

// The action bits (render::GridAction) each cell's policy chooses, in picture order;
// 0 for obstacles, hazards and the goal.
std::vector<std::uint8_t> chosen_actions(learner::Algorithm algorithm, const learner::Tables& tables,
                                         const learner::LearnerParams& params, const grid::GridMap& map);

// The policy picture: world, chosen actions and the trial (its cells converted to picture order).
render::GridPicture policy_picture(learner::Algorithm algorithm, const learner::Tables& tables,
                                   const learner::LearnerParams& params, const grid::GridMap& map,
                                   const TrialReplay& trial);

// The heat panels of the values picture: {mu_A, mu_R} for G/L tables, {Q} for Q tables.
std::vector<render::GridPicture> value_pictures(learner::Algorithm algorithm, const learner::Tables& tables,
                                                const grid::GridMap& map);

// Cell size for a map: large enough that titles fit on small maps, 8..80 px.
render::GridPictureOptions picture_options(const grid::GridMap& map);

// True when the pictures of `map` fit the renderer's 8192 px (the value picture with its
// colour bar is the widest). config::kMaxPictureWidthCells / kMaxPictureHeightCells state
// the same rule for scenarios, so a scenario that validates can be drawn.
bool pictures_fit(const grid::GridMap& map);

// Throws the std::runtime_error gridworld_pictures would throw when off-screen rendering
// is unavailable. A caller with pictures on can call it before training, to fail at once
// rather than after the run.
void check_picture_renderer();

// Every picture of a finished run: file name (under pictures/) -> PNG bytes.
// Throws std::runtime_error with a message naming the cause and [output] pictures = false
// when off-screen rendering (OSMesa) is not available or fails.
std::map<std::string, std::string> gridworld_pictures(const config::GridScenario& s,
                                                      const std::vector<AlgorithmResult>& results);

// The same drawn with `renderer`, created here when empty: a run's pictures and figures
// share one off-screen context (creating one costs about as much as drawing a picture).
std::map<std::string, std::string> gridworld_pictures(const config::GridScenario& s,
                                                      const std::vector<AlgorithmResult>& results,
                                                      std::optional<render::Renderer>& renderer);

}  // namespace satsim::runner
