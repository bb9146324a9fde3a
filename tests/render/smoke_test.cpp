#include <gtest/gtest.h>
#include <cstdio>
#include "render/renderer.h"
#include "render/png_io.h"
using namespace satsim::render;
TEST(Smoke, Draw) {
  Renderer r(320, 180);
  std::printf("%s | %s\n", r.gl_version().c_str(), r.gl_renderer().c_str());
  r.begin_frame({120, 160, 220, 255});
  r.set_camera(perspective(1.0f, 320.f/180.f, 0.5f, 500.f) * look_at({-10, -3, 4}, {0, 0, 0}, {0, 0, 1}));
  r.box({{0, 0, 1}, {2, 1, 1}, {40, 90, 220, 255}});
  r.rect(10, 10, 50, 20, {255, 0, 0, 255});
  r.text(10, 60, "Hello μ 12.5 s", 16, {255, 255, 255, 255});
  Image im = r.finish();
  EXPECT_EQ(im.at(20, 20), (Rgba8{255, 0, 0, 255}));
  write_png("/tmp/h4_smoke.png", im);
}
