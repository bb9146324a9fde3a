#pragma once
// The figure of a gridworld run (written under pictures/ when [output] figures = true):
//   pictures/learning_curves.png  four panels against learning epoch, one line per
//       algorithm, from the pooled curve (curve.csv): test path length and collisions with
//       the 95 % interval of the mean across learners as a band (the ci95 columns), the
//       reached fraction with its 95 % Wilson interval (n = learners x worlds), and the mean
//       exploration-set size (no interval: curve.csv keeps its mean only). The convergence
//       epoch (summary.json's, the mean over worlds that converged) is a dashed line in the
//       algorithm's colour on every panel.
// The bytes depend on the results only: the same scenario and seed give the same PNG.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "config/gridworld_scenario.h"
#include "render/line_chart.h"
#include "render/renderer.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {

inline constexpr const char* kLearningCurvesFigure = "pictures/learning_curves.png";

// The four panels of the learning-curve figure, in the order above.
std::vector<render::LineChart> learning_curve_charts(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results);

// Every figure of a finished run: file name -> PNG bytes. Throws std::runtime_error naming
// [output] figures = false when off-screen rendering is not available.
std::map<std::string, std::string> gridworld_figures(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results);

// The same drawn with `renderer`, created here when empty (shared with the pictures).
std::map<std::string, std::string> gridworld_figures(const config::GridScenario& s,
                                                     const std::vector<AlgorithmResult>& results,
                                                     std::optional<render::Renderer>& renderer);

}  // namespace satsim::runner
