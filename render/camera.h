#pragma once
// Camera maths shared by the renderer and the tests, in Eigen's float types: a column-major
// 4x4 matrix is what OpenGL takes (Mat4::data()), so a test projects a point exactly as the
// GPU does. World axes follow the simulator: X forward along the road, Y left, Z up.

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace satsim::render {

// A position on the picture in pixels (x right, y down): plain data for 2D drawing.
struct Vec2 {
  float x = 0.0f;
  float y = 0.0f;
};

using Vec3 = Eigen::Vector3f;
using Mat4 = Eigen::Matrix4f;  // column-major, Eigen's default and OpenGL's

// a / |a| (a itself when it is 0), scaled by the reciprocal as the shaders do.
Vec3 normalize(const Vec3& a);

// Right-handed view matrix looking from `eye` at `target`; `up` must not be parallel to the view.
Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up);

// OpenGL perspective projection; fovy in radians, depth range near_m..far_m (> 0).
Mat4 perspective(float fovy_rad, float aspect, float near_m, float far_m);

// Pixel position (x right, y down from the top-left corner, pixel centres at +0.5) of a
// world point under `view_proj` for a width_px x height_px viewport; nullopt behind the camera.
std::optional<Vec2> project_to_pixel(const Mat4& view_proj, const Vec3& world, int width_px, int height_px);

}  // namespace satsim::render
