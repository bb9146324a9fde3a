#pragma once
// The checkpoint of an interrupted `satsim run`, in DIR/checkpoint/ (scenarios/README.md,
// "Checkpoints and --resume"):
//   scenario.toml  the effective scenario of the run (`satsim run --resume DIR` runs it)
//   state.ckpt     what was finished and where the unfinished parts stopped
//
// state.ckpt is self-describing: a few text lines, then a binary payload.
//   satsim-checkpoint 2          format and version (version 1 files are refused)
//   mode gridworld               or car_following; the payload's layout
//   scenario 0123456789abcdef    scenario_hash of the run's effective scenario
//   satsim 0.1.0                 the version that wrote it
//   payload 12345                payload bytes
//   checksum fedcba9876543210    checkpoint_checksum of the lines above and the payload
//   <empty line, then the payload>
// Payload numbers are little-endian; doubles are their IEEE-754 bits, so a resumed run
// continues from exactly the same values. Both files are written atomically.

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "config/scenario.h"
#include "core/rng.h"

namespace satsim::runner {

inline constexpr int kCheckpointVersion = 2;

// FNV-1a 64 of the header lines before the checksum, then the payload, from an offset
// basis derived from the scenario hash: it covers the whole file, and a payload written
// for one scenario does not check under another's hash. (Integrity, not secrecy: anyone
// can compute it; what it refuses is damage and state pasted from another run.)
std::uint64_t checkpoint_checksum(std::uint64_t scenario_hash, std::string_view header, std::string_view payload);

// Hash of the effective scenario with the checkpoint interval set to its default: the
// interval changes no result, so a run may be resumed with another one.
std::uint64_t scenario_hash(const config::ScenarioSpec& spec);

std::filesystem::path checkpoint_dir(const std::filesystem::path& out_dir);  // out_dir / "checkpoint"
std::filesystem::path checkpoint_state_path(const std::filesystem::path& out_dir);
std::filesystem::path checkpoint_scenario_path(const std::filesystem::path& out_dir);

// Appends little-endian binary fields to a payload.
class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(static_cast<char>(v)); }
  void u64(std::uint64_t v);
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  void text(std::string_view v);                 // length, then bytes
  void f64s(std::span<const double> v);          // count, then values
  void u64s(std::span<const std::uint64_t> v);
  void rng(const Rng::State& s);
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

// Reads what ByteWriter wrote. Every read past the end or implausible count throws
// InputError naming the file ("checkpoint is truncated or corrupt").
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string file) : bytes_(bytes), file_(std::move(file)) {}
  std::uint8_t u8();
  std::uint64_t u64();
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64();
  std::string text();
  std::vector<double> f64s();
  std::vector<std::uint64_t> u64s();
  Rng::State rng();
  bool at_end() const { return pos_ == bytes_.size(); }
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::size_t count(std::size_t element_bytes);
  std::string_view bytes_;
  std::string file_;
  std::size_t pos_ = 0;
};

struct CheckpointFile {
  std::string mode;               // "gridworld" or "car_following"
  std::uint64_t scenario_hash = 0;
  std::string written_by;         // satsim version
  std::string payload;
};

std::string format_checkpoint(const CheckpointFile& file);
// Throws InputError naming `file_name` for anything but a whole checkpoint of this version.
CheckpointFile parse_checkpoint(std::string_view text, const std::string& file_name);

// Writes DIR/checkpoint/scenario.toml (when `scenario_toml` is not empty) and state.ckpt.
void write_checkpoint(const std::filesystem::path& out_dir, const CheckpointFile& file,
                      const std::string& scenario_toml);

// The checkpoint of `out_dir`, checked against the run about to continue: an InputError
// naming state.ckpt when there is none, it is damaged, or it belongs to another mode or
// scenario.
CheckpointFile read_checkpoint_for(const std::filesystem::path& out_dir, const std::string& mode,
                                   std::uint64_t scenario_hash);

// Removes the temporaries ("<name>.tmp.<pid>") a killed run left under out_dir.
void remove_stale_temporaries(const std::filesystem::path& out_dir);

// Removes DIR/checkpoint (a finished run needs it no more).
void remove_checkpoint(const std::filesystem::path& out_dir);

}  // namespace satsim::runner
