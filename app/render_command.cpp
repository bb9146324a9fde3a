// satsim render LOG... --out DIR: pictures of saved car-following logs (sim/car/step_log.h
// CSV), without simulating again. Every log is read and checked before anything is
// drawn, and all pictures are written at the end (runner::OutputSet), so a bad log or a
// failed render leaves DIR as it was.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <new>
#include <set>

#include "app/commands.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "runner/following/episode_pictures.h"
#include "runner/output/output_set.h"
#include "sim/car/step_log.h"
#include "sim/car/step_log_check.h"

namespace satsim::app {
namespace {

// The most pictures one `satsim render` draws: 10 000 (our choice; at 640 x 360 about 15 ms
// each, so under three minutes), counting snapshots (periodic and events) and filmstrips.
// A log's length alone costs little: 10^6 rows with 1806 pictures drew in 31 s, most of it
// the pictures (resizing thumbnails, PNG), the parse and checks about a second.
constexpr double kMaxPictures = 10000;

// A log the renderer can draw: at least one step, every value one a simulation can log
// (sim/car/step_log_check.h), times strictly increasing.
std::vector<car::StepRecord> read_log(const std::string& file) {
  // A log is a run's own output, so it may be larger than a hand-written input.
  std::vector<car::StepRecord> records = car::parse_step_csv(read_file(file, kMaxStateBytes), file);
  if (records.empty()) throw InputError({file, 2, 0}, "", "the log has a header but no steps");
  car::check_step_log(records, file);
  return records;
}

// Refuses, before anything is drawn, a log and --every that would draw more than
// kMaxPictures pictures: the periodic snapshots are counted first (a tiny --every would
// make even the plan endless), then the plan itself (render/episode.h) and the filmstrips.
void check_picture_count(const std::vector<car::StepRecord>& records, const std::string& file,
                         const RenderOptions& options, const render::EpisodeRenderOptions& episode) {
  const double first = records.front().time_s, last = records.back().time_s;
  // The plan walks its periodic times from 0 s to the last time.
  const double periodic = options.every_s > 0 ? std::floor(last / options.every_s) + 1 : 0;
  if (periodic > kMaxPictures)
    throw InputError({"<command line>", 0, 0}, "--every",
                     "a snapshot every " + significant_number(options.every_s, 6) + " s up to the " +
                         significant_number(last, 6) + " s of " + file + " is " + significant_number(periodic, 6) +
                         " snapshots; at most " + significant_number(kMaxPictures, 6) + " (our choice)");
  const double filmstrips = std::floor(last / episode.segment_s) - std::floor(first / episode.segment_s) + 1;
  const double pictures = static_cast<double>(render::plan_snapshots(records, episode).size()) + filmstrips;
  if (pictures > kMaxPictures)
    throw InputError({file, 0, 0}, "time_s",
                     "the log's " + significant_number(last - first, 6) + " s would be " +
                         significant_number(pictures, 6) + " pictures with --every " +
                         significant_number(options.every_s, 6) + "; at most " + significant_number(kMaxPictures, 6) +
                         " (our choice): render a part of it or a larger --every");
}

}  // namespace

int render_command(const RenderOptions& options) {
  std::vector<std::vector<car::StepRecord>> logs;
  std::vector<std::string> folders;
  std::set<std::string> stems;
  try {
    for (const std::string& file : options.logs) {
      logs.push_back(read_log(file));
      // One log renders into DIR itself; several into DIR/<log file stem>/.
      const std::string stem = std::filesystem::path(file).stem().string();
      if (options.logs.size() > 1 && !stems.insert(stem).second)
        throw InputError({file, 0, 0}, "", "another log has the same file name '" + stem +
                                               "'; render them in separate runs or rename one");
      folders.push_back(options.logs.size() > 1 ? stem : "");
    }
    runner::check_output_folder(options.out_dir, "--out");  // before anything is drawn
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }

  render::EpisodeRenderOptions episode;
  try {
    // A snapshot's thumbnail on a filmstrip is 320 px wide: bounded proportions keep the
    // filmstrip within the renderer's 8192 px.
    if (options.height_px > 3 * options.width_px || options.width_px > 20 * options.height_px)
      throw InputError({"<command line>", 0, 0}, "--height",
                       "a snapshot of " + std::to_string(options.width_px) + " x " + std::to_string(options.height_px) +
                           " px is out of proportion: the height must be within width / 20 .. 3 x width");
    episode.snapshot_every_s = options.every_s;
    for (std::size_t i = 0; i < logs.size(); ++i) check_picture_count(logs[i], options.logs[i], options, episode);
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitBadInput;
  }
  const auto camera = render::camera_kind(options.camera);
  if (!camera) {  // main.cpp checks the flag too; this keeps the function safe on its own
    std::fprintf(stderr, "<command line>: --camera: must be chase, side or top, got '%s'\n",
                 one_line(options.camera).c_str());
    return kExitBadInput;
  }
  episode.snapshot_every_s = options.every_s;
  episode.scene.camera = *camera;
  episode.scene.width_px = options.width_px;
  episode.scene.height_px = options.height_px;
  try {
    runner::OutputSet out;
    std::size_t files = 0;
    for (std::size_t i = 0; i < logs.size(); ++i)
      files += runner::add_episode_pictures(out, folders[i], logs[i], episode).size();
    out.write_to(options.out_dir);
    std::printf("wrote %zu pictures of %zu log%s to %s\n", files, logs.size(), logs.size() == 1 ? "" : "s",
                options.out_dir.c_str());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "satsim render: %s\n", one_line(e.what()).c_str());
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    return out_of_memory("satsim render");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "satsim render: %s (pictures need off-screen OpenGL 3.3: OSMesa, llvmpipe)\n",
                 one_line(e.what()).c_str());
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace satsim::app
