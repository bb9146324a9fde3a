#include "tests/render/golden.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "render/png_io.h"

namespace satsim::render::test {

GoldenResult compare_golden(const Image& actual, const std::string& name, int tol, double max_bad_fraction) {
  const std::filesystem::path golden = std::filesystem::path(SATSIM_SOURCE_DIR) / "tests/render/golden" / name;
  const char* update = std::getenv("SATSIM_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    write_png(golden, actual);
    return {true, "updated " + golden.string()};
  }
  if (!std::filesystem::exists(golden)) {
    return {false, "missing golden " + golden.string() + " (run with SATSIM_UPDATE_GOLDEN=1)"};
  }
  const PngFile expected = read_png(golden);
  if (expected.width_px != actual.width_px || expected.height_px != actual.height_px) {
    return {false, "size " + std::to_string(actual.width_px) + "x" + std::to_string(actual.height_px) +
                       " differs from golden " + std::to_string(expected.width_px) + "x" +
                       std::to_string(expected.height_px)};
  }
  Image diff(actual.width_px, actual.height_px, {0, 0, 0, 255});
  long bad = 0;
  int worst = 0;
  for (int y = 0; y < actual.height_px; ++y) {
    for (int x = 0; x < actual.width_px; ++x) {
      const Rgba8 a = actual.at(x, y), e = expected.image.at(x, y);
      const int d = std::max({std::abs(a.r - e.r), std::abs(a.g - e.g), std::abs(a.b - e.b)});
      worst = std::max(worst, d);
      if (d > tol) {
        ++bad;
        diff.set(x, y, {255, 0, 255, 255});
      } else {
        // Faded copy of the expected picture, so the differences stand out in place.
        diff.set(x, y, {static_cast<std::uint8_t>(e.r / 4), static_cast<std::uint8_t>(e.g / 4),
                        static_cast<std::uint8_t>(e.b / 4), 255});
      }
    }
  }
  const double fraction = static_cast<double>(bad) / (static_cast<double>(actual.width_px) * actual.height_px);
  if (fraction <= max_bad_fraction) return {true, ""};
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "satsim_render_golden";
  std::filesystem::create_directories(dir);
  const std::filesystem::path diff_path = dir / ("diff_" + name);
  const std::filesystem::path actual_path = dir / ("actual_" + name);
  write_png(diff_path, diff);
  write_png(actual_path, actual);
  return {false, std::to_string(bad) + " pixels differ by more than " + std::to_string(tol) + " (worst " +
                     std::to_string(worst) + "); diff image: " + diff_path.string() +
                     ", actual: " + actual_path.string()};
}

}  // namespace satsim::render::test
