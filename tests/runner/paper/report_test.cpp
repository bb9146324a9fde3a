// The report of `satsim bench paper` (runner/paper/report.h) from hand-made results: the
// Section 4.4 and 4.3 tables and CSVs by hand, only the asked sections, a missing configuration
// named, and the note that stands in for the plots without gnuplot.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "runner/paper/report.h"
#include "tests/support/input_error_of.h"
#include "tests/support/scratch_dir.h"

namespace satsim::runner {
namespace {

namespace fs = std::filesystem;
using learner::Algorithm;

const test::ScratchRoot kRoot("satsim_paper_report_test");

// While it lives, `command -v gnuplot` finds nothing (PATH names an empty folder), so the
// report is the same whether or not gnuplot is installed here.
class NoGnuplot {
 public:
  NoGnuplot() {
    if (const char* p = std::getenv("PATH")) saved_ = p;
    const fs::path empty = kRoot.fresh("empty_path");
    fs::create_directories(empty);
    ::setenv("PATH", empty.c_str(), 1);
  }
  ~NoGnuplot() {
    if (saved_) ::setenv("PATH", saved_->c_str(), 1);
    else ::unsetenv("PATH");
  }
  NoGnuplot(const NoGnuplot&) = delete;
  NoGnuplot& operator=(const NoGnuplot&) = delete;

