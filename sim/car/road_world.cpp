#include "sim/car/road_world.h"

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Vehicle/btRaycastVehicle.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>

#include "core/atomic_file.h"
#include "sim/car/powertrain.h"

namespace satsim::car {
namespace {

constexpr int kWheels = 4;

// Collision groups. The chassis only ever touch each other: the wheels carry them on the road
// (by ray), and a chassis reaching the road would mean a rollover, outside this model. Leaving
// the road out of the broadphase saves a plane-box test per car per step (about 15 % of a step).
constexpr int kRoadGroup = 1 << 6;
constexpr int kCarGroup = 1 << 7;

void require(bool ok, const std::string& field, const std::string& rule) {
  if (!ok) throw std::invalid_argument(field + ": must be " + rule);
}

// The road is the plane z = 0. Wheel rays are intersected with it analytically: exact at
// any x, and no broadphase query per wheel per step. The returned object is the ground body
// (Bullet's vehicle uses its own fixed body for the friction anyway).
class FlatRoadRaycaster final : public btVehicleRaycaster {
 public:
  explicit FlatRoadRaycaster(btRigidBody* ground) : ground_(ground) {}

  void* castRay(const btVector3& from, const btVector3& to, btVehicleRaycasterResult& result) override {
    if (from.z() < btScalar(0) || to.z() > btScalar(0) || from.z() == to.z()) return nullptr;
    const btScalar fraction = from.z() / (from.z() - to.z());
    result.m_distFraction = fraction;
    result.m_hitPointInWorld = from.lerp(to, fraction);
    result.m_hitPointInWorld.setZ(0);
    result.m_hitNormalInWorld = btVector3(0, 0, 1);
    return ground_;
  }

 private:
  btRigidBody* ground_;
};

// Geometry derived once from VehicleParams (chassis-local frame: origin at the centre of
// mass, x forward, z up).
struct CarGeometry {
  double box_offset_z_m;   // centre of the collision box above the centre of mass
  double hardpoint_z_m;    // wheel connection points relative to the centre of mass
};

CarGeometry geometry_of(const VehicleParams& v) {
  // At rest each spring carries m*g/4 = k*m*sag (Bullet's stiffness is per unit mass).
  const double sag_m = kGravity_mps2 / (4.0 * v.suspension_stiffness);
  const double hardpoint_height_m = v.suspension_rest_m - sag_m + v.wheel_radius_m;  // above the road
  return {v.ground_clearance_m + 0.5 * v.body_height_m - v.com_height_m, hardpoint_height_m - v.com_height_m};
}

struct Car {
  VehicleParams params;
  std::unique_ptr<btBoxShape> box;
  std::unique_ptr<btCompoundShape> shape;  // holds `box`
  std::unique_ptr<btRigidBody> body;
  std::unique_ptr<btRaycastVehicle> vehicle;
  VehicleControls controls;
  double accel_mps2 = 0.0;

  btVector3 forward() const { return body->getWorldTransform().getBasis().getColumn(0); }

