#pragma once
// Pictures of a gridworld: the world (obstacles, start, goal, hazards), each cell's
// chosen actions as arrows (as in the paper's Figure 1), an optional heat map of a
// per-cell-per-action value (μA, μR, G or L) and an optional test trajectory with its
// collisions marked. A heat map has a key (which wedge of a cell is which action) under its
// colour bar; values of both signs use a diverging scale centred at 0 (blue below, red
// above), values of one sign a light-to-dark ramp.
//
// The input is plain data filled by the caller (the runner converts its tables), so
// render/ knows nothing of the learner or the gridworld simulator.

#include <cstdint>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace satsim::render {

enum class CellKind : std::uint8_t { open, obstacle, start, goal, hazard };

// Action bits of GridPicture::action_mask; also the order of the four heat values of a cell.
enum GridAction : std::uint8_t { kActNorth = 1u << 0, kActSouth = 1u << 1, kActEast = 1u << 2, kActWest = 1u << 3 };

struct GridCell {
  int x = 0;  // column, 0 = west
  int y = 0;  // row, 0 = north (top of the picture); North moves to y - 1
};

// A collision of the test trial: the agent in cell (x, y) moved toward `action` (a
// GridAction bit index, 0..3 = N, S, E, W) into a wall or the border and stayed.
struct GridBump {
  int x = 0;
  int y = 0;
  int action = 0;
};

struct GridPicture {
  int width = 0;
  int height = 0;
  std::vector<CellKind> cells;            // width * height, index y * width + x
  std::vector<std::uint8_t> action_mask;  // empty, or one per cell: GridAction bits of the chosen actions
  std::vector<double> heat;               // empty, or 4 per cell in N, S, E, W order
  std::string heat_title;                 // e.g. "μA", "L"; shown on the colour bar
  std::vector<GridCell> trajectory;       // cells visited, in order; may be empty
  std::vector<GridBump> collisions;       // the trial's collisions: a red bar on the edge hit
  std::string title;                      // shown above the grid
};

struct GridPictureOptions {
  int cell_px = 40;
  int margin_px = 16;
  int title_px = 28;        // band above the grid for the title (0 hides it)
  int colorbar_px = 90;     // band right of the grid for the heat colour bar (used only with heat)
};

inline constexpr Rgba8 kGridOpen{245, 245, 245};
inline constexpr Rgba8 kGridObstacle{55, 55, 60};
inline constexpr Rgba8 kGridStart{110, 160, 250};
inline constexpr Rgba8 kGridGoal{80, 195, 100};
inline constexpr Rgba8 kGridHazard{240, 110, 110};
inline constexpr Rgba8 kGridArrow{20, 20, 20};
inline constexpr Rgba8 kGridTrajectory{30, 80, 230};
inline constexpr Rgba8 kGridCollision{230, 0, 0};

// Where the grid sits in the picture.
struct GridLayout {
  int width_px = 0;   // whole picture
  int height_px = 0;
  int grid_x_px = 0;  // top-left corner of cell (0, 0)
  int grid_y_px = 0;
  int cell_px = 0;
};

// Checks sizes (cells, mask, heat, trajectory inside the grid); throws std::invalid_argument naming the field.
void check_grid_picture(const GridPicture& pic);

GridLayout grid_layout(const GridPicture& pic, const GridPictureOptions& opt);

// Renders the picture; the renderer is resized to grid_layout(pic, opt)'s size.
Image render_gridworld(Renderer& renderer, const GridPicture& pic, const GridPictureOptions& opt);

}  // namespace satsim::render
