// The files of `pscreep analyze`: analysis.json (everything: the `table2`, `table2_paper` and
// `paper_comparison` keys), table2.md (both Table 2s and the comparison with the paper), CSV
// tables with units in the headers (runs.csv, apparent_parameters.csv, classic_law.csv) and
// one curves/<run>.csv per run
// (eps, phi, d eps/dt and the microstructure at every recorded state). All written
// atomically into `directory`.
#pragma once

#include "study_analysis.h"

#include <string>

namespace pscreep::analysis
{
  void write_analysis_tables(const StudyAnalysis &analysis, const std::string &directory);

  /// The Table-2 Markdown table (also printed by the command).
  std::string table2_markdown(const StudyAnalysis &analysis);
}  // namespace pscreep::analysis
