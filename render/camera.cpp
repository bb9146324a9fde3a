#include "render/camera.h"

#include <cmath>

namespace satsim::render {

Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator*(Vec3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
float dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalize(Vec3 a) {
  const float n = std::sqrt(dot(a, a));
  return n > 0.0f ? a * (1.0f / n) : a;
}

Mat4 operator*(const Mat4& a, const Mat4& b) {
  Mat4 r;
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k) s += a.m[k * 4 + row] * b.m[col * 4 + k];
      r.m[col * 4 + row] = s;
    }
  }
  return r;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalize(target - eye);
  const Vec3 s = normalize(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 r;
  r.m = {s.x, u.x, -f.x, 0, s.y, u.y, -f.y, 0, s.z, u.z, -f.z, 0, -dot(s, eye), -dot(u, eye), dot(f, eye), 1};
  return r;
}

Mat4 perspective(float fovy_rad, float aspect, float near_m, float far_m) {
  const float t = 1.0f / std::tan(fovy_rad / 2.0f);
  Mat4 r;
  r.m = {t / aspect, 0, 0, 0, 0, t, 0, 0, 0, 0, (far_m + near_m) / (near_m - far_m), -1,
         0, 0, 2.0f * far_m * near_m / (near_m - far_m), 0};
  return r;
}

std::optional<Vec2> project_to_pixel(const Mat4& vp, Vec3 p, int width_px, int height_px) {
  const auto& m = vp.m;
  const float cx = m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12];
  const float cy = m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13];
  const float cw = m[3] * p.x + m[7] * p.y + m[11] * p.z + m[15];
  if (cw <= 0.0f) return std::nullopt;
  const float ndc_x = cx / cw;
  const float ndc_y = cy / cw;
  return Vec2{(ndc_x * 0.5f + 0.5f) * static_cast<float>(width_px),
              (0.5f - ndc_y * 0.5f) * static_cast<float>(height_px)};
}

}  // namespace satsim::render