 private:
  std::optional<std::string> saved_;
};

// An algorithm's result in one world (the corridor): its steady collisions with their
// interval, the world's convergence epoch, and the capped counts.
AlgorithmResult corridor_result(Algorithm a, double collisions, double ci95, int convergence,
                                std::uint64_t capped_epochs = 0, std::uint64_t capped_trials = 0) {
  AlgorithmResult r;
  r.algorithm = a;
  r.steady_collisions = collisions;
  r.steady_collisions_ci95 = ci95;
  WorldResult w;
  w.convergence_epoch = convergence;
  r.worlds = {w};
  r.capped_epochs = capped_epochs;
  r.capped_test_trials = capped_trials;
  return r;
}

// Section 4.4's results at the three slip levels (satisficing and normalised softmax only).
PaperResults section_4_4() {
  PaperResults r;
  r.scale.learners = 4;
  r.scale.epochs = 300;
  r.scale.sections = {"4.4"};
  r.env_steps = 12345;
  r.corridor[0.6] = {corridor_result(Algorithm::Satisficing, 0.123456, 0.0456, 1200),
                     corridor_result(Algorithm::NormalizedSoftmax, 2.5, 1.26, -1, 3, 1)};
  CurvePoint c;
  c.epoch = 100;
  c.path_length_mean = 12.5;
  c.collisions_mean = 0.25;
  c.collisions_ci95 = 0.125;
  r.corridor[0.6][0].curve = {c};
  r.corridor[0.9] = {corridor_result(Algorithm::Satisficing, 0.05, 0.01, 800),
                     corridor_result(Algorithm::NormalizedSoftmax, 0.07, 0.02, 950)};
  r.corridor[0.99] = {corridor_result(Algorithm::Satisficing, 0, 0, -1),
                      corridor_result(Algorithm::NormalizedSoftmax, 1234.4, 56.7, 40)};
  return r;
}

TEST(PaperReport, Section44TableByHandAndOnlyTheSectionsAsked) {
  const NoGnuplot no_gnuplot;
  const fs::path out = kRoot.fresh("s44");
  const std::string md = write_paper_report(section_4_4(), out);
  // Learners 4 -> max(1, 4 / 10) = 1 learner a world in Section 4.3.
  EXPECT_NE(md.find("Scale: 4 learners per configuration in Sections 4.2 and 4.4, 1 learner per world in Section "
                    "4.3 (10 worlds a density), 300 learning epochs,"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Reproduce: `satsim bench paper --learners 4 --epochs 300 --sections 4.4`."), std::string::npos) << md;
  // Collisions at 3 significant digits ± the half-width at 2: 0.123456 -> 0.123, 0.0456 -> 0.046; 1.26 -> 1.3;
  // 1234.4 keeps its integer digits: 1234; 56.7 -> 57. A convergence epoch of -1 is "never".
  EXPECT_NE(md.find("| 0.60 | 0.123 ± 0.046 | 2.5 ± 1.3 | 1200 | never |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.90 | 0.05 ± 0.01 | 0.07 ± 0.02 | 800 | 950 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("| 0.99 | 0 ± 0 | 1234 ± 57 | never | 40 |\n"), std::string::npos) << md;
  EXPECT_NE(md.find("Capped by the safety cap, normalised (learning epochs / test trials): rc 0.60 3 / 1; rc 0.90 "
                    "0 / 0; rc 0.99 0 / 0.\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("## Cost\n\n12345 environment steps."), std::string::npos);
  // Neither Section 4.2 nor 4.3 was asked for: no table, no interval note, no CSV of theirs.
  EXPECT_EQ(md.find("## Section 4.2"), std::string::npos);
  EXPECT_EQ(md.find("## Section 4.3"), std::string::npos);
  EXPECT_EQ(md.find("Intervals:"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "section4_2_table.csv"));
  EXPECT_FALSE(fs::exists(out / "section4_3_density.csv"));
  // The corridor's curves are written for 4.4 too: the one curve point given, rc as two decimals.
  EXPECT_EQ(read_file(out / "section4_2_curves.csv"),
            "rc,algorithm,epoch,path_length_mean,collisions_mean,collisions_ci95\n"
            "0.60,satisficing,100,12.5,0.25,0.125\n");
  EXPECT_EQ(read_file(out / "report.md"), md);
}

// Section 4.2's three learners at the three slip levels (2 learners, 100 epochs), no curves.
PaperResults section_4_2() {
  PaperResults r;
  r.scale.learners = 2;
  r.scale.epochs = 100;
  r.scale.sections = {"4.2"};
  for (double rc : {0.6, 0.9, 0.99})
    r.corridor[rc] = {corridor_result(Algorithm::Satisficing, 0.5, 0.1, 10), corridor_result(Algorithm::Softmax, 0.25, 0.1, 20),
                      corridor_result(Algorithm::Greedy, 0.125, 0.1, 30)};
  return r;
}

// Section 4.2 with its controls: the reference policies' rows under each metric's learners,
// rounded as the learners' (3 significant digits, integer digits kept), a policy that never
// reaches the goal as "never", and their CSV rows without a paper value or convergence epoch.
TEST(PaperReport, Section42ControlsSitUnderTheLearners) {
  const NoGnuplot no_gnuplot;
  PaperResults r = section_4_2();
  const double never = std::numeric_limits<double>::infinity();
  r.corridor_reference[0.6] = {{161742.17, 279.33}, {75.748, 2.7175}};
  r.corridor_reference[0.9] = {{34.719, 0.31790}, {35.102, 0.31611}};
  r.corridor_reference[0.99] = {{never, never}, {30.419, 0.027095}};
  const fs::path out = kRoot.fresh("s42");
  const std::string md = write_paper_report(r, out);
  const std::string path_rows = "| path length | greedy | 1000 | 0 ± 0 | 40 | 0 ± 0 | 35 | 0 ± 0 |\n"
                                "| path length | control: optimal policy, solved | – | 161742 | – | 34.7 | – | never |\n"
                                "| path length | control: fewest-collision policy, solved | – | 75.7 | – | 35.1 | – | 30.4 |\n"
                                "| collisions | satisficing |";
  EXPECT_NE(md.find(path_rows), std::string::npos) << md;
  EXPECT_NE(md.find("| collisions | greedy | 45 | 0.125 ± 0.1 | 0.2 | 0.125 ± 0.1 | 0.03 | 0.125 ± 0.1 |\n"
                    "| collisions | control: optimal policy, solved | – | 279 | – | 0.318 | – | never |\n"
                    "| collisions | control: fewest-collision policy, solved | – | 2.72 | – | 0.316 | – | 0.0271 |\n\n"
                    "The two controls are solved exactly"),
            std::string::npos)
      << md;
  const std::string csv = read_file(out / "section4_2_table.csv");
  EXPECT_NE(csv.find("path_length,optimal_policy,0.60,,161742.17,\npath_length,optimal_policy,0.90,,34.719,\n"
                     "path_length,optimal_policy,0.99,,inf,\n"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("collisions,fewest_collision_policy,0.99,,0.027095,\n"), std::string::npos) << csv;
  // Results without the references (an older reader's) have no control rows.
  r.corridor_reference.erase(0.9);
  const std::string bare = write_paper_report(r, kRoot.fresh("s42_bare"));
  EXPECT_EQ(bare.find("control:"), std::string::npos);
  EXPECT_EQ(bare.find("The two controls"), std::string::npos);
}

TEST(PaperReport, AMissingConfigurationIsNamed) {
  const NoGnuplot no_gnuplot;
  PaperResults no_rc09 = section_4_4();
  no_rc09.corridor.erase(0.9);
  EXPECT_EQ(test::input_error_of([&] { write_paper_report(no_rc09, kRoot.fresh("missing_rc")); }),
            "<bench paper>: the sweep results lack Section 4.2's rc 0.90");
  // An algorithm without worlds counts as missing too.
  PaperResults empty = section_4_4();
  empty.corridor[0.99][1].worlds.clear();
  EXPECT_EQ(test::input_error_of([&] { write_paper_report(empty, kRoot.fresh("missing_worlds")); }),
            "<bench paper>: the sweep results lack normalized_softmax at rc 0.99");
}

// A density's result: three worlds (path, collisions, convergence) and the capped epochs.
AlgorithmResult density_result(Algorithm a, std::vector<std::array<double, 3>> worlds, std::uint64_t capped_epochs,
                               std::uint64_t capped_trials) {
  AlgorithmResult r;
  r.algorithm = a;
  for (const auto& [path, collisions, convergence] : worlds) {
    WorldResult w;
    w.steady_path_length = path;
    w.steady_collisions = collisions;
    w.convergence_epoch = static_cast<int>(convergence);
    r.worlds.push_back(w);
  }
  r.capped_epochs = capped_epochs;
  r.capped_test_trials = capped_trials;
  return r;
}

// Section 4.3's results: the same worlds at every density and slip level (2 x 7 configurations).
PaperResults section_4_3() {
  PaperResults r;
  r.scale.learners = 25;
  r.scale.epochs = 300;
  r.scale.sections = {"4.3"};
  for (const double rc : {0.6, 0.99})
    for (const int n : {5, 15, 25, 35, 45, 55, 65})
      r.random_worlds[{rc, n}] = {
          density_result(Algorithm::Satisficing, {{10, 1, 100}, {12, 2, 200}, {14, 3, 300}}, 1, 0),
          density_result(Algorithm::Softmax, {{20, 0, 400}, {20, 0, -1}, {20, 0, -1}}, 2, 1)};
  return r;
}

// Section 4.3's controls: one row a density in (rc, obstacles) order, rounded as the tables,
// "never" for a policy that never reaches the goal, and their CSV; none without references.
TEST(PaperReport, Section43ControlsByHand) {
  const NoGnuplot no_gnuplot;
  PaperResults r = section_4_3();
  const fs::path bare_out = kRoot.fresh("s43_bare");
  const std::string bare = write_paper_report(r, bare_out);
  EXPECT_EQ(bare.find("Controls, solved"), std::string::npos);
  EXPECT_TRUE(fs::exists(bare_out / "section4_3_density.csv"));
  EXPECT_FALSE(fs::exists(bare_out / "section4_3_controls.csv"));
  for (const auto& [key, unused] : r.random_worlds) r.random_reference[key] = {{30.4, 0.015625}, {30.45, 0.0155}};
  r.random_reference[{0.6, 25}] = {{33970.4, 34.83}, {71.84, 2.916}};
  r.random_reference[{0.6, 65}].optimal.steps = std::numeric_limits<double>::infinity();
  const fs::path out = kRoot.fresh("s43_controls");
  const std::string md = write_paper_report(r, out);
  EXPECT_NE(md.find("| rc | obstacles | optimal policy path | optimal policy collisions | fewest-collision policy path "
                    "| fewest collisions |\n|---|---|---|---|---|---|\n| 0.60 | 5 | 30.4 | 0.0156 | 30.4 | 0.0155 |\n"
                    "| 0.60 | 15 | 30.4 | 0.0156 | 30.4 | 0.0155 |\n| 0.60 | 25 | 33970 | 34.8 | 71.8 | 2.92 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| 0.60 | 65 | never | 0.0156 | 30.4 | 0.0155 |\n| 0.99 | 5 |"), std::string::npos) << md;
  const std::string csv = read_file(out / "section4_3_controls.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n', csv.find('\n') + 1) + 1),
            "rc,obstacles,optimal_path_length,optimal_collisions,fewest_collision_path_length,fewest_collisions\n"
            "0.60,5,30.4,0.015625,30.45,0.0155\n");
}

TEST(PaperReport, Section43TableAndDensityCsvByHand) {
  const NoGnuplot no_gnuplot;
  const fs::path out = kRoot.fresh("s43");
  const std::string md = write_paper_report(section_4_3(), out);
  // Satisficing: path {10, 12, 14} mean 12, sd sqrt(8 / 2) = 2; collisions {1, 2, 3} mean 2, sd 1; convergence
  // {100, 200, 300} mean 200, sd 100, 3 worlds. Softmax: path 20, collisions 0, sd 0; convergence in 1 world: 400.
  const std::string csv = read_file(out / "section4_3_density.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n', csv.find('\n') + 1) + 1),
            "rc,obstacles,algorithm,path_length_mean,path_length_sd,collisions_mean,collisions_sd,"
            "convergence_epoch_mean,convergence_epoch_sd,worlds_converged\n0.60,5,satisficing,12,2,2,1,200,100,3\n");
  // A block of 7 densities per rc and algorithm: after 0.60 satisficing's seven rows come softmax's.
  EXPECT_NE(csv.find("\n0.60,65,satisficing,12,2,2,1,200,100,3\n0.60,5,softmax,20,0,0,0,400,0,1\n"),
            std::string::npos)
      << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 2 * 7);
  // Softmax converged in 1 of 3 worlds (said); the ratio of the convergence means is 400 / 200 = 2.
  EXPECT_NE(md.find("| 0.99 | 5 | 12 ± 2 | 20 ± 0 | 2 ± 1 | 0 ± 0 | 200 ± 100 | 400 ± 0 (1 worlds) | 2 |\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Mean convergence ratio softmax / satisficing over all densities and slip levels: 2 "),
            std::string::npos);
  // Capped, summed over the 14 configurations: satisficing 14 x 1 / 0, softmax 14 x 2 / 14 x 1.
  EXPECT_NE(md.find("(learning epochs / test trials): satisficing 14 / 0; softmax 28 / 14.\n"), std::string::npos)
      << md;
  // 25 learners -> 25 / 10 = 2 a world; the interval note speaks of Section 4.3 only.
  EXPECT_NE(md.find(", 2 learners per world in Section 4.3"), std::string::npos);
  EXPECT_NE(md.find("Intervals: `a ± b` in the Section 4.3 table"), std::string::npos);
  EXPECT_EQ(md.find("Figure 4"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "section4_2_curves.csv"));
}

// Figure 6 spans orders of magnitude (softmax's safe-zone paths beside satisficing's hundred
// steps), so its axis is logarithmic from 10 steps and its bars are cut there, not at 0; Figure 5
// stays linear from 0. The scripts are only written where gnuplot is found.
TEST(PaperReport, Figure6IsLogarithmicFrom10AndFigure5LinearFrom0) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const fs::path out = kRoot.fresh("figure_axes");
  const std::string md = write_paper_report(section_4_3(), out);
  EXPECT_EQ(md.find("Some plots failed"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "fig6_path_rc0.60.png"));
  const std::string fig6 = read_file(out / "fig6_path_rc0.60.gp");
  EXPECT_NE(fig6.find("\nset logscale y\n"), std::string::npos) << fig6;
  EXPECT_NE(fig6.find("\nset yrange [10:*]\n"), std::string::npos) << fig6;
  EXPECT_NE(fig6.find(":4:($4 - $5 > 10 ? $4 - $5 : 10):($4 + $5)"), std::string::npos) << fig6;
  EXPECT_NE(fig6.find("log scale'"), std::string::npos) << fig6;
  EXPECT_NE(md.find("non-negative; Figure 6's axis is logarithmic and its bars stop at 10."), std::string::npos) << md;
  const std::string fig5 = read_file(out / "fig5_path_rc0.99.gp");
  EXPECT_EQ(fig5.find("logscale"), std::string::npos) << fig5;
  EXPECT_NE(fig5.find("\nset yrange [0:*]\n"), std::string::npos) << fig5;
  EXPECT_NE(fig5.find(":4:($4 - $5 > 0 ? $4 - $5 : 0):($4 + $5)"), std::string::npos) << fig5;
}

// Figure 4's collisions span early trials' thousands and the steady state's hundredths, so its
// axis is logarithmic from 0.001, where its line and band stop; the interval note says so.
TEST(PaperReport, Figure4IsLogarithmicFromAThousandth) {
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  PaperResults r = section_4_2();
  CurvePoint c;
  c.epoch = 100;
  c.collisions_mean = 2500;
  c.collisions_ci95 = 100;
  r.corridor[0.99][0].curve = {c};
  c.epoch = 200;
  c.collisions_mean = 0.03;
  c.collisions_ci95 = 0.05;
  r.corridor[0.99][0].curve.push_back(c);
  const fs::path out = kRoot.fresh("figure4_axis");
  const std::string md = write_paper_report(r, out);
  EXPECT_EQ(md.find("Some plots failed"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(out / "fig4_collisions_rc0.99.png"));
  EXPECT_NE(md.find("a mean or band end below 0.001 is drawn at 0.001."), std::string::npos) << md;
  const std::string fig4 = read_file(out / "fig4_collisions_rc0.99.gp");
  EXPECT_NE(fig4.find("\nset logscale y\nset yrange [0.001:*]\n"), std::string::npos) << fig4;
  EXPECT_NE(fig4.find(":($5 - $6 > 0.001 ? $5 - $6 : 0.001):($5 + $6 > 0.001 ? $5 + $6 : 0.001) with filledcurves"),
            std::string::npos)
      << fig4;
  EXPECT_NE(fig4.find(":($5 > 0.001 ? $5 : 0.001) with lines"), std::string::npos) << fig4;
}

TEST(PaperReport, WithoutGnuplotTheReportSaysSoAndDrawsNoPlots) {
  const NoGnuplot no_gnuplot;
  const fs::path out = kRoot.fresh("no_gnuplot");
  // Section 4.3 has Figures 5-8 to plot, when gnuplot is found.
  const std::string md = write_paper_report(section_4_3(), out);
  const std::string note =
      "\nNo PNG plots: gnuplot is not installed (`apt-get install gnuplot-nox`); the CSVs hold the data.\n";
  ASSERT_GE(md.size(), note.size());
  EXPECT_EQ(md.substr(md.size() - note.size()), note);
  EXPECT_EQ(read_file(out / "report.md"), md);  // the note is in the file too
  for (const auto& e : fs::directory_iterator(out)) {  // no plot, no gnuplot script
    EXPECT_NE(e.path().extension(), ".png") << e.path();
    EXPECT_NE(e.path().extension(), ".gp") << e.path();
  }
  EXPECT_TRUE(fs::exists(out / "section4_3_density.csv"));  // the data still stands
}

}  // namespace
}  // namespace satsim::runner
