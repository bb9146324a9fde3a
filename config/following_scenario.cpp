#include "config/following_scenario.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "config/following_fields.h"
#include "config/resource_estimate.h"
#include "core/atomic_file.h"
#include "core/file_lookup.h"
#include "core/number_text.h"

namespace satsim::config {
namespace {

// Runs a model struct's own check (std::invalid_argument naming the field) and reports
// it at the table that set the values.
template <class F>
void model_check(const Section& sec, F&& check) {
  try {
    check();
  } catch (const std::invalid_argument& e) {
    sec.fail_here(e.what());
  }
}

car::UniformRange range_pair(Section& sec, std::string_view key, car::UniformRange fallback, Range range) {
  const std::vector<double> v = sec.number_list(key, {fallback.lo, fallback.hi}, range);
  if (v.size() != 2) sec.fail(key, "must be [lo, hi], got " + std::to_string(v.size()) + " numbers");
  if (v[0] > v[1]) sec.fail(key, "lo must not exceed hi");
  return {v[0], v[1]};
}

template <std::size_t N>
std::array<double, N> fixed_list(Section& sec, std::string_view key, const std::array<double, N>& fallback,
                                 Range range, bool strictly_increasing) {
  const std::vector<double> v = sec.number_list(key, {fallback.begin(), fallback.end()}, range);
  if (v.size() != N) sec.fail(key, "must have " + std::to_string(N) + " numbers, got " + std::to_string(v.size()));
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = v[i];
  for (std::size_t i = 1; strictly_increasing && i < N; ++i)
    if (!(out[i] > out[i - 1])) sec.fail(key, "must be strictly increasing");
  return out;
}

std::filesystem::path resolve(const std::filesystem::path& base_dir, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_relative()) path = base_dir / path;
  return std::filesystem::absolute(path).lexically_normal();
}

// A file read at load time, named in errors as the user gave it (relative to the
// scenario's folder), like a gridworld map; resolve() is for paths the effective
// scenario writes back.
std::filesystem::path as_given(const std::filesystem::path& base_dir, const std::string& p) {
  return (base_dir / p).lexically_normal();
}

void read_simulation(Section& root, FollowingScenario& s) {
  auto sec = root.section("simulation");
  if (!sec) return;
  if (sec->has("dt_s") && sec->has("physics_hz")) sec->fail("physics_hz", "give dt_s or physics_hz, not both");
  if (sec->has("physics_hz"))
    s.world.dt_s = 1.0 / static_cast<double>(sec->integer("physics_hz", 120, 20, 10000));
  else
    s.world.dt_s = sec->number("dt_s", s.world.dt_s, open_closed(0.0, 0.05));
  read_fields(*sec, s.simulation, kSimulationFields);
  sec->finish();
}

void read_road(Section& root, FollowingScenario& s) {
  auto sec = root.section("road");
  if (!sec) return;
  car::WorldParams& w = s.world;
  read_fields(*sec, w, kRoadFields);
  const std::string c = sec->choice("on_collision", car::to_string(w.on_collision), {"end_episode", "reset_gap"});
  w.on_collision = *car::parse_collision_response(c);
  model_check(*sec, [&] { car::validate(w, "road."); });
  sec->finish();
}

void read_vehicle(Section& vehicles, const char* name, car::VehicleParams& v) {
  auto sec = vehicles.section(name);
  if (!sec) return;
  read_fields(*sec, v, kVehicleFields);
  model_check(*sec, [&] { car::validate(v, sec->path() + "."); });
  sec->finish();
}

void read_vehicles(Section& root, FollowingScenario& s) {
  auto sec = root.section("vehicles");
  if (!sec) return;
  read_vehicle(*sec, "lead", s.vehicles.lead);
  read_vehicle(*sec, "ego", s.vehicles.ego);
  sec->finish();
}

// ": <why>" of a file that could not be read (No such file or directory, a FIFO, too large).
std::string read_reason(const InputError& e) {
  const auto* read = dynamic_cast<const ReadError*>(&e);
  return read != nullptr && !read->reason().empty() ? ": " + read->reason() : std::string();
}

std::vector<car::SpeedKnot> knots_from(Section& sec, const std::filesystem::path& base_dir) {
  if (sec.has("trace_file") && sec.has("times_s")) sec.fail("times_s", "give trace_file or times_s, not both");
  if (sec.has("trace_file")) {
    const std::filesystem::path p = as_given(base_dir, sec.text("trace_file", ""));
    try {
      return car::LeadProfile::recorded_trace(p).knots();
    } catch (const InputError& e) {
      if (e.where().line > 0) throw;
      sec.fail("trace_file", "cannot read lead trace " + p.string() + read_reason(e));
    }
  }
  const std::vector<double> t = sec.number_list("times_s", {}, at_least(0.0));
  const std::vector<double> v = sec.number_list("speeds_mps", {}, closed(0.0, 60.0));
  if (t.empty()) sec.fail("times_s", "profile \"schedule\" needs times_s and speeds_mps (or trace_file)");
  if (t.size() != v.size()) sec.fail("speeds_mps", "must have as many values as times_s");
  std::vector<car::SpeedKnot> knots;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && !(t[i] > t[i - 1])) sec.fail("times_s", "must be strictly increasing");
    knots.push_back({t[i], v[i]});
  }
  return knots;
}

