#pragma once
// A sweep file (TOML, docs/SWEEPS.md): a base scenario and the keys to vary.
//
//   base = "../paper/section4_3.toml"   # relative to the sweep file
//   name = "section 4.3"                # optional; default: the file's stem
//   seeds = 3                           # optional replicate axis (derived seeds), default 1
//   paired = ["learner.algorithms"]     # optional; default: the algorithm axes present
//   [set]                               # optional: overrides applied to every run
//   "experiment.epochs" = 2000
//   [axes]                              # in file order; the first varies slowest
//   "world.rc" = [0.6, 0.99]
//   "world.random.obstacles" = { from = 5, to = 65, step = 10 }
//
// Reading is strict: unknown keys, empty lists, bad ranges and values that are not
// scalars or arrays are one-line InputErrors located in the sweep file. Whether the
// keys exist in the base scenario is checked when the sweep is expanded (runner/sweep/plan.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/input_error.h"

namespace satsim::runner {

// One value of an axis (or of [set]): its TOML text, as `--set key=<text>` takes it,
// and where it was written.
struct SweepValue {
  std::string text;
  InputLocation where;
};

struct SweepAxis {
  std::string key;                 // dotted key path in the base scenario
  std::vector<SweepValue> values;  // never empty
  InputLocation where;
};

struct SweepSetting {
  std::string key;
  SweepValue value;
};

struct SweepSpec {
  std::string file;                    // the sweep file as the user named it
  std::string name;
  std::filesystem::path base;          // the base scenario, resolved against the sweep file's folder
  int seeds = 1;                       // replicates per configuration
  bool seeds_given = false;            // `seeds` was written (the replicate axis is then shown)
  std::vector<std::string> paired;     // axes that do not enter the derived seed
  bool paired_given = false;           // `paired` was written (else the mode's default applies, runner/sweep/plan.h)
  std::vector<SweepSetting> settings;  // [set], in file order
  std::vector<SweepAxis> axes;         // [axes], in file order
};

// Reads a sweep file. Throws InputError.
SweepSpec read_sweep_file(const std::filesystem::path& file);

// The same from text; `base_dir` resolves `base`.
SweepSpec read_sweep_text(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir);

}  // namespace satsim::runner
