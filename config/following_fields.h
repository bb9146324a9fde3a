#pragma once
// The plain keys of the car-following scenario's tables (config/fields.h), one list per
// struct: the one list the reader, the effective scenario and the scenarios/README.md key
// table (config/key_table.h) use. Defaults are the structs' own. Where a table fills more than one struct ([learner],
// [reward], [phases.test]) it reads one list per struct, in the order below.

#include <array>

#include "config/fields.h"
#include "config/following_scenario.h"

namespace satsim::config {

// [simulation]; dt_s (or physics_hz) is read beside it.
inline constexpr std::array kSimulationFields{
    number("train_duration_s", &SimulationSpec::train_duration_s, above(0.0), "s",
        "the training drive (Section 5.1: fifteen minutes)"),
    number("test_duration_s", &SimulationSpec::test_duration_s, above(0.0), "s",
        "each of a subject's two test segments"),
};

// [road]; on_collision is a choice, read beside it.
inline constexpr std::array kRoadFields{
    number("initial_gap_m", &car::WorldParams::initial_gap_m, open_closed(0.0, 500.0), "m",
        "ego front bumper to lead rear bumper"),
    number("initial_speed_mps", &car::WorldParams::initial_speed_mps, closed(0.0, 60.0), "m/s", "both cars"),
    number("reset_gap_m", &car::WorldParams::reset_gap_m, open_closed(0.0, 500.0), "m",
        "the gap after a collision with `on_collision = \"reset_gap\"`"),
};

// [vehicles.lead] and [vehicles.ego].
inline constexpr std::array kVehicleFields{
    number("mass_kg", &car::VehicleParams::mass_kg, closed(100.0, 40000.0), "kg", "each car's mass"),
    number("drag_coefficient", &car::VehicleParams::drag_coefficient, closed(0.0, 2.0), "",
        "aerodynamic drag coefficient"),
    number("frontal_area_m2", &car::VehicleParams::frontal_area_m2, closed(0.1, 20.0), "m^2", "frontal area"),
    number("rolling_resistance", &car::VehicleParams::rolling_resistance, closed(0.0, 0.1), "",
        "rolling resistance coefficient"),
    number("length_m", &car::VehicleParams::length_m, closed(3.0, 20.0), "m",
        "bumper to bumper, above the 2.8 m wheelbase"),
    number("tyre_friction", &car::VehicleParams::tyre_friction, closed(0.1, 2.0), "",
        "tyre-road friction coefficient"),
};

// [lead]; profile, the schedule and the trace file are read beside it.
inline constexpr std::array kLeadFields{
    number("speed_mps", &car::LeadProfileSpec::constant_speed_mps, closed(0.0, 60.0), "m/s",
        "the `constant` profile's speed"),
};

inline constexpr std::array kRandomBrakingFields{
    number("cruise_speed_mps", &car::RandomBrakingParams::cruise_speed_mps, closed(0.0, 60.0), "m/s",
        "speed between braking events"),
    number("interval_min_s", &car::RandomBrakingParams::interval_min_s, above(0.0), "s",
        "quiet time between events, drawn in [min, max]"),
    number("interval_max_s", &car::RandomBrakingParams::interval_max_s, above(0.0), "s", "at least `interval_min_s`"),
    number("decel_min_mps2", &car::RandomBrakingParams::decel_min_mps2, above(0.0), "m/s^2",
        "an event's deceleration, drawn in [min, max]"),
    number("decel_max_mps2", &car::RandomBrakingParams::decel_max_mps2, open_closed(0.0, 10.0), "m/s^2",
        "at least `decel_min_mps2`"),
    number("duration_min_s", &car::RandomBrakingParams::duration_min_s, above(0.0), "s",
        "an event's duration, drawn in [min, max]"),
    number("duration_max_s", &car::RandomBrakingParams::duration_max_s, above(0.0), "s", "at least `duration_min_s`"),
    number("recovery_accel_mps2", &car::RandomBrakingParams::recovery_accel_mps2, open_closed(0.0, 10.0), "m/s^2",
        "acceleration back to the cruise speed"),
    number("horizon_s", &car::RandomBrakingParams::horizon_s, above(0.0), "s",
        "must cover the longest segment; events are redrawn per segment"),
};

inline constexpr std::array kSinusoidFields{
    number("mean_speed_mps", &car::SinusoidParams::mean_speed_mps, closed(0.0, 60.0), "m/s", "the mean speed"),
    number("amplitude_mps", &car::SinusoidParams::amplitude_mps, closed(0.0, 60.0), "m/s", "at most the mean speed"),
    number("period_s", &car::SinusoidParams::period_s, above(0.0), "s", "the period"),
    number("phase_rad", &car::SinusoidParams::phase_rad, Range{}, "rad", "the phase at time 0"),
};

inline constexpr std::array kStopAndGoFields{
    number("high_speed_mps", &car::StopAndGoParams::high_speed_mps, closed(0.0, 60.0), "m/s",
        "the speed between stops"),
    number("low_speed_mps", &car::StopAndGoParams::low_speed_mps, closed(0.0, 60.0), "m/s", "the speed at a stop"),
    number("cruise_s", &car::StopAndGoParams::cruise_s, above(0.0), "s", "time at the high speed"),
    number("stop_s", &car::StopAndGoParams::stop_s, at_least(0.0), "s", "time at the low speed"),
    number("decel_mps2", &car::StopAndGoParams::decel_mps2, open_closed(0.0, 10.0), "m/s^2", "slowing down"),
    number("accel_mps2", &car::StopAndGoParams::accel_mps2, open_closed(0.0, 10.0), "m/s^2", "speeding up"),
    number("horizon_s", &car::StopAndGoParams::horizon_s, above(0.0), "s", "must cover the longest segment"),
};

inline constexpr std::array kLeadControllerFields{
    number("kp_per_s", &car::LeadControllerParams::kp_per_s, above(0.0), "1/s",
        "the lead's speed controller: proportional gain"),
    number("ki_per_s2", &car::LeadControllerParams::ki_per_s2, at_least(0.0), "1/s^2", "integral gain"),
    number("integral_limit_mps", &car::LeadControllerParams::integral_limit_mps, at_least(0.0), "m/s",
        "anti-windup limit of the integral"),
};

// [drivers.synthetic]: the IDM's exponent (a member of its own struct), then the rest.
inline constexpr std::array kIdmFields{
    number("idm_delta", &car::IdmParams::delta, closed(1.0, 10.0), "",
        "the IDM's acceleration exponent, shared by every synthetic driver"),
};
inline constexpr std::array kSyntheticDriverFields{
    flag("anticipate", &car::SyntheticDriverParams::anticipate,
        "extrapolate the delayed gap to now (the Human Driver Model's anticipation)"),
    number("noise_correlation_s", &car::SyntheticDriverParams::noise_correlation_s, above(0.0), "s",
        "correlation time of the perception errors (Ornstein-Uhlenbeck)"),
    number("noise_smoothing_s", &car::SyntheticDriverParams::noise_smoothing_s, at_least(0.0), "s",
        "low-pass time constant of those errors, so a stiff foot does not jitter"),
    number("brake_margin_mps2", &car::SyntheticDriverParams::brake_margin_mps2, at_least(0.0), "m/s^2",
        "hysteresis around coasting for pedal changes"),
    number("compensation_time_s", &car::SyntheticDriverParams::compensation_time_s, closed(0.0, 600.0), "s",
        "how fast the foot pushes through a haptic force; 0 = never (sim/car/README.md, \"Response to the haptic "
        "force\")"),
    number("max_compensation_N", &car::SyntheticDriverParams::max_compensation_N, closed(0.0, 1000.0), "N",
        "bound of the foot's compensating push"),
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
    number("give_way_share", &car::PopulationParams::give_way_share, unit_interval(), "",
        "share of drivers whose foot gives way to the haptic force (foot modes give way, relax, resist; the two shares sum to at most 1)"),
    number("resist_share", &car::PopulationParams::resist_share, unit_interval(), "",
        "share of drivers whose foot resists it"),
};

// [drivers.distraction]: the haptic alert; the two glance distributions are read beside it.
inline constexpr std::array kHapticAlertFields{
    flag("haptic_alert", &car::HapticAlertParams::enabled,
        "a felt rise of the haptic force by at least `alert_onset_N` ends an eyes-off glance within "
        "`alert_response_s`: the pedal as a tactile cue (sim/car/distraction.h), a hypothesis. It habituates: a "
        "rise is ignored once `alert_habituation_cues` rises were felt recently, each forgotten with time "
        "constant `alert_habituation_recovery_s`"),
    number("alert_onset_N", &car::HapticAlertParams::onset_N, closed(0.001, 1000.0), "N", "the rise that is felt"),
    number("alert_response_s", &car::HapticAlertParams::response_s, closed(0.0, 10.0), "s",
        "from the rise to the eyes on the road"),
    number("alert_habituation_cues", &car::HapticAlertParams::habituation_cues, closed(0.0, 1e6), "",
        "0 = never habituates"),
    number("alert_habituation_recovery_s", &car::HapticAlertParams::habituation_recovery_s, open_closed(0.0, 1e6), "s",
        "time constant of forgetting a cue"),
};

// A glance distribution's keys are "<prefix>_log_sd" and so on (eyes_off, eyes_on); the
// eyes-off median is each driver's draw (drivers.population.eyes_off_median_s).
inline constexpr std::array kLognormalFields{
    number("_median_s", &car::LognormalSeconds::median_s, above(0.0), "s", "the glance's median"),
    number("_log_sd", &car::LognormalSeconds::log_sd, closed(0.0, 3.0), "", "the sd of its log"),
    number("_min_s", &car::LognormalSeconds::min_s, above(0.0), "s", "shortest glance"),
    number("_max_s", &car::LognormalSeconds::max_s, above(0.0), "s", "longest glance"),
};

// [drivers.scripted]: its settings and its stiff foot; the script itself is read beside them.
inline constexpr std::array kScriptedDriverFields{
    number("speed_time_constant_s", &car::ScriptedDriverParams::speed_time_constant_s, open_closed(0.0, 60.0), "s",
        "speed-schedule feedback a = (v_ref - v)/tau + dv_ref/dt, clipped"),
    number("max_accel_mps2", &car::ScriptedDriverParams::max_accel_mps2, open_closed(0.0, 10.0), "m/s^2",
        "the clip of that feedback"),
    number("foot_transfer_s", &car::ScriptedDriverParams::foot_transfer_s, closed(0.0, 5.0), "s",
        "gas-to-brake transfer (speed schedule)"),
    number("brake_margin_mps2", &car::ScriptedDriverParams::brake_margin_mps2, closed(0.0, 10.0), "m/s^2",
        "its hysteresis"),
};
inline constexpr std::array kTrackingFootFields{
    number("tracking_stiffness_Npm", &car::FootAdmittance::stiffness_Npm, open_closed(0.0, 1e5), "N/m",
        "the stiff foot that follows the script"),
    number("tracking_damping_Nspm", &car::FootAdmittance::damping_Nspm, closed(0.0, 1e4), "N s/m", "its damping"),
};

// [pedal]; haptic_forces_N is a list, read beside it.
inline constexpr std::array kPedalFields{
    number("travel_m", &car::PedalParams::travel_m, open_closed(0.0, 0.5), "m", "pad travel from released to floored"),
    number("moving_mass_kg", &car::PedalParams::moving_mass_kg, open_closed(0.0, 20.0), "kg",
        "pedal arm plus the resting foot and shank, referred to the pad"),
    number("spring_preload_N", &car::PedalParams::spring_preload_N, closed(0.0, 500.0), "N",
        "the return spring's force when released"),
    number("spring_stiffness_Npm", &car::PedalParams::spring_stiffness_Npm, closed(0.0, 100000.0), "N/m",
        "the return spring's stiffness"),
    number("damping_Nspm", &car::PedalParams::damping_Nspm, closed(0.0, 10000.0), "N s/m", "viscous damping of the linkage"),
    integer("substeps", &car::PedalParams::substeps, 1, 64, "count", "pedal substeps per physics step"),
};

// [learner]: the learner's own parameters (alpha, a constant here, is read beside them),
// then the decisions' holds; algorithm, seed and the sensors' bin edges are read beside.
inline constexpr std::array kFollowingLearnerParamFields{
    number("gamma", &learner::LearnerParams::gamma, closed(0.0, 1.0), "", "the discount"),
    number("tremble_H", &learner::LearnerParams::tremble_H, at_least(0.0), "",
        "H, the tremble's scale at the start; 0 = no tremble"),
    number("tremble_decay", &learner::LearnerParams::tremble_decay, open_closed(0.0, 1.0), "", "H_t = H decay^t"),
    number("caution_q", &learner::LearnerParams::caution_q, at_least(0.0), "", "satisficing means mu_A >= q mu_R"),
    number("initial_value", &learner::LearnerParams::initial_value, at_least(0.0), "", "G = L at start"),
};
inline constexpr std::array kDecisionFields{
    number("train_hold_s", &FollowingLearnerSpec::train_hold_s, closed(0.0, 60.0), "s",
        "an action holds at least this long while training, and until the state changes (Section 5.1: 0.66 s)"),
    number("test_hold_s", &FollowingLearnerSpec::test_hold_s, closed(0.0, 60.0), "s",
        "the same while testing (Section 5.1: 0.25 s)"),
    number("max_hold_s", &FollowingLearnerSpec::max_hold_s, closed(0.0, 3600.0), "s",
        "0 (no cap) or at least both holds: the longest hold"),
    integer("min_tries_per_action", &FollowingLearnerSpec::min_tries_per_action, 0, 100, "count",
        "a departure from Section 5.1: training tries every action of a state this many times, in random order, "
        "before exploring its strongly satisficing set (breaks the reward-rich lock-in; "
        "docs/results/paper-section5.md). `section5.toml` uses 3"),
};

// [phases.train].
inline constexpr std::array kTrainPhaseFields{
    flag("distracted", &TrainPhaseSpec::distracted, "the trainer does the secondary task"),
    number("time_headway_s", &TrainPhaseSpec::time_headway_s, closed(0.0, 5.0), "s",
        "> 0 replaces the synthetic trainer's drawn desired time headway (population member 0; the subjects keep "
        "their draws); 0 = as drawn"),
};

// [phases.test]
inline constexpr std::array kTestPhaseFields{
    integer("subjects", &PhaseSpec::subjects, 1, 1000, "count",
        "distracted drivers tested, population members 1 .. N"),
    flag("distracted", &PhaseSpec::subjects_distracted, "the secondary task while testing"),
    flag("common_seeds", &PhaseSpec::common_seeds,
        "both segments of a subject get the same lead-braking and driver-noise draws, so haptic vs passive differ "
        "only by the pedal (a paired, common-random-numbers design). With `false` each segment has its own draws, "
        "as two real drives would: imminent danger is rare (about 0.2 % of passive time, a few lead-braking "
        "events per segment), so the comparison is then dominated by which segment drew the harder braking — a "
        "policy that never applies force showed \"reductions\" of 94, 63, 24 and 49 % on seeds 1-4"),
    number("effort_margin_N", &PhaseSpec::effort_margin_N, closed(0.0, 100.0), "N",
        "workload non-inferiority, stated before the run: the haptic segments' mean foot effort may exceed the "
        "passive ones' by at most max(share x passive, margin). 1 N is 5 % of the pedal's 20 N preload"),
    number("effort_margin_share", &PhaseSpec::effort_margin_share, closed(0.0, 10.0), "share",
        "the share in that rule"),
    number("reversal_margin_per_s", &PhaseSpec::reversal_margin_per_s, closed(0.0, 100.0), "1/s",
        "the same rule for the pedal reversal rate (control activity)"),
    number("reversal_margin_share", &PhaseSpec::reversal_margin_share, closed(0.0, 10.0), "share", "its share"),
    number("danger_headway_s", &PhaseSpec::danger_headway_s, above(0.0), "s", "\"imminent danger\" below it"),
};

// [reward]: the comfort thresholds (RewardSpec::comfort), then the reinforcers.
inline constexpr std::array kComfortFields{
    number("window_s", &car::ComfortParams::window_s, open_closed(0.0, 60.0), "s",
        "the per-step log's `reward` and the segments' comfort metrics are means over it (a decision's reward is "
        "judged over its own steps)"),
    number("effort_low_N", &car::ComfortParams::effort_low_N, above(0.0), "N",
        "workload low needs effort below it ..."),
    number("reversal_low_per_s", &car::ComfortParams::reversal_low_per_s, above(0.0), "1/s",
        "... and pedal reversals below it"),
    number("impedance_low_N", &car::ComfortParams::impedance_low_N, above(0.0), "N", "impedance low"),
    number("reversal_deadband_per_s", &car::ComfortParams::reversal_deadband_per_s, at_least(0.0), "travel/s",
        "pedal speed below which a reversal's sign is not set"),
    number("intent_deadband", &car::ComfortParams::intent_deadband, at_least(0.0), "travel",
        "target - position counted as pressing"),
};
inline constexpr std::array kReinforcerFields{
    number("reward", &RewardSpec::reward, above(0.0), "reinforcer", "a comfortable decision"),
    number("collision_penalty", &RewardSpec::collision_penalty, above(0.0), "reinforcer",
        "given as -collision_penalty"),
    number("danger_penalty", &RewardSpec::danger_penalty, closed(0.0, 1e6), "reinforcer",
        "a departure from Section 5.1 (collisions only): > 0 gives a decision that spent time under "
        "`phases.test.danger_headway_s` the reinforcer -danger_penalty x that share of its steps"),
};

inline constexpr std::array kFollowingOutputFields{
    number("log_rate_hz", &OutputSpec::log_rate_hz, closed(0.0, 10000.0), "Hz",
        "rows per simulated second in the CSV logs (every `round(1/(rate dt))`-th physics step); 0 = every step. "
        "At 10 Hz the Section 5 run writes about 23 MB of logs"),
    flag("segment_logs", &OutputSpec::segment_logs, "a CSV per test segment (the training log is always written)"),
    flag("figures", &OutputSpec::figures,
        "`pictures/training_curve.png`, `policy_map.png`, `danger_time.png`, linked from `report.md`"),
    number("checkpoint_every_s", &OutputSpec::checkpoint_every_s, closed(0.0, 1e9), "s (wall)",
        "`satsim run` saves a checkpoint at the first boundary (end of training, end of a subject) after this "
        "long; 0 = only when stopped. Changes no result ([checkpoints](#checkpoints-and---resume))"),
};

// [render]; camera is a choice, read beside it.
inline constexpr std::array kRenderFields{
    flag("enabled", &RenderSpec::enabled,
        "the run draws the first `subjects` subjects' two test segments into "
        "`pictures/subject_NN_{haptic,passive}/`: a snapshot every `every_s` and at events (collision, entering "
        "imminent danger, a change of haptic action, at most one of a kind per `every_s`/2), and one filmstrip "
        "with a time-series strip per segment, from the segment's log (so `satsim render` on that log draws the "
        "same). Needs `output.segment_logs`"),
    number("every_s", &RenderSpec::every_s, above(0.0), "s", "a snapshot this often"),
    integer("width", &RenderSpec::width, 16, 8192, "px", "picture width"),
    integer("height", &RenderSpec::height, 16, 8192, "px", "picture height"),
    integer("subjects", &RenderSpec::subjects, 0, 1000, "count", "how many subjects are drawn"),
};

}  // namespace satsim::config
