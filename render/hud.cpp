#include "render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace satsim::render {
namespace {

constexpr Rgba8 kPanel{0, 0, 0, 150};
constexpr Rgba8 kText{240, 240, 240};
constexpr Rgba8 kTextDim{190, 190, 190};
constexpr Rgba8 kTextAlarm{255, 110, 100};
constexpr Rgba8 kBlack{10, 10, 10};

int scaled(double px, double scale) { return static_cast<int>(std::lround(px * scale)); }

std::string format(const char* fmt, double a) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), fmt, a);
  return buf;
}

std::string format2(const char* fmt, double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), fmt, a, b);
  return buf;
}

const char* action_name(int action) {
  switch (action) {
    case 0:
      return "none";
    case 1:
      return "small";
    case 2:
      return "large";
    default:
      return "?";
  }
}

void fill(Renderer& r, const PixelRect& rc, Rgba8 c) {
  r.rect(static_cast<float>(rc.x), static_cast<float>(rc.y), static_cast<float>(rc.w), static_cast<float>(rc.h), c);
}

// A labelled bar: label left of it, value text right of it.
void bar(Renderer& r, const HudLayout& l, const PixelRect& rc, const std::string& label, const std::string& value,
         int fill_px, Rgba8 c) {
  fill(r, rc, kHudBarBackground);
  fill(r, {rc.x, rc.y, fill_px, rc.h}, c);
  const float baseline = static_cast<float>(rc.y + rc.h / 2) + static_cast<float>(l.font_px) * 0.36f;
  r.text(static_cast<float>(l.bar_panel.x + l.font_px / 2), baseline, label, l.font_px, kText);
  r.text(static_cast<float>(rc.x + rc.w + l.font_px / 2), baseline, value, l.font_px, kText);
}

// A box with centred text, used for the alarms.
void banner(Renderer& r, const HudLayout& l, const PixelRect& rc, Rgba8 c, const char* label, Rgba8 text_color) {
  fill(r, rc, c);
  const int size = l.font_px + 1;
  const float w = static_cast<float>(r.text_width(label, size));
  r.text(static_cast<float>(rc.x) + (static_cast<float>(rc.w) - w) / 2,
         static_cast<float>(rc.y + rc.h / 2) + static_cast<float>(size) * 0.36f, label, size, text_color);
}

}  // namespace

// Below this scale (pictures under about 305 px high, like filmstrip thumbnails) the HUD
// stops shrinking: its text stays 11 px and readable, and the HUD covers more of the scene.
constexpr double kMinHudScale = 11.0 / 13.0;

HudLayout hud_layout(int width_px, int height_px) {
  const double s = std::max(static_cast<double>(height_px) / 360.0, kMinHudScale);
  HudLayout l;
  l.font_px = std::max(8, scaled(13, s));
  const int pad = scaled(8, s);
  l.text_panel = {pad, pad, scaled(304, s), scaled(98, s)};
  const int row_h = scaled(17, s);
  l.bar_panel = {pad, height_px - pad - 4 * row_h - scaled(8, s), scaled(262, s), 4 * row_h + scaled(8, s)};
  const int bar_x = l.bar_panel.x + scaled(52, s), bar_w = scaled(130, s), bar_h = scaled(10, s);
  const int first_row = l.bar_panel.y + scaled(4, s) + (row_h - bar_h) / 2;
  l.pedal_bar = {bar_x, first_row, bar_w, bar_h};
  l.brake_bar = {bar_x, first_row + row_h, bar_w, bar_h};
  l.haptic_bar = {bar_x, first_row + 2 * row_h, bar_w, bar_h};
  l.ittc_bar = {bar_x, first_row + 3 * row_h, bar_w, bar_h};
  const int box_w = scaled(176, s), box_h = scaled(28, s);
  l.eyes_box = {width_px - pad - box_w, pad, box_w, box_h};
  l.danger_box = {width_px - pad - box_w, pad + box_h + scaled(6, s), box_w, box_h};
  l.collision_box = {width_px - pad - box_w, pad + 2 * (box_h + scaled(6, s)), box_w, box_h};
  return l;
}

int bar_fill_px(double value, double full_scale, int bar_w_px) {
  if (!(full_scale > 0.0) || !std::isfinite(value)) return 0;
  const double frac = std::clamp(value / full_scale, 0.0, 1.0);
  return static_cast<int>(std::lround(frac * bar_w_px));
}

