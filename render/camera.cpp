#include "render/camera.h"

#include <cmath>

namespace satsim::render {

Vec3 normalize(const Vec3& a) {
  const float n = std::sqrt(a.dot(a));
  return n > 0.0f ? Vec3(a * (1.0f / n)) : a;
}

Mat4 look_at(const Vec3& eye, const Vec3& target, const Vec3& up) {
  const Vec3 f = normalize(target - eye);
  const Vec3 s = normalize(f.cross(up));
  const Vec3 u = s.cross(f);
  Mat4 r;
  r << s.x(), s.y(), s.z(), -s.dot(eye),  //
      u.x(), u.y(), u.z(), -u.dot(eye),   //
      -f.x(), -f.y(), -f.z(), f.dot(eye),  //
      0, 0, 0, 1;
  return r;
}

Mat4 perspective(float fovy_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(fovy_rad / 2.0f);
  Mat4 r;
  r << t / aspect, 0, 0, 0,  //
      0, t, 0, 0,            //
      0, 0, (far_m + near_m) / (near_m - far_m), 2.0f * far_m * near_m / (near_m - far_m),  //
      0, 0, -1, 0;
  return r;
}

std::optional<Vec2> project_to_pixel(const Mat4& vp, const Vec3& p, int width_px, int height_px) {
  const Eigen::Vector4f clip = vp * p.homogeneous();
  if (clip.w() <= 0.0f) return std::nullopt;
  const float ndc_x = clip.x() / clip.w();
  const float ndc_y = clip.y() / clip.w();
  return Vec2{(ndc_x * 0.5f + 0.5f) * static_cast<float>(width_px),
              (0.5f - ndc_y * 0.5f) * static_cast<float>(height_px)};
}

}  // namespace satsim::render
