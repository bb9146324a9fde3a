#pragma once
// Expansion of a sweep into runs, and the plan file that shards and `satsim merge`
// share (docs/SWEEPS.md, "Runs, ids and seeds").
//
// Order: row-major over the axes in file order (the first axis varies slowest), the
// replicate innermost. Run i's id is "r<i, 4+ digits>-<first 8 hex digits of the
// FNV-1a of its overrides>", so an id names both the place and the content of a run.
//
// Seeds: unless `seed` is itself an axis, run i gets
//   derive_seed(base_seed ^ fnv1a64(coordinates), replicate) & (2^63 - 1)
// where base_seed is the base scenario's seed (after [set]) and `coordinates` is the
// text "key=value\n" of every axis not listed in `paired`, in axis order. Runs that
// differ only in paired axes (by default the algorithm) therefore meet the same worlds
// and learner seeds, which makes paired comparisons possible. By default `paired` is
// the algorithm axes of a gridworld sweep and every axis of a car-following sweep (its
// configurations then share seeds: common random numbers, runner/sweep/following_runs.h).

#include <cstdint>
#include <string>
#include <vector>

#include "config/scenario.h"
#include "config/toml_reader.h"
#include "runner/sweep/file.h"

namespace satsim::runner {

// A plan's mode, as sweep_plan.toml writes it.
inline constexpr const char* kGridworldMode = "gridworld";
inline constexpr const char* kFollowingMode = "car_following";

struct SweepRun {
  std::size_t index = 0;
  std::string id;
  int replicate = 0;
  std::uint64_t seed = 0;
  std::vector<std::string> values;            // one value text per axis, in axis order
  std::vector<config::Override> overrides;    // [set], the axes, then seed
};

struct SweepPlan {
  std::string name;
  std::string mode = kGridworldMode;  // the base scenario's mode
  std::vector<std::string> axes;    // axis keys
  std::vector<std::string> paired;  // the subset of axes that share seeds
  int seeds = 1;
  bool show_replicate = false;      // `seeds` was written
  std::vector<SweepRun> runs;
};

// Expands the sweep (reads the base scenario once for its seed). Throws InputError.
SweepPlan expand_sweep(const SweepSpec& spec);

// The scenario of one run (the base with the run's overrides). Errors that come from
// an axis or a [set] value are located at it in the sweep file and name the run.
config::LoadedScenario load_sweep_run(const SweepSpec& spec, const SweepRun& run);

// Run index % count == index_of_shard.
struct Shard {
  std::size_t index = 0;
  std::size_t count = 1;
  bool contains(std::size_t run_index) const { return run_index % count == index; }
};
// Parses "I/N" (0 <= I < N). Throws InputError located at `--shard`.
Shard parse_shard(const std::string& text);

// The plan as TOML text (written to DIR/sweep_plan.toml) and back. Reading checks
// the structure and throws InputError naming `file`.
std::string plan_toml(const SweepPlan& plan);

// The first lines of a sweep's report.md: "# Sweep: <name>", then "<n> <runs_noun> over `a`,
// `b`; <k> seeds per configuration; paired axes (<shared>): `p`." (no "over" without axes,
// no paired clause without paired axes), without the final period and newline.
std::string sweep_report_heading(const SweepPlan& plan, const std::string& runs_noun, const std::string& shared);
SweepPlan read_plan_toml(std::string_view text, const std::string& file);

}  // namespace satsim::runner
