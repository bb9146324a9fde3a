#pragma once
// Pictures of a whole car-following episode: snapshots every N seconds and at
// events, and per segment a filmstrip (contact sheet of that segment's snapshots)
// with the time-series strip under it.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "render/car_scene.h"
#include "render/time_series.h"
#include "sim/car/step_record.h"

namespace satsim::render {

// Why a snapshot was taken; a snapshot may have several reasons (bit set).
enum SnapshotReason : unsigned {
  kSnapPeriodic = 1u << 0,
  kSnapCollision = 1u << 1,   // first step of a chassis contact
  kSnapDanger = 1u << 2,      // headway falls below scene.danger_headway_s
  kSnapAction = 1u << 3,      // the learner's haptic action changes
};

struct EpisodeRenderOptions {
  SceneOptions scene;              // snapshot size, camera, thresholds
  double snapshot_every_s = 5.0;   // periodic snapshots at 0, N, 2N, ... s; <= 0 turns them off
  double min_event_gap_s = 1.0;    // an event closer than this to the last one of its kind is not snapped
  double segment_s = 60.0;         // one filmstrip per segment [k*segment_s, (k+1)*segment_s)
  int filmstrip_columns = 3;
  int thumbnail_width_px = 426;    // thumbnail height keeps the snapshot's aspect ratio; thumbnails are
                                   // drawn at this size (not shrunk), so their HUD text stays readable
  int max_thumbnails = 24;         // more snapshots in a segment are sampled evenly
  int strip_panel_height_px = 70;
  bool write_snapshots = true;     // false: filmstrips only
};

struct SnapshotPlan {
  std::size_t record_index = 0;
  double time_s = 0.0;
  unsigned reasons = 0;  // SnapshotReason bits
  std::string file_name;
};

// "snap_t0012.500s.png" for a periodic snapshot; event reasons are appended in the order
// collision, danger, action: "snap_t0012.500s_danger.png", "snap_t0030.000s_collision_action.png".
std::string snapshot_file_name(double time_s, unsigned reasons);

// "filmstrip_seg000.png" for segment 0.
std::string filmstrip_file_name(int segment);

// Which steps are snapped, in time order (pure: no rendering).
std::vector<SnapshotPlan> plan_snapshots(const std::vector<car::StepRecord>& records,
                                         const EpisodeRenderOptions& opt);

// `records` are one episode's steps in time order.
// Renders the snapshots and filmstrips into out_dir (created if missing), each written
// atomically. Returns the files written: snapshots in time order, then filmstrips.
// Throws std::invalid_argument for bad options, std::runtime_error on render or I/O failure.
std::vector<std::filesystem::path> render_episode(const std::vector<car::StepRecord>& records,
                                                  const EpisodeRenderOptions& opt,
                                                  const std::filesystem::path& out_dir);

}  // namespace satsim::render
