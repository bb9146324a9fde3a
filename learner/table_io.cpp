#include "learner/table_io.h"

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.h"
#include "core/input_error.h"
#include "core/number_text.h"

namespace satsim::learner {
namespace {

// Concatenation by append: g++ 12 reports a false -Wrestrict on "literal" + std::string.
std::string cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out.append(part);
  return out;
}

// The LearnerParams fields in file order, with accessors shared by writer and reader.
struct ParamField {
  const char* key;
  double LearnerParams::*member;
};
double& alpha_constant(LearnerParams& p) { return p.alpha.constant_alpha; }
constexpr ParamField kDoubleFieldsAfterAlpha[] = {
    {"tremble_H", &LearnerParams::tremble_H},
    {"tremble_decay", &LearnerParams::tremble_decay},
    {"caution_q", &LearnerParams::caution_q},
    {"greedy_probability", &LearnerParams::greedy_probability},
    {"temperature", &LearnerParams::temperature},
    {"epsilon", &LearnerParams::epsilon},
    {"initial_value", &LearnerParams::initial_value},
    {"q_initial_value", &LearnerParams::q_initial_value},
};

std::string_view alpha_kind_name(AlphaSchedule::Kind k) {
  return k == AlphaSchedule::Kind::Constant ? "constant" : "paper_decay";
}

std::string in_quotes(std::string_view text) { return cat({"'", text, "'"}); }

// One whitespace-separated token with its 1-based column.
struct Token {
  std::string_view text;
  int column = 0;
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : file_(file) {
    std::size_t start = 0;
    while (start < text.size()) {
      std::size_t end = text.find('\n', start);
      if (end == std::string_view::npos) end = text.size();
      std::string_view line = text.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      lines_.push_back(line);
      start = end + 1;
    }
  }

  [[noreturn]] void fail(int line, int column, const std::string& key, const std::string& message) const {
    throw InputError({file_, line, column}, key, message);
  }

  // Tokens of the next line; fails with `key` and `expected` at end of file.
  std::vector<Token> next_line(const std::string& key, const std::string& expected) {
    if (index_ >= lines_.size()) fail(static_cast<int>(index_) + 1, 0, key, cat({"expected ", expected, ", found end of file"}));
    const std::string_view line = lines_[index_++];
    std::vector<Token> tokens;
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
      const std::size_t begin = i;
      while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
      if (i > begin) tokens.push_back({line.substr(begin, i - begin), static_cast<int>(begin) + 1});
    }
    return tokens;
  }

  int line_number() const { return static_cast<int>(index_); }  // of the line last read

  // Fails unless only blank lines remain.
  void expect_end() const {
    for (std::size_t i = index_; i < lines_.size(); ++i)
      if (lines_[i].find_first_not_of(" \t") != std::string_view::npos)
        fail(static_cast<int>(i) + 1, 1, "", "unexpected text after the last row");
  }

  // "key value" line; returns the value token.
  Token key_value(const std::string& key) {
    const auto tokens = next_line(key, cat({"'", key, " <value>'"}));
    const int line = line_number();
    if (tokens.empty() || tokens[0].text != key)
      fail(line, tokens.empty() ? 1 : tokens[0].column, key,
           cat({"expected key '", key, "', found ", tokens.empty() ? "an empty line" : in_quotes(tokens[0].text)}));
    if (tokens.size() < 2) fail(line, tokens[0].column, key, "missing value");
    if (tokens.size() > 2) fail(line, tokens[2].column, key, "unexpected text after the value");
    return tokens[1];
  }

  double number(const Token& t, const std::string& key) const {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size())
      fail(line_number(), t.column, key, cat({in_quotes(t.text), " is not a number"}));
    if (!std::isfinite(v)) fail(line_number(), t.column, key, cat({"value must be finite, found ", in_quotes(t.text)}));
    return v;
  }

  std::uint64_t integer(const Token& t, const std::string& key) const {
    std::uint64_t v = 0;
    const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    if (ec != std::errc() || ptr != t.text.data() + t.text.size())
      fail(line_number(), t.column, key, cat({in_quotes(t.text), " is not a non-negative integer"}));
    return v;
  }

 private:
  const std::string& file_;
  std::vector<std::string_view> lines_;
  std::size_t index_ = 0;
};