void read_lead(Section& root, FollowingScenario& s, const std::filesystem::path& base_dir) {
  auto sec = root.section("lead");
  if (!sec) return;
  LeadSpec& l = s.lead;
  const std::string kind = sec->choice("profile", "random_braking",
                                       {"constant", "random_braking", "sinusoid", "stop_and_go", "schedule"});
  l.kind = kind == "constant"     ? LeadSpec::Kind::Constant
           : kind == "sinusoid"   ? LeadSpec::Kind::Sinusoid
           : kind == "stop_and_go" ? LeadSpec::Kind::StopAndGo
           : kind == "schedule"   ? LeadSpec::Kind::Schedule
                                  : LeadSpec::Kind::RandomBraking;
  read_fields(*sec, static_cast<car::LeadProfileSpec&>(l), kLeadFields);
  if (l.kind == LeadSpec::Kind::Schedule) l.schedule = knots_from(*sec, base_dir);
  if (auto r = sec->section("random_braking")) {
    car::RandomBrakingParams& p = l.random_braking;
    read_fields(*r, p, kRandomBrakingFields);
    if (p.interval_min_s > p.interval_max_s) r->fail("interval_max_s", "must be >= interval_min_s");
    if (p.decel_min_mps2 > p.decel_max_mps2) r->fail("decel_max_mps2", "must be >= decel_min_mps2");
    if (p.duration_min_s > p.duration_max_s) r->fail("duration_max_s", "must be >= duration_min_s");
    model_check(*r, [&] { car::validate(p); });
    r->finish();
  }
  if (auto r = sec->section("sinusoid")) {
    car::SinusoidParams& p = l.sinusoid;
    read_fields(*r, p, kSinusoidFields);
    if (p.amplitude_mps > p.mean_speed_mps) r->fail("amplitude_mps", "must not exceed mean_speed_mps");
    model_check(*r, [&] { car::validate(p); });
    r->finish();
  }
  if (auto r = sec->section("stop_and_go")) {
    car::StopAndGoParams& p = l.stop_and_go;
    read_fields(*r, p, kStopAndGoFields);
    if (p.low_speed_mps > p.high_speed_mps) r->fail("low_speed_mps", "must not exceed high_speed_mps");
    model_check(*r, [&] { car::validate(p); });
    r->finish();
  }
  if (auto r = sec->section("controller")) {
    car::LeadControllerParams& p = l.controller;
    read_fields(*r, p, kLeadControllerFields);
    model_check(*r, [&] { car::validate(p); });
    r->finish();
  }
  sec->finish();
}

void read_population(Section& sec, car::PopulationParams& p) {
  for (const DrawField& f : kPopulationDrawFields) p.*f.member = range_pair(sec, f.key, p.*f.member, f.range);
  read_fields(sec, p, kPopulationShareFields);
  if (p.give_way_share + p.resist_share > 1.0) sec.fail("resist_share", "give_way_share + resist_share must be <= 1");
  sec.finish();
}

void read_lognormal(Section& sec, const std::string& prefix, car::LognormalSeconds& d, bool with_median) {
  for (std::size_t i = with_median ? 0 : 1; i < kLognormalFields.size(); ++i) {
    const auto& f = kLognormalFields[i];
    double& v = d.*std::get<double car::LognormalSeconds::*>(f.member);
    v = sec.number(prefix + std::string(f.key), v, f.range);
  }
  if (d.min_s > d.max_s) sec.fail(prefix + "_max_s", "must be >= " + prefix + "_min_s");
}

