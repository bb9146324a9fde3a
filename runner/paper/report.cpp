// `satsim bench paper`'s report from the sweep results (runner/paper/report.h).

#include "runner/paper/report.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "config/gridworld_scenario.h"
#include "core/input_error.h"
#include "core/number_text.h"
#include "runner/gridworld/outputs.h"
#include "runner/output/output_set.h"
#include "runner/stats/statistics.h"

namespace satsim::runner {
namespace {

using learner::Algorithm;

// Significant digits in the report: three for a value, two for a spread.
constexpr int kDigits = 3, kSpreadDigits = 2;

// A reference policy's solved figure in a table: "never" when it does not reach the goal.
std::string solved_number(double v) { return std::isfinite(v) ? report_number(v, kDigits) : "never"; }

constexpr std::array<double, 3> kRc42 = {0.6, 0.9, 0.99};
constexpr std::array<double, 2> kRc43 = {0.6, 0.99};
constexpr std::array<int, 7> kDensities = {5, 15, 25, 35, 45, 55, 65};

// Figure 4's collision axis is logarithmic from this floor: early test trials run until the goal and
// collide thousands of times, which on a linear axis flattens the steady state's hundredths.
constexpr double kFigure4Floor = 0.001;

// Figures 5-8, one line per algorithm over the densities of section4_3_density.csv.
struct DensityFigure {
  const char* file;
  const char* number;  // "Figure 6", as the title and the interval note name it
  const char* rc;
  int column;           // of the mean in section4_3_density.csv; its sd follows
  bool converged_only;  // the convergence epoch: only where a world converged (column 10 > 0)
  const char* title;    // after the number
  const char* ylabel;
  // 0: a linear axis from 0. Else a logarithmic axis from this value, for a figure whose means span
  // orders of magnitude (Figure 6: softmax's safe-zone paths beside satisficing's hundred steps).
  double log_floor;
};
constexpr const char* kPathLabel = "path length per test trial (steps)";
constexpr std::array<DensityFigure, 4> kDensityFigures = {{
    {"fig5_path_rc0.99", "Figure 5", "0.99", 4, false, "path length, rc = 0.99", kPathLabel, 0},
    {"fig6_path_rc0.60", "Figure 6", "0.60", 4, false, "path length, rc = 0.60", kPathLabel, 10},
    {"fig7_collisions_rc0.99", "Figure 7", "0.99", 6, false, "collisions, rc = 0.99", "collisions per test trial", 0},
    {"fig8_convergence_rc0.99", "Figure 8", "0.99", 8, true, "convergence epoch, rc = 0.99 (worlds that converged)",
     "convergence epoch (learning epochs)", 0}}};

// A gnuplot expression that is `expr`, or `low` where expr is below it: where a figure's bars and bands stop.
std::string at_least(const std::string& expr, const std::string& low) {
  return "(" + expr + " > " + low + " ? " + expr + " : " + low + ")";
}

// The paper's Section 4.2 table (steady state), [metric][algorithm][rc].
struct PaperRow {
  const char* algorithm;
  std::array<double, 3> path, collisions;
};
constexpr std::array<PaperRow, 3> kPaper42 = {{{"satisficing", {100, 50, 35}, {20, 0.3, 0.03}},
                                               {"softmax", {2100, 40, 35}, {100, 0.4, 0.1}},
                                               {"greedy", {1000, 40, 35}, {45, 0.2, 0.03}}}};

std::string rc_tag(double rc) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%.2f", rc);
  return buf;
}

const AlgorithmResult* find(const std::vector<AlgorithmResult>& rs, Algorithm a) {
  for (const auto& r : rs)
    if (r.algorithm == a) return &r;
  return nullptr;
}

// The results of a configuration the report needs; a missing one is a folder made by
// other sweep files than the bench's.
template <typename Key>
const std::vector<AlgorithmResult>& need(const std::map<Key, std::vector<AlgorithmResult>>& m, const Key& key,
                                         const std::string& what) {
  const auto it = m.find(key);
  if (it == m.end()) throw InputError({"<bench paper>", 0, 0}, "", "the sweep results lack " + what);
  return it->second;
}

const AlgorithmResult* need(const std::vector<AlgorithmResult>& rs, Algorithm a, const std::string& what) {
  const AlgorithmResult* r = find(rs, a);
  if (r == nullptr || r->worlds.empty())
    throw InputError({"<bench paper>", 0, 0}, "",
                     "the sweep results lack " + std::string(learner::algorithm_name(a)) + " at " + what);
  return r;
}

// "mean ± half-width of its 95 % t-interval".
std::string with_interval(double mean, double ci95) {
  return report_number(mean, kDigits) + " ± " + report_number(ci95, kSpreadDigits);
}

// The agreement rule of the map-sensitivity study, said once in the report.
constexpr double kAgreementFraction = 0.25;
bool agrees(double ours, double paper) { return std::abs(ours - paper) <= kAgreementFraction * paper; }

std::string percent_of(std::uint64_t part, double whole) {
  return whole > 0 ? report_number(100.0 * static_cast<double>(part) / whole, kDigits) + " %" : std::string("–");
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Writes a gnuplot script next to the CSVs and runs it; returns false when gnuplot failed.
bool plot(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  OutputSet s;
  s.add(name + ".gp", "set terminal pngcairo size 720,480 noenhanced\nset output '" + name + ".png'\n" +
                          "set datafile separator ','\nset key outside top center horizontal\n" + script);
  s.write_to(dir);
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + name + ".gp' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

// The Section 4.2 table on each member of the corridor-world family, beside the paper's,
// and which members agree with it.
std::string corridor_family_section(const PaperResults& results) {
  const std::size_t members = results.map_members.size();
  const int k = results.scale.learners_per_member();
  const Algorithm algorithms[2] = {Algorithm::Satisficing, Algorithm::Softmax};
  std::ostringstream md;
  md << "## How much the Section 4.2 table depends on the map: the corridor-world family\n\n"
     << "The paper describes its world in words only; each member below fits them (docs/results/corridor-family.md "
        "says how the default, M1, was chosen before any run). Satisficing (sat) and softmax (soft), "
     << k << " learners a member, γ = 0.95, the same protocol. Each cell: mean ± 95 % t-interval half-width across "
        "learners; ✓ marks a value within "
     << report_number(100 * kAgreementFraction, 2) << " % of the paper's.\n\n";
  for (std::size_t m = 0; m < members; ++m) md << "- M" << m + 1 << ": `" << results.map_members[m] << "`\n";
  std::vector<int> sat_soft_09;  // members with both at rc 0.9 within the rule
  for (int metric = 0; metric < 2; ++metric) {
    md << "\n" << (metric == 0 ? "Path length (steps per test trial)" : "Collisions per test trial") << ":\n\n| member";
    for (double rc : kRc42) md << " | sat rc " << report_number(rc, 2) << " | soft rc " << report_number(rc, 2);
    md << " |\n|---|---|---|---|---|---|---|\n| paper";
    for (std::size_t i = 0; i < kRc42.size(); ++i)
      for (std::size_t a = 0; a < 2; ++a)
        md << " | " << report_number(metric == 0 ? kPaper42[a].path[i] : kPaper42[a].collisions[i], kDigits);
    md << " |\n";
    std::array<int, 6> agreeing{};
    for (std::size_t m = 0; m < members; ++m) {
      md << "| M" << m + 1;
      bool both_09 = true;
      for (std::size_t i = 0; i < kRc42.size(); ++i) {
        const auto& rs = need(results.maps, std::make_pair(m, kRc42[i]),
                              "member M" + std::to_string(m + 1) + " at rc " + rc_tag(kRc42[i]));
        for (std::size_t a = 0; a < 2; ++a) {
          const AlgorithmResult* r = need(rs, algorithms[a], "member M" + std::to_string(m + 1));
          const double ours = metric == 0 ? r->steady_path_length : r->steady_collisions;
          const double paper = metric == 0 ? kPaper42[a].path[i] : kPaper42[a].collisions[i];
          const bool ok = agrees(ours, paper);
          agreeing[i * 2 + a] += ok ? 1 : 0;
          if (kRc42[i] == 0.9) both_09 &= ok;
          md << " | " << with_interval(ours, metric == 0 ? r->steady_path_length_ci95 : r->steady_collisions_ci95)
             << (ok ? " ✓" : "");
        }
      }
      md << " |\n";
      if (metric == 0 && both_09) sat_soft_09.push_back(static_cast<int>(m + 1));
    }
    md << "| agree";
    for (int n : agreeing) md << " | " << n << " of " << members;
    md << " |\n";
  }
  md << "\nMembers where satisficing and softmax at rc 0.9 are both within "
     << report_number(100 * kAgreementFraction, 2) << " % of the paper's 50 and 40 steps: ";
  if (sat_soft_09.empty()) md << "none";
  for (std::size_t i = 0; i < sat_soft_09.size(); ++i) md << (i ? ", " : "") << "M" << sat_soft_09[i];
  md << " (" << sat_soft_09.size() << " of " << members << ").\n\nCapped by the safety cap (learning epochs / test "
        "trials), members with any:";
  bool any = false;
  for (std::size_t m = 0; m < members; ++m)
    for (double rc : kRc42)
      for (const auto& r : results.maps.at({m, rc}))
        if (r.capped_epochs > 0 || r.capped_test_trials > 0) {
          md << (any ? "; " : " ") << "M" << m + 1 << " " << learner::algorithm_name(r.algorithm) << " rc "
             << report_number(rc, 2) << ": " << r.capped_epochs << " / " << r.capped_test_trials;
          any = true;
        }
  md << (any ? ".\n\n" : " none.\n\n");
  return md.str();
}

// " --sections ..." when the report covers other sections than the bench's default ones.
std::string sections_flag(const PaperScale& scale) {
  if (scale.sections == PaperScale{}.sections) return "";
  std::string flag = " --sections";
  for (const std::string& s : scale.sections) flag += " " + s;
  return flag;
}

}  // namespace

std::string write_paper_report(const PaperResults& results, const std::filesystem::path& out) {
  const PaperScale& scale = results.scale;
  const int k42 = scale.learners;
  const int k43 = scale.learners_per_world();
  const int epochs = scale.epochs;
  auto want = [&](const char* s) { return scale.wants(s); };
  OutputSet files;
  std::ostringstream md;
  const std::string worlds = std::to_string(kPaperWorldsPerDensity);
  md << "# satsim reproduction of the paper's Section 4\n\n"
     << "Scale: " << k42 << " learners per configuration in Sections 4.2 and 4.4, " << k43
     << (k43 == 1 ? " learner" : " learners") << " per world in Section 4.3 (" << worlds << " worlds a density), "
     << epochs << " learning epochs, a test trial every 100 epochs. The paper used 1000 learners.\n"
     << "Protocol: the paper's. Learning epochs start on a random open cell and test trials on the start cell, and "
        "both run until the goal, with a safety cap of "
     << config::kSafetyStepCap << " steps (every capped epoch and trial is counted below).\n"
     << "Parameters are the paper's and were not tuned. Reproduce: `satsim bench paper --learners " << k42
     << " --epochs " << epochs << sections_flag(scale) << "`.\n\n";
  if (want("4.2") || want("4.3")) {
    md << "Intervals:";
    if (want("4.3"))
      md << " `a ± b` in the Section 4.3 table and the error bars of Figures 5–8 are the mean and one standard "
            "deviation across the "
         << worlds << " worlds of a density, as the paper's error bars.";
    if (want("4.3")) {
      md << " Bars stop at 0, as every quantity shown is non-negative";
      for (const DensityFigure& f : kDensityFigures)
        if (f.log_floor > 0)
          md << "; " << f.number << "'s axis is logarithmic and its bars stop at " << shortest_number(f.log_floor);
      md << ".";
    }
    if (want("4.2"))
      md << " The band in Figure 4 is the 95 % t-interval of the mean across learners. Its collision axis is "
            "logarithmic, so that the early trials' thousands and the steady state's hundredths both show; a mean or "
            "band end below " << shortest_number(kFigure4Floor) << " is drawn at " << shortest_number(kFigure4Floor)
         << ".";
    md << "\n\n";
  }

  // ---- Sections 4.2 and 4.4: the handcrafted corridor world.
  if (want("4.2") || want("4.4")) {
    std::map<double, std::vector<AlgorithmResult>> by_rc;
    std::string curves = "rc,algorithm,epoch,path_length_mean,collisions_mean,collisions_ci95\n";
    for (double rc : kRc42) {
      by_rc[rc] = need(results.corridor, rc, "Section 4.2's rc " + rc_tag(rc));
      for (const auto& res : by_rc[rc])
        for (const auto& c : res.curve)
          curves += rc_tag(rc) + "," + std::string(learner::algorithm_name(res.algorithm)) + "," +
                    std::to_string(c.epoch) + "," + shortest_number(c.path_length_mean) + "," +
                    shortest_number(c.collisions_mean) + "," + shortest_number(c.collisions_ci95) + "\n";
      const char* names[] = {"satisficing", "softmax", "greedy", "normalized_softmax"};
      for (const char* name : names) {
        const bool used = std::string(name) == "satisficing" ||
                          (std::string(name) == "normalized_softmax" ? want("4.4") : want("4.2"));
        if (used) need(by_rc[rc], *learner::parse_algorithm(name), "rc " + rc_tag(rc));
      }
    }
    files.add("section4_2_curves.csv", curves);
    if (want("4.2")) {
      md << "## Section 4.2: the default corridor world (γ = 0.95), steady state (mean of the last 10 test points)\n\n"
         << "The world is the default member of the corridor-world family (docs/results/corridor-family.md). `ours` is "
            "the mean across learners ± the half-width of its 95 % t-interval.\n\n"
         << "| metric | algorithm | rc 0.6 paper | rc 0.6 ours | rc 0.9 paper | rc 0.9 ours | rc 0.99 paper | rc 0.99 "
            "ours |\n|---|---|---|---|---|---|---|---|\n";
      std::string table = "metric,algorithm,rc,paper,ours,ours_convergence_epoch\n";
      // The controls beside the learners: no learner, the world's two reference policies solved exactly.
      const bool controls = std::all_of(kRc42.begin(), kRc42.end(),
                                        [&](double rc) { return results.corridor_reference.count(rc) > 0; });
      for (int metric = 0; metric < 2; ++metric) {
        const std::string metric_name = metric == 0 ? "path length" : "collisions";
        const std::string metric_key = metric == 0 ? "path_length" : "collisions";
        for (const auto& row : kPaper42) {
          md << "| " << metric_name << " | " << row.algorithm;
          for (std::size_t i = 0; i < kRc42.size(); ++i) {
            const auto* res = find(by_rc[kRc42[i]], *learner::parse_algorithm(row.algorithm));
            const double ours = metric == 0 ? res->steady_path_length : res->steady_collisions;
            const double paper = metric == 0 ? row.path[i] : row.collisions[i];
            const double ci = metric == 0 ? res->steady_path_length_ci95 : res->steady_collisions_ci95;
            md << " | " << report_number(paper, kDigits) << " | " << with_interval(ours, ci);
            table += metric_key + "," + row.algorithm + "," + rc_tag(kRc42[i]) + "," + report_number(paper, 6) + "," +
                     shortest_number(ours) + "," + std::to_string(res->worlds.front().convergence_epoch) + "\n";
          }
          md << " |\n";
        }
        for (int c = 0; controls && c < 2; ++c) {
          md << "| " << metric_name << " | control: " << (c == 0 ? "optimal policy" : "fewest-collision policy")
             << ", solved";
          for (double rc : kRc42) {
            const PaperResults::Reference& ref = results.corridor_reference.at(rc);
            const grid::PolicyOutcome& o = c == 0 ? ref.optimal : ref.fewest_collisions;
            const double v = metric == 0 ? o.steps : o.collisions;
            md << " | – | " << solved_number(v);
            table += metric_key + "," + (c == 0 ? "optimal_policy" : "fewest_collision_policy") + "," + rc_tag(rc) +
                     ",," + shortest_number(v) + ",\n";
          }
          md << " |\n";
        }
      }
      files.add("section4_2_table.csv", table);
      if (controls)
        md << "\nThe two controls are solved exactly from the world's slip model, with no learner "
              "(sim/gridworld/optimal_policy.h): the optimal policy (value iteration with the learners' γ and "
              "rewards) is what a converged Q-learner's greedy test trials do, and the fewest-collision policy "
              "expects the fewest collisions of any policy that reaches the goal. A learner far above the optimum's "
              "path where the optimum heads for the goal has not converged; none that reaches the goal can collide "
              "less than the fewest-collision policy.\n";
      md << "\nConvergence epoch (Section 4.3's rule, applied to this world):\n\n| algorithm | rc 0.6 | rc 0.9 | "
            "rc 0.99 |\n|---|---|---|---|\n";
      for (const auto& row : kPaper42) {
        md << "| " << row.algorithm;
        for (double rc : kRc42) {
          const int e = find(by_rc[rc], *learner::parse_algorithm(row.algorithm))->worlds.front().convergence_epoch;
          md << " | " << (e >= 0 ? std::to_string(e) : "never");
        }
        md << " |\n";
      }
      md << "\nLearning epochs and test trials stopped by the safety cap (learning epochs / test trials):\n\n"
            "| algorithm | rc 0.6 | rc 0.9 | rc 0.99 |\n|---|---|---|---|\n";
      for (const auto& row : kPaper42) {
        md << "| " << row.algorithm;
        for (double rc : kRc42) {
          const auto* res = find(by_rc[rc], *learner::parse_algorithm(row.algorithm));
          const double epochs_all = static_cast<double>(k42) * epochs;
          md << " | " << percent_of(res->capped_epochs, epochs_all) << " / "
             << percent_of(res->capped_test_trials, static_cast<double>(res->test_trials));
        }
        md << " |\n";
      }
      md << "\nFigure 4 (collisions per test trial against epoch, rc = 0.99, logarithmic axis): "
            "`fig4_collisions_rc0.99.png`, data in `section4_2_curves.csv`.\n\n";
    }
    if (want("4.4")) {
      md << "## Section 4.4: satisficing against softmax on normalised μA − μR\n\nSteady collisions are the mean "
            "across learners ± the half-width of its 95 % t-interval; a convergence epoch is read off the mean curve "
            "of the one world, so it has no interval.\n\n| rc | satisficing steady collisions | normalised steady "
            "collisions | satisficing convergence | normalised convergence |\n|---|---|---|---|---|\n";
      for (double rc : kRc42) {
        const auto* s = find(by_rc[rc], Algorithm::Satisficing);
        const auto* n = find(by_rc[rc], Algorithm::NormalizedSoftmax);
        auto ce = [](const AlgorithmResult* a) {
          const int e = a->worlds.front().convergence_epoch;
          return e >= 0 ? std::to_string(e) : std::string("never");
        };
        md << "| " << rc_tag(rc) << " | " << with_interval(s->steady_collisions, s->steady_collisions_ci95) << " | "
           << with_interval(n->steady_collisions, n->steady_collisions_ci95) << " | " << ce(s) << " | " << ce(n)
           << " |\n";
      }
      md << "\nCapped by the safety cap, normalised (learning epochs / test trials):";
      for (double rc : kRc42) {
        const auto* n = find(by_rc[rc], Algorithm::NormalizedSoftmax);
        md << " rc " << rc_tag(rc) << " " << n->capped_epochs << " / " << n->capped_test_trials
           << (rc == kRc42.back() ? ".\n" : ";");
      }
      md << "\nThe paper: \"for each value of rc, the satisficing algorithm produces fewer collisions more quickly "
            "than the normalized algorithm.\"\n\n";
    }
  }

  if (want("4.3")) {
    std::string table =
        "rc,obstacles,algorithm,path_length_mean,path_length_sd,collisions_mean,collisions_sd,"
        "convergence_epoch_mean,convergence_epoch_sd,worlds_converged\n";
    std::map<std::pair<double, int>, std::vector<AlgorithmResult>> res43;
    const auto& random_worlds = results.random_worlds;
    for (double rc : kRc43)
      for (int n : kDensities) {
        const std::string where = "Section 4.3's rc " + rc_tag(rc) + ", " + std::to_string(n) + " obstacles";
        const auto& density = need(random_worlds, std::make_pair(rc, n), where);
        need(density, Algorithm::Satisficing, where);
        need(density, Algorithm::Softmax, where);
        res43[{rc, n}] = density;
      }
    // One block of rows per rc and algorithm, densities in order: a figure's line is one block.
    for (double rc : kRc43)
      for (const auto& first : res43[{rc, kDensities.front()}])
        for (int n : kDensities) {
          const AlgorithmResult* a = need(res43[{rc, n}], first.algorithm, "Section 4.3's rc " + rc_tag(rc));
          // Error bars across the ten worlds, as the paper's figures.
          std::vector<double> p, c, conv;
          for (const auto& w : a->worlds) {
            p.push_back(w.steady_path_length);
            c.push_back(w.steady_collisions);
            if (w.convergence_epoch >= 0) conv.push_back(w.convergence_epoch);
          }
          const auto ps = summarize(p), cs = summarize(c), vs = summarize(conv);
          table += rc_tag(rc) + "," + std::to_string(n) + "," + std::string(learner::algorithm_name(a->algorithm)) +
                   "," + shortest_number(ps.mean) + "," + shortest_number(ps.sd) + "," +
                   shortest_number(cs.mean) + "," + shortest_number(cs.sd) + "," +
                   shortest_number(vs.mean) + "," + shortest_number(vs.sd) + "," +
                   std::to_string(conv.size()) + "\n";
        }
    files.add("section4_3_density.csv", table);
    md << "## Section 4.3: random worlds, γ = 0.995 (means over " << worlds << " worlds a density)\n\n"
       << "| rc | obstacles | sat path | soft path | sat collisions | soft collisions | sat convergence | soft "
          "convergence | ratio soft/sat |\n|---|---|---|---|---|---|---|---|---|\n";
    double ratio_sum = 0;
    int ratio_n = 0;
    for (double rc : kRc43)
      for (int n : kDensities) {
        const auto& v = res43[{rc, n}];
        const auto* s = find(v, Algorithm::Satisficing);
        const auto* f = find(v, Algorithm::Softmax);
        auto world_stat = [](const AlgorithmResult* a, int which) {
          std::vector<double> xs;
          for (const auto& w : a->worlds) {
            if (which == 2 && w.convergence_epoch < 0) continue;
            xs.push_back(which == 0 ? w.steady_path_length : which == 1 ? w.steady_collisions : w.convergence_epoch);
          }
          return summarize(xs);
        };
        auto pm = [&](const AlgorithmResult* a, int which) {
          const auto st = world_stat(a, which);
          if (st.n == 0) return std::string("never");
          return report_number(st.mean, kDigits) + " ± " + report_number(st.sd, kSpreadDigits) +
                 (which == 2 && st.n < a->worlds.size() ? " (" + std::to_string(st.n) + " worlds)" : "");
        };
        const auto sc = world_stat(s, 2), fc = world_stat(f, 2);
        std::string ratio = "–";
        if (sc.n > 0 && fc.n > 0 && sc.mean > 0) {
          ratio = report_number(fc.mean / sc.mean, kDigits);
          ratio_sum += fc.mean / sc.mean;
          ++ratio_n;
        }
        md << "| " << rc_tag(rc) << " | " << n << " | " << pm(s, 0) << " | " << pm(f, 0) << " | " << pm(s, 1)
           << " | " << pm(f, 1) << " | " << pm(s, 2) << " | " << pm(f, 2) << " | " << ratio << " |\n";
      }
    md << "\nMean convergence ratio softmax / satisficing over all densities and slip levels: "
       << (ratio_n > 0 ? report_number(ratio_sum / ratio_n, kDigits) : std::string("n/a"))
       << " (the paper: satisficing \"consistently reaches convergence more than twice as fast\", a ratio above "
          "2).\n\nCapped by the safety cap over all densities and slip levels (learning epochs / test trials):";
    for (const Algorithm a : {Algorithm::Satisficing, Algorithm::Softmax}) {
      std::uint64_t epochs_capped = 0, trials_capped = 0;
      for (const auto& [key, v] : res43) {
        epochs_capped += find(v, a)->capped_epochs;
        trials_capped += find(v, a)->capped_test_trials;
      }
      md << " " << learner::algorithm_name(a) << " " << epochs_capped << " / " << trials_capped
         << (a == Algorithm::Softmax ? "." : ";");
    }
    md << "\n\nFigures 5–8: `fig5_path_rc0.99.png`, `fig6_path_rc0.60.png`, `fig7_collisions_rc0.99.png`, "
          "`fig8_convergence_rc0.99.png`; data in `section4_3_density.csv`.\n\n";
    // The controls: the same worlds' reference policies, solved exactly with no learner.
    const bool controls = std::all_of(res43.begin(), res43.end(),
                                      [&](const auto& kv) { return results.random_reference.count(kv.first) > 0; });
    if (controls) {
      std::string csv = "rc,obstacles,optimal_path_length,optimal_collisions,fewest_collision_path_length,fewest_collisions\n";
      md << "Controls, solved exactly from the same worlds' slip models with no learner (as in Section 4.2), the mean "
            "over the " << worlds << " worlds of a density:\n\n| rc | obstacles | optimal policy path | optimal policy "
            "collisions | fewest-collision policy path | fewest collisions |\n|---|---|---|---|---|---|\n";
      for (const auto& [key, unused] : res43) {
        const PaperResults::Reference& ref = results.random_reference.at(key);
        md << "| " << rc_tag(key.first) << " | " << key.second << " | " << solved_number(ref.optimal.steps) << " | "
           << solved_number(ref.optimal.collisions) << " | " << solved_number(ref.fewest_collisions.steps) << " | "
           << solved_number(ref.fewest_collisions.collisions) << " |\n";
        csv += rc_tag(key.first) + "," + std::to_string(key.second) + "," + shortest_number(ref.optimal.steps) + "," +
               shortest_number(ref.optimal.collisions) + "," + shortest_number(ref.fewest_collisions.steps) + "," +
               shortest_number(ref.fewest_collisions.collisions) + "\n";
      }
      md << "\nData in `section4_3_controls.csv`.\n\n";
      files.add("section4_3_controls.csv", csv);
    }
  }
  if (want("maps")) md << corridor_family_section(results);
  md << "## Cost\n\n" << results.env_steps
     << " environment steps. (Wall time is printed when the runs run, not written here: this report depends on the "
        "runs' results only, whatever the thread count or sharding.)\n";
  files.add("report.md", md.str());
  files.write_to(out);

  // Plots: optional, from the CSVs just written.
  std::string note;
  if (!have_gnuplot()) {
    note = "\nNo PNG plots: gnuplot is not installed (`apt-get install gnuplot-nox`); the CSVs hold the data.\n";
  } else {
    bool ok = true;
    // Lower ends are cut at 0, or at a logarithmic axis's floor: a mean minus its spread below 0 is no value the
    // quantity can take.
    if (want("4.2")) {
      const std::string low = shortest_number(kFigure4Floor);
      ok &= plot(out, "fig4_collisions_rc0.99",
                 "set title \"Figure 4: collisions per test trial, corridor world, rc = 0.99\\nmean over " +
                     std::to_string(k42) + " learners, band: 95 % t-interval; below " + low + " drawn at " + low +
                     "\"\nset xlabel 'learning epochs completed'\nset ylabel 'collisions per test trial (log scale)'\n"
                     "set logscale y\nset yrange [" + low + ":*]\nset format y '%g'\n"
                     "set style fill transparent solid 0.2 noborder\n"
                     "names = 'satisficing softmax greedy'\n"
                     "at(i) = strcol(1) eq '0.99' && strcol(2) eq word(names, i)\n"
                     "plot for [i=1:3] 'section4_2_curves.csv' using (at(i) ? $3 : 1/0):" +
                     at_least("$5 - $6", low) + ":" + at_least("$5 + $6", low) +
                     " with filledcurves lc i notitle, \\\n"
                     "     for [i=1:3] 'section4_2_curves.csv' using (at(i) ? $3 : 1/0):" + at_least("$5", low) +
                     " with lines lc i lw 2 title word(names, i)\n");
    }
    if (want("4.3")) {
      for (const DensityFigure& f : kDensityFigures) {
        const std::string col = std::to_string(f.column), mean = "$" + col, sd = "$" + std::to_string(f.column + 1);
        const std::string shown = "strcol(1) eq '" + std::string(f.rc) + "'" + (f.converged_only ? " && $10 > 0" : "");
        const bool log_axis = f.log_floor > 0;
        const std::string low = log_axis ? shortest_number(f.log_floor) : "0";
        ok &= plot(out, f.file,
                   std::string("set title \"") + f.number + ": " + f.title + "\\nmean over " + worlds +
                       " worlds, bars: ± 1 sd across worlds" + (log_axis ? ", cut at " + low : "") + "\"\n" +
                       "set xlabel 'obstacles (of 256 cells)'\nset ylabel '" + f.ylabel +
                       (log_axis ? ", log scale" : "") + "'\nset xrange [0:70]\n" +
                       (log_axis ? "set logscale y\nset format y '%g'\n" : "") + "set yrange [" + low +
                       ":*]\nnames = 'satisficing softmax'\n" +
                       // Each algorithm 0.6 obstacles off its density, so the two bars do not overlap.
                       "plot for [i=1:2] 'section4_3_density.csv' using (" + shown +
                       " && strcol(3) eq word(names, i) ? $2 + 1.2 * i - 1.8 : 1/0):" + col + ":" +
                       at_least(mean + " - " + sd, low) + ":(" + mean + " + " + sd +
                       ") with yerrorlines lc i title word(names, i)\n");
      }
    }
    if (!ok) note = "\nSome plots failed: see the .gp scripts in this folder.\n";
  }
  if (!note.empty()) {
    OutputSet n;
    n.add("report.md", md.str() + note);
    n.write_to(out);
  }
  return md.str() + note;
}

}  // namespace satsim::runner
