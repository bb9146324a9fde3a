#include "runner/paper/sweeps.h"

#include <algorithm>
#include <charconv>
#include <optional>

#include <toml++/toml.h>

#include "config/toml_reader.h"
#include "core/atomic_file.h"
#include "core/input_error.h"
#include "runner/sweep/gridworld_results.h"

namespace satsim::runner {
namespace {

constexpr const char* kCommandLine = "<command line>";

// The reference policies of the worlds a run's effective scenario describes, the mean over
// them (+infinity when one world's policy never reaches the goal); nullopt when a world is
// not solved (too large, or its values do not settle: sim/gridworld/optimal_policy.h).
std::optional<PaperResults::Reference> reference_policies(const std::filesystem::path& scenario_file) {
  const std::string text = read_file(scenario_file);
  const config::GridScenario s =
      config::read_grid_scenario(config::parse_document(text, scenario_file.string(), {}), scenario_file.parent_path());
  const std::vector<grid::GridWorld> worlds = build_worlds(s);
  PaperResults::Reference mean;
  const auto add = [&](grid::PolicyOutcome& to, const std::optional<grid::PolicyOutcome>& o) {
    if (!o) return false;
    to.steps += o->steps / static_cast<double>(worlds.size());
    to.collisions += o->collisions / static_cast<double>(worlds.size());
    return true;
  };
  for (const grid::GridWorld& world : worlds)
    if (!add(mean.optimal, grid::optimal_policy_outcome(world, s.learner.gamma)) ||
        !add(mean.fewest_collisions, grid::fewest_collision_outcome(world)))
      return std::nullopt;
  return mean;
}

// Sets [set] `key` to `text` (from the command line), or adds it.
void set_value(SweepSpec& spec, const std::string& key, const std::string& text) {
  for (auto& s : spec.settings)
    if (s.key == key) {
      s.value = {text, {kCommandLine, 0, 0}};
      return;
    }
  spec.settings.push_back({key, {text, {kCommandLine, 0, 0}}});
}

// Keeps the learner.algorithms values that are one of `wanted`, in the file's order.
void keep_algorithms(SweepSpec& spec, const std::vector<std::string>& wanted) {
  for (auto& axis : spec.axes) {
    if (axis.key != "learner.algorithms") continue;
    std::vector<SweepValue> kept;
    for (const auto& name : wanted) {
      const std::string text = "[" + config::toml_basic_string(name) + "]";
      const auto it = std::find_if(axis.values.begin(), axis.values.end(),
                                   [&](const SweepValue& v) { return v.text == text; });
      if (it == axis.values.end())
        throw InputError(axis.where, axis.key, "satsim bench paper needs the value " + text);
    }
    for (const auto& v : axis.values)
      for (const auto& name : wanted)
        if (v.text == "[" + config::toml_basic_string(name) + "]") kept.push_back(v);
    axis.values = std::move(kept);
    return;
  }
  throw InputError({spec.file, 0, 0}, "learner.algorithms", "satsim bench paper needs a learner.algorithms axis");
}

std::size_t axis_of(const SweepPlan& plan, const std::string& key, const std::string& file) {
  const auto it = std::find(plan.axes.begin(), plan.axes.end(), key);
  if (it == plan.axes.end()) throw InputError({file, 0, 0}, key, "not an axis of this bench's sweep");
  return static_cast<std::size_t>(it - plan.axes.begin());
}

template <typename T>
T value_of(const std::string& text, const std::string& key, const std::string& file) {
  T v{};
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size())
    throw InputError({file, 0, 0}, key, "expected a number, got '" + text + "'");
  return v;
}

}  // namespace

bool PaperScale::wants(const std::string& section) const {
  return std::find(sections.begin(), sections.end(), section) != sections.end();
}

int PaperScale::learners_per_world() const { return std::max(1, learners / kPaperWorldsPerDensity); }