void write_lognormal(toml::table& t, const std::string& prefix, const car::LognormalSeconds& d, bool with_median) {
  for (std::size_t i = with_median ? 0 : 1; i < kLognormalFields.size(); ++i) {
    const auto& f = kLognormalFields[i];
    t.insert(prefix + std::string(f.key), d.*std::get<double car::LognormalSeconds::*>(f.member));
  }
}

// The scripted trainer's numeric settings, each range checked at its key; the driver's own
// check (sim/car/driver_scripted.h) then covers the script and reports at the table.
void read_scripted_settings(Section& sec, car::ScriptedDriverParams& p) {
  read_fields(sec, p, kScriptedDriverFields);
  read_fields(sec, p.tracking_foot, kTrackingFootFields);
  model_check(sec, [&] { car::check_scripted_driver_params(p); });
}

// A speed schedule (time_s, speed_mps) instead of a pedal trace.
void read_speed_schedule(Section& sec, car::ScriptedDriverParams& p) {
  p.kind = car::ScriptedDriverParams::Kind::SpeedSchedule;
  for (const char* key : {"trace_file", "pedal", "brake"})
    if (sec.has(key)) sec.fail(key, "give speed_mps or a pedal trace, not both");
  const std::vector<double> t = sec.number_list("time_s", {}, at_least(0.0));
  const std::vector<double> v = sec.number_list("speed_mps", {}, closed(0.0, 60.0));
  if (v.empty()) sec.fail("speed_mps", "must not be empty");
  if (t.size() != v.size()) sec.fail("speed_mps", "must have as many values as time_s");
  p.speed_schedule.clear();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (i > 0 && !(t[i] > t[i - 1])) sec.fail("time_s", "must be strictly increasing");
    p.speed_schedule.push_back({t[i], v[i]});
  }
}

void read_scripted(Section& sec, FollowingScenario& s, const std::filesystem::path& base_dir) {
  car::ScriptedDriverParams& p = s.drivers.scripted;
  p.kind = car::ScriptedDriverParams::Kind::PedalTrace;
  if (sec.has("trace_file") && sec.has("time_s")) sec.fail("time_s", "give trace_file or time_s, not both");
  if (sec.has("speed_mps")) {
    read_speed_schedule(sec, p);
  } else if (sec.has("trace_file")) {
    const std::filesystem::path path = as_given(base_dir, sec.text("trace_file", ""));
    try {
      p.pedal_trace = car::load_pedal_trace_csv(path);
    } catch (const InputError& e) {
      if (e.where().line > 0) throw;
      sec.fail("trace_file", "cannot read pedal trace " + path.string() + read_reason(e));
    }
  } else {
    const std::vector<double> t = sec.number_list("time_s", {}, at_least(0.0));
    const std::vector<double> pos = sec.number_list("pedal", {}, unit_interval());
    const std::vector<double> brake = sec.number_list("brake", std::vector<double>(pos.size(), 0.0), unit_interval());
    if (t.empty()) sec.fail("time_s", "a scripted trainer needs trace_file or time_s/pedal/brake");
    if (pos.size() != t.size()) sec.fail("pedal", "must have as many values as time_s");
    if (brake.size() != t.size()) sec.fail("brake", "must have as many values as time_s");
    p.pedal_trace.clear();
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (i > 0 && !(t[i] > t[i - 1])) sec.fail("time_s", "must be strictly increasing");
      p.pedal_trace.push_back({t[i], pos[i], brake[i]});
    }
  }
  read_scripted_settings(sec, p);
  sec.finish();
}

void read_drivers(Section& root, FollowingScenario& s, const std::filesystem::path& base_dir) {
  auto sec = root.section("drivers");
  if (!sec) return;
  const std::string trainer = sec->choice("trainer", "synthetic", {"synthetic", "scripted"});
  s.drivers.trainer = trainer == "scripted" ? DriversSpec::Trainer::Scripted : DriversSpec::Trainer::Synthetic;
  if (auto syn = sec->section("synthetic")) {
    car::SyntheticDriverParams& d = s.drivers.synthetic;
    read_fields(*syn, d.idm, kIdmFields);
    read_fields(*syn, d, kSyntheticDriverFields);
    model_check(*syn, [&] { car::check_synthetic_driver_params(d); });
    syn->finish();
  }
  if (auto pop = sec->section("population")) read_population(*pop, s.drivers.population);
  if (auto dis = sec->section("distraction")) {
    read_lognormal(*dis, "eyes_off", s.drivers.distraction.eyes_off, false);
    read_lognormal(*dis, "eyes_on", s.drivers.distraction.eyes_on, true);
    read_fields(*dis, s.drivers.distraction.alert, kHapticAlertFields);
    dis->finish();
  }
  auto scripted = sec->section("scripted");
  if (s.drivers.trainer == DriversSpec::Trainer::Scripted) {
    if (!scripted) sec->fail("trainer", "\"scripted\" needs a [drivers.scripted] table with the pedal trace");
    read_scripted(*scripted, s, base_dir);
  } else if (scripted) {
    scripted->fail_here("is only used with drivers.trainer = \"scripted\"");
  }
  sec->finish();
}

