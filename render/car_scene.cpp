#include "render/car_scene.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/hud.h"

namespace satsim::render {
namespace {

constexpr float kPi = 3.14159265358979f;
constexpr Rgba8 kSky{150, 190, 235};
constexpr Rgba8 kGrass{96, 150, 80};
constexpr Rgba8 kAsphalt{78, 80, 84};
constexpr Rgba8 kMarking{235, 235, 225};
constexpr Rgba8 kTyre{28, 28, 30};
constexpr Rgba8 kGlass{45, 60, 80};
constexpr Rgba8 kBrakeLit{255, 40, 30};
constexpr Rgba8 kBrakeOff{100, 20, 18};
constexpr Rgba8 kPost{240, 240, 240};
constexpr Rgba8 kPostBand{20, 20, 20};
constexpr float kRoadBehindM = 150.0f;  // how much road is drawn behind and ahead of the ego car
constexpr float kRoadAheadM = 400.0f;
constexpr float kDashLengthM = 3.0f;
constexpr float kDashPeriodM = 12.0f;

float f(double v) { return static_cast<float>(v); }

float lead_front_m(const car::StepRecord& rec) { return f(rec.lead_position_m - rec.ego_position_m); }

// Body box in scene coordinates of a car whose front bumper is at x = front_m.
struct CarGeometry {
  float front_m;
  float length_m;
  float width_m;
};

constexpr float kBodyBottomM = 0.25f;
constexpr float kBodyTopM = 0.9f;
constexpr float kCabinTopM = 1.45f;
constexpr float kWheelRadiusM = 0.32f;

Vec3 body_center(const CarGeometry& g) {
  return {g.front_m - g.length_m / 2, 0.0f, (kBodyBottomM + kBodyTopM) / 2};
}

void draw_car(Renderer& r, const CarGeometry& g, Rgba8 body, bool braking) {
  const float rear = g.front_m - g.length_m;
  const float half_w = g.width_m / 2;
  r.box({body_center(g), {g.length_m / 2, half_w, (kBodyTopM - kBodyBottomM) / 2}, body});
  // Cabin in body colour, with glass bands just proud of its sides and its ends.
  const float cabin_rear = rear + 0.25f * g.length_m, cabin_front = g.front_m - 0.3f * g.length_m;
  const Vec3 cabin_c{(cabin_rear + cabin_front) / 2, 0.0f, (kBodyTopM + kCabinTopM) / 2};
  const Vec3 cabin_h{(cabin_front - cabin_rear) / 2, half_w - 0.1f, (kCabinTopM - kBodyTopM) / 2};
  r.box({cabin_c, cabin_h, body});
  r.box({{cabin_c.x(), 0.0f, cabin_c.z() + 0.03f}, {cabin_h.x() - 0.12f, cabin_h.y() + 0.01f, cabin_h.z() - 0.12f}, kGlass});
  r.box({{cabin_c.x(), 0.0f, cabin_c.z() + 0.03f}, {cabin_h.x() + 0.01f, cabin_h.y() - 0.12f, cabin_h.z() - 0.12f}, kGlass});
  for (float wx : {g.front_m - 0.85f, rear + 0.85f}) {
    for (float side : {-1.0f, 1.0f}) {
      r.box({{wx, side * (half_w - 0.12f), kWheelRadiusM}, {kWheelRadiusM, 0.13f, kWheelRadiusM}, kTyre});
    }
  }
  for (float side : {-1.0f, 1.0f}) {
    r.box({{rear - 0.02f, side * (half_w - 0.25f), 0.72f}, {0.03f, 0.17f, 0.07f}, braking ? kBrakeLit : kBrakeOff,
           braking});
  }
}

void ground_quad(Renderer& r, float x0, float x1, float y0, float y1, float z, Rgba8 c) {
  r.quad({x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}, c);
}

// World position of the first multiple of `period` at or after `world_x`.
double next_multiple(double world_x, double period) { return std::ceil(world_x / period) * period; }

void draw_road(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt) {
  const float lane = f(opt.lane_width_m);
  const float right_edge = -lane / 2, left_edge = lane * 1.5f;
  ground_quad(r, -kRoadBehindM * 4, kRoadAheadM * 2, -400.0f, 400.0f, -0.02f, kGrass);
  ground_quad(r, -kRoadBehindM, kRoadAheadM, right_edge - 0.5f, left_edge + 0.5f, 0.0f, kAsphalt);
  ground_quad(r, -kRoadBehindM, kRoadAheadM, right_edge + 0.1f, right_edge + 0.25f, 0.02f, kMarking);
  ground_quad(r, -kRoadBehindM, kRoadAheadM, left_edge - 0.25f, left_edge - 0.1f, 0.02f, kMarking);
  // Dashes and posts sit at fixed road positions, so they scroll past as the ego car drives.
  const double ego = rec.ego_position_m;
  for (double wx = next_multiple(ego - kRoadBehindM, kDashPeriodM); wx < ego + kRoadAheadM; wx += kDashPeriodM) {
    const float x = f(wx - ego);
    ground_quad(r, x, x + kDashLengthM, lane / 2 - 0.075f, lane / 2 + 0.075f, 0.02f, kMarking);
  }
  if (opt.post_spacing_m <= 0.0) return;
  const float post_y = right_edge - 1.2f;
  for (double wx = next_multiple(ego - kRoadBehindM, opt.post_spacing_m); wx < ego + kRoadAheadM;
       wx += opt.post_spacing_m) {
    const float x = f(wx - ego);
    r.box({{x, post_y, 0.55f}, {0.08f, 0.08f, 0.55f}, kPost});
    r.box({{x, post_y, 0.95f}, {0.085f, 0.085f, 0.08f}, kPostBand});
  }
}

struct PixelBox {
  float x0, y0, x1, y1;
};

bool overlaps(const PixelBox& a, const PixelBox& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}

// Distance labels above the posts, in the overlay so they stay legible.
void draw_post_labels(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt, const Mat4& vp) {
  if (opt.post_spacing_m <= 0.0) return;
  const float post_y = f(-opt.lane_width_m / 2) - 1.2f;
  const double ego = rec.ego_position_m;
  const int size = std::max(9, static_cast<int>(std::lround(11.0 * opt.height_px / 360.0)));
  // Far posts crowd at the horizon; only the near ones are labelled.
  const double first = next_multiple(ego - 40.0, opt.post_spacing_m);
  std::vector<PixelBox> drawn;
  for (double wx = first; wx < ego + 120.0; wx += opt.post_spacing_m) {
    // Anchored a metre off the road beside the post, so a view from above does not hide the post.
    const auto p = project_to_pixel(vp, {f(wx - ego), post_y - 1.0f, 1.35f}, opt.width_px, opt.height_px);
    if (!p || p->x < 0 || p->x > static_cast<float>(opt.width_px) || p->y < 0 ||
        p->y > static_cast<float>(opt.height_px)) {
      continue;
    }
    const std::string label = std::to_string(static_cast<long long>(std::llround(wx))) + " m";
    const float w = static_cast<float>(r.text_width(label, size));
    const PixelBox box{p->x - w / 2 - 2, p->y - static_cast<float>(size) - 2, p->x + w / 2 + 2, p->y + 4};
    if (std::any_of(drawn.begin(), drawn.end(), [&](const PixelBox& b) { return overlaps(b, box); })) continue;
    drawn.push_back(box);
    r.text(p->x - w / 2, p->y, label, size, {255, 255, 255, 230});
  }
}

}  // namespace

std::optional<CameraKind> camera_kind(std::string_view name) {
  if (name == "chase") return CameraKind::chase;
  if (name == "side") return CameraKind::side;
  if (name == "top") return CameraKind::top;
  return std::nullopt;
}

Vec3 ego_center_m(const car::StepRecord&, const SceneOptions& opt) {
  return body_center({0.0f, f(opt.ego_length_m), f(opt.car_width_m)});
}

Vec3 lead_center_m(const car::StepRecord& rec, const SceneOptions& opt) {
  return body_center({lead_front_m(rec), f(opt.lead_length_m), f(opt.car_width_m)});
}

Mat4 scene_camera(const car::StepRecord& rec, const SceneOptions& opt) {
  const float aspect = static_cast<float>(opt.width_px) / static_cast<float>(opt.height_px);
  const Vec3 ego = ego_center_m(rec, opt);
  const Vec3 lead = lead_center_m(rec, opt);
  // Side and top views frame both cars; beyond 150 m apart they are framed around the ego car.
  const float span = std::clamp(lead.x() - ego.x() + f(opt.lead_length_m + opt.ego_length_m) / 2 + 6.0f, 12.0f, 150.0f);
  const float mid_x = std::min(ego.x() + (lead.x() - ego.x()) / 2, ego.x() + 70.0f);
  const float fovy = 40.0f * kPi / 180.0f;
  const float half_w_tan = std::tan(fovy / 2) * aspect;
  switch (opt.camera) {
    case CameraKind::side: {
      const float d = span / 2 / half_w_tan;
      return perspective(fovy, aspect, 0.5f, 2000.0f) *
             look_at({mid_x, -d, 1.5f + 0.3f * d}, {mid_x, 0.0f, 0.8f}, {0, 0, 1});
    }
    case CameraKind::top: {
      const float h = span / 2 / half_w_tan + 2.0f;
      return perspective(fovy, aspect, 0.5f, 2000.0f) * look_at({mid_x, 0.9f, h}, {mid_x, 0.9f, 0.0f}, {0, 1, 0});
    }
    case CameraKind::chase:
    default: {
      const float fov_chase = 40.0f * kPi / 180.0f;
      return perspective(fov_chase, aspect, 0.5f, 2000.0f) *
             look_at({ego.x() - 12.0f, 0.0f, 3.8f}, {ego.x() + 22.0f, 0.0f, 0.6f}, {0, 0, 1});
    }
  }
}

bool ego_braking(const car::StepRecord& rec, const SceneOptions& opt) {
  return rec.brake_pedal > 0.0 || rec.ego_accel_mps2 < -opt.brake_light_decel_mps2;
}

bool lead_braking(const car::StepRecord& rec, const SceneOptions& opt) {
  return rec.lead_accel_mps2 < -opt.brake_light_decel_mps2;
}

void draw_car_scene(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt) {
  const Mat4 vp = scene_camera(rec, opt);
  r.set_camera(vp);
  r.set_light({-0.45f, -0.55f, 0.75f}, 0.4f);
  draw_road(r, rec, opt);
  draw_car(r, {lead_front_m(rec), f(opt.lead_length_m), f(opt.car_width_m)}, opt.lead_color, lead_braking(rec, opt));
  draw_car(r, {0.0f, f(opt.ego_length_m), f(opt.car_width_m)}, opt.ego_color, ego_braking(rec, opt));
  draw_post_labels(r, rec, opt, vp);
  if (opt.show_hud) draw_hud(r, rec, opt);
}

Image render_snapshot(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt) {
  Image out;
  render_snapshot(r, rec, opt, out);
  return out;
}

void render_snapshot(Renderer& r, const car::StepRecord& rec, const SceneOptions& opt, Image& out) {
  if (r.width_px() != opt.width_px || r.height_px() != opt.height_px) r.resize(opt.width_px, opt.height_px);
  r.begin_frame(kSky);
  draw_car_scene(r, rec, opt);
  r.finish_into(out);
}

}  // namespace satsim::render
