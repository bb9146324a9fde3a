#pragma once
// The haptic gas pedal: one degree of freedom with inertia, a passive return spring,
// damping and end stops. Its position is the throttle command.
//
// Coordinates: position 0 = released .. 1 = floored, measured at the foot pad along
// its arc; travel_m converts to metres (60 mm of pad travel, typical of a floor-hinged
// pedal turning about 18 degrees). Forces are at the pad, positive toward the floor.
// The haptic actuator adds force toward neutral (released), i.e. against the foot.

#include <array>

namespace satsim::car {

struct PedalParams {
  double travel_m = 0.06;              // pad travel from released to floored
  // Pedal arm plus the resting foot and shank referred to the pad. The foot rides on the
  // pedal, so its mass moves with it; with 1 kg the pedal-foot mode of a relaxed foot
  // (1.5 kN/m with the spring) is near 6 Hz.
  double moving_mass_kg = 1.0;
  double spring_preload_N = 20.0;      // return spring force when released
  double spring_stiffness_Npm = 333.3; // 20 N more over 60 mm: about 40 N floored
  double damping_Nspm = 15.0;          // viscous damping of the linkage (zeta ~0.4 unloaded)
  // Haptic actions 0/1/2: none, small, large extra force toward neutral. 10 N is half the
  // preload, clearly felt but easy to override; 25 N exceeds the preload, comparable to
  // the whole spring at mid travel, so a relaxed foot is pushed back noticeably.
  std::array<double, 3> haptic_forces_N = {0.0, 10.0, 25.0};
  // Sub-steps per call: the foot (6 kN/m resisting, 20 kN/m for the scripted tracking
  // foot: 80-140 rad/s on 1 kg) is far stiffer than the car, so each 1/120 s step is split
  // in four; with semi-implicit Euler (velocity first, damping implicit) omega*dt_sub =
  // 0.17-0.30, far inside the stability limit of 2 and accurate to a few per cent in phase.
  int substeps = 4;
};

// Mutable pedal state.
struct PedalState {
  double position = 0.0;         // 0..1
  double velocity_per_s = 0.0;   // d(position)/dt
};

// What the foot does during one step: a spring-damper pulling the pad toward
// target_position plus a feed-forward force. stiffness = damping = 0 gives a pure force
// input of feedforward_N; all zero is a lifted foot.
struct FootCommand {
  double target_position = 0.0;   // 0..1
  double feedforward_N = 0.0;     // force the foot applies at the target (holds the spring)
  double stiffness_Npm = 0.0;     // foot admittance stiffness, N per metre of pad travel
  double damping_Nspm = 0.0;      // foot damping, N s per metre
};

struct PedalStepResult {
  double foot_force_N = 0.0;      // mean foot force over the step (>= 0: a foot only pushes)
  double haptic_force_N = 0.0;    // actuator force applied (toward neutral)
};

// Passive spring force at a position (0..1), N.
double pedal_spring_force_N(const PedalParams& p, double position);

// Actuator force of a learner action 0, 1 or 2; throws std::out_of_range otherwise.
double pedal_haptic_force_N(const PedalParams& p, int action);

// Foot force the command produces at a pedal state (clamped at 0: the foot cannot pull).
double foot_force_N(const PedalParams& p, const FootCommand& foot, const PedalState& s);

// Advances the pedal by dt_s in p.substeps semi-implicit Euler sub-steps (velocity first,
// damping implicit, then position), with inelastic end stops at 0 and 1.
PedalStepResult pedal_step(const PedalParams& p, PedalState& s, const FootCommand& foot,
                           double haptic_force_N, double dt_s);

// Throws std::invalid_argument naming the first field out of range.
void check_pedal_params(const PedalParams& p);

}  // namespace satsim::car
