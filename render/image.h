#pragma once
// An RGBA8 picture in memory, rows top-down (row 0 is the top of the picture), as
// written to PNG. Plain data: tests inspect pixels directly.

#include <cstdint>
#include <vector>

namespace satsim::render {

struct Rgba8 {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  std::uint8_t a = 255;
  friend bool operator==(const Rgba8&, const Rgba8&) = default;
};

struct Image {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> rgba;  // width_px * height_px * 4 bytes, top row first

  Image() = default;
  Image(int width, int height, Rgba8 fill = {});

  // Pixel at column x, row y (y = 0 is the top). Precondition: inside the picture.
  Rgba8 at(int x, int y) const;
  void set(int x, int y, Rgba8 c);
};

}  // namespace satsim::render
