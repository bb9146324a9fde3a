#include "config/toml_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <sstream>

#include "core/did_you_mean.h"

namespace satsim::config {
namespace {

constexpr const char* kCommandLine = "<command line>";

std::string format_number(double v) {
  std::ostringstream ss;
  ss.precision(12);
  ss << v;
  return ss.str();
}


// Parses the text of an override as a TOML value; bare words are taken as strings
// so that --set learner.algorithm=softmax works without shell-quoted quotes.
toml::table parse_override_value(const Override& o) {
  try {
    return toml::parse("v = " + o.value_text);
  } catch (const toml::parse_error&) {
    toml::table t;
    t.insert("v", o.value_text);
    return t;
  }
}

// Where check_toml_nesting found a level too many.
struct TooDeep {
  int line = 0, column = 0;
  int depth = 0;
  std::string key;  // the key or table header there (for a bracket: the last key), shortened
};

// A forward-only scan of TOML text that counts nesting levels without parsing values and
// without recursion (it is what guards the recursive parser). It knows strings, comments,
// table headers, keys, arrays and inline tables; every other character is part of a scalar.
class NestingScanner {
 public:
  explicit NestingScanner(std::string_view text) : t_(text) {}

  std::optional<TooDeep> scan() {
    while (i_ < t_.size()) {
      const char c = t_[i_];
      if (c == ' ' || c == '\t' || c == '\r') {
        advance();
      } else if (c == '\n') {
        advance();
        if (stack_.empty()) {  // a key/value pair ends with its line
          key_mode_ = true;
          base_ = header_;
        }
      } else if (c == '#') {
        while (i_ < t_.size() && t_[i_] != '\n') advance();
      } else if (key_mode_) {
        if (auto deep = key_step(c)) return deep;
      } else if (auto deep = value_step(c)) {
        return deep;
      }
    }
    return std::nullopt;
  }

 private:
  struct Frame {
    bool table;  // an inline table, else an array
    int depth;   // the level of the value the bracket opens
    int base;    // base_ outside it
  };

  void advance() {
    if (t_[i_] == '\n') {
      ++line_;
      column_ = 1;
    } else if ((static_cast<unsigned char>(t_[i_]) & 0xC0) != 0x80) {
      ++column_;  // columns count code points, as the parser's do
    }
    ++i_;
  }
  char peek(std::size_t k = 0) const { return i_ + k < t_.size() ? t_[i_ + k] : '\0'; }

  void skip_blanks() {
    while (peek() == ' ' || peek() == '\t') advance();
  }

  // At a quote: past the string (single- or multi-line, basic or literal). An unterminated
  // single-line string ends at its line.
  void skip_string() {
    const char q = peek();
    const bool basic = q == '"';
    if (peek(1) == q && peek(2) == q) {
      for (int k = 0; k < 3; ++k) advance();
      while (i_ < t_.size()) {
        if (basic && peek() == '\\' && i_ + 1 < t_.size()) {
          advance();
          advance();
        } else if (peek() == q && peek(1) == q && peek(2) == q) {
          for (int k = 0; k < 3; ++k) advance();
          for (int k = 0; k < 2 && peek() == q; ++k) advance();  // """a""""" ends in two quotes of content
          return;
        } else {
          advance();
        }
      }
      return;
    }
    advance();
    while (i_ < t_.size() && peek() != '\n') {
      if (basic && peek() == '\\' && i_ + 1 < t_.size() && peek(1) != '\n') {
        advance();
        advance();
      } else if (peek() == q) {
        advance();
        return;
      } else {
        advance();
      }
    }
  }

  static bool bare_key_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    return std::isalnum(u) != 0 || c == '_' || c == '-' || u >= 0x80;
  }

  // Past a (dotted) key; returns its number of parts (0: no key here).
  int scan_key() {
    int parts = 0;
    while (true) {
      skip_blanks();
      if (peek() == '"' || peek() == '\'') {
        skip_string();
      } else if (bare_key_char(peek())) {
        while (bare_key_char(peek())) advance();
      } else {
        return parts;
      }
      ++parts;
      skip_blanks();
      if (peek() != '.') return parts;
      advance();
    }
  }

