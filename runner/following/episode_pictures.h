#pragma once
// Pictures of one car-following episode added to a run's OutputSet: the snapshots
// (every N seconds and at events) and per-segment filmstrips with their time-series
// strip, as render::render_episode draws them (file names: render/episode.h).
//
// render_episode writes files; here it writes into a private temporary folder whose
// files are then moved into the OutputSet and the folder removed, so a run that fails
// later still leaves nothing half-written in its output folder.

#include <string>
#include <vector>

#include "render/car_scene.h"
#include "render/episode.h"
#include "runner/output/output_set.h"
#include "sim/car/step_record.h"

namespace satsim::runner {

// Renders `records` (one episode's steps in time order) and adds each PNG to `out` as
// folder + file name, where folder is `prefix` with a '/' appended unless it is empty or
// already ends in one: add_episode_pictures(out, "episodes/subject03", ...) adds
// "episodes/subject03/snap_t0000.000s.png", ..., "episodes/subject03/filmstrip_seg000.png".
// `scene` replaces options.scene. Returns the names added, snapshots in time order then
// filmstrips; none for an empty episode. Throws std::invalid_argument for bad options and
// std::runtime_error on a render or I/O failure (then nothing is added to `out`).
std::vector<std::string> add_episode_pictures(OutputSet& out, const std::string& prefix,
                                              const std::vector<car::StepRecord>& records,
                                              const render::EpisodeRenderOptions& options,
                                              const render::SceneOptions& scene);

// The same with options.scene as given.
std::vector<std::string> add_episode_pictures(OutputSet& out, const std::string& prefix,
                                              const std::vector<car::StepRecord>& records,
                                              const render::EpisodeRenderOptions& options);

}  // namespace satsim::runner
