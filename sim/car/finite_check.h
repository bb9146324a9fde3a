#pragma once
// Which quantity of a car-following step first went non-finite (NaN or ±inf), if any:
// the values that feed the learner's state and reward, the metrics and the logs. The
// pedal environment checks every step and stops the run on the first one (pedal_env.h);
// without it a NaN gap bins as state 0, compares false against every threshold and the
// run ends with plausible-looking numbers.
//
// The order follows the stages of CarFollowingSim::step, so within one step the cause is
// named before what it spread to: pedal and driver commands, then the two cars (after
// the world step), the sensors and the comfort monitor.

#include <optional>
#include <string_view>

#include "sim/car/comfort.h"
#include "sim/car/step_record.h"

namespace satsim::car {

struct NonFiniteQuantity {
  std::string_view name;    // "ego speed"
  std::string_view column;  // "ego_speed_mps": the step-log column or comfort field
  double value = 0.0;
};

std::optional<NonFiniteQuantity> first_non_finite(const StepRecord& r, const ComfortMeasures& c);

}  // namespace satsim::car
