#include "runner/gridworld/outputs.h"

#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>


#include "learner/table_io.h"
#include "runner/gridworld/converged_to.h"
#include "runner/gridworld/figures.h"
#include "runner/gridworld/pictures.h"
#include "runner/gridworld/report.h"
#include "runner/gridworld/result_columns.h"
#include "runner/output/made_by.h"

namespace satsim::runner {

std::string curve_csv(const std::vector<AlgorithmResult>& results) {
  std::string out = result_header(kCurveColumns) + '\n';
  for (const auto& r : results)
    for (const auto& c : r.curve) append_result_row(out, learner::algorithm_name(r.algorithm), c, kCurveColumns);
  return out;
}

std::string worlds_csv(const std::vector<AlgorithmResult>& results) {
  std::string out = result_header(kWorldColumns) + '\n';
  for (const auto& r : results)
    for (const auto& w : r.worlds) append_result_row(out, learner::algorithm_name(r.algorithm), w, kWorldColumns);
  return out;
}

std::string gridworld_summary_json(const config::GridScenario& s, const std::vector<AlgorithmResult>& results) {
  nlohmann::ordered_json root;
  root["mode"] = "gridworld";
  root["satsim"] = made_by();
  root["scenario"] = s.name;
  root["seed"] = s.seed;
  root["rc"] = s.rc;
  root["gamma"] = s.learner.gamma;
  root["learners"] = s.experiment.learners;
  root["worlds"] = s.random_world ? s.worlds : 1;
  root["epochs"] = s.experiment.epochs;
  root["goal_reached_threshold"] = kGoalReachedThreshold;  // what converged_to calls "goal"
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& r : results) {
    nlohmann::ordered_json a;
    a["algorithm"] = learner::algorithm_name(r.algorithm);
    a["rc"] = s.rc;
    a["gamma"] = s.learner.gamma;
    a["learners"] = s.experiment.learners;
    a["worlds"] = s.random_world ? s.worlds : 1;
    a["epochs"] = s.experiment.epochs;
    a["steady_path_length"] = r.steady_path_length;
    a["steady_collisions"] = r.steady_collisions;
    a["steady_path_length_ci95"] = r.steady_path_length_ci95;  // 95 % t-interval half-width across learners
    a["steady_collisions_ci95"] = r.steady_collisions_ci95;
    a["steady_reached_fraction"] = r.steady_reached_fraction;
    // Mean over worlds of each world's convergence epoch; null when no world converged.
    if (r.worlds_converged > 0) a["convergence_epoch"] = r.convergence_epoch_mean;
    else a["convergence_epoch"] = nullptr;
    // Converged to a steady state that reaches the goal or one that does not (runner/gridworld/converged_to.h).
    if (const auto to = converged_to(r)) a["converged_to"] = *to;
    else a["converged_to"] = nullptr;
    a["worlds_converged"] = r.worlds_converged;
    a["env_steps"] = r.env_steps;
    a["capped_learning_epochs"] = r.capped_epochs;
    a["test_trials"] = r.test_trials;
    a["capped_test_trials"] = r.capped_test_trials;
    a["wall_seconds"] = r.wall_seconds;  // the only field that differs between identical runs
    a["seed"] = s.seed;
    list.push_back(std::move(a));
  }
  root["algorithms"] = std::move(list);
  return root.dump(2) + "\n";
}

OutputSet gridworld_outputs(const config::GridScenario& s, const std::vector<AlgorithmResult>& results) {
  OutputSet out;
  out.add("curve.csv", curve_csv(results));
  out.add("worlds.csv", worlds_csv(results));
  out.add("summary.json", gridworld_summary_json(s, results));
  std::ostringstream toml;
  toml << "# Effective scenario: defaults and overrides applied. `satsim run` on this file repeats the run.\n"
       << config::grid_scenario_to_toml(s) << "\n";
  out.add("scenario.toml", toml.str());
  for (const auto& r : results) {
    const std::string name(learner::algorithm_name(r.algorithm));
    const std::size_t per_world = static_cast<std::size_t>(s.experiment.learners);
    for (std::size_t i = 0; i < r.tables.size(); ++i) {
      learner::TableFileHeader h;
      h.algorithm = r.algorithm;
      h.params = s.learner;
      h.seed = learner_seed(s.seed, static_cast<int>(i / per_world), static_cast<int>(i % per_world));
      h.epochs_trained = static_cast<std::uint64_t>(s.experiment.epochs);
      const std::string file = r.tables.size() == 1
                                   ? "tables/" + name + ".tables"
                                   : "tables/" + name + "_w" + std::to_string(i / per_world) + "_l" +
                                         std::to_string(i % per_world) + ".tables";
      out.add(file, learner::format_tables(h, r.tables[i]));
    }
  }
  std::vector<std::string> pictures;
  std::optional<render::Renderer> renderer;  // one off-screen context for figures and pictures
  if (s.figures) {
    for (auto& [name, png] : gridworld_figures(s, results, renderer)) {
      pictures.push_back(name);
      out.add(name, std::move(png));
    }
  }
  if (s.pictures) {
    for (auto& [name, png] : gridworld_pictures(s, results, renderer)) {
      pictures.push_back(name);
      out.add(name, std::move(png));
    }
  }
  out.add("report.md", gridworld_report_md(s, results, pictures));
  return out;
}

}  // namespace satsim::runner
