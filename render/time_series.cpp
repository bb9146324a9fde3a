#include "render/time_series.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

#include "render/axis_ticks.h"
#include "render/chart_ink.h"

namespace satsim::render {
namespace {

constexpr Rgba8 kBackground{250, 250, 250};
constexpr Rgba8 kPlotArea = ink::kPaper;
constexpr Rgba8 kAxis = ink::kAxis;
constexpr Rgba8 kGrid{225, 225, 225};
constexpr Rgba8 kLabel = ink::kLabel;
constexpr Rgba8 kThreshold{215, 30, 30};
constexpr Rgba8 kEyesOffShade{255, 215, 120, 110};
constexpr Rgba8 kCollision{150, 0, 140};
constexpr Rgba8 kClip{200, 0, 0};
constexpr Rgba8 kHeadway{30, 90, 200};
constexpr Rgba8 kInverseTtc{20, 140, 120};
constexpr Rgba8 kPedal{50, 160, 70};
constexpr Rgba8 kBrake{220, 60, 50};
constexpr Rgba8 kHaptic{240, 120, 0};
constexpr int kLeftMarginPx = 78;
constexpr int kRightMarginPx = 16;
constexpr int kTopMarginPx = 8;
constexpr int kPanelGapPx = 10;
constexpr int kAxisLabelPx = 26;
constexpr int kFontPx = 11;

struct Panel {
  const char* title;
  double lo;
  double hi;
  double threshold;  // NaN for none
};

struct Frame {
  float x, y, w, h;  // plot area in pixels
  double t0, t1, lo, hi;
  float px(double t) const { return x + static_cast<float>((t - t0) / (t1 - t0)) * w; }
  float py(double v) const {
    // Off-scale values (an infinite 1/TTC at zero gap, a NaN) sit on the panel's edge.
    const double c = std::isnan(v) ? lo : std::clamp(v, lo, hi);
    return y + h - static_cast<float>((c - lo) / (hi - lo)) * h;
  }
};

// Draws the series; a value off the panel's scale is drawn on its edge with a clip mark
// (a short bar just outside the edge), and the panel says so at its right end, so a flat
// line on an edge is never mistaken for the data.
void plot_series(Renderer& r, const Frame& fr, std::span<const car::StepRecord> recs,
                 const std::function<double(const car::StepRecord&)>& value, Rgba8 color) {
  for (std::size_t i = 1; i < recs.size(); ++i) {
    r.line({fr.px(recs[i - 1].time_s), fr.py(value(recs[i - 1]))}, {fr.px(recs[i].time_s), fr.py(value(recs[i]))},
           1.6f, color);
  }
  bool above = false, below = false;
  for (const auto& rec : recs) {
    const double v = value(rec);
    if (std::isnan(v)) continue;  // no value, nothing to mark
    const float xx = std::round(fr.px(rec.time_s));
    if (v > fr.hi) {
      r.rect(xx - 1, fr.y - 5, 3, 4, kClip);
      above = true;
    } else if (v < fr.lo) {
      r.rect(xx - 1, fr.y + fr.h + 1, 3, 4, kClip);
      below = true;
    }
  }
  if (above || below) {
    const std::string t = std::string(above ? "↑" : "") + (below ? "↓" : "") + " off scale (marked)";
    const float w = static_cast<float>(r.text_width(t, kFontPx));
    r.rect(fr.x + fr.w - w - 8, fr.y + fr.h - 16, w + 6, 14, {255, 255, 255, 220});
    r.text(fr.x + fr.w - w - 5, fr.y + fr.h - 5, t, kFontPx, kClip);
  }
}

void draw_panel(Renderer& r, const Frame& fr, const Panel& p, std::span<const car::StepRecord> recs) {
  r.rect(fr.x, fr.y, fr.w, fr.h, kPlotArea);
  // Eyes-off intervals and collisions go under the curves.
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (recs[i].eyes_on_road != 0) continue;
    std::size_t j = i;
    while (j + 1 < recs.size() && recs[j + 1].eyes_on_road == 0) ++j;
    const double t_end = j + 1 < recs.size() ? recs[j + 1].time_s : recs[j].time_s;
    r.rect(fr.px(recs[i].time_s), fr.y, std::max(1.0f, fr.px(t_end) - fr.px(recs[i].time_s)), fr.h, kEyesOffShade);
    i = j;
  }
  const double vstep = nice_step(p.hi - p.lo, 3);
  for (double v : tick_values(p.lo, p.hi, vstep)) {
    const float yy = std::round(fr.py(v));
    r.rect(fr.x, yy, fr.w, 1, kGrid);
    const std::string label = tick_label(v, vstep);
    r.text(fr.x - 4 - static_cast<float>(r.text_width(label, kFontPx)), yy + 4, label, kFontPx, kLabel);
  }
  if (!std::isnan(p.threshold)) {
    const float yy = std::round(fr.py(p.threshold));
    for (float xx = fr.x; xx < fr.x + fr.w; xx += 8) r.rect(xx, yy, std::min(5.0f, fr.x + fr.w - xx), 1, kThreshold);
  }
  for (std::size_t i = 0; i < recs.size(); ++i) {
    if (recs[i].collision != 0 && (i == 0 || recs[i - 1].collision == 0)) {
      r.rect(std::round(fr.px(recs[i].time_s)) - 1, fr.y, 2, fr.h, kCollision);
    }
  }
  r.rect_outline(fr.x - 1, fr.y - 1, fr.w + 2, fr.h + 2, 1, kAxis);
  r.text(fr.x - static_cast<float>(kLeftMarginPx) + 4, fr.y + 12, p.title, kFontPx, kLabel);
}

}  // namespace

