#pragma once
// The inks every chart of render/ shares (line charts, the policy map, the filmstrip's time
// series), stated once so the figures of a run read as one set. What one kind of chart
// alone uses (the time series' off-white page, its signal colours) stays in its own file.

#include "render/image.h"

namespace satsim::render::ink {

inline constexpr Rgba8 kPaper{255, 255, 255};  // figure background and plot areas
inline constexpr Rgba8 kAxis{60, 60, 60};      // axes and tick marks
inline constexpr Rgba8 kLabel{30, 30, 30};     // titles, tick and axis labels
inline constexpr Rgba8 kNote{90, 90, 90};      // the small print under a figure

}  // namespace satsim::render::ink
