// report.md of a car-following run (runner/following/report.h), by hand on a result made up
// here: the whole page of a trained and tested run, a policy file's page, and which pictures
// are shown, linked or left out.

#include "runner/following/report.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runner/following/figures.h"
#include "tests/runner/following/short_scenario.h"

namespace satsim::runner {
namespace {

SegmentMetrics segment(double danger_fraction, std::uint64_t collisions) {
  SegmentMetrics m;
  m.duration_s = 10;
  m.danger_fraction = danger_fraction;
  m.collisions = collisions;
  return m;
}

// Trained for 120 s; the policy pushes in 3 states. Subject 1 spends 1 s in danger with the
// haptic pedal and 3 s without; subject 2 spends 2 s in both.
FollowingResult result() {
  FollowingResult r;
  TrainingResult t;
  t.metrics.duration_s = 120;
  t.metrics.collisions = 3;
  t.decisions = 300;
  t.rewarded_decisions = 200;
  t.penalised_decisions = 4;
  t.states_visited = 10;
  r.training = t;
  std::vector<learner::ActionId> actions(81, 0);
  actions[0] = actions[40] = 1;
  actions[80] = 2;
  r.policy = learner::StatePolicy(actions);
  SubjectResult a, b;
  a.profile.index = 1;
  a.haptic = segment(0.1, 1);
  a.passive = segment(0.3, 2);
  b.profile.index = 2;
  b.haptic = segment(0.2, 0);
  b.passive = segment(0.2, 1);
  r.subjects = {a, b};
  r.wilcoxon = {1, 1.0, 0.0, 1.0, true};
  return r;
}

TEST(FollowingReport, ThePageOfATrainedAndTestedRunByHand) {
  // Two subjects: each interval's half-width is t(0.975, 1) |x1 - x2| / 2 = 12.7062 |x1 - x2| / 2,
  // so 6.3531 s for haptic {1, 2} and passive {3, 2}, 12.7062 s for the differences {-2, 0}.
  EXPECT_EQ(following_report_md(test::short_scenario(), result(), {}),
            "# short\n\n"
            "Car-following run, seed 5: the haptic pedal trained for 120 simulated seconds on driver 0, then tested "
            "on 2 subjects, each driving a 30 s haptic and a passive segment. The effective scenario is "
            "`scenario.toml`; every number below is in `summary.json`.\n\n"
            "## Results\n\n"
            "- Training: 300 decisions, 200 rewarded, 4 penalised, 3 collision steps; 10 of 81 states visited.\n"
            "- Policy: a haptic force in 3 of 81 states (`policy.txt`).\n"
            "- Time in imminent danger (headway < 0.7 s) per segment, mean across subjects: haptic 1.5 s (95 % "
            "interval -4.85 … 7.85 s), passive 2.5 s (95 % interval -3.85 … 8.85 s); paired difference haptic − "
            "passive -1 s (95 % interval -13.7 … 11.7 s) (Student t).\n"
            "- Wilcoxon signed-rank test, passive against haptic danger fractions: n = 1, p = 1 (exact); 1 of 2 "
            "subjects spent less time in danger with the haptic pedal.\n"
            "- Collision steps: haptic 1, passive 3.\n"
            "\n## Figures\n\n"
            "None: `[output] figures` is off and `[render] enabled` is false.\n");
}

TEST(FollowingReport, APolicyFileWithoutSubjectsSaysOnlyWhatThePolicyDoes) {
  FollowingResult r = result();
  r.training.reset();
  r.subjects.clear();
  const std::string md = following_report_md(test::short_scenario(), r, {});
  EXPECT_EQ(md.substr(0, md.find("## Figures")),
            "# short\n\n"
            "Car-following run, seed 5: a policy read from a file. The effective scenario is `scenario.toml`; every "
            "number below is in `summary.json`.\n\n"
            "## Results\n\n"
            "- Policy: a haptic force in 3 of 81 states (`policy.txt`).\n\n");
}

TEST(FollowingReport, ANormalApproximationIsSaid) {
  FollowingResult r = result();
  r.wilcoxon = {30, 400.0, 65.0, 0.0123, false};
  const std::string md = following_report_md(test::short_scenario(), r, {});
  EXPECT_NE(md.find("n = 30, p = 0.0123 (normal approximation); "), std::string::npos) << md;
}

TEST(FollowingReport, FiguresInTheirOrderThenFilmstripsButNoSnapshots) {
  const std::vector<std::string> pictures = {
      "pictures/subject_01_haptic/snapshot_0001.png", kDangerTimeFigure,
      "pictures/subject_01_haptic/filmstrip_seg000.png", kTrainingCurveFigure,
      "pictures/subject_01_passive/filmstrip_seg000.png"};
  const std::string md = following_report_md(test::short_scenario(), result(), pictures);
  EXPECT_EQ(md.substr(md.find("## Figures")),
            "## Figures\n\n"
            "![training curve](pictures/training_curve.png)\n\n"
            "![danger time per subject](pictures/danger_time.png)\n\n"
            "Filmstrips of the test segments (snapshots and a time-series strip):\n\n"
            "- [pictures/subject_01_haptic/filmstrip_seg000.png](pictures/subject_01_haptic/filmstrip_seg000.png)\n"
            "- [pictures/subject_01_passive/filmstrip_seg000.png](pictures/subject_01_passive/filmstrip_seg000.png)\n");
  // Snapshots alone: neither the "None" line nor the filmstrips' heading.
  const std::string only = following_report_md(test::short_scenario(), result(), {pictures[0]});
  EXPECT_EQ(only.substr(only.find("## Figures")), "## Figures\n\n");
}

}  // namespace
}  // namespace satsim::runner
