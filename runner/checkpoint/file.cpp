#include "runner/checkpoint/file.h"

#include <bit>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "satsim/version.h"

namespace satsim::runner {
namespace {

constexpr std::string_view kMagic = "satsim-checkpoint";

// The header lines before the checksum: everything the checksum covers except the payload.
std::string header_text(const CheckpointFile& f) {
  std::string out;
  out += std::string(kMagic) + ' ' + std::to_string(kCheckpointVersion) + '\n';
  out += "mode " + f.mode + '\n';
  out += "scenario " + hex64(f.scenario_hash) + '\n';
  out += "satsim " + (f.written_by.empty() ? std::string(kVersion) : f.written_by) + '\n';
  out += "payload " + std::to_string(f.payload.size()) + '\n';
  return out;
}

}  // namespace

std::uint64_t checkpoint_checksum(std::uint64_t scenario_hash, std::string_view header, std::string_view payload) {
  // The key: FNV-1a's offset basis moved by the scenario hash, so the same bytes under
  // another scenario's hash have another checksum.
  const std::uint64_t key = fnv1a64("satsim-checkpoint-key " + hex64(scenario_hash));
  return fnv1a64(payload, fnv1a64(header, key));
}

std::uint64_t scenario_hash(const config::ScenarioSpec& spec) {
  config::ScenarioSpec normalised = spec;
  if (auto* g = std::get_if<config::GridScenario>(&normalised))
    g->checkpoint_every_s = config::GridScenario{}.checkpoint_every_s;
  else
    std::get<config::FollowingScenario>(normalised).output.checkpoint_every_s = config::OutputSpec{}.checkpoint_every_s;
  return fnv1a64(config::effective_scenario_toml(normalised));
}

std::filesystem::path checkpoint_dir(const std::filesystem::path& out_dir) { return out_dir / "checkpoint"; }
std::filesystem::path checkpoint_state_path(const std::filesystem::path& out_dir) {
  return checkpoint_dir(out_dir) / "state.ckpt";
}
std::filesystem::path checkpoint_scenario_path(const std::filesystem::path& out_dir) {
  return checkpoint_dir(out_dir) / "scenario.toml";
}

void ByteWriter::u64(std::uint64_t v) {
  char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<char>((v >> (8 * i)) & 0xFFu);
  bytes_.append(b, 8);
}
void ByteWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
void ByteWriter::text(std::string_view v) {
  u64(v.size());
  bytes_.append(v);
}
void ByteWriter::f64s(std::span<const double> v) {
  u64(v.size());
  if constexpr (std::endian::native == std::endian::little) {  // the bytes are already the file's
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  } else {
    for (double x : v) f64(x);
  }
}
void ByteWriter::u64s(std::span<const std::uint64_t> v) {
  u64(v.size());
  for (std::uint64_t x : v) u64(x);
}
void ByteWriter::rng(const Rng::State& s) {
  for (std::uint64_t w : s) u64(w);
}

void ByteReader::fail(const std::string& why) const {
  throw InputError({file_, 0, 0}, "checkpoint", why + " (rerun without --resume to start again)");
}

std::uint8_t ByteReader::u8() {
  if (pos_ + 1 > bytes_.size()) fail("truncated or corrupt");
  return static_cast<std::uint8_t>(bytes_[pos_++]);
}
std::uint64_t ByteReader::u64() {
  if (pos_ + 8 > bytes_.size()) fail("truncated or corrupt");
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[pos_ + i])) << (8 * i);
  pos_ += 8;
  return v;
}
double ByteReader::f64() { return std::bit_cast<double>(u64()); }
std::size_t ByteReader::count(std::size_t element_bytes) {
  const std::uint64_t n = u64();
  if (n > (bytes_.size() - pos_) / element_bytes) fail("truncated or corrupt");
  return static_cast<std::size_t>(n);
}
std::string ByteReader::text() {
  const std::size_t n = count(1);
  std::string v(bytes_.substr(pos_, n));
  pos_ += n;
  return v;
}
std::vector<double> ByteReader::f64s() {
  std::vector<double> v(count(8));
  if constexpr (std::endian::native == std::endian::little) {
    if (!v.empty()) std::memcpy(v.data(), bytes_.data() + pos_, v.size() * sizeof(double));  // empty: data() may be null
    pos_ += v.size() * sizeof(double);
  } else {
    for (double& x : v) x = f64();
  }
  return v;
}
std::vector<std::uint64_t> ByteReader::u64s() {
  std::vector<std::uint64_t> v(count(8));
  for (std::uint64_t& x : v) x = u64();
  return v;
}
Rng::State ByteReader::rng() {
  Rng::State s{};
  for (std::uint64_t& w : s) w = u64();
  return s;
}

