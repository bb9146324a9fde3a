#include "python/src/bindings.h"
#include "render/image.h"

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

}  // namespace satsim::python
