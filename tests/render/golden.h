#pragma once
// Golden-image comparison: per-pixel tolerance, a diff picture written on failure.
// Set SATSIM_UPDATE_GOLDEN=1 to (re)write the golden files instead of comparing.

#include <string>

#include "render/image.h"

namespace satsim::render::test {

struct GoldenResult {
  bool ok = false;
  std::string message;  // why it failed, with the diff image's path
};

// Compares `actual` with tests/render/golden/<name>. A pixel differs when any channel is more
// than `channel_tolerance` apart; the check fails when more than `max_bad_fraction` differ.
GoldenResult compare_golden(const Image& actual, const std::string& name, int channel_tolerance = 3,
                            double max_bad_fraction = 0.0005);

}  // namespace satsim::render::test
