// The bad-input catalogue (catalogue.tsv): every malformed scenario, map and flag is
// refused by the built `satsim run` with exit code 2, exactly one expected line on
// stderr, and no output folder left behind.
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace {

const std::filesystem::path kDir = std::filesystem::path(SATSIM_SOURCE_DIR) / "tests" / "catalogue";

struct Case {
  std::string file, args, expected;
};

// How ctest and gtest name a case (instead of its bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.file << (c.args.empty() ? "" : " ") << c.args; }

std::vector<Case> load_cases() {
  std::vector<Case> out;
  std::ifstream in(kDir / "catalogue.tsv");
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {  // the column names
      header = false;
      continue;
    }
    const auto t1 = line.find('\t'), t2 = line.find('\t', t1 + 1);
    if (t1 == std::string::npos || t2 == std::string::npos) {
      out.push_back({"<malformed manifest line>", "", line});
      continue;
    }
    out.push_back({line.substr(0, t1), line.substr(t1 + 1, t2 - t1 - 1), line.substr(t2 + 1)});
  }
  return out;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class Catalogue : public testing::TestWithParam<Case> {};

TEST_P(Catalogue, RefusedWithExitTwoAndOneExactLine) {
  const Case& c = GetParam();
  ASSERT_NE(c.file, "<malformed manifest line>") << c.expected;
  char templ[] = "/tmp/satsim-catalogue-XXXXXX";
  ASSERT_NE(::mkdtemp(templ), nullptr);
  const std::filesystem::path tmp(templ);
  const std::string command = "cd " + quoted(kDir.string()) + " && " + quoted(SATSIM_EXE) + " run " + quoted(c.file) +
                              " --out " + quoted((tmp / "out").string()) + " --quiet " + c.args + " >/dev/null 2>" +
                              quoted((tmp / "stderr").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 2) << command;
  EXPECT_EQ(read_all(tmp / "stderr"), c.expected + "\n") << command;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << "a refused run left an output folder: " << command;
  std::filesystem::remove_all(tmp);
}

std::string case_name(const testing::TestParamInfo<Case>& info) {
  std::string name = std::to_string(info.index) + "_" + info.param.file + "_" + info.param.args;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Manifest, Catalogue, testing::ValuesIn(load_cases()), case_name);

TEST(CatalogueManifest, HasAtLeastFiftyCasesAndEveryFileIsListed) {
  const auto cases = load_cases();
  EXPECT_GE(cases.size(), 50u);
  for (const auto& entry : std::filesystem::directory_iterator(kDir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".toml" || name == "valid.toml" || name == "valid_following.toml") continue;
    bool listed = false;
    for (const auto& c : cases) listed = listed || c.file == name;
    EXPECT_TRUE(listed) << entry.path().filename() << " is not in catalogue.tsv";
  }
}

// Inputs that cannot live in this folder (a FIFO, a 65 MiB file, a file 50 000 levels
// deep, an output path under a file) and the other commands: each command, run from this
// folder with {T} a fresh folder holding those, must exit 2 with exactly the line and leave
// {T} as it was. {DATA} is tests/data.
struct CommandCase {
  std::string command, expected;
};

void PrintTo(const CommandCase& c, std::ostream* os) { *os << c.command; }

const std::string kTooDeep =
    "levels deep; at most 64 are allowed (each table-header part, dotted-key part and array is a level)";

std::vector<CommandCase> command_cases() {
  return {
      // A dotted key or a table header 50 000 levels deep overflowed the parser's stack (SIGSEGV).
      {"run {T}/deep_key.toml --out {T}/out --quiet",
       "{T}/deep_key.toml:2:1: a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a...: nested 50000 " + kTooDeep},
      {"validate {T}/deep_key.toml",
       "{T}/deep_key.toml:2:1: a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a...: nested 50000 " + kTooDeep},
      {"validate {T}/deep_header.toml",
       "{T}/deep_header.toml:2:1: a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a.a...: nested 50000 " + kTooDeep},
      // A FIFO blocked open() forever; it is never opened. A file over 64 MiB is never read.
      {"run {T}/fifo --out {T}/out --quiet",
       "{T}/fifo: cannot read file: it is a FIFO (a named pipe), not a regular file"},
      {"run valid.toml --set 'world.map=\"{T}/fifo\"' --out {T}/out --quiet",
       "<command line>: world.map: cannot read map file {T}/fifo: it is a FIFO (a named pipe), not a regular file"},
      {"run {T}/big.toml --out {T}/out --quiet",
       "{T}/big.toml: cannot read file: it is 68157440 bytes; satsim reads at most 64 MiB"},
      {"validate {T}/big.toml", "{T}/big.toml: cannot read file: it is 68157440 bytes; satsim reads at most 64 MiB"},
      // An unusable --out was found only after the whole run.
      {"run valid.toml --out {T}/file --quiet", "<command line>: --out: {T}/file is a file, not a folder"},
      {"run valid.toml --out {T}/file/sub --quiet",
       "<command line>: --out: cannot create {T}/file/sub: {T}/file is a file, not a folder"},
      {"run valid.toml --out valid.toml --quiet", "<command line>: --out: valid.toml is a file, not a folder"},
      {"run valid.toml --out /proc/out --quiet",
       "<command line>: --out: cannot create /proc/out: the file system takes no new files there"},
      {"run valid.toml --out /proc --quiet",
       "<command line>: --out: cannot write into /proc: the file system takes no new files there"},
      {"run valid.toml --out /dev/null --quiet", "<command line>: --out: /dev/null is not a folder"},
      {"run valid.toml --out '' --quiet", "satsim: --out: must not be empty (see satsim --help)"},
      {"render {DATA}/step_log_small.csv --out {T}/file", "<command line>: --out: {T}/file is a file, not a folder"},
      {"render {DATA}/step_log_small.csv --out {T}/file/sub",
       "<command line>: --out: cannot create {T}/file/sub: {T}/file is a file, not a folder"},
      {"render {DATA}/step_log_small.csv --out /proc/pictures",
       "<command line>: --out: cannot create /proc/pictures: the file system takes no new files there"},
      {"render {DATA}/step_log_small.csv --out ''", "satsim: --out: must not be empty (see satsim --help)"},
      {"render {DATA}/step_log_small.csv --out {T}/out --every nan",
       "satsim: --every: must be a finite number of seconds, got \"nan\" (see satsim --help)"},
      {"render {T}/fifo --out {T}/out", "{T}/fifo: cannot read file: it is a FIFO (a named pipe), not a regular file"},
      {"render /dev/zero --out {T}/out", "/dev/zero: cannot read file: it is a character device, not a regular file"},
      {"merge {T} --out {T}/file", "<command line>: --out: {T}/file is a file, not a folder"},
      {"merge {T} --out /proc/merged",
       "<command line>: --out: cannot create /proc/merged: the file system takes no new files there"},
      {"merge {T}/file", "<command line>: dirs: {T}/file is a file, not a folder"},
      {"merge {T} --out ''", "satsim: --out: must not be empty (see satsim --help)"},
      // What validates must run: a world too large to draw, and runs that cannot fit in memory.
      {"validate resources_world_too_large_to_draw.toml",
       "resources_world_too_large_to_draw.toml:4:9: world.random.width: a world of 1024 x 1024 cells is too large "
       "to draw (pictures fit worlds up to 1008 x 1016); set [output] pictures = false or tables = \"none\""},
      {"validate resources_test_every_epoch.toml",
       "resources_test_every_epoch.toml:7:14: experiment.test_every: the run would need about 942 GiB of memory for "
       "its test traces (100000000 test points (experiment.epochs / experiment.test_every) x 100 learners "
       "(worlds x experiment.learners) x (1 algorithm + 2 copies) x 32 bytes); satsim runs at most 16.0 GiB (our "
       "choice)"},
      {"run resources_learning_epochs.toml --out {T}/out",
       "resources_learning_epochs.toml:7:10: experiment.epochs: the run would take 1e+12 learning epochs (1 "
       "algorithm x 10000 learners (worlds x experiment.learners) x 100000000 epochs), each at least one step; at "
       "most 1e+11 (scenarios/README.md, \"Resource limits\")"},
      // Each sweep axis is capped, and so is the product of the axes and the seeds.
      {"sweep sweeps/too_many_runs.toml --out {T}/out",
       "sweeps/too_many_runs.toml:6:19: axes: the sweep has 1000009991000 runs (99991 world.rc x 10001 "
       "learner.gamma x 1000 seeds); at most 1000000 (our choice): split it into several sweeps"},
      // Step logs are checked column by column before anything is drawn.
      {"render logs/nan_cell.csv --out {T}/out", "logs/nan_cell.csv:5: ego_speed_mps: must be a finite number, got nan"},
      {"render logs/inf_time.csv --out {T}/out", "logs/inf_time.csv:122: time_s: must be a finite number, got inf"},
      {"render logs/time_1e9.csv --out {T}/out", "logs/time_1e9.csv:122: time_s: must be in [0, 1e6] s, got 1e+09"},
      {"render logs/first_time_negative.csv --out {T}/out",
       "logs/first_time_negative.csv:2: time_s: must be in [0, 1e6] s, got -1e+12"},
      {"render logs/time_repeated.csv --out {T}/out",
       "logs/time_repeated.csv:4: time_s: must be later than the row before (0.1), got 0.1"},
      {"render logs/bin_999999.csv --out {T}/out", "logs/bin_999999.csv:4: headway_bin: must be in [0, 8], got 999999"},
      {"render logs/action_min_int.csv --out {T}/out",
       "logs/action_min_int.csv:4: action: must be in [0, 2], got -2147483648"},
      {"render logs/ok.csv --out {T}/out --every 1e-300",
       "<command line>: --every: a snapshot every 1e-300 s up to the 12 s of logs/ok.csv is 1.2e+301 snapshots; at "
       "most 10000 (our choice)"},
      {"render logs/ok.csv --out {T}/out --width 16 --height 8192",
       "<command line>: --height: a snapshot of 16 x 8192 px is out of proportion: the height must be within width "
       "/ 20 .. 3 x width"},
      // A run replaces its folder whole (runner/output/run_folder.h): never an input, a system folder,
      // a folder of other files or, without --force, another scenario file's run.
      {"run {T}/x/scenario.toml --out {T}/x --quiet",
       "<command line>: --out: {T}/x holds the input {T}/x/scenario.toml, which the run would replace; give "
       "another folder"},
      {"run {T}/x/scenario.toml --out {T}/x --force --quiet",
       "<command line>: --out: {T}/x holds the input {T}/x/scenario.toml, which the run would replace; give "
       "another folder"},
      {"run valid.toml --out {T}/notes --quiet",
       "<command line>: --out: {T}/notes is not empty and holds no satsim run; give a new or empty folder"},
      {"run valid.toml --out {T}/other --quiet",
       "<command line>: --out: {T}/other holds a run of /elsewhere/other.toml; give another folder, or --force to "
       "replace it"},
      {"run valid.toml --out / --quiet",
       "<command line>: --out: refusing /: a run replaces its output folder whole, and this one is a system or "
       "home folder; give a folder of its own"},
      // sweep and bench paper check --out before any work, as run does.
      {"sweep ../../scenarios/sweeps/tiny.toml --out {T}/file --quiet",
       "<command line>: --out: {T}/file is a file, not a folder"},
      {"bench paper --learners 1 --epochs 100 --out {T}/file/sub --quiet",
       "<command line>: --out: cannot create {T}/file/sub: {T}/file is a file, not a folder"},
  };
}

std::string substituted(std::string text, const std::string& tmp) {
  const std::string data = (std::filesystem::path(SATSIM_SOURCE_DIR) / "tests" / "data").string();
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"{T}", tmp}, {"{DATA}", data}})
    for (std::size_t at; (at = text.find(from)) != std::string::npos;) text.replace(at, from.size(), to);
  return text;
}

