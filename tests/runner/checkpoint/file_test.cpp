#include "runner/checkpoint/file.h"

#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

const std::filesystem::path kScenarios = std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios";

std::filesystem::path fresh_dir(const std::string& name) { return test::fresh_dir("satsim_checkpoint_file", name, true); }

config::ScenarioSpec grid(const std::vector<config::Override>& ov = {}) {
  return config::load_scenario(kScenarios / "gridworld/figure1.toml", ov).spec;
}

std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }

TEST(ByteCodec, RoundTripsEveryFieldExactly) {
  ByteWriter w;
  w.u8(7);
  w.u64(0xFEDCBA9876543210ull);
  w.i64(-3);
  w.f64(0.1);
  w.f64(-0.0);
  w.f64(5e-324);  // the smallest subnormal keeps its bits
  w.text("a\nb");
  const std::vector<double> values{1.0, 1.0 / 3.0, 1e300};
  w.f64s(values);
  const std::vector<std::uint64_t> counts{0, 1, ~0ull};
  w.u64s(counts);
  ByteReader r(w.bytes(), "x");
  EXPECT_EQ(r.u8(), 7);
  EXPECT_EQ(r.u64(), 0xFEDCBA9876543210ull);
  EXPECT_EQ(r.i64(), -3);
  EXPECT_EQ(r.f64(), 0.1);
  const double negative_zero = r.f64();
  EXPECT_TRUE(std::signbit(negative_zero));
  EXPECT_EQ(r.f64(), 5e-324);
  EXPECT_EQ(r.text(), "a\nb");
  EXPECT_EQ(r.f64s(), values);
  EXPECT_EQ(r.u64s(), counts);
  EXPECT_TRUE(r.at_end());
  // 1 + 8 + 8 + 3 * 8 + (8 + 3) + (8 + 24) + (8 + 24) bytes, little-endian.
  EXPECT_EQ(w.bytes().size(), 116u);
  EXPECT_EQ(static_cast<unsigned char>(w.bytes()[1]), 0x10u);
}

TEST(ByteCodec, ASavedRngContinuesTheSameSequence) {
  Rng a(42);
  for (int i = 0; i < 5; ++i) a.next_u64();
  ByteWriter w;
  w.rng(a.state());
  ByteReader r(w.bytes(), "x");
  Rng b;
  b.set_state(r.rng());
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.next_u64(), b.next_u64());
  EXPECT_EQ(a, b);
}

TEST(ByteCodec, ReadingPastTheEndIsAnInputError) {
  ByteWriter w;
  w.u64(1000);  // a count of 1000 doubles with none after it
  ByteReader r(w.bytes(), "state.ckpt");
  EXPECT_EQ(error_of([&] { r.f64s(); }),
            "state.ckpt: checkpoint: truncated or corrupt (rerun without --resume to start again)");
}

TEST(CheckpointFile, FormatsAReadableHeaderAndParsesItBack) {
  const CheckpointFile f{"gridworld", 0x0123456789abcdefull, "0.1.0", std::string("\x00\x01payload", 9)};
  const std::string text = format_checkpoint(f);
  EXPECT_EQ(text.substr(0, text.find("\n\n") + 2),
            "satsim-checkpoint 2\nmode gridworld\nscenario 0123456789abcdef\nsatsim 0.1.0\npayload 9\nchecksum " +
                hex64(checkpoint_checksum(f.scenario_hash,
                                          "satsim-checkpoint 2\nmode gridworld\nscenario 0123456789abcdef\n"
                                          "satsim 0.1.0\npayload 9\n",
                                          f.payload)) +
                "\n\n");
  const CheckpointFile g = parse_checkpoint(text, "state.ckpt");
  EXPECT_EQ(g.mode, "gridworld");
  EXPECT_EQ(g.scenario_hash, f.scenario_hash);
  EXPECT_EQ(g.written_by, "0.1.0");
  EXPECT_EQ(g.payload, f.payload);
}

