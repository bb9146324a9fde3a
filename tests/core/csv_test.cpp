#include "core/csv.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/input_error.h"

namespace satsim {
namespace {

// Every record of `text` as its field texts.
std::vector<std::vector<std::string>> records_of(std::string_view text, CsvOptions options = {}) {
  CsvReader reader(text, "t.csv", options);
  std::vector<std::vector<std::string>> out;
  CsvRecord r;
  while (reader.next(r)) {
    out.emplace_back();
    for (const auto& f : r.fields) out.back().push_back(f.text);
  }
  return out;
}

std::string error_of(std::string_view text, CsvOptions options = {}) {
  try {
    (void)records_of(text, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

using Rows = std::vector<std::vector<std::string>>;

TEST(Csv, PlainFields) {
  EXPECT_EQ(records_of("a,b,c\n1,2,3\n"), (Rows{{"a", "b", "c"}, {"1", "2", "3"}}));
}

TEST(Csv, QuotedCommaDoubledQuoteAndNewline) {
  EXPECT_EQ(records_of("\"x,y\",2\n"), (Rows{{"x,y", "2"}}));
  EXPECT_EQ(records_of("\"say \"\"hi\"\"\",\"\"\"\"\n"), (Rows{{"say \"hi\"", "\""}}));
  EXPECT_EQ(records_of("\"two\nlines\",b\nc,d\n"), (Rows{{"two\nlines", "b"}, {"c", "d"}}));
}

TEST(Csv, CrlfAndLfLineEnds) {
  EXPECT_EQ(records_of("a,b\r\n1,2\r\n"), (Rows{{"a", "b"}, {"1", "2"}}));
  EXPECT_EQ(records_of("a,\"b\"\r\n1,2\n"), (Rows{{"a", "b"}, {"1", "2"}}));
  // A carriage return inside a line is data, not a line end.
  EXPECT_EQ(records_of("a\rb,c\n"), (Rows{{"a\rb", "c"}}));
}

TEST(Csv, EmptyFields) {
  EXPECT_EQ(records_of(",,\n"), (Rows{{"", "", ""}}));
  EXPECT_EQ(records_of("\"\",x\n"), (Rows{{"", "x"}}));
  EXPECT_EQ(records_of("\n"), (Rows{{""}}));
}

TEST(Csv, TrailingNewlineOrNot) {
  EXPECT_EQ(records_of("a,b\n1,2"), (Rows{{"a", "b"}, {"1", "2"}}));
  EXPECT_EQ(records_of("a,b\n1,2\n"), (Rows{{"a", "b"}, {"1", "2"}}));
  EXPECT_EQ(records_of(""), Rows{});
  CsvReader reader("a\nb", "t.csv");
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_FALSE(reader.at_end());
  ASSERT_TRUE(reader.next(r));
  EXPECT_TRUE(reader.at_end());
  EXPECT_EQ(reader.lines_read(), 2);
}

TEST(Csv, LinesAndColumnsOfRecordsAndFields) {
  CsvReader reader("h1,h2\n\"a\nb\",cd\nx,  y\r\n", "t.csv");
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_TRUE(r.equals({"h1", "h2"}));
  EXPECT_FALSE(r.equals({"h1"}));
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.fields[1].line, 3);
  EXPECT_EQ(r.fields[1].column, 4);  // after `b",` on the record's second line
  EXPECT_TRUE(r.fields[0].quoted);
  EXPECT_EQ(r.end_column, 6);
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 4);
  EXPECT_EQ(r.fields[1].text, "  y");  // blanks are data unless trim_blanks
  EXPECT_EQ(r.text, "x,  y");          // the line end is not part of the record
  EXPECT_FALSE(reader.next(r));
  EXPECT_EQ(reader.lines_read(), 4);
}

TEST(Csv, TrimBlanksAndSkipComments) {
  const CsvOptions trace{.trim_blanks = true, .skip_comments = true};
  EXPECT_EQ(records_of("# a comment, with \"a quote\n 1 , 2\t\n\n   \n3,\" 4 \"\n", trace),
            (Rows{{"1", "2"}, {"3", " 4 "}}));
  CsvReader reader("#c\n  1,  2\n", "t.csv", trace);
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  EXPECT_EQ(r.line, 2);
  EXPECT_EQ(r.fields[1].column, 5);       // just after the comma
  EXPECT_EQ(r.fields[1].text_column, 7);  // its text, after the blanks
  EXPECT_EQ(r.fields[0].text_column, 3);
}

TEST(Csv, UnterminatedQuoteNamesFileAndLine) {
  EXPECT_EQ(error_of("a,b\n1,\"2\n3\n"), "t.csv:2:3: unterminated quoted field");
}

TEST(Csv, TextAfterClosingQuote) {
  EXPECT_EQ(error_of("\"a\"b,c\n"), "t.csv:1:4: text after the closing quote of a field");
}

TEST(Csv, TooManyFieldsIsRefused) {
  const std::string commas(kMaxCsvFields, ',');
  EXPECT_EQ(error_of("a\n" + commas + "\n"), "t.csv:2:1025: more than 1024 fields (our choice)");
  EXPECT_EQ(records_of(commas.substr(1)).front().size(), kMaxCsvFields);
}

TEST(Csv, WrongFieldCount) {
  CsvReader reader("a,b,c\n1,2\n", "t.csv");
  CsvRecord r;
  ASSERT_TRUE(reader.next(r));
  require_csv_columns(r, 3, reader.file());
  ASSERT_TRUE(reader.next(r));
  try {
    require_csv_columns(r, 3, reader.file());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:2:1: expected 3 columns, found 2");
  }
}

TEST(Csv, FieldWriterQuotesOnlyWhenNeeded) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(csv_field("cr\r"), "\"cr\r\"");
}

TEST(Csv, WrittenFieldsReadBack) {
  const std::vector<std::string> values = {"plain", "", "a,b", "\"", "say \"hi\"", "x\ny", "end\r", "\r\n", " pad "};
  std::string text;
  for (const auto& v : values) (text += text.empty() ? "" : ",") += csv_field(v);
  text += "\r\n";
  EXPECT_EQ(records_of(text), Rows{values});
}

}  // namespace
}  // namespace satsim