std::vector<std::string> listing(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
    names.push_back(entry.path().string());
  std::sort(names.begin(), names.end());
  return names;
}

class Commands : public testing::TestWithParam<CommandCase> {};

TEST_P(Commands, RefusedWithExitTwoAndOneExactLineAndNothingWritten) {
  char templ[] = "/tmp/satsim-catalogue-XXXXXX";
  ASSERT_NE(::mkdtemp(templ), nullptr);
  const std::filesystem::path tmp(templ), in = tmp / "in";
  std::filesystem::create_directories(in);
  std::string deep = "mode = \"gridworld\"\n";
  for (int i = 0; i < 50000; ++i) deep += i == 0 ? "a" : ".a";
  { std::ofstream(in / "deep_key.toml") << deep << " = 1\n"; }
  { std::ofstream(in / "deep_header.toml") << "mode = \"gridworld\"\n[" << deep.substr(19) << "]\n"; }
  { std::ofstream(in / "file") << "not a folder\n"; }
  { std::ofstream(in / "big.toml") << "mode = \"gridworld\"\n"; }
  std::filesystem::resize_file(in / "big.toml", 65u << 20);  // sparse: no disk space
  ASSERT_EQ(::mkfifo((in / "fifo").c_str(), 0600), 0);
  std::filesystem::create_directories(in / "x/maps");  // a run's folder, its scenario.toml run again
  std::filesystem::copy_file(kDir / "valid.toml", in / "x/scenario.toml");
  std::filesystem::copy_file(kDir / "maps/ok.txt", in / "x/maps/ok.txt");
  { std::ofstream(in / "x/.satsim-run") << (in / "x/scenario.toml").string() << "\n"; }
  std::filesystem::create_directories(in / "notes");
  { std::ofstream(in / "notes/notes.txt") << "not a run\n"; }
  std::filesystem::create_directories(in / "other");
  { std::ofstream(in / "other/.satsim-run") << "/elsewhere/other.toml\n"; }
  { std::ofstream(in / "other/summary.json") << "{}\n"; }
  const auto before = listing(in);
  const std::string command = "cd " + quoted(kDir.string()) + " && timeout 60 " + quoted(SATSIM_EXE) + " " +
                              substituted(GetParam().command, in.string()) + " >/dev/null 2>" +
                              quoted((tmp / "stderr").string());
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status)) << command;
  EXPECT_EQ(WEXITSTATUS(status), 2) << command;  // timeout's 124: a FIFO was opened
  EXPECT_EQ(read_all(tmp / "stderr"), substituted(GetParam().expected, in.string()) + "\n") << command;
  EXPECT_EQ(listing(in), before) << "a refused command wrote into its folder: " << command;
  std::filesystem::remove_all(tmp);
}

