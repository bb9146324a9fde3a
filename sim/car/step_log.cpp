#include "sim/car/step_log.h"

#include <charconv>
#include <cstdio>
#include <system_error>
#include <variant>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::car {

namespace {

using Field = std::variant<double StepRecord::*, std::int32_t StepRecord::*>;

// The fields in column order; kept beside kStepRecordColumns by the static_assert below.
constexpr Field kFields[] = {
    &StepRecord::time_s,          &StepRecord::lead_position_m, &StepRecord::ego_position_m,
    &StepRecord::lead_speed_mps,  &StepRecord::ego_speed_mps,   &StepRecord::lead_accel_mps2,
    &StepRecord::ego_accel_mps2,  &StepRecord::gap_m,           &StepRecord::headway_s,
    &StepRecord::inverse_ttc_per_s, &StepRecord::headway_bin,   &StepRecord::inverse_ttc_bin,
    &StepRecord::state_bin,       &StepRecord::pedal_position,  &StepRecord::brake_pedal,
    &StepRecord::foot_force_N,    &StepRecord::haptic_force_N,  &StepRecord::action,
    &StepRecord::reward,          &StepRecord::eyes_on_road,    &StepRecord::collision,
};
static_assert(std::size(kFields) == kStepRecordColumns.size(),
              "step_log's field list must follow kStepRecordColumns");

}  // namespace

std::string step_csv_header() {
  std::string header;
  for (std::size_t i = 0; i < kStepRecordColumns.size(); ++i) {
    if (i > 0) header += ',';
    header += kStepRecordColumns[i];
  }
  header += '\n';
  return header;
}

void append_step_csv_row(const StepRecord& r, std::string& out) {
  char buffer[40];
  bool first = true;
  for (const Field& field : kFields) {
    if (!first) out += ',';
    first = false;
    int n = 0;
    if (const auto* d = std::get_if<double StepRecord::*>(&field)) {
      n = std::snprintf(buffer, sizeof buffer, "%.9g", r.**d);
    } else {
      n = std::snprintf(buffer, sizeof buffer, "%d", static_cast<int>(r.*std::get<1>(field)));
    }
    out.append(buffer, static_cast<std::size_t>(n));
  }
  out += '\n';
}

std::string format_step_csv(std::span<const StepRecord> records) {
  std::string out = step_csv_header();
  out.reserve(out.size() + records.size() * 200);
  for (const StepRecord& r : records) append_step_csv_row(r, out);
  return out;
}

void write_step_csv(const std::filesystem::path& path, std::span<const StepRecord> records) {
  write_file_atomic(path, format_step_csv(records));
}

std::vector<StepRecord> parse_step_csv(std::string_view text, const std::string& file) {
  std::vector<StepRecord> records;
  const std::string header = step_csv_header();
  std::size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view row = text.substr(pos, end - pos);
    if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
    pos = end + 1;
    ++line;
    if (line == 1) {
      if (row != std::string_view(header).substr(0, header.size() - 1)) {
        throw InputError({file, 1, 1}, "header", "expected the step-log header \"" +
                                                     header.substr(0, header.size() - 1) + "\"");
      }
      continue;
    }
    if (row.empty() && pos >= text.size()) break;  // final newline
    StepRecord r;
    std::size_t start = 0;
    for (std::size_t i = 0; i < std::size(kFields); ++i) {
      const std::string key(kStepRecordColumns[i]);
      if (start > row.size()) {
        throw InputError({file, line, static_cast<int>(row.size()) + 1}, key,
                         "missing field: a row has " + std::to_string(std::size(kFields)) + " fields");
      }
      std::size_t stop = row.find(',', start);
      if (stop == std::string_view::npos) stop = row.size();
      const char* first = row.data() + start;
      const char* last = row.data() + stop;
      const InputLocation where{file, line, static_cast<int>(start) + 1};
      std::from_chars_result res{};
      if (const auto* d = std::get_if<double StepRecord::*>(&kFields[i])) {
        res = std::from_chars(first, last, r.**d);
      } else {
        res = std::from_chars(first, last, r.*std::get<1>(kFields[i]));
      }
      if (res.ec != std::errc() || res.ptr != last || first == last) {
        throw InputError(where, key, "not a number: \"" + std::string(first, last) + "\"");
      }
      start = stop + 1;
    }
    if (start <= row.size()) {
      throw InputError({file, line, static_cast<int>(start)}, "row",
                       "extra fields: a row has " + std::to_string(std::size(kFields)) + " fields");
    }
    records.push_back(r);
  }
  if (line == 0) throw InputError({file, 1, 1}, "header", "empty step log");
  return records;
}

std::vector<StepRecord> read_step_csv(const std::filesystem::path& path) {
  return parse_step_csv(read_file(path), path.string());
}

}  // namespace satsim::car