int PaperScale::learners_per_member() const { return std::max(2, learners / kPaperLearnersPerMemberDivisor); }

std::vector<PaperSweep> paper_sweeps(const PaperScale& scale, const std::filesystem::path& sweep_dir) {
  std::vector<PaperSweep> out;
  const std::string epochs = std::to_string(scale.epochs);
  if (scale.wants("4.2") || scale.wants("4.4")) {
    PaperSweep p{"sweep-4.2", read_sweep_file(sweep_dir / "bench_paper_4_2.toml")};
    set_value(p.spec, "experiment.epochs", epochs);
    set_value(p.spec, "experiment.learners", std::to_string(scale.learners));
    std::vector<std::string> algorithms{"satisficing"};
    if (scale.wants("4.2")) algorithms.insert(algorithms.end(), {"softmax", "greedy"});
    if (scale.wants("4.4")) algorithms.push_back("normalized_softmax");
    keep_algorithms(p.spec, algorithms);
    out.push_back(std::move(p));
  }
  if (scale.wants("4.3")) {
    PaperSweep p{"sweep-4.3", read_sweep_file(sweep_dir / "bench_paper_4_3.toml")};
    set_value(p.spec, "experiment.epochs", epochs);
    set_value(p.spec, "experiment.learners", std::to_string(scale.learners_per_world()));
    set_value(p.spec, "world.random.worlds", std::to_string(kPaperWorldsPerDensity));
    keep_algorithms(p.spec, {"satisficing", "softmax"});
    out.push_back(std::move(p));
  }
  if (scale.wants("maps")) {
    PaperSweep p{"sweep-maps", read_sweep_file(sweep_dir / "bench_paper_maps.toml")};
    set_value(p.spec, "experiment.epochs", epochs);
    set_value(p.spec, "experiment.learners", std::to_string(scale.learners_per_member()));
    keep_algorithms(p.spec, {"satisficing", "softmax"});
    out.push_back(std::move(p));
  }
  return out;
}

std::string paper_scale_toml(const PaperScale& scale) {
  std::string sections = "[";
  for (std::size_t i = 0; i < scale.sections.size(); ++i)
    sections += (i ? ", " : "") + config::toml_basic_string(scale.sections[i]);
  return "# The scale of this satsim bench paper folder; `satsim bench paper --from` reports it.\nlearners = " +
         std::to_string(scale.learners) + "\nepochs = " + std::to_string(scale.epochs) + "\nsections = " + sections +
         "]\n";
}

PaperScale read_paper_scale(const std::filesystem::path& file) {
  const std::string name = file.string();
  const std::string text = read_file(file);
  const toml::table root = config::parse_toml(text, name);
  PaperScale s;
  const auto learners = root["learners"].value<std::int64_t>();
  const auto epochs = root["epochs"].value<std::int64_t>();
  const auto* sections = root["sections"].as_array();
  if (!learners || !epochs || sections == nullptr || *learners < 1 || *epochs < 1)
    throw InputError({name, 0, 0}, "", "not a bench paper folder's scale (learners, epochs, sections)");
  s.learners = static_cast<int>(*learners);
  s.epochs = static_cast<int>(*epochs);
  s.sections.clear();
  for (const auto& v : *sections) {
    const auto t = v.value<std::string>();
    if (!t || std::find_if(kPaperSections.begin(), kPaperSections.end(), [&](const char* k) { return *t == k; }) ==
                  kPaperSections.end())
      throw InputError({name, 0, 0}, "sections", "expected 4.2, 4.3, 4.4 or maps");
    s.sections.push_back(*t);
  }
  return s;
}

std::vector<std::string> canonical_sections(const std::vector<std::string>& wanted) {
  std::vector<std::string> out;
  for (const char* section : kPaperSections)
    if (std::find(wanted.begin(), wanted.end(), section) != wanted.end()) out.emplace_back(section);
  return out;
}

