#pragma once
// Axis ticks shared by every plot the renderer draws (time-series strips, charts): a
// 1-2-5 spacing and labels with as many decimals as the spacing needs.

#include <string>
#include <vector>

namespace satsim::render {

// A 1-2-5 step (…, 0.1, 0.2, 0.5, 1, 2, 5, …) giving about `target` intervals over `range` (> 0).
double nice_step(double range, int target);

// The multiples of `step` in lo..hi (both inclusive, up to rounding), exact zero for zero.
std::vector<double> tick_values(double lo, double hi, double step);

// A tick's label: "%.2f" below a step of 0.1, "%.1f" below 1, else "%.0f"; never "-0".
std::string tick_label(double value, double step);

}  // namespace satsim::render
