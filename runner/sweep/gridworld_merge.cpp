#include "runner/sweep/gridworld_merge.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/csv.h"
#include "core/input_error.h"
#include "runner/gridworld/converged_to.h"
#include "core/number_text.h"
#include "runner/stats/statistics.h"
#include "runner/sweep/figures.h"
#include "runner/sweep/gridworld_results.h"
#include "runner/sweep/plan.h"

namespace satsim::runner {
namespace {

// The column of sweep_algorithms.csv that holds the steady reached fraction (the
// algorithm's name is column 0).
constexpr std::size_t kReachedColumn = [] {
  for (std::size_t i = 0; i < kAlgorithmColumns.size(); ++i)
    if (std::string_view(kAlgorithmColumns[i].name) == "steady_reached_fraction") return i + 1;
  return std::size_t{0};
}();
static_assert(kReachedColumn > 0, "sweep_algorithms.csv has a steady_reached_fraction column");

// One world of one run, for one algorithm.
struct Unit {
  std::uint64_t seed = 0;
  int world = 0;
  double path = 0, collisions = 0, convergence = -1;
};

struct Arm {
  std::string label;
  std::vector<Unit> units;
  std::vector<double> reached;  // each run's steady reached fraction
};

std::string interval(const SampleSummary& s) {
  if (s.n == 0) return "–";
  return report_number(s.mean - s.ci95) + " … " + report_number(s.mean + s.ci95);
}

SampleSummary summary_of(const std::vector<Unit>& units, int which) {
  std::vector<double> xs;
  for (const auto& u : units) {
    if (which == 2 && u.convergence < 0) continue;
    xs.push_back(which == 0 ? u.path : which == 1 ? u.collisions : u.convergence);
  }
  return summarize(xs);
}

bool is_algorithm_key(const std::string& k) { return k == "learner.algorithms" || k == "learner.algorithm"; }

}  // namespace

SweepTables merge_gridworld_sweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& run_dirs) {
  const auto seed_axis = std::find(plan.axes.begin(), plan.axes.end(), "seed") - plan.axes.begin();
  auto paired = [&](std::size_t a) {
    return std::find(plan.paired.begin(), plan.paired.end(), plan.axes[a]) != plan.paired.end();
  };

  // results.csv, and the units grouped by configuration and by paired group.
  // A seed axis is the seed column itself: not repeated (a CSV with two "seed" columns).
  std::string csv = "index,id,replicate,seed";
  for (const auto& a : plan.axes)
    if (a != "seed") (csv += ',') += csv_field(a);
  (csv += ',') += result_header(kAlgorithmColumns);
  csv += '\n';
  std::vector<std::string> config_order, group_order;
  std::map<std::string, std::vector<std::string>> config_cells;  // configuration -> its axis values
  std::map<std::string, Arm> configs;                            // configuration + algorithm -> units
  std::map<std::string, std::vector<std::string>> config_arms;   // configuration -> arm keys in order
  std::map<std::string, std::vector<std::string>> group_cells;
  std::map<std::string, std::vector<std::string>> group_arm_keys;
  std::map<std::string, Arm> group_arms;
  for (const auto& run : plan.runs) {
    const auto& rd = run_dirs[run.index];
    const auto algorithms_file = rd / "sweep_algorithms.csv";
    std::vector<std::pair<std::string, double>> reached;  // algorithm, steady reached fraction
    for (const auto& row : read_csv_rows(algorithms_file, kSweepAlgorithmsColumnCount)) {
      // Every cell is checked before it is copied: a merged table holds only numbers a run wrote.
      (void)csv_algorithm(row, 0, algorithms_file);
      for (std::size_t i = 1; i < row.size(); ++i)
        (void)csv_cell<double>(row, i, algorithms_file, sweep_algorithms_column(i));
      reached.emplace_back(row[0], csv_cell<double>(row, kReachedColumn, algorithms_file, sweep_algorithms_column(kReachedColumn)));
      csv += std::to_string(run.index) + "," + run.id + "," + std::to_string(run.replicate) + "," +
             std::to_string(run.seed);
      for (std::size_t a = 0; a < run.values.size(); ++a)
        if (plan.axes[a] != "seed") (csv += ',') += csv_field(run.values[a]);
      for (const auto& f : row) (csv += ',') += csv_field(f);  // as read: quoted again if it was
      csv += "\n";
    }
    std::string config_key, group_key, arm_extra;
    std::vector<std::string> cells, gcells;
    for (std::size_t a = 0; a < plan.axes.size(); ++a) {
      if (static_cast<std::ptrdiff_t>(a) == seed_axis) continue;
      config_key += run.values[a] + "\x1f";
      cells.push_back(run.values[a]);
      if (paired(a)) {
        if (!is_algorithm_key(plan.axes[a])) arm_extra += ", " + plan.axes[a] + " = " + run.values[a];
      } else {
        group_key += run.values[a] + "\x1f";
        gcells.push_back(run.values[a]);
      }
    }
    if (!config_cells.count(config_key)) {
      config_order.push_back(config_key);
      config_cells[config_key] = cells;
    }
    if (!group_cells.count(group_key)) {
      group_order.push_back(group_key);
      group_cells[group_key] = gcells;
    }
    const auto worlds_file = rd / "sweep_worlds.csv";
    for (const auto& row : read_csv_rows(worlds_file, 7)) {
      Unit u{run.seed, csv_cell<int>(row, 1, worlds_file, "world"),
             csv_cell<double>(row, 4, worlds_file, "steady_path_length"),
             csv_cell<double>(row, 5, worlds_file, "steady_collisions"),
             csv_cell<double>(row, 6, worlds_file, "convergence_epoch")};
      (void)csv_algorithm(row, 0, worlds_file);
      const std::string& algorithm = row[0];
      const std::string ckey = config_key + "\x1e" + algorithm;
      if (!configs.count(ckey)) config_arms[config_key].push_back(ckey);
      configs[ckey].label = algorithm;
      configs[ckey].units.push_back(u);
      const std::string gkey = group_key + "\x1e" + algorithm + arm_extra;
      if (!group_arms.count(gkey)) group_arm_keys[group_key].push_back(gkey);
      group_arms[gkey].label = algorithm + arm_extra;
      group_arms[gkey].units.push_back(u);
    }
    for (const auto& [algorithm, fraction] : reached)
      if (auto it = configs.find(config_key + "\x1e" + algorithm); it != configs.end()) it->second.reached.push_back(fraction);
  }

  std::string md = sweep_report_heading(plan, "runs", "shared worlds and seeds");
  md += ".\n\nStatistics are over units: one world of one run, its learners pooled (the steady state and "
        "convergence epoch of the world's mean learning curve). Columns: mean, sample sd, and the 95 % interval "
        "of the mean (Student t). Convergence is over the units that converged (`conv n`); `reached` is the "
        "mean over runs of the steady reached fraction, and a converged arm converged to the `goal` when it is at "
        "least " + report_number(kGoalReachedThreshold) + ", else to `no goal`: a convergence epoch is no success "
        "on its own.\n\n"
        "## Per configuration\n\n|";
  std::vector<std::string> shown;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (static_cast<std::ptrdiff_t>(a) != seed_axis) shown.push_back(plan.axes[a]);
  for (const auto& a : shown) md += " " + a + " |";
  md += " algorithm | n | path length | sd | 95 % interval | collisions | sd | 95 % interval | convergence epoch | "
        "sd | 95 % interval | conv n | reached | converged to |\n|";
  for (std::size_t i = 0; i < shown.size() + 14; ++i) md += "---|";
  md += "\n";
  for (const auto& ck : config_order)
    for (const auto& key : config_arms[ck]) {
      const Arm& arm = configs[key];
      md += "|";
      for (const auto& c : config_cells[ck]) md += " " + c + " |";
      md += " " + arm.label + " | " + std::to_string(arm.units.size());
      for (int w = 0; w < 3; ++w) {
        const auto s = summary_of(arm.units, w);
        md += s.n == 0 ? std::string(" | never | – | –")
                       : " | " + report_number(s.mean) + " | " + report_number(s.sd) + " | " + interval(s);
        if (w == 2) md += " | " + std::to_string(s.n);
      }
      const SampleSummary r = summarize(arm.reached);
      const bool converged = summary_of(arm.units, 2).n > 0;
      md += " | " + (r.n ? report_number(r.mean) : std::string("–")) + " | " +
            (!converged || r.n == 0 ? std::string("–") : r.mean >= kGoalReachedThreshold ? "goal" : "no goal");
      md += " |\n";
    }

  md += "\n## Paired comparisons\n\n";
  bool any = false;
  std::string table = "|";
  std::vector<std::string> gshown;
  for (std::size_t a = 0; a < plan.axes.size(); ++a)
    if (static_cast<std::ptrdiff_t>(a) != seed_axis && !paired(a)) gshown.push_back(plan.axes[a]);
  for (const auto& a : gshown) table += " " + a + " |";
  table += " difference | n | Δ collisions | sd | 95 % interval | Δ convergence epoch | sd | 95 % interval | "
           "conv n | Δ path length | 95 % interval |\n|";
  for (std::size_t i = 0; i < gshown.size() + 11; ++i) table += "---|";
  table += "\n";
  for (const auto& gk : group_order) {
    const auto& keys = group_arm_keys[gk];
    if (keys.size() < 2) continue;
    const Arm& ref = group_arms[keys.front()];
    std::map<std::pair<std::uint64_t, int>, const Unit*> by_unit;
    for (const auto& u : ref.units) by_unit[{u.seed, u.world}] = &u;
    for (std::size_t k = 1; k < keys.size(); ++k) {
      const Arm& arm = group_arms[keys[k]];
      std::vector<double> dc, dp, dv;
      for (const auto& u : arm.units) {
        const auto it = by_unit.find({u.seed, u.world});
        if (it == by_unit.end()) continue;
        dc.push_back(u.collisions - it->second->collisions);
        dp.push_back(u.path - it->second->path);
        if (u.convergence >= 0 && it->second->convergence >= 0) dv.push_back(u.convergence - it->second->convergence);
      }
      if (dc.empty()) continue;
      any = true;
      const auto c = summarize(dc), p = summarize(dp), v = summarize(dv);
      table += "|";
      for (const auto& cell : group_cells[gk]) table += " " + cell + " |";
      table += " " + arm.label + " − " + ref.label + " | " + std::to_string(c.n) + " | " + report_number(c.mean) +
               " | " + report_number(c.sd) + " | " + interval(c) + " | " + (v.n ? report_number(v.mean) : "–") +
               " | " + (v.n ? report_number(v.sd) : "–") + " | " + interval(v) + " | " + std::to_string(v.n) + " | " +
               report_number(p.mean) + " | " + interval(p) + " |\n";
    }
  }
  md += any ? "Each arm against the first of its configuration, on units that share seed and world "
              "(Δ = arm − first; a negative Δ collisions means fewer collisions).\n\n" + table
            : std::string("None: no configuration has two arms that share seeds and worlds.\n");

  SweepFigureSpec spec;
  spec.axes = shown;
  spec.unit = "one world of one run";
  spec.panels = {{"Steady test path length", "path length (steps)", {{"", 0}}},
                 {"Steady collisions per test trial", "collisions (per trial)", {{"", 1}}},
                 {"Convergence epoch (units that converged)", "learning epoch", {{"", 2}}}};
  std::vector<SweepUnit> units;
  for (const auto& ck : config_order)
    for (const auto& key : config_arms[ck])
      for (const Unit& u : configs[key].units)
        units.push_back({config_cells[ck], configs[key].label,
                         {u.path, u.collisions, u.convergence < 0 ? std::nan("") : u.convergence}});
  SweepTables out{csv, md, {}};
  add_sweep_figures(plan.name, spec, units, out.figures, out.report_md);
  return out;
}

}  // namespace satsim::runner