void read_pedal(Section& root, FollowingScenario& s) {
  auto sec = root.section("pedal");
  if (!sec) return;
  car::PedalParams& p = s.pedal;
  read_fields(*sec, p, kPedalFields);
  p.haptic_forces_N = fixed_list<3>(*sec, "haptic_forces_N", p.haptic_forces_N, closed(0.0, 500.0), false);
  if (p.haptic_forces_N[0] != 0.0) sec->fail("haptic_forces_N", "the first level is \"no force\" and must be 0");
  model_check(*sec, [&] { car::check_pedal_params(p); });
  sec->finish();
}

void read_learner(Section& root, FollowingScenario& s) {
  auto sec = root.section("learner");
  if (!sec) return;
  FollowingLearnerSpec& l = s.learner;
  learner::LearnerParams& p = l.params;
  (void)sec->choice("algorithm", "satisficing", {"satisficing"});
  p.alpha.constant_alpha = sec->number("alpha", p.alpha.constant_alpha, open_closed(0.0, 1.0));
  read_fields(*sec, p, kFollowingLearnerParamFields);
  if (const auto problem = learner::check_params(p)) sec->fail(problem->key, problem->message);
  read_fields(*sec, l, kDecisionFields);
  l.seed = sec->seed("seed", l.seed);
  if (l.max_hold_s > 0.0 && l.max_hold_s < std::max(l.train_hold_s, l.test_hold_s))
    sec->fail("max_hold_s", "must be 0 (no cap) or at least train_hold_s and test_hold_s");
  s.learner.sensors.headway_edges_s =
      fixed_list<8>(*sec, "headway_edges_s", s.learner.sensors.headway_edges_s, above(0.0), true);
  s.learner.sensors.inverse_ttc_edges_per_s =
      fixed_list<8>(*sec, "inverse_ttc_edges_per_s", s.learner.sensors.inverse_ttc_edges_per_s, closed(-10.0, 10.0), true);
  sec->finish();
}

void read_phases(Section& root, FollowingScenario& s, const std::filesystem::path& base_dir) {
  auto sec = root.section("phases");
  if (!sec) return;
  PhaseSpec& p = s.phases;
  const std::string run = sec->choice("run", "all", {"all", "train", "test"});
  p.run = run == "train" ? PhaseSpec::Run::Train : run == "test" ? PhaseSpec::Run::Test : PhaseSpec::Run::All;
  if (sec->has("policy")) {
    const std::string text = sec->text("policy", "");
    if (!text.empty()) {
      p.policy_file = resolve(base_dir, text).string();
      if (const std::string problem = regular_file_problem(p.policy_file, "no such table file"); !problem.empty())
        sec->fail("policy", problem + ": " + as_given(base_dir, text).string());
    }
  }
  if (p.run == PhaseSpec::Run::Test && p.policy_file.empty())
    sec->fail("run", "\"test\" needs a policy (phases.policy or --policy FILE)");
  if (p.run == PhaseSpec::Run::Train && !p.policy_file.empty())
    sec->fail("policy", "a policy file is tested, not trained: use run = \"test\" or \"all\"");
  if (auto t = sec->section("train")) {
    read_fields(*t, s.phases.train, kTrainPhaseFields);
    if (s.phases.train.time_headway_s > 0.0 && s.drivers.trainer != DriversSpec::Trainer::Synthetic)
      t->fail("time_headway_s", "only a synthetic trainer has a time headway (drivers.trainer = \"synthetic\")");
    t->finish();
  }
  if (auto t = sec->section("test")) {
    read_fields(*t, p, kTestPhaseFields);
    t->finish();
  }
  sec->finish();
}