  // The key text from `begin` to here, without blanks at its end and shortened to 40 bytes.
  std::string key_since(std::size_t begin) const {
    std::string key(t_.substr(begin, i_ - begin));
    while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.pop_back();
    if (key.size() > 40) {
      std::size_t cut = 40;
      while (cut > 0 && (static_cast<unsigned char>(key[cut]) & 0xC0) == 0x80) --cut;  // not inside a character
      while (cut > 0 && (key[cut - 1] == '.' || key[cut - 1] == ' ' || key[cut - 1] == '\t')) --cut;
      key = key.substr(0, cut) + "...";
    }
    return key;
  }

  std::optional<TooDeep> key_step(char c) {
    const int line = line_, column = column_;
    const std::size_t begin = i_;
    if (stack_.empty() && c == '[') {  // [table] or [[array of tables]]: one level per part
      advance();
      const bool array = peek() == '[';
      if (array) advance();
      skip_blanks();
      const std::size_t name = i_;
      header_ = scan_key() + (array ? 1 : 0);
      base_ = header_;
      if (header_ > kMaxTomlDepth) return TooDeep{line, column, header_, key_since(name)};
      while (peek() == ']') advance();
      return std::nullopt;
    }
    if (!stack_.empty() && stack_.back().table && c == '}') return value_step(c);  // {} or a trailing comma
    const int parts = scan_key();
    if (parts == 0) {  // not a key: the parser will say what it is
      key_mode_ = false;
      value_depth_ = base_;
      advance();
      return std::nullopt;
    }
    value_depth_ = base_ + parts;
    key_ = key_since(begin);
    if (value_depth_ > kMaxTomlDepth) return TooDeep{line, column, value_depth_, key_};
    skip_blanks();
    if (peek() == '=') advance();
    key_mode_ = false;
    return std::nullopt;
  }

  std::optional<TooDeep> value_step(char c) {
    const int line = line_, column = column_;
    if (c == '"' || c == '\'') {
      skip_string();
      return std::nullopt;
    }
    advance();
    if (c == '[') {  // an array's elements are one level below it
      stack_.push_back({false, value_depth_, base_});
      ++value_depth_;
      if (value_depth_ > kMaxTomlDepth) return TooDeep{line, column, value_depth_, key_};
    } else if (c == '{') {  // an inline table's keys count as dotted-key parts
      stack_.push_back({true, value_depth_, base_});
      base_ = value_depth_;
      key_mode_ = true;
    } else if ((c == ']' || c == '}') && !stack_.empty() && stack_.back().table == (c == '}')) {
      value_depth_ = stack_.back().depth;
      base_ = stack_.back().base;
      stack_.pop_back();
      key_mode_ = false;
    } else if (c == ',' && !stack_.empty()) {
      if (stack_.back().table)
        key_mode_ = true;
      else
        value_depth_ = stack_.back().depth + 1;
    }
    return std::nullopt;
  }

  std::string_view t_;
  std::size_t i_ = 0;
  int line_ = 1, column_ = 1;
  std::vector<Frame> stack_;
  int header_ = 0;       // parts of the last table header
  int base_ = 0;         // the level a key starts from here
  int value_depth_ = 0;  // the level of the next value
  bool key_mode_ = true;
  std::string key_;      // the last key, for messages
};

std::string too_deep_message(const TooDeep& d) {
  return "nested " + std::to_string(d.depth) + " levels deep; at most " + std::to_string(kMaxTomlDepth) +
         " are allowed (each table-header part, dotted-key part and array is a level)";
}

}  // namespace

