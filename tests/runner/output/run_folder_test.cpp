#include "runner/output/run_folder.h"

#include <unistd.h>

#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "core/atomic_file.h"
#include "core/input_error.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;

class RunFolder : public testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "satsim-run-folder-XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    root_ = templ;
  }
  void TearDown() override { fs::remove_all(root_); }

  void put(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    write_file_atomic(file, text);
  }
  // Every entry under dir (files and folders), relative.
  static std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir)) out.insert(fs::relative(e.path(), dir).string());
    return out;
  }
  static std::string refusal(const fs::path& dir, const std::string& origin, const std::vector<fs::path>& inputs,
                             bool force) {
    try {
      check_run_folder(dir, origin, inputs, force, "--out");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path root_;
};

TEST_F(RunFolder, DefaultOutIsThePathBelowScenariosWithoutTheExtension) {
  EXPECT_EQ(default_out_dir("scenarios/default.toml"), fs::path("out/default"));
  EXPECT_EQ(default_out_dir("scenarios/following/default.toml"), fs::path("out/following/default"));
  EXPECT_EQ(default_out_dir("/home/a/satsim/scenarios/gridworld/figure1.toml"), fs::path("out/gridworld/figure1"));
  // The nearest enclosing "scenarios" folder counts.
  EXPECT_EQ(default_out_dir("/x/scenarios/mine/scenarios/a.toml"), fs::path("out/a"));
  // Outside scenarios/: the file's stem.
  EXPECT_EQ(default_out_dir("/tmp/trial.toml"), fs::path("out/trial"));
  EXPECT_EQ(default_out_dir("out/x/scenario.toml"), fs::path("out/scenario"));
}

TEST_F(RunFolder, ReplaceFolderLeavesOnlyTheNewRun) {
  const fs::path dir = root_ / "run";
  put(dir / "summary.json", "old");
  put(dir / "tables/softmax.tables", "old table of an algorithm the new run has not");
  put(dir / "checkpoint/state.ckpt", "old checkpoint");
  put(root_ / ".run.staging.999999999/curve.csv", "left by a killed run");  // no such process
  OutputSet files;
  files.add("summary.json", "new");
  files.add("tables/satisficing.tables", "t");
  replace_folder(dir, files);
  EXPECT_EQ(entries(dir), (std::set<std::string>{"summary.json", "tables", "tables/satisficing.tables"}));
  EXPECT_EQ(read_file(dir / "summary.json"), "new");
  EXPECT_EQ(entries(root_), (std::set<std::string>{"run", "run/summary.json", "run/tables",
                                                    "run/tables/satisficing.tables"}))
      << "no staging folder is left beside it";
}

TEST_F(RunFolder, ReplaceFolderMakesAMissingFolderAndTakesATrailingSlash) {
  OutputSet files;
  files.add("a.txt", "a");
  replace_folder((root_ / "deep/new").string() + "/", files);
  EXPECT_EQ(read_file(root_ / "deep/new/a.txt"), "a");
  EXPECT_EQ(entries(root_ / "deep"), (std::set<std::string>{"new", "new/a.txt"}));
}

TEST_F(RunFolder, RecordedOriginOfFinishedInterruptedOlderAndNoRuns) {
  put(root_ / "done/.satsim-run", "/s/a.toml\n");
  put(root_ / "stopped/checkpoint/origin", "/s/b.toml\n");
  put(root_ / "older/summary.json", "{}");
  put(root_ / "papers/notes.txt", "mine");
  EXPECT_EQ(recorded_origin(root_ / "done"), std::optional<std::string>("/s/a.toml"));
  EXPECT_EQ(recorded_origin(root_ / "stopped"), std::optional<std::string>("/s/b.toml"));
  EXPECT_EQ(recorded_origin(root_ / "older"), std::optional<std::string>(""));
  EXPECT_EQ(recorded_origin(root_ / "papers"), std::nullopt);
  EXPECT_EQ(recorded_origin(root_ / "missing"), std::nullopt);
}

TEST_F(RunFolder, AnotherScenariosRunIsRefusedUnlessForced) {
  const fs::path dir = root_ / "out";
  put(dir / ".satsim-run", "/s/following/default.toml\n");
  EXPECT_EQ(refusal(dir, "/s/default.toml", {}, false),
            "<command line>: --out: " + dir.string() +
                " holds a run of /s/following/default.toml; give another folder, or --force to replace it");
  EXPECT_EQ(refusal(dir, "/s/default.toml", {}, true), "");
  EXPECT_EQ(refusal(dir, "/s/following/default.toml", {}, false), "") << "a rerun replaces its own run";
  put(root_ / "older/summary.json", "{}");
  EXPECT_EQ(refusal(root_ / "older", "/s/default.toml", {}, false),
            "<command line>: --out: " + (root_ / "older").string() +
                " holds a run of an unknown scenario; give another folder, or --force to replace it");
}

TEST_F(RunFolder, FoldersThatAreNotRunsAreRefusedEvenForced) {
  put(root_ / "papers/notes.txt", "mine");
  EXPECT_EQ(refusal(root_ / "papers", "/s/a.toml", {}, true),
            "<command line>: --out: " + (root_ / "papers").string() +
                " is not empty and holds no satsim run; give a new or empty folder");
  fs::create_directories(root_ / "empty");
  EXPECT_EQ(refusal(root_ / "empty", "/s/a.toml", {}, false), "");
  EXPECT_EQ(refusal(root_ / "new/sub", "/s/a.toml", {}, false), "");
}

TEST_F(RunFolder, AFolderHoldingAnInputIsRefused) {
  // satsim run out/x/scenario.toml --out out/x would replace the file it runs.
  const fs::path dir = root_ / "x";
  put(dir / ".satsim-run", "/s/a.toml\n");
  put(dir / "scenario.toml", "mode = \"gridworld\"\n");
  const fs::path input = dir / "scenario.toml";
  EXPECT_EQ(refusal(dir, "/s/a.toml", {input}, true),
            "<command line>: --out: " + dir.string() + " holds the input " + input.string() +
                ", which the run would replace; give another folder");
  EXPECT_EQ(refusal(root_ / "x/", "/s/a.toml", {root_ / "x/../x/scenario.toml"}, true).empty(), false);
  EXPECT_EQ(refusal(root_ / "xy", "/s/a.toml", {input}, false), "") << "x/ is not inside xy/";
}

TEST_F(RunFolder, SystemAndHomeFoldersAreRefused) {
  for (const char* dir : {"/", "/tmp", "/home", "/usr/"})
    EXPECT_EQ(refusal(dir, "/s/a.toml", {}, true),
              std::string("<command line>: --out: refusing ") + dir +
                  ": a run replaces its output folder whole, and this one is a system or home folder; give a "
                  "folder of its own")
        << dir;
  const char* home = std::getenv("HOME");
  if (home != nullptr && fs::is_directory(home)) {
    EXPECT_NE(refusal(home, "/s/a.toml", {}, true), "");
  }
}

}  // namespace
}  // namespace satsim::runner
