#pragma once
// Glyphs rasterised by FreeType into one coverage bitmap (a glyph atlas), ready to
// upload as a texture. CPU-only and plain data: the renderer owns the GL side.

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace satsim::render {

enum class FontFace { sans, mono };

// DejaVu fonts from Debian's fonts-dejavu-core, or from $SATSIM_FONT_DIR when set.
std::filesystem::path font_file(FontFace face);

struct Glyph {
  int x_px = 0;          // top-left of the bitmap in the atlas
  int y_px = 0;
  int width_px = 0;
  int height_px = 0;
  int bearing_x_px = 0;  // pen position to the bitmap's left edge
  int bearing_y_px = 0;  // baseline up to the bitmap's top edge
  int advance_26_6 = 0;  // pen advance in 1/64 pixel
};

struct GlyphAtlas {
  int size_px = 0;
  int width_px = 0;
  int height_px = 0;
  std::vector<unsigned char> coverage;  // width_px * height_px, 0..255, row 0 at the top
  std::map<char32_t, Glyph> glyphs;
  int ascender_px = 0;
  int descender_px = 0;                 // positive, below the baseline
  int white_x_px = 1;                   // a texel inside a solid block, for untextured shapes
  int white_y_px = 1;

  // The glyph for `c`, or the one for '?' when the font lacks it.
  const Glyph& glyph(char32_t c) const;
};

// Rasterises printable ASCII plus the symbols our labels use (° μ − ≤ ≥ · ← ↑ → ↓ Δ θ η) at
// size_px pixels. Throws std::runtime_error naming the file if it is missing or not a font.
GlyphAtlas build_glyph_atlas(const std::filesystem::path& font_path, int size_px);

// UTF-8 to code points; malformed bytes become U+FFFD.
std::u32string decode_utf8(std::string_view utf8);

// Width of a single line of text as the renderer lays it out (pen advances, rounded per glyph).
int text_width_px(const GlyphAtlas& atlas, std::string_view utf8);

}  // namespace satsim::render
