#include "runner/following/figures.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <cstdio>
#include <stdexcept>

#include "learner/satisficing_sets.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "core/number_text.h"
#include "runner/stats/statistics.h"
#include "sim/car/sensors.h"
#include "sim/car/step_log.h"

namespace satsim::runner {
namespace {

constexpr const char* kFiguresOff = "; set [output] figures = false (--set output.figures=false) to run without figures";

std::string action_name(const config::FollowingScenario& s, std::size_t a) {
  static const char* const kNames[] = {"none", "small", "large", "extra"};
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s (%s N)", a < 4 ? kNames[a] : "?",
                report_number(s.pedal.haptic_forces_N[a], 3).c_str());
  return buf;
}

std::string log_rate_text(double hz) { return hz > 0 ? report_number(hz) + " Hz log" : "every physics step"; }

}  // namespace

render::LineChart training_curve_chart(const config::FollowingScenario& s, const std::vector<car::StepRecord>& log,
                                       std::uint64_t collision_steps) {
  render::LineChart c;
  c.title = "Training on driver 0, in " + report_number(kTrainingWindow_s) + " s windows; " +
            std::to_string(collision_steps) + " collision step" + (collision_steps == 1 ? "" : "s") + " in all";
  c.x_label = "simulated time (min)";
  c.y_label = "share of the window's time";
  c.note = "Shares of the logged steps (" + log_rate_text(s.output.log_rate_hz) +
           ") in each window. Dashed: collisions the log caught (a collision lasts a step; the log may miss it). One run: no interval.";
  c.y_min = 0.0;
  c.y_max = 1.05;
  render::ChartSeries reward{"comfort reward earned", render::series_color(2), {}, {}, {}, {}, true};
  render::ChartSeries danger{"headway < " + report_number(s.phases.danger_headway_s) + " s (penalty)",
                             render::series_color(1), {}, {}, {}, {}, true};
  render::ChartSeries force{"haptic force on", render::series_color(0), {}, {}, {}, {}, true};
  std::size_t i = 0;
  while (i < log.size()) {
    const double window = std::floor(log[i].time_s / kTrainingWindow_s);
    double n = 0, rewarded = 0, in_danger = 0, forced = 0;
    for (; i < log.size() && std::floor(log[i].time_s / kTrainingWindow_s) == window; ++i) {
      n += 1;
      rewarded += log[i].reward > 0.0 ? 1 : 0;
      in_danger += log[i].headway_s < s.phases.danger_headway_s ? 1 : 0;
      forced += log[i].action != 0 ? 1 : 0;
      if (log[i].collision != 0 && (i == 0 || log[i - 1].collision == 0))
        c.marks.push_back({log[i].time_s / 60.0, render::series_color(3), ""});
    }
    const double mid_min = (window + 0.5) * kTrainingWindow_s / 60.0;
    for (auto [series, count] : {std::pair{&reward, rewarded}, std::pair{&danger, in_danger}, std::pair{&force, forced}}) {
      series->x.push_back(mid_min);
      series->y.push_back(count / n);
    }
  }
  c.series = {reward, danger, force};
  return c;
}

render::PolicyMap policy_map(const config::FollowingScenario& s, const FollowingResult& r) {
  render::PolicyMap m;
  const std::uint32_t force_states = r.policy.states_not_choosing(kNoForce);
  m.title = "Learned test policy (" + std::string(r.training ? "trained" : "from a policy file") + "): force in " +
            std::to_string(force_states) + " of 81 states";
  m.row_axis = "time headway (s)";
  m.col_axis = "inverse time-to-contact (1/s), closing to the right";
  m.row_edges.assign(s.learner.sensors.headway_edges_s.begin(), s.learner.sensors.headway_edges_s.end());
  m.col_edges.assign(s.learner.sensors.inverse_ttc_edges_per_s.begin(), s.learner.sensors.inverse_ttc_edges_per_s.end());
  const std::size_t actions = r.tables.num_actions();
  for (std::size_t a = 0; a < actions; ++a) m.action_names.push_back(action_name(s, a));
  m.action.assign(r.policy.actions().begin(), r.policy.actions().end());
  if (r.training)
    for (std::uint64_t v : r.training->visits) m.visited.push_back(v > 0);
  m.mu_a.assign(actions, std::vector<double>(r.tables.num_states()));
  m.mu_r = m.mu_a;
  for (learner::StateId st = 0; st < r.tables.num_states(); ++st) {
    const learner::ActionValues a = learner::normalise(r.tables.g_row(st)), rj = learner::normalise(r.tables.l_row(st));
    for (std::size_t k = 0; k < actions; ++k) {
      m.mu_a[k][st] = a[k];
      m.mu_r[k][st] = rj[k];
    }
  }
  return m;
}

