#include "runner/following/report.h"

#include "runner/following/figures.h"
#include "core/number_text.h"
#include "runner/stats/statistics.h"

namespace satsim::runner {
namespace {

std::string with_interval(const SampleSummary& s, const char* unit) {
  if (s.n == 0) return "–";
  return report_number(s.mean, 3) + unit + " (95 % interval " + report_number(s.mean - s.ci95, 3) + " … " +
         report_number(s.mean + s.ci95, 3) + unit + ")";
}

}  // namespace

std::string following_report_md(const config::FollowingScenario& s, const FollowingResult& r,
                                const std::vector<std::string>& pictures) {
  std::string md = "# " + s.name + "\n\nCar-following run, seed " + std::to_string(s.seed) + ": ";
  if (r.training)
    md += "the haptic pedal trained for " + report_number(r.training->metrics.duration_s) +
          " simulated seconds on driver 0";
  else
    md += "a policy read from a file";
  if (!r.subjects.empty())
    md += ", then tested on " + std::to_string(r.subjects.size()) + " subjects, each driving a " +
          report_number(s.simulation.test_duration_s) + " s haptic and a passive segment";
  md += ". The effective scenario is `scenario.toml`; every number below is in `summary.json`.\n\n## Results\n\n";
  if (r.training) {
    const TrainingResult& t = *r.training;
    md += "- Training: " + std::to_string(t.decisions) + " decisions, " + std::to_string(t.rewarded_decisions) +
          " rewarded, " + std::to_string(t.penalised_decisions) + " penalised, " + std::to_string(t.metrics.collisions) +
          " collision steps; " + std::to_string(t.states_visited) + " of 81 states visited.\n";
  }
  const std::uint32_t force_states = r.policy.states_not_choosing(kNoForce);
  md += "- Policy: a haptic force in " + std::to_string(force_states) + " of 81 states (`policy.txt`).\n";
  if (!r.subjects.empty()) {
    std::vector<double> h, p, d;
    int better = 0;
    std::uint64_t ch = 0, cp = 0;
    for (const SubjectResult& sr : r.subjects) {
      h.push_back(sr.haptic.danger_fraction * sr.haptic.duration_s);
      p.push_back(sr.passive.danger_fraction * sr.passive.duration_s);
      d.push_back(h.back() - p.back());
      better += sr.haptic.danger_fraction < sr.passive.danger_fraction ? 1 : 0;
      ch += sr.haptic.collisions;
      cp += sr.passive.collisions;
    }
    md += "- Time in imminent danger (headway < " + report_number(s.phases.danger_headway_s) +
          " s) per segment, mean across subjects: haptic " + with_interval(summarize(h), " s") + ", passive " +
          with_interval(summarize(p), " s") + "; paired difference haptic − passive " +
          with_interval(summarize(d), " s") + " (Student t).\n";
    md += "- Wilcoxon signed-rank test, passive against haptic danger fractions: n = " + std::to_string(r.wilcoxon.n) +
          ", p = " + report_number(r.wilcoxon.p_two_sided, 3) + (r.wilcoxon.exact ? " (exact)" : " (normal approximation)") +
          "; " + std::to_string(better) + " of " + std::to_string(r.subjects.size()) +
          " subjects spent less time in danger with the haptic pedal.\n";
    md += "- Collision steps: haptic " + std::to_string(ch) + ", passive " + std::to_string(cp) + ".\n";
  }
  md += "\n## Figures\n\n";
  if (pictures.empty()) md += "None: `[output] figures` is off and `[render] enabled` is false.\n";
  const std::pair<const char*, const char*> figures[] = {{kTrainingCurveFigure, "training curve"},
                                                         {kPolicyMapFigure, "learned policy"},
                                                         {kDangerTimeFigure, "danger time per subject"}};
  for (const auto& [file, alt] : figures)
    for (const std::string& p : pictures)
      if (p == file) md += "![" + std::string(alt) + "](" + p + ")\n\n";
  bool listed = false;
  for (const std::string& p : pictures) {
    if (p.find("/filmstrip_") == std::string::npos) continue;  // snapshots are many; their filmstrips show them
    if (!listed) md += "Filmstrips of the test segments (snapshots and a time-series strip):\n\n";
    listed = true;
    md += "- [" + p + "](" + p + ")\n";
  }
  return md;
}

}  // namespace satsim::runner
