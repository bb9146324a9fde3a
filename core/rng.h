#pragma once
// Seeded random numbers that give the same sequence with any standard library.
//
// std::uniform_real_distribution and friends are implementation-defined, so every
// float and integer here is derived from the raw 64-bit output of xoshiro256**.
// Each consumer (a learner, a world generator, a driver) owns its own Rng, whose
// seed is derived from the scenario's root seed and a stream id (derive_seed), so
// streams never interleave and thread count cannot change results.

#include <array>
#include <cmath>
#include <cstdint>

namespace satsim {

// splitmix64: one mixing step. Used to expand seeds; also a decent hash of a u64.
constexpr std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Seed of sub-stream `stream` (e.g. learner index) of a root seed. Distinct streams
// of one root give unrelated seeds; the mapping is fixed forever (outputs depend on it).
constexpr std::uint64_t derive_seed(std::uint64_t root, std::uint64_t stream) {
  std::uint64_t s = root ^ (0xD1B54A32D192ED03ull * (stream + 1));
  splitmix64(s);
  return splitmix64(s);
}

// Seed of a named sub-stream, e.g. derive_named_seed(root, "world", 3).
constexpr std::uint64_t derive_named_seed(std::uint64_t root, const char* name, std::uint64_t index = 0) {
  std::uint64_t h = 0xCBF29CE484222325ull;  // FNV-1a of the name
  for (const char* p = name; *p != '\0'; ++p) {
    h ^= static_cast<unsigned char>(*p);
    h *= 0x100000001B3ull;
  }
  return derive_seed(root ^ h, index);
}

// xoshiro256** 1.0 (Blackman & Vigna). Small, fast, and its state can be saved.
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit constexpr Rng(std::uint64_t seed = 0) : s_{} { reseed(seed); }

  constexpr void reseed(std::uint64_t seed) {
    std::uint64_t sm = seed;
    for (auto& w : s_) w = splitmix64(sm);
  }

  constexpr std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform on [0, 1) with 53 random bits.
  constexpr double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  // Uniform on [lo, hi).
  constexpr double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Uniform integer in [0, n), n > 0. Lemire's multiply-shift; the bias is below
  // n / 2^64, immaterial for the small n used here, and it costs no division.
  constexpr std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next_u64() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }

  // True with probability p.
  constexpr bool bernoulli(double p) { return uniform01() < p; }

  // Standard normal by the Box–Muller transform (two draws, one value kept: no hidden
  // cached state, so a saved State restores the stream exactly).
  double normal() {
    const double u1 = 1.0 - uniform01();  // (0, 1]
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
  }
  double normal(double mean, double sd) { return mean + sd * normal(); }

  constexpr const State& state() const { return s_; }
  constexpr void set_state(const State& s) { s_ = s; }

  friend constexpr bool operator==(const Rng&, const Rng&) = default;

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_;
};

}  // namespace satsim