render::LineChart danger_time_chart(const config::FollowingScenario& s, const FollowingResult& r) {
  render::LineChart c;
  c.title = "Time in imminent danger (headway < " + report_number(s.phases.danger_headway_s) + " s) per test subject";
  c.x_label = "subject (population member)";
  c.y_label = "danger time per segment (s)";
  c.note = "Each segment " + report_number(s.simulation.test_duration_s) +
           " s. Subjects: one segment each, no interval; mean: bars are the 95 % interval (Student t across " +
           std::to_string(r.subjects.size()) + " subjects).";
  render::ChartSeries haptic{"haptic pedal", render::series_color(0), {}, {}, {}, {}, false};
  render::ChartSeries passive{"passive pedal", render::series_color(1), {}, {}, {}, {}, false};
  std::vector<double> h, p;
  for (std::size_t i = 0; i < r.subjects.size(); ++i) {
    const SubjectResult& sr = r.subjects[i];
    c.categories.push_back(std::to_string(sr.profile.index));
    h.push_back(sr.haptic.danger_fraction * sr.haptic.duration_s);
    p.push_back(sr.passive.danger_fraction * sr.passive.duration_s);
  }
  const SampleSummary hs = summarize(h), ps = summarize(p);
  c.categories.push_back("mean");
  // Points without an interval still need lo/hi of the same length: a zero-length bar.
  for (auto [series, values, sum] : {std::tuple{&haptic, &h, hs}, std::tuple{&passive, &p, ps}}) {
    for (std::size_t i = 0; i < values->size(); ++i) {
      series->x.push_back(static_cast<double>(i));
      series->y.push_back((*values)[i]);
      series->lo.push_back((*values)[i]);
      series->hi.push_back((*values)[i]);
    }
    series->x.push_back(static_cast<double>(values->size()));
    series->y.push_back(sum.mean);
    series->lo.push_back(sum.mean - sum.ci95);
    series->hi.push_back(sum.mean + sum.ci95);
  }
  c.series = {haptic, passive};
  return c;
}

std::map<std::string, std::string> following_figures(const config::FollowingScenario& s, const FollowingResult& r) {
  std::map<std::string, std::string> files;
  try {
    render::Renderer renderer(16, 16);
    if (r.training) {
      const std::vector<car::StepRecord> log = car::parse_step_csv(r.training->log_csv, "logs/train.csv");
      files[kTrainingCurveFigure] =
          render::encode_png(render::render_chart_grid(renderer, {training_curve_chart(s, log, r.training->metrics.collisions)}, 1, 1100, 400));
    }
    if (r.tables.num_states() == car::kStateCount && r.policy.num_states() == car::kStateCount)
      files[kPolicyMapFigure] = render::encode_png(render::render_policy_map(renderer, policy_map(s, r)));
    if (!r.subjects.empty()) {
      const int width = std::max(700, 160 + 70 * static_cast<int>(r.subjects.size() + 1));
      files[kDangerTimeFigure] =
          render::encode_png(render::render_chart_grid(renderer, {danger_time_chart(s, r)}, 1, width, 380));
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("car-following figures: ") + e.what() + kFiguresOff);
  }
  return files;
}

}  // namespace satsim::runner
