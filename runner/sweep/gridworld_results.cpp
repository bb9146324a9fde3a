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

}  // namespace

learner::Algorithm csv_algorithm(const CsvRow& row, std::size_t i, const std::filesystem::path& path) {
  const auto a = learner::parse_algorithm(row.at(i));
  if (!a)
    throw InputError({path.string(), row.line, 0}, "algorithm",
                     "unknown algorithm '" + one_line(row.at(i)).substr(0, 40) + "'");
  return *a;
}

std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir) {
  std::vector<AlgorithmResult> out;
  const auto algorithms = run_dir / "sweep_algorithms.csv";
  for (const auto& row : read_csv_rows(algorithms, kSweepAlgorithmsColumns.size())) {
    AlgorithmResult r;
    r.algorithm = csv_algorithm(row, 0, algorithms);
    r.steady_path_length = csv_cell<double>(row, 1, algorithms, kSweepAlgorithmsColumns[1]);
    r.steady_collisions = csv_cell<double>(row, 2, algorithms, kSweepAlgorithmsColumns[2]);
    r.steady_reached_fraction = csv_cell<double>(row, 3, algorithms, kSweepAlgorithmsColumns[3]);
    r.convergence_epoch_mean = csv_cell<double>(row, 4, algorithms, kSweepAlgorithmsColumns[4]);
    r.worlds_converged = csv_cell<int>(row, 5, algorithms, kSweepAlgorithmsColumns[5]);
    r.env_steps = csv_cell<std::uint64_t>(row, 7, algorithms, kSweepAlgorithmsColumns[7]);
    r.capped_epochs = csv_cell<std::uint64_t>(row, 8, algorithms, kSweepAlgorithmsColumns[8]);
    r.test_trials = csv_cell<std::uint64_t>(row, 9, algorithms, kSweepAlgorithmsColumns[9]);
    r.capped_test_trials = csv_cell<std::uint64_t>(row, 10, algorithms, kSweepAlgorithmsColumns[10]);
    r.steady_path_length_ci95 = csv_cell<double>(row, 11, algorithms, kSweepAlgorithmsColumns[11]);
    r.steady_collisions_ci95 = csv_cell<double>(row, 12, algorithms, kSweepAlgorithmsColumns[12]);
    out.push_back(std::move(r));
  }
  const auto worlds = run_dir / "sweep_worlds.csv";
  for (const auto& row : read_csv_rows(worlds, 7)) {
    WorldResult w;
    w.world = csv_cell<int>(row, 1, worlds, "world");
    w.obstacles = csv_cell<int>(row, 2, worlds, "obstacles");
    w.shortest_path = csv_cell<int>(row, 3, worlds, "shortest_path");
    w.steady_path_length = csv_cell<double>(row, 4, worlds, "steady_path_length");
    w.steady_collisions = csv_cell<double>(row, 5, worlds, "steady_collisions");
    w.convergence_epoch = csv_cell<int>(row, 6, worlds, "convergence_epoch");
    result_for(out, row, worlds).worlds.push_back(std::move(w));
  }
  const auto curve = run_dir / "curve.csv";
  for (const auto& row : read_csv_rows(curve, 10)) {
    CurvePoint c;
    c.epoch = csv_cell<int>(row, 1, curve, "epoch");
    c.path_length_mean = csv_cell<double>(row, 2, curve, "path_length_mean");
    c.path_length_sd = csv_cell<double>(row, 3, curve, "path_length_sd");
    c.path_length_ci95 = csv_cell<double>(row, 4, curve, "path_length_ci95");
    c.collisions_mean = csv_cell<double>(row, 5, curve, "collisions_mean");
    c.collisions_sd = csv_cell<double>(row, 6, curve, "collisions_sd");
    c.collisions_ci95 = csv_cell<double>(row, 7, curve, "collisions_ci95");
    c.reached_fraction = csv_cell<double>(row, 8, curve, "reached_fraction");
    c.exploration_set_mean = csv_cell<double>(row, 9, curve, "exploration_set_mean");
    result_for(out, row, curve).curve.push_back(c);
  }
  return out;
}

}  // namespace satsim::runner