void append_rows(std::string& out, char name, std::uint32_t num_states, std::uint32_t num_actions,
                 std::span<const double> values) {
  for (std::uint32_t s = 0; s < num_states; ++s) {
    out += name;
    out += ' ';
    out += std::to_string(s);
    for (std::uint32_t a = 0; a < num_actions; ++a)
      out += ' ' + significant_number(values[static_cast<std::size_t>(s) * num_actions + a], 17);
    out += '\n';
  }
}

// Reads num_states rows into a vector that grows with the rows actually present, so a
// file declaring absurdly many states fails at its end instead of allocating up front.
std::vector<double> read_rows(Reader& in, char name, std::uint32_t num_states, std::uint32_t num_actions,
                              bool non_negative) {
  std::vector<double> values;
  const std::string key(1, name);
  for (std::uint32_t s = 0; s < num_states; ++s) {
    const std::string expected = cat({"row '", key, " ", std::to_string(s), "'"});
    const auto tokens = in.next_line(key, expected);
    const int line = in.line_number();
    if (tokens.size() < 2 || tokens[0].text != key || tokens[1].text != std::to_string(s))
      in.fail(line, tokens.empty() ? 1 : tokens[0].column, key, cat({"expected ", expected}));
    if (tokens.size() != num_actions + 2u)
      in.fail(line, tokens.back().column, key,
              cat({"row ", std::to_string(s), ": expected ", std::to_string(num_actions), " values, found ",
                   std::to_string(tokens.size() - 2)}));
    for (std::uint32_t a = 0; a < num_actions; ++a) {
      const Token& t = tokens[a + 2u];
      const double v = in.number(t, key);
      if (non_negative && v < 0.0) in.fail(line, t.column, key, cat({"value must be >= 0, found ", in_quotes(t.text)}));
      values.push_back(v);
    }
  }
  return values;
}

}  // namespace

std::string format_tables(const TableFileHeader& header, const Tables& tables) {
  if (tables.kind() != table_kind(header.algorithm))
    throw std::invalid_argument(cat({"format_tables: tables do not match algorithm ", algorithm_name(header.algorithm)}));
  const LearnerParams& p = header.params;
  std::string out;
  auto line = [&out](std::string_view key, std::string_view value) { out.append(cat({key, " ", value, "\n"})); };
  line(kTableMagic, std::to_string(kTableFormatVersion));
  line("algorithm", algorithm_name(header.algorithm));
  line("states", std::to_string(tables.num_states()));
  line("actions", std::to_string(tables.num_actions()));
  line("gamma", significant_number(p.gamma, 17));
  line("alpha_kind", alpha_kind_name(p.alpha.kind));
  line("alpha_constant", significant_number(p.alpha.constant_alpha, 17));
  for (const auto& f : kDoubleFieldsAfterAlpha) line(f.key, significant_number(p.*f.member, 17));
  line("seed", std::to_string(header.seed));
  line("epochs_trained", std::to_string(header.epochs_trained));
  if (tables.kind() == TableKind::GainLoss) {
    append_rows(out, 'G', tables.num_states(), tables.num_actions(), tables.g_values());
    append_rows(out, 'L', tables.num_states(), tables.num_actions(), tables.l_values());
  } else {
    append_rows(out, 'Q', tables.num_states(), tables.num_actions(), tables.q_values());
  }
  return out;
}

