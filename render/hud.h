#pragma once
// The heads-up display over a car-following snapshot: time, speeds, headway,
// inverse TTC against its danger threshold, pedal and brake bars, haptic force,
// driver attention and the learner's state bin. Layout scales with picture height
// (designed at 640x360), but no smaller than 11 px text (pictures under ~305 px high, such
// as filmstrip thumbnails, keep a readable HUD), and is exposed so tests can find each
// element's pixels.

#include "render/car_scene.h"
#include "render/renderer.h"
#include "sim/car/step_record.h"

namespace satsim::render {

struct PixelRect {
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
};

struct HudLayout {
  int font_px = 14;
  PixelRect text_panel;   // time, speeds, headway, 1/TTC, state
  PixelRect bar_panel;    // the four bars below
  PixelRect pedal_bar;    // gas pedal 0..1: filled from the left, round(position * w) pixels
  PixelRect brake_bar;    // brake pedal 0..1, filled the same way
  PixelRect haptic_bar;   // haptic force 0..max_haptic_force_N
  PixelRect ittc_bar;     // inverse TTC 0..2 x danger threshold, with a tick at the threshold
  PixelRect eyes_box;     // filled with kHudEyesOff while the driver looks away
  PixelRect danger_box;   // filled with kHudDanger while headway < danger_headway_s
  PixelRect collision_box;
};

inline constexpr Rgba8 kHudBarBackground{40, 40, 44};
inline constexpr Rgba8 kHudPedalFill{70, 200, 95};
inline constexpr Rgba8 kHudBrakeFill{235, 70, 60};
inline constexpr Rgba8 kHudHapticFill{255, 128, 0};
inline constexpr Rgba8 kHudIttcSafe{110, 170, 240};
inline constexpr Rgba8 kHudIttcDanger{235, 50, 50};
inline constexpr Rgba8 kHudEyesOff{255, 196, 0};
inline constexpr Rgba8 kHudDanger{215, 30, 30};
inline constexpr Rgba8 kHudCollision{150, 0, 140};

HudLayout hud_layout(int width_px, int height_px);

// Filled length in pixels of a bar of `bar_w_px` showing value in 0..full_scale (clamped).
int bar_fill_px(double value, double full_scale, int bar_w_px);

// Queues the HUD for `rec` on the current frame.
void draw_hud(Renderer& renderer, const car::StepRecord& rec, const SceneOptions& opt);

}  // namespace satsim::render
