#include "render/car_scene.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/golden.h"
#include "tests/render/test_scenes.h"

namespace satsim::render {
namespace {

// Lambert shading scales a colour by one factor in [ambient, 1]; true when `px` is such a scaling of `c`.
bool is_shade_of(Rgba8 px, Rgba8 c, float min_k = 0.35f) {
  const float k = static_cast<float>(px.b) / static_cast<float>(c.b);
  if (k < min_k || k > 1.01f) return false;
  return std::abs(static_cast<float>(px.r) - k * c.r) <= 3.0f && std::abs(static_cast<float>(px.g) - k * c.g) <= 3.0f;
}

Rgba8 pixel_at(const Image& im, Vec2 p) {
  return im.at(static_cast<int>(std::floor(p.x)), static_cast<int>(std::floor(p.y)));
}

class CarCamera : public ::testing::TestWithParam<CameraKind> {};

TEST_P(CarCamera, EgoAndLeadCentresProjectOntoTheirColours) {
  SceneOptions opt;
  opt.camera = GetParam();
  opt.show_hud = false;
  const car::StepRecord rec = test::sample_record();
  Renderer r(opt.width_px, opt.height_px);
  const Image im = render_snapshot(r, rec, opt);
  const Mat4 vp = scene_camera(rec, opt);
  const auto ego = project_to_pixel(vp, ego_center_m(rec, opt), opt.width_px, opt.height_px);
  const auto lead = project_to_pixel(vp, lead_center_m(rec, opt), opt.width_px, opt.height_px);
  ASSERT_TRUE(ego && lead);
  ASSERT_GE(ego->x, 0.0f);
  ASSERT_LT(ego->x, 640.0f);
  ASSERT_GE(ego->y, 0.0f);
  ASSERT_LT(ego->y, 360.0f);
  const Rgba8 e = pixel_at(im, *ego), l = pixel_at(im, *lead);
  EXPECT_TRUE(is_shade_of(e, opt.ego_color)) << int(e.r) << "," << int(e.g) << "," << int(e.b);
  EXPECT_FALSE(is_shade_of(e, opt.lead_color));
  EXPECT_TRUE(is_shade_of(l, opt.lead_color)) << int(l.r) << "," << int(l.g) << "," << int(l.b);
  // The lead is ahead: to the right in side and top views, higher up the picture in the chase view.
  if (opt.camera == CameraKind::chase) {
    EXPECT_LT(lead->y, ego->y);
  } else {
    EXPECT_GT(lead->x, ego->x + 100.0f);
  }
}

INSTANTIATE_TEST_SUITE_P(AllCameras, CarCamera,
                         ::testing::Values(CameraKind::chase, CameraKind::side, CameraKind::top));

TEST(CarScene, CameraNamesAreTheScenariosAndTheCommandLines) {
  EXPECT_EQ(camera_kind("chase"), CameraKind::chase);
  EXPECT_EQ(camera_kind("side"), CameraKind::side);
  EXPECT_EQ(camera_kind("top"), CameraKind::top);
  EXPECT_EQ(camera_kind("Top"), std::nullopt);
  EXPECT_EQ(camera_kind(""), std::nullopt);
}

TEST(CarScene, DistancePostsScrollWithTheEgoPosition) {
  SceneOptions opt;
  opt.camera = CameraKind::top;
  opt.show_hud = false;
  car::StepRecord rec = test::sample_record();  // ego at 1234 m: the post at 1250 m is 16 m ahead
  Renderer r(opt.width_px, opt.height_px);
  const float post_y = static_cast<float>(-opt.lane_width_m / 2) - 1.2f;
  auto post_pixel = [&](const car::StepRecord& at, double post_world_m) {
    return project_to_pixel(scene_camera(at, opt), {static_cast<float>(post_world_m - at.ego_position_m), post_y, 1.1f},
                            opt.width_px, opt.height_px);
  };
  auto white = [](Rgba8 c) { return c.r > 180 && c.g > 180 && c.b > 180; };
  auto show = [](Rgba8 c) { return std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b); };
  const Image before = render_snapshot(r, rec, opt);
  const auto p_before = post_pixel(rec, 1250.0);
  ASSERT_TRUE(p_before);
  EXPECT_TRUE(white(pixel_at(before, *p_before))) << show(pixel_at(before, *p_before)) << " at " << p_before->x << "," << p_before->y;  // the post's white top, seen from above

  car::StepRecord moved = rec;
  moved.ego_position_m += 10.0;
  moved.lead_position_m += 10.0;
  const Image after = render_snapshot(r, moved, opt);
  const auto p_after = post_pixel(moved, 1250.0);
  ASSERT_TRUE(p_after);
  EXPECT_LT(p_after->x, p_before->x - 100.0f);  // same post, 10 m further back in the picture
  EXPECT_TRUE(white(pixel_at(after, *p_after))) << show(pixel_at(after, *p_after));
  EXPECT_FALSE(white(pixel_at(after, *p_before)));
}

TEST(CarScene, BrakeLightsLightWhenBrakingOrDecelerating) {
  SceneOptions opt;
  opt.show_hud = false;
  car::StepRecord rec = test::sample_record();
  rec.brake_pedal = 0.0;
  rec.ego_accel_mps2 = 0.0;
  EXPECT_FALSE(ego_braking(rec, opt));
  EXPECT_TRUE(lead_braking(rec, opt));  // lead at -2 m/s^2
  Renderer r(opt.width_px, opt.height_px);
  const Vec3 light{static_cast<float>(-opt.ego_length_m) - 0.05f, static_cast<float>(opt.car_width_m / 2) - 0.25f, 0.72f};
  const auto p = project_to_pixel(scene_camera(rec, opt), light, opt.width_px, opt.height_px);
  ASSERT_TRUE(p);
  const Image off = render_snapshot(r, rec, opt);
  EXPECT_NE(pixel_at(off, *p), (Rgba8{255, 40, 30, 255}));
  rec.brake_pedal = 0.3;
  EXPECT_TRUE(ego_braking(rec, opt));
  const Image on = render_snapshot(r, rec, opt);
  EXPECT_EQ(pixel_at(on, *p), (Rgba8{255, 40, 30, 255}));
  rec.brake_pedal = 0.0;
  rec.ego_accel_mps2 = -1.0;
  EXPECT_TRUE(ego_braking(rec, opt));
}

TEST(CarScene, ChaseSnapshotMatchesGolden) {
  SceneOptions opt;
  Renderer r(opt.width_px, opt.height_px);
  const Image im = render_snapshot(r, test::sample_record(), opt);
  const test::GoldenResult g = test::compare_golden(im, "car_chase_640x360.png");
  EXPECT_TRUE(g.ok) << g.message;
}

TEST(CarScene, SideSnapshotMatchesGolden) {
  SceneOptions opt;
  opt.camera = CameraKind::side;
  opt.width_px = 480;
  opt.height_px = 270;
  car::StepRecord rec = test::sample_record();
  rec.eyes_on_road = 1;
  rec.headway_s = 0.6;
  rec.collision = 1;
  rec.brake_pedal = 0.5;
  Renderer r(opt.width_px, opt.height_px);
  const test::GoldenResult g = test::compare_golden(render_snapshot(r, rec, opt), "car_side_480x270.png");
  EXPECT_TRUE(g.ok) << g.message;
}

}  // namespace
}  // namespace satsim::render
