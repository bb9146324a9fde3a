#pragma once
// Expectations of a scenario: bands on the metrics of its summary.json and golden
// hashes of its output files, checked by `satsim check` (runner/check/check.h).
//
//   [expectations]
//   "algorithms.satisficing.steady_collisions" = { min = 0.0, max = 2.0 }
//   "algorithms.softmax.steady_path_length" = { max = 400 }
//   collisions_haptic = { equals = 0 }
//   [expectations.hashes]
//   "curve.csv" = "8c0e1f2a3b4c5d6e"
//
// Metric addressing: a dotted path into summary.json, one object key a part. A part
// that meets an array selects the element whose "algorithm" field equals it, so
// "algorithms.satisficing.steady_collisions" is the steady_collisions of the element
// of the "algorithms" array with "algorithm" = "satisficing"; a part of digits
// selects by index instead ("algorithms.0.steady_collisions"). Car-following
// summaries keep their metrics at the top level ("collisions_haptic"). Unquoted
// dotted keys (algorithms.satisficing.steady_collisions = {...}) nest tables in
// TOML; they are read as the same path.
//
// A band holds min and/or max (inclusive), or equals (with an optional absolute
// tolerance, default 0). The measured value must be a finite number; a null (say a
// convergence epoch that never came) fails every band.
//
// Hashes: output file name (relative to the run's output folder) -> 16 lower-case
// hex digits, hex64(fnv1a64(file bytes)) of core/atomic_file.h. Hash only files whose
// bytes depend on the scenario and seed alone: curve.csv, worlds.csv, tables/*; not
// summary.json (it records wall time) nor scenario.toml (it records these expectations).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "config/toml_reader.h"

namespace satsim::config {

struct MetricBand {
  std::string metric;               // dotted path into summary.json
  std::optional<double> min, max;   // inclusive bounds
  std::optional<double> equals;     // exact value (within tolerance)
  double tolerance = 0.0;           // absolute, for equals only

  // "[0, 2]", ">= 0", "<= 400", "= 0", "= 1 ± 0.01".
  std::string describe() const;
  // Whether `value` lies in the band (never for NaN or infinity).
  bool contains(double value) const;

  friend bool operator==(const MetricBand&, const MetricBand&) = default;
};

struct Expectations {
  std::vector<MetricBand> bands;              // sorted by metric path
  std::map<std::string, std::string> hashes;  // output file -> hex64 of fnv1a64

  bool empty() const { return bands.empty() && hashes.empty(); }
  friend bool operator==(const Expectations&, const Expectations&) = default;
};

// Reads the optional [expectations] table of `doc`; `root` is the document's root
// section, whose `expectations` key this marks as read. Throws InputError for an unknown field,
// a band with neither bound, equals together with min/max, min > max, a non-finite
// number, a hash that is not 16 hex digits or a hash file name that is absolute or
// climbs out of the output folder.
Expectations read_expectations(const Document& doc, Section& root);

// The [expectations] table as TOML (an empty table when there are none); reading it
// back gives the same Expectations.
toml::table expectations_to_toml(const Expectations& e);

}  // namespace satsim::config
