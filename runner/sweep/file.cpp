#include "runner/sweep/file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <toml++/toml.h>

#include "config/toml_reader.h"
#include "core/atomic_file.h"
#include "core/file_lookup.h"
#include "core/number_text.h"

namespace satsim::runner {
namespace {

// An axis may not expand to more values than this (a typo in a step should not
// plan millions of runs).
constexpr std::int64_t kMaxAxisValues = 100000;
constexpr std::int64_t kMaxSweepRuns = 1000000;  // the product of the axes and seeds

struct Reader {
  std::string file;

  InputLocation at(const toml::node& n) const {
    const auto& b = n.source().begin;
    return {file, static_cast<int>(b.line), static_cast<int>(b.column)};
  }
  [[noreturn]] void fail(const toml::node& n, const std::string& key, const std::string& message) const {
    throw InputError(at(n), key, message);
  }
};

// Shortest text that reads back to `v`, kept a TOML float (1 -> "1.0").
std::string float_text(double v) {
  std::string s = shortest_number(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

// The TOML text of a value, as an override takes it (keys of a table in sorted order). Dates are refused.
std::string value_text(const Reader& rd, const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>()) return config::toml_basic_string(*s);
  if (auto i = n.value_exact<std::int64_t>()) return std::to_string(*i);
  if (auto d = n.value_exact<double>()) {
    if (!std::isfinite(*d)) rd.fail(n, key, "values must be finite");
    return float_text(*d);
  }
  if (auto b = n.value_exact<bool>()) return *b ? "true" : "false";
  if (const auto* a = n.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i ? ", " : "") + value_text(rd, *a->get(i), key);
    return out + "]";
  }
  if (const auto* t = n.as_table()) {  // an inline table, e.g. a whole [world.corridor]
    std::string out = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      out += (first ? " " : ", ") + config::toml_basic_string(std::string(k.str())) + " = " + value_text(rd, v, key);
      first = false;
    }
    return out + (first ? "}" : " }");
  }
  rd.fail(n, key, "a value must be a string, number, boolean, array or inline table, got " + config::type_name(n));
}

bool is_range(const toml::table& t) {
  return t.contains("from") || t.contains("to") || t.contains("step");
}

double range_number(const Reader& rd, const toml::table& t, const std::string& key, const char* part) {
  const toml::node* n = t.get(part);
  if (n == nullptr) rd.fail(t, key, std::string("a range needs from, to and step; '") + part + "' is missing");
  if (auto i = n->value_exact<std::int64_t>()) return static_cast<double>(*i);
  if (auto d = n->value_exact<double>(); d && std::isfinite(*d)) return *d;
  rd.fail(*n, key + "." + part, "must be a finite number, got " + config::type_name(*n));
}

// { from, to, step }: from, from + step, ... up to to (inclusive, within 1e-9 steps).
// All integers give integers; otherwise floats rounded to 12 significant digits.
std::vector<SweepValue> expand_range(const Reader& rd, const toml::table& t, const std::string& key) {
  for (const auto& [k, v] : t)
    if (k.str() != "from" && k.str() != "to" && k.str() != "step")
      rd.fail(v, key + "." + std::string(k.str()), "unknown key in a range (expected from, to, step)");
  const double from = range_number(rd, t, key, "from"), to = range_number(rd, t, key, "to"),
               step = range_number(rd, t, key, "step");
  if (!(step > 0)) rd.fail(*t.get("step"), key + ".step", "must be > 0");
  if (to < from) rd.fail(*t.get("to"), key + ".to", "must be >= from");
  const double count_f = std::floor((to - from) / step + 1e-9) + 1;
  if (count_f > static_cast<double>(kMaxAxisValues))
    rd.fail(t, key, "the range has more than " + std::to_string(kMaxAxisValues) + " values");
  const bool integers = t.get("from")->is_integer() && t.get("to")->is_integer() && t.get("step")->is_integer();
  std::vector<SweepValue> out;
  const auto count = static_cast<std::int64_t>(count_f);
  for (std::int64_t i = 0; i < count; ++i) {
    const double v = from + static_cast<double>(i) * step;  // not accumulated: no drift
    std::string text;
    if (integers) {
      text = std::to_string(static_cast<std::int64_t>(v));
    } else {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.12g", v);
      text = float_text(std::strtod(buf, nullptr));
    }
    out.push_back({text, rd.at(t)});
  }
  return out;
}

struct Entry {
  std::string key;
  const toml::node* node;
};

// Flattens nested tables into dotted keys; a table with from/to/step is a range value.
void flatten(const toml::table& t, const std::string& prefix, std::vector<Entry>& out) {
  for (const auto& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table(); sub != nullptr && !is_range(*sub))
      flatten(*sub, key, out);
    else
      out.push_back({key, &v});
  }
}

// toml++ keeps keys sorted; the file order is recovered from the source positions.
void sort_by_position(std::vector<Entry>& entries) {
  std::stable_sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    const auto& pa = a.node->source().begin;
    const auto& pb = b.node->source().begin;
    return pa.line != pb.line ? pa.line < pb.line : pa.column < pb.column;
  });
}

std::vector<Entry> entries_of(const Reader& rd, const toml::table& root, const char* name) {
  std::vector<Entry> out;
  const toml::node* n = root.get(name);
  if (n == nullptr) return out;
  if (!n->is_table()) rd.fail(*n, name, "must be a table, got " + config::type_name(*n));
  flatten(*n->as_table(), "", out);
  sort_by_position(out);
  return out;
}

}  // namespace

