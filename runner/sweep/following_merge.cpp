#include "runner/sweep/following_merge.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>

#include "core/csv.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "runner/stats/statistics.h"
#include "runner/stats/wilcoxon.h"
#include "runner/sweep/figures.h"
#include "runner/sweep/following_runs.h"
#include "runner/sweep/results.h"

namespace satsim::runner {
namespace {

constexpr std::size_t kMetricCount = std::size(kFollowingSweepMetrics);

struct RunMetrics {
  std::string row;                           // the data line as the run wrote it, with its newline
  std::vector<std::optional<double>> value;  // per metric; empty: undefined in this run
};

// The one data row of a run's sweep_following.csv.
RunMetrics read_metrics(const std::filesystem::path& run_dir) {
  const auto path = run_dir / kFollowingSweepMetricsFile;
  const auto rows = read_csv_rows(path, kMetricCount);
  if (rows.size() != 1) throw InputError({path.string(), 0, 0}, "", "expected one row of metrics");
  RunMetrics out;
  for (const auto& f : rows.front()) {
    if (!out.value.empty()) out.row += ',';
    out.row += csv_field(f);
    if (f.empty()) {
      out.value.emplace_back();
      continue;
    }
    double v = 0;
    const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
    if (r.ec != std::errc() || r.ptr != f.data() + f.size() || !std::isfinite(v))
      throw InputError({path.string(), rows.front().line, 0}, "column " + std::to_string(out.value.size() + 1),
                       "not a finite number: '" + one_line(f).substr(0, 40) + "'");
    out.value.emplace_back(v);
  }
  out.row += "\n";
  return out;
}

std::string interval(const SampleSummary& s) {
  if (s.n < 2) return "–";
  return report_number(s.mean - s.ci95) + " … " + report_number(s.mean + s.ci95);
}

// The runs of a sweep grouped for the report. A configuration is the axis values but
// seed; a group is the unpaired axes' values, an arm within it the paired axes' values.
struct Grouping {
  std::vector<std::size_t> shown, shown_paired, shown_group;  // axis indices (the seed axis aside)
  std::vector<std::vector<std::size_t>> configs;              // runs per configuration, both in plan order
  std::vector<std::vector<std::vector<std::size_t>>> groups;  // per group, per arm, its runs
};

Grouping group_runs(const SweepPlan& plan) {
  Grouping g;
  for (std::size_t a = 0; a < plan.axes.size(); ++a) {
    if (plan.axes[a] == "seed") continue;
    g.shown.push_back(a);
    const bool paired = std::find(plan.paired.begin(), plan.paired.end(), plan.axes[a]) != plan.paired.end();
    (paired ? g.shown_paired : g.shown_group).push_back(a);
  }
  auto key = [&](const SweepRun& r, const std::vector<std::size_t>& axes) {
    std::string k;
    for (std::size_t a : axes) k += r.values[a] + "\x1f";
    return k;
  };
  std::map<std::string, std::size_t> config_at, group_at;
  std::vector<std::map<std::string, std::size_t>> arm_at;
  for (const auto& run : plan.runs) {
    const auto [c, new_config] = config_at.try_emplace(key(run, g.shown), g.configs.size());
    if (new_config) g.configs.emplace_back();
    g.configs[c->second].push_back(run.index);
    const auto [gi, new_group] = group_at.try_emplace(key(run, g.shown_group), g.groups.size());
    if (new_group) {
      g.groups.emplace_back();
      arm_at.emplace_back();
    }
    auto& arms = g.groups[gi->second];
    const auto [ai, new_arm] = arm_at[gi->second].try_emplace(key(run, g.shown_paired), arms.size());
    if (new_arm) arms.emplace_back();
    arms[ai->second].push_back(run.index);
  }
  return g;
}

using Metrics = std::vector<std::vector<std::optional<double>>>;  // per run, per metric

std::string configuration_table(const SweepPlan& plan, const Grouping& g, const Metrics& metrics) {
  std::string md = "|";
  for (std::size_t a : g.shown) md += " " + plan.axes[a] + " |";
  md += " metric | n | mean | sd | 95 % interval |\n|";
  for (std::size_t i = 0; i < g.shown.size() + 5; ++i) md += "---|";
  md += "\n";
  for (std::size_t m = 0; m < kMetricCount; ++m)
    for (const auto& runs : g.configs) {
      std::vector<double> xs;
      for (std::size_t i : runs)
        if (metrics[i][m]) xs.push_back(*metrics[i][m]);
      const auto s = summarize(xs);
      md += "|";
      for (std::size_t a : g.shown) md += " " + plan.runs[runs.front()].values[a] + " |";
      md += std::string(" ") + kFollowingSweepMetrics[m] + " | " + std::to_string(s.n) + " | " +
            (s.n ? report_number(s.mean) : "–") + " | " + (s.n > 1 ? report_number(s.sd) : "–") + " | " +
            interval(s) + " |\n";
    }
  return md;
}

// Rows of one arm against its group's first arm, on the seeds both ran; empty if none.
std::string comparison_rows(const SweepPlan& plan, const Grouping& g, const Metrics& metrics,
                            const std::vector<std::size_t>& ref, const std::vector<std::size_t>& arm) {
  std::map<std::uint64_t, std::size_t> ref_by_seed;
  for (std::size_t i : ref) ref_by_seed.emplace(plan.runs[i].seed, i);
  const SweepRun& ref_run = plan.runs[ref.front()];
  const SweepRun& arm_run = plan.runs[arm.front()];
  std::string label;  // only the paired axes that differ
  for (std::size_t a : g.shown_paired)
    if (arm_run.values[a] != ref_run.values[a])
      label += (label.empty() ? "" : "; ") + plan.axes[a] + " " + ref_run.values[a] + " → " + arm_run.values[a];
  std::string rows;
  for (std::size_t m = 0; m < kMetricCount; ++m) {
    std::vector<double> xs, ys, ds;
    for (std::size_t i : arm) {
      const auto it = ref_by_seed.find(plan.runs[i].seed);
      if (it == ref_by_seed.end() || !metrics[i][m] || !metrics[it->second][m]) continue;
      xs.push_back(*metrics[i][m]);
      ys.push_back(*metrics[it->second][m]);
      ds.push_back(xs.back() - ys.back());
    }
    if (ds.empty()) continue;
    const auto d = summarize(ds);
    const auto w = wilcoxon_signed_rank(xs, ys);
    rows += "|";
    for (std::size_t a : g.shown_group) rows += " " + arm_run.values[a] + " |";
    rows += " " + label + " | " + kFollowingSweepMetrics[m] + " | " + std::to_string(d.n) + " | " +
            report_number(d.mean) + " | " + (d.n > 1 ? report_number(d.sd) : "–") + " | " + interval(d) + " | " +
            report_number(w.p_two_sided) + " |\n";
  }
  return rows;
}

std::string paired_section(const SweepPlan& plan, const Grouping& g, const Metrics& metrics) {
  std::string rows;
  for (const auto& arms : g.groups)
    for (std::size_t k = 1; k < arms.size(); ++k) rows += comparison_rows(plan, g, metrics, arms.front(), arms[k]);
  if (rows.empty())
    return g.configs.size() < 2
               ? "None: the sweep has one configuration.\n"
               : "None: no two configurations share seeds (`paired` lists the axes whose values share them).\n";
  std::string md = "Each configuration against the first of its group, on the runs that share a seed (Δ = "
                   "configuration − first). Wilcoxon: the two-sided signed-rank p across those seeds (exact up to " +
                   std::to_string(kWilcoxonExactMax) + " pairs; 1 when every Δ is 0).\n\n|";
  for (std::size_t a : g.shown_group) md += " " + plan.axes[a] + " |";
  md += " difference | metric | n | mean Δ | sd | 95 % interval | Wilcoxon p |\n|";
  for (std::size_t i = 0; i < g.shown_group.size() + 7; ++i) md += "---|";
  return md + "\n" + rows;
}

}  // namespace

SweepTables merge_following_sweep(const SweepPlan& plan, const std::vector<std::filesystem::path>& run_dirs) {
  // A seed axis is the seed column itself: not repeated (a CSV with two "seed" columns).
  std::string csv = "index,id,replicate,seed";
  for (const auto& a : plan.axes)
    if (a != "seed") (csv += ',') += csv_field(a);
  csv += "," + following_sweep_metrics_header() + "\n";
  Metrics metrics;
  for (const auto& run : plan.runs) {
    RunMetrics m = read_metrics(run_dirs[run.index]);
    csv += std::to_string(run.index) + "," + run.id + "," + std::to_string(run.replicate) + "," +
           std::to_string(run.seed);
    for (std::size_t a = 0; a < run.values.size(); ++a)
      if (plan.axes[a] != "seed") (csv += ',') += csv_field(run.values[a]);
    csv += "," + m.row;
    metrics.push_back(std::move(m.value));
  }

  const Grouping g = group_runs(plan);
  std::string md = sweep_report_heading(plan, "car-following runs", "shared seeds");
  md += ".\n\nA configuration is the runs that differ only by seed. Columns: the number of runs *n*, mean, sample "
        "sd and the 95 % interval of the mean (Student t) of each metric across seeds (summary.json's definitions; "
        "a metric a run leaves undefined, such as danger_reduction without passive danger, is not counted in *n*).\n\n"
        "## Per configuration\n\n" +
        configuration_table(plan, g, metrics) + "\n## Paired comparisons\n\n" + paired_section(plan, g, metrics);

  auto index_of = [](const char* name) {
    const auto* it = std::find_if(std::begin(kFollowingSweepMetrics), std::end(kFollowingSweepMetrics),
                                  [&](const char* m) { return std::string(m) == name; });
    return static_cast<std::size_t>(it - std::begin(kFollowingSweepMetrics));
  };
  SweepFigureSpec spec;
  spec.unit = "one run";
  for (std::size_t a : g.shown) spec.axes.push_back(plan.axes[a]);
  spec.panels = {
      {"Share of time in imminent danger", "danger fraction",
       {{"haptic", index_of("danger_fraction_haptic")}, {"passive", index_of("danger_fraction_passive")}}},
      {"Collision steps in the test segments", "collision steps",
       {{"haptic", index_of("collisions_haptic")}, {"passive", index_of("collisions_passive")}}},
      {"Workload (windowed foot effort)", "effort (N)",
       {{"haptic", index_of("workload_haptic")}, {"passive", index_of("workload_passive")}}},
      {"States in which the policy pushes", "states (of 81)", {{"", index_of("policy_force_states")}}}};
  std::vector<SweepUnit> units;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {  // metrics[i] is plan.runs[i]'s
    SweepUnit u;
    for (std::size_t a : g.shown) u.axis_values.push_back(plan.runs[i].values[a]);
    for (const auto& v : metrics[i]) u.metrics.push_back(v ? *v : std::nan(""));
    units.push_back(std::move(u));
  }
  SweepTables out{csv, md, {}};
  add_sweep_figures(plan.name, spec, units, out.figures, out.report_md);
  return out;
}

}  // namespace satsim::runner
