#include "config/toml_reader.h"
#include "tests/support/input_error_of.h"

#include <gtest/gtest.h>

namespace satsim::config {
namespace {

std::string error_of(const std::function<void()>& f) { return test::input_error_of(f); }

TEST(TomlReader, ReadsTypedValuesWithDefaults) {
  const Document doc = parse_document("a = 1\nb = 2.5\nc = true\nd = \"x\"\n[t]\ne = [1, 2]\n", "f.toml");
  Section root = root_section(doc);
  EXPECT_EQ(root.number("a", 0), 1.0);  // an integer is a number
  EXPECT_EQ(root.number("b", 0), 2.5);
  EXPECT_EQ(root.boolean("c", false), true);
  EXPECT_EQ(root.text("d", ""), "x");
  EXPECT_EQ(root.number("absent", 7.0), 7.0);
  Section t = *root.section("t");
  EXPECT_EQ(t.number_list("e", {}), (std::vector<double>{1, 2}));
  t.finish();
  root.finish();
}

TEST(TomlReader, UnknownKeyNamesFileLineColumnAndPath) {
  const Document doc = parse_document("[learner]\ngamma = 0.9\ngama = 0.9\n", "s.toml");
  Section root = root_section(doc);
  Section l = *root.section("learner");
  (void)l.number("gamma", 0);
  EXPECT_EQ(error_of([&] { l.finish(); }), "s.toml:3:8: learner.gama: unknown key (did you mean 'gamma'?)");
}

TEST(TomlReader, WrongTypeAndRange) {
  const Document doc = parse_document("x = \"fast\"\ny = 1.5\nz = 2.5\n", "s.toml");
  Section root = root_section(doc);
  EXPECT_EQ(error_of([&] { root.number("x", 0); }), "s.toml:1:5: x: must be a number, got a string");
  EXPECT_EQ(error_of([&] { root.number("y", 0, closed(0, 1)); }), "s.toml:2:5: y: must be in [0, 1], got 1.5");
  EXPECT_EQ(error_of([&] { root.integer("z", 0, 0, 9); }), "s.toml:3:5: z: must be an integer, got a float");
}

TEST(TomlReader, NanAndInfinityAreRejected) {
  const Document doc = parse_document("x = nan\ny = -inf\n", "s.toml");
  Section root = root_section(doc);
  EXPECT_EQ(error_of([&] { root.number("x", 0); }), "s.toml:1:5: x: must be a finite number, got nan");
  EXPECT_EQ(error_of([&] { root.number("y", 0); }), "s.toml:2:5: y: must be a finite number, got -inf");
}

TEST(TomlReader, SyntaxErrorsAndDuplicateKeysCarryLineAndColumn) {
  EXPECT_EQ(error_of([] { parse_document("a = 1\na = 2\n", "d.toml"); }),
            "d.toml:2:5: Error while parsing key-value pair: cannot redefine existing integer 'a'");
  EXPECT_EQ(error_of([] { parse_document("[x]\n[x]\n", "d.toml"); }),
            "d.toml:2:1: Error while parsing table header: cannot redefine existing table 'x'");
  EXPECT_EQ(error_of([] { parse_document("a = \n", "e.toml"); }),
            "e.toml:1:5: Error while parsing key-value pair: expected value, saw '\\n'");
  EXPECT_EQ(error_of([] { parse_document("a = 99999999999999999999\n", "h.toml"); }),
            "h.toml:1:25: Error while parsing decimal integer: '99999999999999999999' is not representable in 64 bits");
}

TEST(TomlReader, OverridesReplaceAndAddValuesAndAreLocatedOnTheCommandLine) {
  const Document doc =
      parse_document("[learner]\ngamma = 0.9\n", "s.toml",
                     {parse_override("learner.gamma=0.99"), parse_override("learner.name=soft"),
                      parse_override("world.rc=2")});
  Section root = root_section(doc);
  Section l = *root.section("learner");
  EXPECT_EQ(l.number("gamma", 0), 0.99);
  EXPECT_EQ(l.text("name", ""), "soft");  // a bare word is a string
  Section w = *root.section("world");
  EXPECT_EQ(error_of([&] { w.number("rc", 0, closed(0, 1)); }), "<command line>: world.rc: must be in [0, 1], got 2");
}

TEST(TomlReader, TablesAnOverrideCreatesAreLocatedOnTheCommandLine) {
  // --set weather.rain=true makes a [weather] the file never had: its error must not
  // blame the file.
  const Document doc = parse_document("[learner]\ngamma = 0.9\n", "s.toml", {parse_override("weather.rain=true")});
  Section root = root_section(doc);
  (void)root.section("learner");
  EXPECT_EQ(error_of([&] { root.finish(); }), "<command line>: weather: unknown key");
  Section w = *root_section(doc).section("weather");
  EXPECT_EQ(error_of([&] { w.fail_here("is not used here"); }), "<command line>: weather: is not used here");
  const Document from_file = parse_document("[weather]\nrain = 1\n", "s.toml", {parse_override("weather.rain=true")});
  Section fw = *root_section(from_file).section("weather");
  EXPECT_EQ(error_of([&] { fw.fail_here("is not used here"); }), "s.toml:1:1: weather: is not used here");
}

TEST(TomlReader, BadOverrideText) {
  EXPECT_EQ(error_of([] { parse_override("learner.gamma"); }),
            "<command line>: --set: expected key.path=value, got 'learner.gamma'");
  EXPECT_EQ(error_of([] { parse_override(".x=1"); }), "<command line>: --set: bad key path '.x'");
  EXPECT_EQ(error_of([] { parse_document("a = 1\n", "s.toml", {parse_override("a.b=1")}); }),
            "<command line>: a: --set a.b: 'a' is an integer, not a table");
}


std::string repeated(const std::string& part, int n, const std::string& separator) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i == 0 ? "" : separator) + part;
  return out;
}

