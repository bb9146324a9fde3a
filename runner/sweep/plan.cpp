#include "runner/sweep/plan.h"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <limits>

#include <toml++/toml.h>

#include "config/scenario.h"
#include "core/atomic_file.h"
#include "core/rng.h"

namespace satsim::runner {
namespace {

constexpr const char* kCommandLine = "<command line>";

bool names_key(const SweepSpec& spec, const std::string& key) {
  return std::any_of(spec.settings.begin(), spec.settings.end(), [&](const SweepSetting& s) { return s.key == key; }) ||
         std::any_of(spec.axes.begin(), spec.axes.end(), [&](const SweepAxis& a) { return a.key == key; });
}

// A car-following sweep's defaults (runner/sweep/following_runs.h): prepends
// "output.segment_logs" = false to `fixed` (the [set] overrides) and, unless `paired` was
// written, sets `paired` to every axis but seed.
void apply_following_defaults(const SweepSpec& spec, std::vector<config::Override>& fixed,
                              std::vector<std::string>& paired) {
  if (!names_key(spec, "output.segment_logs")) fixed.insert(fixed.begin(), {"output.segment_logs", "false"});
  if (!spec.paired_given) {
    paired.clear();
    for (const auto& a : spec.axes)
      if (a.key != "seed") paired.push_back(a.key);
  }
}

std::string run_id(std::size_t index, std::size_t total, const std::vector<config::Override>& overrides) {
  std::string canonical;
  for (const auto& o : overrides) canonical += o.key_path + "=" + o.value_text + "\n";
  const std::size_t digits = std::max<std::size_t>(4, std::to_string(total > 0 ? total - 1 : 0).size());
  std::string number = std::to_string(index);
  number.insert(0, digits - number.size(), '0');
  return "r" + number + "-" + hex64(fnv1a64(canonical)).substr(0, 8);
}

bool is_paired(const SweepPlan& plan, const std::string& key) {
  return std::find(plan.paired.begin(), plan.paired.end(), key) != plan.paired.end();
}

// Where an error about `key` came from in the sweep file, if from an axis or [set].
const InputLocation* origin(const SweepSpec& spec, const SweepRun& run, const std::string& key) {
  auto covers = [&](const std::string& k) {
    return key == k || key.rfind(k + ".", 0) == 0 || k.rfind(key + ".", 0) == 0;
  };
  for (std::size_t a = 0; a < spec.axes.size() && a < run.values.size(); ++a)
    if (covers(spec.axes[a].key))
      for (const auto& v : spec.axes[a].values)
        if (v.text == run.values[a]) return &v.where;
  for (const auto& s : spec.settings)
    if (covers(s.key)) return &s.value.where;
  return nullptr;
}

[[noreturn]] void plan_error(const std::string& file, const std::string& message) {
  throw InputError({file, 0, 0}, "", "not a sweep plan: " + message);
}

}  // namespace

SweepPlan expand_sweep(const SweepSpec& spec) {
  SweepPlan plan;
  plan.name = spec.name;
  plan.paired = spec.paired;
  plan.seeds = spec.seeds;
  plan.show_replicate = spec.seeds_given;
  for (const auto& a : spec.axes) plan.axes.push_back(a.key);

  std::vector<config::Override> fixed;
  for (const auto& s : spec.settings) fixed.push_back({s.key, s.value.text});
  const bool seed_axis = std::any_of(spec.axes.begin(), spec.axes.end(), [](const SweepAxis& a) { return a.key == "seed"; });
  config::LoadedScenario base;
  try {
    base = config::load_scenario(spec.base, fixed);
  } catch (const InputError& e) {
    if (e.where().file != kCommandLine) throw;
    const InputLocation* where = origin(spec, SweepRun{}, e.key());
    throw InputError(where != nullptr ? *where : InputLocation{spec.file, 0, 0}, e.key(), e.detail());
  }
  const std::uint64_t base_seed = std::visit([](const auto& s) { return s.seed; }, base.spec);
  if (std::holds_alternative<config::FollowingScenario>(base.spec)) {
    plan.mode = kFollowingMode;
    apply_following_defaults(spec, fixed, plan.paired);
  }

  std::size_t total = static_cast<std::size_t>(spec.seeds);
  for (const auto& a : spec.axes) total *= a.values.size();
  std::vector<std::size_t> at(spec.axes.size(), 0);  // the odometer over the axes
  for (std::size_t i = 0; i < total; ++i) {
    const std::size_t combo = i / static_cast<std::size_t>(spec.seeds);
    std::size_t rest = combo;
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      at[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    SweepRun run;
    run.index = i;
    run.replicate = static_cast<int>(i % static_cast<std::size_t>(spec.seeds));
    run.overrides = fixed;
    std::string coordinates;
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const std::string& v = spec.axes[a].values[at[a]].text;
      run.values.push_back(v);
      run.overrides.push_back({spec.axes[a].key, v});
      if (!is_paired(plan, spec.axes[a].key)) coordinates += spec.axes[a].key + "=" + v + "\n";
    }
    if (seed_axis) {
      const auto& v = run.values[static_cast<std::size_t>(
          std::find(plan.axes.begin(), plan.axes.end(), "seed") - plan.axes.begin())];
      std::uint64_t s = 0;
      std::from_chars(v.data(), v.data() + v.size(), s);  // validated when the scenarios load
      run.seed = s;
    } else {
      run.seed = derive_seed(base_seed ^ fnv1a64(coordinates), static_cast<std::uint64_t>(run.replicate)) &
                 static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
      run.overrides.push_back({"seed", std::to_string(run.seed)});
    }
    run.id = run_id(i, total, run.overrides);
    plan.runs.push_back(std::move(run));
  }
  return plan;
}

config::LoadedScenario load_sweep_run(const SweepSpec& spec, const SweepRun& run) {
  try {
    return config::load_scenario(spec.base, run.overrides);
  } catch (const InputError& e) {
    if (e.where().file != kCommandLine) throw;
    const InputLocation* where = origin(spec, run, e.key());
    throw InputError(where != nullptr ? *where : InputLocation{spec.file, 0, 0}, e.key(),
                     e.detail() + " (run " + run.id + ")");
  }
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  auto num = [&](std::string_view t, std::size_t& v) {
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    return !t.empty() && r.ec == std::errc() && r.ptr == t.data() + t.size();
  };
  const std::string_view all(text);
  if (slash == std::string::npos || !num(all.substr(0, slash), s.index) || !num(all.substr(slash + 1), s.count) ||
      s.count == 0 || s.index >= s.count)
    throw InputError({kCommandLine, 0, 0}, "--shard", "expected I/N with 0 <= I < N, got '" + text + "'");
  return s;
}

std::string plan_toml(const SweepPlan& plan) {
  auto list = [](const std::vector<std::string>& xs) {
    std::string out = "[";
    for (std::size_t i = 0; i < xs.size(); ++i) out += (i ? ", " : "") + config::toml_basic_string(xs[i]);
    return out + "]";
  };
  std::string out = "# The runs of a sweep (satsim sweep); read by satsim merge.\nname = " + config::toml_basic_string(plan.name) +
                    "\nmode = " + config::toml_basic_string(plan.mode) +
                    "\naxes = " + list(plan.axes) + "\npaired = " + list(plan.paired) +
                    "\nseeds = " + std::to_string(plan.seeds) +
                    "\nshow_replicate = " + (plan.show_replicate ? "true" : "false") + "\n";
  for (const auto& r : plan.runs)
    out += "\n[[run]]\nindex = " + std::to_string(r.index) + "\nid = " + config::toml_basic_string(r.id) +
           "\nreplicate = " + std::to_string(r.replicate) + "\nseed = " + std::to_string(r.seed) +
           "\nvalues = " + list(r.values) + "\n";
  return out;
}

SweepPlan read_plan_toml(std::string_view text, const std::string& file) {
  toml::table root;
  try {
    config::check_toml_nesting(text, file);
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    plan_error(file, std::string(e.description()));
  }
  auto strings = [&](const toml::node* n, const char* what) {
    std::vector<std::string> out;
    const auto* a = n != nullptr ? n->as_array() : nullptr;
    if (a == nullptr) plan_error(file, std::string(what) + " is missing");
    for (const auto& v : *a) {
      const auto s = v.value_exact<std::string>();
      if (!s) plan_error(file, std::string(what) + " holds a non-string");
      out.push_back(*s);
    }
    return out;
  };
  SweepPlan plan;
  plan.name = root["name"].value_or(std::string());
  plan.mode = root["mode"].value_or(std::string("gridworld"));  // plans before car-following sweeps had none
  if (plan.mode != "gridworld" && plan.mode != kFollowingMode) plan_error(file, "unknown mode '" + plan.mode + "'");
  plan.axes = strings(root.get("axes"), "axes");
  plan.paired = strings(root.get("paired"), "paired");
  plan.seeds = static_cast<int>(root["seeds"].value_or(std::int64_t{1}));
  plan.show_replicate = root["show_replicate"].value_or(false);
  if (const auto* runs = root.get_as<toml::array>("run")) {
    for (const auto& n : *runs) {
      const auto* t = n.as_table();
      if (t == nullptr) plan_error(file, "a run is not a table");
      SweepRun r;
      const auto index = (*t)["index"].value<std::int64_t>();
      const auto id = (*t)["id"].value<std::string>();
      const auto seed = (*t)["seed"].value<std::int64_t>();
      if (!index || !id || !seed || *index != static_cast<std::int64_t>(plan.runs.size()))
        plan_error(file, "run " + std::to_string(plan.runs.size()) + " lacks index, id or seed");
      r.index = static_cast<std::size_t>(*index);
      r.id = *id;
      r.seed = static_cast<std::uint64_t>(*seed);
      r.replicate = static_cast<int>((*t)["replicate"].value_or(std::int64_t{0}));
      r.values = strings(t->get("values"), "values");
      if (r.values.size() != plan.axes.size()) plan_error(file, "run " + r.id + " has the wrong number of values");
      plan.runs.push_back(std::move(r));
    }
  }
  return plan;
}

std::string sweep_report_heading(const SweepPlan& plan, const std::string& runs_noun, const std::string& shared) {
  std::string md = "# Sweep: " + plan.name + "\n\n" + std::to_string(plan.runs.size()) + " " + runs_noun;
  if (!plan.axes.empty()) {
    md += " over";
    for (const auto& a : plan.axes) md += " `" + a + "`" + (&a == &plan.axes.back() ? "" : ",");
  }
  md += "; " + std::to_string(plan.seeds) + " seed" + (plan.seeds == 1 ? "" : "s") + " per configuration";
  if (!plan.paired.empty()) {
    md += "; paired axes (" + shared + "):";
    for (const auto& p : plan.paired) md += " `" + p + "`";
  }
  return md;
}

}  // namespace satsim::runner
