#pragma once
// A time-series strip of one stretch of an episode: headway, inverse TTC, pedal
// position (with brake) and haptic force, stacked panels sharing a time axis, with
// danger thresholds, eyes-off intervals shaded and collisions marked. A value off its
// panel's scale sits on the edge with a red clip mark outside it, and the panel says so.

#include <span>

#include "render/image.h"
#include "render/renderer.h"
#include "sim/car/step_record.h"

namespace satsim::render {

struct TimeSeriesOptions {
  int width_px = 1280;
  int panel_height_px = 80;
  double danger_headway_s = 0.7;
  double danger_inverse_ttc_per_s = 0.25;
  double headway_full_scale_s = 4.0;   // headway axis at least 0..this, grown to the stretch's largest headway
  double headway_max_scale_s = 10.0;   // ... but no further (the sensors' cap); values off any axis are marked
  double max_haptic_force_N = 30.0;    // force axis 0..max(this, largest force in the stretch)
};

// Total height of the strip drawn by draw_time_series for these options.
int time_series_height_px(const TimeSeriesOptions& opt);

// Queues the strip with its top-left corner at (x, y), opt.width_px wide; the time axis spans
// t0_s..t1_s (t1_s > t0_s) and `records` are the steps to plot (any subset of that span).
void draw_time_series(Renderer& renderer, std::span<const car::StepRecord> records, double t0_s, double t1_s,
                      int x, int y, const TimeSeriesOptions& opt);

// The strip alone as a picture; the time axis spans the records' first to last time.
Image render_time_series(Renderer& renderer, std::span<const car::StepRecord> records,
                         const TimeSeriesOptions& opt);

}  // namespace satsim::render