std::string range_text(const Range& r) {
  const bool has_min = r.min > -1e299, has_max = r.max < 1e299;
  if (has_min && has_max)
    return std::string(r.min_open ? "(" : "[") + format_number(r.min) + ", " + format_number(r.max) +
           (r.max_open ? ")" : "]");
  if (has_min) return std::string(r.min_open ? "> " : ">= ") + format_number(r.min);
  if (!has_max) return "any";
  return std::string(r.max_open ? "< " : "<= ") + format_number(r.max);
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

std::string toml_basic_string(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

Override parse_override(std::string_view text) {
  const auto eq = text.find('=');
  if (eq == std::string_view::npos)
    throw InputError({kCommandLine, 0, 0}, "--set", "expected key.path=value, got '" + std::string(text) + "'");
  Override o{std::string(text.substr(0, eq)), std::string(text.substr(eq + 1))};
  if (o.key_path.empty() || o.key_path.front() == '.' || o.key_path.back() == '.' ||
      o.key_path.find("..") != std::string::npos)
    throw InputError({kCommandLine, 0, 0}, "--set", "bad key path '" + o.key_path + "'");
  // A value is one TOML value on one line: after a newline the rest would be read as
  // more keys (or silently dropped), never as part of this value.
  if (text.find_first_of("\n\r") != std::string_view::npos)
    throw InputError({kCommandLine, 0, 0}, "--set",
                     "the value of " + o.key_path + " must be one line, got " + toml_basic_string(o.value_text));
  if (const auto deep = NestingScanner(o.key_path + " = " + o.value_text).scan())
    throw InputError({kCommandLine, 0, 0}, "--set", too_deep_message(*deep));
  return o;
}

void check_toml_nesting(std::string_view text, const std::string& file) {
  if (const auto deep = NestingScanner(text).scan())
    throw InputError({file, deep->line, deep->column}, deep->key, too_deep_message(*deep));
}

toml::table parse_toml(std::string_view text, const std::string& file) {
  check_toml_nesting(text, file);
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError({file, static_cast<int>(b.line), static_cast<int>(b.column)}, "",
                     std::string(e.description()));
  }
}

Document parse_document(std::string_view text, const std::string& file, const std::vector<Override>& overrides) {
  Document doc;
  doc.file = file;
  doc.root = parse_toml(text, file);
  for (const Override& o : overrides) {
    toml::table* table = &doc.root;
    std::string walked;
    std::string_view rest = o.key_path;
    while (true) {
      const auto dot = rest.find('.');
      const std::string part(rest.substr(0, dot));
      if (dot == std::string_view::npos) {
        toml::table value = parse_override_value(o);
        table->insert_or_assign(part, std::move(*value.get("v")));
        break;
      }
      walked += (walked.empty() ? "" : ".") + part;
      toml::node* child = table->get(part);
      if (child == nullptr) {  // a table the override creates is located at the command line too
        table->insert(part, toml::table{});
        child = table->get(part);
        doc.overridden_keys.insert(walked);
      }
      if (!child->is_table())
        throw InputError({kCommandLine, 0, 0}, walked, "--set " + o.key_path + ": '" + walked + "' is " +
                                                           type_name(*child) + ", not a table");
      table = child->as_table();
      rest = rest.substr(dot + 1);
    }
    doc.overridden_keys.insert(o.key_path);
  }
  return doc;
}

Section::Section(const Document& doc, const toml::table& table, std::string path)
    : doc_(&doc), table_(&table), path_(std::move(path)) {}

Section root_section(const Document& doc) { return Section(doc, doc.root, ""); }

std::string Section::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool Section::has(std::string_view key) const { return table_->get(key) != nullptr; }

bool Section::is_string(std::string_view key) const {
  const toml::node* n = table_->get(key);
  return n != nullptr && n->is_string();
}

const toml::node* Section::lookup(std::string_view key) {
  used_.insert(std::string(key));
  return table_->get(key);
}

InputLocation Section::location_of(std::string_view key) const {
  const std::string full = key_path(key);
  if (doc_->overridden_keys.count(full) != 0) return {kCommandLine, 0, 0};
  const toml::node* n = table_->get(key);
  const toml::source_region& src = n != nullptr ? n->source() : table_->source();
  return {doc_->file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

void Section::fail(std::string_view key, const std::string& message) const {
  throw InputError(location_of(key), key_path(key), message);
}

void Section::fail_in_text(std::string_view key, int text_line, int text_column, const std::string& message) const {
  const toml::node* n = table_->get(key);
  const auto text = n != nullptr ? n->value_exact<std::string>() : std::nullopt;
  const InputLocation at = location_of(key);
  if (text && at.line > 0 && text_line > 0) {
    // A multi-line string spans end - begin newlines of the file: the value's own, plus
    // one when a newline right after the opening quotes was trimmed (TOML). Anything
    // else (escaped newlines, "\n" escapes) breaks the line-for-line mapping.
    const auto& src = n->source();
    const auto value_newlines = static_cast<long>(std::count(text->begin(), text->end(), '\n'));
    const long trimmed = static_cast<long>(src.end.line) - static_cast<long>(src.begin.line) - value_newlines;
    if (src.end.line > src.begin.line && (trimmed == 0 || trimmed == 1)) {
      const int line = at.line + static_cast<int>(trimmed) + text_line - 1;
      int column = text_column;
      if (column > 0 && text_line == 1 && trimmed == 0) column += at.column + 2;  // after the three quotes
      throw InputError({at.file, line, column}, key_path(key), message);
    }
  }
  const std::string place = text_line <= 0 || !text || text->empty() ? std::string()
                            : "line " + std::to_string(text_line) +
                                  (text_column > 0 ? ", column " + std::to_string(text_column) : std::string()) +
                                  " of the text: ";
  throw InputError(at, key_path(key), place + message);
}

void Section::fail_here(const std::string& message) const {
  if (doc_->overridden_keys.count(path_) != 0) throw InputError({kCommandLine, 0, 0}, path_, message);
  const toml::source_region& src = table_->source();
  throw InputError({doc_->file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)},
                   path_, message);
}

double Section::checked(std::string_view key, double value, Range range) const {
  if (!std::isfinite(value)) fail(key, "must be a finite number, got " + format_number(value));
  const bool low = range.min_open ? !(value > range.min) : !(value >= range.min);
  const bool high = range.max_open ? !(value < range.max) : !(value <= range.max);
  if (low || high) {  // "must be in [0, 1]" as for integers, or "must be >= 0"
    const std::string text = range_text(range);
    fail(key, "must be " + std::string(text[0] == '[' || text[0] == '(' ? "in " : "") + text + ", got " +
                  format_number(value));
  }
  return value;
}

double Section::number(std::string_view key, double fallback, Range range) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  if (auto i = n->value_exact<std::int64_t>()) return checked(key, static_cast<double>(*i), range);
  if (auto d = n->value_exact<double>()) return checked(key, *d, range);
  fail(key, "must be a number, got " + type_name(*n));
}

std::int64_t Section::integer(std::string_view key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  const auto i = n->value_exact<std::int64_t>();
  if (!i) fail(key, "must be an integer, got " + type_name(*n));
  if (*i < min || *i > max)
    fail(key, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + std::to_string(*i));
  return *i;
}

std::uint64_t Section::seed(std::string_view key, std::uint64_t fallback) {
  return static_cast<std::uint64_t>(
      integer(key, static_cast<std::int64_t>(fallback), 0, std::numeric_limits<std::int64_t>::max()));
}

bool Section::boolean(std::string_view key, bool fallback) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  const auto b = n->value_exact<bool>();
  if (!b) fail(key, "must be true or false, got " + type_name(*n));
  return *b;
}

