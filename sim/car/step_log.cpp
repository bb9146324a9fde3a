#include "sim/car/step_log.h"

#include <charconv>
#include <cstdio>
#include <system_error>
#include <variant>

#include "core/csv.h"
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

std::vector<StepRecord> parse_step_csv(std::string_view text, const std::string& file) {
  std::vector<StepRecord> records;
  CsvReader reader(text, file);
  CsvRecord row;
  if (!reader.next(row)) throw InputError({file, 1, 1}, "header", "empty step log");
  bool header_ok = row.size() == kStepRecordColumns.size();
  for (std::size_t i = 0; header_ok && i < row.size(); ++i) header_ok = row[i] == kStepRecordColumns[i];
  if (!header_ok) {
    const std::string header = step_csv_header();
    throw InputError({file, 1, 1}, "header", "expected the step-log header \"" +
                                                 header.substr(0, header.size() - 1) + "\"");
  }
  while (reader.next(row)) {
    // One empty line at the end is a final newline, not a row.
    if (row.size() == 1 && row[0].empty() && !row.fields[0].quoted && reader.at_end()) break;
    StepRecord r;
    for (std::size_t i = 0; i < std::size(kFields); ++i) {
      const std::string key(kStepRecordColumns[i]);
      if (i >= row.size()) {
        throw InputError({file, row.fields.back().line, row.end_column}, key,
                         "missing field: a row has " + std::to_string(std::size(kFields)) + " fields");
      }
      const CsvField& field = row.fields[i];
      const char* first = field.text.data();
      const char* last = first + field.text.size();
      std::from_chars_result res{};
      if (const auto* d = std::get_if<double StepRecord::*>(&kFields[i])) {
        res = std::from_chars(first, last, r.**d);
      } else {
        res = std::from_chars(first, last, r.*std::get<1>(kFields[i]));
      }
      if (res.ec != std::errc() || res.ptr != last || first == last) {
        throw InputError({file, field.line, field.column}, key, "not a number: \"" + field.text + "\"");
      }
    }
    if (row.size() > std::size(kFields)) {
      const CsvField& extra = row.fields[std::size(kFields)];
      throw InputError({file, extra.line, extra.column - 1}, "row",  // at the comma that starts it
                       "extra fields: a row has " + std::to_string(std::size(kFields)) + " fields");
    }
    records.push_back(r);
  }
  return records;
}

}  // namespace satsim::car
