#include "render/hud.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

int count_in_row(const Image& im, int y, int x0, int x1, Rgba8 c) {
  int n = 0;
  for (int x = x0; x < x1; ++x) n += im.at(x, y) == c;
  return n;
}

int count_in_rect(const Image& im, const PixelRect& rc, Rgba8 c) {
  int n = 0;
  for (int y = rc.y; y < rc.y + rc.h; ++y) n += count_in_row(im, y, rc.x, rc.x + rc.w, c);
  return n;
}

TEST(Hud, BarFillIsRoundedAndClamped) {
  EXPECT_EQ(bar_fill_px(0.42, 1.0, 150), 63);
  EXPECT_EQ(bar_fill_px(0.5, 1.0, 151), 76);  // 75.5 rounds away from zero
  EXPECT_EQ(bar_fill_px(-0.2, 1.0, 150), 0);
  EXPECT_EQ(bar_fill_px(1.7, 1.0, 150), 150);
  EXPECT_EQ(bar_fill_px(12.0, 30.0, 150), 60);
}

TEST(Hud, PedalBarIsAsLongAsThePedalPosition) {
  SceneOptions opt;
  Renderer r(opt.width_px, opt.height_px);
  const HudLayout l = hud_layout(opt.width_px, opt.height_px);
  ASSERT_EQ(l.pedal_bar.w, 130);
  car::StepRecord rec = test::sample_record();
  for (double pedal : {0.0, 0.42, 0.8, 1.0}) {
    rec.pedal_position = pedal;
    const Image im = render_snapshot(r, rec, opt);
    const int row = l.pedal_bar.y + l.pedal_bar.h / 2;
    const int filled = count_in_row(im, row, l.pedal_bar.x - 5, l.pedal_bar.x + l.pedal_bar.w + 5, kHudPedalFill);
    EXPECT_EQ(filled, static_cast<int>(std::lround(pedal * 130))) << "pedal " << pedal;
    EXPECT_EQ(count_in_row(im, row, l.pedal_bar.x, l.pedal_bar.x + l.pedal_bar.w, kHudBarBackground), 130 - filled);
    // Filled from the left edge.
    if (filled > 0) {
      EXPECT_EQ(im.at(l.pedal_bar.x, row), kHudPedalFill);
      EXPECT_EQ(im.at(l.pedal_bar.x + filled - 1, row), kHudPedalFill);
    }
    EXPECT_EQ(count_in_rect(im, l.pedal_bar, kHudPedalFill), filled * l.pedal_bar.h);
  }
}

TEST(Hud, HapticBarUsesTheFullScaleForce) {
  SceneOptions opt;
  opt.max_haptic_force_N = 20.0;
  Renderer r(opt.width_px, opt.height_px);
  const HudLayout l = hud_layout(opt.width_px, opt.height_px);
  car::StepRecord rec = test::sample_record();  // 12 N
  const Image im = render_snapshot(r, rec, opt);
  EXPECT_EQ(count_in_row(im, l.haptic_bar.y + l.haptic_bar.h / 2, l.haptic_bar.x, l.haptic_bar.x + l.haptic_bar.w,
                         kHudHapticFill),
            78);  // 12 / 20 of 130 px
}

TEST(Hud, EyesOffIndicatorPresentOnlyWhileLookingAway) {
  SceneOptions opt;
  Renderer r(opt.width_px, opt.height_px);
  const HudLayout l = hud_layout(opt.width_px, opt.height_px);
  car::StepRecord rec = test::sample_record();
  rec.eyes_on_road = 0;
  const Image off = render_snapshot(r, rec, opt);
  EXPECT_EQ(off.at(l.eyes_box.x + 3, l.eyes_box.y + l.eyes_box.h / 2), kHudEyesOff);
  EXPECT_GT(count_in_rect(off, l.eyes_box, kHudEyesOff), l.eyes_box.w * l.eyes_box.h * 7 / 10);
  rec.eyes_on_road = 1;
  const Image on = render_snapshot(r, rec, opt);
  EXPECT_EQ(count_in_rect(on, {0, 0, on.width_px, on.height_px}, kHudEyesOff), 0);
}

TEST(Hud, DangerAndCollisionBannersFollowTheRecord) {
  SceneOptions opt;
  Renderer r(opt.width_px, opt.height_px);
  const HudLayout l = hud_layout(opt.width_px, opt.height_px);
  car::StepRecord rec = test::sample_record();
  rec.headway_s = 1.0;
  const Image calm = render_snapshot(r, rec, opt);
  EXPECT_EQ(count_in_rect(calm, l.danger_box, kHudDanger), 0);
  EXPECT_EQ(count_in_rect(calm, l.collision_box, kHudCollision), 0);
  rec.headway_s = 0.69;
  rec.collision = 1;
  const Image alarm = render_snapshot(r, rec, opt);
  EXPECT_EQ(alarm.at(l.danger_box.x + 3, l.danger_box.y + 3), kHudDanger);
  EXPECT_EQ(alarm.at(l.collision_box.x + 3, l.collision_box.y + 3), kHudCollision);
}

TEST(Hud, LayoutScalesWithHeight) {
  const HudLayout small = hud_layout(640, 360), big = hud_layout(1280, 720);
  EXPECT_EQ(big.pedal_bar.w, 2 * small.pedal_bar.w);
  EXPECT_EQ(big.font_px, 2 * small.font_px);
  EXPECT_EQ(big.eyes_box.x + big.eyes_box.w, 1280 - 16);
}

}  // namespace
}  // namespace satsim::render

namespace satsim::render {
namespace {

TEST(Hud, TextStaysReadableInThumbnails) {
  // A filmstrip thumbnail (426 x 240) keeps 11 px text instead of shrinking to 9 px.
  EXPECT_EQ(hud_layout(426, 240).font_px, 11);
  EXPECT_EQ(hud_layout(640, 360).font_px, 13);
  // ... and its HUD still fits across the thumbnail: text panel left of the alarm boxes.
  const HudLayout l = hud_layout(426, 240);
  EXPECT_LE(l.text_panel.x + l.text_panel.w, l.eyes_box.x);
}

}  // namespace
}  // namespace satsim::render