std::string Section::text(std::string_view key, std::string fallback) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  const auto s = n->value_exact<std::string>();
  if (!s) fail(key, "must be a string, got " + type_name(*n));
  return *s;
}

std::string Section::choice(std::string_view key, std::string fallback, const std::vector<std::string>& allowed) {
  std::string v = text(key, std::move(fallback));
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "must be one of " + list + ", got '" + v + "'");
}

std::vector<std::string> Section::text_list(std::string_view key, std::vector<std::string> fallback) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  if (auto s = n->value_exact<std::string>()) return {*s};  // a single string is a list of one
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, "must be a string or an array of strings, got " + type_name(*n));
  std::vector<std::string> out;
  for (const toml::node& e : *a) {
    const auto s = e.value_exact<std::string>();
    if (!s) fail(key, "must be an array of strings, found " + type_name(e));
    out.push_back(*s);
  }
  if (out.empty()) fail(key, "must not be empty");
  return out;
}

std::vector<double> Section::number_list(std::string_view key, std::vector<double> fallback, Range range) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return fallback;
  const toml::array* a = n->as_array();
  if (a == nullptr) fail(key, "must be an array of numbers, got " + type_name(*n));
  std::vector<double> out;
  for (const toml::node& e : *a) {
    if (auto i = e.value_exact<std::int64_t>()) out.push_back(checked(key, static_cast<double>(*i), range));
    else if (auto d = e.value_exact<double>()) out.push_back(checked(key, *d, range));
    else fail(key, "must be an array of numbers, found " + type_name(e));
  }
  return out;
}

std::optional<Section> Section::section(std::string_view key) {
  const toml::node* n = lookup(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_table()) fail(key, "must be a table, got " + type_name(*n));
  return Section(*doc_, *n->as_table(), key_path(key));
}

void Section::finish() const {
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (used_.count(key) != 0) continue;
    const std::vector<std::string> known(used_.begin(), used_.end());  // every key this section asked for
    fail(key, "unknown key" + did_you_mean(key, known));
  }
}

}  // namespace satsim::config
