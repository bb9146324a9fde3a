#pragma once
// The plain keys of the car-following scenario's tables (config/fields.h), one list per
// struct: the one list the reader, the effective scenario and the scenarios/README.md check
// use. Defaults are the structs' own. Where a table fills more than one struct ([learner],
// [reward], [phases.test]) it reads one list per struct, in the order below.

#include <array>

#include "config/fields.h"
#include "config/following_scenario.h"

namespace satsim::config {

// [simulation]; dt_s (or physics_hz) is read beside it.
inline constexpr std::array kSimulationFields{
    number("train_duration_s", &SimulationSpec::train_duration_s, above(0.0), "s"),
    number("test_duration_s", &SimulationSpec::test_duration_s, above(0.0), "s"),
};

// [road]; on_collision is a choice, read beside it.
inline constexpr std::array kRoadFields{
    number("initial_gap_m", &car::WorldParams::initial_gap_m, open_closed(0.0, 500.0), "m"),
    number("initial_speed_mps", &car::WorldParams::initial_speed_mps, closed(0.0, 60.0), "m/s"),
    number("reset_gap_m", &car::WorldParams::reset_gap_m, open_closed(0.0, 500.0), "m"),
};

// [vehicles.lead] and [vehicles.ego].
inline constexpr std::array kVehicleFields{
    number("mass_kg", &car::VehicleParams::mass_kg, closed(100.0, 40000.0), "kg"),
    number("drag_coefficient", &car::VehicleParams::drag_coefficient, closed(0.0, 2.0)),
    number("frontal_area_m2", &car::VehicleParams::frontal_area_m2, closed(0.1, 20.0), "m^2"),
    number("rolling_resistance", &car::VehicleParams::rolling_resistance, closed(0.0, 0.1)),
    number("length_m", &car::VehicleParams::length_m, closed(3.0, 20.0), "m"),  // above the 2.8 m wheelbase
    number("tyre_friction", &car::VehicleParams::tyre_friction, closed(0.1, 2.0)),
};

// [lead]; profile, the schedule and the trace file are read beside it.
inline constexpr std::array kLeadFields{
    number("speed_mps", &car::LeadProfileSpec::constant_speed_mps, closed(0.0, 60.0), "m/s"),
};

inline constexpr std::array kRandomBrakingFields{
    number("cruise_speed_mps", &car::RandomBrakingParams::cruise_speed_mps, closed(0.0, 60.0), "m/s"),
    number("interval_min_s", &car::RandomBrakingParams::interval_min_s, above(0.0), "s"),
    number("interval_max_s", &car::RandomBrakingParams::interval_max_s, above(0.0), "s"),
    number("decel_min_mps2", &car::RandomBrakingParams::decel_min_mps2, above(0.0), "m/s^2"),
    number("decel_max_mps2", &car::RandomBrakingParams::decel_max_mps2, open_closed(0.0, 10.0), "m/s^2"),
    number("duration_min_s", &car::RandomBrakingParams::duration_min_s, above(0.0), "s"),
    number("duration_max_s", &car::RandomBrakingParams::duration_max_s, above(0.0), "s"),
    number("recovery_accel_mps2", &car::RandomBrakingParams::recovery_accel_mps2, open_closed(0.0, 10.0), "m/s^2"),
    number("horizon_s", &car::RandomBrakingParams::horizon_s, above(0.0), "s"),
};

inline constexpr std::array kSinusoidFields{
    number("mean_speed_mps", &car::SinusoidParams::mean_speed_mps, closed(0.0, 60.0), "m/s"),
    number("amplitude_mps", &car::SinusoidParams::amplitude_mps, closed(0.0, 60.0), "m/s"),
    number("period_s", &car::SinusoidParams::period_s, above(0.0), "s"),
    number("phase_rad", &car::SinusoidParams::phase_rad, Range{}, "rad"),
};

inline constexpr std::array kStopAndGoFields{
    number("high_speed_mps", &car::StopAndGoParams::high_speed_mps, closed(0.0, 60.0), "m/s"),
    number("low_speed_mps", &car::StopAndGoParams::low_speed_mps, closed(0.0, 60.0), "m/s"),
    number("cruise_s", &car::StopAndGoParams::cruise_s, above(0.0), "s"),
    number("stop_s", &car::StopAndGoParams::stop_s, at_least(0.0), "s"),
    number("decel_mps2", &car::StopAndGoParams::decel_mps2, open_closed(0.0, 10.0), "m/s^2"),
    number("accel_mps2", &car::StopAndGoParams::accel_mps2, open_closed(0.0, 10.0), "m/s^2"),
    number("horizon_s", &car::StopAndGoParams::horizon_s, above(0.0), "s"),
};

inline constexpr std::array kLeadControllerFields{
    number("kp_per_s", &car::LeadControllerParams::kp_per_s, above(0.0), "1/s"),
    number("ki_per_s2", &car::LeadControllerParams::ki_per_s2, at_least(0.0), "1/s^2"),
    number("integral_limit_mps", &car::LeadControllerParams::integral_limit_mps, at_least(0.0), "m/s"),
};

// [drivers.synthetic]: the IDM's exponent (a member of its own struct), then the rest.
inline constexpr std::array kIdmFields{
    number("idm_delta", &car::IdmParams::delta, closed(1.0, 10.0)),
};
inline constexpr std::array kSyntheticDriverFields{
    flag("anticipate", &car::SyntheticDriverParams::anticipate),
    number("noise_correlation_s", &car::SyntheticDriverParams::noise_correlation_s, above(0.0), "s"),
    number("noise_smoothing_s", &car::SyntheticDriverParams::noise_smoothing_s, at_least(0.0), "s"),
    number("brake_margin_mps2", &car::SyntheticDriverParams::brake_margin_mps2, at_least(0.0), "m/s^2"),
    number("compensation_time_s", &car::SyntheticDriverParams::compensation_time_s, closed(0.0, 600.0), "s"),
    number("max_compensation_N", &car::SyntheticDriverParams::max_compensation_N, closed(0.0, 1000.0), "N"),
};

// [drivers.population]: what each driver draws uniformly from [lo, hi] (a two-number list,
// both ends in `range`, lo <= hi), then the two shares.
struct DrawField {
  std::string_view key;
  car::UniformRange car::PopulationParams::*member;
  Range range;
};
inline constexpr std::array kPopulationDrawFields{
    DrawField{"max_accel_mps2", &car::PopulationParams::max_accel_mps2, closed(0.1, 10.0)},
    DrawField{"comfort_decel_mps2", &car::PopulationParams::comfort_decel_mps2, closed(0.1, 10.0)},
    DrawField{"min_gap_m", &car::PopulationParams::min_gap_m, closed(0.0, 20.0)},
    DrawField{"time_headway_s", &car::PopulationParams::time_headway_s, closed(0.1, 5.0)},
    DrawField{"desired_speed_mps", &car::PopulationParams::desired_speed_mps, closed(1.0, 60.0)},
    DrawField{"reaction_delay_s", &car::PopulationParams::reaction_delay_s, closed(0.0, 3.0)},
    DrawField{"gap_noise_rel_sd", &car::PopulationParams::gap_noise_rel_sd, closed(0.0, 0.5)},
    DrawField{"closing_speed_noise_sd_mps", &car::PopulationParams::closing_speed_noise_sd_mps, closed(0.0, 5.0)},
    DrawField{"foot_transfer_s", &car::PopulationParams::foot_transfer_s, closed(0.0, 2.0)},
    DrawField{"eyes_off_median_s", &car::PopulationParams::eyes_off_median_s, closed(0.1, 10.0)},
};
inline constexpr std::array kPopulationShareFields{
    number("give_way_share", &car::PopulationParams::give_way_share, unit_interval()),
    number("resist_share", &car::PopulationParams::resist_share, unit_interval()),
};

// [drivers.distraction]: the haptic alert; the two glance distributions are read beside it.
inline constexpr std::array kHapticAlertFields{
    flag("haptic_alert", &car::HapticAlertParams::enabled),
    number("alert_onset_N", &car::HapticAlertParams::onset_N, closed(0.001, 1000.0), "N"),
    number("alert_response_s", &car::HapticAlertParams::response_s, closed(0.0, 10.0), "s"),
    number("alert_habituation_cues", &car::HapticAlertParams::habituation_cues, closed(0.0, 1e6)),
    number("alert_habituation_recovery_s", &car::HapticAlertParams::habituation_recovery_s, open_closed(0.0, 1e6), "s"),
};

// A glance distribution's keys are "<prefix>_log_sd" and so on (eyes_off, eyes_on); the
// eyes-off median is each driver's draw (drivers.population.eyes_off_median_s).
inline constexpr std::array kLognormalFields{
    number("_median_s", &car::LognormalSeconds::median_s, above(0.0), "s"),
    number("_log_sd", &car::LognormalSeconds::log_sd, closed(0.0, 3.0)),
    number("_min_s", &car::LognormalSeconds::min_s, above(0.0), "s"),
    number("_max_s", &car::LognormalSeconds::max_s, above(0.0), "s"),
};

// [drivers.scripted]: its settings and its stiff foot; the script itself is read beside them.
inline constexpr std::array kScriptedDriverFields{
    number("speed_time_constant_s", &car::ScriptedDriverParams::speed_time_constant_s, open_closed(0.0, 60.0), "s"),
    number("max_accel_mps2", &car::ScriptedDriverParams::max_accel_mps2, open_closed(0.0, 10.0), "m/s^2"),
    number("foot_transfer_s", &car::ScriptedDriverParams::foot_transfer_s, closed(0.0, 5.0), "s"),
    number("brake_margin_mps2", &car::ScriptedDriverParams::brake_margin_mps2, closed(0.0, 10.0), "m/s^2"),
};
inline constexpr std::array kTrackingFootFields{
    number("tracking_stiffness_Npm", &car::FootAdmittance::stiffness_Npm, open_closed(0.0, 1e5), "N/m"),
    number("tracking_damping_Nspm", &car::FootAdmittance::damping_Nspm, closed(0.0, 1e4), "N s/m"),
};

// [pedal]; haptic_forces_N is a list, read beside it.
inline constexpr std::array kPedalFields{
    number("travel_m", &car::PedalParams::travel_m, open_closed(0.0, 0.5), "m"),
    number("moving_mass_kg", &car::PedalParams::moving_mass_kg, open_closed(0.0, 20.0), "kg"),
    number("spring_preload_N", &car::PedalParams::spring_preload_N, closed(0.0, 500.0), "N"),
    number("spring_stiffness_Npm", &car::PedalParams::spring_stiffness_Npm, closed(0.0, 100000.0), "N/m"),
    number("damping_Nspm", &car::PedalParams::damping_Nspm, closed(0.0, 10000.0), "N s/m"),
    integer("substeps", &car::PedalParams::substeps, 1, 64, "count"),
};

// [learner]: the learner's own parameters (alpha, a constant here, is read beside them),
// then the decisions' holds; algorithm, seed and the sensors' bin edges are read beside.
inline constexpr std::array kFollowingLearnerParamFields{
    number("gamma", &learner::LearnerParams::gamma, closed(0.0, 1.0)),
    number("tremble_H", &learner::LearnerParams::tremble_H, at_least(0.0)),
    number("tremble_decay", &learner::LearnerParams::tremble_decay, open_closed(0.0, 1.0)),
    number("caution_q", &learner::LearnerParams::caution_q, above(0.0)),
    number("initial_value", &learner::LearnerParams::initial_value, above(0.0)),
};
inline constexpr std::array kDecisionFields{
    number("train_hold_s", &FollowingLearnerSpec::train_hold_s, closed(0.0, 60.0), "s"),
    number("test_hold_s", &FollowingLearnerSpec::test_hold_s, closed(0.0, 60.0), "s"),
    number("max_hold_s", &FollowingLearnerSpec::max_hold_s, closed(0.0, 3600.0), "s"),
    integer("min_tries_per_action", &FollowingLearnerSpec::min_tries_per_action, 0, 100, "count"),
};

// [phases.train].
inline constexpr std::array kTrainPhaseFields{
    flag("distracted", &TrainPhaseSpec::distracted),
    number("time_headway_s", &TrainPhaseSpec::time_headway_s, closed(0.0, 5.0), "s"),
};

// [phases.test]
inline constexpr std::array kTestPhaseFields{
    integer("subjects", &PhaseSpec::subjects, 1, 1000, "count"),
    flag("distracted", &PhaseSpec::subjects_distracted),
    flag("common_seeds", &PhaseSpec::common_seeds),
    number("effort_margin_N", &PhaseSpec::effort_margin_N, closed(0.0, 100.0), "N"),
    number("effort_margin_share", &PhaseSpec::effort_margin_share, closed(0.0, 10.0), "share"),
    number("reversal_margin_per_s", &PhaseSpec::reversal_margin_per_s, closed(0.0, 100.0), "1/s"),
    number("reversal_margin_share", &PhaseSpec::reversal_margin_share, closed(0.0, 10.0), "share"),
    number("danger_headway_s", &PhaseSpec::danger_headway_s, above(0.0), "s"),
};

// [reward]: the comfort thresholds (RewardSpec::comfort), then the reinforcers.
inline constexpr std::array kComfortFields{
    number("window_s", &car::ComfortParams::window_s, open_closed(0.0, 60.0), "s"),
    number("effort_low_N", &car::ComfortParams::effort_low_N, above(0.0), "N"),
    number("reversal_low_per_s", &car::ComfortParams::reversal_low_per_s, above(0.0), "1/s"),
    number("impedance_low_N", &car::ComfortParams::impedance_low_N, above(0.0), "N"),
    number("reversal_deadband_per_s", &car::ComfortParams::reversal_deadband_per_s, at_least(0.0), "travel/s"),
    number("intent_deadband", &car::ComfortParams::intent_deadband, at_least(0.0), "travel"),
};
inline constexpr std::array kReinforcerFields{
    number("reward", &RewardSpec::reward, above(0.0), "reinforcer"),
    number("collision_penalty", &RewardSpec::collision_penalty, above(0.0), "reinforcer"),
    number("danger_penalty", &RewardSpec::danger_penalty, closed(0.0, 1e6), "reinforcer"),
};

inline constexpr std::array kFollowingOutputFields{
    number("log_rate_hz", &OutputSpec::log_rate_hz, closed(0.0, 10000.0), "Hz"),
    flag("segment_logs", &OutputSpec::segment_logs),
    flag("figures", &OutputSpec::figures),
    number("checkpoint_every_s", &OutputSpec::checkpoint_every_s, closed(0.0, 1e9), "s (wall)"),
};

// [render]; camera is a choice, read beside it.
inline constexpr std::array kRenderFields{
    flag("enabled", &RenderSpec::enabled),
    number("every_s", &RenderSpec::every_s, above(0.0), "s"),
    integer("width", &RenderSpec::width, 16, 8192, "px"),
    integer("height", &RenderSpec::height, 16, 8192, "px"),
    integer("subjects", &RenderSpec::subjects, 0, 1000, "count"),
};

}  // namespace satsim::config
