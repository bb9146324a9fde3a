#pragma once
// Known inputs shared by the render tests (and the golden images made from them).

#include <vector>

#include "render/gridworld_picture.h"
#include "sim/car/step_record.h"

namespace satsim::render::test {

// Ego at 1234 m doing 25 m/s, lead 25 m ahead doing 22 m/s and braking, eyes off the road.
car::StepRecord sample_record();

// 20 s at 10 Hz: a closing gap, danger from 8.0 s, a collision at 12.5 s, action changes at 3.0 s and 15.0 s.
std::vector<car::StepRecord> synthetic_episode();

// 4 x 3 world like the paper's Figure 1: start bottom-left, goal top-right, one obstacle, one hazard;
// the trajectory bumps once into the northern border at the top-left cell.
GridPicture sample_grid(bool with_heat, bool with_trajectory);

}  // namespace satsim::render::test

#include "render/line_chart.h"

namespace satsim::render::test {

// Two series over x = 0..100: a rising line with a band of ±1 and a flat one without,
// and a mark at x = 40.
LineChart sample_line_chart();

// Three categories, two series of points with interval bars.
LineChart sample_category_chart();

}  // namespace satsim::render::test

#include "render/policy_map.h"

namespace satsim::render::test {

// 3 x 3 bins, three actions: action = (row + col) % 3, bin (0, 0) never visited, μ varying by bin.
PolicyMap sample_policy_map();

}  // namespace satsim::render::test
