#pragma once
// Learned tables on disk: a versioned, line-oriented text format that round-trips every
// double exactly (values printed with %.17g). Full description: learner/README.md.
//
//   satsim-tables 1                  magic and format version
//   algorithm satisficing            algorithm_name(); decides the tables (G and L, or Q)
//   states 256
//   actions 4
//   gamma 0.94999999999999996        every LearnerParams field, in this order:
//   alpha_kind paper_decay           paper_decay | constant
//   alpha_constant 0.10000000000000001
//   tremble_H ... tremble_decay ... caution_q ... greedy_probability ... temperature ...
//   epsilon ... initial_value ... q_initial_value ...
//   seed 42                          the learner's seed as the run recorded it
//   epochs_trained 10000
//   G 0 <num_actions values>         one row per state, states in order; then the L rows
//   ...                              (or only Q rows for the Q-learners)

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "learner/algorithm.h"
#include "learner/learner_params.h"
#include "learner/tables.h"

namespace satsim::learner {

inline constexpr int kTableFormatVersion = 1;
inline constexpr std::string_view kTableMagic = "satsim-tables";

struct TableFileHeader {
  Algorithm algorithm = Algorithm::Satisficing;
  LearnerParams params;
  std::uint64_t seed = 0;
  std::uint64_t epochs_trained = 0;
};

struct TableFile {
  TableFileHeader header;
  Tables tables;
};

// The file text. Throws std::invalid_argument when the tables' kind does not match the
// algorithm (G/L for satisficing and normalized_softmax, Q for the rest).
std::string format_tables(const TableFileHeader& header, const Tables& tables);

// Parses file text; `file_name` is used in errors. Throws satsim::InputError
// ("file:line:col: key: message") at the first problem: wrong magic or version, a
// missing, misspelt or out-of-order key, a value that is not a number or out of range
// (params are checked with check_params), a missing or short row, a negative G or L, a
// non-finite value, or text after the last row.
TableFile parse_tables(std::string_view text, const std::string& file_name);

// Writes format_tables() atomically (write_file_atomic).
void save_tables(const std::filesystem::path& path, const TableFileHeader& header, const Tables& tables);

// read_file + parse_tables; errors name the path as given.
TableFile load_tables(const std::filesystem::path& path);

}  // namespace satsim::learner
