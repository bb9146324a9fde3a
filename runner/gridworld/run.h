#pragma once
// `satsim run` of a gridworld scenario: trains every algorithm's learners (resuming from a
// checkpoint when asked), replaces the output folder with every output, and says what it did.

#include <string>

#include "config/gridworld_scenario.h"
#include "runner/checkpoint/file.h"
#include "runner/output/run_request.h"

namespace satsim::runner {

// Runs `grid` as `request` asks; returns the lines `satsim run` prints (one an algorithm).
std::string run_gridworld_scenario(const config::GridScenario& grid, const RunRequest& request);

// What the checkpoint `file` of `grid` holds, e.g. "12 of 120 learners finished, 2 saved
// mid-way; no output written yet".
std::string describe_gridworld_checkpoint(const config::GridScenario& grid, const CheckpointFile& file,
                                          const std::string& path);

}  // namespace satsim::runner
