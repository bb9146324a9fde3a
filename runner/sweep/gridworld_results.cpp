#include "runner/sweep/gridworld_results.h"

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {
namespace {

AlgorithmResult& result_for(std::vector<AlgorithmResult>& rs, const CsvRow& row, const std::filesystem::path& path) {
  const learner::Algorithm a = csv_algorithm(row, 0, path);
  for (auto& r : rs)
    if (r.algorithm == a) return r;
  throw InputError({path.string(), row.line, 0}, "algorithm",
                   "algorithm '" + row[0] + "' is not in sweep_algorithms.csv");
}

// A row's columns after the algorithm's name into a record; derived columns are skipped.
template <class Record, std::size_t N>
Record read_result_row(const CsvRow& row, const std::array<ResultColumn<Record>, N>& columns,
                       const std::filesystem::path& path) {
  Record r;
  for (std::size_t i = 0; i < N; ++i)
    std::visit(
        [&](auto v) {
          using V = decltype(v);
          if constexpr (std::is_member_object_pointer_v<V>)
            r.*v = csv_cell<std::remove_reference_t<decltype(r.*v)>>(row, i + 1, path, columns[i].name);
        },
        columns[i].value);
  return r;
}

}  // namespace

learner::Algorithm csv_algorithm(const CsvRow& row, std::size_t i, const std::filesystem::path& path) {
  const auto a = learner::parse_algorithm(row.at(i));
  if (!a)
    throw InputError({path.string(), row.line, 0}, "algorithm",
                     "unknown algorithm '" + one_line(row.at(i)).substr(0, 40) + "'");
  return *a;
}

std::string_view sweep_algorithms_column(std::size_t i) {
  return i == 0 ? "algorithm" : kAlgorithmColumns.at(i - 1).name;
}

std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir) {
  std::vector<AlgorithmResult> out;
  const auto algorithms = run_dir / "sweep_algorithms.csv";
  for (const auto& row : read_csv_rows(algorithms, kSweepAlgorithmsColumnCount)) {
    AlgorithmResult r = read_result_row(row, kAlgorithmColumns, algorithms);
    r.algorithm = csv_algorithm(row, 0, algorithms);
    out.push_back(std::move(r));
  }
  const auto worlds = run_dir / "sweep_worlds.csv";
  for (const auto& row : read_csv_rows(worlds, 1 + kWorldColumns.size()))
    result_for(out, row, worlds).worlds.push_back(read_result_row(row, kWorldColumns, worlds));
  const auto curve = run_dir / "curve.csv";
  for (const auto& row : read_csv_rows(curve, 1 + kCurveColumns.size()))
    result_for(out, row, curve).curve.push_back(read_result_row(row, kCurveColumns, curve));
  return out;
}

}  // namespace satsim::runner
