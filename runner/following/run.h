#pragma once
// `satsim run` of a car-following scenario: training and the test phase (resuming from a
// checkpoint when asked), the output folder replaced with every output, and what it found.

#include <string>

#include "config/following_scenario.h"
#include "runner/checkpoint/file.h"
#include "runner/output/run_request.h"

namespace satsim::runner {

// Runs `s` as `request` asks; returns the lines `satsim run` prints (training, the danger
// comparison, the wall time).
std::string run_following_scenario(const config::FollowingScenario& s, const RunRequest& request);

// What the checkpoint `file` of `s` holds, e.g. "training saved, 5 of 12 subjects finished".
std::string describe_following_checkpoint_file(const config::FollowingScenario& s, const CheckpointFile& file,
                                               const std::string& path, const std::filesystem::path& out_dir);

}  // namespace satsim::runner
