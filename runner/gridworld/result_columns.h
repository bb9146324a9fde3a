#pragma once
// The columns of a gridworld run's result files, each listed once: curve.csv (a
// CurvePoint a row), worlds.csv and a sweep run's sweep_worlds.csv (a WorldResult a row)
// and a sweep run's sweep_algorithms.csv (an AlgorithmResult a row). Every row starts with
// its algorithm's name, then these columns in order. The writers (runner/gridworld/outputs,
// runner/sweep/gridworld_runs) and the reader that merges a sweep's runs
// (runner/sweep/gridworld_results) go by the same list, so that no column can be written in
// one place and read from another.
//
// Numbers are written as shortest round-trip text (core/number_text.h) and integers in
// decimal, so a value read back equals the one written.

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "core/number_text.h"
#include "runner/gridworld/experiment.h"

namespace satsim::runner {

template <class Record>
struct ResultColumn {
  const char* name;
  // A member of the record, or a count derived from it (written, not read back).
  std::variant<double Record::*, int Record::*, std::uint64_t Record::*, std::size_t (*)(const Record&)> value;
};

inline constexpr std::array<ResultColumn<CurvePoint>, 9> kCurveColumns{{
    {"epoch", &CurvePoint::epoch},
    {"path_length_mean", &CurvePoint::path_length_mean},
    {"path_length_sd", &CurvePoint::path_length_sd},
    {"path_length_ci95", &CurvePoint::path_length_ci95},
    {"collisions_mean", &CurvePoint::collisions_mean},
    {"collisions_sd", &CurvePoint::collisions_sd},
    {"collisions_ci95", &CurvePoint::collisions_ci95},
    {"reached_fraction", &CurvePoint::reached_fraction},
    {"exploration_set_mean", &CurvePoint::exploration_set_mean},
}};

inline constexpr std::array<ResultColumn<WorldResult>, 6> kWorldColumns{{
    {"world", &WorldResult::world},
    {"obstacles", &WorldResult::obstacles},
    {"shortest_path", &WorldResult::shortest_path},
    {"steady_path_length", &WorldResult::steady_path_length},
    {"steady_collisions", &WorldResult::steady_collisions},
    {"convergence_epoch", &WorldResult::convergence_epoch},
}};

inline constexpr std::array<ResultColumn<AlgorithmResult>, 12> kAlgorithmColumns{{
    {"steady_path_length", &AlgorithmResult::steady_path_length},
    {"steady_collisions", &AlgorithmResult::steady_collisions},
    {"steady_reached_fraction", &AlgorithmResult::steady_reached_fraction},
    {"convergence_epoch_mean", &AlgorithmResult::convergence_epoch_mean},
    {"worlds_converged", &AlgorithmResult::worlds_converged},
    {"worlds", +[](const AlgorithmResult& r) { return r.worlds.size(); }},
    {"env_steps", &AlgorithmResult::env_steps},
    {"capped_epochs", &AlgorithmResult::capped_epochs},
    {"test_trials", &AlgorithmResult::test_trials},
    {"capped_test_trials", &AlgorithmResult::capped_test_trials},
    {"steady_path_length_ci95", &AlgorithmResult::steady_path_length_ci95},
    {"steady_collisions_ci95", &AlgorithmResult::steady_collisions_ci95},
}};

// "algorithm,<the columns>", without a newline.
template <class Record, std::size_t N>
std::string result_header(const std::array<ResultColumn<Record>, N>& columns) {
  std::string out = "algorithm";
  for (const auto& c : columns) (out += ',') += c.name;
  return out;
}

// One row: the algorithm's name, then the record's columns, and a newline.
template <class Record, std::size_t N>
void append_result_row(std::string& out, std::string_view algorithm, const Record& r,
                       const std::array<ResultColumn<Record>, N>& columns) {
  out += algorithm;
  for (const auto& c : columns) {
    out += ',';
    std::visit(
        [&](auto v) {
          if constexpr (std::is_same_v<decltype(v), double Record::*>)
            out += shortest_number(r.*v);
          else if constexpr (std::is_member_object_pointer_v<decltype(v)>)
            out += std::to_string(r.*v);
          else
            out += std::to_string(v(r));
        },
        c.value);
  }
  out += '\n';
}

}  // namespace satsim::runner