void read_reward(Section& root, FollowingScenario& s) {
  auto sec = root.section("reward");
  if (!sec) return;
  car::ComfortParams& c = s.reward.comfort;
  read_fields(*sec, c, kComfortFields);
  model_check(*sec, [&] { car::check_comfort_params(c); });
  read_fields(*sec, s.reward, kReinforcerFields);
  sec->finish();
}

void read_output(Section& root, FollowingScenario& s) {
  auto sec = root.section("output");
  if (!sec) return;
  read_fields(*sec, s.output, kFollowingOutputFields);
  sec->finish();
}

void read_render(Section& root, FollowingScenario& s) {
  auto sec = root.section("render");
  if (!sec) return;
  RenderSpec& r = s.render;
  read_fields(*sec, r, kRenderFields);
  r.camera = sec->choice("camera", r.camera, {"chase", "side", "top"});
  sec->finish();
}

toml::array list(const std::vector<double>& v) {
  toml::array a;
  for (double x : v) a.push_back(x);
  return a;
}

template <std::size_t N>
toml::array list(const std::array<double, N>& v) {
  return list(std::vector<double>(v.begin(), v.end()));
}

toml::array pair(const car::UniformRange& r) { return list(std::vector<double>{r.lo, r.hi}); }

const char* lead_kind_name(LeadSpec::Kind k) {
  switch (k) {
    case LeadSpec::Kind::Constant: return "constant";
    case LeadSpec::Kind::Sinusoid: return "sinusoid";
    case LeadSpec::Kind::StopAndGo: return "stop_and_go";
    case LeadSpec::Kind::Schedule: return "schedule";
    default: return "random_braking";
  }
}

toml::table road_toml(const car::WorldParams& w) {
  toml::table t{{"on_collision", car::to_string(w.on_collision)}};
  write_fields(t, w, kRoadFields);
  return t;
}

toml::table pedal_toml(const car::PedalParams& p) {
  toml::table t{{"haptic_forces_N", list(p.haptic_forces_N)}};
  write_fields(t, p, kPedalFields);
  return t;
}

toml::table lead_toml(const LeadSpec& l) {
  toml::table t{{"profile", lead_kind_name(l.kind)},
                {"random_braking", fields_toml(l.random_braking, kRandomBrakingFields)},
                {"sinusoid", fields_toml(l.sinusoid, kSinusoidFields)},
                {"stop_and_go", fields_toml(l.stop_and_go, kStopAndGoFields)},
                {"controller", fields_toml(l.controller, kLeadControllerFields)}};
  write_fields(t, static_cast<const car::LeadProfileSpec&>(l), kLeadFields);
  if (l.kind == LeadSpec::Kind::Schedule) {
    std::vector<double> times, speeds;
    for (const auto& k : l.schedule) {
      times.push_back(k.time_s);
      speeds.push_back(k.speed_mps);
    }
    t.insert("times_s", list(times));
    t.insert("speeds_mps", list(speeds));
  }
  return t;
}

toml::table drivers_toml(const FollowingScenario& s) {
  const car::PopulationParams& p = s.drivers.population;
  const car::DistractionParams& d = s.drivers.distraction;
  toml::table synthetic = fields_toml(s.drivers.synthetic, kSyntheticDriverFields);
  write_fields(synthetic, s.drivers.synthetic.idm, kIdmFields);
  toml::table population;
  for (const DrawField& f : kPopulationDrawFields) population.insert(f.key, pair(p.*f.member));
  write_fields(population, p, kPopulationShareFields);
  toml::table distraction = fields_toml(d.alert, kHapticAlertFields);
  write_lognormal(distraction, "eyes_off", d.eyes_off, false);
  write_lognormal(distraction, "eyes_on", d.eyes_on, true);
  toml::table t{{"trainer", s.drivers.trainer == DriversSpec::Trainer::Scripted ? "scripted" : "synthetic"},
                {"synthetic", std::move(synthetic)},
                {"population", std::move(population)},
                {"distraction", std::move(distraction)}};
  if (s.drivers.trainer == DriversSpec::Trainer::Scripted) {
    const car::ScriptedDriverParams& sp = s.drivers.scripted;
    toml::table sc = fields_toml(sp, kScriptedDriverFields);
    write_fields(sc, sp.tracking_foot, kTrackingFootFields);
    std::vector<double> time, pedal, brake, speed;
    if (sp.kind == car::ScriptedDriverParams::Kind::SpeedSchedule) {
      for (const auto& pt : sp.speed_schedule) {
        time.push_back(pt.time_s);
        speed.push_back(pt.speed_mps);
      }
      sc.insert("speed_mps", list(speed));
    } else {
      for (const auto& pt : sp.pedal_trace) {
        time.push_back(pt.time_s);
        pedal.push_back(pt.pedal_position);
        brake.push_back(pt.brake);
      }
      sc.insert("pedal", list(pedal));
      sc.insert("brake", list(brake));
    }
    sc.insert("time_s", list(time));
    t.insert("scripted", std::move(sc));
  }
  return t;
}

}  // namespace

