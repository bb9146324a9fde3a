// The physics is a function of its inputs: a hash of every body transform after 60 s is
// equal across two runs in one process (also when interleaved) and across processes. The
// cross-process check re-runs this test binary as a child selecting
// Determinism.DISABLED_ChildPrintsItsHash, which prints its hash: the child's entry point,
// not a test of its own (disabled, so the suite never runs it alone).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "core/atomic_file.h"
#include "core/rng.h"
#include "sim/car/lead_controller.h"
#include "sim/car/lead_profile.h"
#include "sim/car/road_world.h"

namespace satsim::car {
namespace {

constexpr const char* kHashPrefix = "transform_hash=";

// 60 s of car following: the lead brakes at random (seeded), the ego aims at a 1 m gap with a
// poorly damped controller, so it runs into the lead now and then (ResetGap responses).
class Scene {
 public:
  explicit Scene(double ego_throttle_bias = 0.0)
      : profile_(make_profile()),
        world_(params(), VehicleParams{}, VehicleParams{}),
        lead_(LeadControllerParams{}, VehicleParams{}, params().dt_s),
        bias_(ego_throttle_bias) {}

  void step() {
    world_.set_controls(VehicleId::Lead, lead_.control(profile_, world_.time_s(), world_.state(VehicleId::Lead)));
    const VehicleState ego = world_.state(VehicleId::Ego);
    const VehicleState lead = world_.state(VehicleId::Lead);
    const double u = bias_ + 0.1 * (world_.bumper_gap_m() - 1.0) + 0.1 * (lead.speed_mps - ego.speed_mps);
    world_.set_controls(VehicleId::Ego, u >= 0.0 ? VehicleControls{std::min(u, 1.0), 0.0}
                                                : VehicleControls{0.0, std::min(-u, 1.0)});
    world_.step();
  }

  std::uint64_t run(double seconds) {
    while (world_.time_s() < seconds - 1e-9) step();
    return world_.transform_hash();
  }

  const RoadWorld& world() const { return world_; }

 private:
  static WorldParams params() {
    WorldParams w;
    w.initial_gap_m = 25.0;
    w.on_collision = CollisionResponse::ResetGap;
    return w;
  }
  static LeadProfile make_profile() {
    Rng rng(derive_named_seed(1234, "lead"));
    RandomBrakingParams p;
    p.interval_min_s = 5.0;
    p.interval_max_s = 10.0;
    return LeadProfile::random_braking(p, rng);
  }

  LeadProfile profile_;
  RoadWorld world_;
  LeadController lead_;
  double bias_;
};

std::string self_path() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

TEST(Determinism, DISABLED_ChildPrintsItsHash) {
  std::printf("%s%s\n", kHashPrefix, hex64(Scene().run(60.0)).c_str());
}

TEST(Determinism, TwoRunsInOneProcessGiveTheSameHash) {
  Scene a;
  const std::uint64_t first = a.run(60.0);
  const std::uint64_t second = Scene().run(60.0);
  EXPECT_EQ(first, second);
  EXPECT_GT(a.world().state(VehicleId::Lead).position_m, 1000.0);  // the hash covers rebased bodies
  EXPECT_GE(a.world().collision_count(), 3u);                       // and contact responses (9 today)
}

TEST(Determinism, InterleavedWorldsDoNotShareState) {
  const std::uint64_t alone = Scene().run(60.0);
  Scene a, b;
  for (int i = 0; i < 60 * 120; ++i) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.world().transform_hash(), alone);
  EXPECT_EQ(b.world().transform_hash(), alone);
}

TEST(Determinism, HashSeesASmallChange) {
  EXPECT_NE(Scene().run(60.0), Scene(1e-6).run(60.0));
}

TEST(Determinism, ChildProcessGivesTheSameHash) {
  const std::string command = "'" + self_path() + "' --gtest_also_run_disabled_tests "
                              "--gtest_filter=Determinism.DISABLED_ChildPrintsItsHash 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  ASSERT_NE(pipe, nullptr);
  std::string output;
  std::array<char, 512> buf{};
  while (std::fgets(buf.data(), static_cast<int>(buf.size()), pipe.get()) != nullptr) output += buf.data();
  const std::size_t at = output.find(kHashPrefix);
  ASSERT_NE(at, std::string::npos) << output;
  const std::string child = output.substr(at + std::string(kHashPrefix).size(), 16);
  EXPECT_EQ(child, hex64(Scene().run(60.0)));
}

}  // namespace
}  // namespace satsim::car
