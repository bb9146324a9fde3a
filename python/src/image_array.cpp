#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <string>

#include "python/src/bindings.h"
#include "render/image.h"
#include "render/png_io.h"

namespace satsim::python {

pybind11::array_t<std::uint8_t> rgb_array(const render::Image& image) {
  pybind11::array_t<std::uint8_t> out({static_cast<pybind11::ssize_t>(image.height_px),
                                       static_cast<pybind11::ssize_t>(image.width_px), static_cast<pybind11::ssize_t>(3)});
  std::uint8_t* dst = out.mutable_data();
  const std::size_t pixels = static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
  for (std::size_t i = 0; i < pixels; ++i)
    for (std::size_t c = 0; c < 3; ++c) dst[3 * i + c] = image.rgba[4 * i + c];
  return out;
}

void register_images(pybind11::module_& m) {
  m.def(
      "write_png",
      [](const std::filesystem::path& path, const pybind11::array_t<std::uint8_t, pybind11::array::c_style>& rgb) {
        // The same PNG bytes the tool writes (render/png_io.h): stable, written atomically.
        if (rgb.ndim() != 3 || rgb.shape(2) != 3 || rgb.shape(0) < 1 || rgb.shape(1) < 1)
          throw pybind11::value_error("write_png: rgb must be an (height, width, 3) uint8 array, height and width >= 1");
        constexpr pybind11::ssize_t kMaxSide = 1 << 14;  // 16384 px: more than any picture of ours
        if (rgb.shape(0) > kMaxSide || rgb.shape(1) > kMaxSide)
          throw pybind11::value_error("write_png: at most 16384 x 16384 pixels, got " + std::to_string(rgb.shape(1)) +
                                      " x " + std::to_string(rgb.shape(0)));
        render::Image image(static_cast<int>(rgb.shape(1)), static_cast<int>(rgb.shape(0)));
        const std::uint8_t* src = rgb.data();
        const std::size_t pixels = static_cast<std::size_t>(image.width_px) * static_cast<std::size_t>(image.height_px);
        for (std::size_t i = 0; i < pixels; ++i)
          for (std::size_t c = 0; c < 3; ++c) image.rgba[4 * i + c] = src[3 * i + c];
        render::write_png(path, image);
      },
      pybind11::arg("path"), pybind11::arg("rgb"),
      "Writes an (height, width, 3) uint8 RGB array, such as an env's render(), as an 8-bit RGB PNG: "
      "the same stable bytes as the tool's pictures, written atomically.");
}

}  // namespace satsim::python
