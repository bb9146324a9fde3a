#pragma once
// Camera maths shared by the renderer and the tests: float column-major 4x4
// matrices as OpenGL takes them, so a test projects a point exactly as the GPU does.
// World axes follow the simulator: X forward along the road, Y left, Z up.

#include <array>
#include <optional>

namespace satsim::render {

struct Vec2 {
  float x = 0.0f;
  float y = 0.0f;
};

struct Vec3 {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
};

Vec3 operator+(Vec3 a, Vec3 b);
Vec3 operator-(Vec3 a, Vec3 b);
Vec3 operator*(Vec3 a, float s);
float dot(Vec3 a, Vec3 b);
Vec3 cross(Vec3 a, Vec3 b);
Vec3 normalize(Vec3 a);

// Column-major: m[col * 4 + row].
struct Mat4 {
  std::array<float, 16> m{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

Mat4 operator*(const Mat4& a, const Mat4& b);

// Right-handed view matrix looking from `eye` at `target`; `up` must not be parallel to the view.
Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up);

// OpenGL perspective projection; fovy in radians, depth range near_m..far_m (> 0).
Mat4 perspective(float fovy_rad, float aspect, float near_m, float far_m);

// Pixel position (x right, y down from the top-left corner, pixel centres at +0.5) of a
// world point under `view_proj` for a width_px x height_px viewport; nullopt behind the camera.
std::optional<Vec2> project_to_pixel(const Mat4& view_proj, Vec3 world, int width_px, int height_px);

}  // namespace satsim::render
