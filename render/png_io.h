#pragma once
// PNG encoding with stable bytes: fixed compression level and filters, no time or
// text chunks, so the same Image always gives the same file.

#include <filesystem>
#include <string>

#include "render/image.h"

namespace satsim::render {

// zlib level used for every PNG we write (fast; the files are pictures, not archives).
inline constexpr int kPngCompressionLevel = 3;

// Encodes `image` as an 8-bit RGB PNG (alpha is dropped: our pictures are opaque).
// Throws std::runtime_error if libpng fails.
std::string encode_png(const Image& image);

// Encodes and writes atomically (core/atomic_file.h). Throws std::runtime_error naming the path.
void write_png(const std::filesystem::path& path, const Image& image);

// A PNG read back: its header fields and its pixels expanded to RGBA8.
struct PngFile {
  int width_px = 0;
  int height_px = 0;
  int bit_depth = 0;   // IHDR bit depth
  int color_type = 0;  // IHDR colour type: 2 = RGB, 6 = RGBA, ...
  Image image;
};

// Reads any PNG with libpng. Throws std::runtime_error naming the path on failure.
PngFile read_png(const std::filesystem::path& path);

}  // namespace satsim::render
