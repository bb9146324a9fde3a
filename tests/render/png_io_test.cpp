#include "render/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace satsim::render {
namespace {

Image checker(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      im.set(x, y, {static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 11),
                    static_cast<std::uint8_t>((x + y) % 2 ? 255 : 0), 255});
    }
  }
  return im;
}

TEST(PngIo, RoundTripKeepsSizeColourTypeAndPixels) {
  const Image im = checker(37, 21);
  const auto path = std::filesystem::path(::testing::TempDir()) / "png_io_roundtrip.png";
  write_png(path, im);
  const PngFile back = read_png(path);
  EXPECT_EQ(back.width_px, 37);
  EXPECT_EQ(back.height_px, 21);
  EXPECT_EQ(back.bit_depth, 8);
  EXPECT_EQ(back.color_type, 2);  // RGB
  EXPECT_EQ(back.image.rgba, im.rgba);
}

TEST(PngIo, SameImageGivesSameBytesWithoutTimeOrTextChunks) {
  const std::string a = encode_png(checker(64, 32));
  const std::string b = encode_png(checker(64, 32));
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.find("tIME"), std::string::npos);
  EXPECT_EQ(a.find("tEXt"), std::string::npos);
  EXPECT_EQ(a.substr(1, 3), "PNG");
}

TEST(PngIo, ReadingAMissingFileNamesIt) {
  try {
    read_png("/nonexistent/picture.png");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/picture.png"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace satsim::render
