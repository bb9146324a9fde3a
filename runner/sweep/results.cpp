#include "runner/sweep/results.h"

#include <charconv>
#include <cmath>
#include <type_traits>
#include <cstdint>
#include <system_error>

#include "core/atomic_file.h"
#include "core/csv.h"
#include "core/input_error.h"

namespace satsim::runner {

SweepPlan read_sweep_plan(const std::vector<std::filesystem::path>& dirs) {
  if (dirs.empty()) throw InputError({"<command line>", 0, 0}, "", "needs at least one sweep output folder");
  const auto plan_file = dirs.front() / "sweep_plan.toml";
  const std::string plan_text = read_file(plan_file);
  for (const auto& d : dirs)
    if (read_file(d / "sweep_plan.toml") != plan_text)
      throw InputError({(d / "sweep_plan.toml").string(), 0, 0}, "",
                       "a different sweep than " + plan_file.string() + " (or a different expansion of it)");
  return read_plan_toml(plan_text, plan_file.string());
}

std::vector<std::filesystem::path> finished_run_dirs(const SweepPlan& plan,
                                                     const std::vector<std::filesystem::path>& dirs) {
  std::vector<std::filesystem::path> run_dirs;
  std::size_t missing = 0;
  std::string first_missing;
  for (const auto& run : plan.runs) {
    std::filesystem::path found;
    for (const auto& d : dirs) {
      std::error_code unreadable;  // a name the file system cannot hold is a run not found
      if (std::filesystem::is_regular_file(d / "runs" / run.id / "done", unreadable)) {
        found = d / "runs" / run.id;
        break;
      }
    }
    if (found.empty() && missing++ == 0) first_missing = run.id;
    run_dirs.push_back(found);
  }
  if (missing > 0)
    throw InputError({(dirs.front() / "sweep_plan.toml").string(), 0, 0}, "",
                     std::to_string(missing) + " of " + std::to_string(plan.runs.size()) +
                         " runs are not finished (first: " + first_missing +
                         "); run the missing shards (sweeping again resumes)");
  return run_dirs;
}

std::vector<CsvRow> read_csv_rows(const std::filesystem::path& path, std::size_t columns) {
  return parse_csv_rows(read_file(path), path, columns);
}

std::vector<CsvRow> parse_csv_rows(std::string_view text, const std::filesystem::path& path, std::size_t columns) {
  std::vector<CsvRow> rows;
  CsvReader reader(text, path.string());
  CsvRecord record;
  bool header = true;
  while (reader.next(record)) {
    require_csv_columns(record, columns, reader.file());
    if (header) {  // checked by its field count only: the columns are the writer's
      header = false;
      continue;
    }
    CsvRow row;
    for (auto& field : record.fields) row.push_back(std::move(field.text));
    row.line = record.line;
    rows.push_back(std::move(row));
  }
  if (header) throw InputError({path.string(), 1, 0}, "", "empty file: expected a header row");
  return rows;
}

template <typename T>
T csv_cell(const CsvRow& row, std::size_t i, const std::filesystem::path& path, std::string_view column) {
  const std::string& text = row.at(i);
  T v{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  bool ok = !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size();
  if constexpr (std::is_floating_point_v<T>) ok = ok && std::isfinite(v);
  if (!ok)
    throw InputError({path.string(), row.line, 0}, std::string(column),
                     std::string(std::is_floating_point_v<T> ? "not a finite number" : "not an integer") + ": '" +
                         one_line(text).substr(0, 40) + "'");
  return v;
}
template double csv_cell<double>(const CsvRow&, std::size_t, const std::filesystem::path&, std::string_view);
template int csv_cell<int>(const CsvRow&, std::size_t, const std::filesystem::path&, std::string_view);
template std::uint64_t csv_cell<std::uint64_t>(const CsvRow&, std::size_t, const std::filesystem::path&,
                                               std::string_view);

}  // namespace satsim::runner
