#pragma once
// CSV as satsim reads and writes it (logs, traces, a sweep's results): RFC 4180. A field
// in double quotes may hold commas, doubled quotes ("" for ") and line ends; records end
// at LF or CRLF; a last line without its line end is a record too. Malformed text (an
// unterminated quote, text after a closing quote, too many fields) is an InputError
// "file:line:col: message" at the offending byte. What a record must hold (its field count,
// its numbers) is the caller's to check, with the caller's messages.

#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace satsim {

// The most fields a record may have: a line of commas would otherwise become millions of
// empty strings, each far larger than its byte of input (our choice; satsim writes 24 at most).
inline constexpr std::size_t kMaxCsvFields = 1024;

struct CsvOptions {
  // Spaces and tabs around an unquoted field are not part of it, nor a carriage return at
  // its end (the hand-written traces have always been read so).
  bool trim_blanks = false;
  // Lines that are blank or whose first non-blank byte is '#' are skipped, not records.
  bool skip_comments = false;
};

struct CsvField {
  std::string text;     // without its quotes, "" undoubled
  int line = 0;         // 1-based line where the field starts
  int column = 0;       // 1-based byte column where it starts (after the comma), blanks included
  int text_column = 0;  // the column of its first byte after leading blanks (its quote if quoted)
  bool quoted = false;
};

struct CsvRecord {
  std::vector<CsvField> fields;
  int line = 0;           // 1-based line where the record starts
  int end_column = 0;     // the column just past its last byte on its last line, line end excluded
  std::string_view text;  // its bytes as in the input, line end excluded (for messages)

  std::size_t size() const { return fields.size(); }
  const std::string& operator[](std::size_t i) const { return fields[i].text; }
  // Whether the fields are exactly `names` (a header row).
  bool equals(std::initializer_list<std::string_view> names) const;
};

class CsvReader {
 public:
  // `file` names the text in errors; the text must outlive the reader and its records.
  CsvReader(std::string_view text, std::string file, CsvOptions options = {});

  // Reads the next record into `record` (reusing its storage), or returns false at the end.
  // Throws InputError on malformed text.
  bool next(CsvRecord& record);

  // Whether the text ends where the last record read ends (its line end included).
  bool at_end() const { return pos_ >= text_.size(); }
  // Lines begun so far, skipped ones included: after the end, the lines of the text.
  int lines_read() const { return line_; }
  const std::string& file() const { return file_; }

 private:
  void read_quoted(CsvField& field);
  [[noreturn]] void fail(int line, int column, const std::string& message) const;
  int column_at(std::size_t pos) const { return static_cast<int>(pos - line_start_) + 1; }
  bool skippable_line() const;
  void skip_line();

  std::string_view text_;
  std::string file_;
  CsvOptions options_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;  // offset of the current line's first byte
  int line_ = 0;
};

// Throws InputError "file:line:1: expected N columns, found M" unless `record` has `columns` fields.
void require_csv_columns(const CsvRecord& record, std::size_t columns, const std::string& file);

// A field as written: as it is, or in double quotes (inner quotes doubled) when it holds a
// comma, a quote, a line feed or a carriage return.
std::string csv_field(std::string_view text);

}  // namespace satsim
