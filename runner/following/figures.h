#pragma once
// The figures of a car-following run (written under pictures/ when [output] figures = true):
//   pictures/training_curve.png  the training run against simulated time, in windows of
//       kTrainingWindow_s: the share of time the comfort reward was earned, the share of
//       time under the danger headway (what reward.danger_penalty penalises) and the share
//       with a haptic force on; collisions (penalised always) as dashed lines where the log
//       caught them, and their count in the title. Drawn from
//       logs/train.csv as written, so a resumed run draws the same. One run: no interval.
//   pictures/policy_map.png      the learned 9 x 9 policy (render/policy_map.h): the test
//       action per headway x inverse-TTC bin, bins never visited in training crossed out,
//       and μA / μR per action.
//   pictures/danger_time.png     per subject, seconds under the danger headway in the
//       haptic and the passive segment, and their means with 95 % intervals (Student t
//       across subjects).
// A run without training (a policy file) has no training curve; one without subjects no
// danger figure.

#include <map>
#include <cstdint>
#include <string>
#include <vector>

#include "config/following_scenario.h"
#include "render/line_chart.h"
#include "render/policy_map.h"
#include "runner/following/experiment.h"
#include "sim/car/step_record.h"

namespace satsim::runner {

inline constexpr double kTrainingWindow_s = 30.0;
inline constexpr const char* kTrainingCurveFigure = "pictures/training_curve.png";
inline constexpr const char* kPolicyMapFigure = "pictures/policy_map.png";
inline constexpr const char* kDangerTimeFigure = "pictures/danger_time.png";

// `collision_steps` is the training's count (TrainingResult::metrics), shown in the title:
// a decimated log can miss a one-step collision.
render::LineChart training_curve_chart(const config::FollowingScenario& s, const std::vector<car::StepRecord>& log,
                                       std::uint64_t collision_steps);
render::PolicyMap policy_map(const config::FollowingScenario& s, const FollowingResult& r);
render::LineChart danger_time_chart(const config::FollowingScenario& s, const FollowingResult& r);

// Every figure of a finished run: file name -> PNG bytes. Throws std::runtime_error naming
// [output] figures = false when off-screen rendering is not available.
std::map<std::string, std::string> following_figures(const config::FollowingScenario& s, const FollowingResult& r);

}  // namespace satsim::runner
