#pragma once
// The car-following scenario (mode = "car_following"): everything a Section 5 run
// depends on — the simulation step and durations, road and vehicles, the lead's speed
// profile, the drivers (the trainer and the population of test subjects), the haptic
// pedal, the learner and its decision holds, the phases, the comfort thresholds of the
// reward, placeholders for rendering and regression bands, and the root seed.
// scenarios/README.md documents every key with its unit, default and range. Loaded
// from TOML and written back out as the effective scenario of a run, which reproduces
// the run exactly when run alone (traces and policy paths are inlined or absolute).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "config/expectations.h"
#include "config/toml_reader.h"
#include "learner/learner_params.h"
#include "sim/car/comfort.h"
#include "sim/car/distraction.h"
#include "sim/car/driver_scripted.h"
#include "sim/car/driver_synthetic.h"
#include "sim/car/lead_controller.h"
#include "sim/car/lead_profile.h"
#include "sim/car/pedal.h"
#include "sim/car/population.h"
#include "sim/car/road_world.h"
#include "sim/car/sensors.h"
#include "sim/car/vehicle_params.h"

namespace satsim::config {

// Which lead-speed profile each segment uses (sim/car/lead_profile.h: random braking is
// redrawn per segment from the segment's seed) and how the lead's controller tracks it.
struct LeadSpec : car::LeadProfileSpec {
  car::LeadControllerParams controller;
};

// [simulation]: how long each phase lasts (its step, dt_s, is the world's: car::WorldParams).
struct SimulationSpec {
  double train_duration_s = 900.0;     // Section 5.1: fifteen minutes
  double test_duration_s = 600.0;      // Section 5.2: two 10-minute segments per subject
};

// [vehicles.lead] and [vehicles.ego].
struct VehiclesSpec {
  car::VehicleParams lead;
  car::VehicleParams ego;
};

// [drivers]: who trains (a synthetic driver, population member 0, or a scripted pedal
// trace) and who is tested (the population's other members).
struct DriversSpec {
  enum class Trainer { Synthetic, Scripted };
  Trainer trainer = Trainer::Synthetic;
  car::SyntheticDriverParams synthetic;  // [drivers.synthetic]: the base; population draws override its drawn fields
  car::PopulationParams population;      // count is set to subjects + 1 when run
  car::DistractionParams distraction;    // glance model; `enabled` is decided per phase
  car::ScriptedDriverParams scripted;    // Trainer::Scripted: the trace, inline
};

// [phases.train]
struct TrainPhaseSpec {
  bool distracted = false;             // the trainer does the secondary task while training
  double time_headway_s = 0.0;         // > 0: the synthetic trainer's desired time headway instead of its draw
};

// [phases] and its [phases.test] settings.
struct PhaseSpec {
  enum class Run { All, Train, Test };
  Run run = Run::All;
  TrainPhaseSpec train;
  int subjects = 12;                   // Section 5.2: twelve test subjects
  bool subjects_distracted = true;     // the secondary (math) task during testing
  bool common_seeds = true;            // both segments of a subject see the same lead and noise draws
  std::string policy_file;             // absolute path of a saved table file: test it instead of training
  // Workload non-inferiority, stated before the run: the haptic pedal's mean foot effort may
  // exceed the passive one by at most max(effort_margin_share x passive, effort_margin_N), and
  // its pedal reversal rate (control activity) by max(reversal_margin_share x passive,
  // reversal_margin_per_s). 1 N is 5 % of the pedal's 20 N preload; 10 % is our choice.
  double effort_margin_N = 1.0;
  double effort_margin_share = 0.1;
  double reversal_margin_per_s = 0.1;
  double reversal_margin_share = 0.1;
  double danger_headway_s = 0.7;       // Section 5.2's "imminent danger" threshold (the test's metric, and
                                       // the optional danger penalty's)
};

// The learner and how its decisions map onto the car (runner/following/training.h).
struct FollowingLearnerSpec {
  learner::LearnerParams params;       // alpha constant 0.1 and G = L = 1 by default (Section 5.1)
  double train_hold_s = 0.66;          // minimum hold of a decision in training (Section 5.1)
  double test_hold_s = 0.25;           // ... in testing
  double max_hold_s = 3.0;             // a decision also ends here even if the state has not changed; 0 = never
  // A departure from Section 5.1, off by default (docs/results/paper-section5.md says why one
  // would turn it on):
  int min_tries_per_action = 0;        // training tries every action of a state this many times, in
                                       // random order, before exploring its strongly satisficing set
  std::uint64_t seed = 0;              // > 0: the learner's exploration seed, apart from the root seed
  car::SensorParams sensors;           // its state: the bins of headway and inverse TTC (9 x 9)
};

// [reward]: when a decision is comfortable, and the reinforcers the learner gets.
struct RewardSpec {
  car::ComfortParams comfort;          // the comfort thresholds
  double reward = 1.0;                 // reinforcer of a decision spent entirely comfortable (scaled by the share)
  double collision_penalty = 1.0;      // a decision with a collision gets -collision_penalty
  // A departure from Section 5.1, off by default (docs/results/paper-section5.md):
  double danger_penalty = 0.0;         // > 0: a decision with time under phases.test's danger_headway_s gets
                                       // -danger_penalty x that share (the paper penalises collisions only)
};

struct OutputSpec {
  double log_rate_hz = 10.0;           // per-step CSV rows per simulated second; 0 = every physics step
  bool segment_logs = true;            // one CSV per test segment (the training log is always written)
  bool figures = true;                 // pictures/ training curve, policy map, danger time (runner/following/figures.h)
  double checkpoint_every_s = 60.0;    // `satsim run`: a checkpoint at most this often (wall seconds), at the
                                       // boundaries after training and after a subject; 0 = only on a stop
};

// Pictures of the test segments (render/): snapshots every every_s and at events, and one
// filmstrip with a time-series strip per segment, for the first `subjects` subjects.
struct RenderSpec {
  bool enabled = false;
  double every_s = 10.0;
  int width = 640;
  int height = 360;
  std::string camera = "chase";
  int subjects = 1;                    // how many subjects' two segments are drawn
};

struct FollowingScenario {
  std::string name;
  std::uint64_t seed = 1;
  SimulationSpec simulation;           // the phases' durations
  car::WorldParams world;              // dt_s ([simulation]) and the [road] keys
  VehiclesSpec vehicles;
  LeadSpec lead;
  DriversSpec drivers;
  car::PedalParams pedal;
  FollowingLearnerSpec learner;        // with its state's bins
  PhaseSpec phases;                    // with the test's danger threshold
  RewardSpec reward;                   // comfort thresholds and reinforcers
  OutputSpec output;
  RenderSpec render;
  Expectations expectations;           // checked by `satsim check` (config/expectations.h), not by `satsim run`
};

// Reads and checks a car-following scenario from a parsed document. `base_dir`
// resolves relative trace and policy paths. Throws InputError on any problem.
FollowingScenario read_following_scenario(const Document& doc, const std::filesystem::path& base_dir);

// The effective scenario as TOML: every key with its value, traces inline.
toml::table following_scenario_to_toml(const FollowingScenario& s);

}  // namespace satsim::config