std::string format_checkpoint(const CheckpointFile& f) {
  const std::string header = header_text(f);
  return header + "checksum " + hex64(checkpoint_checksum(f.scenario_hash, header, f.payload)) + "\n\n" + f.payload;
}

CheckpointFile parse_checkpoint(std::string_view text, const std::string& file_name) {
  const ByteReader errors("", file_name);
  const std::size_t end = text.find("\n\n");
  if (end == std::string_view::npos) errors.fail("not a satsim checkpoint (no header)");
  std::istringstream header{std::string(text.substr(0, end))};
  std::string magic, key, hash_text, sum_text, version_text;
  if (!(header >> magic >> version_text) || magic != kMagic) errors.fail("not a satsim checkpoint");
  if (version_text != std::to_string(kCheckpointVersion))
    errors.fail("format version " + one_line(version_text).substr(0, 20) + " (an older satsim's), this satsim reads version " +
                std::to_string(kCheckpointVersion) + " only");
  CheckpointFile f;
  std::size_t payload_bytes = 0;
  if (!(header >> key >> f.mode) || key != "mode") errors.fail("header has no mode");
  if (!(header >> key >> hash_text) || key != "scenario") errors.fail("header has no scenario hash");
  if (!(header >> key >> f.written_by) || key != "satsim") errors.fail("header has no satsim version");
  if (!(header >> key >> payload_bytes) || key != "payload") errors.fail("header has no payload size");
  if (!(header >> key >> sum_text) || key != "checksum") errors.fail("header has no checksum");
  std::string rest;
  if (header >> rest) errors.fail("header has more lines than a checkpoint");
  if (hash_text.size() != 16 || hash_text.find_first_not_of("0123456789abcdef") != std::string::npos)
    errors.fail("header has a malformed scenario hash");
  f.scenario_hash = std::stoull(hash_text, nullptr, 16);
  f.payload = std::string(text.substr(end + 2));
  // The checksum covers every header line and the payload, keyed by the scenario hash: a
  // changed byte anywhere, or a header moved onto another scenario's state, is refused.
  if (f.payload.size() != payload_bytes || header_text(f) + "checksum " + sum_text + "\n\n" + f.payload != text ||
      hex64(checkpoint_checksum(f.scenario_hash, header_text(f), f.payload)) != sum_text)
    errors.fail("checksum does not match: the file is truncated, damaged or edited");
  return f;
}

void write_checkpoint(const std::filesystem::path& out_dir, const CheckpointFile& file,
                      const std::string& scenario_toml) {
  std::error_code ec;
  std::filesystem::create_directories(checkpoint_dir(out_dir), ec);
  if (ec) throw std::runtime_error("cannot create " + checkpoint_dir(out_dir).string() + ": " + ec.message());
  if (!scenario_toml.empty()) write_file_atomic(checkpoint_scenario_path(out_dir), scenario_toml);
  write_file_atomic(checkpoint_state_path(out_dir), format_checkpoint(file));
}

CheckpointFile read_checkpoint_for(const std::filesystem::path& out_dir, const std::string& mode,
                                   std::uint64_t hash) {
  const std::filesystem::path path = checkpoint_state_path(out_dir);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError({path.string(), 0, 0}, "--resume",
                     "no checkpoint here (was the run interrupted into this folder?)");
  CheckpointFile f = parse_checkpoint(read_file(path, kMaxStateBytes), path.string());
  const ByteReader errors("", path.string());
  if (f.mode != mode) errors.fail("is a " + f.mode + " checkpoint, the scenario is " + mode);
  if (f.scenario_hash != hash)
    errors.fail("belongs to another scenario (its effective scenario hash " + hex64(f.scenario_hash) + ", this run's " +
                hex64(hash) + "; " + checkpoint_scenario_path(out_dir).string() + " is the one it continues)");
  return f;
}

void remove_stale_temporaries(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::vector<std::filesystem::path> stale;
  for (auto it = std::filesystem::recursive_directory_iterator(out_dir, ec);
       !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const std::size_t at = name.rfind(".tmp.");
    if (at == std::string::npos || at + 5 == name.size()) continue;
    if (name.find_first_not_of("0123456789", at + 5) == std::string::npos) stale.push_back(it->path());
  }
  for (const auto& p : stale) std::filesystem::remove(p, ec);
}

void remove_checkpoint(const std::filesystem::path& out_dir) {
  std::error_code ec;
  std::filesystem::remove_all(checkpoint_dir(out_dir), ec);
}

}  // namespace satsim::runner
