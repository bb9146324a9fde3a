#pragma once
// The haptic pedal as a learning environment, in the gridworld's shape (sim/gridworld):
// an immutable model (PedalEnvModel) and the mutable state of one driving segment
// (PedalEnv), whose step(action) is one learner decision of Section 5.1.
//
// A segment is a fixed stretch of simulated time (a training run, one test segment). It
// holds one or more episodes: an EndEpisode collision ends the episode (the step is
// `terminated`) and reset() starts the next one with a fresh scene, while the segment's
// clock runs on. When the clock reaches the segment's duration the step is `truncated`.
//
// A decision holds one action over several physics steps. It ends on the first step on
// which (a) a collision happened, (b) the episode ended, (c) at least the minimum hold has
// passed and the state bin differs from the one the decision started in, or (d) the cap
// max_hold_s is reached (ours: in steady following a state can last minutes, which would
// otherwise starve the learner of updates). A decision the segment's end cuts short is
// `complete = false` and carries no reinforcer: the runner drops it.
//
// The reinforcer of a complete decision, as the dichotomous pair of Section 3 (at most one
// of them is non-zero, so their sum is the signed reinforcer the learner is fed):
//   penalty = -collision_penalty if a collision happened while it was held; else
//             -danger_penalty x the share of its steps with headway under danger_headway_s
//             (when danger_penalty > 0; ours, off in the paper);
//   reward  = +reward when there is no penalty, workload and impedance were both low over
//             the decision's own steps (comfort.h, DecisionComfort), and its force never
//             acted while the foot was off the gas (a force the foot cannot feel earns no
//             comfort for it); else 0.
//
// After every physics step the quantities that feed learning, metrics and logs must be
// finite (finite_check.h); the first that is not throws NumericalError
// "LABEL, t = 312.467 s: ego speed (ego_speed_mps) is nan" (segment time).
//
// Randomness: the lead's random braking is drawn from PedalSeeds::lead once per segment;
// the first episode's driver noise and glances come from PedalSeeds::sim, each later
// episode's from derive_seed(previous episode's, 1). Nothing here draws from a learner's
// stream.

#include <cstdint>
#include <optional>
#include <string>

#include "sim/car/car_following_sim.h"
#include "sim/car/comfort.h"
#include "sim/car/lead_profile.h"
#include "sim/car/step_record.h"

