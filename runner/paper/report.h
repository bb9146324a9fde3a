#pragma once
// The report of `satsim bench paper`: the paper's Section 4 tables beside ours, the data
// of Figures 4-8 as CSV and, when gnuplot is installed, as PNG. Built from the sweep
// results only (runner/paper/sweeps.h), so the same runs give the same bytes however
// they were run.

#include <filesystem>
#include <string>

#include "runner/paper/sweeps.h"

namespace satsim::runner {

// Writes report.md, section4_2_table.csv, section4_2_curves.csv, section4_3_density.csv
// (as the sections ask) and the plots into `out`; returns report.md's text.
// Throws InputError when a configuration the sections need is missing from `results`.
std::string write_paper_report(const PaperResults& results, const std::filesystem::path& out);

}  // namespace satsim::runner