std::string command_name(const testing::TestParamInfo<CommandCase>& info) {
  std::string name = std::to_string(info.index) + "_" + info.param.command;
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name.substr(0, 100);
}

INSTANTIATE_TEST_SUITE_P(Generated, Commands, testing::ValuesIn(command_cases()), command_name);

// Running out of memory is a failure of the run (exit 1, one line), never an abort and
// never "bad input" (validate said exit 2): 100 random worlds of 1024 x 1024 cells
// under a 1.5 GB address-space limit.
TEST(OutOfMemory, IsExitOneWithOneLine) {
#if defined(__SANITIZE_ADDRESS__)
  // AddressSanitizer reserves terabytes of address space at start: under ulimit -v the
  // sanitized binary cannot even start, so only the Release build runs this case.
  GTEST_SKIP() << "an AddressSanitizer build cannot run under ulimit -v";
#endif
  char templ[] = "/tmp/satsim-catalogue-XXXXXX";
  ASSERT_NE(::mkdtemp(templ), nullptr);
  const std::filesystem::path tmp(templ);
  // 100 worlds of 1024 x 1024 cells: about 4 GiB, within the 16 GiB estimate budget (so
  // validate does not refuse it as bad input) and beyond the address-space limit.
  { std::ofstream(tmp / "huge.toml") << "mode = \"gridworld\"\n[world.random]\nwidth = 1024\nheight = 1024\n"
                                         "worlds = 100\nobstacles = 0\n[output]\npictures = false\n"; }
  for (const std::string sub : {"validate", "run"}) {
    const std::string out = sub == "run" ? " --out " + quoted((tmp / "out").string()) + " --quiet" : "";
    const std::string command = "ulimit -v 1500000 && " + quoted(SATSIM_EXE) + " " + sub + " " +
                                quoted((tmp / "huge.toml").string()) + out + " >/dev/null 2>" +
                                quoted((tmp / "stderr").string());
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 1) << command;
    EXPECT_EQ(read_all(tmp / "stderr"), "satsim " + sub + ": " + (tmp / "huge.toml").string() +
                                             ": out of memory (std::bad_alloc)\n")
        << command;
    EXPECT_FALSE(std::filesystem::exists(tmp / "out")) << command;
  }
  std::filesystem::remove_all(tmp);
}