PaperResults read_paper_results(const std::vector<std::filesystem::path>& dirs,
                                const std::vector<std::string>& sections) {
  if (dirs.empty()) throw InputError({kCommandLine, 0, 0}, "--from", "needs a bench paper output folder");
  PaperResults out;
  const auto scale_file = dirs.front() / "bench_paper.toml";
  out.scale = read_paper_scale(scale_file);
  if (!sections.empty()) {
    std::string own;
    for (const auto& s : out.scale.sections) own += (own.empty() ? "" : " ") + s;
    for (const auto& s : sections)
      if (!out.scale.wants(s))
        throw InputError({kCommandLine, 0, 0}, "--sections",
                         s + " is not a section of the bench in " + dirs.front().string() + " (it has " + own + ")");
    out.scale.sections = canonical_sections(sections);
  }
  for (const auto& d : dirs)
    if (read_file(d / "bench_paper.toml") != read_file(scale_file))
      throw InputError({(d / "bench_paper.toml").string(), 0, 0}, "",
                       "a different bench scale than " + scale_file.string());
  auto part = [&](const std::string& folder, auto&& add) {
    std::vector<std::filesystem::path> part_dirs;
    for (const auto& d : dirs) part_dirs.push_back(d / folder);
    const SweepPlan plan = read_sweep_plan(part_dirs);
    const auto run_dirs = finished_run_dirs(plan, part_dirs);
    const std::string file = (part_dirs.front() / "sweep_plan.toml").string();
    for (const auto& run : plan.runs) {
      auto results = read_run_results(run_dirs[run.index]);
      for (const auto& r : results) out.env_steps += r.env_steps;
      add(plan, run, file, std::move(results), run_dirs[run.index]);
    }
  };
  auto append = [](std::vector<AlgorithmResult>& to, std::vector<AlgorithmResult>&& from) {
    for (auto& r : from) to.push_back(std::move(r));
  };
  if (out.scale.wants("4.2") || out.scale.wants("4.4"))
    part("sweep-4.2", [&](const SweepPlan& plan, const SweepRun& run, const std::string& file, auto&& results,
                          const std::filesystem::path& run_dir) {
      const auto rc = value_of<double>(run.values[axis_of(plan, "world.rc", file)], "world.rc", file);
      append(out.corridor[rc], std::move(results));
      if (!out.corridor_reference.count(rc))
        if (const auto ref = reference_policies(run_dir / "scenario.toml")) out.corridor_reference[rc] = *ref;
    });
  if (out.scale.wants("4.3"))
    part("sweep-4.3", [&](const SweepPlan& plan, const SweepRun& run, const std::string& file, auto&& results,
                          const std::filesystem::path& run_dir) {
      const std::string k = "world.random.obstacles";
      const auto rc = value_of<double>(run.values[axis_of(plan, "world.rc", file)], "world.rc", file);
      const auto n = value_of<int>(run.values[axis_of(plan, k, file)], k, file);
      append(out.random_worlds[{rc, n}], std::move(results));
      if (!out.random_reference.count({rc, n}))
        if (const auto ref = reference_policies(run_dir / "scenario.toml")) out.random_reference[{rc, n}] = *ref;
    });
  if (out.scale.wants("maps"))
    part("sweep-maps", [&](const SweepPlan& plan, const SweepRun& run, const std::string& file, auto&& results,
                           const std::filesystem::path&) {
      const std::string& member = run.values[axis_of(plan, "world", file)];
      auto it = std::find(out.map_members.begin(), out.map_members.end(), member);
      if (it == out.map_members.end()) it = out.map_members.insert(it, member);  // plan order: first seen first
      const auto rc = value_of<double>(run.values[axis_of(plan, "world.rc", file)], "world.rc", file);
      append(out.maps[{static_cast<std::size_t>(it - out.map_members.begin()), rc}], std::move(results));
    });
  return out;
}

}  // namespace satsim::runner
