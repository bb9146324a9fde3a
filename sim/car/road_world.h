#pragma once
// The physics of the car-following scene: a straight flat road and two cars (lead and
// ego), each a Bullet btRaycastVehicle with four wheels, suspension and tyre friction,
// plus drag and rolling resistance added as forces. RoadWorld owns every Bullet object
// (behind a pimpl, so this header has no Bullet types) and is the mutable state of the
// physics; WorldParams and VehicleParams are the fixed model.
//
// Coordinates: x along the road (forward), z up. Positions reported here are doubles in
// road coordinates; inside, Bullet (single precision) works near the origin: whenever both
// cars are more than kRebaseStep_m down the road, every body is moved back by exactly that
// step and the step is added to a double offset (see README.md, "Float precision").

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "sim/car/vehicle_params.h"

namespace satsim::car {

enum class VehicleId { Lead = 0, Ego = 1 };

enum class CollisionResponse {
  EndEpisode,  // the step with chassis contact is the last: ended() turns true
  ResetGap,    // place the ego reset_gap_m behind the lead at the lead's speed and go on
};

// Names used in scenario files: "end_episode", "reset_gap".
const char* to_string(CollisionResponse r);
std::optional<CollisionResponse> parse_collision_response(std::string_view name);

struct WorldParams {
  double dt_s = 1.0 / 120.0;          // fixed physics step; time = step_count * dt_s
  double initial_gap_m = 40.0;        // ego front bumper to lead rear bumper at t = 0
  double initial_speed_mps = 25.0;    // both cars at t = 0 (90 km/h)
  CollisionResponse on_collision = CollisionResponse::EndEpisode;
  double reset_gap_m = 30.0;          // gap after a ResetGap response
};

// Throws std::invalid_argument naming the field (prefix + "dt_s", ...) when out of range:
// dt_s in (0, 0.05], gaps in (0, 500], initial speed in [0, 60].
void validate(const WorldParams& w, const std::string& prefix = "world.");

// What the pedals ask of one car. throttle and brake are clamped to [0, 1]; a non-zero
// brake overrides the throttle (brake-override logic, and Bullet ignores brakes on a
// wheel with engine force).
struct VehicleControls {
  double throttle = 0.0;  // [0, 1] of the engine's torque map
  double brake = 0.0;     // [0, 1] of max_brake_decel_mps2
};

// Measured at the chassis point on the road below the centre of mass (at ride height): the
// car's motion along the road without the body's pitch and bounce on its springs.
struct VehicleState {
  double position_m = 0.0;  // FRONT bumper along the road (x): road point + length / 2
  double speed_mps = 0.0;   // road point's velocity along x (exactly 0 while held by the brakes)
  double accel_mps2 = 0.0;  // (speed - speed one step ago) / dt_s
};

class RoadWorld {
 public:
  // Every step moves the bodies back by this much once both chassis are beyond it
  // (a power of two, so the float subtraction is exact).
  static constexpr double kRebaseStep_m = 256.0;

  // Builds the road and both cars at ride height, ego front bumper at x = 0, lead rear bumper
  // at initial_gap_m, both at initial_speed_mps. Validates all three parameter sets.
  RoadWorld(const WorldParams& world, const VehicleParams& lead, const VehicleParams& ego);
  ~RoadWorld();
  RoadWorld(RoadWorld&&) noexcept;
  RoadWorld& operator=(RoadWorld&&) noexcept;
  RoadWorld(const RoadWorld&) = delete;
  RoadWorld& operator=(const RoadWorld&) = delete;

  // Controls applied from the next step() on, until changed.
  void set_controls(VehicleId id, const VehicleControls& c);

  // Exactly one fixed step of dt_s (stepSimulation(dt_s, 0)), then collision detection and
  // the configured response. Throws std::logic_error once ended().
  void step();

  std::uint64_t step_count() const;
  double time_s() const;  // step_count() * dt_s

  VehicleState state(VehicleId id) const;
  double bumper_gap_m() const;  // ego front bumper to lead rear bumper (< 0 when overlapping)

  // True while the two chassis touch: a contact with distance < 0 in Bullet's manifolds
  // after the last step (false right after reset_gap).
  bool chassis_contact() const;
  bool collision_this_step() const;      // the last step() detected contact (before any response)
  std::uint64_t collision_count() const; // steps with a detected contact so far
  bool ended() const;                    // EndEpisode response fired

  // The ResetGap response: both cars upright at ride height and at the lead's forward speed,
  // the ego gap_m (> 0) behind the lead; clears contact state.
  void reset_gap(double gap_m);

  // FNV-1a over the bytes of every rigid body's transform (road, lead, ego), chained, plus
  // the rebase offset: equal across runs and processes for equal inputs.
  std::uint64_t transform_hash() const;

  const WorldParams& params() const;
  const VehicleParams& vehicle_params(VehicleId id) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace satsim::car