TableFile parse_tables(std::string_view text, const std::string& file_name) {
  Reader in(text, file_name);
  const std::string magic_line = cat({kTableMagic, " ", std::to_string(kTableFormatVersion)});
  {
    const auto tokens = in.next_line("magic", in_quotes(magic_line));
    if (tokens.empty() || tokens[0].text != kTableMagic)
      in.fail(1, 1, "magic", cat({"not a satsim table file (expected ", in_quotes(magic_line), " on the first line)"}));
    if (tokens.size() != 2) in.fail(1, tokens[0].column, "version", cat({"expected ", in_quotes(magic_line)}));
    if (tokens[1].text != std::to_string(kTableFormatVersion))
      in.fail(1, tokens[1].column, "version",
              cat({"unsupported version ", in_quotes(tokens[1].text), " (this build reads ",
                   std::to_string(kTableFormatVersion), ")"}));
  }
  TableFile file;
  TableFileHeader& h = file.header;
  {
    const Token t = in.key_value("algorithm");
    const auto algorithm = parse_algorithm(t.text);
    if (!algorithm)
      in.fail(in.line_number(), t.column, "algorithm", cat({"unknown algorithm ", in_quotes(t.text)}));
    h.algorithm = *algorithm;
  }
  const Token states_token = in.key_value("states");
  const std::uint64_t num_states = in.integer(states_token, "states");
  if (num_states == 0 || num_states > 0xFFFFFFFFull)
    in.fail(in.line_number(), states_token.column, "states", "must be in [1, 4294967295]");
  const Token actions_token = in.key_value("actions");
  const std::uint64_t num_actions = in.integer(actions_token, "actions");
  if (num_actions == 0 || num_actions > kMaxActions)
    in.fail(in.line_number(), actions_token.column, "actions", cat({"must be in [1, ", std::to_string(kMaxActions), "]"}));

  std::map<std::string, int> line_of;  // for range errors found after all params are read
  auto read_double = [&](const std::string& key) {
    const Token t = in.key_value(key);
    line_of[key] = in.line_number();
    return in.number(t, key);
  };
  LearnerParams& p = h.params;
  p.gamma = read_double("gamma");
  {
    const Token t = in.key_value("alpha_kind");
    if (t.text == "paper_decay") p.alpha.kind = AlphaSchedule::Kind::PaperDecay;
    else if (t.text == "constant") p.alpha.kind = AlphaSchedule::Kind::Constant;
    else in.fail(in.line_number(), t.column, "alpha_kind",
                 cat({"expected 'paper_decay' or 'constant', found ", in_quotes(t.text)}));
  }
  alpha_constant(p) = read_double("alpha_constant");
  for (const auto& f : kDoubleFieldsAfterAlpha) p.*f.member = read_double(f.key);
  if (const auto problem = check_params(p)) in.fail(line_of.at(problem->key), 0, problem->key, problem->message);
  h.seed = in.integer(in.key_value("seed"), "seed");
  h.epochs_trained = in.integer(in.key_value("epochs_trained"), "epochs_trained");

  const auto ns = static_cast<std::uint32_t>(num_states);
  const auto na = static_cast<std::uint32_t>(num_actions);
  const TableKind kind = table_kind(h.algorithm);
  std::vector<double> first, second;
  if (kind == TableKind::GainLoss) {
    first = read_rows(in, 'G', ns, na, true);
    second = read_rows(in, 'L', ns, na, true);
  } else {
    first = read_rows(in, 'Q', ns, na, false);
  }
  in.expect_end();
  file.tables = Tables(ns, na, kind, 0.0);
  if (kind == TableKind::GainLoss) {
    std::copy(first.begin(), first.end(), file.tables.g_values().begin());
    std::copy(second.begin(), second.end(), file.tables.l_values().begin());
  } else {
    std::copy(first.begin(), first.end(), file.tables.q_values().begin());
  }
  return file;
}

void save_tables(const std::filesystem::path& path, const TableFileHeader& header, const Tables& tables) {
  write_file_atomic(path, format_tables(header, tables));
}

TableFile load_tables(const std::filesystem::path& path) { return parse_tables(read_file(path), path.string()); }

}  // namespace satsim::learner
