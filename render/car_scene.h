#pragma once
// The car-following scene of one simulation step: road, lane markings, distance
// posts (which scroll with the ego car, so motion shows), both cars, and the HUD.
//
// Scene coordinates are metres with X along the road, Y to the left, Z up, and the
// origin at the ego car's front bumper (ego_position_m); floats stay precise however
// far the cars have driven.

#include <optional>
#include <string_view>

#include "render/camera.h"
#include "render/image.h"
#include "render/renderer.h"
#include "sim/car/step_record.h"

namespace satsim::render {

enum class CameraKind { chase, side, top };

// The camera of a name as scenarios and `satsim render --camera` write it ("chase",
// "side", "top"); nullopt for any other text.
std::optional<CameraKind> camera_kind(std::string_view name);

struct SceneOptions {
  int width_px = 640;
  int height_px = 360;
  CameraKind camera = CameraKind::chase;
  double post_spacing_m = 50.0;       // distance posts every N m of road
  double lane_width_m = 3.7;
  double ego_length_m = 4.5;
  double lead_length_m = 4.5;
  double car_width_m = 1.8;
  Rgba8 ego_color{38, 92, 217};
  Rgba8 lead_color{204, 51, 38};
  double danger_headway_s = 0.7;           // the paper's "imminent danger" threshold
  double danger_inverse_ttc_per_s = 0.25;  // closing faster than 1/TTC = this is shown as danger
  double max_haptic_force_N = 30.0;        // full scale of the HUD's haptic bar
  double brake_light_decel_mps2 = 0.5;     // brake lights come on when decelerating harder than this
  bool show_hud = true;
};

// Scene-coordinate centre of each car's body (the box the camera tests aim at).
Vec3 ego_center_m(const car::StepRecord& rec, const SceneOptions& opt);
Vec3 lead_center_m(const car::StepRecord& rec, const SceneOptions& opt);

// Projection x view of the chosen camera for this step, for an opt.width_px x opt.height_px picture.
Mat4 scene_camera(const car::StepRecord& rec, const SceneOptions& opt);

// True when the car's brake lights are lit in this step.
bool ego_braking(const car::StepRecord& rec, const SceneOptions& opt);
bool lead_braking(const car::StepRecord& rec, const SceneOptions& opt);

// Queues the scene (and the HUD when opt.show_hud) on a frame already begun at opt's size.
void draw_car_scene(Renderer& renderer, const car::StepRecord& rec, const SceneOptions& opt);

// Resizes the renderer to opt's size if needed, draws one step and returns the picture.
Image render_snapshot(Renderer& renderer, const car::StepRecord& rec, const SceneOptions& opt);
// The same into `out`, reusing its storage (for frame loops).
void render_snapshot(Renderer& renderer, const car::StepRecord& rec, const SceneOptions& opt, Image& out);

}  // namespace satsim::render
