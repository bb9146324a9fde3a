// render/image.h: a picture's rows run top-down with RGBA bytes in order, every pixel starts
// as the fill, and the area resize averages whole blocks of source pixels, rounding to
// nearest, in integers.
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

TEST(Image, AreaResizeAveragesBlocks) {
  Image im(4, 2, {0, 0, 0, 255});
  im.set(0, 0, {255, 0, 0, 255});
  im.set(1, 0, {255, 0, 0, 255});
  im.set(0, 1, {255, 0, 0, 255});
  const Image half = resize_area(im, 2, 1);
  EXPECT_EQ(half.at(0, 0), (Rgba8{191, 0, 0, 255}));  // (3 * 255 + 2) / 4 = 191
  EXPECT_EQ(half.at(1, 0), (Rgba8{0, 0, 0, 255}));
}

TEST(Image, AreaResizeRoundsToNearest) {
  // 3 x 1 into one pixel is (sum + 3 / 2) / 3 in integers: green 0, 1, 1 gives (2 + 1) / 3 = 1
  // (2/3 rounds up); 1, 0, 0 gives (1 + 1) / 3 = 0 (1/3 rounds down).
  Image up(3, 1, {0, 0, 0, 255});
  up.set(1, 0, {0, 1, 0, 255});
  up.set(2, 0, {0, 1, 0, 255});
  EXPECT_EQ(resize_area(up, 1, 1).at(0, 0).g, 1);
  Image down(3, 1, {0, 0, 0, 255});
  down.set(0, 0, {0, 1, 0, 255});
  EXPECT_EQ(resize_area(down, 1, 1).at(0, 0).g, 0);
}

TEST(Image, AreaResizeUpRepeatsEachSourcePixel) {
  Image im(2, 1);
  im.set(0, 0, {200, 0, 0, 255});
  im.set(1, 0, {0, 0, 100, 255});
  const Image big = resize_area(im, 4, 2);  // each destination pixel takes the one source pixel under it
  for (int y = 0; y < 2; ++y) {
    EXPECT_EQ(big.at(0, y), (Rgba8{200, 0, 0, 255}));
    EXPECT_EQ(big.at(1, y), (Rgba8{200, 0, 0, 255}));
    EXPECT_EQ(big.at(2, y), (Rgba8{0, 0, 100, 255}));
    EXPECT_EQ(big.at(3, y), (Rgba8{0, 0, 100, 255}));
  }
  const Image from_empty = resize_area(Image(0, 0), 2, 2);  // nothing to average: the default fill
  EXPECT_EQ(from_empty.at(1, 1), (Rgba8{0, 0, 0, 255}));
}

}  // namespace
}  // namespace satsim::render
