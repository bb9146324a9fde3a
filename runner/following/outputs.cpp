#include "runner/following/outputs.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "config/scenario.h"
#include "learner/satisficing_sets.h"
#include "render/car_scene.h"
#include "render/episode.h"
#include "runner/following/checkpoint.h"
#include "runner/following/episode_pictures.h"
#include "runner/following/figures.h"
#include "runner/following/report.h"
#include "runner/output/made_by.h"
#include "sim/car/sensors.h"
#include "sim/car/step_log.h"

namespace satsim::runner {
namespace {

using Json = nlohmann::ordered_json;

const char* foot_mode_name(car::FootMode m) {
  return m == car::FootMode::GiveWay ? "give_way" : m == car::FootMode::Resist ? "resist" : "relax";
}

Json metrics_json(const SegmentMetrics& m) {
  return Json{{"duration_s", m.duration_s},
              {"danger_fraction", m.danger_fraction},
              {"collisions", m.collisions},
              {"workload_effort_N", m.workload_effort_N},
              {"reversal_rate_per_s", m.reversal_rate_per_s},
              {"workload_high_fraction", m.workload_high_fraction},
              {"impedance_N", m.impedance_N},
              {"haptic_on_fraction", m.haptic_on_fraction},
              {"reward_fraction", m.reward_fraction},
              {"mean_headway_s", m.mean_headway_s},
              {"min_gap_m", m.min_gap_m}};
}

// Pools segments by their step counts (the pooled fraction is total danger time / total time).
struct Pooled {
  double steps = 0, danger = 0, collisions = 0, effort = 0, reversal = 0, impedance = 0, haptic_on = 0, high = 0;
  void add(const SegmentMetrics& m) {
    const double n = static_cast<double>(m.steps);
    steps += n;
    danger += static_cast<double>(m.danger_steps);
    collisions += static_cast<double>(m.collisions);
    effort += m.workload_effort_N * n;
    reversal += m.reversal_rate_per_s * n;
    impedance += m.impedance_N * n;
    haptic_on += m.haptic_on_fraction * n;
    high += m.workload_high_fraction * n;
  }
  double mean(double sum) const { return steps > 0 ? sum / steps : 0.0; }
};

std::string bin_range(const std::array<double, 8>& edges, int bin, int precision) {
  char buf[64];
  const double lo = bin == 0 ? -1e300 : edges[static_cast<std::size_t>(bin - 1)];
  const double hi = bin == 8 ? 1e300 : edges[static_cast<std::size_t>(bin)];
  if (bin == 0) std::snprintf(buf, sizeof buf, "< %.*f", precision, hi);
  else if (bin == 8) std::snprintf(buf, sizeof buf, ">= %.*f", precision, lo);
  // "-0.30 to -0.15": "-0.30--0.15" was misread, and a comma would split the CSV field.
  else std::snprintf(buf, sizeof buf, "%.*f to %.*f", precision, lo, precision, hi);
  return buf;
}

}  // namespace

std::string following_summary_json(const config::FollowingScenario& s, const FollowingResult& r) {
  const double dt = s.world.dt_s;
  Json j;
  j["mode"] = "car_following";
  j["satsim"] = made_by();
  j["name"] = s.name;
  j["seed"] = s.seed;
  j["phases"] = s.phases.run == config::PhaseSpec::Run::Train ? "train"
                : s.phases.run == config::PhaseSpec::Run::Test ? "test" : "all";
  j["policy_source"] = r.training ? "trained" : "file";
  Pooled haptic, passive;
  std::size_t better = 0;
  double reduction_sum = 0.0;
  std::size_t reduction_n = 0;
  Json subjects = Json::array();
  for (const SubjectResult& sr : r.subjects) {
    haptic.add(sr.haptic);
    passive.add(sr.passive);
    better += sr.haptic.danger_fraction < sr.passive.danger_fraction ? 1u : 0u;
    double reduction = 0.0;
    if (sr.passive.danger_fraction > 0.0) {
      reduction = 1.0 - sr.haptic.danger_fraction / sr.passive.danger_fraction;
      reduction_sum += reduction;
      ++reduction_n;
    }
    const car::SyntheticDriverParams& d = sr.profile.driver;
    subjects.push_back(Json{{"index", sr.profile.index},
                            {"haptic_first", sr.haptic_first},
                            {"time_headway_s", d.idm.time_headway_s},
                            {"reaction_delay_s", d.reaction_delay_s},
                            {"foot_mode", foot_mode_name(d.foot.mode)},
                            {"danger_reduction", sr.passive.danger_fraction > 0.0 ? Json(reduction) : Json()},
                            {"haptic", metrics_json(sr.haptic)},
                            {"passive", metrics_json(sr.passive)}});
  }
  const bool tested = !r.subjects.empty();
  const double df_h = haptic.mean(haptic.danger), df_p = passive.mean(passive.danger);
  j["subjects"] = r.subjects.size();
  j["danger_headway_s"] = s.phases.danger_headway_s;
  j["danger_fraction_haptic"] = df_h;
  j["danger_fraction_passive"] = df_p;
  j["danger_reduction"] = tested && df_p > 0.0 ? Json(1.0 - df_h / df_p) : Json();
  j["danger_reduction_mean"] = reduction_n > 0 ? Json(reduction_sum / static_cast<double>(reduction_n)) : Json();
  j["wilcoxon_n"] = r.wilcoxon.n;
  j["wilcoxon_w_plus"] = r.wilcoxon.w_plus;
  j["wilcoxon_w_minus"] = r.wilcoxon.w_minus;
  j["wilcoxon_p"] = r.wilcoxon.p_two_sided;
  j["wilcoxon_exact"] = r.wilcoxon.exact;
  j["subjects_better"] = better;
  j["collisions_haptic"] = static_cast<std::uint64_t>(haptic.collisions);
  j["collisions_passive"] = static_cast<std::uint64_t>(passive.collisions);
  j["workload_haptic"] = haptic.mean(haptic.effort);
  j["workload_passive"] = passive.mean(passive.effort);
  j["reversal_rate_haptic"] = haptic.mean(haptic.reversal);
  j["reversal_rate_passive"] = passive.mean(passive.reversal);
  j["workload_high_fraction_haptic"] = haptic.mean(haptic.high);
  j["workload_high_fraction_passive"] = passive.mean(passive.high);
  // Workload non-inferiority (phases.test margins): the point estimates of this run; a
  // study across seeds judges the interval of the increase (tools/section5_study.py).
  const double effort_margin_N =
      std::max(s.phases.effort_margin_share * passive.mean(passive.effort), s.phases.effort_margin_N);
  const double reversal_margin_per_s =
      std::max(s.phases.reversal_margin_share * passive.mean(passive.reversal), s.phases.reversal_margin_per_s);
  const double effort_increase_N = haptic.mean(haptic.effort) - passive.mean(passive.effort);
  const double reversal_increase_per_s = haptic.mean(haptic.reversal) - passive.mean(passive.reversal);
  j["effort_margin_N"] = effort_margin_N;
  j["effort_increase_N"] = effort_increase_N;
  j["reversal_margin_per_s"] = reversal_margin_per_s;
  j["reversal_increase_per_s"] = reversal_increase_per_s;
  j["workload_within_margin"] =
      tested ? Json(effort_increase_N <= effort_margin_N && reversal_increase_per_s <= reversal_margin_per_s) : Json();
  j["subjects_in_danger_passive"] = [&] {
    std::size_t n = 0;
    for (const SubjectResult& sr : r.subjects) n += sr.passive.danger_fraction > 0.0 ? 1u : 0u;
    return n;
  }();
  j["impedance_haptic"] = haptic.mean(haptic.impedance);
  j["impedance_passive"] = passive.mean(passive.impedance);
  j["haptic_on_fraction"] = haptic.mean(haptic.haptic_on);
  const std::uint32_t force_states = r.policy.states_not_choosing(kNoForce);
  j["policy_force_states"] = force_states;
  if (r.training) {
    const TrainingResult& t = *r.training;
    j["train_sim_seconds"] = t.metrics.duration_s;
    j["train_decisions"] = t.decisions;
    j["train_rewarded_decisions"] = t.rewarded_decisions;
    j["train_penalised_decisions"] = t.penalised_decisions;
    j["train_states_visited"] = t.states_visited;
    j["train_states_one_action_tried"] = t.states_one_action_tried;
    j["learner_seed"] = t.learner_seed;
    j["train_collisions"] = t.metrics.collisions;
    j["train_reward_fraction"] = t.metrics.reward_fraction;
    j["train_danger_fraction"] = t.metrics.danger_fraction;
    j["train_haptic_on_fraction"] = t.metrics.haptic_on_fraction;
  } else {
    j["train_sim_seconds"] = 0.0;
  }
  const double test_sim_s = (haptic.steps + passive.steps) * dt;
  const double sim_s = (r.training ? r.training->metrics.duration_s : 0.0) + test_sim_s;
  j["test_sim_seconds"] = test_sim_s;
  j["sim_seconds"] = sim_s;
  j["per_subject"] = subjects;
  j["train_wall_seconds"] = r.train_wall_seconds;
  j["test_wall_seconds"] = r.test_wall_seconds;
  j["wall_seconds"] = r.wall_seconds;
  j["real_time_factor"] = r.wall_seconds > 0.0 ? sim_s / r.wall_seconds : 0.0;
  return j.dump(2) + "\n";
}

std::string policy_csv(const config::FollowingScenario& s, const FollowingResult& r) {
  std::string out =
      "state,headway_bin,headway_s,inverse_ttc_bin,inverse_ttc_per_s,action,force_N,mu_A_0,mu_A_1,mu_A_2,"
      "mu_R_0,mu_R_1,mu_R_2,train_visits\n";
  const std::size_t n = r.tables.num_actions();
  char row[512];
  for (learner::StateId st = 0; st < r.tables.num_states(); ++st) {
    const int hb = static_cast<int>(st) / car::kBinsPerAxis, ib = static_cast<int>(st) % car::kBinsPerAxis;
    const learner::ActionValues muA = learner::normalise(r.tables.g_row(st));
    const learner::ActionValues muR = learner::normalise(r.tables.l_row(st));
    const auto a = static_cast<int>(r.policy(st));
    const std::uint64_t visits = r.training ? r.training->visits[st] : 0;
    const int len = std::snprintf(
        row, sizeof row, "%u,%d,%s,%d,%s,%d,%.9g,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%llu\n", st, hb,
        bin_range(s.learner.sensors.headway_edges_s, hb, 2).c_str(), ib,
        bin_range(s.learner.sensors.inverse_ttc_edges_per_s, ib, 2).c_str(), a,
        s.pedal.haptic_forces_N[static_cast<std::size_t>(a)], muA[0], n > 1 ? muA[1] : 0.0, n > 2 ? muA[2] : 0.0,
        muR[0], n > 1 ? muR[1] : 0.0, n > 2 ? muR[2] : 0.0, static_cast<unsigned long long>(visits));
    out.append(row, static_cast<std::size_t>(len));
  }
  return out;
}

std::string policy_txt(const config::FollowingScenario& s, const FollowingResult& r) {
  std::ostringstream ss;
  ss << "Test policy (Section 5.2): '.' no force, 's' small, 'L' large; '*' marks states never visited in "
        "training.\nRows: time headway bins; columns: inverse time-to-contact bins (closing to the right).\n\n";
  ss << "headway \\ iTTC ";
  for (int ib = 0; ib < car::kBinsPerAxis; ++ib) ss << " " << ib;
  ss << "\n";
  for (int hb = 0; hb < car::kBinsPerAxis; ++hb) {
    char label[32];
    std::snprintf(label, sizeof label, "%-12s %d ", bin_range(s.learner.sensors.headway_edges_s, hb, 1).c_str(), hb);
    ss << label;
    for (int ib = 0; ib < car::kBinsPerAxis; ++ib) {
      const auto st = static_cast<std::size_t>(hb * car::kBinsPerAxis + ib);
      const learner::ActionId a = r.policy(static_cast<learner::StateId>(st));
      const char c = a == 0 ? '.' : a == 1 ? 's' : 'L';
      const bool unvisited = r.training && r.training->visits[st] == 0;
      ss << " " << (unvisited && c == '.' ? '*' : c);
    }
    ss << "\n";
  }
  ss << "\niTTC bins (1/s): ";
  for (int ib = 0; ib < car::kBinsPerAxis; ++ib)
    ss << ib << " " << bin_range(s.learner.sensors.inverse_ttc_edges_per_s, ib, 2) << (ib < 8 ? ";  " : "\n");
  return ss.str();
}

namespace {

// pictures/subject_NN_<condition>/: snapshots and one filmstrip for the whole segment,
// drawn from the segment's log as written (so `satsim render` on the log draws the same).
void add_segment_pictures(OutputSet& out, const config::FollowingScenario& s, const FollowingResult& r) {
  render::EpisodeRenderOptions options;
  options.scene.width_px = s.render.width;
  options.scene.height_px = s.render.height;
  options.scene.camera = render::camera_kind(s.render.camera).value();  // the loader checked the name
  options.scene.danger_headway_s = s.phases.danger_headway_s;
  options.snapshot_every_s = s.render.every_s;
  options.min_event_gap_s = std::max(1.0, s.render.every_s / 2);  // a busy policy would otherwise snap every second
  options.segment_s = s.simulation.test_duration_s + 1.0;  // one filmstrip a segment
  int drawn = 0;
  for (const SubjectResult& sr : r.subjects) {
    if (drawn++ >= s.render.subjects) break;
    const std::pair<const char*, const std::string*> segments[2] = {{"haptic", &sr.haptic_log},
                                                                    {"passive", &sr.passive_log}};
    for (const auto& [condition, log] : segments) {
      if (log->empty()) continue;  // output.segment_logs = false keeps no log to draw
      char prefix[64];
      std::snprintf(prefix, sizeof prefix, "pictures/subject_%02d_%s/", sr.profile.index, condition);
      add_episode_pictures(out, prefix, car::parse_step_csv(*log, prefix), options);
    }
  }
}

}  // namespace

OutputSet following_outputs(const config::FollowingScenario& s, const FollowingResult& r) {
  OutputSet out;
  out.add("summary.json", following_summary_json(s, r));
  out.add("policy.csv", policy_csv(s, r));
  out.add("policy.txt", policy_txt(s, r));
  out.add("tables/pedal.tables", learner::format_tables(r.table_header, r.tables));
  out.add("population.csv", car::population_csv(r.population));
  if (r.training) out.add("logs/train.csv", r.training->log_csv);
  for (const SubjectResult& sr : r.subjects) {
    if (!s.output.segment_logs) break;
    out.add(subject_log_name(sr.profile.index, true), sr.haptic_log);
    out.add(subject_log_name(sr.profile.index, false), sr.passive_log);
  }
  std::vector<std::string> pictures;
  if (s.output.figures) {
    for (auto& [name, png] : following_figures(s, r)) {
      pictures.push_back(name);
      out.add(name, std::move(png));
    }
  }
  if (s.render.enabled) add_segment_pictures(out, s, r);
  for (const auto& [name, bytes] : out.files())
    if (name.rfind("pictures/subject_", 0) == 0) pictures.push_back(name);
  out.add("report.md", following_report_md(s, r, pictures));
  out.add("scenario.toml", config::effective_scenario_toml(config::ScenarioSpec{s}));
  return out;
}

}  // namespace satsim::runner
