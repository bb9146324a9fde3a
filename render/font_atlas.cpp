#include "render/font_atlas.h"

#include <cstdlib>

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <system_error>

namespace satsim::render {
namespace {

constexpr int kAtlasWidthPx = 512;
constexpr int kPaddingPx = 1;
constexpr char32_t kExtraSymbols[] = {U'°', U'μ', U'µ', U'−', U'≤', U'≥', U'·', U'←', U'↑', U'→', U'↓', U'Δ', U'θ', U'η'};

struct FtLibraryDeleter {
  void operator()(FT_Library lib) const { FT_Done_FreeType(lib); }
};
struct FtFaceDeleter {
  void operator()(FT_Face face) const { FT_Done_Face(face); }
};

}  // namespace

std::filesystem::path font_file(FontFace face) {
  // Debian's fonts-dejavu-core, or $SATSIM_FONT_DIR (a folder holding the two DejaVu files).
  const char* env = std::getenv("SATSIM_FONT_DIR");
  const std::filesystem::path dir = env != nullptr && *env != '\0' ? env : "/usr/share/fonts/truetype/dejavu";
  return face == FontFace::mono ? dir / "DejaVuSansMono.ttf" : dir / "DejaVuSans.ttf";
}

const Glyph& GlyphAtlas::glyph(char32_t c) const {
  auto it = glyphs.find(c);
  if (it == glyphs.end()) it = glyphs.find(U'?');
  return it->second;
}

GlyphAtlas build_glyph_atlas(const std::filesystem::path& font_path, int size_px) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(font_path, ec)) {
    throw std::runtime_error("font file not found: " + font_path.string() +
                             " (install Debian package fonts-dejavu-core)");
  }
  FT_Library raw_lib = nullptr;
  if (FT_Init_FreeType(&raw_lib) != 0) throw std::runtime_error("FreeType initialisation failed");
  std::unique_ptr<FT_LibraryRec_, FtLibraryDeleter> lib(raw_lib);
  FT_Face raw_face = nullptr;
  if (FT_New_Face(raw_lib, font_path.c_str(), 0, &raw_face) != 0) {
    throw std::runtime_error("cannot load font file: " + font_path.string());
  }
  std::unique_ptr<FT_FaceRec_, FtFaceDeleter> face(raw_face);
  if (FT_Set_Pixel_Sizes(raw_face, 0, static_cast<FT_UInt>(size_px)) != 0) {
    throw std::runtime_error("font " + font_path.string() + " has no size " + std::to_string(size_px));
  }

  std::vector<char32_t> codes;
  for (char32_t c = 32; c < 127; ++c) codes.push_back(c);
  codes.insert(codes.end(), std::begin(kExtraSymbols), std::end(kExtraSymbols));

  GlyphAtlas atlas;
  atlas.size_px = size_px;
  atlas.width_px = kAtlasWidthPx;
  atlas.ascender_px = static_cast<int>(raw_face->size->metrics.ascender >> 6);
  atlas.descender_px = static_cast<int>(-(raw_face->size->metrics.descender >> 6));

  // Shelf packing; the first shelf starts with a solid 3x3 block for untextured shapes.
  struct Pending {
    char32_t code;
    Glyph glyph;
    std::vector<unsigned char> bitmap;
  };
  std::vector<Pending> pending;
  int pen_x = 3 + kPaddingPx, pen_y = 0, shelf_h = 3;
  for (char32_t c : codes) {
    if (FT_Get_Char_Index(raw_face, c) == 0 && c != U' ') continue;
    if (FT_Load_Char(raw_face, c, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot slot = raw_face->glyph;
    Pending p{c, {}, {}};
    p.glyph.width_px = static_cast<int>(slot->bitmap.width);
    p.glyph.height_px = static_cast<int>(slot->bitmap.rows);
    p.glyph.bearing_x_px = slot->bitmap_left;
    p.glyph.bearing_y_px = slot->bitmap_top;
    p.glyph.advance_26_6 = static_cast<int>(slot->advance.x);
    if (pen_x + p.glyph.width_px + kPaddingPx > kAtlasWidthPx) {
      pen_x = 0;
      pen_y += shelf_h + kPaddingPx;
      shelf_h = 0;
    }
    p.glyph.x_px = pen_x;
    p.glyph.y_px = pen_y;
    pen_x += p.glyph.width_px + kPaddingPx;
    shelf_h = std::max(shelf_h, p.glyph.height_px);
    p.bitmap.resize(static_cast<std::size_t>(p.glyph.width_px * p.glyph.height_px));
    for (int row = 0; row < p.glyph.height_px; ++row) {
      const unsigned char* src = slot->bitmap.buffer + row * slot->bitmap.pitch;
      std::copy(src, src + p.glyph.width_px, p.bitmap.begin() + row * p.glyph.width_px);
    }
    pending.push_back(std::move(p));
  }
  int height = 1;
  while (height < pen_y + shelf_h + kPaddingPx) height *= 2;
  atlas.height_px = height;
  atlas.coverage.assign(static_cast<std::size_t>(kAtlasWidthPx * height), 0);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 3; ++x) atlas.coverage[static_cast<std::size_t>(y * kAtlasWidthPx + x)] = 255;
  }
  for (const Pending& p : pending) {
    for (int row = 0; row < p.glyph.height_px; ++row) {
      std::copy(p.bitmap.begin() + row * p.glyph.width_px, p.bitmap.begin() + (row + 1) * p.glyph.width_px,
                atlas.coverage.begin() + (p.glyph.y_px + row) * kAtlasWidthPx + p.glyph.x_px);
    }
    atlas.glyphs[p.code] = p.glyph;
  }
  if (atlas.glyphs.find(U'?') == atlas.glyphs.end()) {
    throw std::runtime_error("font " + font_path.string() + " lacks basic Latin glyphs");
  }
  return atlas;
}

std::u32string decode_utf8(std::string_view s) {
  std::u32string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b0 = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t c = 0;
    if (b0 < 0x80) {
      c = b0;
    } else if ((b0 & 0xE0) == 0xC0) {
      c = b0 & 0x1F;
      extra = 1;
    } else if ((b0 & 0xF0) == 0xE0) {
      c = b0 & 0x0F;
      extra = 2;
    } else if ((b0 & 0xF8) == 0xF0) {
      c = b0 & 0x07;
      extra = 3;
    } else {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    if (i + static_cast<std::size_t>(extra) >= s.size()) {
      out.push_back(U'\uFFFD');
      break;
    }
    bool ok = true;
    for (int k = 1; k <= extra; ++k) {
      const auto b = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((b & 0xC0) != 0x80) {
        ok = false;
        break;
      }
      c = (c << 6) | (b & 0x3F);
    }
    if (!ok) {
      out.push_back(U'\uFFFD');
      ++i;
      continue;
    }
    out.push_back(c);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

int text_width_px(const GlyphAtlas& atlas, std::string_view utf8) {
  int pen_26_6 = 0;
  for (char32_t c : decode_utf8(utf8)) pen_26_6 += atlas.glyph(c).advance_26_6;
  return (pen_26_6 + 32) >> 6;
}

}  // namespace satsim::render