  // The chassis point at road level below the centre of mass (at ride height). Its motion
  // is the car's motion along the road without the body's pitch: when the brakes hold the
  // tyre contacts still, the body still rocks on its springs, and the centre of mass with it.
  btVector3 road_point() const {
    const btTransform& t = body->getWorldTransform();
    return t * btVector3(0, 0, static_cast<btScalar>(-params.com_height_m));
  }
  double road_x() const { return static_cast<double>(road_point().x()); }
  btVector3 road_point_arm() const { return road_point() - body->getCenterOfMassPosition(); }
  // Velocity of the road point along the road (x): no vertical bounce, no pitch.
  double speed_mps() const {
    const btVector3 r = road_point_arm();
    return static_cast<double>(body->getLinearVelocity().x() + body->getAngularVelocity().cross(r).x());
  }
};

void hash_transform(const btTransform& t, std::uint64_t& h) {
  // Component by component: btVector3 carries a fourth, unused float whose bytes are not
  // part of the state.
  std::array<float, 12> f{};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f[static_cast<std::size_t>(r * 3 + c)] = static_cast<float>(t.getBasis()[r][c]);
  for (int k = 0; k < 3; ++k) f[static_cast<std::size_t>(9 + k)] = static_cast<float>(t.getOrigin()[k]);
  h = fnv1a64(std::string_view(reinterpret_cast<const char*>(f.data()), sizeof(f)), h);
}

}  // namespace

const char* to_string(CollisionResponse r) {
  return r == CollisionResponse::ResetGap ? "reset_gap" : "end_episode";
}

std::optional<CollisionResponse> parse_collision_response(std::string_view name) {
  if (name == "end_episode") return CollisionResponse::EndEpisode;
  if (name == "reset_gap") return CollisionResponse::ResetGap;
  return std::nullopt;
}

void validate(const WorldParams& w, const std::string& prefix) {
  require(std::isfinite(w.dt_s) && w.dt_s > 0.0 && w.dt_s <= 0.05, prefix + "dt_s", "in (0, 0.05]");
  require(std::isfinite(w.initial_gap_m) && w.initial_gap_m > 0.0 && w.initial_gap_m <= 500.0,
          prefix + "initial_gap_m", "in (0, 500]");
  require(std::isfinite(w.initial_speed_mps) && w.initial_speed_mps >= 0.0 && w.initial_speed_mps <= 60.0,
          prefix + "initial_speed_mps", "in [0, 60]");
  require(w.on_collision == CollisionResponse::EndEpisode || w.on_collision == CollisionResponse::ResetGap,
          prefix + "on_collision", "EndEpisode or ResetGap");
  require(std::isfinite(w.reset_gap_m) && w.reset_gap_m > 0.0 && w.reset_gap_m <= 500.0, prefix + "reset_gap_m",
          "in (0, 500]");
}

struct RoadWorld::Impl {
  WorldParams params;
  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  btStaticPlaneShape ground_shape{btVector3(0, 0, 1), 0};
  std::unique_ptr<btRigidBody> ground;
  std::unique_ptr<FlatRoadRaycaster> raycaster;
  std::array<Car, 2> cars;  // indexed by VehicleId
  double offset_m = 0.0;    // road x of Bullet's x = 0 (a multiple of kRebaseStep_m)
  std::uint64_t steps = 0;
  std::uint64_t collisions = 0;
  bool contact = false;
  bool collided = false;
  bool is_ended = false;

  Impl(const WorldParams& w, const VehicleParams& lead, const VehicleParams& ego) : params(w) {
    world.setGravity(btVector3(0, 0, static_cast<btScalar>(-kGravity_mps2)));
    btRigidBody::btRigidBodyConstructionInfo info(0, nullptr, &ground_shape);
    ground = std::make_unique<btRigidBody>(info);
    world.addRigidBody(ground.get(), kRoadGroup, 0);
    raycaster = std::make_unique<FlatRoadRaycaster>(ground.get());
    build_car(car(VehicleId::Lead), lead);
    build_car(car(VehicleId::Ego), ego);
    // Ego front bumper at x = 0; lead rear bumper initial_gap_m ahead.
    const double ego_com_x = -0.5 * ego.length_m;
    const double lead_com_x = w.initial_gap_m + 0.5 * lead.length_m;
    place(car(VehicleId::Lead), lead_com_x, w.initial_speed_mps);
    place(car(VehicleId::Ego), ego_com_x, w.initial_speed_mps);
  }

  ~Impl() {
    for (Car& c : cars) {
      if (c.vehicle) world.removeAction(c.vehicle.get());
      if (c.body) world.removeRigidBody(c.body.get());
    }
    if (ground) world.removeRigidBody(ground.get());
  }

  Car& car(VehicleId id) { return cars[static_cast<std::size_t>(id)]; }
  const Car& car(VehicleId id) const { return cars[static_cast<std::size_t>(id)]; }