namespace satsim::car {

// How long a decision holds its action (Section 5.1: 0.66 s in training, 0.25 s in testing).
struct DecisionHold {
  double min_s = 0.25;   // at least this long, then until the state bin changes
  double max_s = 3.0;    // and at most this long; 0 = no cap
};

// What a decision is worth (see above). Magnitudes, all >= 0.
struct DecisionReward {
  double reward = 1.0;
  double collision_penalty = 1.0;
  double danger_penalty = 0.0;
  double danger_headway_s = 0.7;  // Section 5.2's "imminent danger" threshold
};

struct PedalEnvModel {
  CarFollowingParams scene;  // world, cars, pedal, sensors, comfort, glances; scene.seed unused (PedalSeeds)
  LeadProfileSpec lead;      // the lead's speed profile, drawn per segment
  DriverSetup driver;        // who drives the ego car
  double duration_s = 60.0;  // of a segment
  DecisionHold hold;
  DecisionReward reward;
  std::string label = "segment";  // names the segment in errors: "training", "subject 3, haptic segment"
};

struct PedalSeeds {
  std::uint64_t sim = 1;   // driver noise and glances of the first episode
  std::uint64_t lead = 1;  // the lead's random braking
};

// What the agent can observe: the state bin and the continuous quantities it bins, the
// two speeds and the pedal.
struct PedalObservation {
  std::int32_t state_bin = 0;
  double headway_s = 0.0;
  double inverse_ttc_per_s = 0.0;  // > 0 when closing
  double ego_speed_mps = 0.0;
  double lead_speed_mps = 0.0;
  double gap_m = 0.0;
  double pedal_position = 0.0;     // 0 released .. 1 floored
  double foot_force_N = 0.0;
};

PedalObservation observation_of(const StepRecord& r);

// One decision: the record the learner's update needs, and what the runner reports.
struct PedalStep {
  std::int32_t state = 0;        // state bin when the action was chosen
  std::int32_t action = 0;
  PedalObservation next;         // after the decision's last physics step; next.state_bin is theta'
  double reward = 0.0;           // >= 0
  double penalty = 0.0;          // <= 0
  double reinforcer = 0.0;       // the signed value the learner is fed: reward + penalty
  bool complete = false;         // ended by its own rule (false: cut short by the segment's end)
  bool collision = false;        // a collision happened while it was held
  bool terminated = false;       // the episode ended (EndEpisode collision): reset() for the next
  bool truncated = false;        // the segment's time is over
  std::uint64_t steps = 0;       // physics steps it was held
  ComfortMeasures comfort;       // workload and impedance over its own steps
  bool force_off_gas = false;    // a non-zero force acted on a step with the foot off the gas
  double danger_share = 0.0;     // share of its steps with headway under the danger threshold
  double end_time_s = 0.0;       // segment time at the end of its last step
};

// The reinforcer of a complete decision's measures (see above): sets d.reward, d.penalty, d.reinforcer.
void set_reinforcer(const DecisionReward& spec, PedalStep& d);

// One physics step as an observer sees it.
struct PhysicsStep {
  const StepRecord& record;         // as the simulator made it: time_s is the episode's own
  const ComfortMeasures& comfort;   // the sliding-window comfort after this step
  std::uint64_t index = 0;          // 0-based physics step of the segment
  double episode_start_s = 0.0;     // segment time at which this step's episode began
};

// Sees every physics step (the runner's metrics and step log). One virtual call a step.
class StepObserver {
 public:
  virtual ~StepObserver() = default;
  virtual void on_step(const PhysicsStep& step) = 0;
};

class PedalEnv {
 public:
  // The model must outlive the env. No segment runs until reset(seeds).
  explicit PedalEnv(const PedalEnvModel& model, StepObserver* observer = nullptr);
  virtual ~PedalEnv() = default;
  PedalEnv(const PedalEnv&) = delete;
  PedalEnv& operator=(const PedalEnv&) = delete;

  // Starts a segment at time 0: draws the lead profile, builds the first episode's scene.
  // Returns the observation of the scene before any step (both cars at the initial speed,
  // the foot holding the pedal where that speed needs it).
  PedalObservation reset(PedalSeeds seeds);
  // The next episode of the running segment, after a terminated step with time left: a
  // fresh scene, the next episode's seed, the segment clock running on. std::logic_error
  // at any other time.
  PedalObservation reset();

  // Holds `action` (0 none, 1 small, 2 large) for one decision. std::logic_error when the
  // segment is over or the episode has ended (reset() first).
  PedalStep step(std::int32_t action);

  bool truncated() const { return step_ >= total_steps_; }  // the segment's time is over
  double time_s() const;                                    // segment time
  std::uint64_t physics_steps() const { return step_; }     // of the segment so far
  const PedalEnvModel& model() const { return model_; }
  const CarFollowingSim& sim() const { return *sim_; }      // the current episode (after a reset)

 protected:
  // One physics step of the current episode. Virtual only as a test seam: a test poisons
  // a record to reach the finite check.
  virtual const StepRecord& physics_step(CarFollowingSim& sim) { return sim.step(); }

 private:
  PedalObservation start_episode();

  const PedalEnvModel& model_;
  StepObserver* observer_;
  std::uint64_t total_steps_ = 0;
  std::uint64_t min_hold_steps_ = 0;
  std::uint64_t max_hold_steps_ = 0;  // 0: no cap
  std::optional<LeadProfile> lead_;   // of the running segment
  std::optional<CarFollowingSim> sim_;
  std::uint64_t episode_seed_ = 0;
  std::uint64_t step_ = 0;            // physics steps of the segment so far
  std::int32_t state_ = 0;            // state bin the next decision starts in
  double episode_start_s_ = 0.0;
  bool segment_started_ = false;
};

}  // namespace satsim::car
