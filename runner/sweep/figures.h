#pragma once
// The figures of a sweep's report (under pictures/ of the sweep folder, linked from
// report.md): for each axis but the seed, pictures/by_<axis>.png with a panel per metric,
// the metric's mean against the axis's values, pooled over the other axes, with the 95 %
// interval of the mean (Student t over the sweep's units) as bars. Both modes use it: a
// gridworld sweep's unit is one world of one run, with a series per algorithm; a
// car-following sweep's unit is one run, with a series per condition (haptic, passive).
// The bytes depend only on the units given, in their order: shards merged give the same.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "render/line_chart.h"

namespace satsim::runner {

// One unit: its value on every axis shown (the seed axis left out), the series it belongs
// to ("" when the panels name the series), and its metrics (NaN: undefined for this unit).
struct SweepUnit {
  std::vector<std::string> axis_values;
  std::string series;
  std::vector<double> metrics;
};

// A series of a panel: `label` joined to the unit's series, and which metric it plots.
struct SweepPanelSeries {
  std::string label;
  std::size_t metric = 0;
};

struct SweepPanel {
  std::string title;
  std::string y_label;  // with units
  std::vector<SweepPanelSeries> series;
};

struct SweepFigureSpec {
  std::vector<std::string> axes;  // names of the axes shown, in the order of SweepUnit::axis_values
  std::vector<SweepPanel> panels;
  std::string unit;               // what a unit is, for the figures' notes: "one world of one run"
};

// One panel against axis `axis` (an index into spec.axes): a category per axis value in
// first-seen order, a series per unit series and panel series, each point the mean of the
// units with a finite metric and its 95 % interval.
render::LineChart sweep_panel_chart(const SweepFigureSpec& spec, const SweepPanel& panel, std::size_t axis,
                                    const std::vector<SweepUnit>& units);

// "pictures/by_world_rc.png" for axis "world.rc" (characters other than letters, digits
// and '_' become '_').
std::string sweep_figure_name(const std::string& axis);

// Figure file name -> PNG bytes. Throws std::runtime_error when off-screen rendering fails.
std::map<std::string, std::string> sweep_figures(const std::string& sweep_name, const SweepFigureSpec& spec,
                                                 const std::vector<SweepUnit>& units);

// The report's "Figures" section linking `figures` (their names), or saying why there are
// none (`error` non-empty: rendering failed).
std::string sweep_figures_md(const std::map<std::string, std::string>& figures, const std::string& error);

// Draws the figures into `figures` and appends their section to `report_md`. Without
// off-screen rendering there are none and the section says why: the tables still stand.
void add_sweep_figures(const std::string& sweep_name, const SweepFigureSpec& spec, const std::vector<SweepUnit>& units,
                       std::map<std::string, std::string>& figures, std::string& report_md);

}  // namespace satsim::runner
