// render/camera.h by hand: a camera 10 m above the origin looking down, 90 degrees of view
// on a 100 x 100 picture, so every number below is worked out on paper.
#include "render/camera.h"

#include <cmath>

#include <gtest/gtest.h>

namespace satsim::render {
namespace {

constexpr float kPi = 3.14159265358979f;

Mat4 down_from_10m() {
  return perspective(kPi / 2, 1.0f, 1.0f, 100.0f) * look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
}

TEST(Camera, LookAtMovesTheEyeToTheOriginFacingMinusZ) {
  const Mat4 v = look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0});
  // side s = (1, 0, 0), up u = (0, 1, 0), forward f = (0, 0, -1): the rotation is the
  // identity and the translation -(s.eye, u.eye, -f.eye) = (0, 0, -10).
  EXPECT_TRUE(v.isApprox(Mat4{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, -10}, {0, 0, 0, 1}}));
  // Column-major as OpenGL takes it: the translation is data()[12..14].
  EXPECT_EQ(v.data()[14], -10.0f);
  EXPECT_EQ(v.data()[11], 0.0f);
}

TEST(Camera, PerspectiveMapsTheDepthRangeToMinusOneAndOne) {
  const Mat4 p = perspective(kPi / 2, 2.0f, 1.0f, 100.0f);
  EXPECT_NEAR(p(0, 0), 0.5f, 1e-6f);  // 1 / tan(45 deg) / aspect 2
  EXPECT_NEAR(p(1, 1), 1.0f, 1e-6f);
  EXPECT_EQ(p(3, 2), -1.0f);  // w = -z of the view
  // A point on the near plane (z = -1) lands at depth -1, one on the far plane at +1.
  for (const auto& [z, depth] : {std::pair{-1.0f, -1.0f}, std::pair{-100.0f, 1.0f}}) {
    const Eigen::Vector4f c = p * Eigen::Vector4f(0, 0, z, 1);
    EXPECT_NEAR(c.z() / c.w(), depth, 1e-5f) << z;
  }
}

TEST(Camera, ProjectsPointsToPixelsWithYDown) {
  const Mat4 vp = down_from_10m();
  const auto centre = project_to_pixel(vp, {0, 0, 0}, 100, 100);
  ASSERT_TRUE(centre);
  EXPECT_NEAR(centre->x, 50.0f, 1e-4f);
  EXPECT_NEAR(centre->y, 50.0f, 1e-4f);
  // 5 m to the side at 10 m depth is half of the 45-degree half-width: a quarter picture right.
  const auto right = project_to_pixel(vp, {5, 0, 0}, 100, 100);
  ASSERT_TRUE(right);
  EXPECT_NEAR(right->x, 75.0f, 1e-4f);
  // 5 m along +y is up on the picture, so y falls to 25.
  const auto up = project_to_pixel(vp, {0, 5, 0}, 100, 100);
  ASSERT_TRUE(up);
  EXPECT_NEAR(up->y, 25.0f, 1e-4f);
  EXPECT_FALSE(project_to_pixel(vp, {0, 0, 20}, 100, 100));  // behind the eye
}

TEST(Camera, NormalizeKeepsTheZeroVector) {
  EXPECT_EQ(normalize(Vec3::Zero()), Vec3::Zero());
  const Vec3 n = normalize({3, 0, 4});
  EXPECT_NEAR(n.x(), 0.6f, 1e-7f);
  EXPECT_NEAR(n.z(), 0.8f, 1e-7f);
}

}  // namespace
}  // namespace satsim::render