SweepSpec read_sweep_text(std::string_view text, const std::string& file_name, const std::filesystem::path& base_dir) {
  const Reader rd{file_name};
  const toml::table root = config::parse_toml(text, file_name);
  static const std::set<std::string> kKeys = {"base", "name", "seeds", "paired", "set", "axes"};
  for (const auto& [k, v] : root)
    if (kKeys.count(std::string(k.str())) == 0)
      rd.fail(v, std::string(k.str()), "unknown key (a sweep file has base, name, seeds, paired, [set], [axes])");

  SweepSpec spec;
  spec.file = file_name;
  const toml::node* base = root.get("base");
  if (base == nullptr) throw InputError({file_name, 1, 1}, "base", "is required (the base scenario file)");
  const auto base_text = base->value_exact<std::string>();
  if (!base_text || base_text->empty()) rd.fail(*base, "base", "must be a non-empty string (a scenario file)");
  spec.base = (base_dir / *base_text).lexically_normal();
  if (const std::string problem = regular_file_problem(spec.base, "no such file"); !problem.empty())
    rd.fail(*base, "base", problem + ": " + spec.base.string());

  spec.name = std::filesystem::path(file_name).stem().string();
  if (const toml::node* n = root.get("name")) {
    const auto s = n->value_exact<std::string>();
    if (!s) rd.fail(*n, "name", "must be a string, got " + config::type_name(*n));
    spec.name = *s;
  }
  if (const toml::node* n = root.get("seeds")) {
    const auto i = n->value_exact<std::int64_t>();
    if (!i) rd.fail(*n, "seeds", "must be an integer, got " + config::type_name(*n));
    if (*i < 1 || *i > 1000000) rd.fail(*n, "seeds", "must be in [1, 1000000], got " + std::to_string(*i));
    spec.seeds = static_cast<int>(*i);
    spec.seeds_given = true;
  }

  for (const Entry& e : entries_of(rd, root, "set")) {
    if (const auto* t = e.node->as_table()) rd.fail(*t, e.key, "[set] takes single values, not ranges");
    spec.settings.push_back({e.key, {value_text(rd, *e.node, e.key), rd.at(*e.node)}});
  }
  std::set<std::string> seen;
  for (const auto& s : spec.settings) seen.insert(s.key);
  for (const Entry& e : entries_of(rd, root, "axes")) {
    if (seen.count(e.key) != 0) rd.fail(*e.node, e.key, "is both in [set] and in [axes]");
    SweepAxis axis{e.key, {}, rd.at(*e.node)};
    if (const auto* t = e.node->as_table()) {
      axis.values = expand_range(rd, *t, e.key);
    } else if (const auto* a = e.node->as_array()) {
      if (a->empty()) rd.fail(*a, e.key, "an axis needs at least one value");
      std::set<std::string> texts;
      for (const auto& v : *a) {
        SweepValue sv{value_text(rd, v, e.key), rd.at(v)};
        if (!texts.insert(sv.text).second) rd.fail(v, e.key, "value " + sv.text + " appears twice");
        axis.values.push_back(std::move(sv));
      }
    } else {
      rd.fail(*e.node, e.key, "an axis is a list of values or a range { from, to, step }, got " + config::type_name(*e.node));
    }
    spec.axes.push_back(std::move(axis));
  }
  for (const auto& a : spec.axes)
    if (a.key == "seed" && spec.seeds_given && spec.seeds > 1)
      throw InputError(a.where, "seed", "an axis of seeds and seeds > 1 do not combine");
  // Each axis is capped, and so is their product: a plan lists every run (about 200 bytes
  // each, and a folder per run), so 10^6 runs is a plan of hundreds of MB already.
  double runs = spec.seeds;
  std::string factors;
  for (const auto& a : spec.axes) {
    runs *= static_cast<double>(a.values.size());
    factors += std::to_string(a.values.size()) + " " + a.key + " x ";
  }
  factors += std::to_string(spec.seeds) + " seed" + (spec.seeds == 1 ? "" : "s");
  if (runs > static_cast<double>(kMaxSweepRuns)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.0f", runs);
    throw InputError(spec.axes.empty() ? InputLocation{file_name, 1, 1} : spec.axes.back().where, "axes",
                     std::string("the sweep has ") + count + " runs (" + factors + "); at most " +
                         std::to_string(kMaxSweepRuns) + " (our choice): split it into several sweeps");
  }
  if (spec.axes.empty() && spec.seeds == 1) {
    const toml::node* n = root.get("axes");
    throw InputError(n != nullptr ? rd.at(*n) : InputLocation{file_name, 1, 1}, "axes",
                     "nothing to sweep: give at least one axis or seeds > 1");
  }

  if (const toml::node* n = root.get("paired")) {
    const auto* a = n->as_array();
    if (a == nullptr) rd.fail(*n, "paired", "must be a list of axis keys, got " + config::type_name(*n));
    spec.paired_given = true;
    for (const auto& v : *a) {
      const auto s = v.value_exact<std::string>();
      if (!s) rd.fail(v, "paired", "must be a list of axis keys (strings)");
      if (std::none_of(spec.axes.begin(), spec.axes.end(), [&](const SweepAxis& x) { return x.key == *s; }))
        rd.fail(v, "paired", "'" + *s + "' is not an axis");
      if (*s == "seed") rd.fail(v, "paired", "the seed axis cannot be paired");
      spec.paired.push_back(*s);
    }
  } else {
    for (const auto& a : spec.axes)
      if (a.key == "learner.algorithms" || a.key == "learner.algorithm") spec.paired.push_back(a.key);
  }
  return spec;
}

SweepSpec read_sweep_file(const std::filesystem::path& file) {
  const std::string text = read_file(file);
  return read_sweep_text(text, file.string(), file.parent_path());
}

}  // namespace satsim::runner
