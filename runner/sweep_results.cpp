#include "runner/sweep_results.h"

#include <charconv>
#include <cstdint>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else
      out.back() += c;
  }
  return out;
}

template <typename T>
T parse(const std::string& text, const std::filesystem::path& path) {
  T v{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw InputError({path.string(), 0, 0}, "", "not a number: '" + text + "'");
  return v;
}

learner::Algorithm algorithm_of(const std::string& name, const std::filesystem::path& path) {
  const auto a = learner::parse_algorithm(name);
  if (!a) throw InputError({path.string(), 0, 0}, "", "unknown algorithm '" + name + "'");
  return *a;
}

AlgorithmResult& result_for(std::vector<AlgorithmResult>& rs, const std::string& name,
                            const std::filesystem::path& path) {
  const learner::Algorithm a = algorithm_of(name, path);
  for (auto& r : rs)
    if (r.algorithm == a) return r;
  throw InputError({path.string(), 0, 0}, "", "algorithm '" + name + "' is not in sweep_algorithms.csv");
}

}  // namespace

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
    for (const auto& d : dirs)
      if (std::filesystem::is_regular_file(d / "runs" / run.id / "done")) {
        found = d / "runs" / run.id;
        break;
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

std::vector<std::vector<std::string>> read_csv_rows(const std::filesystem::path& path, std::size_t columns) {
  const std::string text = read_file(path);
  std::vector<std::vector<std::string>> rows;
  std::size_t pos = 0;
  int line = 0;
  while (pos < text.size()) {
    const auto end = text.find('\n', pos);
    const std::string l = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() : end + 1;
    ++line;
    auto fields = split(l);
    if (fields.size() != columns)
      throw InputError({path.string(), line, 1}, "", "expected " + std::to_string(columns) + " columns");
    if (line > 1) rows.push_back(std::move(fields));
  }
  return rows;
}

std::vector<AlgorithmResult> read_run_results(const std::filesystem::path& run_dir) {
  std::vector<AlgorithmResult> out;
  const auto algorithms = run_dir / "sweep_algorithms.csv";
  for (const auto& row : read_csv_rows(algorithms, 13)) {
    AlgorithmResult r;
    r.algorithm = algorithm_of(row[0], algorithms);
    r.steady_path_length = parse<double>(row[1], algorithms);
    r.steady_collisions = parse<double>(row[2], algorithms);
    r.steady_reached_fraction = parse<double>(row[3], algorithms);
    r.convergence_epoch_mean = parse<double>(row[4], algorithms);
    r.worlds_converged = parse<int>(row[5], algorithms);
    r.env_steps = parse<std::uint64_t>(row[7], algorithms);
    r.capped_epochs = parse<std::uint64_t>(row[8], algorithms);
    r.test_trials = parse<std::uint64_t>(row[9], algorithms);
    r.capped_test_trials = parse<std::uint64_t>(row[10], algorithms);
    r.steady_path_length_ci95 = parse<double>(row[11], algorithms);
    r.steady_collisions_ci95 = parse<double>(row[12], algorithms);
    out.push_back(std::move(r));
  }
  const auto worlds = run_dir / "sweep_worlds.csv";
  for (const auto& row : read_csv_rows(worlds, 7)) {
    WorldResult w;
    w.world = parse<int>(row[1], worlds);
    w.obstacles = parse<int>(row[2], worlds);
    w.shortest_path = parse<int>(row[3], worlds);
    w.steady_path_length = parse<double>(row[4], worlds);
    w.steady_collisions = parse<double>(row[5], worlds);
    w.convergence_epoch = parse<int>(row[6], worlds);
    result_for(out, row[0], worlds).worlds.push_back(std::move(w));
  }
  const auto curve = run_dir / "curve.csv";
  for (const auto& row : read_csv_rows(curve, 10)) {
    CurvePoint c;
    c.epoch = parse<int>(row[1], curve);
    c.path_length_mean = parse<double>(row[2], curve);
    c.path_length_sd = parse<double>(row[3], curve);
    c.path_length_ci95 = parse<double>(row[4], curve);
    c.collisions_mean = parse<double>(row[5], curve);
    c.collisions_sd = parse<double>(row[6], curve);
    c.collisions_ci95 = parse<double>(row[7], curve);
    c.reached_fraction = parse<double>(row[8], curve);
    c.exploration_set_mean = parse<double>(row[9], curve);
    result_for(out, row[0], curve).curve.push_back(c);
  }
  return out;
}

}  // namespace satsim::runner