  void build_car(Car& c, const VehicleParams& v) {
    c.params = v;
    const CarGeometry g = geometry_of(v);
    c.box = std::make_unique<btBoxShape>(btVector3(static_cast<btScalar>(0.5 * v.length_m),
                                                   static_cast<btScalar>(0.5 * v.width_m),
                                                   static_cast<btScalar>(0.5 * v.body_height_m)));
    c.shape = std::make_unique<btCompoundShape>();
    btTransform box_local;
    box_local.setIdentity();
    box_local.setOrigin(btVector3(0, 0, static_cast<btScalar>(g.box_offset_z_m)));
    c.shape->addChildShape(box_local, c.box.get());

    const auto mass = static_cast<btScalar>(v.mass_kg);
    btVector3 inertia(0, 0, 0);
    c.shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, c.shape.get(), inertia);
    info.m_linearDamping = 0;   // drag is added explicitly
    info.m_angularDamping = 0;
    c.body = std::make_unique<btRigidBody>(info);
    c.body->setActivationState(DISABLE_DEACTIVATION);  // a parked car must still wake
    world.addRigidBody(c.body.get(), kCarGroup, kCarGroup);

    btRaycastVehicle::btVehicleTuning tuning;
    tuning.m_suspensionStiffness = static_cast<btScalar>(v.suspension_stiffness);
    tuning.m_suspensionCompression = static_cast<btScalar>(v.damping_compression);
    tuning.m_suspensionDamping = static_cast<btScalar>(v.damping_relaxation);
    tuning.m_maxSuspensionTravelCm = static_cast<btScalar>(100.0 * v.max_suspension_travel_m);
    tuning.m_frictionSlip = static_cast<btScalar>(v.tyre_friction);
    // Bullet's 6000 N default would clip a 1600 kg car's static load plus any dynamic load:
    // allow three times the static load per wheel.
    tuning.m_maxSuspensionForce = static_cast<btScalar>(3.0 * v.mass_kg * kGravity_mps2 / kWheels);
    c.vehicle = std::make_unique<btRaycastVehicle>(tuning, c.body.get(), raycaster.get());
    c.vehicle->setCoordinateSystem(1, 2, 0);  // right = y, up = z, forward = x
    const btVector3 down(0, 0, -1);
    const btVector3 axle(0, -1, 0);  // makes forward = up x axle = +x
    const auto half_base = static_cast<btScalar>(0.5 * v.wheelbase_m);
    const auto half_track = static_cast<btScalar>(0.5 * v.track_m);
    const auto hz = static_cast<btScalar>(g.hardpoint_z_m);
    const btVector3 points[kWheels] = {{half_base, half_track, hz},
                                       {half_base, -half_track, hz},
                                       {-half_base, half_track, hz},
                                       {-half_base, -half_track, hz}};
    for (int i = 0; i < kWheels; ++i) {
      btWheelInfo& w = c.vehicle->addWheel(points[i], down, axle, static_cast<btScalar>(v.suspension_rest_m),
                                           static_cast<btScalar>(v.wheel_radius_m), tuning, i < 2);
      w.m_rollInfluence = static_cast<btScalar>(v.roll_influence);
    }
    world.addAction(c.vehicle.get());
  }

  // Upright at ride height, centre of mass at Bullet x = com_x, moving forward at speed.
  void place(Car& c, double com_x, double speed_mps) {
    btTransform t;
    t.setIdentity();
    t.setOrigin(btVector3(static_cast<btScalar>(com_x), 0, static_cast<btScalar>(c.params.com_height_m)));
    c.body->setWorldTransform(t);
    c.body->setInterpolationWorldTransform(t);
    c.body->setLinearVelocity(btVector3(static_cast<btScalar>(speed_mps), 0, 0));
    c.body->setAngularVelocity(btVector3(0, 0, 0));
    c.body->setInterpolationLinearVelocity(c.body->getLinearVelocity());
    c.body->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    c.body->clearForces();
    c.vehicle->resetSuspension();
    for (int i = 0; i < kWheels; ++i) c.vehicle->updateWheelTransform(i, false);
    world.getBroadphase()->getOverlappingPairCache()->cleanProxyFromPairs(c.body->getBroadphaseHandle(),
                                                                          &dispatcher);
    c.accel_mps2 = 0.0;
  }