TEST(CheckpointFile, RefusesDamagedOrForeignFiles) {
  const std::string text = format_checkpoint({"gridworld", 1, "0.1.0", "abcdef"});
  const std::string damaged =
      "s.ckpt: checkpoint: checksum does not match: the file is truncated, damaged or edited (rerun without "
      "--resume to start again)";
  std::string flipped = text;
  flipped.back() = 'x';
  EXPECT_EQ(error_of([&] { parse_checkpoint(flipped, "s.ckpt"); }), damaged);
  EXPECT_EQ(error_of([&] { parse_checkpoint(text.substr(0, text.size() - 1), "s.ckpt"); }), damaged);
  // The checksum covers the header: another version string, scenario hash or mode is refused
  // even with the payload untouched.
  std::string edited = text;
  edited.replace(edited.find("0.1.0"), 5, "0.1.1");
  EXPECT_EQ(error_of([&] { parse_checkpoint(edited, "s.ckpt"); }), damaged);
  std::string moved = text;
  moved.replace(moved.find("0000000000000001"), 16, "0000000000000002");
  EXPECT_EQ(error_of([&] { parse_checkpoint(moved, "s.ckpt"); }), damaged);
  // Keyed: the same payload under another scenario hash has another checksum.
  EXPECT_NE(checkpoint_checksum(1, "h", "abcdef"), checkpoint_checksum(2, "h", "abcdef"));
  EXPECT_NE(checkpoint_checksum(1, "h", "abcdef"), checkpoint_checksum(1, "h", "abcdeg"));
  // A version-1 file (an older satsim's) is refused by its version.
  const std::string v1 = "satsim-checkpoint 1\nmode gridworld\nscenario 0000000000000001\nsatsim 0.1.0\npayload 6 " +
                         hex64(fnv1a64("abcdef")) + "\n\nabcdef";
  EXPECT_EQ(error_of([&] { parse_checkpoint(v1, "s.ckpt"); }),
            "s.ckpt: checkpoint: format version 1 (an older satsim's), this satsim reads version 2 only (rerun "
            "without --resume to start again)");
  EXPECT_EQ(error_of([&] { parse_checkpoint("mode = \"gridworld\"\n\n", "s.ckpt"); }),
            "s.ckpt: checkpoint: not a satsim checkpoint (rerun without --resume to start again)");
}

TEST(ScenarioHash, IgnoresTheCheckpointIntervalOnly) {
  const std::uint64_t h = scenario_hash(grid());
  EXPECT_EQ(scenario_hash(grid({{"output.checkpoint_every_s", "5"}})), h);
  EXPECT_EQ(scenario_hash(grid({{"output.checkpoint_every_s", "0"}})), h);
  EXPECT_NE(scenario_hash(grid({{"seed", "2"}})), h);
  EXPECT_NE(scenario_hash(grid({{"experiment.learners", "7"}})), h);
  // The effective scenario read back hashes the same: `satsim run --resume DIR` relies on it.
  const auto dir = fresh_dir("reload");
  write_file_atomic(dir / "scenario.toml", config::effective_scenario_toml(grid({{"seed", "3"}})));
  EXPECT_EQ(scenario_hash(config::load_scenario(dir / "scenario.toml").spec), scenario_hash(grid({{"seed", "3"}})));
}

TEST(CheckpointFile, WrittenIntoTheOutputFolderAndCheckedAgainstTheRun) {
  const auto dir = fresh_dir("write");
  const std::uint64_t h = scenario_hash(grid());
  write_checkpoint(dir, {"gridworld", h, "", "xyz"}, "mode = \"gridworld\"\n");
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "checkpoint/state.ckpt"));
  EXPECT_EQ(read_file(dir / "checkpoint/scenario.toml"), "mode = \"gridworld\"\n");
  EXPECT_EQ(read_checkpoint_for(dir, "gridworld", h).payload, "xyz");

  const std::string state = (dir / "checkpoint/state.ckpt").string();
  const std::uint64_t other = scenario_hash(grid({{"seed", "2"}}));
  EXPECT_EQ(error_of([&] { read_checkpoint_for(dir, "gridworld", other); }),
            state + ": checkpoint: belongs to another scenario (its effective scenario hash " + hex64(h) +
                ", this run's " + hex64(other) + "; " + (dir / "checkpoint/scenario.toml").string() +
                " is the one it continues) (rerun without --resume to start again)");
  EXPECT_EQ(error_of([&] { read_checkpoint_for(dir, "car_following", h); }),
            state + ": checkpoint: is a gridworld checkpoint, the scenario is car_following (rerun without --resume "
                    "to start again)");
  remove_checkpoint(dir);
  EXPECT_FALSE(std::filesystem::exists(dir / "checkpoint"));
  EXPECT_EQ(error_of([&] { read_checkpoint_for(dir, "gridworld", h); }),
            state + ": --resume: no checkpoint here (was the run interrupted into this folder?)");
}

}  // namespace
}  // namespace satsim::runner