void draw_hud(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt) {
  const HudLayout l = hud_layout(opt.width_px, opt.height_px);
  const float line_h = static_cast<float>(l.text_panel.h) / 5.0f;
  fill(r, l.text_panel, kPanel);
  const float tx = static_cast<float>(l.text_panel.x + l.font_px / 2);
  float ty = static_cast<float>(l.text_panel.y) + line_h * 0.5f + static_cast<float>(l.font_px) * 0.36f;
  const bool danger = rec.headway_s < opt.danger_headway_s;
  const bool closing_fast = rec.inverse_ttc_per_s > opt.danger_inverse_ttc_per_s;
  r.text(tx, ty, format("t %.2f s", rec.time_s), l.font_px, kText, FontFace::mono);
  r.text(tx + static_cast<float>(l.font_px) * 8.5f, ty,
         "state " + std::to_string(rec.state_bin) + " (h " + std::to_string(rec.headway_bin) + ", 1/TTC " +
             std::to_string(rec.inverse_ttc_bin) + ")",
         l.font_px, kText, FontFace::mono);
  ty += line_h;
  r.text(tx, ty, format2("ego %5.1f m/s  lead %5.1f m/s", rec.ego_speed_mps, rec.lead_speed_mps), l.font_px, kText,
         FontFace::mono);
  ty += line_h;
  r.text(tx, ty, format2("gap %6.1f m  headway %5.2f s", rec.gap_m, rec.headway_s), l.font_px,
         danger ? kTextAlarm : kText, FontFace::mono);
  ty += line_h;
  r.text(tx, ty, format2("1/TTC %6.3f /s  danger > %.2f", rec.inverse_ttc_per_s, opt.danger_inverse_ttc_per_s),
         l.font_px, closing_fast ? kTextAlarm : kText, FontFace::mono);
  ty += line_h;
  r.text(tx, ty,
         std::string("haptic action ") + action_name(rec.action) + format("  reward %.2f", rec.reward),
         l.font_px, kTextDim, FontFace::mono);

  fill(r, l.bar_panel, kPanel);
  bar(r, l, l.pedal_bar, "gas", format("%.2f", rec.pedal_position), bar_fill_px(rec.pedal_position, 1.0, l.pedal_bar.w),
      kHudPedalFill);
  bar(r, l, l.brake_bar, "brake", format("%.2f", rec.brake_pedal), bar_fill_px(rec.brake_pedal, 1.0, l.brake_bar.w),
      kHudBrakeFill);
  bar(r, l, l.haptic_bar, "haptic", format("%.1f N", rec.haptic_force_N),
      bar_fill_px(rec.haptic_force_N, opt.max_haptic_force_N, l.haptic_bar.w), kHudHapticFill);
  bar(r, l, l.ittc_bar, "1/TTC", format("%.3f /s", rec.inverse_ttc_per_s),
      bar_fill_px(rec.inverse_ttc_per_s, 2.0 * opt.danger_inverse_ttc_per_s, l.ittc_bar.w),
      closing_fast ? kHudIttcDanger : kHudIttcSafe);
  const PixelRect tick{l.ittc_bar.x + l.ittc_bar.w / 2 - 1, l.ittc_bar.y - 2, 2, l.ittc_bar.h + 4};
  fill(r, tick, {255, 255, 255});

  if (rec.eyes_on_road == 0) {
    banner(r, l, l.eyes_box, kHudEyesOff, "EYES OFF ROAD", kBlack);
  } else {
    // Attention on the road is the normal case: a quiet label, not a banner.
    const int w = r.text_width("eyes on road", l.font_px) + l.font_px;
    const PixelRect quiet{l.eyes_box.x + l.eyes_box.w - w, l.eyes_box.y, w, l.font_px + l.font_px / 2 + 4};
    fill(r, quiet, kPanel);
    r.text(static_cast<float>(quiet.x + l.font_px / 2), static_cast<float>(quiet.y + l.font_px + 1), "eyes on road",
           l.font_px, kTextDim);
  }
  if (danger) banner(r, l, l.danger_box, kHudDanger, "IMMINENT DANGER", {255, 255, 255});
  if (rec.collision != 0) banner(r, l, l.collision_box, kHudCollision, "COLLISION", {255, 255, 255});
}

}  // namespace satsim::render