// `satsim merge` over a finished sweep whose run CSVs were damaged: each damage is refused
// with its file, line and column, exit 2, and the sweep folder is left as it was (merge
// writes results.csv and report.md only when every cell has been read).
TEST(MergeOfDamagedRuns, IsRefusedAtTheLineAndColumn) {
  char templ[] = "/tmp/satsim-catalogue-XXXXXX";
  ASSERT_NE(::mkdtemp(templ), nullptr);
  const std::filesystem::path tmp(templ), sweep = tmp / "sweep";
  const std::string tiny = (std::filesystem::path(SATSIM_SOURCE_DIR) / "scenarios/sweeps/tiny.toml").string();
  ASSERT_EQ(std::system((quoted(SATSIM_EXE) + " sweep " + quoted(tiny) + " --out " + quoted(sweep.string()) +
                         " --quiet >/dev/null 2>&1").c_str()),
            0);
  std::filesystem::path run;
  for (const auto& entry : std::filesystem::directory_iterator(sweep / "runs"))
    if (run.empty() || entry.path() < run) run = entry.path();
  const std::filesystem::path worlds = run / "sweep_worlds.csv", algorithms = run / "sweep_algorithms.csv";
  const std::string worlds_text = read_all(worlds), algorithms_text = read_all(algorithms);
  // Replaces field `field` of line `line` (1-based) of `text`.
  auto with_field = [](std::string text, int line, int field, const std::string& value) {
    std::size_t at = 0;
    for (int l = 1; l < line; ++l) at = text.find('\n', at) + 1;
    for (int f = 0; f < field; ++f) at = text.find(',', at) + 1;
    const std::size_t end = std::min(text.find(',', at), text.find('\n', at));
    return text.replace(at, end - at, value);
  };
  struct Damage {
    std::filesystem::path file;
    std::string text, expected;
  };
  const std::vector<Damage> damages = {
      {worlds, with_field(worlds_text, 3, 4, "nan"), worlds.string() + ":3: steady_path_length: not a finite number: 'nan'"},
      {worlds, with_field(worlds_text, 2, 1, "x1"), worlds.string() + ":2: world: not an integer: 'x1'"},
      {worlds, with_field(worlds_text, 2, 0, "sarsa"), worlds.string() + ":2: algorithm: unknown algorithm 'sarsa'"},
      {worlds, with_field(worlds_text, 2, 0, "\"satisficing"), worlds.string() + ":2:1: unterminated quoted field"},
      {worlds, with_field(worlds_text, 2, 6, "1,2"), worlds.string() + ":2:1: expected 7 columns, found 8"},
      {algorithms, with_field(algorithms_text, 2, 0, "sarsa"),
       algorithms.string() + ":2: algorithm: unknown algorithm 'sarsa'"},
      {algorithms, with_field(algorithms_text, 2, 1, "inf"),
       algorithms.string() + ":2: steady_path_length: not a finite number: 'inf'"},
  };
  for (const Damage& d : damages) {
    { std::ofstream(d.file, std::ios::binary) << d.text; }
    const auto before = listing(sweep);
    const std::string command = quoted(SATSIM_EXE) + " merge " + quoted(sweep.string()) + " >/dev/null 2>" +
                                quoted((tmp / "stderr").string());
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << d.expected;
    EXPECT_EQ(read_all(tmp / "stderr"), d.expected + "\n");
    EXPECT_EQ(listing(sweep), before) << "a refused merge wrote into the sweep folder";
    { std::ofstream(worlds, std::ios::binary) << worlds_text; }
    { std::ofstream(algorithms, std::ios::binary) << algorithms_text; }
  }
  std::filesystem::remove_all(tmp);
}

// Root may write into a folder without write permission, so this case needs another user.
TEST(ReadOnlyOut, IsRefusedBeforeAnyWork) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  char templ[] = "/tmp/satsim-catalogue-XXXXXX";
  ASSERT_NE(::mkdtemp(templ), nullptr);
  const std::filesystem::path tmp(templ);
  std::filesystem::create_directories(tmp / "ro");
  std::filesystem::permissions(tmp / "ro", std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  for (const std::string out : {"ro", "ro/sub"}) {
    const std::string command = "cd " + quoted(kDir.string()) + " && " + quoted(SATSIM_EXE) +
                                " run valid.toml --out " + quoted((tmp / out).string()) + " --quiet >/dev/null 2>" +
                                quoted((tmp / "stderr").string());
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << command;
    EXPECT_EQ(WEXITSTATUS(status), 2) << command;
    EXPECT_EQ(read_all(tmp / "stderr"), "<command line>: --out: " +
                                            std::string(out == "ro" ? "cannot write into " : "cannot create ") +
                                            (tmp / out).string() + ": Permission denied\n")
        << command;
  }
  std::filesystem::permissions(tmp / "ro", std::filesystem::perms::owner_all);
  std::filesystem::remove_all(tmp);
}

}  // namespace
