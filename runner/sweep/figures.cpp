#include "runner/sweep/figures.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

#include "render/line_chart.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "runner/stats/statistics.h"

namespace satsim::runner {
namespace {

constexpr int kPanelWidthPx = 600;
constexpr int kPanelHeightPx = 340;

// Values in first-seen order, each once.
std::vector<std::string> distinct(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const auto& v : values)
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  return out;
}

std::string series_name(const std::string& unit_series, const std::string& label) {
  if (unit_series.empty()) return label;
  return label.empty() ? unit_series : unit_series + ", " + label;
}

}  // namespace

render::LineChart sweep_panel_chart(const SweepFigureSpec& spec, const SweepPanel& panel, std::size_t axis,
                                    const std::vector<SweepUnit>& units) {
  render::LineChart c;
  c.title = panel.title;
  c.x_label = spec.axes[axis];
  c.y_label = panel.y_label;
  c.note = "Bars: 95 % interval of the mean (Student t) over units (" + spec.unit + "); other axes pooled.";
  std::vector<std::string> values, unit_series;
  for (const auto& u : units) {
    values.push_back(u.axis_values[axis]);
    unit_series.push_back(u.series);
  }
  c.categories = distinct(values);
  std::size_t colour = 0;
  for (const std::string& us : distinct(unit_series)) {
    for (const SweepPanelSeries& ps : panel.series) {
      render::ChartSeries s{series_name(us, ps.label), render::series_color(colour++), {}, {}, {}, {}, false};
      for (std::size_t k = 0; k < c.categories.size(); ++k) {
        std::vector<double> xs;
        for (const auto& u : units)
          if (u.series == us && u.axis_values[axis] == c.categories[k] && std::isfinite(u.metrics[ps.metric]))
            xs.push_back(u.metrics[ps.metric]);
        if (xs.empty()) continue;
        const SampleSummary m = summarize(xs);
        s.x.push_back(static_cast<double>(k));
        s.y.push_back(m.mean);
        s.lo.push_back(m.mean - m.ci95);
        s.hi.push_back(m.mean + m.ci95);
      }
      c.series.push_back(std::move(s));
    }
  }
  return c;
}

std::string sweep_figure_name(const std::string& axis) {
  std::string s = axis;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_') ch = '_';
  return "pictures/by_" + s + ".png";
}

std::map<std::string, std::string> sweep_figures(const std::string& sweep_name, const SweepFigureSpec& spec,
                                                 const std::vector<SweepUnit>& units) {
  std::map<std::string, std::string> files;
  if (units.empty() || spec.panels.empty()) return files;
  render::Renderer renderer(16, 16);
  for (std::size_t a = 0; a < spec.axes.size(); ++a) {
    std::vector<render::LineChart> charts;
    for (const SweepPanel& p : spec.panels) charts.push_back(sweep_panel_chart(spec, p, a, units));
    const int columns = std::min<int>(2, static_cast<int>(charts.size()));
    files[sweep_figure_name(spec.axes[a])] =
        render::encode_png(render::render_chart_grid(renderer, charts, columns, kPanelWidthPx, kPanelHeightPx,
                                                     "Sweep " + sweep_name + ": metrics against " + spec.axes[a]));
  }
  return files;
}

void add_sweep_figures(const std::string& sweep_name, const SweepFigureSpec& spec, const std::vector<SweepUnit>& units,
                       std::map<std::string, std::string>& figures, std::string& report_md) {
  std::string error;
  try {
    figures = sweep_figures(sweep_name, spec, units);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  report_md += sweep_figures_md(figures, error);
}

std::string sweep_figures_md(const std::map<std::string, std::string>& figures, const std::string& error) {
  std::string md = "\n## Figures\n\n";
  if (!error.empty()) return md + "Not drawn: " + error + "\n";
  if (figures.empty()) return md + "None: the sweep has no axis but the seed.\n";
  md += "Each metric against one axis, pooled over the others, with 95 % intervals of the mean.\n\n";
  for (const auto& [name, png] : figures) md += "![" + name + "](" + name + ")\n\n";
  return md;
}

}  // namespace satsim::runner