// 50 000 levels overflowed the stack inside the TOML parser (SIGSEGV); every deep shape is
// refused before parsing, at its line and column.
TEST(TomlReader, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep_key = "mode = \"gridworld\"\n" + repeated("a", 50000, ".") + " = 1\n";
  EXPECT_EQ(error_of([&] { parse_document(deep_key, "dk.toml"); }),
            "dk.toml:2:1: a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a...: nested 50000 levels deep; at most 64 are "
            "allowed (each table-header part, dotted-key part and array is a level)");
  const std::string deep_header = "x = 1\n  [" + repeated("b", 50000, " . ") + "]\ny = 2\n";
  EXPECT_EQ(error_of([&] { parse_document(deep_header, "th.toml"); }),
            "th.toml:2:3: b . b . b . b . b . b . b . b . b . b...: nested 50000 levels deep; at most 64 are "
            "allowed (each table-header part, dotted-key part and array is a level)");
  const std::string deep_array = "[t]\nx = " + std::string(100000, '[') + std::string(100000, ']') + "\n";
  EXPECT_EQ(error_of([&] { parse_document(deep_array, "a.toml"); }),
            "a.toml:2:67: x: nested 65 levels deep; at most 64 are allowed (each table-header part, dotted-key part "
            "and array is a level)");
  std::string deep_inline = "x = ";
  for (int i = 0; i < 20000; ++i) deep_inline += "{ k = ";
  deep_inline += "1" + std::string(20000, '}') + "\n";
  EXPECT_EQ(error_of([&] { parse_document(deep_inline, "i.toml"); }),
            "i.toml:1:385: k: nested 65 levels deep; at most 64 are allowed (each table-header part, dotted-key "
            "part and array is a level)");
  // Levels add up: header parts, then key parts, then arrays and inline tables.
  EXPECT_EQ(error_of([&] { parse_document("[" + repeated("h", 60, ".") + "]\nk.l.m = [[1]]\n", "sum.toml"); }),
            "sum.toml:2:10: k.l.m: nested 65 levels deep; at most 64 are allowed (each table-header part, dotted-key "
            "part and array is a level)");
  EXPECT_EQ(error_of([&] { parse_document("[[" + repeated("h", 64, ".") + "]]\n", "aot.toml"); }),
            "aot.toml:1:1: h.h.h.h.h.h.h.h.h.h.h.h.h.h.h.h.h.h.h.h...: nested 65 levels deep; at most 64 are allowed "
            "(each table-header part, dotted-key part and array is a level)");
}

TEST(TomlReader, NestingUpToTheLimitAndLookalikesParse) {
  // 64 levels exactly, in each shape.
  EXPECT_EQ(error_of([&] { parse_document(repeated("a", 64, ".") + " = 1\n", "ok.toml"); }), "no error");
  EXPECT_EQ(error_of([&] { parse_document("[" + repeated("a", 63, ".") + "]\nb = 1\n", "ok.toml"); }), "no error");
  EXPECT_EQ(error_of([&] { parse_document("x = " + std::string(63, '[') + std::string(63, ']') + "\n", "ok.toml"); }),
            "no error");
  // Dots and brackets inside strings, comments and numbers are no levels; nor are the
  // keys of one inline table (siblings), nor the elements of one array.
  const std::string tricky = "s = \"" + repeated("a", 100, ".") + "[[[{{{\"\n" + "l = '" + repeated("[", 100, "") +
                             "'\nm = \"\"\"\n" + repeated("b", 100, ".") + " = [[[[\n\"\"\"\n# " +
                             repeated("c", 100, ".") + " = 1\nf = 1.5\nd = 1979-05-27T07:32:00Z\n" +
                             "t = { " + repeated("k", 1, "") + " = 1, j = 2, q = { r = [1, [2], 3] } }\n" +
                             "a = [" + repeated("[1]", 100, ", ") + "]\n\"q.u.o.t.e.d\" = 1\n";
  EXPECT_EQ(error_of([&] { parse_document(tricky, "tricky.toml"); }), "no error");
}

TEST(TomlReader, OverridesAreOneLineAndBoundedToo) {
  EXPECT_EQ(error_of([] { parse_override("learner.gamma=0.9\n[extra]\nfoo=1"); }),
            "<command line>: --set: the value of learner.gamma must be one line, got "
            "\"0.9\\u000a[extra]\\u000afoo=1\"");
  EXPECT_EQ(error_of([] { parse_override("learner.gamma=0.9\r"); }),
            "<command line>: --set: the value of learner.gamma must be one line, got \"0.9\\u000d\"");
  EXPECT_EQ(error_of([] { parse_override(repeated("a", 65, ".") + "=1"); }),
            "<command line>: --set: nested 65 levels deep; at most 64 are allowed (each table-header part, "
            "dotted-key part and array is a level)");
  EXPECT_EQ(error_of([] { parse_override("a.b=" + std::string(5000, '[') + std::string(5000, ']')); }),
            "<command line>: --set: nested 65 levels deep; at most 64 are allowed (each table-header part, "
            "dotted-key part and array is a level)");
  EXPECT_EQ(parse_override("a.b=[[1], [2]]").value_text, "[[1], [2]]");
}

}  // namespace
}  // namespace satsim::config
