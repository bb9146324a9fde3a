#include "runner/gridworld/figures.h"

#include <algorithm>

#include <cstdio>
#include <stdexcept>

#include "render/png_io.h"
#include "render/renderer.h"
#include "core/number_text.h"
#include "runner/stats/wilson_interval.h"

namespace satsim::runner {
namespace {

constexpr int kPanelWidthPx = 620;
constexpr int kPanelHeightPx = 360;
constexpr const char* kFiguresOff = "; set [output] figures = false (--set output.figures=false) to run without figures";

enum class Metric { path_length, collisions, reached, exploration_set };

render::ChartSeries curve_series(const AlgorithmResult& r, std::size_t index, Metric m, double learners) {
  render::ChartSeries s;
  s.label = std::string(learner::algorithm_name(r.algorithm));
  s.color = render::series_color(index);
  for (const CurvePoint& c : r.curve) {
    s.x.push_back(c.epoch);
    switch (m) {
      case Metric::path_length:
        s.y.push_back(c.path_length_mean);
        s.lo.push_back(std::max(0.0, c.path_length_mean - c.path_length_ci95));  // a count is never below 0
        s.hi.push_back(c.path_length_mean + c.path_length_ci95);
        break;
      case Metric::collisions:
        s.y.push_back(c.collisions_mean);
        s.lo.push_back(std::max(0.0, c.collisions_mean - c.collisions_ci95));
        s.hi.push_back(c.collisions_mean + c.collisions_ci95);
        break;
      case Metric::reached: {
        const auto [lo, hi] = wilson_interval_95(c.reached_fraction, learners);
        s.y.push_back(c.reached_fraction);
        s.lo.push_back(lo);
        s.hi.push_back(hi);
        break;
      }
      case Metric::exploration_set:
        s.y.push_back(c.exploration_set_mean);
        break;
    }
  }
  return s;
}

}  // namespace

std::vector<render::LineChart> learning_curve_charts(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results) {
  const int units = s.experiment.learners * (s.random_world ? s.worlds : 1);
  const std::string n_text = "n = " + std::to_string(units) + " learners";
  struct Panel {
    Metric metric;
    const char* title;
    const char* y_label;
    std::string note;
  };
  const Panel panels[4] = {
      {Metric::path_length, "Test-trial path length (a miss counts the step cap)", "path length (steps)",
       "band: 95 % interval of the mean (Student t, " + n_text + "), cut at 0"},
      {Metric::collisions, "Collisions per test trial", "collisions (per trial)",
       "band: 95 % interval of the mean (Student t, " + n_text + "), cut at 0"},
      {Metric::reached, "Test trials that reached the goal", "reached fraction",
       "band: 95 % Wilson interval of the proportion (" + n_text + ")"},
      {Metric::exploration_set, "Exploration-set size while learning", "actions in the set (mean)",
       "no interval: curve.csv keeps only the mean over learners"}};
  std::vector<render::LineChart> charts;
  for (const Panel& p : panels) {
    render::LineChart c;
    c.title = p.title;
    c.x_label = "learning epoch";
    c.y_label = p.y_label;
    c.note = p.note;
    if (p.metric == Metric::reached) {
      c.y_min = 0.0;
      c.y_max = 1.05;  // a curve at 1 stays visible above the frame
    }
    for (std::size_t i = 0; i < results.size(); ++i) {
      c.series.push_back(curve_series(results[i], i, p.metric, units));
      if (results[i].worlds_converged > 0)
        c.marks.push_back({results[i].convergence_epoch_mean, render::series_color(i),
                           "converged at " + report_number(results[i].convergence_epoch_mean, 4)});
    }
    charts.push_back(std::move(c));
  }
  return charts;
}

std::map<std::string, std::string> gridworld_figures(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results) {
  std::optional<render::Renderer> renderer;
  return gridworld_figures(s, results, renderer);
}

std::map<std::string, std::string> gridworld_figures(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results,
                                                     std::optional<render::Renderer>& renderer) {
  std::map<std::string, std::string> files;
  if (results.empty()) return files;
  char header[256];
  std::snprintf(header, sizeof header, "%s: learning curves; dashed lines: convergence epochs",
                s.name.c_str());
  try {
    if (!renderer) renderer.emplace(16, 16);
    files[kLearningCurvesFigure] = render::encode_png(
        render::render_chart_grid(*renderer, learning_curve_charts(s, results), 2, kPanelWidthPx, kPanelHeightPx, header));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("gridworld figures: ") + e.what() + kFiguresOff);
  }
  return files;
}

}  // namespace satsim::runner
