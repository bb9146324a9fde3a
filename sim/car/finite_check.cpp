#include "sim/car/finite_check.h"

#include <cmath>

namespace satsim::car {

std::optional<NonFiniteQuantity> first_non_finite(const StepRecord& r, const ComfortMeasures& c) {
  // The common case in straight-line compares; the table below only names the culprit.
  using std::isfinite;
  if (isfinite(r.pedal_position) && isfinite(r.brake_pedal) && isfinite(r.foot_force_N) &&
      isfinite(r.haptic_force_N) && isfinite(r.lead_position_m) && isfinite(r.lead_speed_mps) &&
      isfinite(r.lead_accel_mps2) && isfinite(r.ego_position_m) && isfinite(r.ego_speed_mps) &&
      isfinite(r.ego_accel_mps2) && isfinite(r.gap_m) && isfinite(r.headway_s) && isfinite(r.inverse_ttc_per_s) &&
      isfinite(c.effort_N) && isfinite(c.reversal_rate_per_s) && isfinite(c.impedance_N)) [[likely]]
    return std::nullopt;
  const NonFiniteQuantity checked[] = {
      {"pedal position", "pedal_position", r.pedal_position},
      {"brake pedal", "brake_pedal", r.brake_pedal},
      {"foot force", "foot_force_N", r.foot_force_N},
      {"haptic force", "haptic_force_N", r.haptic_force_N},
      {"lead position", "lead_position_m", r.lead_position_m},
      {"lead speed", "lead_speed_mps", r.lead_speed_mps},
      {"lead acceleration", "lead_accel_mps2", r.lead_accel_mps2},
      {"ego position", "ego_position_m", r.ego_position_m},
      {"ego speed", "ego_speed_mps", r.ego_speed_mps},
      {"ego acceleration", "ego_accel_mps2", r.ego_accel_mps2},
      {"gap", "gap_m", r.gap_m},
      {"headway", "headway_s", r.headway_s},
      {"inverse TTC", "inverse_ttc_per_s", r.inverse_ttc_per_s},
      {"comfort effort", "effort_N", c.effort_N},
      {"comfort reversal rate", "reversal_rate_per_s", c.reversal_rate_per_s},
      {"comfort impedance", "impedance_N", c.impedance_N},
  };
  for (const NonFiniteQuantity& q : checked)
    if (!isfinite(q.value)) return q;
  return std::nullopt;
}

}  // namespace satsim::car
