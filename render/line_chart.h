#pragma once
// Charts of one or more series against a shared x axis, as the run figures need them:
// lines with a shaded interval band (learning and training curves), or points with
// interval bars over named categories (sweep comparisons, per-subject values). Each chart
// carries its own title, axis labels with units, a legend, and a note saying what the
// interval is, so no figure is drawn without them.
//
// Plain data in, pixels out: the runner fills the structs, render/ knows no experiment.

#include <optional>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/renderer.h"

namespace satsim::render {

struct ChartSeries {
  std::string label;              // legend text
  Rgba8 color;
  std::vector<double> x, y;       // same length; x is the category index when the chart has categories
  std::vector<double> lo, hi;     // empty, or the interval of each point (lo <= y <= hi)
  bool line = true;               // joins the points (false: points only, with interval bars)
};

// A vertical dashed line across the plot, e.g. a convergence epoch.
struct ChartMark {
  double x = 0;
  Rgba8 color;
  std::string label;              // written beside the line's top
};

struct LineChart {
  std::string title;
  std::string x_label;            // with units: "learning epoch", "simulated time (min)"
  std::string y_label;            // with units: "path length (steps)"
  std::string note;               // what the interval is: "band: 95 % interval of the mean (t, n = 40)"
  std::vector<ChartSeries> series;
  std::vector<ChartMark> marks;
  std::vector<std::string> categories;  // non-empty: x is 0..n-1, labelled with these, points side by side
  std::optional<double> y_min, y_max;   // fixed range; otherwise the data's (intervals included) and 0
};

struct ChartArea {
  int x = 0;
  int y = 0;
  int w = 0;
  int h = 0;
};

// The plot rectangle (inside axes) of a chart drawn into `area`; tests find pixels with it.
ChartArea plot_area(const LineChart& chart, const ChartArea& area);

// The y range drawn: y_min/y_max when set, else the data's (intervals included) widened to
// include 0 and padded; a flat range is widened by 1 so the axis never collapses.
std::pair<double, double> chart_y_range(const LineChart& chart);

// Queues `chart` into `area` of the current frame.
void draw_line_chart(Renderer& renderer, const LineChart& chart, const ChartArea& area);

// Charts in a grid of `columns`, each panel_w x panel_h, under an optional header line.
// The renderer is resized to the picture.
Image render_chart_grid(Renderer& renderer, const std::vector<LineChart>& charts, int columns, int panel_w_px,
                        int panel_h_px, const std::string& header = "");

// Colours for series 0, 1, 2, … (distinct for readers with red-green colour blindness).
Rgba8 series_color(std::size_t index);

}  // namespace satsim::render
