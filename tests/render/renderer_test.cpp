#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace satsim::render {
namespace {

TEST(Renderer, GivesACoreProfileContextOnLlvmpipe) {
  Renderer r(64, 32);
  EXPECT_NE(r.gl_version().find("Core Profile"), std::string::npos) << r.gl_version();
  EXPECT_NE(r.gl_renderer().find("llvmpipe"), std::string::npos) << r.gl_renderer();
}

// Mesa would crash inside OSMesaCreateContextAttribs on these; the renderer refuses them
// first, in one line. (gtest_discover_tests runs each test in its own process.)
TEST(Renderer, AnUnknownGalliumDriverIsAnErrorNotACrash) {
  for (const char* driver : {"no-such-driver", "zink"}) {
    ::setenv("GALLIUM_DRIVER", driver, 1);
    try {
      Renderer r(64, 32);
      ADD_FAILURE() << driver;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), std::string("GALLIUM_DRIVER=") + driver +
                                           " is not a driver OSMesa can render with here (llvmpipe or softpipe); "
                                           "unset it or set one of those");
    }
  }
  ::setenv("GALLIUM_DRIVER", "softpipe", 1);  // the other software rasteriser works
  EXPECT_NO_THROW(Renderer(64, 32));
  ::unsetenv("GALLIUM_DRIVER");
}

TEST(Renderer, OverlayRectanglesArePixelExactAndTopDown) {
  Renderer r(40, 30);
  r.begin_frame({10, 20, 30, 255});
  r.rect(5, 2, 10, 4, {200, 100, 50, 255});
  const Image im = r.finish();
  ASSERT_EQ(im.width_px, 40);
  ASSERT_EQ(im.height_px, 30);
  int count = 0;
  for (int y = 0; y < 30; ++y) {
    for (int x = 0; x < 40; ++x) count += im.at(x, y) == Rgba8{200, 100, 50, 255};
  }
  EXPECT_EQ(count, 40);
  EXPECT_EQ(im.at(5, 2), (Rgba8{200, 100, 50, 255}));    // top-left of the rect: rows run top-down
  EXPECT_EQ(im.at(14, 5), (Rgba8{200, 100, 50, 255}));
  EXPECT_EQ(im.at(15, 5), (Rgba8{10, 20, 30, 255}));
  EXPECT_EQ(im.at(5, 6), (Rgba8{10, 20, 30, 255}));
}

TEST(Renderer, HalfTransparentRectBlendsOverTheBackground) {
  Renderer r(8, 8);
  r.begin_frame({0, 0, 0, 255});
  r.rect(0, 0, 8, 8, {255, 255, 255, 128});
  const Image im = r.finish();
  EXPECT_NEAR(im.at(3, 3).r, 128, 1);
  EXPECT_EQ(im.at(3, 3).a, 255);
}

TEST(Renderer, TextPutsInkInsideItsWidth) {
  Renderer r(200, 40);
  r.begin_frame({0, 0, 0, 255});
  r.text(10, 25, "Headway 1.25 s", 14, {255, 255, 255, 255});
  const Image im = r.finish();
  const int w = r.text_width("Headway 1.25 s", 14);
  EXPECT_GT(w, 80);
  int ink = 0, outside = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 200; ++x) {
      if (im.at(x, y).r > 100) {
        ++ink;
        if (x < 10 || x > 10 + w + 1 || y > 29 || y < 10) ++outside;
      }
    }
  }
  EXPECT_GT(ink, 100);
  EXPECT_EQ(outside, 0);
}

TEST(Renderer, LitBoxFacingTheLightIsBrighterThanAmbient) {
  Renderer r(64, 64);
  r.begin_frame({0, 0, 0, 255});
  // Looking straight down at a box's top face.
  r.set_camera(perspective(0.8f, 1.0f, 0.5f, 100.0f) * look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0}));
  r.set_light({0, 0, 1}, 0.25f);
  r.box({{0, 0, 0}, {1, 1, 1}, {200, 100, 40, 255}});
  const Image lit = r.finish();
  EXPECT_EQ(lit.at(32, 32), (Rgba8{200, 100, 40, 255}));  // n . l = 1: full colour
  r.begin_frame({0, 0, 0, 255});
  r.set_camera(perspective(0.8f, 1.0f, 0.5f, 100.0f) * look_at({0, 0, 10}, {0, 0, 0}, {0, 1, 0}));
  r.set_light({1, 0, 0}, 0.25f);
  r.box({{0, 0, 0}, {1, 1, 1}, {200, 100, 40, 255}});
  const Image side_lit = r.finish();
  EXPECT_EQ(side_lit.at(32, 32), (Rgba8{50, 25, 10, 255}));  // ambient only
}

TEST(Renderer, ResizeChangesTheFramebuffer) {
  Renderer r(16, 16);
  r.resize(33, 7);
  r.begin_frame({1, 2, 3, 255});
  const Image im = r.finish();
  EXPECT_EQ(im.width_px, 33);
  EXPECT_EQ(im.height_px, 7);
  EXPECT_EQ(im.at(32, 6), (Rgba8{1, 2, 3, 255}));
  EXPECT_THROW(r.resize(0, 10), std::runtime_error);
}

TEST(Renderer, PictureIsDrawnOneToOne) {
  Image pic(3, 2, {9, 9, 9, 255});
  pic.set(2, 1, {250, 0, 0, 255});
  Renderer r(10, 10);
  r.begin_frame({0, 0, 0, 255});
  r.image(4, 5, pic);
  const Image im = r.finish();
  EXPECT_EQ(im.at(4, 5), (Rgba8{9, 9, 9, 255}));
  EXPECT_EQ(im.at(6, 6), (Rgba8{250, 0, 0, 255}));
  EXPECT_EQ(im.at(7, 6), (Rgba8{0, 0, 0, 255}));
}

}  // namespace
}  // namespace satsim::render
