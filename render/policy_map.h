#pragma once
// A picture of a learned policy over a two-dimensional binned state (the car-following
// pedal's 9 x 9 headway x inverse-TTC bins): a large map of the chosen action per bin,
// with every bin edge labelled on both axes, a legend naming each action, and bins never
// visited in training crossed out; beside it a small map per action of μA (top row) and
// μR (bottom row) on one 0..1 colour scale with its bar.
//
// Plain data filled by the caller: render/ knows nothing of the learner or the sensors.

#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace satsim::render {

struct PolicyMap {
  std::string title;
  std::string row_axis;                  // with units, rows grow upwards: "time headway (s)"
  std::string col_axis;                  // with units, columns grow to the right: "inverse TTC (1/s)"
  std::vector<double> row_edges;         // interior bin edges, increasing: rows = row_edges.size() + 1
  std::vector<double> col_edges;
  std::vector<std::string> action_names; // legend text per action: "none (0 N)"
  std::vector<int> action;               // rows * cols, index row * cols + col (row 0 at the bottom)
  std::vector<bool> visited;             // empty, or rows * cols: false is crossed out
  std::vector<std::vector<double>> mu_a; // empty, or one per action of rows * cols values in 0..1
  std::vector<std::vector<double>> mu_r;
};

// Fill colour of action a (0 = no force: light; stronger actions darker).
Rgba8 policy_action_color(int action);

// Where the chosen-action map's bin (row, col) is drawn: its top-left pixel and size.
struct PolicyCell {
  int x = 0;
  int y = 0;
  int size = 0;
};
PolicyCell policy_cell(const PolicyMap& map, int row, int col);

// Checks sizes; throws std::invalid_argument naming the field.
void check_policy_map(const PolicyMap& map);

// Renders the picture; the renderer is resized to it.
Image render_policy_map(Renderer& renderer, const PolicyMap& map);

}  // namespace satsim::render
