// Long runs end to end: a real `satsim run` is started as a child process, stopped once a
// checkpoint file has appeared — cleanly by SIGTERM, or abruptly by SIGKILL — and
// continued with --resume; every output must then equal an uninterrupted run's byte for
// byte (summary.json: apart from its wall-clock fields), whatever the thread counts.
// Nothing here is timed: the test polls for files, with a generous timeout only as a
// guard against a hang.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char** environ;

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(SATSIM_SOURCE_DIR) / "scenarios";
bool& made_work() {
  static bool made = false;
  return made;
}

// This process's own folder, made on first use: ctest runs the cases as parallel processes.
const fs::path& work() {
  static const fs::path dir = [] {
    std::string templ = (fs::temp_directory_path() / "satsim-resume-XXXXXX").string();
    made_work() = true;
    return fs::path(::mkdtemp(templ.data()) != nullptr ? templ : "satsim-resume-work");
  }();
  return dir;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Starts satsim with `args`, stdout and stderr into `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<std::string> all{SATSIM_EXE};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, SATSIM_EXE, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

int wait_for(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

// Runs satsim to its end; returns the wait status.
int run(const std::vector<std::string>& args, const fs::path& log) { return wait_for(spawn(args, log)); }

// Polls until ready() (true) or the child ends first (false; its status in *status).
template <class Ready>
bool wait_until(pid_t pid, Ready&& ready, int* status) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(10);  // hang guard only
  while (std::chrono::steady_clock::now() < give_up) {
    if (ready()) return true;
    if (waitpid(pid, status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, SIGKILL);
  wait_for(pid);
  return false;
}

// Every file under dir, by relative path.
std::map<std::string, std::string> files_of(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) out[fs::relative(e.path(), dir).string()] = read_all(e.path());
  return out;
}

void strip_wall_clock(nlohmann::json& j) {
  if (j.is_object()) {
    for (const char* k : {"wall_seconds", "train_wall_seconds", "test_wall_seconds", "real_time_factor"}) j.erase(k);
    for (auto& [key, value] : j.items()) strip_wall_clock(value);
  } else if (j.is_array()) {
    for (auto& value : j) strip_wall_clock(value);
  }
}

void expect_same_outputs(const fs::path& reference, const fs::path& resumed) {
  const auto a = files_of(reference), b = files_of(resumed);
  std::vector<std::string> names_a, names_b;
  for (const auto& [name, bytes] : a) names_a.push_back(name);
  for (const auto& [name, bytes] : b) names_b.push_back(name);
  ASSERT_EQ(names_a, names_b);  // the checkpoint folder is gone, nothing else is left over
  for (const auto& [name, bytes] : a) {
    SCOPED_TRACE(name);
    if (name != "summary.json") {
      EXPECT_TRUE(bytes == b.at(name));
      continue;
    }
    auto ja = nlohmann::json::parse(bytes), jb = nlohmann::json::parse(b.at(name));
    strip_wall_clock(ja);
    strip_wall_clock(jb);
    EXPECT_EQ(ja, jb);
  }
}

bool has_temporaries(const fs::path& dir) {
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

struct Mode {
  std::string name;
  friend void PrintTo(const Mode& m, std::ostream* os) { *os << m.name; }
  std::vector<std::string> args;  // scenario and overrides, without --out / --threads
  // True once the run has saved enough to make the interruption interesting.
  std::function<bool(const fs::path&)> checkpointed;
};

Mode gridworld() {
  // Two algorithms of 4 learners; a checkpoint every 0.2 s of the few seconds this takes.
  return {"gridworld",
          {"run", (kScenarios / "default.toml").string(), "--quiet", "--set", "experiment.learners=4", "--set",
           "experiment.epochs=4000", "--set", "learner.algorithms=[\"satisficing\",\"softmax\"]", "--set",
           "output.pictures=false", "--set", "output.checkpoint_every_s=0.2"},
          [](const fs::path& out) { return fs::exists(out / "checkpoint/state.ckpt"); }};
}

Mode car_following() {
  // Training, then 6 subjects; a checkpoint at every boundary.
  return {"car_following",
          {"run", (kScenarios / "following/default.toml").string(), "--quiet", "--set", "render.enabled=false",
           "--set", "phases.test.subjects=6", "--set", "simulation.test_duration_s=200", "--set",
           "output.checkpoint_every_s=0.001"},
          [](const fs::path& out) {
            return fs::exists(out / "checkpoint/state.ckpt") && fs::exists(out / "checkpoint/logs/subject_01_passive.csv");
          }};
}

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

class ResumeCli : public testing::TestWithParam<Mode> {
 protected:
  fs::path dir(const std::string& what) const { return work() / (GetParam().name + "_" + what); }

  // The uninterrupted run on 2 threads (once per mode and process).
  fs::path reference() {
    static std::map<std::string, fs::path> made;
    const fs::path out = dir("reference");
    if (made.count(GetParam().name) != 0) return out;
    made[GetParam().name] = out;
    fs::remove_all(out);
    fs::create_directories(work());
    const int status = run(with(GetParam().args, {"--out", out.string(), "--threads", "2"}), work() / "reference.log");
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_all(work() / "reference.log");
    return out;
  }

  // Starts the run into `out` and returns once it has checkpointed (or fails).
  pid_t start_and_wait_for_checkpoint(const fs::path& out, const fs::path& log) {
    fs::remove_all(out);
    fs::create_directories(work());
    const pid_t pid = spawn(with(GetParam().args, {"--out", out.string(), "--threads", "2"}), log);
    EXPECT_GT(pid, 0);
    int status = 0;
    const bool ready = wait_until(pid, [&] { return GetParam().checkpointed(out); }, &status);
    EXPECT_TRUE(ready) << "the run ended (status " << status << ") before a checkpoint appeared:\n" << read_all(log);
    return ready ? pid : -1;
  }

  void resume_and_compare(const fs::path& out, const fs::path& reference_out) {
    const fs::path log = work() / (GetParam().name + "_resume.log");
    const int status = run({"run", "--resume", out.string(), "--threads", "1", "--quiet"}, log);
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_all(log);
    EXPECT_FALSE(fs::exists(out / "checkpoint")) << "a finished run keeps no checkpoint";
    expect_same_outputs(reference_out, out);
  }
};

TEST_P(ResumeCli, SigtermStopsCleanlyAndResumeGivesTheSameBytes) {
  const fs::path ref = reference();
  const fs::path out = dir("sigterm"), log = work() / (GetParam().name + "_sigterm.log");
  const pid_t pid = start_and_wait_for_checkpoint(out, log);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping cleanly";
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string message = read_all(log);
  EXPECT_NE(message.find("satsim run: stopped by SIGTERM: "), std::string::npos) << message;
  EXPECT_NE(message.find("; continue with: satsim run --resume " + out.string() + "\n"), std::string::npos) << message;
  EXPECT_FALSE(has_temporaries(out)) << "a half-written file was left";
  EXPECT_TRUE(fs::exists(out / "checkpoint/scenario.toml"));
  EXPECT_FALSE(fs::exists(out / "summary.json")) << "the summary of an unfinished run was written";

  // A checkpoint of another scenario is refused, and left as it was.
  const std::string before = read_all(out / "checkpoint/state.ckpt");
  const fs::path refused = work() / (GetParam().name + "_refused.log");
  const int other = run(with(GetParam().args, {"--set", "seed=99", "--resume", out.string()}), refused);
  ASSERT_TRUE(WIFEXITED(other));
  EXPECT_EQ(WEXITSTATUS(other), 2);
  EXPECT_NE(read_all(refused).find("checkpoint: belongs to another scenario"), std::string::npos) << read_all(refused);
  EXPECT_EQ(read_all(out / "checkpoint/state.ckpt"), before);

  resume_and_compare(out, ref);
}

TEST_P(ResumeCli, SigkillLeavesAPeriodicCheckpointThatResumesToTheSameBytes) {
  const fs::path ref = reference();
  const fs::path out = dir("sigkill"), log = work() / (GetParam().name + "_sigkill.log");
  const pid_t pid = start_and_wait_for_checkpoint(out, log);
  ASSERT_GT(pid, 0);
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  const int status = wait_for(pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGKILL);
  resume_and_compare(out, ref);
}

// The work folder goes when the process ends (on a failure too: the logs are in the messages).
struct Cleanup : testing::Environment {
  void TearDown() override {
    if (made_work()) fs::remove_all(work());
  }
};
const testing::Environment* const kCleanup = testing::AddGlobalTestEnvironment(new Cleanup);

INSTANTIATE_TEST_SUITE_P(Modes, ResumeCli, testing::Values(gridworld(), car_following()),
                         [](const testing::TestParamInfo<Mode>& p) { return p.param.name; });

}  // namespace

namespace {

TEST(ResumeCliInput, NoCheckpointNoFileAndAnotherOutFolderAreBadInput) {
  fs::create_directories(work() / "empty");
  const fs::path log = work() / "input.log";
  int status = run({"run", "--resume", (work() / "empty").string()}, log);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(read_all(log), (work() / "empty/checkpoint/scenario.toml").string() +
                               ": --resume: no checkpoint here (was a run interrupted into this folder?)\n");
  // A folder name longer than a file name may be (255 bytes here): bad input, exit 2, not exit 1.
  const fs::path too_long = work() / std::string(300, 'x');
  status = run({"run", "--resume", too_long.string()}, log);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(read_all(log), (too_long / "checkpoint/scenario.toml").string() + ": --resume: File name too long\n");
  status = run({"run", "--quiet"}, log);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(read_all(log), "<command line>: file: a scenario file (or --resume DIR) is required\n");
  status = run({"run", "--resume", (work() / "empty").string(), "--out", (work() / "elsewhere").string()}, log);
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(read_all(log), "<command line>: --out: a resumed run writes into the folder it continues: leave --out out "
                           "or give " + (work() / "empty").string() + "\n");
  EXPECT_FALSE(fs::exists(work() / "elsewhere"));
}

// A sweep's runs checkpoint as `satsim run` does, into their own folders: a sweep stopped
// (SIGTERM) or killed (SIGKILL) mid-run goes on from there when the same command is given
// again, and every run's outputs equal an uninterrupted sweep's.
struct SweepCase {
  std::string name;
  std::string base;       // under scenarios/
  std::string settings;   // the sweep file's [set] lines: a small run that checkpoints often
  std::string saved;      // a file of a run's checkpoint folder that makes the interruption interesting
  int signal;
  friend void PrintTo(const SweepCase& c, std::ostream* os) { *os << c.name; }
};

std::vector<SweepCase> sweep_cases() {
  std::vector<SweepCase> out;
  for (int signal : {SIGTERM, SIGKILL}) {
    const std::string by = signal == SIGTERM ? "_sigterm" : "_sigkill";
    out.push_back({"gridworld" + by, "default.toml",
                   "\"experiment.learners\" = 4\n\"experiment.epochs\" = 4000\n"
                   "\"learner.algorithms\" = [\"satisficing\", \"softmax\"]\n\"output.pictures\" = false\n"
                   "\"output.checkpoint_every_s\" = 0.2\n",
                   "state.ckpt", signal});
    out.push_back({"car_following" + by, "following/default.toml",
                   "\"render.enabled\" = false\n\"phases.test.subjects\" = 6\n\"simulation.test_duration_s\" = 200\n"
                   "\"output.checkpoint_every_s\" = 0.001\n",
                   "logs/train.csv", signal});  // trained; sweeps keep no segment logs
  }
  return out;
}

class ResumeSweepCli : public testing::TestWithParam<SweepCase> {
 protected:
  fs::path sweep_file() const {
    const fs::path file = work() / (GetParam().name + "_sweep.toml");
    fs::create_directories(work());
    std::ofstream(file) << "base = \"" << (kScenarios / GetParam().base).string() << "\"\nseeds = 2\n[set]\n"
                        << GetParam().settings;
    return file;
  }
  std::vector<std::string> sweep_into(const fs::path& file, const fs::path& out, const std::string& threads) const {
    return {"sweep", file.string(), "--out", out.string(), "--threads", threads, "--progress", "never"};
  }
  bool a_run_checkpointed(const fs::path& out) const {
    std::error_code ec;
    for (const auto& run : fs::directory_iterator(out / "runs", ec))
      if (fs::exists(run.path() / "checkpoint/state.ckpt") && fs::exists(run.path() / "checkpoint" / GetParam().saved))
        return true;
    return false;
  }
  bool any_checkpoint(const fs::path& out) const {
    std::error_code ec;
    for (const auto& run : fs::directory_iterator(out / "runs", ec))
      if (fs::exists(run.path() / "checkpoint")) return true;
    return false;
  }
};

TEST_P(ResumeSweepCli, StoppedOrKilledSweepGoesOnFromItsRunsCheckpoints) {
  const fs::path file = sweep_file();
  const fs::path ref = work() / (GetParam().name + "_sweep_reference");
  const fs::path out = work() / (GetParam().name + "_sweep_stopped");
  const fs::path log = work() / (GetParam().name + "_sweep.log");
  fs::remove_all(ref);
  fs::remove_all(out);
  int status = run(sweep_into(file, ref, "2"), log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_all(log);

  const pid_t pid = spawn(sweep_into(file, out, "2"), log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_until(pid, [&] { return a_run_checkpointed(out); }, &status))
      << "the sweep ended (status " << status << ") before a run checkpointed:\n" << read_all(log);
  ASSERT_EQ(kill(pid, GetParam().signal), 0);
  status = wait_for(pid);
  if (GetParam().signal == SIGTERM) {
    ASSERT_TRUE(WIFEXITED(status)) << "killed instead of stopping cleanly";
    EXPECT_EQ(WEXITSTATUS(status), 143);
    EXPECT_TRUE(any_checkpoint(out)) << "the stop dropped the runs in flight";
    EXPECT_FALSE(has_temporaries(out)) << "a half-written file was left";
  }

  status = run(sweep_into(file, out, "1"), log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << read_all(log);
  EXPECT_FALSE(any_checkpoint(out)) << "a finished run keeps no checkpoint";
  std::vector<std::string> runs;
  for (const auto& r : fs::directory_iterator(ref / "runs")) runs.push_back(r.path().filename().string());
  ASSERT_EQ(runs.size(), 2u);
  for (const auto& id : runs) {
    SCOPED_TRACE(id);
    expect_same_outputs(ref / "runs" / id, out / "runs" / id);
  }
  EXPECT_EQ(read_all(ref / "results.csv"), read_all(out / "results.csv"));
}

INSTANTIATE_TEST_SUITE_P(ModesAndSignals, ResumeSweepCli, testing::ValuesIn(sweep_cases()),
                         [](const testing::TestParamInfo<SweepCase>& p) { return p.param.name; });

}  // namespace
