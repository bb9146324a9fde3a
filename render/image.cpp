#include "render/image.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>

namespace satsim::render {

Image::Image(int width, int height, Rgba8 fill) : width_px(width), height_px(height) {
  if (width < 0 || height < 0) throw std::invalid_argument("Image: negative size");
  rgba.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < rgba.size(); i += 4) {
    rgba[i] = fill.r;
    rgba[i + 1] = fill.g;
    rgba[i + 2] = fill.b;
    rgba[i + 3] = fill.a;
  }
}

Rgba8 Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) +
                         static_cast<std::size_t>(x)) * 4;
  return {rgba[i], rgba[i + 1], rgba[i + 2], rgba[i + 3]};
}

void Image::set(int x, int y, Rgba8 c) {
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_px) +
                         static_cast<std::size_t>(x)) * 4;
  rgba[i] = c.r;
  rgba[i + 1] = c.g;
  rgba[i + 2] = c.b;
  rgba[i + 3] = c.a;
}

Image resize_area(const Image& src, int width_px, int height_px) {
  Image dst(width_px, height_px);
  if (src.width_px == 0 || src.height_px == 0) return dst;
  for (int y = 0; y < height_px; ++y) {
    const int y0 = y * src.height_px / height_px;
    const int y1 = std::max(y0 + 1, (y + 1) * src.height_px / height_px);
    for (int x = 0; x < width_px; ++x) {
      const int x0 = x * src.width_px / width_px;
      const int x1 = std::max(x0 + 1, (x + 1) * src.width_px / width_px);
      unsigned sum[4] = {0, 0, 0, 0};
      for (int sy = y0; sy < y1; ++sy) {
        for (int sx = x0; sx < x1; ++sx) {
          const Rgba8 c = src.at(sx, sy);
          sum[0] += c.r;
          sum[1] += c.g;
          sum[2] += c.b;
          sum[3] += c.a;
        }
      }
      const unsigned n = static_cast<unsigned>((y1 - y0) * (x1 - x0));
      dst.set(x, y,
              {static_cast<std::uint8_t>((sum[0] + n / 2) / n), static_cast<std::uint8_t>((sum[1] + n / 2) / n),
               static_cast<std::uint8_t>((sum[2] + n / 2) / n), static_cast<std::uint8_t>((sum[3] + n / 2) / n)});
    }
  }
  return dst;
}

}  // namespace satsim::render