int time_series_height_px(const TimeSeriesOptions& opt) {
  return kTopMarginPx + 4 * opt.panel_height_px + 3 * kPanelGapPx + kAxisLabelPx;
}

void draw_time_series(Renderer& r, std::span<const car::StepRecord> recs, double t0, double t1, int x, int y,
                      const TimeSeriesOptions& opt) {
  if (!(t1 > t0)) t1 = t0 + 1.0;
  r.rect(static_cast<float>(x), static_cast<float>(y), static_cast<float>(opt.width_px),
         static_cast<float>(time_series_height_px(opt)), kBackground);
  double max_force = opt.max_haptic_force_N;
  double max_ittc = 2.0 * opt.danger_inverse_ttc_per_s;
  double max_headway = opt.headway_full_scale_s;
  for (const auto& rec : recs) {
    max_force = std::max(max_force, rec.haptic_force_N);
    max_ittc = std::max(max_ittc, std::min(rec.inverse_ttc_per_s, 4.0));
    if (std::isfinite(rec.headway_s)) max_headway = std::max(max_headway, std::min(rec.headway_s, opt.headway_max_scale_s));
  }
  // The headway axis grows with the data (a 5 s headway is not drawn as 4 s), up to a
  // whole multiple of 1 s, and at most headway_max_scale_s; beyond that values are marked.
  max_headway = std::ceil(max_headway - 1e-9);
  const Panel panels[4] = {{"headway s", 0.0, max_headway, opt.danger_headway_s},
                           {"1/TTC /s", -max_ittc / 2, max_ittc, opt.danger_inverse_ttc_per_s},
                           {"pedal", 0.0, 1.0, std::nan("")},
                           {"haptic N", 0.0, max_force, std::nan("")}};
  const float plot_x = static_cast<float>(x + kLeftMarginPx);
  const float plot_w = static_cast<float>(opt.width_px - kLeftMarginPx - kRightMarginPx);
  const float ph = static_cast<float>(opt.panel_height_px);
  Frame frames[4];
  for (int i = 0; i < 4; ++i) {
    const float py = static_cast<float>(y + kTopMarginPx + i * (opt.panel_height_px + kPanelGapPx));
    frames[i] = {plot_x, py, plot_w, ph, t0, t1, panels[i].lo, panels[i].hi};
    draw_panel(r, frames[i], panels[i], recs);
  }
  plot_series(r, frames[0], recs, [](const car::StepRecord& s) { return s.headway_s; }, kHeadway);
  plot_series(r, frames[1], recs, [](const car::StepRecord& s) { return s.inverse_ttc_per_s; }, kInverseTtc);
  plot_series(r, frames[2], recs, [](const car::StepRecord& s) { return s.brake_pedal; }, kBrake);
  plot_series(r, frames[2], recs, [](const car::StepRecord& s) { return s.pedal_position; }, kPedal);
  plot_series(r, frames[3], recs, [](const car::StepRecord& s) { return s.haptic_force_N; }, kHaptic);
  r.text(plot_x + plot_w - 150, frames[2].y + 12, "gas", kFontPx, kPedal);
  r.text(plot_x + plot_w - 120, frames[2].y + 12, "brake", kFontPx, kBrake);
  r.text(plot_x + plot_w - 76, frames[0].y + 12, "eyes off", kFontPx, {200, 140, 0});

  const Frame& last = frames[3];
  const double tstep = nice_step(t1 - t0, std::max(2, static_cast<int>(plot_w / 90)));
  for (double t : tick_values(t0, t1, tstep)) {
    const float xx = std::round(last.px(t));
    r.rect(xx, last.y + last.h + 1, 1, 4, kAxis);
    const std::string label = tick_label(t, std::max(0.1, tstep));
    r.text(xx - static_cast<float>(r.text_width(label, kFontPx)) / 2, last.y + last.h + 16, label, kFontPx, kLabel);
  }
  r.text(static_cast<float>(x) + 4, last.y + last.h + 16, "time s", kFontPx, kLabel);
}

Image render_time_series(Renderer& r, std::span<const car::StepRecord> recs, const TimeSeriesOptions& opt) {
  const int h = time_series_height_px(opt);
  if (r.width_px() != opt.width_px || r.height_px() != h) r.resize(opt.width_px, h);
  r.begin_frame(kBackground);
  const double t0 = recs.empty() ? 0.0 : recs.front().time_s;
  const double t1 = recs.empty() ? 1.0 : recs.back().time_s;
  draw_time_series(r, recs, t0, t1, 0, 0, opt);
  return r.finish();
}

}  // namespace satsim::render