  void apply_controls(Car& c) {
    const VehicleParams& v = c.params;
    const double speed = c.speed_mps();
    const double dt = params.dt_s;
    const double brake = std::clamp(c.controls.brake, 0.0, 1.0);
    // setBrake is a maximum impulse per wheel per step; Bullet ignores it on a wheel with
    // engine force, so a pressed brake cuts the engine (brake override).
    const double brake_impulse = v.mass_kg * brake_decel_mps2(v.powertrain, brake) * dt / kWheels;
    const double engine_N = brake > 0.0 ? 0.0 : engine_force_N(v.powertrain, c.controls.throttle, speed);
    const double per_driven_wheel_N = 0.5 * engine_N;
    for (int i = 0; i < kWheels; ++i) {
      const bool driven = (i < 2) == v.front_wheel_drive;
      c.vehicle->applyEngineForce(static_cast<btScalar>(driven ? per_driven_wheel_N : 0.0), i);
      c.vehicle->setBrake(static_cast<btScalar>(brake_impulse), i);
      c.vehicle->setSteeringValue(0, i);
    }
    // Drag and rolling resistance (Bullet has neither), never more than would stop the car
    // this step: resistance brings a car to rest, it does not push it backwards.
    const double resist_N = std::min(std::abs(resistance_force_N(v, speed)), v.mass_kg * std::abs(speed) / dt);
    const double signed_N = speed > 0.0 ? -resist_N : resist_N;
    c.body->applyCentralForce(c.forward() * static_cast<btScalar>(signed_N));
  }

  // Static friction at standstill. Bullet stops the tyre contacts with the brake impulse, but
  // each wheel's impulse is solved on its own and the body rocks on its springs after a stop,
  // which leaves the car drifting at a few mm/s, either way. When no engine force acts and
  // the brakes plus rolling resistance could cancel the remaining speed within one step, the
  // car is held: the road point's speed is set to exactly 0 (the body keeps its pitch and
  // bounce about it).
  void hold_if_stopped(Car& c) {
    const double brake = std::clamp(c.controls.brake, 0.0, 1.0);
    const bool engine_off = brake > 0.0 || c.controls.throttle <= 0.0;
    if (!engine_off) return;
    const double holding_decel = brake_decel_mps2(c.params.powertrain, brake) +
                                 c.params.rolling_resistance * kGravity_mps2;
    const double v = c.speed_mps();
    if (v == 0.0 || std::abs(v) > holding_decel * params.dt_s) return;
    // Same expression as speed_mps(), so the held speed is exactly 0.0 in float.
    btVector3 lin = c.body->getLinearVelocity();
    lin.setX(-c.body->getAngularVelocity().cross(c.road_point_arm()).x());
    c.body->setLinearVelocity(lin);
  }

  bool chassis_touching() const {
    const btCollisionObject* a = car(VehicleId::Lead).body.get();
    const btCollisionObject* b = car(VehicleId::Ego).body.get();
    for (int m = 0; m < dispatcher.getNumManifolds(); ++m) {
      const btPersistentManifold* pm = dispatcher.getManifoldByIndexInternal(m);
      const bool pair = (pm->getBody0() == a && pm->getBody1() == b) || (pm->getBody0() == b && pm->getBody1() == a);
      if (!pair) continue;
      for (int p = 0; p < pm->getNumContacts(); ++p)
        if (pm->getContactPoint(p).getDistance() < 0) return true;
    }
    return false;
  }

  // Moves everything back by kRebaseStep_m once both cars are past it, keeping Bullet's
  // float coordinates small (see README.md, "Float precision"). x - 256 is exact in float for
  // every x >= 256 (both are multiples of x's float spacing and the difference is smaller than
  // x), so no body moves relative to another.
  void rebase_if_far() {
    const auto step = static_cast<btScalar>(kRebaseStep_m);
    for (const Car& c : cars)
      if (c.body->getWorldTransform().getOrigin().x() < step) return;
    for (Car& c : cars) {
      btTransform t = c.body->getWorldTransform();
      t.getOrigin().setX(t.getOrigin().x() - step);
      c.body->setWorldTransform(t);
      btTransform ti = c.body->getInterpolationWorldTransform();
      ti.getOrigin().setX(ti.getOrigin().x() - step);
      c.body->setInterpolationWorldTransform(ti);
      for (int i = 0; i < kWheels; ++i) c.vehicle->updateWheelTransform(i, false);
    }
    offset_m += kRebaseStep_m;
  }

