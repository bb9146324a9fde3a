#include "runner/gridworld/report.h"

#include "runner/gridworld/figures.h"
#include "core/number_text.h"
#include "runner/stats/wilson_interval.h"

namespace satsim::runner {
namespace {

std::string interval(double mean, double half) {
  return report_number(mean) + " (" + report_number(mean - half, 3) + " … " + report_number(mean + half, 3) + ")";
}

std::string percent(double fraction) { return report_number(100.0 * fraction, 3) + " %"; }

}  // namespace

std::string gridworld_report_md(const config::GridScenario& s, const std::vector<AlgorithmResult>& results,
                                const std::vector<std::string>& pictures) {
  const int worlds = s.random_world ? s.worlds : 1;
  const int units = s.experiment.learners * worlds;
  std::string md = "# " + s.name + "\n\n";
  md += "Gridworld run, seed " + std::to_string(s.seed) + ": " +
        (s.random_world ? std::to_string(worlds) + " random worlds" : std::string("one fixed map (inline in `scenario.toml`)")) +
        ", rc = " + report_number(s.rc) + " (probability the intended move happens), γ = " +
        report_number(s.learner.gamma) + "; " + std::to_string(s.experiment.learners) + " learners per world trained for " +
        std::to_string(s.experiment.epochs) + " learning epochs, a test trial every " +
        std::to_string(s.experiment.test_every) + " epochs. The effective scenario is `scenario.toml`; "
        "every number below is in `summary.json` and `curve.csv`.\n\n";
  md += "## Results\n\n";
  md += "Steady state: the mean of the last " + std::to_string(s.experiment.steady_points) +
        " test points of the curve pooled over all " + std::to_string(units) +
        " learners, with the 95 % interval of that mean across learners (Student t; each learner's own steady "
        "state is one sample). Last test point: the mean with its 95 % interval (Student t over learners; Wilson "
        "for the reached fraction).\n\n";
  md += "| algorithm | steady path length (steps) | steady collisions | steady reached | convergence epoch | "
        "last test: path length | last test: collisions | last test: reached |\n|---|---|---|---|---|---|---|---|\n";
  for (const AlgorithmResult& r : results) {
    md += "| " + std::string(learner::algorithm_name(r.algorithm)) + " | " + interval(r.steady_path_length, r.steady_path_length_ci95) +
          " | " + interval(r.steady_collisions, r.steady_collisions_ci95) + " | " + percent(r.steady_reached_fraction) + " | ";
    md += r.worlds_converged > 0 ? report_number(r.convergence_epoch_mean) + " (" + std::to_string(r.worlds_converged) +
                                       " of " + std::to_string(worlds) + " worlds)"
                                 : std::string("never");
    if (r.curve.empty()) {
      md += " | – | – | – |\n";
      continue;
    }
    const CurvePoint& c = r.curve.back();
    const auto [lo, hi] = wilson_interval_95(c.reached_fraction, units);
    md += " | " + interval(c.path_length_mean, c.path_length_ci95) + " | " +
          interval(c.collisions_mean, c.collisions_ci95) + " | " + percent(c.reached_fraction) + " (" + percent(lo) +
          " … " + percent(hi) + ") |\n";
  }
  md += "\nA convergence epoch says when the curve settled, not that it settled on reaching the goal: read it "
        "with the reached fraction.\n\n## Figures\n\n";
  if (pictures.empty()) md += "None: `[output] figures` and `[output] pictures` are off.\n";
  for (const std::string& p : pictures) {
    if (p == kLearningCurvesFigure) md += "![learning curves](" + p + ")\n\n";
  }
  for (const std::string& p : pictures) {
    if (p != kLearningCurvesFigure) md += "- [" + p + "](" + p + ")\n";
  }
  return md;
}

}  // namespace satsim::runner