FollowingScenario read_following_scenario(const Document& doc, const std::filesystem::path& base_dir) {
  FollowingScenario s;
  s.learner.params.alpha.kind = learner::AlphaSchedule::Kind::Constant;  // Section 5.1: alpha = 0.1, not decayed
  s.world.on_collision = car::CollisionResponse::ResetGap;               // an episode goes on after a crash
  s.drivers.distraction.enabled = true;
  Section root = root_section(doc);
  (void)root.choice("mode", "car_following", {"car_following"});
  s.name = root.text("name", "");
  s.seed = root.seed("seed", s.seed);
  read_simulation(root, s);
  read_road(root, s);
  read_vehicles(root, s);
  read_lead(root, s, base_dir);
  read_drivers(root, s, base_dir);
  read_pedal(root, s);
  read_learner(root, s);
  read_phases(root, s, base_dir);
  read_reward(root, s);
  read_output(root, s);
  read_render(root, s);
  s.expectations = read_expectations(doc, root);
  const double longest_s = std::max(s.simulation.train_duration_s, s.simulation.test_duration_s);
  if (s.lead.kind == LeadSpec::Kind::RandomBraking && s.lead.random_braking.horizon_s < longest_s)
    root.fail("lead", "random_braking.horizon_s (" + significant_number(s.lead.random_braking.horizon_s, 12) +
                          " s) must cover the longest segment (" + significant_number(longest_s, 12) + " s)");
  root.finish();
  check_following_resources(s, root);  // what validates must also fit when it runs
  return s;
}

toml::table following_scenario_to_toml(const FollowingScenario& s) {
  const car::WorldParams& w = s.world;
  const FollowingLearnerSpec& l = s.learner;
  const char* run = s.phases.run == PhaseSpec::Run::Train ? "train" : s.phases.run == PhaseSpec::Run::Test ? "test"
                                                                                                            : "all";
  toml::table phases{{"run", run},
                     {"train", fields_toml(s.phases.train, kTrainPhaseFields)},
                     {"test", fields_toml(s.phases, kTestPhaseFields)}};
  if (!s.phases.policy_file.empty()) phases.insert("policy", s.phases.policy_file);
  toml::table simulation = fields_toml(s.simulation, kSimulationFields);
  simulation.insert("dt_s", w.dt_s);
  toml::table learner{{"algorithm", "satisficing"},
                      {"alpha", l.params.alpha.constant_alpha},
                      {"seed", static_cast<std::int64_t>(l.seed)},
                      {"headway_edges_s", list(s.learner.sensors.headway_edges_s)},
                      {"inverse_ttc_edges_per_s", list(s.learner.sensors.inverse_ttc_edges_per_s)}};
  write_fields(learner, l.params, kFollowingLearnerParamFields);
  write_fields(learner, l, kDecisionFields);
  toml::table reward = fields_toml(s.reward.comfort, kComfortFields);
  write_fields(reward, s.reward, kReinforcerFields);
  toml::table render = fields_toml(s.render, kRenderFields);
  render.insert("camera", s.render.camera);
  toml::table out{
      {"mode", "car_following"},
      {"name", s.name},
      {"seed", static_cast<std::int64_t>(s.seed)},
      {"simulation", simulation},
      {"road", road_toml(w)},
      {"vehicles", toml::table{{"lead", fields_toml(s.vehicles.lead, kVehicleFields)},
                               {"ego", fields_toml(s.vehicles.ego, kVehicleFields)}}},
      {"lead", lead_toml(s.lead)},
      {"drivers", drivers_toml(s)},
      {"pedal", pedal_toml(s.pedal)},
      {"learner", learner},
      {"phases", phases},
      {"reward", reward},
      {"output", fields_toml(s.output, kFollowingOutputFields)},
      {"render", render}};
  if (!s.expectations.empty()) out.insert("expectations", expectations_to_toml(s.expectations));
  return out;
}

}  // namespace satsim::config
