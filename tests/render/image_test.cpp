// render/image.h: a picture's rows run top-down with RGBA bytes in order, and every pixel
// starts as the fill.
#include "render/image.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace satsim::render {
namespace {

TEST(Image, EveryPixelStartsAsTheFill) {
  const Image im(3, 2, {1, 2, 3, 4});
  ASSERT_EQ(im.rgba.size(), 3u * 2u * 4u);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) EXPECT_EQ(im.at(x, y), (Rgba8{1, 2, 3, 4})) << x << ", " << y;
  EXPECT_EQ(Image(2, 2).at(1, 1), (Rgba8{0, 0, 0, 255}));  // opaque black by default
  EXPECT_TRUE(Image(0, 5).rgba.empty());
  EXPECT_THROW(Image(-1, 2), std::invalid_argument);
}

TEST(Image, RowsRunTopDownWithTheBytesInRgbaOrder) {
  Image im(3, 2);
  im.set(2, 1, {10, 20, 30, 40});  // column 2 of the second row: pixel 1 * 3 + 2 = 5
  EXPECT_EQ(im.rgba[5 * 4 + 0], 10);
  EXPECT_EQ(im.rgba[5 * 4 + 1], 20);
  EXPECT_EQ(im.rgba[5 * 4 + 2], 30);
  EXPECT_EQ(im.rgba[5 * 4 + 3], 40);
  EXPECT_EQ(im.at(2, 1), (Rgba8{10, 20, 30, 40}));
  EXPECT_EQ(im.at(2, 0), (Rgba8{0, 0, 0, 255}));
}

}  // namespace
}  // namespace satsim::render
