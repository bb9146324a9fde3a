#pragma once
// The per-step log as CSV: a header row of kStepRecordColumns, then one row per step.
// Doubles are printed with "%.9g" (9 significant digits, C locale), integers with "%d",
// so the bytes of a log depend only on the values; reading a log back and writing it
// again reproduces the bytes exactly. (Replay starts from the simulation, not the log.)

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/car/step_record.h"

namespace satsim::car {

// "time_s,lead_position_m,...\n"
std::string step_csv_header();

// Appends one row (with its newline) to `out`; reuses out's capacity, no other allocation.
void append_step_csv_row(const StepRecord& r, std::string& out);

std::string format_step_csv(std::span<const StepRecord> records);

// Parses a log (CSV as core/csv.h reads it). Throws satsim::InputError("file:line:col:
// column: message") on a wrong header, a wrong field count, malformed quoting, or a field
// that is not a number (integers for the integer columns). `file` names the source in errors.
std::vector<StepRecord> parse_step_csv(std::string_view text, const std::string& file);

}  // namespace satsim::car
