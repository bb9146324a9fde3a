#pragma once
// `satsim bench paper` as sweeps (docs/SWEEPS.md, "The paper as sweeps"): the shipped
// sweep files scenarios/sweeps/bench_paper_4_2.toml (Sections 4.2 and 4.4, the
// corridor world) and bench_paper_4_3.toml (Section 4.3, random worlds) at a chosen
// scale, run as one sweep of two parts, and their results read back for the report.
//
// A bench output folder DIR holds
//   DIR/bench_paper.toml   the scale (learners, epochs, sections): what `--from DIR` reports
//   DIR/sweep-4.2/         the sweep folder of Sections 4.2/4.4 (when either is asked for)
//   DIR/sweep-4.3/         the sweep folder of Section 4.3
//   DIR/sweep-maps/        the Section 4.2 table on the corridor-world family (bench_paper_maps.toml;
//                          asked for by section "maps", not run by default)
// Each run is one algorithm in one configuration, so the runs are many (40 at the
// default sections), and the report is built from the runs' files only: the same bytes whether
// the runs ran in one process, on any thread count, or as shards on a cluster.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "runner/gridworld/experiment.h"
#include "sim/gridworld/optimal_policy.h"
#include "runner/sweep/file.h"

namespace satsim::runner {

inline constexpr int kPaperDefaultLearners = 10;  // minutes on 2 cores on the paper's protocol (README, benchmarks)
inline constexpr int kPaperDefaultEpochs = 20000;
inline constexpr int kPaperWorldsPerDensity = 10;
inline constexpr int kPaperLearnersPerMemberDivisor = 5;  // the family: learners / 5 a member, at least 2

// The sections a bench can report, in the order a scale lists them (one scale, one folder).
inline constexpr std::array<const char*, 4> kPaperSections = {"4.2", "4.3", "4.4", "maps"};

struct PaperScale {
  // Per configuration: all in the one world of Sections 4.2/4.4, spread over the ten
  // worlds of a density in Section 4.3 (at least one a world), so 1000 is the paper's scale.
  int learners = kPaperDefaultLearners;
  int epochs = kPaperDefaultEpochs;
  std::vector<std::string> sections{"4.2", "4.3", "4.4"};

  bool wants(const std::string& section) const;
  int learners_per_world() const;   // Section 4.3
  int learners_per_member() const;  // the corridor family
};

struct PaperSweep {
  std::string folder;  // "sweep-4.2" or "sweep-4.3", inside the bench's output folder
  SweepSpec spec;
};

// The sweeps of `scale`, read from `sweep_dir` (scenarios/sweeps): [set]'s
// experiment.epochs and experiment.learners replaced by the scale, and the
// learner.algorithms axis kept to the algorithms the sections compare (4.2:
// satisficing, softmax, greedy; 4.4: satisficing, normalized_softmax).
// Throws InputError (a missing file, an algorithm the sections need and the file lacks).
std::vector<PaperSweep> paper_sweeps(const PaperScale& scale, const std::filesystem::path& sweep_dir);

// DIR/bench_paper.toml, and back (throws InputError naming `file`).
std::string paper_scale_toml(const PaperScale& scale);
PaperScale read_paper_scale(const std::filesystem::path& file);

struct PaperResults {
  PaperScale scale;
  // Sections 4.2/4.4 by rc, and Section 4.3 by (rc, obstacles); the algorithms of a
  // configuration in the order of the sweep's algorithm axis.
  std::map<double, std::vector<AlgorithmResult>> corridor;
  // The controls beside the learners: a configuration's two reference policies, solved from
  // a run's scenario (sim/gridworld/optimal_policy.h) with its learners' γ; the mean over its
  // worlds (Section 4.3: the ten of a density). A configuration whose worlds are not solved
  // (too large) has none, and the report then shows no controls.
  struct Reference {
    grid::PolicyOutcome optimal, fewest_collisions;
  };
  std::map<double, Reference> corridor_reference;
  std::map<std::pair<double, int>, Reference> random_reference;
  std::map<std::pair<double, int>, std::vector<AlgorithmResult>> random_worlds;
  // The corridor family: each member's `world` value (TOML text) in the sweep's order, and
  // results by (member index, rc).
  std::vector<std::string> map_members;
  std::map<std::pair<std::size_t, double>, std::vector<AlgorithmResult>> maps;
  std::uint64_t env_steps = 0;
};

// `wanted` in kPaperSections' order, each once.
std::vector<std::string> canonical_sections(const std::vector<std::string>& wanted);

// Reads the results of a bench output folder, or of several that hold shards of one
// bench (each with the same bench_paper.toml and plans): all of its sections, or only
// `sections` of them (then the results' scale lists those, and the other sections' runs
// need not be finished). Throws InputError when a run is missing, the folders disagree or
// a section is not the folder's.
PaperResults read_paper_results(const std::vector<std::filesystem::path>& dirs,
                                const std::vector<std::string>& sections = {});

}  // namespace satsim::runner