  void step() {
    if (is_ended) throw std::logic_error("RoadWorld::step: the episode ended with a collision");
    std::array<double, 2> before{};
    for (std::size_t i = 0; i < cars.size(); ++i) {
      before[i] = cars[i].speed_mps();
      apply_controls(cars[i]);
    }
    world.stepSimulation(static_cast<btScalar>(params.dt_s), 0);
    ++steps;
    for (std::size_t i = 0; i < cars.size(); ++i) {
      hold_if_stopped(cars[i]);
      cars[i].accel_mps2 = (cars[i].speed_mps() - before[i]) / params.dt_s;
    }
    contact = chassis_touching();
    collided = contact;
    if (collided) {
      ++collisions;
      if (params.on_collision == CollisionResponse::EndEpisode) {
        is_ended = true;
      } else {
        reset_gap(params.reset_gap_m);
      }
    }
    rebase_if_far();
  }

  void reset_gap(double gap_m) {
    require(std::isfinite(gap_m) && gap_m > 0.0, "reset_gap.gap_m", "> 0");
    Car& lead = car(VehicleId::Lead);
    Car& ego = car(VehicleId::Ego);
    const double speed = std::max(0.0, lead.speed_mps());
    const double lead_com_x = static_cast<double>(lead.body->getWorldTransform().getOrigin().x());
    const double lead_rear_x = lead_com_x - 0.5 * lead.params.length_m;
    place(lead, lead_com_x, speed);
    place(ego, lead_rear_x - gap_m - 0.5 * ego.params.length_m, speed);
    contact = false;
  }
};

RoadWorld::RoadWorld(const WorldParams& world, const VehicleParams& lead, const VehicleParams& ego) {
  validate(world);
  validate(lead, "lead.");
  validate(ego, "ego.");
  impl_ = std::make_unique<Impl>(world, lead, ego);
}

RoadWorld::~RoadWorld() = default;
RoadWorld::RoadWorld(RoadWorld&&) noexcept = default;
RoadWorld& RoadWorld::operator=(RoadWorld&&) noexcept = default;

void RoadWorld::set_controls(VehicleId id, const VehicleControls& c) { impl_->car(id).controls = c; }

void RoadWorld::step() { impl_->step(); }

std::uint64_t RoadWorld::step_count() const { return impl_->steps; }
double RoadWorld::time_s() const { return static_cast<double>(impl_->steps) * impl_->params.dt_s; }

VehicleState RoadWorld::state(VehicleId id) const {
  const Car& c = impl_->car(id);
  return {impl_->offset_m + c.road_x() + 0.5 * c.params.length_m, c.speed_mps(), c.accel_mps2};
}

double RoadWorld::bumper_gap_m() const {
  const double lead_rear = state(VehicleId::Lead).position_m - impl_->car(VehicleId::Lead).params.length_m;
  return lead_rear - state(VehicleId::Ego).position_m;
}

bool RoadWorld::chassis_contact() const { return impl_->contact; }
bool RoadWorld::collision_this_step() const { return impl_->collided; }
std::uint64_t RoadWorld::collision_count() const { return impl_->collisions; }
bool RoadWorld::ended() const { return impl_->is_ended; }

void RoadWorld::reset_gap(double gap_m) { impl_->reset_gap(gap_m); }

std::uint64_t RoadWorld::transform_hash() const {
  std::uint64_t h = 0xCBF29CE484222325ull;
  hash_transform(impl_->ground->getWorldTransform(), h);
  for (const Car& c : impl_->cars) hash_transform(c.body->getWorldTransform(), h);
  h = fnv1a64(std::string_view(reinterpret_cast<const char*>(&impl_->offset_m), sizeof(double)), h);
  return h;
}

const WorldParams& RoadWorld::params() const { return impl_->params; }
const VehicleParams& RoadWorld::vehicle_params(VehicleId id) const { return impl_->car(id).params; }

}  // namespace satsim::car
