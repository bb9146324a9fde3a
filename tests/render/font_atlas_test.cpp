#include "render/font_atlas.h"

#include <gtest/gtest.h>

namespace satsim::render {
namespace {

TEST(FontAtlas, MissingFontFileGivesAClearError) {
  try {
    build_glyph_atlas("/usr/share/fonts/nope/Missing.ttf", 14);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("font file not found: /usr/share/fonts/nope/Missing.ttf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("fonts-dejavu-core"), std::string::npos) << msg;
  }
}

TEST(FontAtlas, RasterisesAsciiAndSymbols) {
  const GlyphAtlas a = build_glyph_atlas(font_file(FontFace::sans), 14);
  EXPECT_EQ(a.width_px, 512);
  EXPECT_GT(a.ascender_px, 10);
  const Glyph& m = a.glyph(U'M');
  EXPECT_GT(m.width_px, 6);
  EXPECT_GT(m.height_px, 8);
  EXPECT_GT(a.glyph(U'μ').width_px, 0);
  // The solid block used for untextured shapes.
  EXPECT_EQ(a.coverage[static_cast<std::size_t>(a.white_y_px * a.width_px + a.white_x_px)], 255);
  // Some coverage inside the 'M' bitmap.
  int lit = 0;
  for (int y = 0; y < m.height_px; ++y) {
    for (int x = 0; x < m.width_px; ++x) lit += a.coverage[static_cast<std::size_t>((m.y_px + y) * a.width_px + m.x_px + x)] > 128;
  }
  EXPECT_GT(lit, 20);
}

TEST(FontAtlas, MonoFontHasEqualAdvances) {
  const GlyphAtlas a = build_glyph_atlas(font_file(FontFace::mono), 13);
  EXPECT_EQ(a.glyph(U'i').advance_26_6, a.glyph(U'W').advance_26_6);
  EXPECT_EQ(text_width_px(a, "0123456789"), (10 * a.glyph(U'0').advance_26_6 + 32) >> 6);
}

TEST(FontAtlas, DecodesUtf8AndReplacesBadBytes) {
  EXPECT_EQ(decode_utf8("aμ≥"), (std::u32string{U'a', U'μ', U'≥'}));
  EXPECT_EQ(decode_utf8("a\xFF" "b"), (std::u32string{U'a', U'\uFFFD', U'b'}));
  EXPECT_EQ(decode_utf8("\xCE"), (std::u32string{U'\uFFFD'}));
}

}  // namespace
}  // namespace satsim::render
