// `satsim bench paper`'s report from the sweep results (see bench_paper_report.h).

#include "app/bench_paper_report.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "runner/gridworld_outputs.h"
#include "runner/output_set.h"
#include "runner/statistics.h"

namespace satsim::app {
namespace {

using learner::Algorithm;
using runner::AlgorithmResult;

constexpr std::array<double, 3> kRc42 = {0.6, 0.9, 0.99};
constexpr std::array<double, 2> kRc43 = {0.6, 0.99};
constexpr std::array<int, 7> kDensities = {5, 15, 25, 35, 45, 55, 65};

// The paper's Section 4.2 table (steady state), [metric][algorithm][rc].
struct PaperRow {
  const char* algorithm;
  std::array<double, 3> path, collisions;
};
constexpr std::array<PaperRow, 3> kPaper42 = {{{"satisficing", {100, 50, 35}, {20, 0.3, 0.03}},
                                               {"softmax", {2100, 40, 35}, {100, 0.4, 0.1}},
                                               {"greedy", {1000, 40, 35}, {45, 0.2, 0.03}}}};

std::string num(double v, int precision = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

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

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

// Writes a gnuplot script next to the CSVs and runs it; returns false when gnuplot failed.
bool plot(const std::filesystem::path& dir, const std::string& name, const std::string& script) {
  runner::OutputSet s;
  s.add(name + ".gp", "set terminal pngcairo size 720,480 noenhanced\nset output '" + name + ".png'\n" +
                          "set datafile separator ','\nset key outside top center horizontal\n" + script);
  s.write_to(dir);
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot '" + name + ".gp' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

std::string write_paper_report(const runner::PaperResults& results, const std::filesystem::path& out) {
  const runner::PaperScale& scale = results.scale;
  const int k42 = scale.learners;
  const int k43 = scale.learners_per_world();
  const int epochs = scale.epochs;
  auto want = [&](const char* s) { return scale.wants(s); };
  runner::OutputSet files;
  std::ostringstream md;
  md << "# satsim reproduction of the paper's Section 4\n\n"
     << "Scale: " << k42 << " learners per configuration in Sections 4.2 and 4.4, " << k43
     << " learners per world in Section 4.3 (10 worlds a density), " << epochs
     << " learning epochs, a test trial every 100 epochs. The paper used 1000 learners.\n"
     << "Parameters are the paper's and were not tuned. Reproduce: `satsim bench paper --learners " << k42
     << " --epochs " << epochs << "`.\n\n";

  // ---- Sections 4.2 and 4.4: the handcrafted corridor world.
  if (want("4.2") || want("4.4")) {
    std::map<double, std::vector<AlgorithmResult>> by_rc;
    std::string curves = "rc,algorithm,epoch,path_length_mean,collisions_mean,collisions_ci95\n";
    for (double rc : kRc42) {
      by_rc[rc] = need(results.corridor, rc, "Section 4.2's rc " + rc_tag(rc));
      for (const auto& res : by_rc[rc])
        for (const auto& c : res.curve)
          curves += rc_tag(rc) + "," + std::string(learner::algorithm_name(res.algorithm)) + "," +
                    std::to_string(c.epoch) + "," + runner::csv_number(c.path_length_mean) + "," +
                    runner::csv_number(c.collisions_mean) + "," + runner::csv_number(c.collisions_ci95) + "\n";
      const char* names[] = {"satisficing", "softmax", "greedy", "normalized_softmax"};
      for (const char* name : names) {
        const bool used = std::string(name) == "satisficing" ||
                          (std::string(name) == "normalized_softmax" ? want("4.4") : want("4.2"));
        if (used) need(by_rc[rc], *learner::parse_algorithm(name), "rc " + rc_tag(rc));
      }
    }
    files.add("section4_2_curves.csv", curves);
    if (want("4.2")) {
      md << "## Section 4.2: the corridor world (γ = 0.95), steady state (mean of the last 10 test points)\n\n"
         << "| metric | algorithm | rc 0.6 paper | rc 0.6 ours | rc 0.9 paper | rc 0.9 ours | rc 0.99 paper | rc 0.99 "
            "ours |\n|---|---|---|---|---|---|---|---|\n";
      std::string table = "metric,algorithm,rc,paper,ours,ours_convergence_epoch\n";
      for (int metric = 0; metric < 2; ++metric)
        for (const auto& row : kPaper42) {
          md << "| " << (metric == 0 ? "path length" : "collisions") << " | " << row.algorithm;
          for (std::size_t i = 0; i < kRc42.size(); ++i) {
            const auto* res = find(by_rc[kRc42[i]], *learner::parse_algorithm(row.algorithm));
            const double ours = metric == 0 ? res->steady_path_length : res->steady_collisions;
            const double paper = metric == 0 ? row.path[i] : row.collisions[i];
            md << " | " << num(paper) << " | " << num(ours);
            table += std::string(metric == 0 ? "path_length" : "collisions") + "," + row.algorithm + "," +
                     rc_tag(kRc42[i]) + "," + num(paper, 6) + "," + runner::csv_number(ours) + "," +
                     std::to_string(res->worlds.front().convergence_epoch) + "\n";
          }
          md << " |\n";
        }
      files.add("section4_2_table.csv", table);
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
      md << "\nLearning epochs stopped by the learning step cap (the paper runs each epoch to the goal; a cap keeps a "
            "learner stuck in a safe zone from running forever):\n\n| algorithm | rc 0.6 | rc 0.9 | rc 0.99 |\n"
            "|---|---|---|---|\n";
      for (const auto& row : kPaper42) {
        md << "| " << row.algorithm;
        for (double rc : kRc42) {
          const auto* res = find(by_rc[rc], *learner::parse_algorithm(row.algorithm));
          const double epochs_all = static_cast<double>(k42) * epochs;
          md << " | " << num(100.0 * static_cast<double>(res->capped_epochs) / epochs_all) << " %";
        }
        md << " |\n";
      }
      md << "\nFigure 4 (collisions per test trial against epoch, rc = 0.99): `fig4_collisions_rc0.99.png`, data "
            "in `section4_2_curves.csv`.\n\n";
    }
    if (want("4.4")) {
      md << "## Section 4.4: satisficing against softmax on normalised μA − μR\n\n| rc | satisficing steady "
            "collisions | normalised steady collisions | satisficing convergence | normalised convergence |\n"
            "|---|---|---|---|---|\n";
      for (double rc : kRc42) {
        const auto* s = find(by_rc[rc], Algorithm::Satisficing);
        const auto* n = find(by_rc[rc], Algorithm::NormalizedSoftmax);
        auto ce = [](const AlgorithmResult* a) {
          const int e = a->worlds.front().convergence_epoch;
          return e >= 0 ? std::to_string(e) : std::string("never");
        };
        md << "| " << rc_tag(rc) << " | " << num(s->steady_collisions) << " | " << num(n->steady_collisions)
           << " | " << ce(s) << " | " << ce(n) << " |\n";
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
        for (const auto& a : density) {
          // Error bars across the ten worlds, as the paper's figures.
          std::vector<double> p, c, conv;
          for (const auto& w : a.worlds) {
            p.push_back(w.steady_path_length);
            c.push_back(w.steady_collisions);
            if (w.convergence_epoch >= 0) conv.push_back(w.convergence_epoch);
          }
          const auto ps = runner::summarize(p), cs = runner::summarize(c), vs = runner::summarize(conv);
          table += rc_tag(rc) + "," + std::to_string(n) + "," + std::string(learner::algorithm_name(a.algorithm)) +
                   "," + runner::csv_number(ps.mean) + "," + runner::csv_number(ps.sd) + "," +
                   runner::csv_number(cs.mean) + "," + runner::csv_number(cs.sd) + "," +
                   runner::csv_number(vs.mean) + "," + runner::csv_number(vs.sd) + "," +
                   std::to_string(conv.size()) + "\n";
        }
        res43[{rc, n}] = density;
      }
    files.add("section4_3_density.csv", table);
    md << "## Section 4.3: random worlds, γ = 0.995 (means over 10 worlds a density; ± one sd across worlds)\n\n"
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
          return runner::summarize(xs);
        };
        auto pm = [&](const AlgorithmResult* a, int which) {
          const auto st = world_stat(a, which);
          if (st.n == 0) return std::string("never");
          return num(st.mean) + " ± " + num(st.sd, 2) +
                 (which == 2 && st.n < a->worlds.size() ? " (" + std::to_string(st.n) + " worlds)" : "");
        };
        const auto sc = world_stat(s, 2), fc = world_stat(f, 2);
        std::string ratio = "–";
        if (sc.n > 0 && fc.n > 0 && sc.mean > 0) {
          ratio = num(fc.mean / sc.mean);
          ratio_sum += fc.mean / sc.mean;
          ++ratio_n;
        }
        md << "| " << rc_tag(rc) << " | " << n << " | " << pm(s, 0) << " | " << pm(f, 0) << " | " << pm(s, 1)
           << " | " << pm(f, 1) << " | " << pm(s, 2) << " | " << pm(f, 2) << " | " << ratio << " |\n";
      }
    md << "\nMean convergence ratio softmax / satisficing over all densities and slip levels: "
       << (ratio_n > 0 ? num(ratio_sum / ratio_n) : std::string("n/a"))
       << " (the paper: satisficing \"consistently reaches convergence more than twice as fast\", a ratio above "
          "2).\n\nFigures 5–8: `fig5_path_rc0.99.png`, `fig6_path_rc0.60.png`, `fig7_collisions_rc0.99.png`, "
          "`fig8_convergence_rc0.99.png`; data in `section4_3_density.csv`.\n\n";
  }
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
    if (want("4.2"))
      ok &= plot(out, "fig4_collisions_rc0.99",
                 "set title 'Figure 4: collisions per test trial, corridor world, rc = 0.99'\nset xlabel 'epoch'\n"
                 "set ylabel 'mean collisions per test trial'\nplot for [a in 'satisficing softmax greedy'] "
                 "'section4_2_curves.csv' using ((strcol(1) eq '0.99' && strcol(2) eq a) ? $3 : 1/0):5 "
                 "with lines title a\n");
    if (want("4.3")) {
      const char* figs[4][4] = {{"fig5_path_rc0.99", "0.99", "4", "Figure 5: path length, rc = 0.99"},
                                {"fig6_path_rc0.60", "0.60", "4", "Figure 6: path length, rc = 0.60"},
                                {"fig7_collisions_rc0.99", "0.99", "6", "Figure 7: collisions, rc = 0.99"},
                                {"fig8_convergence_rc0.99", "0.99", "8", "Figure 8: convergence epoch, rc = 0.99"}};
      for (const auto& f : figs) {
        const int col = std::atoi(f[2]);
        ok &= plot(out, f[0],
                   std::string("set title '") + f[3] + "'\nset xlabel 'obstacles'\nset xrange [0:70]\n" +
                       "plot for [a in 'satisficing softmax'] 'section4_3_density.csv' using (strcol(1) eq '" +
                       f[1] + "' && strcol(3) eq a ? $2 : 1/0):" + std::to_string(col) + ":" +
                       std::to_string(col + 1) + " with yerrorlines title a\n");
      }
    }
    if (!ok) note = "\nSome plots failed: see the .gp scripts in this folder.\n";
  }
  if (!note.empty()) {
    runner::OutputSet n;
    n.add("report.md", md.str() + note);
    n.write_to(out);
  }
  return md.str() + note;
}

}  // namespace satsim::app
