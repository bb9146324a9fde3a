// The bad-input catalogue (catalogue.tsv): every malformed scenario, map and flag is
// refused by the built `satsim run` with exit code 2, exactly one expected line on
// stderr, and no output folder left behind.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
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

}  // namespace
