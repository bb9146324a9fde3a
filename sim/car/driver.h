#pragma once
// What every driver shares: the observation it gets each step, the commands it gives
// (a foot command on the gas pedal and a brake pedal position), the foot's admittance
// modes, and the inversion of the powertrain from a wanted acceleration to pedals.

#include <string>

#include "sim/car/pedal.h"
#include "sim/car/vehicle_params.h"

namespace satsim::car {

// True state handed to the driver each step (before noise and delay).
struct DriverObservation {
  double time_s = 0.0;
  double ego_speed_mps = 0.0;
  double lead_speed_mps = 0.0;
  double gap_m = 0.0;                 // ego front bumper to lead rear bumper
  double pedal_position = 0.0;        // where the gas pedal is now
};

struct DriverOutput {
  FootCommand foot;                   // on the gas pedal (all zero: foot off the gas)
  double brake = 0.0;                 // brake pedal 0..1
  bool foot_on_gas = true;            // false while braking or moving between pedals
  double wanted_accel_mps2 = 0.0;     // the intent behind the pedals
};

// The neuromuscular admittance of the foot on the gas pedal: how hard it pulls the
// pedal toward where the driver wants it. With the pedal's spring (333 N/m) and 1 kg:
//   give way  700 N/m total  -> a 25 N haptic force moves the pedal 36 mm (0.6 of travel)
//   relax    1533 N/m total  -> 16 mm (0.27)
//   resist   6333 N/m total  -> 4 mm (0.07), and the foot force rises by ~24 N instead.
// Damping gives a damping ratio of about 0.7 in each mode.
enum class FootMode { GiveWay = 0, Relax = 1, Resist = 2 };

struct FootAdmittance {
  double stiffness_Npm = 1200.0;
  double damping_Nspm = 40.0;
};

struct FootParams {
  FootMode mode = FootMode::Relax;
  FootAdmittance give_way = {367.0, 22.0};
  FootAdmittance relax = {1200.0, 40.0};
  FootAdmittance resist = {6000.0, 95.0};
  const FootAdmittance& active() const {
    return mode == FootMode::GiveWay ? give_way : mode == FootMode::Resist ? resist : relax;
  }
};

// Throws std::invalid_argument("<field>.stiffness_Npm is out of range", or damping_Nspm)
// unless stiffness is in (0, 1e5] N/m and damping in [0, 1e4] N s/m: a foot of no
// stiffness never pulls the pedal toward its target, and 100 kN/m (5x the scripted
// tracking foot) keeps omega * h = 0.66 on 1 kg at 120 Hz and 4 substeps, inside the
// pedal integrator's stability limit of 2.
void check_foot_admittance(const FootAdmittance& foot, const std::string& field);

// The foot pressing the gas pedal toward `position`, holding the passive spring there.
FootCommand foot_on_gas(const PedalParams& pedal, const FootAdmittance& foot, double position);

// Throttle in [0, 1] that gives `accel_mps2` at `speed_mps` on a level road:
// engine_force_N(u, v) = m a + drag + rolling. engine_force_N is linear in u (one
// evaluation at u = 1 suffices); a bisection refines it in case a future map is not.
// Returns 0 when even coasting is faster, 1 when full throttle is not enough.
double throttle_for_accel(const VehicleParams& v, double accel_mps2, double speed_mps);

// Brake pedal in [0, 1] for a wanted deceleration beyond coasting (accel < 0).
double brake_for_accel(const VehicleParams& v, double accel_mps2, double speed_mps);

// Which pedal the foot is on, with the transfer time between them (during which neither
// pedal is pressed). The foot moves to the brake when the wanted deceleration exceeds
// coasting by more than margin, and back when it falls short of coasting by margin.
class FootPlacement {
 public:
  enum class Where { Gas, ToBrake, Brake, ToGas };
  FootPlacement(double transfer_s, double margin_mps2) : transfer_s_(transfer_s), margin_mps2_(margin_mps2) {}

  // Decides with the wanted acceleration and the coasting deceleration (>= 0).
  void decide(double wanted_accel_mps2, double coast_decel_mps2);
  // Advances the transfer clock.
  void advance(double dt_s);
  Where where() const { return where_; }

 private:
  double transfer_s_;
  double margin_mps2_;
  Where where_ = Where::Gas;
  double transfer_left_s_ = 0.0;
};

// Pedal commands for a wanted acceleration given where the foot is.
DriverOutput pedal_commands(const VehicleParams& vehicle, const PedalParams& pedal,
                            const FootAdmittance& foot, FootPlacement::Where where,
                            double wanted_accel_mps2, double speed_mps);

}  // namespace satsim::car
