#include "core/csv.h"

#include "core/input_error.h"

namespace satsim {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t'; }

// The length of the line end at `pos`: "\n", "\r\n", or a "\r" that ends the text; else 0.
std::size_t line_end_length(std::string_view text, std::size_t pos) {
  if (pos >= text.size()) return 0;
  if (text[pos] == '\n') return 1;
  if (text[pos] == '\r' && (pos + 1 == text.size() || text[pos + 1] == '\n')) return pos + 1 == text.size() ? 1 : 2;
  return 0;
}

}  // namespace

bool CsvRecord::equals(std::initializer_list<std::string_view> names) const {
  if (names.size() != fields.size()) return false;
  std::size_t i = 0;
  for (const std::string_view name : names)
    if (fields[i++].text != name) return false;
  return true;
}

CsvReader::CsvReader(std::string_view text, std::string file, CsvOptions options)
    : text_(text), file_(std::move(file)), options_(options) {}

void CsvReader::fail(int line, int column, const std::string& message) const {
  throw InputError({file_, line, column}, "", message);
}

bool CsvReader::skippable_line() const {
  std::size_t p = pos_;
  while (p < text_.size() && is_blank(text_[p])) ++p;
  return p == text_.size() || text_[p] == '#' || line_end_length(text_, p) > 0;
}

void CsvReader::skip_line() {
  const std::size_t end = text_.find('\n', pos_);
  pos_ = end == std::string_view::npos ? text_.size() : end + 1;
}

void CsvReader::read_quoted(CsvField& field) {
  const int open_line = line_, open_column = column_at(pos_);
  ++pos_;
  while (true) {
    const std::size_t quote = text_.find('"', pos_);
    if (quote == std::string_view::npos) fail(open_line, open_column, "unterminated quoted field");
    // Line ends inside the quotes belong to the field; lines still count for messages.
    for (std::size_t p = pos_; p < quote; ++p)
      if (text_[p] == '\n') {
        ++line_;
        line_start_ = p + 1;
      }
    field.text.append(text_.substr(pos_, quote - pos_));
    pos_ = quote + 1;
    if (pos_ < text_.size() && text_[pos_] == '"') {
      field.text += '"';
      ++pos_;
      continue;
    }
    return;
  }
}

bool CsvReader::next(CsvRecord& record) {
  while (true) {
    if (pos_ >= text_.size()) return false;
    ++line_;
    line_start_ = pos_;
    if (!options_.skip_comments || !skippable_line()) break;
    skip_line();
  }
  record.line = line_;
  const std::size_t record_start = pos_;
  std::size_t used = 0;
  while (true) {
    if (used == kMaxCsvFields)
      fail(line_, column_at(pos_), "more than " + std::to_string(kMaxCsvFields) + " fields (our choice)");
    if (used == record.fields.size()) record.fields.emplace_back();
    CsvField& field = record.fields[used++];
    field.text.clear();
    field.line = line_;
    field.column = column_at(pos_);
    field.quoted = false;
    std::size_t p = pos_;
    if (options_.trim_blanks)
      while (p < text_.size() && is_blank(text_[p])) ++p;
    field.text_column = column_at(p);
    if (p < text_.size() && text_[p] == '"') {
      field.quoted = true;
      pos_ = p;
      read_quoted(field);
      if (options_.trim_blanks)
        while (pos_ < text_.size() && is_blank(text_[pos_])) ++pos_;
      if (pos_ < text_.size() && text_[pos_] != ',' && line_end_length(text_, pos_) == 0)
        fail(line_, column_at(pos_), "text after the closing quote of a field");
    } else {
      while (p < text_.size() && text_[p] != ',' && line_end_length(text_, p) == 0) ++p;
      std::string_view body = text_.substr(pos_, p - pos_);
      if (options_.trim_blanks) {
        while (!body.empty() && is_blank(body.front())) body.remove_prefix(1);
        while (!body.empty() && (is_blank(body.back()) || body.back() == '\r')) body.remove_suffix(1);
      }
      field.text.assign(body);
      pos_ = p;
    }
    if (pos_ < text_.size() && text_[pos_] == ',') {
      ++pos_;
      continue;
    }
    record.end_column = column_at(pos_);
    record.text = text_.substr(record_start, pos_ - record_start);
    pos_ += line_end_length(text_, pos_);
    break;
  }
  record.fields.resize(used);
  return true;
}

void require_csv_columns(const CsvRecord& record, std::size_t columns, const std::string& file) {
  if (record.size() != columns)
    throw InputError({file, record.line, 1}, "",
                     "expected " + std::to_string(columns) + " columns, found " + std::to_string(record.size()));
}

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\n\r") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string_view("\"\"") : std::string_view(&c, 1);
  return out + "\"";
}

}  // namespace satsim
