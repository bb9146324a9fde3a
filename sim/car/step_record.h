#pragma once
// One row of the car-following log: everything the runner, the renderer and the
// metrics need about one simulation step. Plain data, no Bullet types, so render/
// and runner/ can read logs without linking the physics.
//
// The CSV form of a log has exactly these columns, in this order, with a header row
// (see kStepRecordColumns); format_step_csv / parse_step_csv live with the simulator.

#include <array>
#include <cstdint>
#include <string_view>

namespace satsim::car {

struct StepRecord {
  double time_s = 0.0;              // step * dt_s
  double lead_position_m = 0.0;     // lead's front-bumper position along the road
  double ego_position_m = 0.0;      // ego's front-bumper position along the road
  double lead_speed_mps = 0.0;
  double ego_speed_mps = 0.0;
  double lead_accel_mps2 = 0.0;
  double ego_accel_mps2 = 0.0;
  double gap_m = 0.0;               // ego front bumper to lead rear bumper
  double headway_s = 0.0;           // gap / ego speed (capped, see sensors)
  double inverse_ttc_per_s = 0.0;   // (v_ego - v_lead) / gap; > 0 when closing
  std::int32_t headway_bin = 0;     // 0..8
  std::int32_t inverse_ttc_bin = 0; // 0..8
  std::int32_t state_bin = 0;       // headway_bin * 9 + inverse_ttc_bin, 0..80
  double pedal_position = 0.0;      // gas pedal, 0 = released .. 1 = floored (the throttle command)
  double brake_pedal = 0.0;         // brake pedal, 0 .. 1
  double foot_force_N = 0.0;        // driver's foot force on the gas pedal
  double haptic_force_N = 0.0;      // actuator's extra force toward neutral
  std::int32_t action = 0;          // learner's action: 0 none, 1 small, 2 large
  double reward = 0.0;              // reinforcer given to the learner this step (0 if none)
  std::int32_t eyes_on_road = 1;    // 0 while the driver looks away (secondary task)
  std::int32_t collision = 0;       // 1 on a step with chassis contact
};

inline constexpr std::array<std::string_view, 21> kStepRecordColumns = {
    "time_s",          "lead_position_m", "ego_position_m",    "lead_speed_mps", "ego_speed_mps",
    "lead_accel_mps2", "ego_accel_mps2",  "gap_m",             "headway_s",      "inverse_ttc_per_s",
    "headway_bin",     "inverse_ttc_bin", "state_bin",         "pedal_position", "brake_pedal",
    "foot_force_N",    "haptic_force_N",  "action",            "reward",         "eyes_on_road",
    "collision"};

}  // namespace satsim::car
